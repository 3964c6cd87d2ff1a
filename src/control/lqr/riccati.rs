//! The discrete-time pieces of a design: the zero-order hold, the discrete algebraic Riccati
//! equation and its gain, and eigenvalues, on matrices of any size (12 body states, 16 with
//! the rotor speeds, more with integrators and the computation delay).
//!
//! No well-kept crate solves the DARE: `lqr` 0.1 iterates a doubling scheme but returns the
//! continuous-time gain `R⁻¹BᵀP` (wrong for a discrete design), panics on a singular matrix
//! and has no iteration limit; `control-sys` 0.1 has no Riccati solver; `faer` is linear
//! algebra only. So the standard method is here, in one module, with its tests.

use super::LqrError;
use nalgebra::{Complex, DMatrix, Schur};

/// `A_d = e^{A T}`, `B_d = ∫₀ᵀ e^{A s} ds B`: the exact discretisation of `ẋ = A x + B u` with
/// `u` held over each period `T` (zero-order hold), from one exponential of the augmented
/// matrix `[[A, B], [0, 0]] T`.
pub fn zero_order_hold(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    period_s: f64,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m) = (a.nrows(), b.ncols());
    let mut aug = DMatrix::<f64>::zeros(n + m, n + m);
    aug.view_mut((0, 0), (n, n)).copy_from(&(a * period_s));
    aug.view_mut((0, n), (n, m)).copy_from(&(b * period_s));
    let e = aug.exp();
    (
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, m)).into_owned(),
    )
}

/// Smallest eigenvalue of the symmetric part of `m`.
fn min_eigenvalue(m: &DMatrix<f64>) -> f64 {
    let sym = (m + m.transpose()) * 0.5;
    sym.symmetric_eigenvalues().min()
}

/// The most doublings tried: the algorithm converges quadratically, so a well-posed problem
/// takes 10-30.
const MAX_DOUBLINGS: usize = 100;

/// The stabilising solution `P` of the DARE
/// `P = AᵀPA - AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q`, by the structured doubling algorithm
/// (Chu, Fan, Lin & Wang, 2004): `A₀ = A`, `G₀ = B R⁻¹ Bᵀ`, `H₀ = Q`, then
/// `W = I + G H`, `A' = A W⁻¹ A`, `G' = G + A W⁻¹ G Aᵀ`, `H' = H + Aᵀ H W⁻¹ A`, with `H → P`.
pub fn solve_dare(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
) -> Result<DMatrix<f64>, LqrError> {
    let q_min = min_eigenvalue(q);
    if q_min.is_nan() || q_min < -1e-12 * q.amax().max(1.0) || (q - q.transpose()).amax() > 0.0 {
        return Err(LqrError::BadQ(q_min));
    }
    let r_min = min_eigenvalue(r);
    if r_min.is_nan() || r_min <= 0.0 || (r - r.transpose()).amax() > 0.0 {
        return Err(LqrError::BadR(r_min));
    }
    let r_inv = r.clone().try_inverse().ok_or(LqrError::Singular)?;
    let (mut ak, mut g, mut h) = (a.clone(), b * r_inv * b.transpose(), q.clone());
    let eye = DMatrix::<f64>::identity(a.nrows(), a.ncols());
    for _ in 0..MAX_DOUBLINGS {
        let w_inv = (&eye + &g * &h).try_inverse().ok_or(LqrError::Singular)?;
        let a_next = &ak * &w_inv * &ak;
        let g_next = &g + &ak * &w_inv * &g * ak.transpose();
        let h_next = &h + ak.transpose() * &h * &w_inv * &ak;
        let change = (&h_next - &h).norm() / h_next.norm().max(f64::MIN_POSITIVE);
        (ak, g, h) = (a_next, g_next, h_next);
        if !change.is_finite() {
            return Err(LqrError::NoConvergence(MAX_DOUBLINGS));
        }
        if change < 1e-15 {
            // Symmetrise away the rounding.
            return Ok((&h + h.transpose()) * 0.5);
        }
    }
    Err(LqrError::NoConvergence(MAX_DOUBLINGS))
}

/// The DARE's residual `‖AᵀPA - P - AᵀPB (R + BᵀPB)⁻¹ BᵀPA + Q‖ / ‖P‖` (Frobenius).
pub fn dare_residual(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    q: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> f64 {
    let s = r + b.transpose() * p * b;
    let Some(s_inv) = s.try_inverse() else {
        return f64::INFINITY;
    };
    let res = a.transpose() * p * a - p - a.transpose() * p * b * s_inv * b.transpose() * p * a + q;
    res.norm() / p.norm()
}

/// The discrete LQR gain `K = (R + BᵀPB)⁻¹ BᵀPA`.
pub fn lqr_gain(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    r: &DMatrix<f64>,
    p: &DMatrix<f64>,
) -> Option<DMatrix<f64>> {
    let s = r + b.transpose() * p * b;
    Some(s.try_inverse()? * b.transpose() * p * a)
}

/// Eigenvalues of a square matrix (`None` if the Schur iteration fails). The tolerance is
/// `1e-14` of the neighbouring diagonal, loosened to `1e-13` and `1e-12` when the iteration
/// stalls (as it does on the loop of a 16-state design, whose four observer poles coincide):
/// still far below the 1e-9 to which eigenvalues are reported.
pub fn eigenvalues(m: &DMatrix<f64>) -> Option<Vec<Complex<f64>>> {
    [1e-14, 1e-13, 1e-12].iter().find_map(|eps| {
        Schur::try_new(m.clone(), *eps, 10_000)
            .map(|s| s.complex_eigenvalues().iter().copied().collect())
    })
}
