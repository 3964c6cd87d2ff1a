//! One run's row: its metrics and whether and why it failed.

use super::failure::Failure;
use crate::models::ModelKind;

/// The outcome metrics of one model in one run (NaN where they do not apply).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunMetrics {
    /// Largest |roll| or |pitch|, deg.
    pub max_tilt_deg: f64,
    /// Largest distance of the centre of mass from the reference (the controller's, or the
    /// start for open-loop runs), m.
    pub max_position_error_m: f64,
    /// RMS of that distance over the samples, m.
    pub rms_position_error_m: f64,
    /// Settling time: the closed loop's 2% band, or (with a ground) the time from which the
    /// vehicle stays still, s.
    pub settling_time_s: f64,
    /// Speed at touch-down, m/s.
    pub touchdown_speed_mps: f64,
    /// Closed loop: rise time, s.
    pub rise_time_s: f64,
    /// Closed loop: overshoot of the step, %.
    pub overshoot_pct: f64,
    /// Closed loop: steady-state error, m.
    pub steady_state_error_m: f64,
    /// Closed loop: largest throttle.
    pub peak_throttle: f64,
    /// Closed loop: time with a throttle saturated, s.
    pub saturated_s: f64,
    /// A world: the smallest centre-to-centre distance between two vehicles, m.
    pub min_separation_m: f64,
    /// A world: collisions (contact starts with an obstacle or another vehicle; NaN where
    /// the model has no contact).
    pub collisions: f64,
    /// A world: when the first collision started, s (NaN: none).
    pub first_collision_s: f64,
}

/// The names of [`RunMetrics`]' fields, in its order (the run table's metric columns).
pub const METRIC_NAMES: [&str; 13] = [
    "max_tilt_deg",
    "max_position_error_m",
    "rms_position_error_m",
    "settling_time_s",
    "touchdown_speed_mps",
    "rise_time_s",
    "overshoot_pct",
    "steady_state_error_m",
    "peak_throttle",
    "saturated_s",
    "min_separation_m",
    "collisions",
    "first_collision_s",
];

impl RunMetrics {
    pub(super) fn nan() -> Self {
        Self {
            max_tilt_deg: f64::NAN,
            max_position_error_m: f64::NAN,
            rms_position_error_m: f64::NAN,
            settling_time_s: f64::NAN,
            touchdown_speed_mps: f64::NAN,
            rise_time_s: f64::NAN,
            overshoot_pct: f64::NAN,
            steady_state_error_m: f64::NAN,
            peak_throttle: f64::NAN,
            saturated_s: f64::NAN,
            min_separation_m: f64::NAN,
            collisions: f64::NAN,
            first_collision_s: f64::NAN,
        }
    }

    /// The values in [`METRIC_NAMES`]' order.
    pub fn values(&self) -> [f64; METRIC_NAMES.len()] {
        [
            self.max_tilt_deg,
            self.max_position_error_m,
            self.rms_position_error_m,
            self.settling_time_s,
            self.touchdown_speed_mps,
            self.rise_time_s,
            self.overshoot_pct,
            self.steady_state_error_m,
            self.peak_throttle,
            self.saturated_s,
            self.min_separation_m,
            self.collisions,
            self.first_collision_s,
        ]
    }

    /// From values in [`METRIC_NAMES`]' order.
    pub fn from_values(v: [f64; METRIC_NAMES.len()]) -> Self {
        Self {
            max_tilt_deg: v[0],
            max_position_error_m: v[1],
            rms_position_error_m: v[2],
            settling_time_s: v[3],
            touchdown_speed_mps: v[4],
            rise_time_s: v[5],
            overshoot_pct: v[6],
            steady_state_error_m: v[7],
            peak_throttle: v[8],
            saturated_s: v[9],
            min_separation_m: v[10],
            collisions: v[11],
            first_collision_s: v[12],
        }
    }
}

/// One row of the run table: one model in one run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRecord {
    /// Run index, 0-based.
    pub run: u64,
    /// The model.
    pub model: ModelKind,
    /// The drawn parameter values, in the sweep file's order (NaN if the draw failed).
    pub params: Vec<f64>,
    /// Why it failed (`None`: it did not).
    pub failure: Option<Failure>,
    /// Its metrics.
    pub metrics: RunMetrics,
}

impl RunRecord {
    /// Whether it failed.
    pub fn failed(&self) -> bool {
        self.failure.is_some()
    }

    /// Why it failed, as the run table's `reason` column holds it (empty: it did not).
    pub fn reason(&self) -> &str {
        self.failure.as_ref().map_or("", Failure::reason)
    }
}
