//! Quadratic body drag at the centre of mass: `D = -|v_air| diag(c) v_air` in body axes
//! (RotorPy `vehicles/multirotor.py`, parasitic drag `-c_D |v| v`, with one coefficient per
//! body axis).

use super::{BodyForce, BodyWrench, ForceContext};
use nalgebra::Vector3;

/// Body drag with coefficients `c = (c_x, c_y, c_z)`, N/(m/s)².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyDrag {
    coeff_n_per_mps2: Vector3<f64>,
}

impl BodyDrag {
    /// Drag with these coefficients, N/(m/s)², each finite and >= 0.
    pub fn new(coeff_n_per_mps2: Vector3<f64>) -> Self {
        Self { coeff_n_per_mps2 }
    }
}

impl BodyForce for BodyDrag {
    #[inline]
    fn add_to(&self, ctx: &ForceContext<'_>, wrench: &mut BodyWrench) {
        let v = ctx.air_velocity_body_mps;
        wrench.force_body_n -= self.coeff_n_per_mps2.component_mul(v) * v.norm();
    }
}
