//! The paper's small-angle nonlinear model (eqs 37-48), with the corrections of the model notes.
//!
//! Small angles (`c(β) = 1`, `s(β) = β`), diagonal inertia (eq 13), and the rotor forces and
//! torques of eqs 26-36 summed per rotor ([`rotor_wrench_of`]). The paper's model: the extra
//! forces of the [`Forces`](crate::forces::Forces) list do not enter it. Corrected: eq 44 has `-gφ`,
//! eq 45 has `-g` (z up).

use super::{Analytic, ModelKind, StepInput};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::forces::{rotor_affine, rotor_wrench_of, Actuators};
use crate::frames::{idx, State, StateVector};
use crate::integrate::OdeSystem;
use nalgebra::Vector3;

/// The small-angle nonlinear model on `x y z φ θ ψ u v w p q r`.
#[derive(Debug, Clone)]
pub struct NonlinearModel {
    airframe: Airframe,
    inertia: Vector3<f64>,
}

impl NonlinearModel {
    /// The model of `airframe`; off-diagonal inertia products are dropped (eq 13).
    pub fn new(airframe: &Airframe) -> Self {
        Self {
            airframe: airframe.clone(),
            inertia: airframe.inertia_diagonal_kgm2(),
        }
    }
}

impl OdeSystem for NonlinearModel {
    type Vector = StateVector;
    type Input = StepInput;

    #[inline]
    fn derivative(&self, _t_s: f64, x: &StateVector, input: &StepInput) -> StateVector {
        let throttles = &input.throttles;
        let (phi, theta, psi) = (x[idx::ROLL], x[idx::PITCH], x[idx::YAW]);
        let (u, v, w) = (x[idx::U], x[idx::V], x[idx::W]);
        let (p, q, r) = (x[idx::P], x[idx::Q], x[idx::R]);
        let af = &self.airframe;
        let (ix, iy, iz) = (self.inertia.x, self.inertia.y, self.inertia.z);
        let m = af.mass_kg;
        let g = af.gravity_mps2;
        // τ + τ_w and f_t + f_wz (eqs 26-29, 33-36), f_wx = f_wy = 0.
        let (velocity, rates) = (Vector3::new(u, v, w), Vector3::new(p, q, r));
        let wrench = match &input.affine_wrench {
            Some(affine) => affine.at(&velocity, &rates),
            None => rotor_wrench_of(
                &af.rotors,
                &Actuators {
                    throttles: *throttles,
                    rotor_speeds_radps: input.rotor_speeds_radps,
                },
                &velocity,
                &rates,
            ),
        };
        let tau = wrench.torque_body_nm;
        let fz = wrench.force_body_n.z;
        let mut d = StateVector::zeros();
        d[idx::ROLL] = p + r * theta + q * phi * theta; // eq 37
        d[idx::PITCH] = q - r * phi; // eq 38
        d[idx::YAW] = r + q * phi; // eq 39
        d[idx::P] = (iy - iz) / ix * r * q + tau.x / ix; // eq 40
        d[idx::Q] = (iz - ix) / iy * p * r + tau.y / iy; // eq 41
        d[idx::R] = (ix - iy) / iz * p * q + tau.z / iz; // eq 42
        d[idx::U] = r * v - q * w + g * theta; // eq 43
        d[idx::V] = p * w - r * u - g * phi; // eq 44, corrected
        d[idx::W] = q * u - p * v - g + fz / m; // eq 45, corrected
        d[idx::X] = w * (phi * psi + theta) - v * (psi - phi * theta) + u; // eq 46
        d[idx::Y] = v * (1.0 + phi * psi * theta) - w * (phi - psi * theta) + u * psi; // eq 47
        d[idx::Z] = w - u * theta + v * phi; // eq 48
        d
    }
}

impl Analytic for NonlinearModel {
    fn kind(&self) -> ModelKind {
        ModelKind::Nonlinear
    }

    #[inline]
    /// The steady rotor speeds, and the rotors' thrust and reaction torque as one affine map
    /// (eqs 26-36, without the plane terms), as `full` holds its own.
    fn held(&self, input: StepInput) -> StepInput {
        let actuators = Actuators::held(&self.airframe, input.throttles, input.rotor_speeds_radps);
        StepInput {
            rotor_speeds_radps: actuators.rotor_speeds_radps,
            affine_wrench: Some(rotor_affine(&self.airframe.rotors, &actuators, false)),
            ..input
        }
    }
    fn vector_of(&self, s: &State) -> StateVector {
        s.to_vector()
    }
    fn to_state(&self, x: &StateVector) -> State {
        State::from_vector(x)
    }
    fn specific_force_body_mps2(
        &self,
        _t_s: f64,
        x: &StateVector,
        input: &StepInput,
    ) -> Vector3<f64> {
        // The rotors' thrust is the only force besides gravity (eq 45: f_t + f_wz along z).
        let wrench = rotor_wrench_of(
            &self.airframe.rotors,
            &Actuators {
                throttles: input.throttles,
                rotor_speeds_radps: input.rotor_speeds_radps,
            },
            &Vector3::new(x[idx::U], x[idx::V], x[idx::W]),
            &Vector3::new(x[idx::P], x[idx::Q], x[idx::R]),
        );
        Vector3::new(0.0, 0.0, wrench.force_body_n.z / self.airframe.mass_kg)
    }

    fn rotor_speeds_radps(
        &self,
        _x: &StateVector,
        throttles: &Throttles,
    ) -> Option<[f64; N_ROTORS]> {
        self.airframe.steady_speeds_radps(throttles)
    }
}
