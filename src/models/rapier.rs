//! The airframe as one `rapier3d-f64` rigid body, with rotor forces applied every step.
//!
//! Mass properties come from the [`Airframe`] (colliders have density 0, so they add no mass),
//! gravity is `-g` along world z, gyroscopic forces are on, sleeping is off. Before each step
//! the user forces are reset and the sum of the [`Forces`] list (rotor thrust with its induced
//! inflow, evaluated from the body's motion at the start of the step, and whatever else the
//! list holds) is applied at the centre of mass as one force and one torque. rapier
//! integrates with symplectic Euler, so its error against the RK4 models is first order in
//! `dt`.

use super::geometry::CollisionGeometry;
use super::glam::{
    mat_to_rapier, pose_to_rapier, rot_from_rapier, rot_to_rapier, vec_from_rapier, vec_to_rapier,
};
use super::motors::{hover_speeds_radps, MotorLag};
use super::{Contact, Model, ModelKind};
use crate::airframe::{Airframe, Throttles, N_ROTORS};
use crate::forces::{
    air_velocity_body_mps, Actuators, BodyWrench, ForceContext, ForceOptions, Forces,
};
use crate::frames::{EulerZyx, State, YawUnwrap};
use nalgebra::{Matrix3, Vector3};
use rapier3d::math::Pose;
use rapier3d::prelude::{
    ColliderBuilder, ColliderHandle, MassProperties, PhysicsWorld, RigidBodyBuilder,
    RigidBodyHandle, SharedShape,
};

/// Settings of the rapier world.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct RapierOptions {
    /// Solver substeps per step (`IntegrationParameters::num_solver_iterations`); each substep
    /// integrates velocity and pose with `dt / substeps`, the rotor forces held over the whole
    /// step. Default 4 (rapier's own default): it shrinks the pose's half-step lag, e.g. 2x in
    /// attitude and 4x in elevation on the combined impulse, at no measurable cost for one body;
    /// the rate error, from holding the inflow-dependent forces over the step, is unchanged
    /// (docs/models.md, "rapier's substeps").
    pub substeps: usize,
    /// Gyroscopic term `ω × Iω` (default on; off only to show its effect, as `tests/suite/torque_free.rs` does).
    pub gyroscopic: bool,
    /// A ground plane at z = 0 (default none: open air).
    pub ground: Option<GroundOptions>,
}

with_options!(RapierOptions);

/// The ground plane's contact coefficients; the airframe's colliders get the same ones, so
/// rapier's averaging combine rule yields exactly these.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct GroundOptions {
    /// Coulomb friction coefficient (default 0.8).
    pub friction: f64,
    /// Restitution coefficient e in [0, 1] (default 0: no bounce).
    pub restitution: f64,
}

with_options!(GroundOptions);

impl Default for GroundOptions {
    fn default() -> Self {
        Self {
            friction: 0.8,
            restitution: 0.0,
        }
    }
}

impl Default for RapierOptions {
    fn default() -> Self {
        Self {
            substeps: 4,
            gyroscopic: true,
            ground: None,
        }
    }
}

/// The rapier model: one vehicle alone in its world.
pub struct RapierModel {
    options: RapierOptions,
    world: PhysicsWorld,
    vehicle: RapierBody,
    ground: Option<ColliderHandle>,
    contact: Option<Contact>,
    /// The rotor speeds it starts with (and restarts with on reset), when not hover's.
    start_speeds_radps: Option<[f64; N_ROTORS]>,
}

/// One vehicle of a rapier world: its body and collider, its force list and motors, and its
/// state as last read. [`RapierModel`] is one of them alone in a world; a world of many
/// vehicles (`crate::world`) holds several in one.
pub(crate) struct RapierBody {
    airframe: Airframe,
    forces: Forces,
    body: RigidBodyHandle,
    /// Its colliders: one compound, or one per primitive (none for an airframe without
    /// collision shapes).
    colliders: Vec<ColliderHandle>,
    geometry: CollisionGeometry,
    reported: State,
    yaw: YawUnwrap,
    /// The motor lag, when the airframe has one, and the rotor speeds it integrates, rad/s.
    motors: Option<MotorLag>,
    speeds_radps: [f64; N_ROTORS],
    /// The force list's force applied over the last step, earth frame, N (`None` before the
    /// first step), for the accelerometer.
    applied_force_earth_n: Option<Vector3<f64>>,
}

/// A rapier world with the integration settings of `options`, gravity `gravity_mps2` down.
pub(crate) fn new_world(options: &RapierOptions, gravity_mps2: f64) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.gravity = vec_to_rapier(&Vector3::new(0.0, 0.0, -gravity_mps2));
    world.integration_parameters.num_solver_iterations = options.substeps.max(1);
    if options.ground.is_some() {
        // Speculative contacts 2 mm ahead instead of rapier's 20 mm, and no stabilisation
        // pass: at touch-down speeds of metres per second the wide margin applies contact
        // impulses early and unevenly across the feet. Measured on the 0.5 m drop with
        // restitution 0: 0.10 m/s spurious rebound and 0.9 rad/s spin with rapier's
        // defaults, 0.013 m/s and 0.19 rad/s with these.
        world.integration_parameters.normalized_prediction_distance = 0.002;
        world
            .integration_parameters
            .num_internal_stabilization_iterations = 0;
    }
    world
}

/// Adds the ground of `options` to `world`: the top face of a fixed slab at z = 0, 2 km
/// across.
pub(crate) fn insert_ground(
    world: &mut PhysicsWorld,
    options: &RapierOptions,
) -> Option<ColliderHandle> {
    options.ground.map(|g| {
        let slab = ColliderBuilder::cuboid(1000.0, 1000.0, 1.0)
            .translation(vec_to_rapier(&Vector3::new(0.0, 0.0, -1.0)))
            .friction(g.friction)
            .restitution(g.restitution)
            .build();
        world.insert_collider(slab, None)
    })
}

/// How far ahead a vehicle's soft CCD looks, m: a relative motion of up to this much a step
/// is caught (300 m/s at a 4 ms step, 1,000 m/s at 1 ms).
const SOFT_CCD_PREDICTION_M: f64 = 1.2;

impl RapierBody {
    /// One dynamic body for `airframe` in `world`, centre of mass at `initial`'s position,
    /// under `forces` (plus gravity and contact). `world`'s gravity is scaled to the
    /// airframe's when they differ. With `ccd`, rapier's continuous collision detection sweeps
    /// the body against every other body too (not only fixed ones), and the body gets one
    /// collider per primitive instead of one compound: rapier's sweep skips compound
    /// colliders (measured: a compound disc at 10 m/s passes a 1 cm wall at 50 Hz, a lone
    /// one does not). Call [`RapierBody::complete`] once every collider of the world is in.
    pub(crate) fn insert(
        world: &mut PhysicsWorld,
        airframe: &Airframe,
        initial: &State,
        options: &RapierOptions,
        forces: Forces,
        ccd: bool,
    ) -> Self {
        let q_earth_body = initial.attitude.q_earth_body();
        let com_earth = initial.position_earth_m;
        let origin_earth = com_earth - q_earth_body * airframe.com_base_m;
        let inertia = airframe.inertia_body_kgm2;
        let com = vec_to_rapier(&airframe.com_base_m);
        let off_diagonal = inertia - nalgebra::Matrix3::from_diagonal(&inertia.diagonal());
        let mass_props = if off_diagonal.iter().all(|v| *v == 0.0) {
            // Already principal: no eigen-decomposition, no rounding.
            MassProperties::new(com, airframe.mass_kg, vec_to_rapier(&inertia.diagonal()))
        } else {
            MassProperties::with_inertia_matrix(com, airframe.mass_kg, mat_to_rapier(&inertia))
        };
        let mut builder = RigidBodyBuilder::dynamic()
            .pose(rapier3d::math::Pose::from_parts(
                vec_to_rapier(&origin_earth),
                rot_to_rapier(&q_earth_body),
            ))
            .linvel(vec_to_rapier(&(q_earth_body * initial.velocity_body_mps)))
            .angvel(vec_to_rapier(&(q_earth_body * initial.rates_body_radps)))
            .additional_mass_properties(mass_props)
            .gyroscopic_forces_enabled(options.gyroscopic)
            .can_sleep(false);
        if ccd {
            // Full CCD sweeps a body against every body that is not itself swept, so two
            // vehicles would not be swept against each other; rapier's soft CCD (speculative
            // contacts as far ahead as the pair's relative motion over the step, up to this
            // distance a body) stops them instead.
            builder = builder
                .ccd_enabled(true)
                .soft_ccd_prediction(SOFT_CCD_PREDICTION_M);
        }
        let world_g = -world.gravity.z;
        if world_g != airframe.gravity_mps2 && world_g != 0.0 {
            builder = builder.gravity_scale(airframe.gravity_mps2 / world_g);
        }
        let body = world.insert_body(builder.build());
        let friction = options.ground.map(|g| g.friction).unwrap_or(0.5);
        let restitution = options.ground.map(|g| g.restitution).unwrap_or(0.0);
        let geometry = CollisionGeometry::new(airframe);
        let shapes: Vec<(SharedShape, Pose)> = if ccd {
            geometry
                .parts()
                .iter()
                .map(|(shape, pose)| (shape.clone(), pose_to_rapier(pose)))
                .collect()
        } else {
            geometry
                .compound()
                .map(|c| (c, Pose::IDENTITY))
                .into_iter()
                .collect()
        };
        let colliders = shapes
            .into_iter()
            .map(|(shape, pose)| {
                let collider = ColliderBuilder::new(shape)
                    .position(pose)
                    .density(0.0)
                    .friction(friction)
                    .restitution(restitution)
                    .build();
                world.insert_collider(collider, Some(body))
            })
            .collect();
        Self {
            airframe: airframe.clone(),
            forces,
            body,
            colliders,
            geometry,
            reported: *initial,
            yaw: YawUnwrap::new(initial.attitude.yaw_rad),
            motors: MotorLag::new(airframe),
            speeds_radps: hover_speeds_radps(airframe).unwrap_or([0.0; N_ROTORS]),
            applied_force_earth_n: None,
        }
    }

    /// Folds the additional mass properties in (rapier does it lazily; now, so that the body
    /// is complete before the first step) and reads the state.
    pub(crate) fn complete(&mut self, world: &mut PhysicsWorld) {
        let PhysicsWorld {
            bodies, colliders, ..
        } = world;
        bodies[self.body].recompute_mass_properties_from_colliders(colliders);
        self.reported = self.read_state(world);
        self.reported.attitude.yaw_rad = self.yaw.unwrap(self.reported.attitude.yaw_rad);
    }

    fn read_state(&self, world: &PhysicsWorld) -> State {
        let rb = &world.bodies[self.body];
        let q_earth_body = rot_from_rapier(rb.rotation());
        let q_body_earth = q_earth_body.inverse();
        State {
            position_earth_m: vec_from_rapier(rb.center_of_mass()),
            attitude: EulerZyx::from_q_earth_body(&q_earth_body),
            velocity_body_mps: q_body_earth * vec_from_rapier(rb.linvel()),
            rates_body_radps: q_body_earth * vec_from_rapier(rb.angvel()),
        }
    }

    /// The state as last read.
    pub(crate) fn state(&self) -> State {
        self.reported
    }

    /// Its rigid body.
    pub(crate) fn handle(&self) -> RigidBodyHandle {
        self.body
    }

    /// Its colliders (none if its airframe has no collision shapes).
    pub(crate) fn colliders(&self) -> &[ColliderHandle] {
        &self.colliders
    }

    /// Sets the other vehicles' push held over the next steps.
    pub(crate) fn set_interaction(&mut self, wrench: Option<BodyWrench>) {
        self.forces.set_interaction(wrench);
    }

    /// The force list's wrench on the body as it is now, with `throttles` from now on, and
    /// the rotation body → earth it was taken at.
    fn wrench_at(
        &self,
        world: &PhysicsWorld,
        t_s: f64,
        throttles: &Throttles,
    ) -> (BodyWrench, Matrix3<f64>) {
        let s = &self.reported;
        let q_earth_body = rot_from_rapier(world.bodies[self.body].rotation());
        let r_earth_body = *q_earth_body.to_rotation_matrix().matrix();
        // The wind sampled at the step's start and held over it, as in `full`.
        let wind = self.forces.wind_earth_mps(t_s);
        let air = air_velocity_body_mps(&s.velocity_body_mps, &r_earth_body, &wind);
        let wrench = self.forces.total(
            self.forces.wrench(&ForceContext {
                t_s,
                position_earth_m: &s.position_earth_m,
                r_earth_body: &r_earth_body,
                air_velocity_body_mps: &air,
                rates_body_radps: &s.rates_body_radps,
                actuators: &Actuators {
                    throttles: *throttles,
                    rotor_speeds_radps: self
                        .motors
                        .map(|m| m.effective_radps(&self.speeds_radps, throttles)),
                },
            }),
        );
        (wrench, r_earth_body)
    }

    /// Before the world's step from `t_s` by `dt_s`: the force list's force and torque with
    /// `throttles` held, applied to the body, and the rotor speeds advanced over the step.
    pub(crate) fn apply(
        &mut self,
        world: &mut PhysicsWorld,
        t_s: f64,
        throttles: &Throttles,
        dt_s: f64,
    ) {
        let (wrench, r_earth_body) = self.wrench_at(world, t_s, throttles);
        let rb = &mut world.bodies[self.body];
        rb.reset_forces(false);
        rb.reset_torques(false);
        // The rotor speeds advance exactly over the step (a first-order lag under a held
        // command); the forces above used those at its start, as for the body's motion.
        if let Some(m) = &self.motors {
            self.speeds_radps = m.step_exact(&self.speeds_radps, throttles, dt_s);
        }
        let force_earth_n = r_earth_body * wrench.force_body_n;
        self.applied_force_earth_n = Some(force_earth_n);
        rb.add_force(vec_to_rapier(&force_earth_n), false);
        rb.add_torque(
            vec_to_rapier(&(r_earth_body * wrench.torque_body_nm)),
            false,
        );
    }

    /// After the world's step: reads the new state.
    pub(crate) fn read_back(&mut self, world: &PhysicsWorld) {
        let mut next = self.read_state(world);
        next.attitude.yaw_rad = self.yaw.unwrap(next.attitude.yaw_rad);
        self.reported = next;
    }

    /// What an accelerometer at the centre of mass reads (see
    /// [`Model::specific_force_body_mps2`]), with the ground's normal force `normal_n`.
    pub(crate) fn specific_force_body_mps2(
        &self,
        world: &PhysicsWorld,
        t_s: f64,
        throttles: &Throttles,
        normal_n: f64,
    ) -> Vector3<f64> {
        let normal_earth_n = Vector3::new(0.0, 0.0, normal_n);
        let q_earth_body = rot_from_rapier(world.bodies[self.body].rotation());
        let force_earth_n = match self.applied_force_earth_n {
            Some(f) => f,
            None => {
                let (wrench, r_earth_body) = self.wrench_at(world, t_s, throttles);
                r_earth_body * wrench.force_body_n
            }
        };
        q_earth_body.inverse() * (force_earth_n + normal_earth_n) / self.airframe.mass_kg
    }

    /// Rotor speeds now, rad/s (see [`Model::rotor_speeds_radps`]).
    pub(crate) fn rotor_speeds_radps(&self, throttles: &Throttles) -> Option<[f64; N_ROTORS]> {
        match &self.motors {
            Some(m) => Some(m.effective_radps(&self.speeds_radps, throttles)),
            None => self.airframe.steady_speeds_radps(throttles),
        }
    }
}

impl RapierModel {
    /// One dynamic body for `airframe`, centre of mass at `initial`'s position, under the
    /// rotor forces.
    pub fn new(airframe: &Airframe, initial: &State, options: RapierOptions) -> Self {
        let forces = Forces::new(airframe, ForceOptions::default());
        Self::with_forces(airframe, initial, options, forces)
    }

    /// As [`RapierModel::new`], under `forces` (plus gravity and contact);
    /// [`Forces::none`] gives a bare body.
    pub fn with_forces(
        airframe: &Airframe,
        initial: &State,
        options: RapierOptions,
        forces: Forces,
    ) -> Self {
        let mut world = new_world(&options, airframe.gravity_mps2);
        let vehicle = RapierBody::insert(&mut world, airframe, initial, &options, forces, false);
        let ground = insert_ground(&mut world, &options);
        let mut model = Self {
            options,
            world,
            vehicle,
            ground,
            contact: None,
            start_speeds_radps: None,
        };
        model.vehicle.complete(&mut model.world);
        model.contact = model.read_contact(&model.vehicle.reported, 0.0);
        model
    }

    /// Starts the rotors at `speeds_radps` (an airframe with motor lag; hover's otherwise),
    /// now and at every reset.
    pub(crate) fn start_rotor_speeds(&mut self, speeds_radps: [f64; N_ROTORS]) {
        self.start_speeds_radps = Some(speeds_radps);
        if self.vehicle.motors.is_some() {
            self.vehicle.speeds_radps = speeds_radps;
        }
    }

    /// Mass the rapier body ended up with, kg.
    pub fn body_mass_kg(&self) -> f64 {
        self.world.bodies[self.vehicle.body].mass()
    }

    /// Inertia tensor of the rapier body about its centre of mass, in body axes, kg·m².
    pub fn body_inertia_kgm2(&self) -> nalgebra::Matrix3<f64> {
        let rb = &self.world.bodies[self.vehicle.body];
        let mp = rb.mass_properties().local_mprops;
        let frame = rot_from_rapier(&mp.principal_inertia_local_frame);
        let d = vec_from_rapier(mp.principal_inertia());
        let r = *frame.to_rotation_matrix().matrix();
        r * nalgebra::Matrix3::from_diagonal(&d) * r.transpose()
    }

    /// Centre of mass of the rapier body in the base-link frame, m.
    pub fn body_local_com_m(&self) -> Vector3<f64> {
        vec_from_rapier(self.world.bodies[self.vehicle.body].local_center_of_mass())
    }

    /// How many colliders the world holds: one compound collider for the airframe's URDF
    /// primitives (none without collision shapes), plus the ground plane when there is one.
    pub fn collider_count(&self) -> usize {
        self.world.colliders.len()
    }
}

impl RapierModel {
    fn read_contact(&self, state: &State, dt_s: f64) -> Option<Contact> {
        let ground = self.ground?;
        let impulse: f64 = self
            .world
            .narrow_phase
            .contact_pairs_with(ground)
            .map(|pair| pair.total_impulse_magnitude())
            .sum();
        // Higher than the geometry reaches, the lowest point is above 1 µm: no contact, no
        // penetration, the same as computing it.
        let lowest = self
            .vehicle
            .geometry
            .lowest_point_near_ground_m(state)
            .unwrap_or(f64::INFINITY);
        let normal_force_n = if dt_s > 0.0 { impulse / dt_s } else { 0.0 };
        Some(Contact {
            // Touching: the ground pushes, or a collider reaches z = 0 (1 nm of rounding).
            in_contact: impulse > 0.0 || lowest <= 1e-9,
            normal_force_n,
            penetration_m: (-lowest).max(0.0),
        })
    }
}

impl Model for RapierModel {
    fn kind(&self) -> ModelKind {
        ModelKind::Rapier
    }

    fn state(&self) -> State {
        self.vehicle.reported
    }

    fn step(&mut self, t_s: f64, throttles: &Throttles, dt_s: f64) {
        self.vehicle.apply(&mut self.world, t_s, throttles, dt_s);
        self.world.integration_parameters.dt = dt_s;
        self.world.step();
        self.vehicle.read_back(&self.world);
        self.contact = self.read_contact(&self.vehicle.reported, dt_s);
    }

    fn reset(&mut self, state: &State) {
        // A new world: nothing of the old one (contact pairs, warm-start impulses) carries
        // over, so a reset run repeats a fresh one bit for bit.
        let start = self.start_speeds_radps;
        *self = Self::with_forces(
            &self.vehicle.airframe,
            state,
            self.options,
            self.vehicle.forces.clone(),
        );
        if let Some(speeds) = start {
            self.start_rotor_speeds(speeds);
        }
    }

    fn set_interaction(&mut self, wrench: Option<BodyWrench>) {
        self.vehicle.set_interaction(wrench);
    }

    fn contact(&self) -> Option<Contact> {
        self.contact
    }

    fn wind_earth_mps(&self, t_s: f64) -> Vector3<f64> {
        self.vehicle.forces.wind_earth_mps(t_s)
    }

    fn specific_force_body_mps2(&self, t_s: f64, throttles: &Throttles) -> Vector3<f64> {
        // What rapier integrated over the last step: the force list's force held over it, plus
        // the ground's normal force along earth z (its friction left out); before the first
        // step, the force list's at `throttles`.
        let normal_n = self.contact.map_or(0.0, |c| c.normal_force_n);
        self.vehicle
            .specific_force_body_mps2(&self.world, t_s, throttles, normal_n)
    }

    fn rotor_speeds_radps(&self, throttles: &Throttles) -> Option<[f64; N_ROTORS]> {
        self.vehicle.rotor_speeds_radps(throttles)
    }
}
