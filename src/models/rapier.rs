//! The airframe as one `rapier3d-f64` rigid body, with rotor forces applied every step.
//!
//! Mass properties come from the [`Airframe`] (colliders have density 0, so they add no mass),
//! gravity is `-g` along world z, gyroscopic forces are on, sleeping is off. Before each step
//! the user forces are reset and every rotor's thrust (with its induced inflow, evaluated from
//! the body's velocity at the start of the step) is applied at the rotor hub along body +z,
//! with its reaction torque about body +z. rapier integrates with symplectic Euler, so its
//! error against the RK4 models is first order in `dt`.
//!
//! rapier 0.36 computes in glam; [`convert`] is the one boundary to nalgebra.

use super::{Model, ModelKind};
use crate::airframe::{Airframe, CollisionShape, Shape};
use crate::frames::{EulerZyx, State, YawUnwrap};
use crate::rotor::{rotor_loads, Throttles};
use crate::sim::Contact;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::{
    ColliderBuilder, ColliderHandle, MassProperties, PhysicsWorld, RigidBodyBuilder,
    RigidBodyHandle, SharedShape,
};

/// The glam ↔ nalgebra boundary.
pub mod convert {
    use nalgebra::{Isometry3, Matrix3, Quaternion, UnitQuaternion, Vector3};
    use rapier3d::math::{Matrix, Pose, Rotation, Vector};

    /// nalgebra vector → rapier vector.
    #[inline]
    pub fn vec_to_rapier(v: &Vector3<f64>) -> Vector {
        Vector::new(v.x, v.y, v.z)
    }

    /// nalgebra 3×3 matrix → rapier matrix.
    #[inline]
    pub fn mat_to_rapier(m: &Matrix3<f64>) -> Matrix {
        // Both are column-major.
        Matrix::from_cols_array(&[
            m[(0, 0)],
            m[(1, 0)],
            m[(2, 0)],
            m[(0, 1)],
            m[(1, 1)],
            m[(2, 1)],
            m[(0, 2)],
            m[(1, 2)],
            m[(2, 2)],
        ])
    }

    /// rapier vector → nalgebra vector.
    #[inline]
    pub fn vec_from_rapier(v: Vector) -> Vector3<f64> {
        Vector3::new(v.x, v.y, v.z)
    }

    /// nalgebra rotation → rapier rotation.
    #[inline]
    pub fn rot_to_rapier(q: &UnitQuaternion<f64>) -> Rotation {
        Rotation::from_xyzw(q.i, q.j, q.k, q.w)
    }

    /// rapier rotation → nalgebra rotation.
    #[inline]
    pub fn rot_from_rapier(q: &Rotation) -> UnitQuaternion<f64> {
        UnitQuaternion::new_normalize(Quaternion::new(q.w, q.x, q.y, q.z))
    }

    /// nalgebra isometry → rapier pose.
    #[inline]
    pub fn pose_to_rapier(p: &Isometry3<f64>) -> Pose {
        Pose::from_parts(
            vec_to_rapier(&p.translation.vector),
            rot_to_rapier(&p.rotation),
        )
    }
}

use convert::*;

/// Settings of the rapier world.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RapierOptions {
    /// Solver substeps per step (`IntegrationParameters::num_solver_iterations`); each substep
    /// integrates velocity and pose with `dt / substeps`, the rotor forces held over the whole
    /// step. Default 4 (rapier's own default): it shrinks the pose's half-step lag, e.g. 2x in
    /// attitude and 4x in elevation on the combined impulse, at no measurable cost for one body;
    /// the rate error, from holding the inflow-dependent forces over the step, is unchanged
    /// (README, "rapier").
    pub substeps: usize,
    /// Gyroscopic term `ω × Iω` (default on; off only to show its effect, as `tests/torque_free.rs` does).
    pub gyroscopic: bool,
    /// Apply the rotor forces (default on; off for the bare-body benchmark).
    pub rotor_forces: bool,
    /// A ground plane at z = 0 (default none: open air).
    pub ground: Option<GroundOptions>,
}

/// The ground plane's contact coefficients; the airframe's colliders get the same ones, so
/// rapier's averaging combine rule yields exactly these.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GroundOptions {
    /// Coulomb friction coefficient (default 0.8).
    pub friction: f64,
    /// Restitution coefficient e in [0, 1] (default 0: no bounce).
    pub restitution: f64,
    /// Ground effect on each rotor's thrust (default off; needs every rotor's radius).
    pub ground_effect: bool,
}

/// Cheeseman-Bennett ground effect: thrust near the ground over thrust far from it,
/// `1 / (1 - (R / 4z)²)` for a rotor of radius `R` at height `z`. The formula diverges as
/// `z → R/4`; below `z = R/2` it is held at its value there (4/3), the usual limit of its
/// validity. Far from the ground it tends to 1 (1.0006 at z = 10 R).
pub fn ground_effect_factor(radius_m: f64, height_m: f64) -> f64 {
    let z = height_m.max(0.5 * radius_m);
    let k = radius_m / (4.0 * z);
    1.0 / (1.0 - k * k)
}

impl Default for GroundOptions {
    fn default() -> Self {
        Self {
            friction: 0.8,
            restitution: 0.0,
            ground_effect: false,
        }
    }
}

/// A collision primitive as a parry shape, with its pose in the base-link frame (URDF
/// cylinders run along z, parry's along y: the pose turns y onto z).
fn collision_shape(c: &CollisionShape) -> (SharedShape, Isometry3<f64>) {
    let turn = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2);
    match c.shape {
        Shape::Box { size_m } => (
            SharedShape::cuboid(size_m.x / 2.0, size_m.y / 2.0, size_m.z / 2.0),
            c.pose_base,
        ),
        Shape::Sphere { radius_m } => (SharedShape::ball(radius_m), c.pose_base),
        Shape::Cylinder { radius_m, length_m } => (
            SharedShape::cylinder(length_m / 2.0, radius_m),
            c.pose_base * turn,
        ),
        Shape::Capsule { radius_m, length_m } => (
            SharedShape::capsule_z(length_m / 2.0, radius_m),
            c.pose_base,
        ),
    }
}

/// The airframe's collision primitives as parry shapes, built once: rapier's compound
/// collider, and the lowest point of the geometry for any state.
#[derive(Clone)]
pub struct CollisionGeometry {
    com_base_m: Vector3<f64>,
    parts: Vec<(SharedShape, Isometry3<f64>)>,
}

impl CollisionGeometry {
    /// The shapes of `airframe`'s `<collision>` elements.
    pub fn new(airframe: &Airframe) -> Self {
        Self {
            com_base_m: airframe.com_base_m,
            parts: airframe.collision.iter().map(collision_shape).collect(),
        }
    }

    /// All primitives as one compound shape in the base-link frame (`None` without any).
    fn compound(&self) -> Option<SharedShape> {
        (!self.parts.is_empty()).then(|| {
            SharedShape::compound(
                self.parts
                    .iter()
                    .map(|(shape, pose)| (pose_to_rapier(pose), shape.clone()))
                    .collect(),
            )
        })
    }

    /// Elevation of the lowest point of the geometry in `state`, m (`None` without collision
    /// geometry). Taken per primitive: a compound's own bounding box is loose once tilted. A
    /// model without a ground is valid while this is > 0.
    pub fn lowest_point_m(&self, state: &State) -> Option<f64> {
        let q = state.attitude.q_earth_body();
        let base = Isometry3::from_parts(
            Translation3::from(state.position_earth_m - q * self.com_base_m),
            q,
        );
        self.parts
            .iter()
            .map(|(shape, pose)| shape.compute_aabb(&pose_to_rapier(&(base * pose))).mins.z)
            .reduce(f64::min)
    }
}

impl Default for RapierOptions {
    fn default() -> Self {
        Self {
            substeps: 4,
            gyroscopic: true,
            rotor_forces: true,
            ground: None,
        }
    }
}

/// The rapier model.
pub struct RapierModel {
    airframe: Airframe,
    options: RapierOptions,
    world: PhysicsWorld,
    body: RigidBodyHandle,
    geometry: CollisionGeometry,
    ground: Option<ColliderHandle>,
    contact: Option<Contact>,
    reported: State,
    yaw: YawUnwrap,
}

impl RapierModel {
    /// One dynamic body for `airframe`, centre of mass at `initial`'s position.
    pub fn new(airframe: &Airframe, initial: &State, options: RapierOptions) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = vec_to_rapier(&Vector3::new(0.0, 0.0, -airframe.gravity_mps2));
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
        let body = RigidBodyBuilder::dynamic()
            .pose(rapier3d::math::Pose::from_parts(
                vec_to_rapier(&origin_earth),
                rot_to_rapier(&q_earth_body),
            ))
            .linvel(vec_to_rapier(&(q_earth_body * initial.velocity_body_mps)))
            .angvel(vec_to_rapier(&(q_earth_body * initial.rates_body_radps)))
            .additional_mass_properties(mass_props)
            .gyroscopic_forces_enabled(options.gyroscopic)
            .can_sleep(false)
            .build();
        let body = world.insert_body(body);
        let friction = options.ground.map(|g| g.friction).unwrap_or(0.5);
        let restitution = options.ground.map(|g| g.restitution).unwrap_or(0.0);
        let geometry = CollisionGeometry::new(airframe);
        if let Some(compound) = geometry.compound() {
            let collider = ColliderBuilder::new(compound)
                .density(0.0)
                .friction(friction)
                .restitution(restitution)
                .build();
            world.insert_collider(collider, Some(body));
        }
        // The ground: the top face of a fixed slab at z = 0, 2 km across.
        let ground = options.ground.map(|g| {
            let slab = ColliderBuilder::cuboid(1000.0, 1000.0, 1.0)
                .translation(vec_to_rapier(&Vector3::new(0.0, 0.0, -1.0)))
                .friction(g.friction)
                .restitution(g.restitution)
                .build();
            world.insert_collider(slab, None)
        });
        // rapier folds the additional mass properties in lazily; do it now so the body is
        // complete before the first step.
        let PhysicsWorld {
            bodies, colliders, ..
        } = &mut world;
        bodies[body].recompute_mass_properties_from_colliders(colliders);
        let mut model = Self {
            airframe: airframe.clone(),
            options,
            world,
            body,
            geometry,
            ground,
            contact: None,
            reported: *initial,
            yaw: YawUnwrap::new(initial.attitude.yaw_rad),
        };
        model.reported = model.read_state();
        model.reported.attitude.yaw_rad = model.yaw.unwrap(model.reported.attitude.yaw_rad);
        model.contact = model.read_contact(&model.reported, 0.0);
        model
    }

    fn read_state(&self) -> State {
        let rb = &self.world.bodies[self.body];
        let q_earth_body = rot_from_rapier(rb.rotation());
        let q_body_earth = q_earth_body.inverse();
        State {
            position_earth_m: vec_from_rapier(rb.center_of_mass()),
            attitude: EulerZyx::from_q_earth_body(&q_earth_body),
            velocity_body_mps: q_body_earth * vec_from_rapier(rb.linvel()),
            rates_body_radps: q_body_earth * vec_from_rapier(rb.angvel()),
        }
    }

    /// Mass the rapier body ended up with, kg.
    pub fn body_mass_kg(&self) -> f64 {
        self.world.bodies[self.body].mass()
    }

    /// Inertia tensor of the rapier body about its centre of mass, in body axes, kg·m².
    pub fn body_inertia_kgm2(&self) -> nalgebra::Matrix3<f64> {
        let rb = &self.world.bodies[self.body];
        let mp = rb.mass_properties().local_mprops;
        let frame = rot_from_rapier(&mp.principal_inertia_local_frame);
        let d = vec_from_rapier(mp.principal_inertia());
        let r = *frame.to_rotation_matrix().matrix();
        r * nalgebra::Matrix3::from_diagonal(&d) * r.transpose()
    }

    /// Centre of mass of the rapier body in the base-link frame, m.
    pub fn body_local_com_m(&self) -> Vector3<f64> {
        vec_from_rapier(self.world.bodies[self.body].local_center_of_mass())
    }

    /// The rapier world, for inspection.
    pub fn world(&self) -> &PhysicsWorld {
        &self.world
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
        let lowest = self.geometry.lowest_point_m(state).unwrap_or(f64::INFINITY);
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
        self.reported
    }

    fn step(&mut self, throttles: &Throttles, dt_s: f64) {
        let s = self.reported;
        let rb = &mut self.world.bodies[self.body];
        rb.reset_forces(false);
        rb.reset_torques(false);
        if self.options.rotor_forces {
            let q_earth_body = rot_from_rapier(rb.rotation());
            let com_earth = s.position_earth_m;
            let loads = rotor_loads(
                &self.airframe,
                throttles,
                &s.velocity_body_mps,
                &s.rates_body_radps,
            );
            let z_earth = q_earth_body * Vector3::z();
            let mut yaw_total = 0.0;
            let ground_effect = self.options.ground.is_some_and(|g| g.ground_effect);
            for (rotor, load) in self.airframe.rotors.iter().zip(loads) {
                let hub_earth = com_earth + q_earth_body * rotor.position_body_m;
                let factor = match rotor.radius_m {
                    Some(radius) if ground_effect => ground_effect_factor(radius, hub_earth.z),
                    _ => 1.0,
                };
                rb.add_force_at_point(
                    vec_to_rapier(&(z_earth * (load.thrust_n * factor))),
                    vec_to_rapier(&hub_earth),
                    false,
                );
                yaw_total += load.yaw_torque_nm;
            }
            rb.add_torque(vec_to_rapier(&(z_earth * yaw_total)), false);
        }
        self.world.integration_parameters.dt = dt_s;
        self.world.step();
        let mut next = self.read_state();
        next.attitude.yaw_rad = self.yaw.unwrap(next.attitude.yaw_rad);
        self.reported = next;
        self.contact = self.read_contact(&next, dt_s);
    }

    fn contact(&self) -> Option<Contact> {
        self.contact
    }
}
