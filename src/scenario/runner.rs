//! Running a prepared scenario: all models stepped in lockstep, each sample streamed to the
//! caller's sink and to the cross-model comparison.
use super::controller::ControllerChoice;
use super::error::ScenarioError;
use super::prepared::{still_air, Hooks, ModelRun, Outcome, Prepared, SMALL_ANGLE_LIMIT_DEG};
use crate::airframe::Throttles;
use crate::control::ReferenceSchedule;
use crate::control::{
    analyse, CascadedPid, Controller, LqrController, MellingerController, Se3Controller,
};
use crate::frames::State;
use crate::models::{build, CollisionGeometry, ModelKind, ModelOptions, RapierOptions};
use crate::report::{Comparison, MetricsBuilder, Settling, Step};
use crate::sensors::Sensors;
use crate::sim::{Drive, RunError, Runner, SampleSink, Simulator, StopReason};
use std::sync::atomic::Ordering;
use std::time::Instant;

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

impl Prepared {
    /// Adds the warnings of the loop an LQR designed here will fly (an unstable loop, thin
    /// margins); a design brought in whole (`LqrDesigned`) was analysed where it was made.
    pub(super) fn warn_about_the_loop(&mut self) {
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
            (ControllerChoice::Se3(gains), _) => {
                Box::new(Se3Controller::new(&self.airframe, *gains))
            }
            (ControllerChoice::Mellinger(gains, period_s), _) => {
                let gains = gains.unwrap_or_default().with(|g| g.period_s = *period_s);
                Box::new(MellingerController::new(&self.airframe, gains))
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
            _ if plan.reference.trajectory().is_some() => plan
                .reference
                .trajectory()
                .map(|t| (t.start_s(), t.end_s())),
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
