//! Many vehicles in one world, stepped together: on `rapier` one physics world with a body
//! each, on `full` each vehicle's own equations, coupled through the downwash.
//!
//! Each vehicle has its own airframe (mixed airframes are allowed), initial state, throttles
//! and motor state. The other vehicles' push on a vehicle ([`Downwash`], gym-pybullet-drones'
//! model, when [`WorldOptions::downwash`] is set) is computed from the positions at the start
//! of each step and held over it, like the wind, and enters the force list of `rapier` and of
//! `full` alike ([`crate::forces::Forces::set_interaction`]), so the two cross-validate it.
//! A vehicle far from the others flies as it would alone: bit for bit on `full`, to rounding
//! on `rapier` (its body shares the world's solver).

mod contacts;
mod downwash;
mod obstacle;
mod options;
mod placement;
mod run;

pub use contacts::ContactEvent;
pub use downwash::{Downwash, DOWNWASH_MIN_DZ_M, DOWNWASH_RANGE_M};
pub use obstacle::Obstacle;
pub use options::{VehicleSpec, WorldError, WorldOptions, MAX_VEHICLES};
pub use run::{fly, Flight, FlyError, WorldStop};

use crate::airframe::{Airframe, Throttles};
use crate::forces::BodyWrench;
use crate::frames::State;
use crate::models::{
    build, collision_shape, insert_ground, new_world, pose_to_rapier, Model, ModelKind,
    ModelOptions, RapierBody,
};
use contacts::{ContactTracker, Part};
use downwash::downwash_pushes;
use nalgebra::Vector3;
use placement::{check_overlaps, keep_apart};
use rapier3d::prelude::{ColliderBuilder, PhysicsWorld};

enum Engine {
    /// One rapier world, a body each.
    Rapier {
        world: Box<PhysicsWorld>,
        bodies: Vec<RapierBody>,
        contacts: ContactTracker,
    },
    /// Each vehicle's own `full` model.
    Full { models: Vec<Box<dyn Model>> },
}

/// N vehicles stepped together, among static obstacles.
pub struct World {
    names: Vec<String>,
    /// How it was built, and each vehicle's airframe: what a vehicle's reset rebuilds.
    options: WorldOptions,
    airframes: Vec<Airframe>,
    obstacles: Vec<String>,
    /// Each vehicle's downwash coefficients, when the downwash is on.
    downwash: Option<Vec<Downwash>>,
    engine: Engine,
    /// The contacts that started so far, in time order.
    contacts: Vec<ContactEvent>,
}

impl World {
    /// Puts vehicle `i` back at `state` as it was built: on `rapier` its body is removed and
    /// inserted anew (nothing of its past, its contacts' warm starts included, carries over),
    /// its motors at hover; on `full` its model is reset. The other vehicles are untouched.
    pub fn reset_vehicle(&mut self, i: usize, state: &State) -> Result<(), WorldError> {
        let n = self.len();
        let Some(airframe) = self.airframes.get(i) else {
            return Err(WorldError::NoVehicle {
                index: i,
                vehicles: n,
            });
        };
        let options = &self.options;
        match &mut self.engine {
            Engine::Rapier {
                world,
                bodies,
                contacts,
            } => {
                world.remove_body(bodies[i].handle());
                contacts.forget(Part::Vehicle(i));
                let mut b = RapierBody::insert(
                    world,
                    airframe,
                    state,
                    &options.rapier,
                    options.forces(airframe),
                    options.ccd,
                );
                keep_apart(world, &b, options.vehicles_collide);
                for c in b.colliders() {
                    contacts.add(*c, Part::Vehicle(i));
                }
                b.complete(world);
                bodies[i] = b;
            }
            Engine::Full { models } => models[i].reset(state),
        }
        Ok(())
    }

    /// A world of `vehicles` among `obstacles` on `kind` (`rapier` or `full`; on `full`
    /// the obstacles and the vehicles' contact with them and each other are not modelled).
    pub fn new(
        kind: ModelKind,
        vehicles: &[VehicleSpec],
        obstacles: &[Obstacle],
        options: &WorldOptions,
    ) -> Result<Self, WorldError> {
        if vehicles.is_empty() {
            return Err(WorldError::Empty);
        }
        if vehicles.len() > MAX_VEHICLES {
            return Err(WorldError::TooMany(vehicles.len()));
        }
        if obstacles.len() > MAX_VEHICLES {
            return Err(WorldError::Obstacle {
                name: obstacles[MAX_VEHICLES].name.clone(),
                why: format!("a world holds at most {MAX_VEHICLES} obstacles"),
            });
        }
        let mut names: Vec<&str> = vehicles
            .iter()
            .map(|v| v.name.as_str())
            .chain(obstacles.iter().map(|o| o.name.as_str()))
            .chain(["ground"])
            .collect();
        names.sort_unstable();
        if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
            return Err(WorldError::DuplicateName(w[0].to_string()));
        }
        for o in obstacles {
            if let Some(why) = o.problem() {
                return Err(WorldError::Obstacle {
                    name: o.name.clone(),
                    why,
                });
            }
        }
        check_overlaps(vehicles, obstacles, options.vehicles_collide)?;
        let downwash = if options.downwash {
            Some(
                vehicles
                    .iter()
                    .map(|v| {
                        Downwash::of(&v.airframe).ok_or_else(|| WorldError::NoDownwash {
                            vehicle: v.name.clone(),
                            airframe: v.airframe.name.clone(),
                        })
                    })
                    .collect::<Result<Vec<_>, _>>()?,
            )
        } else {
            None
        };
        let engine = match kind {
            ModelKind::Rapier => {
                let mut world = Box::new(new_world(
                    &options.rapier,
                    vehicles[0].airframe.gravity_mps2,
                ));
                if !options.ccd {
                    // rapier sweeps fast bodies against fixed colliders unless its continuous
                    // pass is off altogether.
                    world.integration_parameters.max_ccd_substeps = 0;
                }
                let mut tracker = ContactTracker::default();
                let mut bodies: Vec<RapierBody> = Vec::new();
                for (i, v) in vehicles.iter().enumerate() {
                    let b = RapierBody::insert(
                        &mut world,
                        &v.airframe,
                        &v.initial,
                        &options.rapier,
                        options.forces(&v.airframe),
                        options.ccd,
                    );
                    keep_apart(&mut world, &b, options.vehicles_collide);
                    for c in b.colliders() {
                        tracker.add(*c, Part::Vehicle(i));
                    }
                    bodies.push(b);
                }
                // The obstacles have the ground's friction and restitution.
                let ground = options.rapier.ground.unwrap_or_default();
                for (k, o) in obstacles.iter().enumerate() {
                    let (shape, pose) = collision_shape(&o.primitive());
                    let collider = ColliderBuilder::new(shape)
                        .position(pose_to_rapier(&pose))
                        .friction(ground.friction)
                        .restitution(ground.restitution)
                        .build();
                    tracker.add(world.insert_collider(collider, None), Part::Obstacle(k));
                }
                if let Some(g) = insert_ground(&mut world, &options.rapier) {
                    tracker.add(g, Part::Ground);
                }
                for b in &mut bodies {
                    b.complete(&mut world);
                }
                Engine::Rapier {
                    world,
                    bodies,
                    contacts: tracker,
                }
            }
            ModelKind::Full => Engine::Full {
                models: vehicles
                    .iter()
                    .map(|v| {
                        build(
                            ModelKind::Full,
                            &v.airframe,
                            &v.initial,
                            &ModelOptions {
                                rapier: options.rapier,
                                forces: options.forces,
                                wind: options.wind.as_ref(),
                                ..ModelOptions::default()
                            },
                        )
                    })
                    .collect(),
            },
            other => return Err(WorldError::Model(other)),
        };
        Ok(Self {
            names: vehicles.iter().map(|v| v.name.clone()).collect(),
            options: options.clone(),
            airframes: vehicles.iter().map(|v| v.airframe.clone()).collect(),
            obstacles: obstacles.iter().map(|o| o.name.clone()).collect(),
            downwash,
            engine,
            contacts: Vec::new(),
        })
    }

    /// The wind at `t_s`, earth frame, m/s (the same for every vehicle; zero in still air).
    pub fn wind_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        self.options
            .wind
            .as_ref()
            .map_or_else(Vector3::zeros, |w| w.velocity_earth_mps(t_s))
    }

    /// Which model the world runs on.
    pub fn kind(&self) -> ModelKind {
        match self.engine {
            Engine::Rapier { .. } => ModelKind::Rapier,
            Engine::Full { .. } => ModelKind::Full,
        }
    }

    /// How many vehicles.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    /// Whether it has no vehicle (never: a world is built with at least one).
    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// The vehicles' names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Vehicle `i`'s state now.
    pub fn state(&self, i: usize) -> Option<State> {
        match &self.engine {
            Engine::Rapier { bodies, .. } => bodies.get(i).map(RapierBody::state),
            Engine::Full { models } => models.get(i).map(|m| m.state()),
        }
    }

    /// Whether contact with the obstacles, the ground and the other vehicles is modelled:
    /// on `rapier`, not on `full`.
    pub fn models_contact(&self) -> bool {
        matches!(self.engine, Engine::Rapier { .. })
    }

    /// The contacts that started so far, in time order (none on `full`).
    pub fn contacts(&self) -> &[ContactEvent] {
        &self.contacts
    }

    /// Vehicle `i`'s rotor speeds now with `throttles` applied from now on, rad/s, for
    /// airframes whose rotors have a top speed.
    pub fn rotor_speeds_radps(
        &self,
        i: usize,
        throttles: &Throttles,
    ) -> Option<[f64; crate::airframe::N_ROTORS]> {
        match &self.engine {
            Engine::Rapier { bodies, .. } => bodies.get(i)?.rotor_speeds_radps(throttles),
            Engine::Full { models } => models.get(i)?.rotor_speeds_radps(throttles),
        }
    }

    /// What an accelerometer at vehicle `i`'s centre of mass reads now with `throttles`
    /// applied (see [`Model::specific_force_body_mps2`]), body axes, m/s².
    pub fn specific_force_body_mps2(
        &self,
        i: usize,
        t_s: f64,
        throttles: &Throttles,
    ) -> Vector3<f64> {
        match &self.engine {
            Engine::Rapier { world, bodies, .. } => {
                bodies.get(i).map_or_else(Vector3::zeros, |b| {
                    b.specific_force_body_mps2(world, t_s, throttles, 0.0)
                })
            }
            Engine::Full { models } => models.get(i).map_or_else(Vector3::zeros, |m| {
                m.specific_force_body_mps2(t_s, throttles)
            }),
        }
    }

    /// Every vehicle's state now, in order.
    pub fn states(&self) -> Vec<State> {
        (0..self.len()).filter_map(|i| self.state(i)).collect()
    }

    /// The push of the other vehicles on each vehicle at the states now, body axes (`None`
    /// where there is none): the downwash of every vehicle above within
    /// [`DOWNWASH_RANGE_M`], along the vehicle's body −z at its centre of mass.
    pub fn interactions(&self) -> Vec<Option<BodyWrench>> {
        self.pushes().unwrap_or_else(|| vec![None; self.len()])
    }

    /// [`World::interactions`], `None` when the downwash is off (nothing to compute).
    fn pushes(&self) -> Option<Vec<Option<BodyWrench>>> {
        let coefficients = self.downwash.as_ref()?;
        let positions: Vec<Vector3<f64>> =
            self.states().iter().map(|s| s.position_earth_m).collect();
        Some(downwash_pushes(&positions, coefficients))
    }

    /// `n` steps of `dt_s` from `t_s` with `throttles` held: the same as `n` calls of
    /// [`World::step`] (at `t_s + k dt_s`), except that on `full` without the downwash, where
    /// nothing couples the vehicles within the steps, each vehicle's model steps all `n` at
    /// once and reports its state only at the end ([`Model::step_n`]).
    pub fn step_n(
        &mut self,
        t_s: f64,
        throttles: &[Throttles],
        dt_s: f64,
        n: u64,
    ) -> Result<(), WorldError> {
        self.check_throttles(throttles)?;
        if let (Engine::Full { models }, None) = (&mut self.engine, &self.downwash) {
            for (m, u) in models.iter_mut().zip(throttles) {
                m.set_interaction(None);
                m.step_n(t_s, u, dt_s, n);
            }
            return Ok(());
        }
        for k in 0..n {
            self.step(t_s + k as f64 * dt_s, throttles, dt_s)?;
        }
        Ok(())
    }

    /// Refuses throttles for another number of vehicles, or any outside [0, 1].
    fn check_throttles(&self, throttles: &[Throttles]) -> Result<(), WorldError> {
        if throttles.len() != self.len() {
            return Err(WorldError::Throttles {
                given: throttles.len(),
                vehicles: self.len(),
            });
        }
        match throttles
            .iter()
            .position(|u| !crate::airframe::throttles_in_range(u))
        {
            Some(i) => Err(WorldError::BadThrottles {
                vehicle: self.names[i].clone(),
                throttles: throttles[i],
            }),
            None => Ok(()),
        }
    }

    /// Advances every vehicle from `t_s` by `dt_s`, vehicle `i` with `throttles[i]` held, and
    /// the other vehicles' push taken at the states now and held over the step.
    pub fn step(&mut self, t_s: f64, throttles: &[Throttles], dt_s: f64) -> Result<(), WorldError> {
        self.check_throttles(throttles)?;
        let pushes = self.pushes();
        let push = |i: usize| pushes.as_ref().and_then(|p| p[i]);
        match &mut self.engine {
            Engine::Rapier {
                world,
                bodies,
                contacts,
            } => {
                for (i, (b, u)) in bodies.iter_mut().zip(throttles).enumerate() {
                    b.set_interaction(push(i));
                    b.apply(world, t_s, u, dt_s);
                }
                world.integration_parameters.dt = dt_s;
                world.step();
                for b in bodies.iter_mut() {
                    b.read_back(world);
                }
                let (names, obstacles) = (&self.names, &self.obstacles);
                let name = |p: Part| match p {
                    Part::Vehicle(i) => names[i].clone(),
                    Part::Obstacle(k) => obstacles[k].clone(),
                    Part::Ground => "ground".to_string(),
                };
                contacts.after_step(world, t_s, &name, &mut self.contacts);
            }
            Engine::Full { models } => {
                for (i, (m, u)) in models.iter_mut().zip(throttles).enumerate() {
                    m.set_interaction(push(i));
                    m.step(t_s, u, dt_s);
                }
            }
        }
        Ok(())
    }
}
