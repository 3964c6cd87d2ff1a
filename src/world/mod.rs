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
mod obstacle;
mod run;

pub use contacts::ContactEvent;
pub use obstacle::Obstacle;
pub use run::{fly, Flight, FlyError, WorldStop};

use crate::airframe::{Airframe, Shape, Throttles};
use crate::forces::{BodyWrench, Downwash, ForceOptions, Forces, DOWNWASH_RANGE_M};
use crate::frames::State;
use crate::models::{
    build, collision_shape, insert_ground, new_world, pose_to_rapier, CollisionGeometry, Model,
    ModelKind, ModelOptions, RapierBody, RapierOptions,
};
use crate::wind::WindField;
use contacts::{ContactTracker, Part};
use nalgebra::Vector3;
use rapier3d::prelude::{
    ColliderBuilder, Group, InteractionGroups, InteractionTestMode, PhysicsWorld,
};

/// The most vehicles one world holds.
pub const MAX_VEHICLES: usize = 10_000;

/// One vehicle of a world as it starts.
#[derive(Debug, Clone)]
pub struct VehicleSpec {
    /// Its name (unique in the world).
    pub name: String,
    /// Its airframe.
    pub airframe: Airframe,
    /// Its state at t = 0.
    pub initial: State,
}

/// How a world is built.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldOptions {
    /// The rapier world: substeps, gyroscopic term, ground plane (`rapier` only; default
    /// [`RapierOptions::default`], open air).
    pub rapier: RapierOptions,
    /// The optional forces of every vehicle's list (default none).
    pub forces: ForceOptions,
    /// gym-pybullet-drones' downwash between the vehicles (default off).
    pub downwash: bool,
    /// rapier's continuous collision detection on every vehicle, so that a vehicle crossing
    /// more than its own thickness (or an obstacle's) in one step does not pass through it
    /// (`rapier` only; default on).
    pub ccd: bool,
    /// Whether the vehicles collide with each other (default true). Off, rapier's collision
    /// groups let each touch the ground and the obstacles only, and vehicles may start inside
    /// each other: a batch of independent environments sharing one world.
    pub vehicles_collide: bool,
    /// The wind every vehicle flies through (default none, still air). It is uniform in
    /// space: each vehicle sees the same wind at the same time, gusts and turbulence
    /// included. A vehicle's wake does not change it (the downwash is a force of its own).
    pub wind: Option<WindField>,
}

impl Default for WorldOptions {
    fn default() -> Self {
        Self {
            rapier: RapierOptions::default(),
            forces: ForceOptions::default(),
            downwash: false,
            ccd: true,
            vehicles_collide: true,
            wind: None,
        }
    }
}

impl WorldOptions {
    /// A vehicle's force list: its airframe's forces with the options' extras, in the
    /// world's wind.
    fn forces(&self, airframe: &Airframe) -> Forces {
        let forces = Forces::new(airframe, self.forces);
        match &self.wind {
            Some(w) => forces.with_wind(w.clone()),
            None => forces,
        }
    }
}

/// Why a world cannot be built or stepped.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WorldError {
    /// No vehicle.
    #[error("a world needs at least one vehicle")]
    Empty,
    /// More than [`MAX_VEHICLES`].
    #[error("{0} vehicles: a world holds at most {MAX_VEHICLES}")]
    TooMany(usize),
    /// Two vehicles or obstacles with one name, or one named `ground`.
    #[error("two vehicles or obstacles are named '{0}' (and 'ground' is the ground's)")]
    DuplicateName(String),
    /// An obstacle that cannot be.
    #[error("obstacle '{name}': {why}")]
    Obstacle { name: String, why: String },
    /// Two vehicles, or a vehicle and an obstacle, overlap at the start.
    #[error("vehicle '{vehicle}' starts inside {other}")]
    Overlap { vehicle: String, other: String },
    /// A model without the vehicles' interactions.
    #[error(
        "a world of vehicles runs on rapier or full, not {0} (which flies each vehicle alone)"
    )]
    Model(ModelKind),
    /// The downwash asked for a vehicle whose airframe has no coefficients.
    #[error("vehicle '{vehicle}': the downwash needs gym-pybullet-drones' dw_coeff_1..3 and prop_radius in its airframe's <properties>, which {airframe} has not")]
    NoDownwash { vehicle: String, airframe: String },
    /// A vehicle index past the last.
    #[error("no vehicle {index}: the world has {vehicles}")]
    NoVehicle { index: usize, vehicles: usize },
    /// Throttles for another number of vehicles.
    #[error("{given} throttle sets for {vehicles} vehicles")]
    Throttles { given: usize, vehicles: usize },
    /// A vehicle's throttles outside [0, 1] ([`crate::airframe::throttles_in_range`]).
    #[error(
        "vehicle '{vehicle}': throttles {throttles:?}: each must be a finite number in [0, 1]"
    )]
    BadThrottles {
        vehicle: String,
        throttles: Throttles,
    },
}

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

/// Beyond this many wake widths |β| to the side, exp(−½(Δxy/β)²) is exactly 0 in f64
/// (exp(−748.8) underflows), so the pair adds exactly nothing and need not be evaluated.
const WAKE_WIDTHS_TO_ZERO: f64 = 38.7;

/// The horizontal distance within which `upper`'s wake can push at height difference `dz_m`,
/// m: [`DOWNWASH_RANGE_M`], or less where the wake's Gaussian is exactly 0 beyond.
fn wake_reach_m(upper: &Downwash, dz_m: f64) -> f64 {
    let [_, c2, c3] = upper.coefficients;
    (WAKE_WIDTHS_TO_ZERO * (c2 * dz_m + c3).abs()).min(DOWNWASH_RANGE_M)
}

/// The downwash push on each vehicle at `positions` from every other vehicle above it within
/// [`DOWNWASH_RANGE_M`] horizontally, each upper vehicle with its own `coefficients`: the
/// sum over every such pair, in vehicle order, bit for bit, but at the cost of the pairs
/// within reach. The vehicles go into square cells as wide as the farthest reach any pair of
/// the world's height range can have, and a vehicle looks for the vehicles above it in its
/// own and the eight neighbouring cells only; a pair farther apart than the upper wake's
/// reach at their height difference adds exactly 0 and is skipped.
fn downwash_pushes(
    positions: &[Vector3<f64>],
    coefficients: &[Downwash],
) -> Vec<Option<BodyWrench>> {
    let n = positions.len();
    let (z_lo, z_hi) = positions
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.z), hi.max(p.z))
        });
    // |β| is largest at one end of the heights' range (it is affine in Δz).
    let cell_m = coefficients
        .iter()
        .map(|c| wake_reach_m(c, 0.0).max(wake_reach_m(c, (z_hi - z_lo).max(0.0))))
        .fold(0.0, f64::max)
        .max(1e-6);
    let cell = |p: &Vector3<f64>| {
        // Clamped so that a vehicle far out cannot overflow the cell index.
        let c = |v: f64| (v / cell_m).floor().clamp(-1e15, 1e15) as i64;
        (c(p.x), c(p.y))
    };
    let mut by_cell: Vec<((i64, i64), usize)> = positions.iter().map(cell).zip(0..n).collect();
    by_cell.sort_unstable();
    let mut near: Vec<usize> = Vec::new();
    positions
        .iter()
        .enumerate()
        .map(|(j, pj)| {
            let (cx, cy) = cell(pj);
            near.clear();
            for x in cx.saturating_sub(1)..=cx.saturating_add(1) {
                let from = by_cell.partition_point(|(c, _)| *c < (x, cy.saturating_sub(1)));
                let to = by_cell.partition_point(|(c, _)| *c <= (x, cy.saturating_add(1)));
                near.extend(by_cell[from..to].iter().map(|(_, i)| *i).filter(|i| {
                    let pi = positions[*i];
                    let dz = pi.z - pj.z;
                    *i != j
                        && dz > 0.0
                        && (pi.x - pj.x).hypot(pi.y - pj.y) < wake_reach_m(&coefficients[*i], dz)
                }));
            }
            if near.is_empty() {
                return None;
            }
            // In vehicle order, so that the sum is the same whatever the world's layout.
            near.sort_unstable();
            let push_n: f64 = near
                .iter()
                .map(|i| {
                    let pi = positions[*i];
                    coefficients[*i].force_n(pi.z - pj.z, (pi.x - pj.x).hypot(pi.y - pj.y))
                })
                .fold(0.0, |sum, f| sum + f);
            Some(BodyWrench {
                force_body_n: Vector3::new(0.0, 0.0, -push_n),
                torque_body_nm: Vector3::zeros(),
            })
        })
        .collect()
}

/// The bounding radius of a primitive about its frame's origin, m.
fn bounding_radius_m(shape: &Shape) -> f64 {
    match shape {
        Shape::Box { size_m } => size_m.norm() / 2.0,
        Shape::Sphere { radius_m } => *radius_m,
        Shape::Cylinder { radius_m, length_m } => radius_m.hypot(length_m / 2.0),
        Shape::Capsule { radius_m, length_m } => radius_m + length_m / 2.0,
    }
}

/// Refuses vehicles that start overlapping one another or an obstacle. The vehicles are swept
/// along x by their reach, so only near pairs are tested exactly.
fn check_overlaps(
    vehicles: &[VehicleSpec],
    obstacles: &[Obstacle],
    vehicles_collide: bool,
) -> Result<(), WorldError> {
    let geometry: Vec<CollisionGeometry> = vehicles
        .iter()
        .map(|v| CollisionGeometry::new(&v.airframe))
        .collect();
    let mut order: Vec<usize> = (0..vehicles.len()).collect();
    let lo = |i: usize| vehicles[i].initial.position_earth_m.x - geometry[i].reach_m();
    order.sort_by(|a, b| lo(*a).total_cmp(&lo(*b)).then(a.cmp(b)));
    for (k, &i) in order.iter().enumerate() {
        if !vehicles_collide {
            break;
        }
        let (pi, ri) = (vehicles[i].initial.position_earth_m, geometry[i].reach_m());
        for &j in &order[k + 1..] {
            if lo(j) > pi.x + ri {
                break;
            }
            let pj = vehicles[j].initial.position_earth_m;
            if (pi - pj).norm() <= ri + geometry[j].reach_m()
                && geometry[i].overlaps(&vehicles[i].initial, &geometry[j], &vehicles[j].initial)
            {
                let (a, b) = (i.min(j), i.max(j));
                return Err(WorldError::Overlap {
                    vehicle: vehicles[b].name.clone(),
                    other: format!("vehicle '{}'", vehicles[a].name),
                });
            }
        }
    }
    for o in obstacles {
        let (shape, pose) = collision_shape(&o.primitive());
        let reach = bounding_radius_m(&o.shape);
        for (v, g) in vehicles.iter().zip(&geometry) {
            if (v.initial.position_earth_m - o.position_m).norm() <= reach + g.reach_m()
                && g.overlaps_shape(&v.initial, &shape, &pose)
            {
                return Err(WorldError::Overlap {
                    vehicle: v.name.clone(),
                    other: format!("obstacle '{}'", o.name),
                });
            }
        }
    }
    Ok(())
}

/// Puts `body`'s colliders in a group of their own that collides with everything else, when
/// the vehicles are not to collide with each other.
fn keep_apart(world: &mut PhysicsWorld, body: &RapierBody, vehicles_collide: bool) {
    if vehicles_collide {
        return;
    }
    let groups = InteractionGroups::new(
        Group::GROUP_1,
        Group::ALL.difference(Group::GROUP_1),
        InteractionTestMode::And,
    );
    for c in body.colliders() {
        if let Some(collider) = world.colliders.get_mut(*c) {
            collider.set_collision_groups(groups);
        }
    }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_downwash_in_cells_is_every_pairs_sum_bit_for_bit() {
        // 500 vehicles scattered over 60 m x 40 m and 3 m of height (a fixed pseudo-random
        // pattern), some exactly 10 m apart in x, at the edge of the range, and 25 stacks of
        // four 1 cm to the side of one another: the cells must find every pair that testing
        // all N² finds with a push that is not exactly 0, and sum in the same order. A pair
        // they skip adds exactly 0 (+0 to a sum of non-negative terms), so the pushes must
        // be equal bit for bit, a vehicle with none counting as 0.
        let cf2x = Downwash {
            coefficients: [2267.18, 0.16, -0.11],
            prop_radius_m: 2.31348e-2,
        };
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let positions: Vec<Vector3<f64>> = (0..600)
            .map(|i| {
                if i >= 500 {
                    let (stack, level) = ((i - 500) / 4, (i - 500) % 4);
                    return Vector3::new(
                        3.0 * stack as f64 + 0.01 * level as f64,
                        20.0,
                        1.0 + 0.3 * level as f64,
                    );
                }
                let x = if i % 50 == 0 {
                    10.0 * (i / 50) as f64
                } else {
                    60.0 * next()
                };
                Vector3::new(x, 40.0 * next(), 1.0 + 3.0 * next())
            })
            .collect();
        let coefficients = vec![cf2x; positions.len()];
        let cells = downwash_pushes(&positions, &coefficients);
        let (mut pairs, mut pushed) = (0, 0);
        for (j, pj) in positions.iter().enumerate() {
            let mut sum = 0.0;
            for (i, pi) in positions.iter().enumerate() {
                let (dz, dxy) = (pi.z - pj.z, (pi.x - pj.x).hypot(pi.y - pj.y));
                if i != j && dz > 0.0 && dxy < DOWNWASH_RANGE_M {
                    sum += cf2x.force_n(dz, dxy);
                    pairs += 1;
                }
            }
            let got = cells[j].map_or(0.0, |w| -w.force_body_n.z);
            assert_eq!(got.to_bits(), sum.to_bits(), "vehicle {j}: {got} vs {sum}");
            pushed += usize::from(sum > 0.0);
        }
        // Pairs in range, and vehicles truly pushed (the 75 lower ones of the stacks, and
        // any of the scattered that happen to be in a wake): a test of vehicles out of each
        // other's range, or of none in a wake, would prove nothing.
        assert!(
            pairs > 10_000 && pushed >= 75,
            "{pairs} pairs, {pushed} pushed"
        );
    }
}
