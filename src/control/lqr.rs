//! Discrete LQR designed on the project's own linear model: the hover linearisation
//! discretised with a zero-order hold, the discrete algebraic Riccati equation solved by the
//! structured doubling algorithm, and the controller `u = δ_0 - K (x - x_ref)`.
//!
//! No well-kept crate solves the DARE: `lqr` 0.1 iterates a doubling scheme but returns the
//! continuous-time gain `R⁻¹BᵀP` (wrong for a discrete design), panics on a singular matrix
//! and has no iteration limit; `control-sys` 0.1 has no Riccati solver; `faer` is linear
//! algebra only. So the standard method is here, in one module, with its tests.

use super::{Controller, Measurement, Reference};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::frames::{idx, wrap_pi};
use crate::models::{linearize, MatrixA, MatrixB};
use nalgebra::{Complex, SMatrix, SVector, Schur, Vector4};

/// 4 × 4, inputs by inputs.
pub type MatrixR = SMatrix<f64, N_ROTORS, N_ROTORS>;
/// 4 × 12, the gain.
pub type MatrixK = SMatrix<f64, N_ROTORS, 12>;

/// Why a design failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LqrError {
    #[error("{0} must be a finite number > 0 s")]
    BadPeriod(f64),
    #[error("Q must be symmetric positive semidefinite (smallest eigenvalue {0:e})")]
    BadQ(f64),
    #[error("R must be symmetric positive definite (smallest eigenvalue {0:e})")]
    BadR(f64),
    #[error("the Riccati iteration met a singular matrix: is (A, B) stabilisable?")]
    Singular,
    #[error("the Riccati iteration did not converge in {0} doublings: is (A, B) stabilisable and (A, Q) detectable?")]
    NoConvergence(usize),
}

/// `A_d = e^{A T}`, `B_d = ∫₀ᵀ e^{A s} ds B`: the exact discretisation of `ẋ = A x + B u` with
/// `u` held over each period `T` (zero-order hold), from one exponential of the augmented
/// matrix `[[A, B], [0, 0]] T`.
pub fn zero_order_hold(a: &MatrixA, b: &MatrixB, period_s: f64) -> (MatrixA, MatrixB) {
    let mut m = SMatrix::<f64, 16, 16>::zeros();
    m.fixed_view_mut::<12, 12>(0, 0).copy_from(&(a * period_s));
    m.fixed_view_mut::<12, 4>(0, 12).copy_from(&(b * period_s));
    let e = m.exp();
    (
        e.fixed_view::<12, 12>(0, 0).into_owned(),
        e.fixed_view::<12, 4>(0, 12).into_owned(),
    )
}

/// Smallest eigenvalue of the symmetric part of `m`.
fn min_eigenvalue<const N: usize>(m: &SMatrix<f64, N, N>) -> f64 {
    let sym = (m + m.transpose()) * 0.5;
    nalgebra::DMatrix::from_column_slice(N, N, sym.as_slice())
        .symmetric_eigenvalues()
        .min()
}

/// The most doublings tried: the algorithm converges quadratically, so a well-posed problem
/// takes 10-30.
const MAX_DOUBLINGS: usize = 100;

/// The stabilising solution `P` of the DARE
/// `P = AᵀPA - AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q`, by the structured doubling algorithm
/// (Chu, Fan, Lin & Wang, 2004): `A₀ = A`, `G₀ = B R⁻¹ Bᵀ`, `H₀ = Q`, then
/// `W = I + G H`, `A' = A W⁻¹ A`, `G' = G + A W⁻¹ G Aᵀ`, `H' = H + Aᵀ H W⁻¹ A`, with `H → P`.
pub fn solve_dare(a: &MatrixA, b: &MatrixB, q: &MatrixA, r: &MatrixR) -> Result<MatrixA, LqrError> {
    let q_min = min_eigenvalue(q);
    if q_min.is_nan() || q_min < -1e-12 * q.amax().max(1.0) || (q - q.transpose()).amax() > 0.0 {
        return Err(LqrError::BadQ(q_min));
    }
    let r_min = min_eigenvalue(r);
    if r_min.is_nan() || r_min <= 0.0 || (r - r.transpose()).amax() > 0.0 {
        return Err(LqrError::BadR(r_min));
    }
    let r_inv = r.try_inverse().ok_or(LqrError::Singular)?;
    let (mut ak, mut g, mut h) = (*a, b * r_inv * b.transpose(), *q);
    let eye = MatrixA::identity();
    for _ in 0..MAX_DOUBLINGS {
        let w_inv = (eye + g * h).try_inverse().ok_or(LqrError::Singular)?;
        let a_next = ak * w_inv * ak;
        let g_next = g + ak * w_inv * g * ak.transpose();
        let h_next = h + ak.transpose() * h * w_inv * ak;
        let change = (h_next - h).norm() / h_next.norm().max(f64::MIN_POSITIVE);
        (ak, g, h) = (a_next, g_next, h_next);
        if !change.is_finite() {
            return Err(LqrError::NoConvergence(MAX_DOUBLINGS));
        }
        if change < 1e-15 {
            // Symmetrise away the rounding.
            return Ok((h + h.transpose()) * 0.5);
        }
    }
    Err(LqrError::NoConvergence(MAX_DOUBLINGS))
}

/// The DARE's residual `‖AᵀPA - P - AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q‖ / ‖P‖` (Frobenius).
pub fn dare_residual(a: &MatrixA, b: &MatrixB, q: &MatrixA, r: &MatrixR, p: &MatrixA) -> f64 {
    let s = r + b.transpose() * p * b;
    let Some(s_inv) = s.try_inverse() else {
        return f64::INFINITY;
    };
    let res = a.transpose() * p * a - p - a.transpose() * p * b * s_inv * b.transpose() * p * a + q;
    res.norm() / p.norm()
}

/// The discrete LQR gain `K = (R + BᵀPB)⁻¹ BᵀPA`.
pub fn lqr_gain(a: &MatrixA, b: &MatrixB, r: &MatrixR, p: &MatrixA) -> Option<MatrixK> {
    let s = r + b.transpose() * p * b;
    Some(s.try_inverse()? * b.transpose() * p * a)
}

/// Eigenvalues of a 12 × 12 matrix (`None` if the Schur iteration fails).
pub fn eigenvalues(m: &MatrixA) -> Option<SVector<Complex<f64>, 12>> {
    Schur::try_new(*m, 1e-14, 10_000).map(|s| s.complex_eigenvalues())
}

/// The weights of a design: the diagonals of `Q` (12, state order `x y z φ θ ψ u v w p q r`)
/// and `R` (4, rotors 1..4).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LqrWeights {
    /// Diagonal of `Q`.
    pub q_diag: [f64; 12],
    /// Diagonal of `R`.
    pub r_diag: [f64; N_ROTORS],
}

impl LqrWeights {
    /// Bryson's rule: `Q_ii = 1 / x_i,max²`, `R_jj = 1 / u_j,max²`.
    pub fn bryson(max_state: &[f64; 12], max_input: &[f64; N_ROTORS]) -> Self {
        Self {
            q_diag: max_state.map(|m| 1.0 / (m * m)),
            r_diag: max_input.map(|m| 1.0 / (m * m)),
        }
    }
}

impl Default for LqrWeights {
    /// Bryson's rule with position 0.1 m, angles 0.2 rad (11°), heading 0.5 rad, velocities
    /// 0.5 m/s, rates 2 rad/s, and 0.1 of throttle per rotor: a design with about 1 s settling
    /// in position that stays well inside the rotors' range for 1 m steps.
    fn default() -> Self {
        Self::bryson(
            &[0.1, 0.1, 0.1, 0.2, 0.2, 0.5, 0.5, 0.5, 0.5, 2.0, 2.0, 2.0],
            &[0.1; N_ROTORS],
        )
    }
}

/// A complete design, with everything needed to reproduce it.
#[derive(Debug, Clone, PartialEq)]
pub struct LqrDesign {
    /// Continuous-time `A`, `B` at hover.
    pub a: MatrixA,
    /// Continuous-time input matrix.
    pub b: MatrixB,
    /// Zero-order-hold `A_d`, `B_d` at `period_s`.
    pub a_d: MatrixA,
    /// Discrete input matrix.
    pub b_d: MatrixB,
    /// Weights.
    pub q: MatrixA,
    /// Input weights.
    pub r: MatrixR,
    /// Riccati solution.
    pub p: MatrixA,
    /// Gain.
    pub k: MatrixK,
    /// Controller period, s.
    pub period_s: f64,
    /// Hover trim `δ_0`.
    pub trim: Throttles,
    /// Gravity of the airframe, m/s² (for the tilt a moving reference needs).
    pub gravity_mps2: f64,
}

impl LqrDesign {
    /// Designs for `airframe` at hover with `weights`, sampled every `period_s`.
    pub fn new(airframe: &Airframe, weights: &LqrWeights, period_s: f64) -> Result<Self, LqrError> {
        if !(period_s.is_finite() && period_s > 0.0) {
            return Err(LqrError::BadPeriod(period_s));
        }
        let (a, b) = linearize(airframe);
        let (a_d, b_d) = zero_order_hold(&a, &b, period_s);
        let q = MatrixA::from_diagonal(&SVector::from(weights.q_diag));
        let r = MatrixR::from_diagonal(&Vector4::from(weights.r_diag));
        let p = solve_dare(&a_d, &b_d, &q, &r)?;
        let k = lqr_gain(&a_d, &b_d, &r, &p).ok_or(LqrError::Singular)?;
        Ok(Self {
            a,
            b,
            a_d,
            b_d,
            q,
            r,
            p,
            k,
            period_s,
            trim: airframe.hover_trim(),
            gravity_mps2: airframe.gravity_mps2,
        })
    }

    /// `A_d - B_d K`, the closed loop at the sampling instants.
    pub fn closed_loop(&self) -> MatrixA {
        self.a_d - self.b_d * self.k
    }

    /// The DARE residual of `P`.
    pub fn residual(&self) -> f64 {
        dare_residual(&self.a_d, &self.b_d, &self.q, &self.r, &self.p)
    }
}

/// The LQR controller: `u = δ_0 - K (x - x_ref)` on the full state, the reference a hover
/// point (position and heading, at rest), the heading error wrapped to (-π, π], each rotor
/// saturated to [0, 1].
#[derive(Debug, Clone)]
pub struct LqrController {
    design: LqrDesign,
    gravity_mps2: f64,
}

impl LqrController {
    /// A controller from a design.
    pub fn new(design: LqrDesign) -> Self {
        Self {
            gravity_mps2: design.gravity_mps2,
            design,
        }
    }

    /// Its design.
    pub fn design(&self) -> &LqrDesign {
        &self.design
    }
}

impl Controller for LqrController {
    fn period_s(&self) -> f64 {
        self.design.period_s
    }

    fn reset(&mut self) {}

    fn update(&mut self, _t_s: f64, measured: &Measurement, reference: &Reference) -> Throttles {
        let mut dx = measured.state.to_vector();
        dx[idx::X] -= reference.position_earth_m.x;
        dx[idx::Y] -= reference.position_earth_m.y;
        dx[idx::Z] -= reference.position_earth_m.z;
        dx[idx::YAW] = wrap_pi(dx[idx::YAW] - reference.yaw_rad);
        // A moving reference: its velocity in the heading frame (body axes, level), and the
        // tilt that its acceleration needs at hover (u̇ = gθ, v̇ = -gφ), as the state to hold.
        let (sy, cy) = reference.yaw_rad.sin_cos();
        let heading = |v: &nalgebra::Vector3<f64>| (cy * v.x + sy * v.y, -sy * v.x + cy * v.y);
        let (u_ref, v_ref) = heading(&reference.velocity_earth_mps);
        let (a_forward, a_left) = heading(&reference.acceleration_earth_mps2);
        let g = self.gravity_mps2;
        dx[idx::U] -= u_ref;
        dx[idx::V] -= v_ref;
        dx[idx::W] -= reference.velocity_earth_mps.z;
        dx[idx::PITCH] -= a_forward / g;
        dx[idx::ROLL] -= -a_left / g;
        let du = self.design.k * dx;
        let t = self.design.trim;
        // A NaN (from a NaN state) passes through clamp and is caught by the run loop.
        [0, 1, 2, 3].map(|j| (t[j] - du[j]).clamp(0.0, 1.0))
    }
}
