//! gym-pybullet-drones' `HoverAviary` task (`envs/HoverAviary.py` and `envs/BaseRLAviary.py`)
//! on a quadsim model, one environment step (several physics steps) per call.
//!
//! As HoverAviary: the observation is `[x y z, roll pitch yaw, vx vy vz (earth), wx wy wz
//! (earth)]` followed by the last `ctrl_freq // 2` actions; `rpm` actions `a ∈ [-1, 1]⁴` mean
//! `rpm = hover_rpm (1 + 0.05 a)`, i.e. throttle `δ = δ_hover (1 + 0.05 a)²` (thrust `kf rpm²`,
//! full throttle at `max_rpm`); `one_d_rpm` the same on all four rotors; the reward is
//! `max(0, 2 - |p_target - p|⁴)`, terminated within 1e-4 m of the target (0, 0, 1), truncated
//! beyond |x|, |y| > 1.5 m, z > 2 m, |roll|, |pitch| > 0.4 rad or after 8 s. quadsim's own
//! `throttle` actions are the four throttles in [0, 1]; a model without a ground is also
//! truncated when its collision geometry reaches z = 0.

use super::physics::Physics;
use crate::airframe::{Airframe, AirframeError, Throttles};
use crate::forces::ForceOptions;
use crate::frames::{idx, State};
use crate::models::{
    build, CollisionGeometry, GroundOptions, Model, ModelKind, ModelOptions, RapierOptions,
};
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::collections::VecDeque;
use std::str::FromStr;

/// The target of HoverAviary, m.
const TARGET_M: [f64; 3] = [0.0, 0.0, 1.0];
/// HoverAviary's episode, s.
const EPISODE_S: f64 = 8.0;
/// The highest physics rate accepted, Hz (a 10 µs step).
pub const MAX_PHYSICS_HZ: u32 = 100_000;
/// HoverAviary's vehicle: gym-pybullet-drones' `cf2x.urdf`, built in.
pub const HOVER_AVIARY_AIRFRAME: &str = "cf2x";

/// An observation's length: 12 kinematic numbers and `history` past actions of `act`.
pub(crate) fn obs_len(history: usize, act: HoverAction) -> usize {
    12 + history * act.size()
}

/// What an action means.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum HoverAction {
    /// HoverAviary's `rpm`: four numbers in [-1, 1], `rpm = hover_rpm (1 + 0.05 a)`.
    #[default]
    Rpm,
    /// HoverAviary's `one_d_rpm`: one number in [-1, 1] for all four rotors.
    OneDRpm,
    /// quadsim's own: the four throttles in [0, 1].
    Throttle,
}

impl HoverAction {
    /// How many numbers an action has.
    pub fn size(&self) -> usize {
        match self {
            HoverAction::OneDRpm => 1,
            _ => 4,
        }
    }

    /// The action space's bounds, each number's `(low, high)`.
    pub fn bounds(&self) -> (f64, f64) {
        match self {
            HoverAction::Throttle => (0.0, 1.0),
            _ => (-1.0, 1.0),
        }
    }

    /// Its name, as HoverAviary's `ActionType` values spell it.
    pub fn name(&self) -> &'static str {
        match self {
            HoverAction::Rpm => "rpm",
            HoverAction::OneDRpm => "one_d_rpm",
            HoverAction::Throttle => "throttle",
        }
    }
}

impl FromStr for HoverAction {
    type Err = HoverError;
    fn from_str(s: &str) -> Result<Self, HoverError> {
        match s {
            "rpm" => Ok(HoverAction::Rpm),
            "one_d_rpm" => Ok(HoverAction::OneDRpm),
            "throttle" => Ok(HoverAction::Throttle),
            _ => Err(HoverError::Config {
                field: "act",
                problem: format!("unknown act '{s}'; known: rpm, one_d_rpm, throttle"),
            }),
        }
    }
}

/// Why a hover task could not be made or stepped.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum HoverError {
    /// A setting is refused.
    #[error("{field}: {problem}")]
    Config {
        /// The field at fault.
        field: &'static str,
        /// What is wrong with it.
        problem: String,
    },
    /// The airframe could not be loaded.
    #[error(transparent)]
    Airframe(#[from] AirframeError),
    /// An action outside the action space.
    #[error("{0}")]
    Action(String),
    /// A step after the episode ended.
    #[error("the episode has ended (terminated or truncated): call reset() first")]
    Ended,
    /// The model diverged.
    #[error("the model's state is no longer finite")]
    NotFinite,
}

/// Checks an action against `act`'s space: its length and each number's bounds.
pub(crate) fn check_action(act: HoverAction, a: &[f64]) -> Result<(), HoverError> {
    let k = act.size();
    if a.len() != k {
        return Err(HoverError::Action(format!(
            "an action has {k} numbers, got {}",
            a.len()
        )));
    }
    let (lo, hi) = act.bounds();
    if a.iter().any(|v| !(v.is_finite() && (lo..=hi).contains(v))) {
        return Err(HoverError::Action(format!(
            "each action number must be finite and in [{lo}, {hi}], got {a:?}"
        )));
    }
    Ok(())
}

/// The throttles of action `a` under `act` about hover trim `trim` (gym-pybullet-drones'
/// `HOVER_RPM * (1 + 0.05 a)`, as throttles).
pub(crate) fn throttles_of(act: HoverAction, trim: &Throttles, a: &[f64]) -> Throttles {
    match act {
        HoverAction::Rpm => std::array::from_fn(|i| trim[i] * (1.0 + 0.05 * a[i]).powi(2)),
        HoverAction::OneDRpm => std::array::from_fn(|i| trim[i] * (1.0 + 0.05 * a[0]).powi(2)),
        HoverAction::Throttle => [a[0], a[1], a[2], a[3]],
    }
}

/// Appends action `a` to the past actions, keeping the last `len`.
pub(crate) fn remember(buffer: &mut VecDeque<[f64; 4]>, len: usize, a: &[f64]) {
    let mut entry = [0.0; 4];
    entry[..a.len()].copy_from_slice(a);
    buffer.push_back(entry);
    while buffer.len() > len {
        buffer.pop_front();
    }
}

/// A vehicle's observation in `s`: position, roll-pitch-yaw, earth-frame velocity and
/// angular velocity, then the past actions of `buffer`, oldest first.
pub(crate) fn observation_of(s: &State, buffer: &VecDeque<[f64; 4]>, act: HoverAction) -> Vec<f32> {
    // The state vector's order, with velocity and rates turned into the earth frame.
    let r = s.attitude.r_earth_body();
    let mut kinematic = s.to_vector();
    kinematic
        .fixed_rows_mut::<3>(idx::U)
        .copy_from(&(r * s.velocity_body_mps));
    kinematic
        .fixed_rows_mut::<3>(idx::P)
        .copy_from(&(r * s.rates_body_radps));
    let k = act.size();
    let mut obs = vec![0.0f32; obs_len(buffer.len(), act)];
    for (o, x) in obs.iter_mut().zip(kinematic.iter()) {
        *o = *x as f32;
    }
    for (chunk, b) in obs[12..].chunks_exact_mut(k).zip(buffer) {
        for (o, x) in chunk.iter_mut().zip(b) {
            *o = *x as f32;
        }
    }
    obs
}

/// A hover task's settings, HoverAviary's keyword arguments where they mean the same.
#[derive(Debug, Clone, PartialEq)]
pub struct HoverConfig {
    /// The model flown (default rapier, as PyBullet is a rigid-body engine).
    pub model: ModelKind,
    /// The vehicle (default gym-pybullet-drones' cf2x, built in).
    pub airframe: Airframe,
    /// A ground plane at z = 0 (default: on for rapier, off for the analytic models, which
    /// have none).
    pub ground: Option<bool>,
    /// What an action means (default [`HoverAction::Rpm`]).
    pub act: HoverAction,
    /// Physics steps per second, Hz (`pyb_freq`, default 240).
    pub pyb_freq_hz: u32,
    /// Environment steps per second, Hz (`ctrl_freq`, default 30); divides `pyb_freq_hz`.
    pub ctrl_freq_hz: u32,
    /// Start position, earth frame, m (default HoverAviary's: level, the collision geometry's
    /// bottom 0.1 m above the ground).
    pub initial_xyz_m: Option<[f64; 3]>,
    /// Start attitude roll, pitch, yaw, rad (default level).
    pub initial_rpy_rad: Option<[f64; 3]>,
    /// Half-width of the uniform noise added to each start coordinate at reset, m (default 0;
    /// seeded by [`HoverTask::reset`]).
    pub initial_xyz_noise_m: f64,
    /// Which forces act, by gym-pybullet-drones' `Physics` name (default `None`:
    /// [`Physics::default_for`] the airframe, `pyb` for cf2x as in HoverAviary).
    pub physics: Option<Physics>,
}

impl HoverConfig {
    /// HoverAviary's defaults on `model` and `airframe`.
    pub fn new(model: ModelKind, airframe: Airframe) -> Self {
        Self {
            model,
            airframe,
            ground: None,
            act: HoverAction::Rpm,
            pyb_freq_hz: 240,
            ctrl_freq_hz: 30,
            initial_xyz_m: None,
            initial_rpy_rad: None,
            initial_xyz_noise_m: 0.0,
            physics: None,
        }
    }

    /// The physics mode flown: the one set, or the airframe's default.
    pub fn physics(&self) -> Physics {
        self.physics
            .unwrap_or_else(|| Physics::default_for(&self.airframe))
    }

    /// The airframe as the physics mode flies it, and its extra forces.
    pub(crate) fn flown(&self) -> Result<(Airframe, ForceOptions), HoverError> {
        self.physics()
            .apply(&self.airframe)
            .map_err(|problem| HoverError::Config {
                field: "physics",
                problem,
            })
    }

    /// HoverAviary's defaults on rapier with the built-in cf2x.
    pub fn hover_aviary() -> Result<Self, HoverError> {
        Ok(Self::new(
            ModelKind::Rapier,
            Airframe::builtin(HOVER_AVIARY_AIRFRAME)?,
        ))
    }

    /// Whether the model has a ground plane.
    pub fn has_ground(&self) -> bool {
        self.ground.unwrap_or(self.model == ModelKind::Rapier)
    }

    /// How many past actions an observation carries: `ctrl_freq // 2`, as HoverAviary's.
    pub(crate) fn history_len(&self) -> usize {
        (self.ctrl_freq_hz / 2) as usize
    }

    /// Length of an observation: 12 kinematic numbers and `ctrl_freq // 2` past actions.
    pub fn obs_size(&self) -> usize {
        obs_len(self.history_len(), self.act)
    }

    /// Checks every setting: the rates, the noise, the ground, that the airframe can hover,
    /// and a finite start.
    pub fn validate(&self) -> Result<(), HoverError> {
        self.start().map(|_| ())
    }

    /// The start state, every setting checked.
    pub(crate) fn start(&self) -> Result<State, HoverError> {
        let bad = |field, problem| Err(HoverError::Config { field, problem });
        let (pyb, ctrl) = (self.pyb_freq_hz, self.ctrl_freq_hz);
        if ctrl == 0 || pyb == 0 || !pyb.is_multiple_of(ctrl) || pyb > MAX_PHYSICS_HZ {
            return bad(
                "pyb_freq",
                format!(
                    "pyb_freq ({pyb}) must be a multiple of ctrl_freq ({ctrl}), both > 0, pyb_freq at most {MAX_PHYSICS_HZ}"
                ),
            );
        }
        let noise = self.initial_xyz_noise_m;
        if !(noise.is_finite() && (0.0..=1.0).contains(&noise)) {
            return bad(
                "initial_xyz_noise_m",
                format!("must be in [0, 1] m, got {noise}"),
            );
        }
        if self.has_ground() && self.model != ModelKind::Rapier {
            return bad(
                "ground",
                format!(
                    "ground=True needs model 'rapier': the {} model has no ground",
                    self.model
                ),
            );
        }
        let (af, _) = self.flown()?;
        let af = &af;
        let trim = af.hover_trim();
        if !crate::airframe::throttles_in_range(&trim) {
            return bad(
                "airframe",
                format!("airframe {} cannot hover (trim {trim:?})", af.name),
            );
        }
        // HoverAviary's start: the collision geometry's bottom 0.1 m above the ground, level.
        let rest = CollisionGeometry::new(af)
            .lowest_point_m(&State::at_rest(Vector3::zeros()))
            .unwrap_or(0.0);
        let xyz = self.initial_xyz_m.unwrap_or([0.0, 0.0, 0.1 - rest]);
        let rpy = self.initial_rpy_rad.unwrap_or([0.0; 3]);
        let x = [
            xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ];
        if x.iter().any(|v| !v.is_finite()) {
            return bad(
                "initial_xyzs",
                format!("the start must be finite, got {xyz:?} and {rpy:?}"),
            );
        }
        Ok(State::from_vector(
            &crate::frames::StateVector::from_column_slice(&x),
        ))
    }
}

/// What a step gives, as Gymnasium's `step` without `info`.
#[derive(Debug, Clone, PartialEq)]
pub struct HoverStep {
    /// The observation ([`HoverConfig::obs_size`] numbers).
    pub observation: Vec<f32>,
    /// `max(0, 2 - |p_target - p|⁴)`.
    pub reward: f64,
    /// Within 1e-4 m of the target.
    pub terminated: bool,
    /// Out of bounds, tilted past 0.4 rad, on the ground (no-ground models) or out of time.
    pub truncated: bool,
}

/// One hover environment's episode: everything but the vehicle it flies (the action
/// buffer, the clock, the start's noise, the reward and ends), shared by a lone
/// [`HoverTask`] and the environments of a batch that share worlds.
#[derive(Debug, Clone)]
pub(crate) struct Episode {
    geometry: CollisionGeometry,
    has_ground: bool,
    act: HoverAction,
    trim: Throttles,
    pub(crate) dt_s: f64,
    pub(crate) physics_per_step: u64,
    buffer: VecDeque<[f64; 4]>,
    buffer_len: usize,
    step_counter: u64,
    pyb_freq_hz: f64,
    start: State,
    noise_m: f64,
    rng: ChaCha8Rng,
    done: bool,
}

impl Episode {
    /// The episode `config` describes, flying `airframe` from `start` (its noise seeded with 0).
    pub(crate) fn new(config: &HoverConfig, airframe: &Airframe, start: State) -> Self {
        let buffer_len = config.history_len();
        Self {
            geometry: CollisionGeometry::new(airframe),
            has_ground: config.has_ground(),
            act: config.act,
            trim: airframe.hover_trim(),
            dt_s: 1.0 / f64::from(config.pyb_freq_hz),
            physics_per_step: u64::from(config.pyb_freq_hz / config.ctrl_freq_hz),
            buffer: std::iter::repeat_n([0.0; 4], buffer_len).collect(),
            buffer_len,
            step_counter: 0,
            pyb_freq_hz: f64::from(config.pyb_freq_hz),
            start,
            noise_m: config.initial_xyz_noise_m,
            rng: ChaCha8Rng::seed_from_u64(0),
            done: false,
        }
    }

    /// What an action means.
    pub(crate) fn act_kind(&self) -> HoverAction {
        self.act
    }

    /// The hover trim.
    pub(crate) fn trim(&self) -> Throttles {
        self.trim
    }

    /// Starts a new episode: the start to put the vehicle at (`seed` reseeds its noise, a
    /// ChaCha8 stream; else the stream goes on).
    pub(crate) fn begin(&mut self, seed: Option<u64>) -> State {
        if let Some(seed) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(seed);
        }
        let mut start = self.start;
        if self.noise_m > 0.0 {
            for c in start.position_earth_m.iter_mut() {
                *c += self.rng.random_range(-self.noise_m..=self.noise_m);
            }
        }
        self.buffer = std::iter::repeat_n([0.0; 4], self.buffer_len).collect();
        self.step_counter = 0;
        self.done = false;
        start
    }

    /// The throttles of action `a` (checked) and the time the step starts, s.
    pub(crate) fn act(&mut self, a: &[f64]) -> Result<(Throttles, f64), HoverError> {
        check_action(self.act, a)?;
        if self.done {
            return Err(HoverError::Ended);
        }
        let throttles = throttles_of(self.act, &self.trim, a);
        remember(&mut self.buffer, self.buffer_len, a);
        Ok((throttles, self.step_counter as f64 * self.dt_s))
    }

    /// The observation of the vehicle at `s`.
    pub(crate) fn observation(&self, s: &State) -> Vec<f32> {
        observation_of(s, &self.buffer, self.act)
    }

    /// The step's end with the vehicle at `s`: reward, termination, truncation.
    pub(crate) fn end_step(&mut self, s: &State) -> Result<HoverStep, HoverError> {
        if !s.is_finite() {
            self.done = true;
            return Err(HoverError::NotFinite);
        }
        let p = s.position_earth_m;
        let dist = (Vector3::from(TARGET_M) - p).norm();
        let reward = (2.0 - dist.powi(4)).max(0.0);
        let terminated = dist < 1e-4;
        let a_ = s.attitude;
        let below = !self.has_ground && self.geometry.reaches_ground(s);
        let truncated = p.x.abs() > 1.5
            || p.y.abs() > 1.5
            || p.z > 2.0
            || a_.roll_rad.abs() > 0.4
            || a_.pitch_rad.abs() > 0.4
            || below
            || self.step_counter as f64 / self.pyb_freq_hz > EPISODE_S;
        self.step_counter += self.physics_per_step;
        self.done = terminated || truncated;
        Ok(HoverStep {
            observation: self.observation(s),
            reward,
            terminated,
            truncated,
        })
    }
}

/// One hover environment.
pub struct HoverTask {
    model: Box<dyn Model>,
    episode: Episode,
}

impl HoverTask {
    /// The task `config` describes, ready to [`reset`](Self::reset) (its noise seeded with 0).
    pub fn new(config: &HoverConfig) -> Result<Self, HoverError> {
        let start = config.start()?;
        let (airframe, forces) = config.flown()?;
        let options = RapierOptions {
            ground: config.has_ground().then(GroundOptions::default),
            ..RapierOptions::default()
        };
        let model = build(
            config.model,
            &airframe,
            &start,
            &ModelOptions {
                rapier: options,
                forces,
                ..ModelOptions::default()
            },
        );
        Ok(Self {
            model,
            episode: Episode::new(config, &airframe, start),
        })
    }

    /// What an action means.
    pub fn act(&self) -> HoverAction {
        self.episode.act
    }

    /// Length of an observation.
    pub fn obs_size(&self) -> usize {
        obs_len(self.episode.buffer_len, self.episode.act)
    }

    /// The model's state.
    pub fn state(&self) -> State {
        self.model.state()
    }

    /// Checks an action against the action space: its length and each number's bounds.
    pub fn check_action(&self, a: &[f64]) -> Result<(), HoverError> {
        check_action(self.episode.act, a)
    }

    /// The observation: position, roll-pitch-yaw, earth-frame velocity and angular velocity,
    /// then the past actions, oldest first.
    pub fn observation(&self) -> Vec<f32> {
        self.episode.observation(&self.model.state())
    }

    /// Starts a new episode and returns its first observation; `seed` reseeds the start's
    /// noise (a ChaCha8 stream), else the stream goes on.
    pub fn reset(&mut self, seed: Option<u64>) -> Vec<f32> {
        let start = self.episode.begin(seed);
        self.model.reset(&start);
        self.observation()
    }

    /// One environment step with action `a` (checked: [`check_action`](Self::check_action)).
    pub fn step(&mut self, a: &[f64]) -> Result<HoverStep, HoverError> {
        let (throttles, t0) = self.episode.act(a)?;
        let e = &self.episode;
        self.model
            .step_n(t0, &throttles, e.dt_s, e.physics_per_step);
        self.episode.end_step(&self.model.state())
    }
}
