//! Minimum-snap piecewise polynomials through waypoints (Mellinger and Kumar 2011), solved in
//! closed form as the unconstrained problem of Richter, Bry and Roy (2013): each segment's
//! polynomial is fixed by its end derivatives, the derivatives a waypoint shares with its
//! neighbours are the unknowns, and the snap cost is a quadratic in them whose minimum is one
//! symmetric positive definite solve per axis.

use super::error::TrajectoryError;
use super::flat::FlatOutput;
use nalgebra::{DMatrix, DVector, Vector3};

/// The most waypoints a trajectory may have. The solve is dense: the cost matrix of every
/// waypoint's K = (order + 1) / 2 derivatives and its free block, (K - 1) per interior
/// waypoint, so 200 waypoints of order 11 hold 1,200² and 995² numbers (20 MB), and take
/// milliseconds.
pub const MAX_WAYPOINTS: usize = 200;

/// The polynomial orders a trajectory may have: odd (each segment is fixed by the same number
/// of derivatives at both ends), from 7 (the least that minimises snap) to 11.
pub const ORDERS: [usize; 3] = [7, 9, 11];

/// The derivative whose square the trajectory minimises: snap.
const COST_DERIVATIVE: usize = 4;

/// How the waypoints are timed.
#[derive(Debug, Clone, PartialEq)]
pub enum Timing {
    /// The time at each waypoint, s: the first 0 (or any start), strictly increasing.
    Times(Vec<f64>),
    /// An average speed, m/s: each segment takes its straight-line length over the speed
    /// (RotorPy's `v_avg` allocation).
    Speed(f64),
}

/// A minimum-snap trajectory: one polynomial per segment and axis (x, y, z and yaw), at rest
/// (zero velocity, acceleration, jerk and, from order 9, snap) at both ends, continuous to
/// snap (to the order's `(order + 1) / 2 - 1`-th derivative by construction, to the
/// `order - 1`-th at the optimum) at every interior waypoint. Before its start and after its
/// end it holds the first and last waypoint.
#[derive(Debug, Clone, PartialEq)]
pub struct MinSnap {
    order: usize,
    /// The time at each waypoint, s.
    knots_s: Vec<f64>,
    /// Per segment, per axis (x, y, z, yaw), per derivative k (0 to 4): the coefficients of
    /// the segment's polynomial in its normalised time `τ = (t - t_i) / T_i` (lowest power
    /// first) made into those of the k-th
    /// derivative in real time as a polynomial in τ, `T⁻ᵏ c_j j!/(j-k)!` for the power j - k,
    /// so that a sample is Horner's rule alone. Fixed-size, zero beyond `order + 1 - k`, the
    /// four axes side by side in each coefficient (one Horner step for all four, in SIMD
    /// lanes where the compiler has them; each lane's arithmetic is the axis's own).
    derivatives: Vec<Table>,
}

/// The most coefficients a segment's polynomial has (order 11).
const MAX_COEFFS: usize = 12;

/// One segment: per derivative 0 to 4, per coefficient, the four axes (x, y, z, yaw).
type Table = [[[f64; 4]; MAX_COEFFS]; 5];

fn factorial_ratio(j: usize, k: usize) -> f64 {
    // j! / (j - k)!, 0 when k > j.
    if k > j {
        return 0.0;
    }
    ((j - k + 1)..=j).map(|x| x as f64).product()
}

/// The end-derivative map of one segment of duration `t_s`: `d = A c`, with `d` the first K
/// derivatives (real time) at its start, then at its end, and `c` the coefficients in τ.
fn end_map(order: usize, t_s: f64) -> DMatrix<f64> {
    let n = order + 1;
    let k_ends = n / 2;
    let mut a = DMatrix::zeros(n, n);
    for k in 0..k_ends {
        let scale = t_s.powi(-(k as i32));
        a[(k, k)] = factorial_ratio(k, k) * scale;
        for j in k..n {
            a[(k_ends + k, j)] = factorial_ratio(j, k) * scale;
        }
    }
    a
}

/// The snap cost of one segment in its coefficients: `∫ (p⁗(t))² dt = cᵀ Q c`, with
/// `Q_jk = T⁻⁷ (j!/(j-4)!) (k!/(k-4)!) / (j + k - 7)` for j, k >= 4.
fn cost_matrix(order: usize, t_s: f64) -> DMatrix<f64> {
    let n = order + 1;
    let r = COST_DERIVATIVE;
    let scale = t_s.powi(1 - 2 * r as i32);
    DMatrix::from_fn(n, n, |j, k| {
        if j < r || k < r {
            0.0
        } else {
            scale * factorial_ratio(j, r) * factorial_ratio(k, r) / (j + k + 1 - 2 * r) as f64
        }
    })
}

impl MinSnap {
    /// Through `waypoints_m` (earth frame), with a heading at each waypoint (`yaw_rad`, default
    /// 0), timed by `timing`, of polynomial order `order` (one of [`ORDERS`]; 7 minimises snap
    /// with the fewest coefficients).
    pub fn new(
        waypoints_m: &[Vector3<f64>],
        yaw_rad: Option<&[f64]>,
        timing: &Timing,
        order: usize,
    ) -> Result<Self, TrajectoryError> {
        let invalid = |field: &str, problem: String| TrajectoryError::Invalid {
            field: field.to_string(),
            problem,
        };
        if !ORDERS.contains(&order) {
            return Err(invalid(
                "order",
                format!(
                    "must be one of {ORDERS:?} (odd, at least 7 to minimise snap), got {order}"
                ),
            ));
        }
        let n = waypoints_m.len();
        if !(2..=MAX_WAYPOINTS).contains(&n) {
            return Err(invalid(
                "waypoints_m",
                format!("needs 2 to {MAX_WAYPOINTS} waypoints, got {n}"),
            ));
        }
        if let Some(i) = waypoints_m
            .iter()
            .position(|w| !w.iter().all(|x| x.is_finite()))
        {
            return Err(invalid(
                &format!("waypoints_m[{i}]"),
                "must be three finite numbers, m".into(),
            ));
        }
        let yaw: Vec<f64> = match yaw_rad {
            None => vec![0.0; n],
            Some(y) if y.len() != n => {
                return Err(invalid(
                    "yaw_rad",
                    format!("needs one heading per waypoint ({n}), got {}", y.len()),
                ))
            }
            Some(y) => {
                if let Some(i) = y.iter().position(|x| !x.is_finite()) {
                    return Err(invalid(&format!("yaw_rad[{i}]"), "must be finite".into()));
                }
                y.to_vec()
            }
        };
        let knots_s = match timing {
            Timing::Times(t) => {
                if t.len() != n {
                    return Err(invalid(
                        "times_s",
                        format!("needs one time per waypoint ({n}), got {}", t.len()),
                    ));
                }
                if let Some(i) = t.iter().position(|x| !x.is_finite()) {
                    return Err(invalid(&format!("times_s[{i}]"), "must be finite".into()));
                }
                if let Some(i) = (1..n).find(|&i| t[i] <= t[i - 1]) {
                    return Err(invalid(
                        &format!("times_s[{i}]"),
                        format!(
                            "must be after times_s[{}] ({} s), got {} s: the times must increase",
                            i - 1,
                            t[i - 1],
                            t[i]
                        ),
                    ));
                }
                t.clone()
            }
            Timing::Speed(v) => {
                if !(v.is_finite() && *v > 0.0) {
                    return Err(invalid(
                        "speed_mps",
                        format!("must be a finite number > 0 m/s, got {v}"),
                    ));
                }
                let mut t = vec![0.0];
                for i in 1..n {
                    let d = (waypoints_m[i] - waypoints_m[i - 1]).norm();
                    if d == 0.0 {
                        return Err(invalid(
                            &format!("waypoints_m[{i}]"),
                            format!(
                                "repeats waypoints_m[{}]: at a speed there is no time between them; give times_s, or leave the repeat out",
                                i - 1
                            ),
                        ));
                    }
                    t.push(t[i - 1] + d / v);
                }
                t
            }
        };
        let durations: Vec<f64> = knots_s.windows(2).map(|w| w[1] - w[0]).collect();
        let axes: [Vec<f64>; 4] = [
            waypoints_m.iter().map(|w| w.x).collect(),
            waypoints_m.iter().map(|w| w.y).collect(),
            waypoints_m.iter().map(|w| w.z).collect(),
            yaw,
        ];
        let mut coefficients = vec![[vec![], vec![], vec![], vec![]]; n - 1];
        for (axis, points) in axes.iter().enumerate() {
            let per_segment = solve_axis(points, &durations, order).ok_or_else(|| {
                invalid(
                    "times_s",
                    "the segment times make the problem singular: are they far apart in scale?"
                        .into(),
                )
            })?;
            for (segment, c) in per_segment.into_iter().enumerate() {
                coefficients[segment][axis] = c;
            }
        }
        let derivatives = coefficients
            .iter()
            .zip(&durations)
            .map(|(axes, &dt)| {
                let mut table: Table = [[[0.0; 4]; MAX_COEFFS]; 5];
                for (k, rows) in table.iter_mut().enumerate() {
                    let scale = dt.powi(-(k as i32));
                    for (axis, c) in axes.iter().enumerate() {
                        for j in k..c.len().min(MAX_COEFFS) {
                            rows[j - k][axis] = c[j] * factorial_ratio(j, k) * scale;
                        }
                    }
                }
                table
            })
            .collect();
        Ok(Self {
            order,
            knots_s,
            derivatives,
        })
    }

    /// The polynomial order.
    pub fn order(&self) -> usize {
        self.order
    }

    /// The time at each waypoint, s.
    pub fn knots_s(&self) -> &[f64] {
        &self.knots_s
    }

    /// When it starts, s.
    pub fn start_s(&self) -> f64 {
        self.knots_s[0]
    }

    /// When it ends, s.
    pub fn end_s(&self) -> f64 {
        self.knots_s[self.knots_s.len() - 1]
    }

    /// The position, its derivatives to snap, and the heading with its first two derivatives
    /// at `t_s` (held at the ends outside the trajectory's span).
    pub fn sample(&self, t_s: f64) -> FlatOutput {
        let t = t_s.clamp(self.start_s(), self.end_s());
        // The segment: the last whose start is at or before t.
        let i = self.knots_s[1..].partition_point(|k| *k < t);
        let i = i.min(self.derivatives.len() - 1);
        let (t0, dt) = (self.knots_s[i], self.knots_s[i + 1] - self.knots_s[i]);
        let tau = (t - t0) / dt;
        let n = self.order + 1;
        let table = &self.derivatives[i];
        // The k-th derivative in real time of the four axes, its table's polynomial in τ by
        // Horner.
        let eval = |k: usize| -> [f64; 4] {
            let mut acc = [0.0; 4];
            for c in table[k][..(n - k).min(MAX_COEFFS)].iter().rev() {
                for (a, c) in acc.iter_mut().zip(c) {
                    *a = *a * tau + c;
                }
            }
            acc
        };
        let outside = t_s < self.start_s() || t_s > self.end_s();
        let d = |k: usize| if outside { [0.0; 4] } else { eval(k) };
        let xyz = |a: [f64; 4]| Vector3::new(a[0], a[1], a[2]);
        let (p, v, a) = (eval(0), d(1), d(2));
        FlatOutput {
            position_m: xyz(p),
            velocity_mps: xyz(v),
            acceleration_mps2: xyz(a),
            jerk_mps3: xyz(d(3)),
            snap_mps4: xyz(d(4)),
            yaw_rad: p[3],
            yaw_rate_radps: v[3],
            yaw_accel_radps2: a[3],
        }
    }
}

/// One axis: the coefficients (in τ) of each segment through `points`, at rest at both ends.
/// The unknowns are the derivatives 1..K of every interior waypoint (position is given);
/// `None` when the reduced cost matrix is not positive definite.
fn solve_axis(points: &[f64], durations: &[f64], order: usize) -> Option<Vec<Vec<f64>>> {
    let n_coeffs = order + 1;
    let k_ends = n_coeffs / 2;
    let segments = durations.len();
    let knots = segments + 1;
    // The derivative vector of all knots: knot i's derivative k at i K + k.
    let dim = knots * k_ends;
    let mut cost = DMatrix::<f64>::zeros(dim, dim);
    // At most MAX_WAYPOINTS - 1 segments (checked by `new`).
    let mut inverse_maps = Vec::with_capacity(segments);
    for (s, &t) in durations.iter().enumerate() {
        let a_inv = end_map(order, t).try_inverse()?;
        let q = cost_matrix(order, t);
        let r = a_inv.transpose() * q * &a_inv;
        // The segment's end derivatives are knot s's then knot s + 1's, consecutive.
        let base = s * k_ends;
        let mut block = cost.view_mut((base, base), (n_coeffs, n_coeffs));
        block += &r;
        inverse_maps.push(a_inv);
    }
    // Fixed: every derivative of the end knots (position, then rest), the interior positions.
    let fixed = |idx: usize| {
        let (knot, k) = (idx / k_ends, idx % k_ends);
        knot == 0 || knot == knots - 1 || k == 0
    };
    let mut values = DVector::<f64>::zeros(dim);
    for (knot, p) in points.iter().enumerate() {
        values[knot * k_ends] = *p;
    }
    let free: Vec<usize> = (0..dim).filter(|i| !fixed(*i)).collect();
    let given: Vec<usize> = (0..dim).filter(|i| fixed(*i)).collect();
    if !free.is_empty() {
        let r_ff = DMatrix::from_fn(free.len(), free.len(), |a, b| cost[(free[a], free[b])]);
        let r_fg = DMatrix::from_fn(free.len(), given.len(), |a, b| cost[(free[a], given[b])]);
        let d_g = DVector::from_fn(given.len(), |a, _| values[given[a]]);
        let d_f = r_ff.cholesky()?.solve(&(-(r_fg * d_g)));
        for (a, &i) in free.iter().enumerate() {
            values[i] = d_f[a];
        }
    }
    Some(
        inverse_maps
            .iter()
            .enumerate()
            .map(|(s, a_inv)| {
                let d = values.rows(s * k_ends, n_coeffs);
                (a_inv * d).iter().copied().collect()
            })
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The end map's inverse reproduces a polynomial's coefficients from its end derivatives,
    /// and the cost matrix integrates snap² (checked on p = t⁴, whose snap is 24: 576 T).
    #[test]
    fn the_end_map_and_the_cost_matrix_are_those_of_the_polynomial() {
        let t = 1.7;
        let a = end_map(7, t);
        // p(t) = 2 + 3 t - t³ in real time is, in τ = t / T: 2 + 3 T τ - T³ τ³.
        let c = DVector::from_vec(vec![2.0, 3.0 * t, 0.0, -t * t * t, 0.0, 0.0, 0.0, 0.0]);
        let d = &a * &c;
        let want = [
            2.0,
            3.0,
            0.0,
            -6.0,
            2.0 + 3.0 * t - t.powi(3),
            3.0 - 3.0 * t * t,
            -6.0 * t,
            -6.0,
        ];
        for (got, want) in d.iter().zip(want) {
            assert!((got - want).abs() < 1e-12 * (1.0 + want.abs()), "{d}");
        }
        let mut quartic = DVector::zeros(8);
        quartic[4] = t.powi(4); // t⁴ = T⁴ τ⁴
        let cost = (quartic.transpose() * cost_matrix(7, t) * &quartic)[(0, 0)];
        assert!((cost - 576.0 * t).abs() < 1e-9 * 576.0 * t, "{cost}");
    }
}
