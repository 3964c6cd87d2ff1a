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
use crate::airframe::{Airframe, Shape};
use crate::frames::{EulerZyx, State, YawUnwrap};
use crate::rotor::{rotor_loads, Throttles};
use nalgebra::{UnitQuaternion, Vector3};
use rapier3d::prelude::{
    ColliderBuilder, MassProperties, PhysicsWorld, RigidBodyBuilder, RigidBodyHandle,
};

/// The glam ↔ nalgebra boundary.
pub mod convert {
    use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
    use rapier3d::math::{Pose, Rotation, Vector};

    /// nalgebra vector → rapier vector.
    #[inline]
    pub fn vec_to_rapier(v: &Vector3<f64>) -> Vector {
        Vector::new(v.x, v.y, v.z)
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

    /// rapier pose → nalgebra isometry.
    #[inline]
    pub fn pose_from_rapier(p: &Pose) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::from(vec_from_rapier(p.translation)),
            rot_from_rapier(&p.rotation),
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
    /// Gyroscopic term `ω × Iω` (default on; off only for tests that show its effect).
    pub gyroscopic: bool,
    /// Apply the rotor forces (default on; off for the bare-body benchmark).
    pub rotor_forces: bool,
}

impl Default for RapierOptions {
    fn default() -> Self {
        Self {
            substeps: 4,
            gyroscopic: true,
            rotor_forces: true,
        }
    }
}

/// The rapier model.
pub struct RapierModel {
    airframe: Airframe,
    options: RapierOptions,
    world: PhysicsWorld,
    body: RigidBodyHandle,
    reported: State,
    yaw: YawUnwrap,
}

impl RapierModel {
    /// One dynamic body for `airframe`, centre of mass at `initial`'s position.
    pub fn new(airframe: &Airframe, initial: &State, options: RapierOptions) -> Self {
        let mut world = PhysicsWorld::new();
        world.gravity = vec_to_rapier(&Vector3::new(0.0, 0.0, -airframe.gravity_mps2));
        world.integration_parameters.num_solver_iterations = options.substeps.max(1);
        let q_earth_body = initial.attitude.q_earth_body();
        let com_earth = initial.position_earth_m;
        let origin_earth = com_earth - q_earth_body * airframe.com_base_m;
        let inertia = airframe.inertia_body_kgm2;
        let com = vec_to_rapier(&airframe.com_base_m);
        let mass_props = if (inertia - nalgebra::Matrix3::from_diagonal(&inertia.diagonal()))
            .abs()
            .max()
            == 0.0
        {
            MassProperties::new(com, airframe.mass_kg, vec_to_rapier(&inertia.diagonal()))
        } else {
            let m = rapier3d::math::Matrix::from_cols_array(&[
                inertia[(0, 0)],
                inertia[(1, 0)],
                inertia[(2, 0)],
                inertia[(0, 1)],
                inertia[(1, 1)],
                inertia[(2, 1)],
                inertia[(0, 2)],
                inertia[(1, 2)],
                inertia[(2, 2)],
            ]);
            MassProperties::with_inertia_matrix(com, airframe.mass_kg, m)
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
        for c in &airframe.collision {
            let (builder, align) = match c.shape {
                Shape::Box { size_m } => (
                    ColliderBuilder::cuboid(size_m.x / 2.0, size_m.y / 2.0, size_m.z / 2.0),
                    false,
                ),
                Shape::Sphere { radius_m } => (ColliderBuilder::ball(radius_m), false),
                // URDF cylinders run along z, parry's along y: turn y onto z.
                Shape::Cylinder { radius_m, length_m } => {
                    (ColliderBuilder::cylinder(length_m / 2.0, radius_m), true)
                }
                Shape::Capsule { radius_m, length_m } => {
                    (ColliderBuilder::capsule_z(length_m / 2.0, radius_m), false)
                }
            };
            let pose = if align {
                c.pose_base
                    * UnitQuaternion::from_axis_angle(
                        &Vector3::x_axis(),
                        std::f64::consts::FRAC_PI_2,
                    )
            } else {
                c.pose_base
            };
            let collider = builder.density(0.0).position(pose_to_rapier(&pose)).build();
            world.insert_collider(collider, Some(body));
        }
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
            reported: *initial,
            yaw: YawUnwrap::new(initial.attitude.yaw_rad),
        };
        model.reported = model.read_state();
        model.reported.attitude.yaw_rad = model.yaw.unwrap(model.reported.attitude.yaw_rad);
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

    /// Options the model was built with.
    pub fn options(&self) -> RapierOptions {
        self.options
    }

    /// The rapier world, for inspection.
    pub fn world(&self) -> &PhysicsWorld {
        &self.world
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
            for (rotor, load) in self.airframe.rotors.iter().zip(loads) {
                let hub_earth = com_earth + q_earth_body * rotor.position_body_m;
                rb.add_force_at_point(
                    vec_to_rapier(&(z_earth * load.thrust_n)),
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
    }
}
