//! The `[trajectory]` table: a minimum-snap trajectory through waypoints for the controller
//! to fly, timed by `times_s` or `speed_mps`.

use crate::trajectory::{MinSnap, Timing, TrajectoryError};
use nalgebra::Vector3;
use serde::Deserialize;

/// `[trajectory]`: waypoints (earth frame, m), their headings (rad, default 0), and either
/// the time at each (s, increasing) or an average speed (m/s); the polynomial order (7, 9 or
/// 11, default 7). The controller flies it from the first waypoint's time on, holding the
/// last waypoint after it; before it, the first.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TrajectorySpec {
    /// The waypoints, earth frame, m: `[[0, 0, 1], [2, 0, 1.5], ...]`.
    pub waypoints_m: Vec<[f64; 3]>,
    /// A heading per waypoint, rad (default 0 at each).
    pub yaw_rad: Option<Vec<f64>>,
    /// The time at each waypoint, s, increasing.
    pub times_s: Option<Vec<f64>>,
    /// An average speed, m/s: each segment takes its length over it.
    pub speed_mps: Option<f64>,
    /// The polynomial order (default 7).
    #[serde(default = "seven")]
    pub order: usize,
}

fn seven() -> usize {
    7
}

impl TrajectorySpec {
    /// The trajectory, or the key at fault (`trajectory.FIELD`) and why.
    pub fn minsnap(&self) -> Result<MinSnap, (String, String)> {
        let timing = match (&self.times_s, self.speed_mps) {
            (Some(t), None) => Timing::Times(t.clone()),
            (None, Some(v)) => Timing::Speed(v),
            _ => {
                return Err((
                    "trajectory".into(),
                    "give exactly one of times_s (s, one per waypoint) and speed_mps (m/s)".into(),
                ))
            }
        };
        let points: Vec<Vector3<f64>> =
            self.waypoints_m.iter().map(|w| Vector3::from(*w)).collect();
        MinSnap::new(&points, self.yaw_rad.as_deref(), &timing, self.order).map_err(|e| match e {
            TrajectoryError::Invalid { field, problem } => (format!("trajectory.{field}"), problem),
        })
    }
}
