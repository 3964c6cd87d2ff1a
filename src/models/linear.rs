//! The paper's state-space model (eq 61, corrected), with position states (eqs 58-60).
//!
//! A perturbation model about hover at yaw 0: `δẋ = A δx + B (δ - δ_0)` on the flat state
//! `x y z φ θ ψ u v w p q r` ([`crate::frames::idx`]), where `δ_0` is hover trim. `A` and `B`
//! are the Jacobian of the exact model ([`FullModel`]) at hover, taken numerically by
//! [`linearize`]: every force of the exact model is in them. For the reference airframe they
//! are eq 61 with the corrections of the model notes (`(ṗ,p) = 4 f_w l_y²/I_x`,
//! `(q̇,q) = 4 f_w l_x²/I_y`, `(ẇ,w) = 4 f_w/m`, row q̇ of B `± f_tδ l_x/I_y`);
//! `tests/linearization.rs` checks them against the hand-derived matrices.

use super::{Analytic, FullModel, ModelKind, StepInput};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::{State, StateVector};
use crate::integrate::OdeSystem;
use nalgebra::{SMatrix, Vector3, Vector4};

/// State matrix, 12 × 12.
pub type MatrixA = SMatrix<f64, 12, 12>;
/// Input matrix, 12 × 4 (inputs: rotor throttles `δ_1..δ_4`).
pub type MatrixB = SMatrix<f64, 12, N_ROTORS>;

/// Step of the difference stencil, in the units of each state and input. With the
/// fourth-order stencil the truncation error is `h⁴/30 |f⁽⁵⁾|` (~3e-12 for the gravity terms)
/// and rounding adds `~1.5 ε |f| / h` (~2e-12): both far below the entries (>= 1e-2).
const STENCIL_STEP: f64 = 1e-3;

/// `∂f/∂s` at `s = 0` by the fourth-order central difference
/// `(f(-2h) - 8 f(-h) + 8 f(h) - f(2h)) / 12h`.
fn derivative_along(f: impl Fn(f64) -> StateVector) -> StateVector {
    let h = STENCIL_STEP;
    (f(-2.0 * h) - f(-h) * 8.0 + f(h) * 8.0 - f(2.0 * h)) / (12.0 * h)
}

/// `A = ∂f/∂x` and `B = ∂f/∂δ` of the exact model's Euler-angle form at state `x0` and
/// throttles `u0`.
pub fn jacobians(model: &FullModel, x0: &StateVector, u0: &Throttles) -> (MatrixA, MatrixB) {
    let mut a = MatrixA::zeros();
    for j in 0..12 {
        let col = derivative_along(|s| {
            let mut x = *x0;
            x[j] += s;
            model.derivative_euler(0.0, &x, u0)
        });
        a.set_column(j, &col);
    }
    let mut b = MatrixB::zeros();
    for j in 0..N_ROTORS {
        let col = derivative_along(|s| {
            let mut u = *u0;
            u[j] += s;
            model.derivative_euler(0.0, x0, &u)
        });
        b.set_column(j, &col);
    }
    (numerically_zero(a), numerically_zero(b))
}

/// Sets to 0 the entries below `1e-10` of the largest: the stencil's error (~3e-12 of an
/// entry, see [`STENCIL_STEP`]) makes them indistinguishable from the exact zeros they
/// stand for, and a structural zero (say `∂ẋ/∂x`) must not drive the model.
fn numerically_zero<const R: usize, const C: usize>(
    mut m: SMatrix<f64, R, C>,
) -> SMatrix<f64, R, C> {
    let floor = 1e-10 * m.amax();
    m.iter_mut()
        .filter(|v| v.abs() < floor)
        .for_each(|v| *v = 0.0);
    m
}

/// `A` and `B` of the exact model of `airframe` at hover (yaw 0, at rest, throttles at trim,
/// open air).
pub fn linearize(airframe: &Airframe) -> (MatrixA, MatrixB) {
    let x0 = State::at_rest(Vector3::zeros()).to_vector();
    jacobians(&FullModel::new(airframe), &x0, &airframe.hover_trim())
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
        let (a, b) = linearize(airframe);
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
    type Input = StepInput;

    #[inline]
    fn derivative(&self, _t_s: f64, dx: &StateVector, input: &StepInput) -> StateVector {
        let throttles = &input.throttles;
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
