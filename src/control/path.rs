//! Trajectory references: a straight segment at a given speed, a circle and a figure-8
//! (lemniscate of Gerono), each giving position, velocity and acceleration at any time, so
//! that a controller can feed the motion forward.

use nalgebra::Vector3;
use std::f64::consts::TAU;

/// A path to follow, from `start_s` on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReferencePath {
    /// From `from_m` to `to_m` in a straight line at `speed_mps`, then holding `to_m`.
    Line {
        /// Start, earth frame, m.
        from_m: Vector3<f64>,
        /// End, earth frame, m.
        to_m: Vector3<f64>,
        /// Speed along the line, m/s.
        speed_mps: f64,
        /// When it starts, s.
        start_s: f64,
    },
    /// A horizontal circle of `radius_m` about `center_m` (whose z is the altitude), counter-
    /// clockwise seen from above, starting at the center plus `radius_m` along x, one lap
    /// every `period_s`, for `laps` laps, then holding the start point.
    Circle {
        /// Centre and altitude, m.
        center_m: Vector3<f64>,
        /// Radius, m.
        radius_m: f64,
        /// Time per lap, s.
        period_s: f64,
        /// Laps.
        laps: f64,
        /// When it starts, s.
        start_s: f64,
    },
    /// The figure-8 `x = R sin ωt`, `y = (R/2) sin 2ωt` about `center_m` (lemniscate of
    /// Gerono: width 2R along x, height R along y), starting and ending at the center, one lap
    /// every `period_s` (ω = 2π / period), for `laps` laps, then holding the center.
    Figure8 {
        /// Centre and altitude, m.
        center_m: Vector3<f64>,
        /// Half-width along x, m.
        radius_m: f64,
        /// Time per lap, s.
        period_s: f64,
        /// Laps.
        laps: f64,
        /// When it starts, s.
        start_s: f64,
    },
}

/// Where a path is at one time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Position, earth frame, m.
    pub position_m: Vector3<f64>,
    /// Velocity, earth frame, m/s.
    pub velocity_mps: Vector3<f64>,
    /// Acceleration, earth frame, m/s².
    pub acceleration_mps2: Vector3<f64>,
}

impl ReferencePath {
    /// When the path starts, s.
    pub fn start_s(&self) -> f64 {
        match self {
            ReferencePath::Line { start_s, .. }
            | ReferencePath::Circle { start_s, .. }
            | ReferencePath::Figure8 { start_s, .. } => *start_s,
        }
    }

    /// How long it moves, s.
    pub fn duration_s(&self) -> f64 {
        match self {
            ReferencePath::Line {
                from_m,
                to_m,
                speed_mps,
                ..
            } => (to_m - from_m).norm() / speed_mps,
            ReferencePath::Circle { period_s, laps, .. }
            | ReferencePath::Figure8 { period_s, laps, .. } => period_s * laps,
        }
    }

    /// The path at `t_s` (`None` before it starts; its end point, at rest, after it ends).
    pub fn at(&self, t_s: f64) -> Option<PathPoint> {
        let t = (t_s - self.start_s()).min(self.duration_s());
        if t < 0.0 {
            return None;
        }
        let moving = t_s - self.start_s() < self.duration_s();
        let zero = Vector3::zeros();
        Some(match *self {
            ReferencePath::Line {
                from_m,
                to_m,
                speed_mps,
                ..
            } => {
                let d = to_m - from_m;
                let length = d.norm();
                let dir = if length > 0.0 { d / length } else { zero };
                PathPoint {
                    position_m: from_m + dir * (speed_mps * t).min(length),
                    velocity_mps: if moving { dir * speed_mps } else { zero },
                    acceleration_mps2: zero,
                }
            }
            ReferencePath::Circle {
                center_m,
                radius_m: r,
                period_s,
                ..
            } => {
                let w = TAU / period_s;
                let (s, c) = (w * t).sin_cos();
                let k = if moving { 1.0 } else { 0.0 };
                PathPoint {
                    position_m: center_m + Vector3::new(r * c, r * s, 0.0),
                    velocity_mps: Vector3::new(-r * w * s, r * w * c, 0.0) * k,
                    acceleration_mps2: Vector3::new(-r * w * w * c, -r * w * w * s, 0.0) * k,
                }
            }
            ReferencePath::Figure8 {
                center_m,
                radius_m: r,
                period_s,
                ..
            } => {
                let w = TAU / period_s;
                let (s1, c1) = (w * t).sin_cos();
                let (s2, c2) = (2.0 * w * t).sin_cos();
                let k = if moving { 1.0 } else { 0.0 };
                PathPoint {
                    position_m: center_m + Vector3::new(r * s1, 0.5 * r * s2, 0.0),
                    velocity_mps: Vector3::new(r * w * c1, r * w * c2, 0.0) * k,
                    acceleration_mps2: Vector3::new(-r * w * w * s1, -2.0 * r * w * w * s2, 0.0)
                        * k,
                }
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn velocity_and_acceleration_are_the_derivatives_of_position() {
        // Central differences with h = 1e-4 s: error h²/6 |x'''| ≈ 1e-9 for these paths.
        let paths = [
            ReferencePath::Circle {
                center_m: Vector3::new(1.0, 2.0, 10.0),
                radius_m: 1.5,
                period_s: 8.0,
                laps: 3.0,
                start_s: 1.0,
            },
            ReferencePath::Figure8 {
                center_m: Vector3::new(0.0, 0.0, 10.0),
                radius_m: 1.5,
                period_s: 8.0,
                laps: 3.0,
                start_s: 1.0,
            },
        ];
        let h = 1e-4;
        // The largest error of the differences against the path's own derivatives.
        let errors = |p: &ReferencePath, t: f64| -> Option<(f64, f64)> {
            let (a, b, c) = (p.at(t - h)?, p.at(t)?, p.at(t + h)?);
            let v = (c.position_m - a.position_m) / (2.0 * h);
            let acc = (c.velocity_mps - a.velocity_mps) / (2.0 * h);
            Some((
                (v - b.velocity_mps).amax(),
                (acc - b.acceleration_mps2).amax(),
            ))
        };
        for p in paths {
            for t in [1.5, 3.3, 7.9, 20.0] {
                let e = errors(&p, t);
                assert!(
                    e.is_some_and(|(ev, ea)| ev < 1e-7 && ea < 1e-6),
                    "{p:?} at {t}: {e:?}"
                );
            }
            assert!(p.at(0.5).is_none(), "not before it starts");
        }
        let line = ReferencePath::Line {
            from_m: Vector3::new(0.0, 0.0, 10.0),
            to_m: Vector3::new(3.0, 4.0, 10.0),
            speed_mps: 1.0,
            start_s: 0.0,
        };
        let mid = line.at(2.5);
        assert!(mid.is_some_and(|m| {
            (m.position_m - Vector3::new(1.5, 2.0, 10.0)).norm() < 1e-12
                && (m.velocity_mps.norm() - 1.0).abs() < 1e-12
        }));
        let end = line.at(9.0);
        assert_eq!(
            end.map(|e| (e.position_m, e.velocity_mps)),
            Some((Vector3::new(3.0, 4.0, 10.0), Vector3::zeros())),
            "holds the end, at rest"
        );
    }
}
