//! Running a scenario: every check that needs the airframe, then all models stepped in
//! lockstep, each sample streamed to the caller's sink and to the cross-model comparison.

use super::controller::ControllerChoice;
use super::error::ScenarioError;
use super::file::Scenario;
use crate::airframe::{Airframe, Throttles};
use crate::control::ReferenceSchedule;
use crate::control::{analyse, CascadedPid, Controller, LqrController, LqrDesign};
use crate::frames::State;
use crate::input::InputSchedule;
use crate::models::{build, CollisionGeometry, ModelKind, ModelOptions, RapierOptions};
use crate::report::{Comparison, Metrics, MetricsBuilder, Settling, Step};
use crate::sensors::Sensors;
use crate::sim::{
    Drive, RunError, RunSummary, Runner, Sample, SampleSink, Simulator, StopReason, Trajectory,
    MAX_STEPS,
};
use crate::text::format_number as num;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// The last setpoint that changes the altitude, as a step to measure.
fn last_altitude_step(reference: &ReferenceSchedule) -> Option<Step> {
    let mut before = reference.at(0.0).position_earth_m.z;
    let mut step = None;
    for sp in reference.setpoints() {
        let z = sp.reference.position_earth_m.z;
        if z != before && !sp.reference.land {
            step = Some(Step {
                at_s: sp.at_s,
                from_m: before,
                to_m: z,
            });
        }
        before = z;
    }
    step
}

/// Numbers as the shortest decimals, comma-separated.
fn list(v: &[f64]) -> String {
    v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
}

/// Largest roll or pitch at which the small-angle models are trusted, deg: at 30° the
/// small-angle sine is 4.7% off.
pub(super) const SMALL_ANGLE_LIMIT_DEG: f64 = 30.0;

impl Scenario {
    /// Loads the airframe and checks everything that depends on it, before anything runs.
    /// An LQR's loop is analysed on the airframe's full linear plant: an unstable loop or
    /// thin margins add a warning.
    pub fn prepare(&self) -> Result<Prepared, ScenarioError> {
        self.validate()?;
        let mut prepared = self.prepare_with(self.airframe.load()?)?;
        prepared.warn_about_the_loop();
        Ok(prepared)
    }

    /// As [`Scenario::prepare`], on `airframe` (already loaded, perhaps changed; checked
    /// again here) instead of the scenario's own, without the LQR loop's analysis: a sweep's
    /// runs, which report no warnings, call it per run.
    pub fn prepare_with(&self, mut airframe: Airframe) -> Result<Prepared, ScenarioError> {
        self.validate()?;
        if self.world.is_some() {
            return Err(self.invalid(
                "vehicle",
                "this scenario is a world of [[vehicle]] tables: it runs with Scenario::prepare_world (as the scenario command does), not as one vehicle",
            ));
        }
        airframe.validate()?;
        let label = self.airframe.label();
        if let Some(m) = &self.motors {
            m.apply(&mut airframe);
            airframe.validate().map_err(|e| {
                self.invalid("motors", format!("on airframe {}: {e}", label.display()))
            })?;
        }
        let mut warnings: Vec<String> = airframe
            .warnings
            .iter()
            .map(|w| format!("airframe {}: {w}", label.display()))
            .collect();
        if self.forces.ground_effect {
            if let Some((i, r)) = airframe
                .rotors
                .iter()
                .enumerate()
                .find(|(_, r)| r.radius_m.is_none())
            {
                return Err(self.invalid(
                    "ground.ground_effect",
                    format!(
                        "needs every rotor's radius, and rotor {} ({}) of {} has none (radius_m in <quadsim_rotor>)",
                        i + 1,
                        r.link,
                        label.display()
                    ),
                ));
            }
        }
        let trim = airframe.hover_trim();
        let uses_trim = self.base_throttles.is_none() && self.controller.is_none();
        if uses_trim && !crate::airframe::throttles_in_range(&trim) {
            return Err(ScenarioError::Airframe(
                crate::airframe::AirframeError::Field {
                    path: label.clone(),
                    field: "hover trim".into(),
                    problem: format!(
                        "is [{}], outside [0, 1]: the rotors cannot hold the airframe's weight \
                         ({} kg at {} m/s²); check its mass and thrust coefficients",
                        list(&trim),
                        num(airframe.mass_kg),
                        num(airframe.gravity_mps2)
                    ),
                },
            ));
        }
        let base = self.base_throttles.unwrap_or(trim);
        let dt = self.run.dt_s;
        let (steps, _) = self.run.steps().map_err(|error| ScenarioError::Run {
            path: self.source.clone(),
            error,
        })?;
        for (i, p) in self.pulses.iter().enumerate() {
            let key = |f: &str| format!("pulse[{}].{f}", i + 1);
            for (field, value) in [("start_s", p.start_s), ("duration_s", p.duration_s)] {
                let n = (value / dt).round();
                if n.is_nan() || n > MAX_STEPS as f64 {
                    return Err(self.invalid(
                        key(field),
                        format!(
                            "{} s is {n:.3e} steps of {} s, more than the limit of {MAX_STEPS}",
                            num(value),
                            num(dt)
                        ),
                    ));
                }
            }
            if (p.start_s / dt).round() as u64 >= steps.max(1) {
                warnings.push(format!(
                    "pulse[{}] starts at {} s, at or after the end of the run ({} s): it has no effect",
                    i + 1,
                    num(p.start_s),
                    num(self.run.duration_s)
                ));
            }
        }
        let schedule = InputSchedule::with_base(&airframe, base, &self.pulses, dt)
            .map_err(|e| self.input_error(e))?;
        if self.controller.is_none() {
            // Open loop: the throttles at the start of every pulse (where overlaps begin) must
            // be ones a rotor can give.
            for (i, p) in self.pulses.iter().enumerate() {
                let u = schedule.throttles_at((p.start_s / dt).round() as u64);
                if !crate::airframe::throttles_in_range(&u) {
                    return Err(self.invalid(
                        format!("pulse[{}]", i + 1),
                        format!(
                            "takes the throttles to [{}] on {} (base [{}]), outside [0, 1]; \
                             lower its amplitude",
                            list(&u),
                            label.display(),
                            list(&base)
                        ),
                    ));
                }
            }
        }
        let geometry = CollisionGeometry::new(&airframe);
        if self.ground.is_some() {
            match geometry.lowest_point_m(&self.initial) {
                None => {
                    return Err(self.invalid(
                        "ground",
                        format!(
                            "the airframe {} has no usable collision shape (box, cylinder, sphere or \
                             capsule; meshes are ignored), so nothing would touch the ground",
                            label.display()
                        ),
                    ))
                }
                Some(z) if z < -1e-6 => {
                    return Err(self.invalid(
                        "initial_position_m",
                        format!(
                            "starts the airframe {:.6} m below the ground (its lowest point is at z = {z:.6} m); \
                             raise the elevation by at least that much",
                            -z
                        ),
                    ))
                }
                _ => {}
            }
        }
        if let (Some(_), Some(plan)) = (&self.ground, &self.controller) {
            // Every reference must keep the airframe above the ground it has.
            let below = |p: &nalgebra::Vector3<f64>| {
                geometry
                    .lowest_point_m(&State::at_rest(*p))
                    .filter(|z| *z < -1e-6)
            };
            let r = &plan.reference;
            let mut checks = vec![(
                "controller.altitude_m".to_string(),
                r.at(0.0).position_earth_m,
            )];
            for (i, sp) in r.setpoints().iter().enumerate() {
                checks.push((
                    format!("controller.setpoint[{}].altitude_m", i + 1),
                    sp.reference.position_earth_m,
                ));
            }
            if let Some(path) = r.path() {
                let end = path.start_s() + path.duration_s();
                for t in [path.start_s(), 0.5 * (path.start_s() + end), end] {
                    if let Some(p) = path.at(t) {
                        checks.push(("controller.path".into(), p.position_m));
                    }
                }
            }
            for (key, p) in checks {
                if let Some(z) = below(&p) {
                    return Err(self.invalid(
                        key,
                        format!(
                            "asks for the centre of mass at z = {} m, which puts the airframe's lowest point {} m below the ground",
                            num(p.z),
                            num(-z)
                        ),
                    ));
                }
            }
        }
        let lqr = match &self.controller {
            Some(plan) => match &plan.choice {
                ControllerChoice::Lqr(options) => Some(
                    LqrDesign::new(&airframe, options, plan.period_s)
                        .map_err(|e| self.invalid("controller.lqr", e.to_string()))?,
                ),
                ControllerChoice::LqrDesigned(design) => Some((**design).clone()),
                ControllerChoice::Pid(_) => None,
            },
            None => None,
        };
        Ok(Prepared {
            scenario: self.clone(),
            airframe,
            schedule,
            geometry,
            lqr,
            warnings,
        })
    }

    /// Checks, then runs every model and keeps every sample (memory grows with the run;
    /// the `scenario` command streams instead, with [`Prepared::run`]).
    pub fn simulate(&self) -> Result<Outcome, ScenarioError> {
        self.check_samples_held()?;
        let prepared = self.prepare()?;
        let mut keep = Keep::default();
        let mut outcome = prepared.run(&mut keep, Hooks::default())?;
        outcome.trajectories = outcome
            .runs
            .iter()
            .map(|r| Trajectory {
                model: r.summary.model,
                samples: keep.take(r.summary.model),
                stopped: r.summary.stopped.clone(),
                contact: r.summary.contact,
            })
            .collect();
        Ok(outcome)
    }
}

/// The most samples a run may hold in memory, over its models and vehicles: about 1.2 GB
/// of [`Sample`]s (the commands stream theirs to disk and hold none).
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

/// Every sample of every model.
#[derive(Default)]
struct Keep(Vec<(ModelKind, Vec<Sample>)>);

impl Keep {
    fn take(&mut self, model: ModelKind) -> Vec<Sample> {
        self.0
            .iter_mut()
            .find(|(m, _)| *m == model)
            .map(|(_, v)| std::mem::take(v))
            .unwrap_or_default()
    }
}

impl SampleSink for Keep {
    fn sample(&mut self, model: ModelKind, sample: &Sample) -> Result<(), RunError> {
        match self.0.iter_mut().find(|(m, _)| *m == model) {
            Some((_, v)) => v.push(*sample),
            None => self.0.push((model, vec![*sample])),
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
    schedule: InputSchedule,
    geometry: CollisionGeometry,
    /// The LQR design, when the controller is one.
    pub lqr: Option<LqrDesign>,
    /// What may not mean what the user meant (each also goes to the summary).
    pub warnings: Vec<String>,
}

/// What a run may be told from outside.
#[derive(Default)]
pub struct Hooks<'a> {
    /// Set (by a Ctrl-C handler, say) to stop at the next sample with
    /// [`RunError::Interrupted`].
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

impl Prepared {
    /// Adds the warnings of the loop an LQR designed here will fly (an unstable loop, thin
    /// margins); a design brought in whole (`LqrDesigned`) was analysed where it was made.
    fn warn_about_the_loop(&mut self) {
        let designed_here = self
            .scenario
            .controller
            .as_ref()
            .is_some_and(|p| matches!(p.choice, ControllerChoice::Lqr(_)));
        if let (Some(design), true) = (&self.lqr, designed_here) {
            self.warnings
                .extend(analyse(design, &self.airframe).warnings);
        }
    }

    /// A new controller of the scenario's plan (`None`: open loop).
    pub(super) fn controller(&self) -> Option<Box<dyn Controller>> {
        let plan = self.scenario.controller.as_ref()?;
        Some(match (&plan.choice, &self.lqr) {
            (ControllerChoice::Pid(gains), _) => {
                Box::new(CascadedPid::new(&self.airframe, *gains)) as Box<dyn Controller>
            }
            (ControllerChoice::Lqr(_) | ControllerChoice::LqrDesigned(_), Some(design)) => {
                Box::new(LqrController::new(design.clone()))
            }
            // prepare() designs every LQR it plans; without one, open loop.
            (ControllerChoice::Lqr(_) | ControllerChoice::LqrDesigned(_), None) => return None,
        })
    }

    /// What sets the throttles: `controller` (from [`Prepared::controller`]) with the
    /// pulses as its disturbance, or the open-loop schedule.
    pub(super) fn drive<'a>(
        &'a self,
        controller: Option<&'a mut Box<dyn Controller>>,
    ) -> Drive<'a> {
        match (controller, &self.scenario.controller) {
            (Some(controller), Some(plan)) => Drive::ClosedLoop {
                controller: controller.as_mut(),
                reference: &plan.reference,
                disturbance: &self.schedule,
            },
            _ => Drive::OpenLoop(&self.schedule),
        }
    }

    /// The scenario's sensors, with the throttles held before t = 0 (the base throttles)
    /// for the accelerometer's first reading.
    pub(super) fn sensors(&self) -> Result<Option<(Sensors, Throttles)>, ScenarioError> {
        let sc = &self.scenario;
        let Some(options) = &sc.sensors else {
            return Ok(None);
        };
        let sensors = Sensors::new(*options, sc.run.dt_s)
            .map_err(|e| sc.invalid("sensors", e.to_string()))?;
        let before = sc
            .base_throttles
            .unwrap_or_else(|| self.airframe.hover_trim());
        Ok(Some((sensors, before)))
    }

    /// The closed-loop metrics' builder for one model's run (`None`: open loop).
    pub(super) fn metrics_builder(&self) -> Option<MetricsBuilder> {
        let sc = &self.scenario;
        let plan = sc.controller.as_ref()?;
        let step = last_altitude_step(&plan.reference);
        // Position error along the path, or over the whole run when the reference holds
        // still (a step's transient is measured by the step's figures).
        let window = match (plan.reference.path(), step) {
            (Some(p), _) => Some((p.start_s(), p.start_s() + p.duration_s())),
            (None, None) if plan.reference.setpoints().is_empty() => Some((0.0, sc.run.duration_s)),
            _ => None,
        };
        Some(MetricsBuilder::new(step, window, sc.run.sample_s))
    }

    /// The collision geometry of the airframe.
    pub(super) fn geometry(&self) -> &CollisionGeometry {
        &self.geometry
    }

    /// Runs every model in lockstep, a sample at a time, streaming each sample to `sink`.
    /// With a ground, the analytic models (which have none) run only until their collision
    /// geometry reaches z = 0, and not at all when they start on the ground;
    /// [`Outcome::notes`] says so.
    pub fn run(
        &self,
        sink: &mut dyn SampleSink,
        mut hooks: Hooks<'_>,
    ) -> Result<Outcome, ScenarioError> {
        let sc = &self.scenario;
        let err = |error: RunError| ScenarioError::Run {
            path: sc.source.clone(),
            error,
        };
        let started = Instant::now();
        let geometry = &self.geometry;
        let no_ground = move |s: &State| {
            geometry
                .reaches_ground(s)
                .then_some(StopReason::ReachedGround)
        };
        let mut notes = Vec::new();
        let mut kinds = Vec::new();
        for kind in &sc.models {
            let analytic_with_ground = sc.ground.is_some() && *kind != ModelKind::Rapier;
            if analytic_with_ground && no_ground(&sc.initial).is_some() {
                notes.push(format!(
                    "{kind}: not run: it starts on the ground, and the {kind} model has no ground"
                ));
                continue;
            }
            if sc.wind.is_some() && kind.small_angle() {
                notes.push(still_air(*kind));
            }
            kinds.push(*kind);
        }
        let mut controllers: Vec<Option<Box<dyn Controller>>> =
            kinds.iter().map(|_| self.controller()).collect();
        let mut runners = Vec::new();
        for (kind, pid) in kinds.iter().zip(controllers.iter_mut()) {
            let options = ModelOptions {
                rapier: RapierOptions {
                    ground: sc.ground,
                    ..RapierOptions::default()
                },
                forces: sc.forces,
                wind: sc.wind.as_ref(),
                ..ModelOptions::default()
            };
            let model = build(*kind, &self.airframe, &sc.initial, &options);
            let stop: Option<crate::sim::StopCondition<'_>> =
                if sc.ground.is_some() && *kind != ModelKind::Rapier {
                    Some(&no_ground)
                } else {
                    None
                };
            let drive = self.drive(pid.as_mut());
            let sim = Simulator::new(model, sc.run.dt_s).map_err(err)?;
            let mut runner = Runner::new(sim, drive, &sc.run, stop).map_err(err)?;
            // Every model gets the same seed, so the same noise: differences between models
            // stay the models'.
            if let Some((sensors, before)) = self.sensors()? {
                runner = runner.with_sensors(sensors, before);
            }
            runners.push(runner);
        }
        let mut comparison = Comparison::new(&kinds);
        // The reference first in every round, so that the comparison has its sample.
        let mut order: Vec<usize> = (0..kinds.len()).collect();
        if let Some(r) = comparison.reference() {
            order.sort_by_key(|&i| kinds[i] != r);
        }
        let mut settling = vec![Settling::new(1e-3); kinds.len()];
        let mut metrics: Vec<Option<MetricsBuilder>> =
            kinds.iter().map(|_| self.metrics_builder()).collect();
        let mut tilt = vec![0.0f64; kinds.len()];
        let duration = sc.run.duration_s;
        loop {
            if hooks.cancel.is_some_and(|c| c.load(Ordering::Relaxed)) {
                return Err(err(RunError::Interrupted));
            }
            let mut any = false;
            let mut t_now = 0.0f64;
            for &i in &order {
                let Some(s) = runners[i].next_sample().map_err(err)? else {
                    continue;
                };
                any = true;
                t_now = t_now.max(s.t_s);
                comparison.add(kinds[i], &s);
                settling[i].add(&s);
                if let (Some(m), Some(plan)) = (metrics[i].as_mut(), &sc.controller) {
                    m.add(&s, &plan.reference.at(s.t_s).position_earth_m);
                }
                let a = &s.state.attitude;
                tilt[i] = tilt[i].max(a.roll_rad.abs().max(a.pitch_rad.abs()).to_degrees());
                sink.sample(kinds[i], &s).map_err(err)?;
            }
            if !any {
                break;
            }
            hooks.reached(t_now, duration);
        }
        let mut warnings = self.warnings.clone();
        let mut runs = Vec::new();
        for (i, r) in runners.iter().enumerate() {
            let summary = r.summary();
            if let Some(why) = &summary.stopped {
                notes.push(format!(
                    "{}: stopped at t = {} s: it {why}",
                    summary.model, summary.end_t_s
                ));
            }
            if kinds[i].small_angle() && tilt[i] > SMALL_ANGLE_LIMIT_DEG {
                warnings.push(format!(
                    "{}: roll or pitch reached {:.1}°, past the {SMALL_ANGLE_LIMIT_DEG}° up to which the small-angle {} model is trusted",
                    kinds[i], tilt[i], kinds[i]
                ));
            }
            runs.push(ModelRun {
                summary,
                settled_at_s: settling[i].settled_at_s(),
                max_tilt_deg: tilt[i],
                metrics: metrics[i].as_ref().map(MetricsBuilder::finish),
            });
        }
        Ok(Outcome {
            scenario: sc.clone(),
            airframe: self.airframe.clone(),
            runs,
            comparison,
            trajectories: Vec::new(),
            notes,
            warnings,
            wall_time: started.elapsed(),
        })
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
