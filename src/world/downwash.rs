//! gym-pybullet-drones' downwash: the push of a vehicle's wake on a vehicle below it.
//!
//! `BaseAviary._downwash` (`Physics.PYB_DW`), for vehicle j under vehicle i (Δz = z_i − z_j > 0,
//! horizontal distance Δxy < 10 m): a force −α·exp(−½(Δxy/β)²) along j's body z at its centre
//! of mass, with α = c1·(r_prop/(4 Δz))² and β = c2·Δz + c3, summed over every such i. c1..c3
//! are the airframe's `dw_coeff_1..3` and r_prop its `prop_radius` (gym-pybullet-drones'
//! `<properties>`). It is an empirical fit to the Crazyflie's wake ("Learning to Fly", Panerati
//! et al. 2021), not a flow model: it has no wake transport delay, no dependence on the upper
//! vehicle's thrust, and no torque. Where the vehicles have different airframes, the wake is
//! the upper vehicle's, so its coefficients are the ones used.
//!
//! **The near limit.** α grows as 1/Δz²: two vehicles at one altitude, whose Δz is a
//! rounding error of their controllers, would push each other with thousands of newtons
//! (2,300 N at Δz = 1 µm and Δxy = 0.77 m for the cf2x, against its 0.26 N weight).
//! gym-pybullet-drones applies the fit at any Δz > 0; quadsim leaves the push out below
//! [`DOWNWASH_MIN_DZ_M`] (0.1 m, three cf2x body heights), where the vehicles are beside
//! each other rather than one in the other's wake, and where the fit, made on vehicles
//! stacked farther apart, has no data.
//!
//! **The zero-width limit.** For the cf2x (c2 = 0.16, c3 = −0.11) β is 0 at
//! Δz = −c3/c2 = 0.6875 m, where the formula is 0/0 on the axis. It is taken as its limit as
//! β → 0: α directly below (Δxy = 0), 0 anywhere else. Below that height β is negative; only β²
//! enters, so the wake is as wide as |β|.

use crate::airframe::Airframe;
use crate::forces::BodyWrench;
use nalgebra::Vector3;

/// Vehicles farther apart than this horizontally do not feel each other's wake, m
/// (gym-pybullet-drones' cut-off).
pub const DOWNWASH_RANGE_M: f64 = 10.0;

/// The smallest height difference at which the wake pushes, m: below it the push is left
/// out (see the module's "near limit").
pub const DOWNWASH_MIN_DZ_M: f64 = 0.1;

/// One airframe's downwash coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Downwash {
    /// `dw_coeff_1`, `dw_coeff_2` (1/m·m = 1), `dw_coeff_3` (m): c1 in N, c2 dimensionless,
    /// c3 in m.
    pub coefficients: [f64; 3],
    /// `prop_radius`, m.
    pub prop_radius_m: f64,
}

impl Downwash {
    /// The coefficients of `airframe`, when it has gym-pybullet-drones' `<properties>`.
    pub fn of(airframe: &Airframe) -> Option<Self> {
        airframe.gym.as_ref().map(|g| Self {
            coefficients: g.dw_coeff,
            prop_radius_m: g.prop_radius_m,
        })
    }

    /// The push of this airframe's wake on a vehicle `dz_m` below its centre of mass and
    /// `dxy_m` beside it, N, along the lower vehicle's body −z (0 when the vehicle is not
    /// at least [`DOWNWASH_MIN_DZ_M`] below, or is beyond [`DOWNWASH_RANGE_M`]).
    pub fn force_n(&self, dz_m: f64, dxy_m: f64) -> f64 {
        if !(dz_m >= DOWNWASH_MIN_DZ_M && dxy_m < DOWNWASH_RANGE_M) {
            return 0.0;
        }
        let [c1, c2, c3] = self.coefficients;
        let alpha = c1 * (self.prop_radius_m / (4.0 * dz_m)).powi(2);
        let beta = c2 * dz_m + c3;
        if beta == 0.0 {
            // The limit of exp(−½(Δxy/β)²) as β → 0.
            return if dxy_m == 0.0 { alpha } else { 0.0 };
        }
        alpha * (-0.5 * (dxy_m / beta).powi(2)).exp()
    }

    /// The height difference at which the wake has zero width (β = 0), m: −c3/c2, when it
    /// is positive.
    pub fn zero_width_dz_m(&self) -> Option<f64> {
        let [_, c2, c3] = self.coefficients;
        let dz = -c3 / c2;
        (dz.is_finite() && dz > 0.0).then_some(dz)
    }
}

/// Beyond this many wake widths |β| to the side, exp(−½(Δxy/β)²) is exactly 0 in f64
/// (exp(−748.8) underflows), so the pair adds exactly nothing and need not be evaluated.
const WAKE_WIDTHS_TO_ZERO: f64 = 38.7;

/// The horizontal distance within which `upper`'s wake can push at height difference `dz_m`,
/// m: [`DOWNWASH_RANGE_M`], or less where the wake's Gaussian is exactly 0 beyond.
fn wake_reach_m(upper: &Downwash, dz_m: f64) -> f64 {
    let [_, c2, c3] = upper.coefficients;
    (WAKE_WIDTHS_TO_ZERO * (c2 * dz_m + c3).abs()).min(DOWNWASH_RANGE_M)
}

/// The downwash push on each vehicle at `positions` from every other vehicle above it within
/// [`DOWNWASH_RANGE_M`] horizontally, each upper vehicle with its own `coefficients`: the
/// sum over every such pair, in vehicle order, bit for bit, but at the cost of the pairs
/// within reach. The vehicles go into square cells as wide as the farthest reach any pair of
/// the world's height range can have, and a vehicle looks for the vehicles above it in its
/// own and the eight neighbouring cells only; a pair farther apart than the upper wake's
/// reach at their height difference adds exactly 0 and is skipped.
pub(super) fn downwash_pushes(
    positions: &[Vector3<f64>],
    coefficients: &[Downwash],
) -> Vec<Option<BodyWrench>> {
    let n = positions.len();
    let (z_lo, z_hi) = positions
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.z), hi.max(p.z))
        });
    // |β| is largest at one end of the heights' range (it is affine in Δz).
    let cell_m = coefficients
        .iter()
        .map(|c| wake_reach_m(c, 0.0).max(wake_reach_m(c, (z_hi - z_lo).max(0.0))))
        .fold(0.0, f64::max)
        .max(1e-6);
    let cell = |p: &Vector3<f64>| {
        // Clamped so that a vehicle far out cannot overflow the cell index.
        let c = |v: f64| (v / cell_m).floor().clamp(-1e15, 1e15) as i64;
        (c(p.x), c(p.y))
    };
    let mut by_cell: Vec<((i64, i64), usize)> = positions.iter().map(cell).zip(0..n).collect();
    by_cell.sort_unstable();
    let mut near: Vec<usize> = Vec::new();
    positions
        .iter()
        .enumerate()
        .map(|(j, pj)| {
            let (cx, cy) = cell(pj);
            near.clear();
            for x in cx.saturating_sub(1)..=cx.saturating_add(1) {
                let from = by_cell.partition_point(|(c, _)| *c < (x, cy.saturating_sub(1)));
                let to = by_cell.partition_point(|(c, _)| *c <= (x, cy.saturating_add(1)));
                near.extend(by_cell[from..to].iter().map(|(_, i)| *i).filter(|i| {
                    let pi = positions[*i];
                    let dz = pi.z - pj.z;
                    *i != j
                        && dz > 0.0
                        && (pi.x - pj.x).hypot(pi.y - pj.y) < wake_reach_m(&coefficients[*i], dz)
                }));
            }
            if near.is_empty() {
                return None;
            }
            // In vehicle order, so that the sum is the same whatever the world's layout.
            near.sort_unstable();
            let push_n: f64 = near
                .iter()
                .map(|i| {
                    let pi = positions[*i];
                    coefficients[*i].force_n(pi.z - pj.z, (pi.x - pj.x).hypot(pi.y - pj.y))
                })
                .fold(0.0, |sum, f| sum + f);
            Some(BodyWrench {
                force_body_n: Vector3::new(0.0, 0.0, -push_n),
                torque_body_nm: Vector3::zeros(),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// cf2x.urdf's values.
    const CF2X: Downwash = Downwash {
        coefficients: [2267.18, 0.16, -0.11],
        prop_radius_m: 2.31348e-2,
    };

    #[test]
    fn the_push_is_gym_pybullet_drones_formula_and_its_zero_width_limit() {
        // BaseAviary._downwash at Δz = 0.5 m, Δxy = 0.01 m, worked by hand:
        // α = 2267.18 (0.0231348 / 2)² = 0.303359 N, β = 0.16·0.5 − 0.11 = −0.03 m,
        // exp(−½ (0.01/0.03)²) = 0.945959: 0.286966 N.
        let f = CF2X.force_n(0.5, 0.01);
        let alpha = 2267.18 * (0.0231348f64 / 2.0).powi(2);
        assert!((alpha - 0.303359).abs() < 1e-6, "{alpha}");
        assert!(
            (f - alpha * (-0.5f64 * (1.0 / 9.0)).exp()).abs() < 1e-15,
            "{f}"
        );
        assert!((f - 0.286966).abs() < 1e-6, "{f}");
        // Not below, or beyond 10 m: nothing.
        assert_eq!(CF2X.force_n(0.0, 0.0), 0.0);
        // Beside rather than below: GPD's formula gives 2,300 N at Δz = 1 µm, Δxy = 0.765 m
        // (α = 7.6e13 N, exp(−½(0.765/0.11)²) = 3e-11); quadsim gives nothing below 0.1 m,
        // and GPD's value from there on.
        assert_eq!(CF2X.force_n(1e-6, 0.765), 0.0);
        assert_eq!(CF2X.force_n(0.0999, 0.0), 0.0);
        let at = 2267.18 * (2.31348e-2f64 / 0.4).powi(2);
        assert!((CF2X.force_n(0.1, 0.0) / at - 1.0).abs() < 1e-12);
        assert_eq!(CF2X.force_n(-0.5, 0.0), 0.0);
        assert_eq!(CF2X.force_n(0.5, 10.0), 0.0);
        // β = 0 at Δz = 0.11 / 0.16 = 0.6875 m: α on the axis, 0 beside it, and the
        // formula's values approach both from either side.
        let dz0 = CF2X.zero_width_dz_m().expect("cf2x has one");
        assert!((dz0 - 0.6875).abs() < 1e-15, "{dz0}");
        let alpha0 = 2267.18 * (0.0231348f64 / (4.0 * dz0)).powi(2);
        assert_eq!(CF2X.force_n(dz0, 0.0), alpha0);
        assert_eq!(CF2X.force_n(dz0, 1e-3), 0.0);
        for side in [-1e-9, 1e-9] {
            // Within 1e-9 m of the limit height the wake is 1.6e-10 m wide: 1e-6 m beside
            // the axis it is gone, on the axis it is α to 1e-8 relative.
            let on_axis = CF2X.force_n(dz0 + side, 0.0);
            assert!((on_axis / alpha0 - 1.0).abs() < 1e-8, "{on_axis}");
            assert!(CF2X.force_n(dz0 + side, 1e-6) < 1e-300);
        }
    }

    #[test]
    fn the_downwash_in_cells_is_every_pairs_sum_bit_for_bit() {
        // 500 vehicles scattered over 60 m x 40 m and 3 m of height (a fixed pseudo-random
        // pattern), some exactly 10 m apart in x, at the edge of the range, and 25 stacks of
        // four 1 cm to the side of one another: the cells must find every pair that testing
        // all N² finds with a push that is not exactly 0, and sum in the same order. A pair
        // they skip adds exactly 0 (+0 to a sum of non-negative terms), so the pushes must
        // be equal bit for bit, a vehicle with none counting as 0.
        let cf2x = Downwash {
            coefficients: [2267.18, 0.16, -0.11],
            prop_radius_m: 2.31348e-2,
        };
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let positions: Vec<Vector3<f64>> = (0..600)
            .map(|i| {
                if i >= 500 {
                    let (stack, level) = ((i - 500) / 4, (i - 500) % 4);
                    return Vector3::new(
                        3.0 * stack as f64 + 0.01 * level as f64,
                        20.0,
                        1.0 + 0.3 * level as f64,
                    );
                }
                let x = if i % 50 == 0 {
                    10.0 * (i / 50) as f64
                } else {
                    60.0 * next()
                };
                Vector3::new(x, 40.0 * next(), 1.0 + 3.0 * next())
            })
            .collect();
        let coefficients = vec![cf2x; positions.len()];
        let cells = downwash_pushes(&positions, &coefficients);
        let (mut pairs, mut pushed) = (0, 0);
        for (j, pj) in positions.iter().enumerate() {
            let mut sum = 0.0;
            for (i, pi) in positions.iter().enumerate() {
                let (dz, dxy) = (pi.z - pj.z, (pi.x - pj.x).hypot(pi.y - pj.y));
                if i != j && dz > 0.0 && dxy < DOWNWASH_RANGE_M {
                    sum += cf2x.force_n(dz, dxy);
                    pairs += 1;
                }
            }
            let got = cells[j].map_or(0.0, |w| -w.force_body_n.z);
            assert_eq!(got.to_bits(), sum.to_bits(), "vehicle {j}: {got} vs {sum}");
            pushed += usize::from(sum > 0.0);
        }
        // Pairs in range, and vehicles truly pushed (the 75 lower ones of the stacks, and
        // any of the scattered that happen to be in a wake): a test of vehicles out of each
        // other's range, or of none in a wake, would prove nothing.
        assert!(
            pairs > 10_000 && pushed >= 75,
            "{pairs} pairs, {pushed} pushed"
        );
    }
}
