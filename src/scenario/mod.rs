//! Scenario files: typed TOML, unknown keys rejected, units in key names.
//!
//! ```toml
//! description = "Pitch impulse at t = 5 s (paper, Fig. 5)"
//! airframe = "../models/quadrotor.urdf"   # relative to this file
//! duration_s = 20.0
//! dt_s = 0.001
//! sample_s = 0.01
//! initial_position_m = [0.0, 0.0, 10.0]
//! models = ["rapier", "full", "nonlinear", "linear"]
//!
//! [[pulse]]
//! channel = "pitch"
//! start_s = 5.0
//! duration_s = 0.1
//! amplitude = 0.02
//! ```

use crate::airframe::{self, Airframe, AirframeError};
use crate::control::{CascadedPid, PidGains, Reference, ReferenceSchedule, Setpoint};
use crate::frames::{EulerZyx, State};
use crate::input::{Channel, InputError, InputSchedule, Pulse};
use crate::models::{build_with, CollisionGeometry, GroundOptions, ModelKind, RapierOptions};
use crate::sim::{run_with, whole_steps, Drive, RunError, RunOptions, StopCondition, Trajectory};
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The folder of the built-in scenarios (the project's `scenarios/`).
pub fn builtin_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

/// The reference airframe, used when a scenario names none.
pub fn reference_airframe_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("models")
        .join("quadrotor.urdf")
}

fn default_duration() -> f64 {
    20.0
}
fn default_dt() -> f64 {
    0.001
}
fn default_sample() -> f64 {
    0.01
}
fn default_position() -> [f64; 3] {
    [0.0, 0.0, 10.0]
}

/// Initial attitude by name, degrees.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AttitudeDeg {
    /// Roll φ, deg (default 0).
    #[serde(default)]
    pub roll: f64,
    /// Pitch θ, deg (default 0).
    #[serde(default)]
    pub pitch: f64,
    /// Yaw ψ, deg (default 0).
    #[serde(default)]
    pub yaw: f64,
}

/// One `[[pulse]]` table.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PulseSpec {
    /// `roll | pitch | yaw | heave` (eq 62 maneuver units) or `rotor1 .. rotor4` (throttle).
    pub channel: Channel,
    /// Start, s.
    pub start_s: f64,
    /// Length, s.
    pub duration_s: f64,
    /// Height, maneuver units or throttle.
    pub amplitude: f64,
}

/// A scenario file as written.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// One line shown by `scenario --list` and on the figure (default empty).
    #[serde(default)]
    pub description: String,
    /// Airframe URDF, relative to the scenario file (default: the reference airframe).
    pub airframe: Option<PathBuf>,
    /// Simulated time, s (default 20).
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    /// Integration step, s (default 0.001).
    #[serde(default = "default_dt")]
    pub dt_s: f64,
    /// Output period, s, a whole number of steps (default 0.01).
    #[serde(default = "default_sample")]
    pub sample_s: f64,
    /// Initial centre-of-mass position, earth frame, m (default [0, 0, 10]).
    #[serde(default = "default_position")]
    pub initial_position_m: [f64; 3],
    /// Initial attitude, deg (default level, yaw 0).
    #[serde(default)]
    pub initial_attitude_deg: AttitudeDeg,
    /// Initial body velocity `[u, v, w]`, m/s (default 0).
    #[serde(default)]
    pub initial_velocity_body_mps: [f64; 3],
    /// Initial body rates `[p, q, r]`, rad/s (default 0).
    #[serde(default)]
    pub initial_rates_body_radps: [f64; 3],
    /// Models to run (default all four).
    pub models: Option<Vec<ModelKind>>,
    /// Rectangular pulses on top of hover trim (or of `base_throttles`; in closed loop, added
    /// to the controller's output as a disturbance).
    #[serde(default, rename = "pulse")]
    pub pulses: Vec<PulseSpec>,
    /// Throttles to hold instead of hover trim, e.g. `[0, 0, 0, 0]`: motors off (default trim).
    pub base_throttles: Option<[f64; 4]>,
    /// A ground plane at z = 0 for the rapier model (default none: open air).
    pub ground: Option<GroundSpec>,
    /// A controller in the loop (default none: open loop).
    pub controller: Option<ControllerSpec>,
}

/// The `[ground]` table.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GroundSpec {
    /// Coulomb friction coefficient (default 0.8).
    #[serde(default = "default_friction")]
    pub friction: f64,
    /// Restitution coefficient in [0, 1] (default 0).
    #[serde(default)]
    pub restitution: f64,
    /// Cheeseman-Bennett ground effect on each rotor (default false; needs rotor radii).
    #[serde(default)]
    pub ground_effect: bool,
}

fn default_friction() -> f64 {
    0.8
}

/// The `[controller]` table: the cascaded PID and its reference.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ControllerSpec {
    /// Controller type; `"cascaded_pid"` is the one shipped (default).
    #[serde(default = "default_controller_kind")]
    pub kind: String,
    /// Controller period, s, a whole number of steps (default 0.004: 250 Hz).
    #[serde(default = "default_controller_period")]
    pub period_s: f64,
    /// Initial altitude reference, m (default: the initial elevation).
    pub altitude_m: Option<f64>,
    /// Initial heading reference, deg (default: the initial yaw).
    pub yaw_deg: Option<f64>,
    /// Changes of the reference over time.
    #[serde(default, rename = "setpoint")]
    pub setpoints: Vec<SetpointSpec>,
}

fn default_controller_kind() -> String {
    "cascaded_pid".into()
}
fn default_controller_period() -> f64 {
    0.004
}

/// One `[[controller.setpoint]]`: from `at_s` on, hold these (unset keys keep their value).
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SetpointSpec {
    /// When it takes effect, s.
    pub at_s: f64,
    /// Altitude reference, m.
    pub altitude_m: Option<f64>,
    /// Heading reference, deg.
    pub yaw_deg: Option<f64>,
    /// Land: descend at the landing rate and cut the motors at touch-down (default false).
    #[serde(default)]
    pub land: bool,
}

/// A controller ready to build.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerPlan {
    /// Gains (period included).
    pub gains: PidGains,
    /// Reference over time.
    pub reference: ReferenceSchedule,
}

/// A scenario ready to run.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name: the file stem.
    pub name: String,
    /// File it came from.
    pub source: PathBuf,
    /// One-line description.
    pub description: String,
    /// Airframe file.
    pub airframe: PathBuf,
    /// Step, duration and output period.
    pub run: RunOptions,
    /// Initial state.
    pub initial: State,
    /// Models to run, in report order.
    pub models: Vec<ModelKind>,
    /// Pulses.
    pub pulses: Vec<Pulse>,
    /// Throttles held instead of trim (open loop).
    pub base_throttles: Option<[f64; 4]>,
    /// Ground plane for the rapier model.
    pub ground: Option<GroundOptions>,
    /// Controller in the loop.
    pub controller: Option<ControllerPlan>,
}

/// Why a scenario was refused or failed.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("{path}: cannot read: {error}")]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{path}: {message}")]
    Parse { path: PathBuf, message: String },
    #[error("{path}: {key}: {problem}")]
    Invalid {
        path: PathBuf,
        key: String,
        problem: String,
    },
    #[error(transparent)]
    Airframe(#[from] AirframeError),
    #[error("{path}: {error}")]
    Run { path: PathBuf, error: RunError },
}

impl Scenario {
    /// Reads and checks a scenario file.
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|error| ScenarioError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Self::parse(&text, path)
    }

    /// Parses scenario text; `path` names the file in errors and anchors the airframe path.
    pub fn parse(text: &str, path: &Path) -> Result<Self, ScenarioError> {
        let file: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError::Parse {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?;
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into());
        let airframe = match &file.airframe {
            Some(p) => resolve_airframe(p, path),
            None => reference_airframe_path(),
        };
        let a = file.initial_attitude_deg;
        let controller = match &file.controller {
            None => None,
            Some(c) => {
                if c.kind != "cascaded_pid" {
                    return Err(ScenarioError::Invalid {
                        path: path.to_path_buf(),
                        key: "controller.kind".into(),
                        problem: format!("unknown controller '{}'; known: cascaded_pid", c.kind),
                    });
                }
                let mut current = Reference {
                    altitude_m: c.altitude_m.unwrap_or(file.initial_position_m[2]),
                    yaw_rad: c.yaw_deg.unwrap_or(a.yaw).to_radians(),
                    land: false,
                };
                let initial = current;
                let mut sorted = c.setpoints.clone();
                sorted.sort_by(|x, y| x.at_s.total_cmp(&y.at_s));
                let setpoints = sorted
                    .iter()
                    .map(|sp| {
                        current.altitude_m = sp.altitude_m.unwrap_or(current.altitude_m);
                        current.yaw_rad =
                            sp.yaw_deg.map(f64::to_radians).unwrap_or(current.yaw_rad);
                        current.land = sp.land;
                        Setpoint {
                            at_s: sp.at_s,
                            reference: current,
                        }
                    })
                    .collect();
                Some(ControllerPlan {
                    gains: PidGains {
                        period_s: c.period_s,
                        ..PidGains::default()
                    },
                    reference: ReferenceSchedule::new(initial, setpoints),
                })
            }
        };
        let scenario = Self {
            name,
            source: path.to_path_buf(),
            description: file.description,
            airframe,
            run: RunOptions {
                dt_s: file.dt_s,
                duration_s: file.duration_s,
                sample_s: file.sample_s,
            },
            initial: State {
                position_earth_m: Vector3::from(file.initial_position_m),
                attitude: EulerZyx {
                    roll_rad: a.roll.to_radians(),
                    pitch_rad: a.pitch.to_radians(),
                    yaw_rad: a.yaw.to_radians(),
                },
                velocity_body_mps: Vector3::from(file.initial_velocity_body_mps),
                rates_body_radps: Vector3::from(file.initial_rates_body_radps),
            },
            models: file.models.unwrap_or_else(|| ModelKind::ALL.to_vec()),
            pulses: file
                .pulses
                .iter()
                .map(|p| Pulse {
                    channel: p.channel,
                    start_s: p.start_s,
                    duration_s: p.duration_s,
                    amplitude: p.amplitude,
                })
                .collect(),
            base_throttles: file.base_throttles,
            ground: file.ground.map(|g| GroundOptions {
                friction: g.friction,
                restitution: g.restitution,
                ground_effect: g.ground_effect,
            }),
            controller,
        };
        scenario.validate()?;
        Ok(scenario)
    }

    fn invalid(&self, key: impl Into<String>, problem: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            path: self.source.clone(),
            key: key.into(),
            problem: problem.into(),
        }
    }

    /// An input error, named by its scenario key (`pulse[2].start_s`).
    fn input_error(&self, e: InputError) -> ScenarioError {
        match e {
            InputError::BadPulse {
                index,
                field,
                extra,
                value,
            } => self.invalid(
                format!("pulse[{}].{field}", index + 1),
                format!("must be finite{extra}, got {value}"),
            ),
            other => self.invalid("pulse", other.to_string()),
        }
    }

    /// Checks every value; call again after changing fields (command-line overrides).
    pub fn validate(&self) -> Result<(), ScenarioError> {
        let finite = |key: &str, v: &[f64]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(())
            } else {
                Err(self.invalid(key, format!("must be finite, got {v:?}")))
            }
        };
        self.run.steps().map_err(|error| ScenarioError::Run {
            path: self.source.clone(),
            error,
        })?;
        finite(
            "initial_position_m",
            self.initial.position_earth_m.as_slice(),
        )?;
        let a = &self.initial.attitude;
        finite(
            "initial_attitude_deg",
            &[a.roll_rad, a.pitch_rad, a.yaw_rad],
        )?;
        if a.pitch_rad.abs() >= std::f64::consts::FRAC_PI_2 {
            return Err(self.invalid(
                "initial_attitude_deg.pitch",
                "must lie strictly between -90 and 90 degrees",
            ));
        }
        finite(
            "initial_velocity_body_mps",
            self.initial.velocity_body_mps.as_slice(),
        )?;
        finite(
            "initial_rates_body_radps",
            self.initial.rates_body_radps.as_slice(),
        )?;
        if self.models.is_empty() {
            return Err(self.invalid(
                "models",
                "names no model; known: rapier, full, nonlinear, linear",
            ));
        }
        for (i, m) in self.models.iter().enumerate() {
            if self.models[..i].contains(m) {
                return Err(self.invalid("models", format!("names '{m}' twice")));
            }
        }
        if let Some(b) = &self.base_throttles {
            if b.iter()
                .any(|d| !(d.is_finite() && (0.0..=1.0).contains(d)))
            {
                return Err(self.invalid(
                    "base_throttles",
                    format!("each must be a finite number in [0, 1], got {b:?}"),
                ));
            }
        }
        if let Some(g) = &self.ground {
            if !(g.friction.is_finite() && g.friction >= 0.0) {
                return Err(self.invalid(
                    "ground.friction",
                    format!("must be a finite number >= 0, got {}", g.friction),
                ));
            }
            if !(g.restitution.is_finite() && (0.0..=1.0).contains(&g.restitution)) {
                return Err(self.invalid(
                    "ground.restitution",
                    format!("must be a number in [0, 1], got {}", g.restitution),
                ));
            }
        }
        if let Some(c) = &self.controller {
            let p = c.gains.period_s;
            if whole_steps(p, self.run.dt_s).is_none() {
                return Err(self.invalid(
                    "controller.period_s",
                    format!(
                        "must be a whole multiple of dt_s = {}, got {p}",
                        self.run.dt_s
                    ),
                ));
            }
            let r = c.reference.at(0.0);
            if !(r.altitude_m.is_finite() && r.yaw_rad.is_finite()) {
                return Err(self.invalid("controller", "altitude_m and yaw_deg must be finite"));
            }
            for (i, sp) in c.reference.setpoints().iter().enumerate() {
                let r = sp.reference;
                if !(sp.at_s.is_finite()
                    && sp.at_s >= 0.0
                    && r.altitude_m.is_finite()
                    && r.yaw_rad.is_finite())
                {
                    return Err(self.invalid(
                        format!("controller.setpoint[{}]", i + 1),
                        "at_s must be finite and >= 0, altitude_m and yaw_deg finite",
                    ));
                }
            }
        }
        for (i, p) in self.pulses.iter().enumerate() {
            p.check(i).map_err(|e| self.input_error(e))?;
        }
        Ok(())
    }

    /// Loads the airframe and runs every model. With a ground, the analytic models (which have
    /// none) run only until their collision geometry reaches z = 0, and not at all when they
    /// start on the ground; `Outcome::notes` says so.
    pub fn simulate(&self) -> Result<Outcome, ScenarioError> {
        self.validate()?;
        let airframe = airframe::urdf::load(&self.airframe)?;
        if self.ground.is_some_and(|g| g.ground_effect) {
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
                        self.airframe.display()
                    ),
                ));
            }
        }
        let base = self.base_throttles.unwrap_or_else(|| airframe.hover_trim());
        let schedule = InputSchedule::with_base(&airframe, base, &self.pulses, self.run.dt_s)
            .map_err(|e| self.input_error(e))?;
        let mut trajectories = Vec::with_capacity(self.models.len());
        let mut notes = Vec::new();
        let started = Instant::now();
        let geometry = CollisionGeometry::new(&airframe);
        let no_ground = |s: &State| {
            geometry
                .lowest_point_m(s)
                .filter(|z| *z <= 0.0)
                .map(|_| "reached the ground, which this model does not have".to_string())
        };
        for kind in &self.models {
            let analytic_with_ground = self.ground.is_some() && *kind != ModelKind::Rapier;
            if analytic_with_ground && no_ground(&self.initial).is_some() {
                notes.push(format!(
                    "{kind}: not run: it starts on the ground, and the {kind} model has no ground"
                ));
                continue;
            }
            let rapier = RapierOptions {
                ground: self.ground,
                ..RapierOptions::default()
            };
            let mut model = build_with(*kind, &airframe, &self.initial, rapier);
            let stop: Option<StopCondition<'_>> = if analytic_with_ground {
                Some(&no_ground)
            } else {
                None
            };
            let mut pid = self
                .controller
                .as_ref()
                .map(|c| (CascadedPid::new(&airframe, c.gains), &c.reference));
            let drive = match pid.as_mut() {
                Some((controller, reference)) => Drive::ClosedLoop {
                    controller,
                    reference,
                    disturbance: &schedule,
                },
                None => Drive::OpenLoop(&schedule),
            };
            let t = run_with(model.as_mut(), drive, &self.run, stop).map_err(|error| {
                ScenarioError::Run {
                    path: self.source.clone(),
                    error,
                }
            })?;
            if let (Some(why), Some(last)) = (&t.stopped, t.samples.last()) {
                notes.push(format!("{kind}: stopped at t = {} s: it {why}", last.t_s));
            }
            trajectories.push(t);
        }
        Ok(Outcome {
            scenario: self.clone(),
            airframe,
            trajectories,
            notes,
            wall_time: started.elapsed(),
        })
    }
}

/// The result of running a scenario.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// What ran.
    pub scenario: Scenario,
    /// The airframe it ran on.
    pub airframe: Airframe,
    /// One trajectory per model that ran, in the scenario's order.
    pub trajectories: Vec<Trajectory>,
    /// What was not run, or stopped early, and why.
    pub notes: Vec<String>,
    /// Wall-clock time of the simulation itself.
    pub wall_time: Duration,
}

/// Where a scenario's `airframe` points: relative to the scenario file; if no file is there,
/// relative to the current folder, then to the built-in scenarios' folder (so a copy of a
/// built-in saved elsewhere still finds `../models/quadrotor.urdf`). When none exists the
/// path relative to the file is returned, and loading it reports that path.
pub fn resolve_airframe(airframe: &Path, scenario_file: &Path) -> PathBuf {
    if airframe.is_absolute() {
        return airframe.to_path_buf();
    }
    let beside = scenario_file
        .parent()
        .unwrap_or(Path::new("."))
        .join(airframe);
    [
        beside.clone(),
        airframe.to_path_buf(),
        builtin_dir().join(airframe),
    ]
    .into_iter()
    .find(|p| p.is_file())
    .unwrap_or(beside)
}

/// Built-in scenarios: every `.toml` in [`builtin_dir`], sorted by name.
pub fn builtins() -> Result<Vec<(String, PathBuf)>, ScenarioError> {
    let dir = builtin_dir();
    let entries = std::fs::read_dir(&dir).map_err(|error| ScenarioError::Io {
        path: dir.clone(),
        error,
    })?;
    let mut out: Vec<(String, PathBuf)> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .filter_map(|p| Some((p.file_stem()?.to_string_lossy().into_owned(), p)))
        .collect();
    out.sort();
    Ok(out)
}
