//! The `[controller]` table: which controller (cascaded PID, LQR, SE(3) or Mellinger), its
//! period, gains or weights, setpoints and path (`path`; or the scenario's `[trajectory]`),
//! turned into a [`ControllerPlan`] and checked.

use super::error::ScenarioError;
use super::path::PathSpec;
use super::state_values::{IntegralValues, StateMaxima, StateValues};
use super::trajectory::TrajectorySpec;
use crate::control::BODY_STATE_NAMES;
use crate::control::{
    integral_axis, DesignModel, LqrDesign, LqrOptions, LqrWeights, MellingerGains, PidGains,
    Reference, ReferenceSchedule, Se3Gains, Setpoint, SpeedSource, DEFAULT_INTEGRAL_WEIGHT,
    INTEGRAL_AXES,
};
use crate::sim::whole_steps;
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::Path;

impl ControllerKind {
    /// Its name in a scenario file.
    pub fn name(&self) -> &'static str {
        match self {
            ControllerKind::CascadedPid => "cascaded_pid",
            ControllerKind::Lqr => "lqr",
            ControllerKind::Se3 => "se3",
            ControllerKind::Mellinger => "mellinger",
        }
    }
}

/// Which controller a `[controller]` table asks for.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// The cascaded PID; its gains in `[controller.pid]`.
    CascadedPid,
    /// Discrete LQR designed on the linear model; its weights in `[controller.lqr]`.
    Lqr,
    /// The SE(3) geometric controller; its gains in `[controller.se3]`.
    Se3,
    /// The Crazyflie firmware's Mellinger controller; its gains in `[controller.mellinger]`.
    Mellinger,
}

/// The `[controller]` table: which controller, its period and its reference; the gains of
/// the kind in a sub-table named after it (`[controller.pid]`, `[controller.lqr]`,
/// `[controller.se3]` or `[controller.mellinger]`), whose unknown keys are rejected.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ControllerSpec {
    /// `"cascaded_pid"`, `"lqr"`, `"se3"` or `"mellinger"`.
    pub kind: ControllerKind,
    /// Controller period, s, a whole number of steps (default 0.004: 250 Hz).
    #[serde(default = "default_controller_period")]
    pub period_s: f64,
    /// Initial position reference x, earth frame, m (default: the initial x).
    pub x_m: Option<f64>,
    /// Initial position reference y, earth frame, m (default: the initial y).
    pub y_m: Option<f64>,
    /// Initial altitude reference, m (default: the initial elevation).
    pub altitude_m: Option<f64>,
    /// Initial heading reference, deg (default: the initial yaw).
    pub yaw_deg: Option<f64>,
    /// Changes of the reference over time.
    #[serde(default, rename = "setpoint")]
    pub setpoints: Vec<SetpointSpec>,
    /// The PID's gains (kind `cascaded_pid`; default the reference airframe's tuning).
    pub pid: Option<PidGains>,
    /// The LQR's weights (kind `lqr`; default [`LqrWeights::default`]).
    pub lqr: Option<LqrSpec>,
    /// The SE(3) controller's gains (kind `se3`; default [`Se3Gains::default`], RotorPy's).
    pub se3: Option<Se3Gains>,
    /// The Mellinger controller's gains (kind `mellinger`; default the firmware's,
    /// [`MellingerGains::default`]).
    pub mellinger: Option<MellingerGains>,
    /// A path to follow from its `start_s` on (position, velocity and acceleration).
    pub path: Option<PathSpec>,
}

fn default_controller_period() -> f64 {
    PidGains::default().period_s
}

/// The `[controller.lqr]` table: the diagonal of Q by state name and of R by rotor, or
/// Bryson-style maximum deviations (`Q_ii = 1/max_i²`); unset entries take
/// [`LqrWeights::default`]'s. Also the model designed on, integral action and the
/// computation delay.
#[derive(Debug, Clone, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LqrSpec {
    /// Diagonal of Q, by state (`q = { x = 100.0, roll = 25.0 }`).
    pub q: Option<StateValues>,
    /// Diagonal of R, one value for every rotor.
    pub r: Option<f64>,
    /// Bryson: largest acceptable deviation of each state, in its units (m, rad, m/s, rad/s).
    pub max_deviation: Option<StateMaxima>,
    /// Bryson: largest acceptable throttle change per rotor.
    pub max_throttle_change: Option<f64>,
    /// The model designed on: 12 (body states only, the motor lag left out) or 16 (with the
    /// rotor speeds; the default when every rotor lags).
    pub model: Option<u32>,
    /// Integral action on these axes, any of `"x"`, `"y"`, `"z"`, `"yaw"` (default none).
    pub integral: Option<Vec<String>>,
    /// Weights of the integrated errors, 1/(m·s)² or 1/(rad·s)², by axis (default
    /// [`DEFAULT_INTEGRAL_WEIGHT`] each: Bryson with 0.1 m·s).
    pub integral_weights: Option<IntegralValues>,
    /// Weight of each rotor speed's deviation in 16-state designs, 1/(rad/s)² (default 0).
    pub speed_weight: Option<f64>,
    /// The one-period computation delay: the throttles computed at `t_k` are sent at
    /// `t_k + T` (default false).
    #[serde(default)]
    pub computation_delay: bool,
    /// Where a 16-state design gets the rotor speeds: `"observer"` (the default: the motor
    /// model run on the controller's commands) or `"telemetry"` (ESC telemetry, with the
    /// `[sensors.esc]` noise).
    pub rotor_speeds: Option<String>,
}

impl LqrSpec {
    /// The design options, or the key at fault (`controller.lqr.KEY`) and why: the one
    /// parser of Q, R, the integrators and their weights, for the scenario file, the
    /// command line (`scenario design lqr`) and Python (`design_lqr`) alike.
    pub fn options(&self) -> Result<LqrOptions, (String, String)> {
        let weights = self.weights()?;
        let model = match self.model {
            None => DesignModel::Auto,
            Some(n) => DesignModel::from_states(n)
                .map_err(|problem| ("controller.lqr.model".to_string(), problem))?,
        };
        let mut integral = [None; 4];
        for name in self.integral.iter().flatten() {
            let i = integral_axis(name)
                .map_err(|problem| ("controller.lqr.integral".to_string(), problem))?;
            if integral[i].is_some() {
                return Err((
                    "controller.lqr.integral".into(),
                    format!("'{name}' is listed twice"),
                ));
            }
            integral[i] = Some(DEFAULT_INTEGRAL_WEIGHT);
        }
        if let Some(w) = &self.integral_weights {
            for (i, (axis, v)) in INTEGRAL_AXES.iter().zip([w.x, w.y, w.z, w.yaw]).enumerate() {
                let Some(v) = v else { continue };
                let key = format!("controller.lqr.integral_weights.{axis}");
                if integral[i].is_none() {
                    return Err((key, format!("weighs an integrator that controller.lqr.integral does not list ('{axis}')")));
                }
                if !(v.is_finite() && v > 0.0) {
                    return Err((key, format!("must be a finite number > 0, got {v}")));
                }
                integral[i] = Some(v);
            }
        }
        let speed_weight = self.speed_weight.unwrap_or(0.0);
        if !(speed_weight.is_finite() && speed_weight >= 0.0) {
            return Err((
                "controller.lqr.speed_weight".into(),
                format!("must be a finite number >= 0, got {speed_weight}"),
            ));
        }
        let rotor_speeds = match self.rotor_speeds.as_deref() {
            None => SpeedSource::Observer,
            Some(word) => word
                .parse()
                .map_err(|problem| ("controller.lqr.rotor_speeds".to_string(), problem))?,
        };
        Ok(LqrOptions {
            weights,
            model,
            rotor_speeds,
            speed_weight,
            integral,
            computation_delay: self.computation_delay,
        })
    }

    /// The weights, or the key at fault and why.
    fn weights(&self) -> Result<LqrWeights, (String, String)> {
        let d = LqrWeights::default();
        if self.q.is_some() && self.max_deviation.is_some() {
            return Err((
                "controller.lqr".into(),
                "give q or max_deviation, not both".into(),
            ));
        }
        if self.r.is_some() && self.max_throttle_change.is_some() {
            return Err((
                "controller.lqr".into(),
                "give r or max_throttle_change, not both".into(),
            ));
        }
        let q_diag = match (&self.q, &self.max_deviation) {
            (Some(q), _) => q.fill(d.q_diag),
            (None, Some(m)) => {
                let maxima = m.fill(d.q_diag.map(|q| 1.0 / q.sqrt()));
                for (name, v) in BODY_STATE_NAMES.iter().zip(maxima) {
                    if !(v.is_finite() && v > 0.0) {
                        return Err((
                            format!("controller.lqr.max_deviation.{name}"),
                            format!("must be a finite number > 0, got {v}"),
                        ));
                    }
                }
                maxima.map(|m| 1.0 / (m * m))
            }
            (None, None) => d.q_diag,
        };
        for (name, v) in BODY_STATE_NAMES.iter().zip(q_diag) {
            if !(v.is_finite() && v >= 0.0) {
                return Err((
                    format!("controller.lqr.q.{name}"),
                    format!("must be a finite number >= 0 (Q positive semidefinite), got {v}"),
                ));
            }
        }
        let r = match (self.r, self.max_throttle_change) {
            (Some(r), _) => r,
            (None, Some(m)) if m.is_finite() && m > 0.0 => 1.0 / (m * m),
            (None, Some(m)) => {
                return Err((
                    "controller.lqr.max_throttle_change".into(),
                    format!("must be a finite number > 0, got {m}"),
                ))
            }
            (None, None) => d.r_diag[0],
        };
        if !(r.is_finite() && r > 0.0) {
            return Err((
                "controller.lqr.r".into(),
                format!("must be a finite number > 0 (R positive definite), got {r}"),
            ));
        }
        Ok(LqrWeights {
            q_diag,
            r_diag: [r; 4],
        })
    }
}

/// One `[[controller.setpoint]]`: from `at_s` on, hold these (unset keys keep their value).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SetpointSpec {
    /// When it takes effect, s.
    pub at_s: f64,
    /// Position reference x, m.
    pub x_m: Option<f64>,
    /// Position reference y, m.
    pub y_m: Option<f64>,
    /// Altitude reference, m.
    pub altitude_m: Option<f64>,
    /// Heading reference, deg.
    pub yaw_deg: Option<f64>,
    /// Land: descend at the landing rate and cut the motors at touch-down (default false;
    /// cascaded PID only).
    #[serde(default)]
    pub land: bool,
}

/// The controller of a plan.
#[derive(Debug, Clone, PartialEq)]
pub enum ControllerChoice {
    /// The cascaded PID with these gains.
    Pid(PidGains),
    /// LQR with these options, designed when the airframe is known.
    Lqr(LqrOptions),
    /// An LQR designed beforehand, flown as it is whatever the airframe: the gains and the
    /// observer's motor model stay those of the airframe it was designed for (a robustness
    /// check flies a nominal design on perturbed airframes).
    LqrDesigned(Box<LqrDesign>),
    /// The SE(3) geometric controller with these gains.
    Se3(Se3Gains),
    /// The Crazyflie firmware's Mellinger controller with these gains (`None`: the
    /// firmware's), at this period (s).
    Mellinger(Option<MellingerGains>, f64),
}

/// A controller ready to build.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerPlan {
    /// Which controller, with its gains or weights.
    pub choice: ControllerChoice,
    /// Controller period, s.
    pub period_s: f64,
    /// Reference over time.
    pub reference: ReferenceSchedule,
}

impl ControllerSpec {
    /// The plan this table describes, for a vehicle that starts at `initial_position_m`
    /// heading `initial_yaw_deg` (the defaults of the reference); `path` names the file in
    /// errors.
    pub(crate) fn plan(
        &self,
        path: &Path,
        initial_position_m: [f64; 3],
        initial_yaw_deg: f64,
        trajectory: Option<&TrajectorySpec>,
    ) -> Result<ControllerPlan, ScenarioError> {
        let invalid = |key: &str, problem: String| ScenarioError::invalid(path, key, problem);
        // Each kind's table belongs to it alone.
        for (table, given, kind) in [
            ("pid", self.pid.is_some(), ControllerKind::CascadedPid),
            ("lqr", self.lqr.is_some(), ControllerKind::Lqr),
            ("se3", self.se3.is_some(), ControllerKind::Se3),
            (
                "mellinger",
                self.mellinger.is_some(),
                ControllerKind::Mellinger,
            ),
        ] {
            if given && self.kind != kind {
                return Err(invalid(
                    &format!("controller.{table}"),
                    format!(
                        "belongs to kind = \"{}\"; this controller is {}",
                        kind.name(),
                        self.kind.name()
                    ),
                ));
            }
        }
        let choice = match self.kind {
            ControllerKind::CascadedPid => {
                let gains = PidGains {
                    period_s: self.period_s,
                    ..self.pid.unwrap_or_default()
                };
                gains.check().map_err(|(key, v)| {
                    invalid(
                        &format!("controller.pid.{key}"),
                        format!("must be a finite number >= 0 (> 0 for a limit, < 90 for a tilt), got {v}"),
                    )
                })?;
                ControllerChoice::Pid(gains)
            }
            ControllerKind::Lqr => {
                if let Some(i) = self.setpoints.iter().position(|s| s.land) {
                    return Err(invalid(
                        &format!("controller.setpoint[{}].land", i + 1),
                        "landing is the cascaded PID's; the LQR holds hover points".into(),
                    ));
                }
                let options = self
                    .lqr
                    .clone()
                    .unwrap_or_default()
                    .options()
                    .map_err(|(key, problem)| invalid(&key, problem))?;
                ControllerChoice::Lqr(options)
            }
            ControllerKind::Se3 => {
                if let Some(i) = self.setpoints.iter().position(|s| s.land) {
                    return Err(invalid(
                        &format!("controller.setpoint[{}].land", i + 1),
                        "landing is the cascaded PID's; the SE(3) controller tracks references"
                            .into(),
                    ));
                }
                let gains = self
                    .se3
                    .unwrap_or_default()
                    .with(|g| g.period_s = self.period_s);
                gains.check().map_err(|(key, v)| {
                    invalid(
                        &format!("controller.se3.{key}"),
                        format!("must be finite numbers >= 0, got {v}"),
                    )
                })?;
                ControllerChoice::Se3(gains)
            }
            ControllerKind::Mellinger => {
                if let Some(i) = self.setpoints.iter().position(|s| s.land) {
                    return Err(invalid(
                        &format!("controller.setpoint[{}].land", i + 1),
                        "landing is the cascaded PID's; the Mellinger controller tracks references"
                            .into(),
                    ));
                }
                let gains = self
                    .mellinger
                    .map(|g| g.with(|g| g.period_s = self.period_s));
                if let Some(g) = &gains {
                    g.check().map_err(|(key, v)| {
                        invalid(
                            &format!("controller.mellinger.{key}"),
                            format!("must be a finite number >= 0, got {v}"),
                        )
                    })?;
                }
                ControllerChoice::Mellinger(gains, self.period_s)
            }
        };
        let p0 = initial_position_m;
        let mut current = Reference {
            position_earth_m: Vector3::new(
                self.x_m.unwrap_or(p0[0]),
                self.y_m.unwrap_or(p0[1]),
                self.altitude_m.unwrap_or(p0[2]),
            ),
            yaw_rad: self.yaw_deg.unwrap_or(initial_yaw_deg).to_radians(),
            ..Reference::default()
        };
        let initial = current;
        let mut sorted = self.setpoints.clone();
        sorted.sort_by(|x, y| x.at_s.total_cmp(&y.at_s));
        let setpoints = sorted
            .iter()
            .map(|sp| {
                let p = &mut current.position_earth_m;
                p.x = sp.x_m.unwrap_or(p.x);
                p.y = sp.y_m.unwrap_or(p.y);
                p.z = sp.altitude_m.unwrap_or(p.z);
                current.yaw_rad = sp.yaw_deg.map(f64::to_radians).unwrap_or(current.yaw_rad);
                current.land = sp.land;
                Setpoint {
                    at_s: sp.at_s,
                    reference: current,
                }
            })
            .collect();
        let mut reference = ReferenceSchedule::new(initial, setpoints);
        if let Some(p) = &self.path {
            let from = reference.at(p.start_s()).position_earth_m;
            let path = p
                .path(from)
                .map_err(|(key, problem)| invalid(&key, problem))?;
            reference = reference.with_path(path);
        }
        if let Some(t) = trajectory {
            if self.path.is_some() {
                return Err(invalid(
                    "trajectory",
                    "a scenario follows [controller.path] or [trajectory], not both".into(),
                ));
            }
            let minsnap = t
                .minsnap()
                .map_err(|(key, problem)| invalid(&key, problem))?;
            reference = reference.with_trajectory(minsnap);
        }
        Ok(ControllerPlan {
            choice,
            period_s: self.period_s,
            reference,
        })
    }
}

impl ControllerPlan {
    /// Checks the plan against the step `dt_s`: the period a whole number of steps, the
    /// references finite, setpoint times finite and >= 0.
    pub(crate) fn check(&self, path: &Path, dt_s: f64) -> Result<(), ScenarioError> {
        let p = self.period_s;
        if whole_steps(p, dt_s).is_none() {
            return Err(ScenarioError::invalid(
                path,
                "controller.period_s",
                format!("must be a whole multiple of dt_s = {dt_s}, got {p}"),
            ));
        }
        let finite = |r: &Reference| {
            r.position_earth_m.iter().all(|v| v.is_finite()) && r.yaw_rad.is_finite()
        };
        if !finite(&self.reference.at(0.0)) {
            return Err(ScenarioError::invalid(
                path,
                "controller",
                "x_m, y_m, altitude_m and yaw_deg must be finite",
            ));
        }
        for (i, sp) in self.reference.setpoints().iter().enumerate() {
            if !(sp.at_s.is_finite() && sp.at_s >= 0.0 && finite(&sp.reference)) {
                return Err(ScenarioError::invalid(
                    path,
                    format!("controller.setpoint[{}]", i + 1),
                    "at_s must be finite and >= 0, x_m, y_m, altitude_m and yaw_deg finite",
                ));
            }
        }
        Ok(())
    }
}
