//! The paper's state-space model (eq 61, corrected), with position states (eqs 58-60).
//!
//! A perturbation model about hover at yaw 0: `δẋ = A δx + B (δ - δ_0)` on the flat state
//! `x y z φ θ ψ u v w p q r` ([`crate::frames::idx`]), where `δ_0` is hover trim. `A` and `B`
//! are built from the airframe by [`hover_jacobians`]; for the reference airframe they are
//! eq 61 with the corrections of the model notes (`(ṗ,p) = 4 f_w l_y²/I_x`,
//! `(q̇,q) = 4 f_w l_x²/I_y`, `(ẇ,w) = 4 f_w/m`, row q̇ of B `± f_tδ l_x/I_y`).

use super::{Analytic, ModelKind};
use crate::airframe::{Airframe, N_ROTORS};
use crate::frames::{idx, State, StateVector};
use crate::integrate::OdeSystem;
use crate::rotor::Throttles;
use nalgebra::{Matrix3, SMatrix, Vector3, Vector4};
use std::ops::AddAssign;

/// State matrix, 12 × 12.
pub type MatrixA = SMatrix<f64, 12, 12>;
/// Input matrix, 12 × 4 (inputs: rotor throttles `δ_1..δ_4`).
pub type MatrixB = SMatrix<f64, 12, N_ROTORS>;

/// `A` and `B` of the exact model linearised at hover (yaw 0, at rest, throttles at trim).
///
/// Derived from the rotor model: each rotor's thrust `f_tδ δ_i + f_w (w + p y_i - q x_i)`
/// acts at `r_i` (so its torque is `(y_i F_i, -x_i F_i, 0)`), gravity tilts with the attitude
/// (`u̇ = gθ`, `v̇ = -gφ`), and `ω × v`, `ω × Iω` vanish to first order.
pub fn hover_jacobians(airframe: &Airframe) -> (MatrixA, MatrixB) {
    let m = airframe.mass_kg;
    let g = airframe.gravity_mps2;
    let inertia_inv = airframe
        .inertia_body_kgm2
        .try_inverse()
        .unwrap_or_else(Matrix3::zeros);
    let mut a = MatrixA::zeros();
    // Kinematics at hover: R = I and T = I.
    for (pos, vel) in [(idx::X, idx::U), (idx::Y, idx::V), (idx::Z, idx::W)] {
        a[(pos, vel)] = 1.0;
    }
    for (angle, rate) in [
        (idx::ROLL, idx::P),
        (idx::PITCH, idx::Q),
        (idx::YAW, idx::R),
    ] {
        a[(angle, rate)] = 1.0;
    }
    // Gravity in body axes, first order in the angles.
    a[(idx::U, idx::PITCH)] = g;
    a[(idx::V, idx::ROLL)] = -g;
    // Inflow: ∂F_i/∂(w, p, q) = f_w (1, y_i, -x_i); force along z, torque (y_i, -x_i, 0) F_i;
    // reaction torque ∂τ_z,i/∂(w, p, q) = s_i τ_zw (1, y_i, -x_i).
    let mut d_force = Vector3::zeros(); // ∂F_z/∂(w, p, q)
    let mut d_torque = Matrix3::zeros(); // rows τ_x τ_y τ_z, columns w p q
    let mut b_force = Vector4::zeros();
    let mut b_torque = SMatrix::<f64, 3, N_ROTORS>::zeros();
    for (j, r) in airframe.rotors.iter().enumerate() {
        let (x, y) = (r.position_body_m.x, r.position_body_m.y);
        let dfi = Vector3::new(1.0, y, -x) * r.inflow_coeff_n_per_mps;
        let arm = Vector3::new(y, -x, 0.0);
        d_force += dfi;
        d_torque += arm * dfi.transpose();
        let dyaw = Vector3::new(1.0, y, -x) * (r.yaw_sign * r.inflow_yaw_torque_coeff_nm_per_mps);
        d_torque.row_mut(2).add_assign(&dyaw.transpose());
        b_force[j] = r.thrust_per_throttle_n;
        let col = arm * r.thrust_per_throttle_n
            + Vector3::new(0.0, 0.0, r.yaw_sign * r.yaw_torque_per_throttle_nm);
        b_torque.set_column(j, &col);
    }
    let cols = [idx::W, idx::P, idx::Q];
    let d_rates = inertia_inv * d_torque;
    for (c, &col) in cols.iter().enumerate() {
        a[(idx::W, col)] += d_force[c] / m;
        for (k, row) in [idx::P, idx::Q, idx::R].into_iter().enumerate() {
            a[(row, col)] += d_rates[(k, c)];
        }
    }
    let mut b = MatrixB::zeros();
    let b_rates = inertia_inv * b_torque;
    for j in 0..N_ROTORS {
        b[(idx::W, j)] = b_force[j] / m;
        for (k, row) in [idx::P, idx::Q, idx::R].into_iter().enumerate() {
            b[(row, j)] = b_rates[(k, j)];
        }
    }
    (a, b)
}

/// The linear model about one hover point.
#[derive(Debug, Clone)]
pub struct LinearModel {
    a: MatrixA,
    b: MatrixB,
    trim: Vector4<f64>,
    operating_point: StateVector,
}

impl LinearModel {
    /// Linearised about hover at `initial`'s position (yaw 0, at rest).
    pub fn about_hover(airframe: &Airframe, initial: &State) -> Self {
        let (a, b) = hover_jacobians(airframe);
        let trim = airframe.hover_trim();
        Self {
            a,
            b,
            trim: Vector4::from(trim),
            operating_point: State::at_rest(initial.position_earth_m).to_vector(),
        }
    }

    /// State matrix.
    pub fn a(&self) -> &MatrixA {
        &self.a
    }

    /// Input matrix.
    pub fn b(&self) -> &MatrixB {
        &self.b
    }
}

impl OdeSystem for LinearModel {
    type Vector = StateVector;
    type Input = Throttles;

    #[inline]
    fn derivative(&self, dx: &StateVector, throttles: &Throttles) -> StateVector {
        self.a * dx + self.b * (Vector4::from(*throttles) - self.trim)
    }
}

impl Analytic for LinearModel {
    fn kind(&self) -> ModelKind {
        ModelKind::Linear
    }
    fn vector_of(&self, s: &State) -> StateVector {
        s.to_vector() - self.operating_point
    }
    fn to_state(&self, dx: &StateVector) -> State {
        State::from_vector(&(dx + self.operating_point))
    }
}
