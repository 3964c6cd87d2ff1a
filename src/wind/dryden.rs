//! Dryden turbulence, MIL-F-8785C low-altitude forms, as shaped white noise from a seeded
//! ChaCha8 generator.
//!
//! Intensities and scales at height `h` (ft) from the wind at 20 ft (6.1 m) `W₂₀`:
//! `σ_w = 0.1 W₂₀`, `σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4`; `L_w = h`,
//! `L_u = L_v = h / (0.177 + 0.000823 h)^1.2` (`h` at least 10 ft). Frozen turbulence
//! convected at `V` (default `W₂₀`): with `T = L / V`,
//! - longitudinal `u`: first order, `ẋ = -x/T + σ √(2/T) η`, autocorrelation `σ² e^{-τ/T}`;
//! - lateral `v` and vertical `w`: `G(s) = σ √T (1 + √3 T s) / (1 + T s)²`, autocorrelation
//!   `σ² (1 - τ/(2T)) e^{-τ/T}`;
//!
//! each driven by unit white noise `η` and discretised exactly at the step (Van Loan), so the
//! sampled series has exactly these variances and correlations; the initial state is drawn
//! from the stationary distribution. `u` lies along the steady wind (earth x in still air),
//! `v` to its left, `w` up. RotorPy (`wind/dryden_winds.py`) uses the same forms with a
//! Tustin discretisation and uniform noise.
//!
//! The series is a function of the step index alone: a model that asks for an earlier step
//! (after a reset) regenerates it from the seed, so every model of a run sees the same wind.

use nalgebra::{Matrix2, Matrix4, Vector2, Vector3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::sync::Mutex;

const FT_PER_M: f64 = 1.0 / 0.3048;

/// Dryden parameters, as a scenario gives them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrydenParams {
    /// Wind speed at 20 ft (6.1 m), m/s (> 0).
    pub wind_speed_at_6m_mps: f64,
    /// Height the intensities and scales are taken at, m.
    pub altitude_m: f64,
    /// Speed the frozen turbulence is convected at, m/s (> 0).
    pub airspeed_mps: f64,
    /// Direction of `u`, earth frame (horizontal unit vector).
    pub along_earth: Vector3<f64>,
    /// Generator seed.
    pub seed: u64,
    /// Step of the series, s (> 0): the simulation's.
    pub dt_s: f64,
}

impl DrydenParams {
    /// `(σ_u, σ_v, σ_w)` in m/s and `(L_u, L_v, L_w)` in m.
    pub fn intensities_and_scales(&self) -> ([f64; 3], [f64; 3]) {
        let h = (self.altitude_m * FT_PER_M).max(10.0);
        let sigma_w = 0.1 * self.wind_speed_at_6m_mps;
        let k = 0.177 + 0.000823 * h;
        let sigma_uv = sigma_w / k.powf(0.4);
        let l_uv = h / k.powf(1.2) / FT_PER_M;
        ([sigma_uv, sigma_uv, sigma_w], [l_uv, l_uv, h / FT_PER_M])
    }
}

/// One second-order channel, exactly discretised: `x ← Φ x + chol(Q) n`, output `c·x`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Channel2 {
    phi: Matrix2<f64>,
    chol_q: Matrix2<f64>,
    c: Vector2<f64>,
    chol_p: Matrix2<f64>,
}

impl Channel2 {
    /// `ẋ₁ = x₂`, `ẋ₂ = -a₀ x₁ - a₁ x₂ + η`, `y = b₀ x₁ + b₁ x₂`, for `G(s) = σ√T (1 + √3Ts)/(1 + Ts)²`.
    fn new(sigma: f64, t: f64, dt: f64) -> Self {
        let (a0, a1) = (1.0 / (t * t), 2.0 / t);
        let k = sigma * t.sqrt();
        let (b0, b1) = (k / (t * t), k * 3f64.sqrt() / t);
        let a = Matrix2::new(0.0, 1.0, -a0, -a1);
        let bbt = Matrix2::new(0.0, 0.0, 0.0, 1.0);
        // Van Loan: exp([[-A, BBᵀ], [0, Aᵀ]] dt) = [[·, Φ⁻¹Q], [0, Φᵀ]].
        let mut m = Matrix4::zeros();
        m.fixed_view_mut::<2, 2>(0, 0).copy_from(&(-a * dt));
        m.fixed_view_mut::<2, 2>(0, 2).copy_from(&(bbt * dt));
        m.fixed_view_mut::<2, 2>(2, 2)
            .copy_from(&(a.transpose() * dt));
        let e = m.exp();
        let phi = e.fixed_view::<2, 2>(2, 2).transpose();
        let q = phi * e.fixed_view::<2, 2>(0, 2);
        let q = (q + q.transpose()) * 0.5;
        // Stationary covariance of the continuous state: P₁₁ = 1/(2a₀a₁), P₂₂ = 1/(2a₁).
        let p = Matrix2::new(1.0 / (2.0 * a0 * a1), 0.0, 0.0, 1.0 / (2.0 * a1));
        Self {
            phi,
            chol_q: cholesky2(&q),
            c: Vector2::new(b0, b1),
            chol_p: cholesky2(&p),
        }
    }
}

/// The lower Cholesky factor of a 2 × 2 positive semidefinite matrix (0 where it is not).
fn cholesky2(m: &Matrix2<f64>) -> Matrix2<f64> {
    let l11 = m[(0, 0)].max(0.0).sqrt();
    let l21 = if l11 > 0.0 { m[(1, 0)] / l11 } else { 0.0 };
    let l22 = (m[(1, 1)] - l21 * l21).max(0.0).sqrt();
    Matrix2::new(l11, 0.0, l21, l22)
}

#[derive(Debug, Clone)]
struct State {
    /// Step whose value `u`, `xv`, `xw` hold.
    k: u64,
    rng: ChaCha8Rng,
    u: f64,
    xv: Vector2<f64>,
    xw: Vector2<f64>,
}

/// Dryden turbulence: a seeded series, one value per step.
#[derive(Debug)]
pub struct Dryden {
    params: DrydenParams,
    sigma_u: f64,
    phi_u: f64,
    q_u: f64,
    v: Channel2,
    w: Channel2,
    state: Mutex<State>,
}

impl Dryden {
    /// The series for these parameters (checked by the caller: speeds and dt > 0).
    pub fn new(params: DrydenParams) -> Self {
        let ([su, sv, sw], [lu, lv, lw]) = params.intensities_and_scales();
        let v_conv = params.airspeed_mps;
        let dt = params.dt_s;
        let tu = lu / v_conv;
        let phi_u = (-dt / tu).exp();
        let mut d = Self {
            params,
            sigma_u: su,
            phi_u,
            q_u: su * (1.0 - phi_u * phi_u).max(0.0).sqrt(),
            v: Channel2::new(sv, lv / v_conv, dt),
            w: Channel2::new(sw, lw / v_conv, dt),
            state: Mutex::new(Self::start(params.seed)),
        };
        // Draw the initial state from the stationary distribution.
        d.state = Mutex::new(d.initial());
        d
    }

    fn start(seed: u64) -> State {
        State {
            k: 0,
            rng: ChaCha8Rng::seed_from_u64(seed),
            u: 0.0,
            xv: Vector2::zeros(),
            xw: Vector2::zeros(),
        }
    }

    fn initial(&self) -> State {
        let mut s = Self::start(self.params.seed);
        let mut n = || -> f64 { StandardNormal.sample(&mut s.rng) };
        let u = self.sigma_u * n();
        let xv = self.v.chol_p * Vector2::new(n(), n());
        let xw = self.w.chol_p * Vector2::new(n(), n());
        State { u, xv, xw, ..s }
    }

    fn advance(&self, s: &mut State) {
        let mut n = || -> f64 { StandardNormal.sample(&mut s.rng) };
        let (n0, n1, n2, n3, n4) = (n(), n(), n(), n(), n());
        s.u = self.phi_u * s.u + self.q_u * n0;
        s.xv = self.v.phi * s.xv + self.v.chol_q * Vector2::new(n1, n2);
        s.xw = self.w.phi * s.xw + self.w.chol_q * Vector2::new(n3, n4);
        s.k += 1;
    }

    /// `(u, v, w)` at step `k`, m/s, along the mean wind, to its left and up.
    pub fn components_at_step(&self, k: u64) -> [f64; 3] {
        let mut guard = match self.state.lock() {
            Ok(g) => g,
            Err(poisoned) => poisoned.into_inner(),
        };
        if k < guard.k {
            *guard = self.initial();
        }
        while guard.k < k {
            self.advance(&mut guard);
        }
        [guard.u, self.v.c.dot(&guard.xv), self.w.c.dot(&guard.xw)]
    }

    /// The turbulent velocity at `t_s`, earth frame, m/s: the value of the step `t_s` falls in.
    pub fn velocity_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        let k = (t_s / self.params.dt_s + 1e-6).floor().max(0.0) as u64;
        let [u, v, w] = self.components_at_step(k);
        let along = self.params.along_earth;
        let left = Vector3::new(-along.y, along.x, 0.0);
        along * u + left * v + Vector3::z() * w
    }

    /// Its parameters.
    pub fn params(&self) -> &DrydenParams {
        &self.params
    }
}

/// A copy starts over from the seed, so that it gives the same series.
impl Clone for Dryden {
    fn clone(&self) -> Self {
        Self::new(self.params)
    }
}

impl PartialEq for Dryden {
    fn eq(&self, other: &Self) -> bool {
        self.params == other.params
    }
}
