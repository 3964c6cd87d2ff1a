//! Trajectories through waypoints: minimum-snap piecewise polynomials, and the differential flatness that turns their derivatives into thrust, attitude, body rates and angular accelerations.

mod error;
mod flat;
mod minsnap;

pub use error::TrajectoryError;
pub use flat::{Drag, FlatOutput, FlatState};
pub use minsnap::{MinSnap, Timing, MAX_WAYPOINTS, ORDERS};
