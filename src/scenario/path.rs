//! The `[controller.path]` table: a line, circle or figure-8 for the controller to follow,
//! turned into a [`ReferencePath`].

use super::de::{exactly, exactly_opt};
use crate::control::ReferencePath;
use nalgebra::Vector3;
use serde::Deserialize;

/// The `[controller.path]` table, by `shape`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum PathSpec {
    /// A straight segment at a given speed.
    Line(LineSpec),
    /// A horizontal circle.
    Circle(LoopSpec),
    /// A figure-8 (lemniscate of Gerono), width 2 radius_m along x.
    Figure8(LoopSpec),
}

/// `shape = "line"`: from the reference position at `start_s` to `to_m`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// When it starts, s.
    pub start_s: f64,
    /// End point, earth frame, m.
    #[serde(deserialize_with = "exactly")]
    pub to_m: [f64; 3],
    /// Speed, m/s.
    pub speed_mps: f64,
}

/// `shape = "circle"` or `"figure8"`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LoopSpec {
    /// When it starts, s.
    pub start_s: f64,
    /// Radius (circle) or half-width along x (figure-8), m.
    pub radius_m: f64,
    /// Time per lap, s.
    pub period_s: f64,
    /// Laps (default 1).
    #[serde(default = "one")]
    pub laps: f64,
    /// Centre, earth frame, m (default: the reference position before the path; for a
    /// circle, the start point is the centre plus radius_m along x).
    #[serde(default, deserialize_with = "exactly_opt")]
    pub center_m: Option<[f64; 3]>,
}

fn one() -> f64 {
    1.0
}

impl PathSpec {
    /// When it starts, s.
    pub fn start_s(&self) -> f64 {
        match self {
            PathSpec::Line(l) => l.start_s,
            PathSpec::Circle(c) | PathSpec::Figure8(c) => c.start_s,
        }
    }

    /// The path, starting from `from` (the reference position before it), or the key at
    /// fault and why.
    pub fn path(&self, from: Vector3<f64>) -> Result<ReferencePath, (String, String)> {
        let positive = |key: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err((
                    format!("controller.path.{key}"),
                    format!("must be a finite number > 0, got {v}"),
                ))
            }
        };
        let start = |v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err((
                    "controller.path.start_s".to_string(),
                    format!("must be a finite number >= 0, got {v}"),
                ))
            }
        };
        let finite3 = |key: &str, v: [f64; 3]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(Vector3::from(v))
            } else {
                Err((
                    format!("controller.path.{key}"),
                    format!("must be finite, got {v:?}"),
                ))
            }
        };
        Ok(match self {
            PathSpec::Line(l) => ReferencePath::Line {
                from_m: from,
                to_m: finite3("to_m", l.to_m)?,
                speed_mps: positive("speed_mps", l.speed_mps)?,
                start_s: start(l.start_s)?,
            },
            PathSpec::Circle(c) | PathSpec::Figure8(c) => {
                let center_m = match c.center_m {
                    Some(v) => finite3("center_m", v)?,
                    None => from,
                };
                let (radius_m, period_s, laps, start_s) = (
                    positive("radius_m", c.radius_m)?,
                    positive("period_s", c.period_s)?,
                    positive("laps", c.laps)?,
                    start(c.start_s)?,
                );
                if matches!(self, PathSpec::Circle(_)) {
                    ReferencePath::Circle {
                        center_m,
                        radius_m,
                        period_s,
                        laps,
                        start_s,
                    }
                } else {
                    ReferencePath::Figure8 {
                        center_m,
                        radius_m,
                        period_s,
                        laps,
                        start_s,
                    }
                }
            }
        })
    }
}
