//! Stability margins of a sampled single loop: the loop `G(z) = c (zI - A)⁻¹ b` from a broken
//! input back to what the controller would send there, closed as `v = k w`.
//!
//! - Gain margins: the loop is stable for gains `k` between the two nearest real `k = 1/G(e^{jθ})`
//!   around 1 (the gains at which a closed-loop eigenvalue sits on the unit circle); they are
//!   exact up to the bisection's tolerance.
//! - Phase margin: the smallest `|arg G|` where `|G| = 1`; the delay margin the smallest delay
//!   `arg G / ω` (arg in [0, 2π)) that turns a crossover into instability.
//! - Disk margin (symmetric, Seiler, Packard & Gahinet 2020): `α = 1 / max |S - 1/2|` over the
//!   unit circle, `S = 1/(1 - G)`; the loop tolerates any gain in
//!   `[(1 - α/2)/(1 + α/2), (1 + α/2)/(1 - α/2)]` and any phase within `±2 atan(α/2)`, at
//!   once.
//!
//! `G` is evaluated through the Hessenberg form of `A`, computed once, in `O(n²)` per
//! frequency.

use nalgebra::{Complex, DMatrix, DVector, Hessenberg};

/// The margins of one loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopMargins {
    /// The gain factor above 1 at which the loop goes unstable (`None`: none found, stable
    /// for every larger gain).
    pub gain_up: Option<f64>,
    /// The gain factor below 1 at which it goes unstable (`None`: stable down to 1e-6, the
    /// channel all but off).
    pub gain_down: Option<f64>,
    /// Phase margin, degrees (`None`: `|G|` never crosses 1).
    pub phase_deg: Option<f64>,
    /// The frequency of that crossover, rad/s.
    pub crossover_radps: Option<f64>,
    /// Delay margin, s (`None` without a crossover).
    pub delay_s: Option<f64>,
    /// Symmetric disk margin `α` (0: none).
    pub disk_alpha: f64,
}

impl LoopMargins {
    /// `gain_up` in dB (`+∞` when there is none).
    pub fn gain_up_db(&self) -> f64 {
        self.gain_up.map_or(f64::INFINITY, |k| 20.0 * k.log10())
    }
    /// `gain_down` in dB, negative (`-∞` when there is none).
    pub fn gain_down_db(&self) -> f64 {
        self.gain_down
            .map_or(f64::NEG_INFINITY, |k| 20.0 * k.log10())
    }
    /// The disk margin's gain range, as factors (the upper one `+∞` from `α ≥ 2`).
    pub fn disk_gain_range(&self) -> (f64, f64) {
        let h = 0.5 * self.disk_alpha;
        let lo = ((1.0 - h) / (1.0 + h)).max(0.0);
        let hi = if h >= 1.0 {
            f64::INFINITY
        } else {
            (1.0 + h) / (1.0 - h)
        };
        (lo, hi)
    }
    /// The disk margin's phase, degrees.
    pub fn disk_phase_deg(&self) -> f64 {
        (2.0 * (0.5 * self.disk_alpha).atan()).to_degrees()
    }
}

/// A single-input single-output discrete loop in Hessenberg form, with the scratch space of
/// its solves (reused: the margins take a few thousand of them).
struct Loop {
    h: DMatrix<f64>,
    b: DVector<f64>,
    c: DVector<f64>,
    m: Vec<Complex<f64>>,
    y: Vec<Complex<f64>>,
}

impl Loop {
    fn new(a: &DMatrix<f64>, b: &DVector<f64>, c: &DVector<f64>) -> Self {
        let (q, h) = Hessenberg::new(a.clone()).unpack();
        Self {
            b: q.transpose() * b,
            c: q.transpose() * c,
            h,
            m: Vec::new(),
            y: Vec::new(),
        }
    }

    /// `G(e^{jθ})`.
    fn at(&mut self, theta: f64) -> Complex<f64> {
        let z = Complex::from_polar(1.0, theta);
        let n = self.h.nrows();
        // (zI - H) y = b by Gaussian elimination with partial pivoting; H is upper
        // Hessenberg, so each column has one entry below the diagonal. Pivots are compared
        // by their squared modulus (the same order as the modulus, without a hypot).
        let h = &self.h;
        let (m, y) = (&mut self.m, &mut self.y);
        m.clear();
        m.extend((0..n * n).map(|k| {
            let (i, j) = (k / n, k % n);
            let e = Complex::new(-h[(i, j)], 0.0);
            if i == j {
                e + z
            } else {
                e
            }
        }));
        y.clear();
        y.extend(self.b.iter().map(|v| Complex::new(*v, 0.0)));
        for k in 0..n.saturating_sub(1) {
            if m[(k + 1) * n + k].norm_sqr() > m[k * n + k].norm_sqr() {
                for j in k..n {
                    m.swap(k * n + j, (k + 1) * n + j);
                }
                y.swap(k, k + 1);
            }
            let pivot = m[k * n + k];
            if pivot.norm_sqr() == 0.0 {
                return Complex::new(f64::INFINITY, 0.0);
            }
            let f = m[(k + 1) * n + k] / pivot;
            for j in k..n {
                let v = m[k * n + j];
                m[(k + 1) * n + j] -= f * v;
            }
            let v = y[k];
            y[k + 1] -= f * v;
        }
        for i in (0..n).rev() {
            let mut s = y[i];
            for j in i + 1..n {
                s -= m[i * n + j] * y[j];
            }
            let d = m[i * n + i];
            if d.norm_sqr() == 0.0 {
                return Complex::new(f64::INFINITY, 0.0);
            }
            y[i] = s / d;
        }
        y.iter().zip(self.c.iter()).map(|(yi, ci)| yi * *ci).sum()
    }
}

/// Frequencies of the search grid, as angles `θ = ωT` in (0, π]: log-spaced from
/// `1e-6 π`, about 500 per decade.
fn grid() -> Vec<f64> {
    const N: usize = 3000;
    (0..=N)
        .map(|i| std::f64::consts::PI * 10f64.powf(-6.0 * (1.0 - i as f64 / N as f64)))
        .collect()
}

/// The root of `f` between `a` and `b` (`f(a)`, `f(b)` of opposite signs), by bisection.
fn bisect(mut a: f64, mut b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
    let fa0 = f(a);
    for _ in 0..80 {
        let m = 0.5 * (a + b);
        if (f(m) > 0.0) == (fa0 > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The margins of the loop `v = k w`, `s⁺ = A s + b v`, `w = c s`, sampled every `period_s`,
/// whose nominal closed loop `A + b cᵀ` the caller has found stable.
pub fn loop_margins(
    a_open: &DMatrix<f64>,
    b: &DVector<f64>,
    c: &DVector<f64>,
    period_s: f64,
) -> LoopMargins {
    let mut l = Loop::new(a_open, b, c);
    let thetas = grid();
    let values: Vec<Complex<f64>> = thetas.iter().map(|t| l.at(*t)).collect();
    let (mut up, mut down): (Option<f64>, Option<f64>) = (None, None);
    let mut consider = |g: Complex<f64>| {
        if !(g.re.is_finite() && g.re != 0.0) {
            return;
        }
        let k = 1.0 / g.re;
        // Below 1e-6 (-120 dB) the crossing is the open loop's own marginal poles (the
        // position integrators at z = 1) seen at k → 0: the channel off, not a margin.
        if k > 1.0 {
            up = Some(up.map_or(k, |u| u.min(k)));
        } else if k > 1e-6 && k < 1.0 {
            down = Some(down.map_or(k, |d| d.max(k)));
        }
    };
    let mut phase: Option<(f64, f64)> = None;
    let mut delay: Option<f64> = None;
    let mut worst_s = 0.0_f64;
    // The grid point of the largest |S - 1/2| (the last of equals, in total order).
    let mut peak: Option<(usize, f64)> = None;
    for w in 0..thetas.len() {
        let (t1, g1) = (thetas[w], values[w]);
        let s = ((1.0 + g1) / (2.0 * (1.0 - g1))).norm();
        worst_s = worst_s.max(if s.is_finite() { s } else { f64::INFINITY });
        if peak.is_none_or(|(_, p)| s.total_cmp(&p) != std::cmp::Ordering::Less) {
            peak = Some((w, s));
        }
        if w == 0 {
            continue;
        }
        let (t0, g0) = (thetas[w - 1], values[w - 1]);
        if g0.im.is_finite() && g1.im.is_finite() && (g0.im > 0.0) != (g1.im > 0.0) {
            let t = bisect(t0, t1, |t| l.at(t).im);
            let g = l.at(t);
            // A jump through a pole changes the sign of Im G too; only a true zero counts.
            if g.im.abs() <= 1e-9 * g.norm().max(1e-300) {
                consider(g);
            }
        }
        let (m0, m1) = (g0.norm() - 1.0, g1.norm() - 1.0);
        if m0.is_finite() && m1.is_finite() && (m0 > 0.0) != (m1 > 0.0) {
            let t = bisect(t0, t1, |t| l.at(t).norm() - 1.0);
            let g = l.at(t);
            let arg = g.arg();
            let pm = arg.abs().to_degrees();
            let omega = t / period_s;
            if phase.is_none_or(|(p, _)| pm < p) {
                phase = Some((pm, omega));
            }
            let lag = arg.rem_euclid(2.0 * std::f64::consts::PI) / omega;
            delay = Some(delay.map_or(lag, |d| d.min(lag)));
        }
    }
    // At θ = 0 (where finite) and θ = π, G is real.
    consider(l.at(0.0));
    consider(values[thetas.len() - 1]);
    // Refine the disk margin's peak around the grid's largest |S - 1/2|.
    let mut s_of = |t: f64| {
        let g = l.at(t);
        ((1.0 + g) / (2.0 * (1.0 - g))).norm()
    };
    if worst_s.is_finite() {
        let best = peak.map_or(0, |(w, _)| w);
        let (mut a, mut b) = (
            thetas[best.saturating_sub(1)],
            thetas[(best + 1).min(thetas.len() - 1)],
        );
        let r = 0.5 * (5f64.sqrt() - 1.0);
        for _ in 0..60 {
            let (x1, x2) = (b - r * (b - a), a + r * (b - a));
            if s_of(x1) > s_of(x2) {
                b = x2;
            } else {
                a = x1;
            }
        }
        worst_s = worst_s.max(s_of(0.5 * (a + b)));
    }
    LoopMargins {
        gain_up: up,
        gain_down: down,
        phase_deg: phase.map(|(p, _)| p),
        crossover_radps: phase.map(|(_, w)| w),
        delay_s: delay,
        disk_alpha: if worst_s.is_finite() && worst_s > 0.0 {
            1.0 / worst_s
        } else {
            0.0
        },
    }
}
