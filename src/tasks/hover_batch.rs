//! A batch of independent hover environments whose vehicles share worlds: on `rapier` a
//! [`World`] per [`ENVS_PER_WORLD`] environments, the vehicles touching the ground but not
//! each other, so that rapier's solver's fixed cost is shared; each environment resets alone.

use super::hover::{check_action, obs_len, Episode, HoverConfig, HoverError, HoverStep};
use crate::airframe::Throttles;
use crate::models::{GroundOptions, RapierOptions};
use crate::world::{VehicleSpec, World, WorldOptions};
use rayon::prelude::*;

/// Environments per world: a fixed split, so the results do not depend on the thread count
/// (the worlds are stepped in parallel). Every HoverAviary environment starts at one point,
/// so a world's vehicles overlap, and once they move rapier's broad phase meets every pair of
/// them (then drops it: they do not collide): a cost that grows as the square of a world's
/// vehicles, against the solver's fixed cost that more vehicles share. Measured at N = 1,024
/// with random actions: 32 a world 0.88-0.90, 64 0.82-0.95 and 256 0.55-0.65 million vehicle
/// physics steps/s; at hover RPM 64 and 256 alike.
pub const ENVS_PER_WORLD: usize = 64;

/// The most environments one batch holds (1,048,576).
pub const MAX_BATCH_ENVS: usize = 1 << 20;

/// `n` hover environments in shared worlds, with next-step auto-reset: an environment whose
/// episode ended is reset on the step after, which returns its first observation.
pub struct HoverBatchTask {
    worlds: Vec<World>,
    episodes: Vec<Episode>,
    needs_reset: Vec<bool>,
    obs_size: usize,
    act_size: usize,
    /// Physics steps taken by every world.
    world_steps: u64,
}

impl HoverBatchTask {
    /// `n` environments of `config` (1 to [`MAX_BATCH_ENVS`]), their noise seeded with 0.
    pub fn new(config: &HoverConfig, n: usize) -> Result<Self, HoverError> {
        if !(1..=MAX_BATCH_ENVS).contains(&n) {
            return Err(HoverError::Config {
                field: "num_envs",
                problem: format!("must be 1 to {MAX_BATCH_ENVS}, got {n}"),
            });
        }
        config.validate()?;
        let start = config.start()?;
        let (airframe, forces) = config.flown()?;
        let options = WorldOptions {
            rapier: RapierOptions {
                ground: config.has_ground().then(GroundOptions::default),
                ..RapierOptions::default()
            },
            forces,
            downwash: false,
            // As a lone HoverEnv's body: one compound collider, no continuous detection.
            ccd: false,
            vehicles_collide: false,
            // A HoverEnv flies in still air.
            wind: None,
        };
        let mut worlds = Vec::new();
        let mut first = 0;
        while first < n {
            let count = ENVS_PER_WORLD.min(n - first);
            let specs: Vec<VehicleSpec> = (first..first + count)
                .map(|i| VehicleSpec {
                    name: format!("env{i}"),
                    airframe: airframe.clone(),
                    initial: start,
                })
                .collect();
            worlds.push(
                World::new(config.model, &specs, &[], &options).map_err(|e| {
                    HoverError::Config {
                        field: "model",
                        problem: e.to_string(),
                    }
                })?,
            );
            first += count;
        }
        Ok(Self {
            worlds,
            episodes: vec![Episode::new(config, &airframe, start); n],
            needs_reset: vec![false; n],
            obs_size: obs_len(config.history_len(), config.act),
            act_size: config.act.size(),
            world_steps: 0,
        })
    }

    /// How many environments.
    pub fn len(&self) -> usize {
        self.episodes.len()
    }

    /// Whether it has none (never: a batch has at least one).
    pub fn is_empty(&self) -> bool {
        self.episodes.is_empty()
    }

    /// Length of an observation.
    pub fn obs_size(&self) -> usize {
        self.obs_size
    }

    /// Length of an action.
    pub fn act_size(&self) -> usize {
        self.act_size
    }

    /// Environment `i`'s world and its index there.
    fn seat(&self, i: usize) -> (usize, usize) {
        (i / ENVS_PER_WORLD, i % ENVS_PER_WORLD)
    }

    /// Environment `i`'s vehicle's state.
    pub fn state(&self, i: usize) -> Option<crate::frames::State> {
        let (w, j) = self.seat(i);
        self.worlds.get(w)?.state(j)
    }

    /// Resets every environment, environment i's noise seeded with `seed + i` when a seed is
    /// given; the first observations, environment by environment.
    pub fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>, HoverError> {
        let mut obs = Vec::new();
        for i in 0..self.episodes.len() {
            let start = self.episodes[i].begin(seed.map(|s| s.wrapping_add(i as u64)));
            let (w, j) = self.seat(i);
            self.worlds[w]
                .reset_vehicle(j, &start)
                .map_err(|e| HoverError::Config {
                    field: "model",
                    problem: e.to_string(),
                })?;
            obs.extend(self.episodes[i].observation(&start));
        }
        self.needs_reset.iter_mut().for_each(|r| *r = false);
        Ok(obs)
    }

    /// Checks every action ((n · act_size) numbers, environment by environment) before any
    /// environment steps: the first bad one's index and why.
    pub fn check_actions(&self, actions: &[f64]) -> Result<(), (usize, HoverError)> {
        let (n, k) = (self.episodes.len(), self.act_size);
        if actions.len() != n * k {
            return Err((
                0,
                HoverError::Config {
                    field: "actions",
                    problem: format!("{} numbers for {n} environments of {k}", actions.len()),
                },
            ));
        }
        for (i, a) in actions.chunks_exact(k).enumerate() {
            if let Some(e) = self.episodes.first() {
                check_action(e.act_kind(), a).map_err(|e| (i, e))?;
            }
        }
        Ok(())
    }

    /// One step of every environment from `actions`, checked first
    /// ([`check_actions`](Self::check_actions): nothing steps when one is bad): each one's
    /// step, or for one whose episode ended on the last step, its reset. The worlds step in
    /// parallel (on the caller's rayon pool); an environment being reset holds trim through
    /// the step and is then put back at its start.
    #[allow(clippy::type_complexity)]
    pub fn step(
        &mut self,
        actions: &[f64],
    ) -> Result<Vec<Result<HoverStep, HoverError>>, (usize, HoverError)> {
        self.check_actions(actions)?;
        let k = self.act_size;
        let mut throttles: Vec<Throttles> = Vec::new();
        let mut acted: Vec<Result<(), HoverError>> = Vec::new();
        for ((e, need), a) in self
            .episodes
            .iter_mut()
            .zip(&self.needs_reset)
            .zip(actions.chunks_exact(k))
        {
            if *need {
                throttles.push(e.trim());
                acted.push(Ok(()));
                continue;
            }
            match e.act(a) {
                Ok((u, _)) => {
                    throttles.push(u);
                    acted.push(Ok(()));
                }
                Err(err) => {
                    throttles.push(e.trim());
                    acted.push(Err(err));
                }
            }
        }
        let Some(e0) = self.episodes.first() else {
            return Ok(Vec::new());
        };
        let (dt, n) = (e0.dt_s, e0.physics_per_step);
        let t0 = self.world_steps as f64 * dt;
        let stepped: Vec<Result<(), String>> = self
            .worlds
            .par_iter_mut()
            .zip(throttles.par_chunks(ENVS_PER_WORLD))
            .map(|(w, u)| w.step_n(t0, u, dt, n).map_err(|e| e.to_string()))
            .collect();
        self.world_steps += n;
        let mut out = Vec::new();
        for (i, ok) in acted.into_iter().enumerate() {
            let (w, j) = (i / ENVS_PER_WORLD, i % ENVS_PER_WORLD);
            if let Some(Err(why)) = stepped.get(w) {
                out.push(Err(HoverError::Config {
                    field: "model",
                    problem: why.clone(),
                }));
                continue;
            }
            let e = &mut self.episodes[i];
            if self.needs_reset[i] {
                self.needs_reset[i] = false;
                let start = e.begin(None);
                let reset = self.worlds[w].reset_vehicle(j, &start);
                out.push(
                    reset
                        .map(|_| HoverStep {
                            observation: e.observation(&start),
                            reward: 0.0,
                            terminated: false,
                            truncated: false,
                        })
                        .map_err(|why| HoverError::Config {
                            field: "model",
                            problem: why.to_string(),
                        }),
                );
                continue;
            }
            if let Err(err) = ok {
                out.push(Err(err));
                continue;
            }
            let state = self.worlds[w].state(j).unwrap_or_default();
            let r = e.end_step(&state);
            if let Ok(s) = &r {
                self.needs_reset[i] = s.terminated || s.truncated;
            }
            out.push(r);
        }
        Ok(out)
    }
}
