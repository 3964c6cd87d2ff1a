//! What a scenario becomes once checked against its airframe (`Prepared`), what its run
//! gives (`Outcome`), and the limits and CSV columns both share.

use super::error::ScenarioError;
use super::file::Scenario;
use crate::airframe::Airframe;
use crate::control::LqrDesign;
use crate::input::InputSchedule;
use crate::models::{CollisionGeometry, ModelKind};
use crate::report::{Comparison, Metrics};
use crate::sim::{RunSummary, Trajectory};
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// Largest roll or pitch at which the small-angle models are trusted, deg: at 30° the
/// small-angle sine is 4.7% off.
pub(super) const SMALL_ANGLE_LIMIT_DEG: f64 = 30.0;

/// The most samples a run may hold in memory, over its models and vehicles: about 1.2 GB
/// of [`Sample`](crate::sim::Sample)s (the commands stream theirs to disk and hold none).
pub const MAX_SAMPLES_HELD: u64 = 4_000_000;

impl Scenario {
    /// The samples a run of this scenario holds when its outputs are kept in memory (by
    /// [`Scenario::simulate`] and Python's `run_scenario`): one per sample time, model and
    /// vehicle.
    pub fn samples_held(&self) -> f64 {
        let per_model = (self.run.duration_s / self.run.sample_s).floor() + 1.0;
        let vehicles = self.world.as_ref().map_or(1, |w| w.vehicles.len());
        per_model * self.models.len() as f64 * vehicles as f64
    }

    /// Refuses, before it runs, a run whose samples would not fit [`MAX_SAMPLES_HELD`].
    pub fn check_samples_held(&self) -> Result<(), ScenarioError> {
        let held = self.samples_held();
        if held.is_nan() || held > MAX_SAMPLES_HELD as f64 {
            return Err(ScenarioError::invalid(
                &self.source,
                "duration_s",
                format!(
                    "{} s sampled every {} s on {} model(s) would hold {held:.3e} samples in memory, more than the limit of {MAX_SAMPLES_HELD}: raise sample_s, shorten the run, or run it with the scenario command, which streams its samples to disk",
                    crate::text::format_number(self.run.duration_s),
                    crate::text::format_number(self.run.sample_s),
                    self.models.len()
                ),
            ));
        }
        Ok(())
    }
}

/// A scenario checked against its airframe, ready to run.
#[derive(Debug, Clone)]
pub struct Prepared {
    /// The scenario.
    pub scenario: Scenario,
    /// Its airframe.
    pub airframe: Airframe,
    pub(super) schedule: InputSchedule,
    pub(super) geometry: CollisionGeometry,
    /// The LQR design, when the controller is one.
    pub lqr: Option<LqrDesign>,
    /// What may not mean what the user meant (each also goes to the summary).
    pub warnings: Vec<String>,
}

/// What a run may be told from outside.
#[derive(Default)]
pub struct Hooks<'a> {
    /// Set (by a Ctrl-C handler, say) to stop at the next sample with
    /// [`RunError::Interrupted`](crate::sim::RunError::Interrupted).
    pub cancel: Option<&'a AtomicBool>,
    /// Called at every sample round with the fraction of the run done, 0..1.
    pub progress: Option<&'a mut dyn FnMut(f64)>,
}

impl Hooks<'_> {
    /// Tells the progress hook that the run has reached `t_s` of `duration_s`.
    pub(super) fn reached(&mut self, t_s: f64, duration_s: f64) {
        if let Some(p) = self.progress.as_mut() {
            p(if duration_s > 0.0 {
                (t_s / duration_s).min(1.0)
            } else {
                1.0
            });
        }
    }
}

/// One model's part of a scenario run.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelRun {
    /// How it ended.
    pub summary: RunSummary,
    /// When its speed stayed below 1 mm/s from, s (ground scenarios).
    pub settled_at_s: Option<f64>,
    /// Largest |roll| or |pitch| reached, deg.
    pub max_tilt_deg: f64,
    /// Closed-loop metrics, for runs with a controller.
    pub metrics: Option<Metrics>,
}

/// The result of running a scenario.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// What ran.
    pub scenario: Scenario,
    /// The airframe it ran on.
    pub airframe: Airframe,
    /// One entry per model that ran, in the scenario's order.
    pub runs: Vec<ModelRun>,
    /// The cross-model comparison over every sample.
    pub comparison: Comparison,
    /// Trajectories kept: every sample from [`Scenario::simulate`]; empty from
    /// [`Prepared::run`], whose samples went to its sink.
    pub trajectories: Vec<Trajectory>,
    /// What was not run, or stopped early, and why.
    pub notes: Vec<String>,
    /// What may not mean what the user meant.
    pub warnings: Vec<String>,
    /// Wall-clock time of the simulation itself.
    pub wall_time: Duration,
}

impl Outcome {
    /// The metrics rows of the summary, for closed-loop runs.
    pub fn metrics_rows(&self) -> Vec<(ModelKind, Metrics)> {
        self.runs
            .iter()
            .filter_map(|r| Some((r.summary.model, r.metrics?)))
            .collect()
    }

    /// The contact rows of the summary, for the models with a ground.
    pub fn contact_rows(&self) -> Vec<(ModelKind, crate::models::ContactStats, Option<f64>)> {
        self.runs
            .iter()
            .filter_map(|r| Some((r.summary.model, r.summary.contact?, r.settled_at_s)))
            .collect()
    }
}

/// The summary's note on a small-angle model (`kind`) in a scenario with wind.
pub(super) fn still_air(kind: ModelKind) -> String {
    format!("{kind}: flies in still air: the paper's {kind} model has no wind")
}

/// The CSV columns of `scenario` run on `airframe`.
fn csv_columns(scenario: &Scenario, airframe: &Airframe) -> crate::report::CsvColumns {
    crate::report::CsvColumns {
        vehicle: false,
        contact: scenario.ground.is_some(),
        wind: scenario.wind.is_some(),
        rotor_speeds: airframe.steady_speeds_radps(&[0.0; 4]).is_some(),
        measured: scenario.sensors.is_some(),
    }
}

impl Prepared {
    /// The columns of this run's CSV.
    pub fn csv_columns(&self) -> crate::report::CsvColumns {
        csv_columns(&self.scenario, &self.airframe)
    }
}

impl Outcome {
    /// The columns of this run's CSV.
    pub fn csv_columns(&self) -> crate::report::CsvColumns {
        csv_columns(&self.scenario, &self.airframe)
    }
}
