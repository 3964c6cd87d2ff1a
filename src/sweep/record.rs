//! One run's row: its metrics and whether and why it failed.

use super::failure::Failure;
use crate::models::ModelKind;

/// Defines [`RunMetrics`] from one list of fields: the struct, [`METRIC_NAMES`] (the field
/// names, as the run table's columns), and the conversions to and from an array in that order,
/// so a metric's name is written once.
macro_rules! run_metrics {
    ($($(#[doc = $doc:expr])+ $field:ident,)+) => {
        /// The outcome metrics of one model in one run (NaN where they do not apply).
        #[derive(Debug, Clone, Copy, PartialEq)]
        pub struct RunMetrics {
            $($(#[doc = $doc])+ pub $field: f64,)+
        }

        /// The names of [`RunMetrics`]' fields, in its order (the run table's metric columns).
        pub const METRIC_NAMES: [&str; [$(stringify!($field)),+].len()] = [$(stringify!($field)),+];

        impl RunMetrics {
            /// The values in [`METRIC_NAMES`]' order.
            pub fn values(&self) -> [f64; METRIC_NAMES.len()] {
                [$(self.$field),+]
            }

            /// From values in [`METRIC_NAMES`]' order.
            pub fn from_values(values: [f64; METRIC_NAMES.len()]) -> Self {
                let [$($field),+] = values;
                Self { $($field),+ }
            }
        }
    };
}

run_metrics! {
    /// Largest |roll| or |pitch|, deg.
    max_tilt_deg,
    /// Largest distance of the centre of mass from the reference (the controller's, or the
    /// start for open-loop runs), m.
    max_position_error_m,
    /// RMS of that distance over the samples, m.
    rms_position_error_m,
    /// Settling time: the closed loop's 2% band, or (with a ground) the time from which the
    /// vehicle stays still, s.
    settling_time_s,
    /// Speed at touch-down, m/s.
    touchdown_speed_mps,
    /// Closed loop: rise time, s.
    rise_time_s,
    /// Closed loop: overshoot of the step, %.
    overshoot_pct,
    /// Closed loop: steady-state error, m.
    steady_state_error_m,
    /// Closed loop: largest throttle.
    peak_throttle,
    /// Closed loop: time with a throttle saturated, s.
    saturated_s,
    /// A world: the smallest centre-to-centre distance between two vehicles, m.
    min_separation_m,
    /// A world: collisions (contact starts with an obstacle or another vehicle; NaN where
    /// the model has no contact).
    collisions,
    /// A world: when the first collision started, s (NaN: none).
    first_collision_s,
}

impl RunMetrics {
    pub(super) fn nan() -> Self {
        Self::from_values([f64::NAN; METRIC_NAMES.len()])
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
