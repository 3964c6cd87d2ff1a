//! Preparing a scenario: every check that needs the airframe, before anything runs; and
//! running it with every sample kept (`simulate`).

use super::controller::ControllerChoice;
use super::error::ScenarioError;
use super::file::Scenario;
use super::prepared::{Hooks, Outcome, Prepared, SMALL_ANGLE_LIMIT_DEG};
use crate::airframe::Airframe;
use crate::control::LqrDesign;
use crate::frames::State;
use crate::input::InputSchedule;
use crate::models::{CollisionGeometry, ModelKind};
use crate::sim::{RunError, Sample, SampleSink, Trajectory, MAX_STEPS};
use crate::text::format_number as num;

/// Numbers as the shortest decimals, comma-separated.
fn list(v: &[f64]) -> String {
    v.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
}

/// What a reference asks of the vehicle at its most: the tilt (deg) and the collective
/// thrust (N), from a trajectory's flatness or a path's acceleration (`atan(|a_xy| / (g +
/// a_z))`, `m |a + g e_z|`), every 10 ms; and when the thrust peaks, s.
#[derive(Debug, Clone, Copy, Default)]
struct Demands {
    tilt_deg: f64,
    thrust_n: f64,
    thrust_at_s: f64,
}

fn reference_demands(plan: &super::controller::ControllerPlan, airframe: &Airframe) -> Demands {
    let g = airframe.gravity_mps2;
    let m = airframe.mass_kg;
    let mut d = Demands::default();
    let mut take = |t_s: f64, tilt_deg: f64, thrust_n: f64| {
        d.tilt_deg = d.tilt_deg.max(tilt_deg);
        if thrust_n > d.thrust_n {
            d.thrust_n = thrust_n;
            d.thrust_at_s = t_s;
        }
    };
    let gravity = nalgebra::Vector3::new(0.0, 0.0, g);
    if let Some(t) = plan.reference.trajectory() {
        let n = ((t.end_s() - t.start_s()) / 0.01).ceil().min(1e6) as u64;
        for k in 0..=n {
            let at = t.start_s() + k as f64 * 0.01;
            let f = t.sample(at);
            let tilt = f
                .state(m, &airframe.inertia_body_kgm2, g)
                .map_or(90.0, |s| {
                    s.rotation_body_to_earth[(2, 2)]
                        .clamp(-1.0, 1.0)
                        .acos()
                        .to_degrees()
                });
            take(at, tilt, m * (f.acceleration_mps2 + gravity).norm());
        }
    } else if let Some(p) = plan.reference.path() {
        let n = (p.duration_s() / 0.01).ceil().min(1e6) as u64;
        for k in 0..=n {
            let at = p.start_s() + k as f64 * 0.01;
            if let Some(q) = p.at(at) {
                let a = q.acceleration_mps2;
                take(
                    at,
                    a.xy().norm().atan2(g + a.z).to_degrees(),
                    m * (a + gravity).norm(),
                );
            }
        }
    }
    d
}

impl Scenario {
    /// Warnings when the controller is asked for what it cannot fly: an LQR, designed about
    /// hover, a reference that tilts past the small-angle range its linearisation describes;
    /// the cascaded PID one past its `max_tilt_deg`; any controller a thrust past what the
    /// rotors give at full throttle.
    fn reference_warnings(&self, airframe: &Airframe) -> Vec<String> {
        let Some(plan) = self.controller.as_ref() else {
            return Vec::new();
        };
        let d = reference_demands(plan, airframe);
        let tilt = d.tilt_deg;
        let mut out = Vec::new();
        match &plan.choice {
            ControllerChoice::Lqr(_) | ControllerChoice::LqrDesigned(_)
                if tilt > SMALL_ANGLE_LIMIT_DEG =>
            {
                out.push(format!(
                    "the LQR is designed about hover, but its reference asks for {tilt:.1}° of tilt, past the {SMALL_ANGLE_LIMIT_DEG}° its linearisation describes: expect it to track poorly or diverge (kind = \"se3\" has no such limit)"
                ));
            }
            ControllerChoice::Pid(gains) if tilt > gains.max_tilt_deg => {
                out.push(format!(
                    "the cascaded PID holds its tilt within max_tilt_deg = {}°, but its reference asks for {tilt:.1}°: expect it to fall behind (kind = \"se3\" has no such limit)",
                    num(gains.max_tilt_deg)
                ));
            }
            _ => {}
        }
        let max_thrust_n: f64 = (0..4).map(|j| airframe.allocation_matrix()[(3, j)]).sum();
        if d.thrust_n > max_thrust_n {
            out.push(format!(
                "the reference asks for {:.3} N of thrust at t = {:.2} s, past the {:.3} N the rotors give at full throttle: it cannot be flown as planned",
                d.thrust_n, d.thrust_at_s, max_thrust_n
            ));
        }
        out
    }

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
        warnings.extend(self.reference_warnings(&airframe));
        if let Some(ControllerChoice::Mellinger(gains, _)) =
            self.controller.as_ref().map(|c| &c.choice)
        {
            if airframe.rotors.iter().any(|r| r.command_map.is_none()) {
                return Err(self.invalid(
                    "controller.kind",
                    format!(
                        "\"mellinger\" is the Crazyflie firmware's controller, its gains in PWM counts of a Crazyflie's rotors: airframe {} has no pwm_thrust_coeffs_n (the Crazyflie's PWM map); kind = \"se3\" flies any airframe",
                        label.display()
                    ),
                ));
            }
            let g = gains.unwrap_or_default();
            let added = g.rate_d_inertia_kgm2(&airframe);
            let own = airframe.inertia_body_kgm2[(0, 0)];
            if added >= own && !airframe.has_motor_dynamics() {
                warnings.push(format!(
                    "the Mellinger controller's kd_omega_rp_pwm_per_radps2 = {} adds {:.3e} kg·m² of apparent inertia to its roll and pitch loops, {:.1} times the airframe's own, and no motor lag filters it: expect its sampled loop to oscillate (0 turns it off)",
                    num(g.kd_omega_rp_pwm_per_radps2),
                    added,
                    added / own
                ));
            }
        }
        let lqr = match &self.controller {
            Some(plan) => match &plan.choice {
                ControllerChoice::Lqr(options) => Some(
                    LqrDesign::new(&airframe, options, plan.period_s)
                        .map_err(|e| self.invalid("controller.lqr", e.to_string()))?,
                ),
                ControllerChoice::LqrDesigned(design) => Some((**design).clone()),
                ControllerChoice::Pid(_)
                | ControllerChoice::Se3(_)
                | ControllerChoice::Mellinger(..) => None,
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
