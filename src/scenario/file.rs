//! The scenario file format and its checks: typed TOML, unknown keys rejected, units in key
//! names. Command-line overrides ([`Overrides`]) are applied to the parsed file before it is
//! checked, once.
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

use super::controller::{ControllerPlan, ControllerSpec};
use super::de::{exactly, exactly_opt, AttitudeDeg};
use super::error::ScenarioError;
use super::motors::MotorsSpec;
use super::pulses::{self, PulseSpec};
use super::sensors::{self, SensorsSpec};
use super::trajectory::TrajectorySpec;
use super::vehicles::{self, DownwashSpec, ObstacleTable, VehicleTable, VEHICLE_KEYS};
use super::wind::{self, WindSpec};
use crate::airframe::AirframeSource;
use crate::forces::ForceOptions;
use crate::frames::{EulerZyx, State};
use crate::input::{InputError, Pulse};
use crate::models::{GroundOptions, ModelKind};
use crate::sensors::SensorOptions;
use crate::sim::RunOptions;
use crate::wind::WindField;
use crate::world::Obstacle;
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::{Path, PathBuf};

fn default_duration() -> f64 {
    RunOptions::default().duration_s
}
fn default_dt() -> f64 {
    RunOptions::default().dt_s
}
fn default_sample() -> f64 {
    RunOptions::default().sample_s
}
/// The paper's start: 10 m up.
fn default_position() -> [f64; 3] {
    [0.0, 0.0, 10.0]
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
    #[serde(default = "default_position", deserialize_with = "exactly")]
    pub initial_position_m: [f64; 3],
    /// Initial attitude, deg (default level, yaw 0).
    #[serde(default)]
    pub initial_attitude_deg: AttitudeDeg,
    /// Initial body velocity `[u, v, w]`, m/s (default 0).
    #[serde(default, deserialize_with = "exactly")]
    pub initial_velocity_body_mps: [f64; 3],
    /// Initial body rates `[p, q, r]`, rad/s (default 0).
    #[serde(default, deserialize_with = "exactly")]
    pub initial_rates_body_radps: [f64; 3],
    /// Models to run (default all four).
    pub models: Option<Vec<ModelKind>>,
    /// Rectangular pulses on top of hover trim (or of `base_throttles`; in closed loop, added
    /// to the controller's output as a disturbance).
    #[serde(default, rename = "pulse")]
    pub pulses: Vec<PulseSpec>,
    /// Throttles to hold instead of hover trim, e.g. `[0, 0, 0, 0]`: motors off (default trim).
    #[serde(default, deserialize_with = "exactly_opt")]
    pub base_throttles: Option<[f64; 4]>,
    /// A ground plane at z = 0 for the rapier model (default none: open air).
    pub ground: Option<GroundSpec>,
    /// Wind for the rapier and full models (default none: still air).
    pub wind: Option<WindSpec>,
    /// A controller in the loop (default none: open loop).
    pub controller: Option<ControllerSpec>,
    /// A minimum-snap trajectory for the controller to fly (default none).
    pub trajectory: Option<TrajectorySpec>,
    /// Motor settings that replace the airframe's on every rotor (default none).
    pub motors: Option<MotorsSpec>,
    /// Sensors between the model and the controller (default none: the controller sees the
    /// true state).
    pub sensors: Option<SensorsSpec>,
    /// The vehicles of a world of several (default none: one vehicle, set by the keys above).
    #[serde(default, rename = "vehicle")]
    pub vehicles: Vec<VehicleTable>,
    /// Static obstacles (worlds of `[[vehicle]]` tables only).
    #[serde(default, rename = "obstacle")]
    pub obstacles: Vec<ObstacleTable>,
    /// The vehicles' downwash on each other (worlds only; default none).
    pub downwash: Option<DownwashSpec>,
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
    GroundOptions::default().friction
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
    /// Airframe: a file, or one of the airframes built into the binary.
    pub airframe: AirframeSource,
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
    /// Optional forces for rapier and full: ground effect (`[ground] ground_effect`).
    pub forces: ForceOptions,
    /// Wind, for rapier and full.
    pub wind: Option<WindField>,
    /// Controller in the loop.
    pub controller: Option<ControllerPlan>,
    /// Motor settings replacing the airframe's on every rotor.
    pub motors: Option<MotorsSpec>,
    /// Sensors between the model and the controller.
    pub sensors: Option<SensorOptions>,
    /// A world of several vehicles, from `[[vehicle]]` tables (`None`: the one vehicle the
    /// fields above describe). In a world the fields above that belong to a vehicle
    /// (airframe, initial state, pulses, throttles, controller) are the defaults each
    /// vehicle's own scenario was built from.
    pub world: Option<WorldPlan>,
}

/// The vehicles, obstacles and downwash of a world scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldPlan {
    /// Each vehicle's name and its own scenario: the file's shared settings (run, models,
    /// ground, motors, sensors) with its airframe, start, controller and pulses.
    pub vehicles: Vec<(String, Scenario)>,
    /// The obstacles.
    pub obstacles: Vec<Obstacle>,
    /// gym-pybullet-drones' downwash between the vehicles.
    pub downwash: bool,
}

/// Values given on the command line, which replace the file's.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Overrides {
    /// `models`.
    pub models: Option<Vec<ModelKind>>,
    /// `airframe` (relative to the current folder).
    pub airframe: Option<PathBuf>,
    /// `dt_s`.
    pub dt_s: Option<f64>,
    /// `duration_s`.
    pub duration_s: Option<f64>,
    /// `sample_s`.
    pub sample_s: Option<f64>,
    /// `motors.time_constant_s` (both ways).
    pub motor_time_constant_s: Option<f64>,
}

impl Overrides {
    fn apply(&self, file: &mut ScenarioFile) {
        if let Some(m) = &self.models {
            file.models = Some(m.clone());
        }
        if let Some(v) = self.dt_s {
            file.dt_s = v;
        }
        if let Some(v) = self.duration_s {
            file.duration_s = v;
        }
        if let Some(v) = self.sample_s {
            file.sample_s = v;
        }
        if let Some(v) = self.motor_time_constant_s {
            let m = file.motors.get_or_insert_with(MotorsSpec::default);
            m.time_constant_s = Some(v);
            m.time_constant_down_s = None;
        }
    }
}

impl Scenario {
    /// Reads and checks a scenario file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        Self::load_with(path, &Overrides::default())
    }

    /// Reads a scenario file, applies `overrides`, and checks the result.
    pub fn load_with(path: impl AsRef<Path>, overrides: &Overrides) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let text = crate::text::read_text_file(path).map_err(|error| ScenarioError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Self::parse_with(&text, path, overrides, false)
    }

    /// Parses scenario text; `path` names the file in errors and anchors the airframe path.
    pub fn parse(text: &str, path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        Self::parse_with(text, path.as_ref(), &Overrides::default(), false)
    }

    /// Parses scenario text, applies `overrides`, and checks the result. `builtin` scenarios
    /// take their airframe from the binary when it is one of the project's `models/`.
    pub(crate) fn parse_with(
        text: &str,
        path: &Path,
        overrides: &Overrides,
        builtin: bool,
    ) -> Result<Self, ScenarioError> {
        let mut file: ScenarioFile = toml::from_str(text).map_err(|e| ScenarioError::Parse {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?;
        overrides.apply(&mut file);
        let name = path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into());
        if file.vehicles.is_empty() {
            if let Some(key) = [
                (!file.obstacles.is_empty()).then_some("obstacle"),
                file.downwash.is_some().then_some("downwash"),
            ]
            .into_iter()
            .flatten()
            .next()
            {
                return Err(ScenarioError::invalid(
                    path,
                    key,
                    "belongs to a world of [[vehicle]] tables; this file has none",
                ));
            }
            return Self::from_file(file, name, path, overrides, builtin);
        }
        // A world: the keys of one vehicle belong in its [[vehicle]] table.
        let table: toml::Table = toml::from_str(text).map_err(|e| ScenarioError::Parse {
            path: path.to_path_buf(),
            message: e.to_string().trim_end().to_string(),
        })?;
        if let Some(key) = VEHICLE_KEYS.iter().find(|k| table.contains_key(**k)) {
            return Err(ScenarioError::invalid(
                path,
                *key,
                "belongs in each [[vehicle]] table when the file has them (the file's airframe and [controller] are the vehicles' defaults)",
            ));
        }
        if file
            .wind
            .as_ref()
            .and_then(|w| w.turbulence)
            .is_some_and(|t| t.altitude_m.is_none())
        {
            return Err(ScenarioError::invalid(
                path,
                "wind.turbulence.altitude_m",
                "is needed in a world of [[vehicle]] tables: one turbulence field blows on every vehicle, and its intensities and scales need one height",
            ));
        }
        vehicles::check_names(path, &file.vehicles, &file.obstacles)?;
        let obstacles = file
            .obstacles
            .iter()
            .map(|o| o.obstacle(path))
            .collect::<Result<Vec<_>, _>>()?;
        let mut plans = Vec::new();
        for (i, v) in file.vehicles.iter().enumerate() {
            let mut one = file.clone();
            one.vehicles = Vec::new();
            one.obstacles = Vec::new();
            one.downwash = None;
            if v.airframe.is_some() {
                one.airframe = v.airframe.clone();
            }
            one.initial_position_m = v.initial_position_m;
            one.initial_attitude_deg = v.initial_attitude_deg;
            if v.controller.is_some() {
                one.controller = v.controller.clone();
            }
            one.trajectory = v.trajectory.clone();
            one.pulses = v.pulses.clone();
            one.base_throttles = v.base_throttles;
            if let Some(s) = one.sensors.as_mut() {
                // Each vehicle's own noise: the file's seed plus its index.
                s.seed = s.seed.wrapping_add(i as u64);
            }
            if !v.initial_velocity_earth_mps.iter().all(|x| x.is_finite()) {
                return Err(ScenarioError::invalid(
                    path,
                    format!("vehicle '{}' initial_velocity_earth_mps", v.name),
                    format!("must be finite, got {:?}", v.initial_velocity_earth_mps),
                ));
            }
            let a = v.initial_attitude_deg;
            let q = EulerZyx {
                roll_rad: a.roll.to_radians(),
                pitch_rad: a.pitch.to_radians(),
                yaw_rad: a.yaw.to_radians(),
            }
            .q_earth_body();
            let body = q.inverse() * Vector3::from(v.initial_velocity_earth_mps);
            one.initial_velocity_body_mps = [body.x, body.y, body.z];
            let scenario = Self::from_file(one, name.clone(), path, overrides, builtin)
                .map_err(|e| vehicles::in_vehicle(&v.name, e))?;
            plans.push((v.name.clone(), scenario));
        }
        let downwash = file.downwash.is_some();
        let mut world = Self::from_file(file, name, path, overrides, builtin)?;
        world.world = Some(WorldPlan {
            vehicles: plans,
            obstacles,
            downwash,
        });
        Ok(world)
    }

    /// The scenario of a parsed single-vehicle `file` (a world's vehicle, or its defaults).
    fn from_file(
        file: ScenarioFile,
        name: String,
        path: &Path,
        overrides: &Overrides,
        builtin: bool,
    ) -> Result<Self, ScenarioError> {
        let airframe = match (&overrides.airframe, &file.airframe) {
            (Some(p), _) => AirframeSource::named(p),
            (None, Some(p)) => AirframeSource::resolve(p, path, builtin),
            (None, None) => AirframeSource::reference(),
        };
        let a = file.initial_attitude_deg;
        let controller = file
            .controller
            .as_ref()
            .map(|c| {
                c.plan(
                    path,
                    file.initial_position_m,
                    a.yaw,
                    file.trajectory.as_ref(),
                )
            })
            .transpose()?;
        if file.trajectory.is_some() && controller.is_none() {
            return Err(ScenarioError::invalid(
                path,
                "trajectory",
                "needs a [controller] to fly it (kind = \"se3\" feeds its flatness forward)"
                    .to_string(),
            ));
        }
        let wind = file
            .wind
            .as_ref()
            .map(|w| w.field(path, file.initial_position_m[2], file.dt_s))
            .transpose()?;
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
            pulses: file.pulses.iter().map(PulseSpec::pulse).collect(),
            base_throttles: file.base_throttles,
            ground: file.ground.map(|g| GroundOptions {
                friction: g.friction,
                restitution: g.restitution,
            }),
            forces: ForceOptions {
                ground_effect: file.ground.is_some_and(|g| g.ground_effect),
                ..ForceOptions::default()
            },
            wind,
            controller,
            motors: file.motors,
            sensors: file.sensors.map(|s| s.options()),
            world: None,
        };
        scenario.validate()?;
        Ok(scenario)
    }

    pub(crate) fn invalid(
        &self,
        key: impl Into<String>,
        problem: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError::invalid(&self.source, key, problem)
    }

    /// An input error, named by its scenario key (`pulse[2].start_s`).
    pub(crate) fn input_error(&self, e: InputError) -> ScenarioError {
        pulses::input_error(&self.source, e)
    }

    /// Checks every value that needs no airframe (the airframe's checks come with
    /// [`Scenario::prepare`](crate::scenario::Scenario::prepare)).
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
            if !crate::airframe::throttles_in_range(b) {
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
            c.check(&self.source, self.run.dt_s)?;
        }
        pulses::check(&self.source, &self.pulses)?;
        if let Some(m) = &self.motors {
            m.check()
                .map_err(|(key, problem)| self.invalid(key, problem))?;
        }
        if let Some(s) = &self.sensors {
            sensors::check(&self.source, s, self.run.dt_s)?;
        }
        if let Some(w) = &self.wind {
            wind::check(&self.source, w)?;
        }
        Ok(())
    }
}
