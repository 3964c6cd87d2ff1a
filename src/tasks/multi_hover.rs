//! gym-pybullet-drones' `MultiHoverAviary` on a world of vehicles: N drones in one world, drone
//! i to hover 1/(i+1) m above its start, one reward for all of them.

use super::hover::{
    check_action, obs_len, observation_of, remember, throttles_of, HoverConfig, HoverError,
};
use super::HoverAction;
use crate::airframe::{Airframe, Throttles};
use crate::frames::State;
use crate::models::{CollisionGeometry, GroundOptions, ModelKind, RapierOptions};
use crate::world::{VehicleSpec, World, WorldOptions, MAX_VEHICLES};
use nalgebra::Vector3;
use std::collections::VecDeque;

/// MultiHoverAviary's episode, s.
const EPISODE_S: f64 = 8.0;

/// A multi-drone hover task's settings, MultiHoverAviary's keyword arguments where they mean
/// the same.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiHoverConfig {
    /// The model, airframe, action, rates, ground and physics mode, as for one drone (its
    /// start and start noise are not used: see `initial_xyzs_m`). With `pyb_dw` or
    /// `pyb_gnd_drag_dw` the drones feel each other's downwash.
    pub hover: HoverConfig,
    /// How many drones (`num_drones`, default 2), 1 to [`MAX_VEHICLES`].
    pub num_drones: usize,
    /// Their starts, earth frame, m (`initial_xyzs`; default MultiHoverAviary's: drone i at
    /// x = y = 4 i L, L the airframe's arm, at HoverAviary's height).
    pub initial_xyzs_m: Option<Vec<[f64; 3]>>,
}

impl MultiHoverConfig {
    /// MultiHoverAviary's defaults on `model` and `airframe` with `num_drones` drones.
    pub fn new(model: ModelKind, airframe: Airframe, num_drones: usize) -> Self {
        Self {
            hover: HoverConfig::new(model, airframe),
            num_drones,
            initial_xyzs_m: None,
        }
    }

    /// Each drone's start, every setting checked.
    fn starts(&self) -> Result<Vec<State>, HoverError> {
        let bad = |field, problem| Err(HoverError::Config { field, problem });
        let n = self.num_drones;
        if !(1..=MAX_VEHICLES).contains(&n) {
            return bad(
                "num_drones",
                format!("must be 1 to {MAX_VEHICLES}, got {n}"),
            );
        }
        if !matches!(self.hover.model, ModelKind::Rapier | ModelKind::Full) {
            return bad(
                "model",
                format!(
                    "the drones share one world on 'rapier' or 'full', not '{}'",
                    self.hover.model
                ),
            );
        }
        let single = self.hover.start()?;
        let xyzs: Vec<[f64; 3]> = match &self.initial_xyzs_m {
            Some(x) if x.len() != n => {
                return bad(
                    "initial_xyzs",
                    format!("has {} rows for {n} drones", x.len()),
                )
            }
            Some(x) => x.clone(),
            None => {
                let arm = self.hover.airframe.gym.map_or(0.0, |g| g.arm_m);
                let z = single.position_earth_m.z;
                (0..n)
                    .map(|i| [4.0 * arm * i as f64, 4.0 * arm * i as f64, z])
                    .collect()
            }
        };
        if let Some(bad_row) = xyzs.iter().position(|p| p.iter().any(|v| !v.is_finite())) {
            return bad(
                "initial_xyzs",
                format!("row {bad_row} is not finite: {:?}", xyzs[bad_row]),
            );
        }
        Ok(xyzs
            .iter()
            .map(|p| State {
                position_earth_m: Vector3::from(*p),
                ..single
            })
            .collect())
    }

    /// Checks every setting.
    pub fn validate(&self) -> Result<(), HoverError> {
        self.starts().map(|_| ())
    }

    /// Length of one drone's observation.
    pub fn obs_size(&self) -> usize {
        self.hover.obs_size()
    }
}

/// What a step gives, as Gymnasium's `step` without `info`.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiHoverStep {
    /// Every drone's observation, one after another (`num_drones` × `obs_size` numbers).
    pub observation: Vec<f32>,
    /// Σ max(0, 2 − |p_target,i − p_i|⁴).
    pub reward: f64,
    /// The distances to the targets sum to less than 1e-4 m.
    pub terminated: bool,
    /// A drone out of bounds (|x| or |y| > 2 m, z > 2 m) or tilted past 0.4 rad, one below
    /// the ground on a model without one, or out of time.
    pub truncated: bool,
}

/// One multi-drone hover environment.
pub struct MultiHoverTask {
    world: World,
    kind: ModelKind,
    specs: Vec<VehicleSpec>,
    options: WorldOptions,
    geometry: CollisionGeometry,
    has_ground: bool,
    act: HoverAction,
    trim: Throttles,
    targets: Vec<Vector3<f64>>,
    dt_s: f64,
    physics_per_step: u64,
    buffers: Vec<VecDeque<[f64; 4]>>,
    buffer_len: usize,
    step_counter: u64,
    pyb_freq_hz: f64,
    done: bool,
}

impl MultiHoverTask {
    /// The task `config` describes, at its start.
    pub fn new(config: &MultiHoverConfig) -> Result<Self, HoverError> {
        let starts = config.starts()?;
        let (airframe, forces) = config.hover.flown()?;
        let has_ground = config.hover.has_ground();
        let specs: Vec<VehicleSpec> = starts
            .iter()
            .enumerate()
            .map(|(i, s)| VehicleSpec {
                name: format!("drone{i}"),
                airframe: airframe.clone(),
                initial: *s,
            })
            .collect();
        let options = WorldOptions {
            rapier: RapierOptions {
                ground: has_ground.then(GroundOptions::default),
                ..RapierOptions::default()
            },
            forces,
            downwash: config.hover.physics().downwash(),
            ..WorldOptions::default()
        };
        let kind = config.hover.model;
        let world = World::new(kind, &specs, &[], &options).map_err(|e| HoverError::Config {
            field: "initial_xyzs",
            problem: e.to_string(),
        })?;
        let buffer_len = config.hover.history_len();
        let hover = &config.hover;
        Ok(Self {
            world,
            kind,
            targets: starts
                .iter()
                .enumerate()
                .map(|(i, s)| s.position_earth_m + Vector3::new(0.0, 0.0, 1.0 / (i + 1) as f64))
                .collect(),
            specs,
            options,
            geometry: CollisionGeometry::new(&airframe),
            has_ground,
            act: hover.act,
            trim: airframe.hover_trim(),
            dt_s: 1.0 / f64::from(hover.pyb_freq_hz),
            physics_per_step: u64::from(hover.pyb_freq_hz / hover.ctrl_freq_hz),
            buffers: vec![std::iter::repeat_n([0.0; 4], buffer_len).collect(); starts.len()],
            buffer_len,
            step_counter: 0,
            pyb_freq_hz: f64::from(hover.pyb_freq_hz),
            done: false,
        })
    }

    /// How many drones.
    pub fn num_drones(&self) -> usize {
        self.specs.len()
    }

    /// What an action means.
    pub fn act(&self) -> HoverAction {
        self.act
    }

    /// Length of one drone's observation.
    pub fn obs_size(&self) -> usize {
        obs_len(self.buffer_len, self.act)
    }

    /// The drones' states.
    pub fn states(&self) -> Vec<State> {
        self.world.states()
    }

    /// The drones' targets, earth frame, m.
    pub fn targets(&self) -> &[Vector3<f64>] {
        &self.targets
    }

    /// Every drone's observation, one after another.
    pub fn observation(&self) -> Vec<f32> {
        self.observation_at(&self.world.states())
    }

    /// Every drone's observation in `states` (the world's now).
    fn observation_at(&self, states: &[State]) -> Vec<f32> {
        states
            .iter()
            .zip(&self.buffers)
            .flat_map(|(s, b)| observation_of(s, b, self.act))
            .collect()
    }

    /// Starts a new episode (every drone at its start) and returns its first observation.
    pub fn reset(&mut self) -> Result<Vec<f32>, HoverError> {
        self.world = World::new(self.kind, &self.specs, &[], &self.options).map_err(|e| {
            HoverError::Config {
                field: "initial_xyzs",
                problem: e.to_string(),
            }
        })?;
        for b in &mut self.buffers {
            *b = std::iter::repeat_n([0.0; 4], self.buffer_len).collect();
        }
        self.step_counter = 0;
        self.done = false;
        Ok(self.observation())
    }

    /// One environment step with `actions`, drone after drone (`num_drones` × the action's
    /// size numbers, each checked).
    pub fn step(&mut self, actions: &[f64]) -> Result<MultiHoverStep, HoverError> {
        let (n, k) = (self.num_drones(), self.act.size());
        if actions.len() != n * k {
            return Err(HoverError::Action(format!(
                "{n} drones take {} action numbers ({n} x {k}), got {}",
                n * k,
                actions.len()
            )));
        }
        for a in actions.chunks_exact(k) {
            check_action(self.act, a)?;
        }
        if self.done {
            return Err(HoverError::Ended);
        }
        let throttles: Vec<Throttles> = actions
            .chunks_exact(k)
            .map(|a| throttles_of(self.act, &self.trim, a))
            .collect();
        for (b, a) in self.buffers.iter_mut().zip(actions.chunks_exact(k)) {
            remember(b, self.buffer_len, a);
        }
        let t0 = self.step_counter as f64 * self.dt_s;
        self.world
            .step_n(t0, &throttles, self.dt_s, self.physics_per_step)
            .map_err(|e| HoverError::Action(e.to_string()))?;
        let states = self.world.states();
        if states.iter().any(|s| !s.is_finite()) {
            self.done = true;
            return Err(HoverError::NotFinite);
        }
        let mut reward = 0.0;
        let mut dist_sum = 0.0;
        let mut truncated = false;
        for (s, target) in states.iter().zip(&self.targets) {
            let p = s.position_earth_m;
            let dist = (target - p).norm();
            reward += (2.0 - dist.powi(4)).max(0.0);
            dist_sum += dist;
            let a = s.attitude;
            let below = !self.has_ground && self.geometry.reaches_ground(s);
            truncated |= p.x.abs() > 2.0
                || p.y.abs() > 2.0
                || p.z > 2.0
                || a.roll_rad.abs() > 0.4
                || a.pitch_rad.abs() > 0.4
                || below;
        }
        truncated |= self.step_counter as f64 / self.pyb_freq_hz > EPISODE_S;
        let terminated = dist_sum < 1e-4;
        self.step_counter += self.physics_per_step;
        self.done = terminated || truncated;
        Ok(MultiHoverStep {
            observation: self.observation_at(&states),
            reward,
            terminated,
            truncated,
        })
    }
}
