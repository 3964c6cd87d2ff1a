//! The paper's state-space model (eq 61, corrected), with position states (eqs 58-60).
//!
//! A perturbation model about hover at yaw 0: `δẋ = A δx + B (δ - δ_0)` on the flat state
//! `x y z φ θ ψ u v w p q r` ([`crate::frames::idx`]), where `δ_0` is hover trim. `A` and `B`
//! are the Jacobian of the exact model ([`FullModel`]) at hover, taken numerically by
//! [`linearize`]: every force of the exact model is in them. For the reference airframe they
//! are eq 61 with the corrections of the model notes (`(ṗ,p) = 4 f_w l_y²/I_x`,
//! `(q̇,q) = 4 f_w l_x²/I_y`, `(ẇ,w) = 4 f_w/m`, row q̇ of B `± f_tδ l_x/I_y`);
//! `tests/suite/linearization.rs` checks them against the hand-derived matrices.

use super::{Analytic, FullModel, ModelKind, StepInput};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::forces::Actuators;
use crate::frames::{idx, State, StateVector};
use crate::integrate::OdeSystem;
use nalgebra::{SMatrix, Vector3, Vector4};

/// State matrix, 12 × 12.
pub type MatrixA = SMatrix<f64, 12, 12>;
/// Input matrix, 12 × 4 (inputs: rotor throttles `δ_1..δ_4`).
pub type MatrixB = SMatrix<f64, 12, N_ROTORS>;
/// State matrix with the rotor speeds `ω_1..ω_4` after the 12 body states, 16 × 16.
pub type MatrixA16 = SMatrix<f64, 16, 16>;
/// Input matrix of the 16-state model, 16 × 4 (inputs: throttles).
pub type MatrixB16 = SMatrix<f64, 16, N_ROTORS>;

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

/// `∂f/∂ω`: how the body's derivative moves with each rotor speed at hover (rotor speeds at
/// their trim values `ω_0`), 12 × 4; `None` unless every rotor has a `max_speed_radps`.
fn speed_jacobian(airframe: &Airframe) -> Option<MatrixB> {
    let x0 = State::at_rest(Vector3::zeros()).to_vector();
    let trim = airframe.hover_trim();
    let w0 = airframe.steady_speeds_radps(&trim)?;
    let model = FullModel::new(airframe);
    let mut b = MatrixB::zeros();
    for j in 0..N_ROTORS {
        let col = derivative_along(|s| {
            let mut w = w0;
            w[j] += s;
            model.derivative_euler_with(
                0.0,
                &x0,
                &Actuators {
                    throttles: trim,
                    rotor_speeds_radps: Some(w),
                },
            )
        });
        b.set_column(j, &col);
    }
    Some(numerically_zero(b))
}

/// The 16-state model of an airframe with motor lag on every rotor: the body's 12 states,
/// then the rotor speeds `ω_1..ω_4`, rad/s (`None` unless every rotor has a time constant > 0).
///
/// `A = [[A_body, ∂f/∂ω], [0, -diag(1/τ_i)]]` and `B = [[0], [diag(ω_0,i / (2 δ_0,i τ_i))]]`:
/// the body sees the throttles only through the rotor speeds, whose command `ω_max √δ` has the
/// slope `ω_0 / 2δ_0` at trim; the motor pole of rotor i is `-1/τ_i` (spin-up constant).
pub fn linearize_with_motors(airframe: &Airframe) -> Option<(MatrixA16, MatrixB16)> {
    if !airframe
        .rotors
        .iter()
        .all(|r| r.motor_time_constant_s > 0.0)
    {
        return None;
    }
    let (a_body, _) = linearize(airframe);
    let b_speed = speed_jacobian(airframe)?;
    let trim = airframe.hover_trim();
    let w0 = airframe.steady_speeds_radps(&trim)?;
    let mut a = MatrixA16::zeros();
    let mut b = MatrixB16::zeros();
    a.fixed_view_mut::<12, 12>(0, 0).copy_from(&a_body);
    a.fixed_view_mut::<12, 4>(0, 12).copy_from(&b_speed);
    for (i, r) in airframe.rotors.iter().enumerate() {
        let tau = r.motor_time_constant_s;
        a[(12 + i, 12 + i)] = -1.0 / tau;
        b[(12 + i, i)] = w0[i] / (2.0 * trim[i] * tau);
    }
    Some((a, b))
}

/// The linear model about one hover point.
#[derive(Debug, Clone)]
pub struct LinearModel {
    a: MatrixA,
    b: MatrixB,
    trim: Vector4<f64>,
    operating_point: StateVector,
    /// `∂f/∂ω` and the trim speeds `ω_0`, for airframes with motor lag, whose rotor speeds
    /// then drive the body instead of the throttles.
    speed_input: Option<(MatrixB, Vector4<f64>)>,
    /// Each rotor's `ω_max`, when every rotor has one.
    max_speeds_radps: Option<[f64; N_ROTORS]>,
    /// Gravity, m/s² (for the specific force).
    gravity_mps2: f64,
}

impl LinearModel {
    /// Linearised about hover at `initial`'s position (yaw 0, at rest).
    pub fn about_hover(airframe: &Airframe, initial: &State) -> Self {
        let (a, b) = linearize(airframe);
        let trim = airframe.hover_trim();
        let speed_input = if airframe.has_motor_dynamics() {
            speed_jacobian(airframe).zip(airframe.steady_speeds_radps(&trim).map(Vector4::from))
        } else {
            None
        };
        let mut max_speeds = [0.0; N_ROTORS];
        for (m, r) in max_speeds.iter_mut().zip(&airframe.rotors) {
            *m = r.max_speed_radps.unwrap_or(f64::NAN);
        }
        Self {
            a,
            b,
            trim: Vector4::from(trim),
            operating_point: State::at_rest(initial.position_earth_m).to_vector(),
            speed_input,
            max_speeds_radps: max_speeds
                .iter()
                .all(|v| v.is_finite())
                .then_some(max_speeds),
            gravity_mps2: airframe.gravity_mps2,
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
        match (&self.speed_input, input.rotor_speeds_radps) {
            (Some((b_speed, w0)), Some(w)) => self.a * dx + b_speed * (Vector4::from(w) - w0),
            _ => self.a * dx + self.b * (Vector4::from(input.throttles) - self.trim),
        }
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
    fn specific_force_body_mps2(
        &self,
        t_s: f64,
        dx: &StateVector,
        input: &StepInput,
    ) -> Vector3<f64> {
        // v̇ + ω × v - Rᵀ g to first order: (u̇ - gθ, v̇ + gφ, ẇ + g).
        let d = self.derivative(t_s, dx, input);
        let x = dx + self.operating_point;
        let g = self.gravity_mps2;
        Vector3::new(
            d[idx::U] - g * x[idx::PITCH],
            d[idx::V] + g * x[idx::ROLL],
            d[idx::W] + g,
        )
    }

    fn rotor_speeds_radps(
        &self,
        _dx: &StateVector,
        throttles: &Throttles,
    ) -> Option<[f64; N_ROTORS]> {
        let w_max = self.max_speeds_radps?;
        Some(std::array::from_fn(|i| {
            w_max[i] * throttles[i].max(0.0).sqrt()
        }))
    }
}
