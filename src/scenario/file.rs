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

use super::builtin::AirframeSource;
use crate::airframe::AirframeError;
use crate::control::{LqrWeights, PidGains, Reference, ReferencePath, ReferenceSchedule, Setpoint};
use crate::frames::{EulerZyx, State};
use crate::input::{Channel, InputError, Pulse};
use crate::models::{GroundOptions, ModelKind};
use crate::sensors::{ImuNoise, PoseNoise, SensorError, SensorOptions, MAX_LATENCY_STEPS};
use crate::sim::{whole_steps, RunError, RunOptions};
use crate::wind::{Dryden, DrydenParams, Gust, WindField};
use nalgebra::Vector3;
use serde::{Deserialize, Deserializer};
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

/// An array of exactly `N` numbers: serde's own fixed-size arrays ignore extra elements, so
/// `initial_position_m = [0, 0, 10, 5]` would pass silently.
fn exactly<'de, D: Deserializer<'de>, const N: usize>(d: D) -> Result<[f64; N], D::Error> {
    let v = Vec::<f64>::deserialize(d)?;
    let n = v.len();
    v.try_into()
        .map_err(|_| serde::de::Error::custom(format!("expected an array of {N} numbers, got {n}")))
}

fn exactly_opt<'de, D: Deserializer<'de>, const N: usize>(
    d: D,
) -> Result<Option<[f64; N]>, D::Error> {
    exactly::<D, N>(d).map(Some)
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
    /// Motor settings that replace the airframe's on every rotor (default none).
    pub motors: Option<MotorsSpec>,
    /// Sensors between the model and the controller (default none: the controller sees the
    /// true state).
    pub sensors: Option<SensorsSpec>,
}

/// The `[sensors]` table.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct SensorsSpec {
    /// Seed of the noise (default 0).
    #[serde(default)]
    pub seed: u64,
    /// Delay from measurement to controller, s, a whole number of steps (default 0).
    #[serde(default)]
    pub latency_s: f64,
    /// `[sensors.imu]` noise densities (default none).
    #[serde(default)]
    pub imu: ImuSpec,
    /// `[sensors.pose]` motion-capture noise (default none).
    #[serde(default)]
    pub pose: PoseSpec,
}

/// `[sensors.imu]`: noise densities and bias random walks, each default 0.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct ImuSpec {
    /// Gyro white noise, rad/s/√Hz.
    pub gyro_noise_density_radps_per_sqrt_hz: f64,
    /// Accelerometer white noise, m/s²/√Hz.
    pub accel_noise_density_mps2_per_sqrt_hz: f64,
    /// Gyro bias random walk, rad/s²/√Hz.
    pub gyro_bias_random_walk_radps2_per_sqrt_hz: f64,
    /// Accelerometer bias random walk, m/s³/√Hz.
    pub accel_bias_random_walk_mps3_per_sqrt_hz: f64,
}

/// `[sensors.pose]`: motion-capture noise, standard deviations per axis, each default 0.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields, default)]
pub struct PoseSpec {
    /// Position, m.
    pub position_noise_std_m: f64,
    /// Attitude (a body-axes rotation vector), rad.
    pub attitude_noise_std_rad: f64,
    /// Velocity, body axes, m/s.
    pub velocity_noise_std_mps: f64,
}

impl SensorsSpec {
    /// The sensor options these keys give.
    pub fn options(&self) -> SensorOptions {
        let (i, p) = (&self.imu, &self.pose);
        SensorOptions {
            seed: self.seed,
            latency_s: self.latency_s,
            imu: ImuNoise {
                gyro_noise_density_radps_per_sqrt_hz: i.gyro_noise_density_radps_per_sqrt_hz,
                accel_noise_density_mps2_per_sqrt_hz: i.accel_noise_density_mps2_per_sqrt_hz,
                gyro_bias_random_walk_radps2_per_sqrt_hz: i
                    .gyro_bias_random_walk_radps2_per_sqrt_hz,
                accel_bias_random_walk_mps3_per_sqrt_hz: i.accel_bias_random_walk_mps3_per_sqrt_hz,
            },
            pose: PoseNoise {
                position_noise_std_m: p.position_noise_std_m,
                attitude_noise_std_rad: p.attitude_noise_std_rad,
                velocity_noise_std_mps: p.velocity_noise_std_mps,
            },
        }
    }
}

/// The `[motors]` table: replaces these `<quadsim_rotor>` values on all four rotors.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct MotorsSpec {
    /// Rotor speed at full throttle ω_max, rad/s (default: the airframe's).
    pub max_speed_radps: Option<f64>,
    /// Spin-up time constant τ of `ω̇ = (ω_cmd - ω)/τ`, s; 0: no lag (default: the airframe's).
    pub time_constant_s: Option<f64>,
    /// Spin-down time constant, s (default: `time_constant_s` when that is given, else the
    /// airframe's).
    pub time_constant_down_s: Option<f64>,
}

impl MotorsSpec {
    /// Each given value, checked (finite, ω_max > 0, τ >= 0), with its key.
    pub(crate) fn check(&self) -> Result<(), (String, String)> {
        if let Some(w) = self.max_speed_radps {
            if !(w.is_finite() && w > 0.0) {
                return Err((
                    "motors.max_speed_radps".into(),
                    format!("must be a finite number > 0 rad/s, got {w}"),
                ));
            }
        }
        for (key, v) in [
            ("motors.time_constant_s", self.time_constant_s),
            ("motors.time_constant_down_s", self.time_constant_down_s),
        ] {
            if let Some(v) = v {
                if !(v.is_finite() && v >= 0.0) {
                    return Err((
                        key.into(),
                        format!("must be a finite number >= 0 s, got {v}"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// `airframe` with these values on every rotor.
    pub fn apply(&self, airframe: &mut crate::airframe::Airframe) {
        for r in &mut airframe.rotors {
            if let Some(w) = self.max_speed_radps {
                r.max_speed_radps = Some(w);
            }
            if let Some(t) = self.time_constant_s {
                r.motor_time_constant_s = t;
                r.motor_time_constant_down_s = t;
            }
            if let Some(t) = self.time_constant_down_s {
                r.motor_time_constant_down_s = t;
            }
        }
    }
}

/// The `[wind]` table: a steady wind and `[[wind.gust]]`s.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct WindSpec {
    /// Steady wind, earth frame, m/s (default 0).
    #[serde(default, deserialize_with = "exactly")]
    pub velocity_earth_mps: [f64; 3],
    /// Discrete 1 - cosine gusts.
    #[serde(default, rename = "gust")]
    pub gusts: Vec<GustSpec>,
    /// Turbulence on top.
    pub turbulence: Option<TurbulenceSpec>,
}

/// The turbulence models.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum TurbulenceModel {
    /// MIL-F-8785C Dryden, low-altitude forms.
    Dryden,
}

/// The `[wind.turbulence]` table.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TurbulenceSpec {
    /// `"dryden"`.
    pub model: TurbulenceModel,
    /// Wind speed at 20 ft (6.1 m), m/s: sets the intensities (σ_w = 0.1 W₂₀).
    pub wind_speed_at_6m_mps: f64,
    /// Generator seed.
    pub seed: u64,
    /// Height for the intensities and scales, m (default: the initial elevation).
    pub altitude_m: Option<f64>,
    /// Convection speed of the frozen turbulence, m/s (default: wind_speed_at_6m_mps).
    pub airspeed_mps: Option<f64>,
}

/// One `[[wind.gust]]`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GustSpec {
    /// When it starts, s.
    pub start_s: f64,
    /// How long it lasts, s.
    pub duration_s: f64,
    /// Its peak, halfway through, earth frame, m/s.
    #[serde(deserialize_with = "exactly")]
    pub peak_earth_mps: [f64; 3],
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

/// Which controller a `[controller]` table asks for.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ControllerKind {
    /// The cascaded PID; its gains in `[controller.pid]`.
    CascadedPid,
    /// Discrete LQR designed on the linear model; its weights in `[controller.lqr]`.
    Lqr,
}

/// The `[controller]` table: which controller, its period and its reference; the gains of
/// the kind in a sub-table named after it (`[controller.pid]` or `[controller.lqr]`), whose
/// unknown keys are rejected.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ControllerSpec {
    /// `"cascaded_pid"` or `"lqr"`.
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
    /// A path to follow from its `start_s` on (position, velocity and acceleration).
    pub path: Option<PathSpec>,
}

/// The `[controller.path]` table, by `shape`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(tag = "shape", rename_all = "snake_case")]
pub enum PathSpec {
    /// A straight segment at a given speed.
    Line(LineSpec),
    /// A horizontal circle.
    Circle(LoopSpec),
    /// A figure-8 (lemniscate of Gerono), width 2 radius_m along x.
    Figure8(LoopSpec),
}

/// `shape = "line"`: from the reference position at `start_s` to `to_m`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LineSpec {
    /// When it starts, s.
    pub start_s: f64,
    /// End point, earth frame, m.
    #[serde(deserialize_with = "exactly")]
    pub to_m: [f64; 3],
    /// Speed, m/s.
    pub speed_mps: f64,
}

/// `shape = "circle"` or `"figure8"`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct LoopSpec {
    /// When it starts, s.
    pub start_s: f64,
    /// Radius (circle) or half-width along x (figure-8), m.
    pub radius_m: f64,
    /// Time per lap, s.
    pub period_s: f64,
    /// Laps (default 1).
    #[serde(default = "one")]
    pub laps: f64,
    /// Centre, earth frame, m (default: the reference position before the path; for a
    /// circle, the start point is the centre plus radius_m along x).
    #[serde(default, deserialize_with = "exactly_opt")]
    pub center_m: Option<[f64; 3]>,
}

fn one() -> f64 {
    1.0
}

impl PathSpec {
    /// When it starts, s.
    pub fn start_s(&self) -> f64 {
        match self {
            PathSpec::Line(l) => l.start_s,
            PathSpec::Circle(c) | PathSpec::Figure8(c) => c.start_s,
        }
    }

    /// The path, starting from `from` (the reference position before it), or the key at
    /// fault and why.
    pub fn path(&self, from: Vector3<f64>) -> Result<ReferencePath, (String, String)> {
        let positive = |key: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(v)
            } else {
                Err((
                    format!("controller.path.{key}"),
                    format!("must be a finite number > 0, got {v}"),
                ))
            }
        };
        let start = |v: f64| {
            if v.is_finite() && v >= 0.0 {
                Ok(v)
            } else {
                Err((
                    "controller.path.start_s".to_string(),
                    format!("must be a finite number >= 0, got {v}"),
                ))
            }
        };
        let finite3 = |key: &str, v: [f64; 3]| {
            if v.iter().all(|x| x.is_finite()) {
                Ok(Vector3::from(v))
            } else {
                Err((
                    format!("controller.path.{key}"),
                    format!("must be finite, got {v:?}"),
                ))
            }
        };
        Ok(match self {
            PathSpec::Line(l) => ReferencePath::Line {
                from_m: from,
                to_m: finite3("to_m", l.to_m)?,
                speed_mps: positive("speed_mps", l.speed_mps)?,
                start_s: start(l.start_s)?,
            },
            PathSpec::Circle(c) | PathSpec::Figure8(c) => {
                let center_m = match c.center_m {
                    Some(v) => finite3("center_m", v)?,
                    None => from,
                };
                let (radius_m, period_s, laps, start_s) = (
                    positive("radius_m", c.radius_m)?,
                    positive("period_s", c.period_s)?,
                    positive("laps", c.laps)?,
                    start(c.start_s)?,
                );
                if matches!(self, PathSpec::Circle(_)) {
                    ReferencePath::Circle {
                        center_m,
                        radius_m,
                        period_s,
                        laps,
                        start_s,
                    }
                } else {
                    ReferencePath::Figure8 {
                        center_m,
                        radius_m,
                        period_s,
                        laps,
                        start_s,
                    }
                }
            }
        })
    }
}

fn default_controller_period() -> f64 {
    PidGains::default().period_s
}

/// Weights of the 12 states by name (unset: the default weight).
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StateValues {
    pub x: Option<f64>,
    pub y: Option<f64>,
    pub z: Option<f64>,
    pub roll: Option<f64>,
    pub pitch: Option<f64>,
    pub yaw: Option<f64>,
    pub u: Option<f64>,
    pub v: Option<f64>,
    pub w: Option<f64>,
    pub p: Option<f64>,
    pub q: Option<f64>,
    pub r: Option<f64>,
}

impl StateValues {
    fn fill(&self, defaults: [f64; 12]) -> [f64; 12] {
        let given = [
            self.x, self.y, self.z, self.roll, self.pitch, self.yaw, self.u, self.v, self.w,
            self.p, self.q, self.r,
        ];
        let mut out = defaults;
        for (o, g) in out.iter_mut().zip(given) {
            if let Some(v) = g {
                *o = v;
            }
        }
        out
    }
}

/// Names of the 12 states, in the order of [`crate::frames::idx`].
pub const STATE_NAMES: [&str; 12] = [
    "x", "y", "z", "roll", "pitch", "yaw", "u", "v", "w", "p", "q", "r",
];

/// Maximum deviations by state for Bryson's rule, in the state's units (m, rad, m/s, rad/s).
pub type StateMaxima = StateValues;

/// The `[controller.lqr]` table: the diagonal of Q by state name and of R by rotor, or
/// Bryson-style maximum deviations (`Q_ii = 1/max_i²`); unset entries take
/// [`LqrWeights::default`]'s.
#[derive(Debug, Clone, Copy, Default, Deserialize, PartialEq)]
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
}

impl LqrSpec {
    /// The weights, or the key at fault and why.
    pub fn weights(&self) -> Result<LqrWeights, (String, String)> {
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
                for (name, v) in STATE_NAMES.iter().zip(maxima) {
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
        for (name, v) in STATE_NAMES.iter().zip(q_diag) {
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
    /// LQR with these weights, designed when the airframe is known.
    Lqr(LqrWeights),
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
    /// Wind, for rapier and full.
    pub wind: Option<WindField>,
    /// The file asked for turbulence (checked against `wind`).
    pub turbulence_requested: bool,
    /// Controller in the loop.
    pub controller: Option<ControllerPlan>,
    /// Motor settings replacing the airframe's on every rotor.
    pub motors: Option<MotorsSpec>,
    /// Sensors between the model and the controller.
    pub sensors: Option<SensorOptions>,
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
    #[error("two scenarios of this invocation are named '{name}' ({first} and {second}): their outputs would overwrite each other; rename one file")]
    DuplicateName {
        name: String,
        first: PathBuf,
        second: PathBuf,
    },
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
    pub fn load(path: &Path) -> Result<Self, ScenarioError> {
        Self::load_with(path, &Overrides::default())
    }

    /// Reads a scenario file, applies `overrides`, and checks the result.
    pub fn load_with(path: &Path, overrides: &Overrides) -> Result<Self, ScenarioError> {
        let text = std::fs::read_to_string(path).map_err(|error| ScenarioError::Io {
            path: path.to_path_buf(),
            error,
        })?;
        Self::parse_with(&text, path, overrides, false)
    }

    /// Parses scenario text; `path` names the file in errors and anchors the airframe path.
    pub fn parse(text: &str, path: &Path) -> Result<Self, ScenarioError> {
        Self::parse_with(text, path, &Overrides::default(), false)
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
        let airframe = match (&overrides.airframe, &file.airframe) {
            (Some(p), _) => AirframeSource::File(p.clone()),
            (None, Some(p)) => AirframeSource::resolve(p, path, builtin),
            (None, None) => AirframeSource::reference(),
        };
        let a = file.initial_attitude_deg;
        let controller = match &file.controller {
            None => None,
            Some(c) => {
                let invalid = |key: &str, problem: String| ScenarioError::Invalid {
                    path: path.to_path_buf(),
                    key: key.into(),
                    problem,
                };
                let choice = match c.kind {
                    ControllerKind::CascadedPid => {
                        if c.lqr.is_some() {
                            return Err(invalid(
                                "controller.lqr",
                                "belongs to kind = \"lqr\"; this controller is cascaded_pid (its gains go in [controller.pid])".into(),
                            ));
                        }
                        let gains = PidGains {
                            period_s: c.period_s,
                            ..c.pid.unwrap_or_default()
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
                        if c.pid.is_some() {
                            return Err(invalid(
                                "controller.pid",
                                "belongs to kind = \"cascaded_pid\"; this controller is lqr (its weights go in [controller.lqr])".into(),
                            ));
                        }
                        if let Some(i) = c.setpoints.iter().position(|s| s.land) {
                            return Err(invalid(
                                &format!("controller.setpoint[{}].land", i + 1),
                                "landing is the cascaded PID's; the LQR holds hover points".into(),
                            ));
                        }
                        let weights = c
                            .lqr
                            .unwrap_or_default()
                            .weights()
                            .map_err(|(key, problem)| invalid(&key, problem))?;
                        ControllerChoice::Lqr(weights)
                    }
                };
                let p0 = file.initial_position_m;
                let mut current = Reference {
                    position_earth_m: Vector3::new(
                        c.x_m.unwrap_or(p0[0]),
                        c.y_m.unwrap_or(p0[1]),
                        c.altitude_m.unwrap_or(p0[2]),
                    ),
                    yaw_rad: c.yaw_deg.unwrap_or(a.yaw).to_radians(),
                    ..Reference::default()
                };
                let initial = current;
                let mut sorted = c.setpoints.clone();
                sorted.sort_by(|x, y| x.at_s.total_cmp(&y.at_s));
                let setpoints = sorted
                    .iter()
                    .map(|sp| {
                        let p = &mut current.position_earth_m;
                        p.x = sp.x_m.unwrap_or(p.x);
                        p.y = sp.y_m.unwrap_or(p.y);
                        p.z = sp.altitude_m.unwrap_or(p.z);
                        current.yaw_rad =
                            sp.yaw_deg.map(f64::to_radians).unwrap_or(current.yaw_rad);
                        current.land = sp.land;
                        Setpoint {
                            at_s: sp.at_s,
                            reference: current,
                        }
                    })
                    .collect();
                let mut reference = ReferenceSchedule::new(initial, setpoints);
                if let Some(p) = &c.path {
                    let from = reference.at(p.start_s()).position_earth_m;
                    let path = p
                        .path(from)
                        .map_err(|(key, problem)| invalid(&key, problem))?;
                    reference = reference.with_path(path);
                }
                Some(ControllerPlan {
                    choice,
                    period_s: c.period_s,
                    reference,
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
            wind: file.wind.as_ref().map(|w| WindField {
                turbulence: w.turbulence.and_then(|t| {
                    let along = Vector3::new(w.velocity_earth_mps[0], w.velocity_earth_mps[1], 0.0);
                    let along = if along.norm() > 0.0 {
                        along.normalize()
                    } else {
                        Vector3::x()
                    };
                    let params = DrydenParams {
                        wind_speed_at_6m_mps: t.wind_speed_at_6m_mps,
                        altitude_m: t.altitude_m.unwrap_or(file.initial_position_m[2]),
                        airspeed_mps: t.airspeed_mps.unwrap_or(t.wind_speed_at_6m_mps),
                        along_earth: along,
                        seed: t.seed,
                        dt_s: file.dt_s,
                    };
                    // Checked here, before building: speeds and the step finite and > 0.
                    let ok = [
                        params.wind_speed_at_6m_mps,
                        params.airspeed_mps,
                        params.dt_s,
                    ]
                    .iter()
                    .all(|v| v.is_finite() && *v > 0.0)
                        && params.altitude_m.is_finite();
                    ok.then(|| Dryden::new(params))
                }),
                steady_earth_mps: Vector3::from(w.velocity_earth_mps),
                gusts: w
                    .gusts
                    .iter()
                    .map(|g| Gust {
                        start_s: g.start_s,
                        duration_s: g.duration_s,
                        peak_earth_mps: Vector3::from(g.peak_earth_mps),
                    })
                    .collect(),
            }),
            turbulence_requested: file.wind.as_ref().is_some_and(|w| w.turbulence.is_some()),
            controller,
            motors: file.motors,
            sensors: file.sensors.map(|s| s.options()),
        };
        scenario.validate()?;
        Ok(scenario)
    }

    pub(crate) fn invalid(
        &self,
        key: impl Into<String>,
        problem: impl Into<String>,
    ) -> ScenarioError {
        ScenarioError::Invalid {
            path: self.source.clone(),
            key: key.into(),
            problem: problem.into(),
        }
    }

    /// An input error, named by its scenario key (`pulse[2].start_s`).
    pub(crate) fn input_error(&self, e: InputError) -> ScenarioError {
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
            let p = c.period_s;
            if whole_steps(p, self.run.dt_s).is_none() {
                return Err(self.invalid(
                    "controller.period_s",
                    format!(
                        "must be a whole multiple of dt_s = {}, got {p}",
                        self.run.dt_s
                    ),
                ));
            }
            let finite = |r: &Reference| {
                r.position_earth_m.iter().all(|v| v.is_finite()) && r.yaw_rad.is_finite()
            };
            if !finite(&c.reference.at(0.0)) {
                return Err(self.invalid(
                    "controller",
                    "x_m, y_m, altitude_m and yaw_deg must be finite",
                ));
            }
            for (i, sp) in c.reference.setpoints().iter().enumerate() {
                if !(sp.at_s.is_finite() && sp.at_s >= 0.0 && finite(&sp.reference)) {
                    return Err(self.invalid(
                        format!("controller.setpoint[{}]", i + 1),
                        "at_s must be finite and >= 0, x_m, y_m, altitude_m and yaw_deg finite",
                    ));
                }
            }
        }
        for (i, p) in self.pulses.iter().enumerate() {
            p.check(i).map_err(|e| self.input_error(e))?;
        }
        if let Some(m) = &self.motors {
            m.check()
                .map_err(|(key, problem)| self.invalid(key, problem))?;
        }
        if let Some(s) = &self.sensors {
            s.latency_steps(self.run.dt_s).map_err(|e| match e {
                SensorError::BadNoise { key, value } => self.invalid(
                    format!("sensors.{key}"),
                    format!("must be a finite number >= 0, got {value}"),
                ),
                SensorError::BadLatency { latency_s, dt_s } => self.invalid(
                    "sensors.latency_s",
                    format!(
                        "must be a whole number of steps of dt_s = {dt_s} s (0 to {MAX_LATENCY_STEPS} steps), got {latency_s} s"
                    ),
                ),
            })?;
        }
        if let Some(w) = &self.wind {
            if self.turbulence_requested && w.turbulence.is_none() {
                return Err(self.invalid(
                    "wind.turbulence",
                    "wind_speed_at_6m_mps and airspeed_mps must be finite numbers > 0, altitude_m finite",
                ));
            }
            if w.steady_earth_mps.iter().any(|v| !v.is_finite()) {
                return Err(self.invalid("wind.velocity_earth_mps", "must be finite"));
            }
            for (i, g) in w.gusts.iter().enumerate() {
                let key = |f: &str| format!("wind.gust[{}].{f}", i + 1);
                if !(g.start_s.is_finite() && g.start_s >= 0.0) {
                    return Err(self.invalid(
                        key("start_s"),
                        format!("must be a finite number >= 0, got {}", g.start_s),
                    ));
                }
                if !(g.duration_s.is_finite() && g.duration_s > 0.0) {
                    return Err(self.invalid(
                        key("duration_s"),
                        format!("must be a finite number > 0, got {}", g.duration_s),
                    ));
                }
                if g.peak_earth_mps.iter().any(|v| !v.is_finite()) {
                    return Err(self.invalid(key("peak_earth_mps"), "must be finite"));
                }
            }
        }
        Ok(())
    }
}
