//! The airframe's collision primitives as parry shapes, built once: the rapier model's
//! compound collider, and the lowest point of the geometry, which tells where a model
//! without a ground would have reached it.

use super::glam::{pose_to_rapier, vec_from_rapier};
use crate::airframe::{Airframe, CollisionShape, Shape};
use crate::frames::State;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use rapier3d::prelude::SharedShape;

/// A collision primitive as a parry shape, with its pose in the base-link frame (URDF
/// cylinders run along z, parry's along y: the pose turns y onto z).
pub(crate) fn collision_shape(c: &CollisionShape) -> (SharedShape, Isometry3<f64>) {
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
    /// No point of the geometry is farther than this from the centre of mass, m: the farthest
    /// corner of the parts' bounding boxes in the base-link frame.
    reach_m: f64,
}

impl CollisionGeometry {
    /// The shapes of `airframe`'s `<collision>` elements.
    pub fn new(airframe: &Airframe) -> Self {
        let parts: Vec<_> = airframe.collision.iter().map(collision_shape).collect();
        let reach_m = parts
            .iter()
            .map(|(shape, pose)| {
                let b = shape.compute_aabb(&pose_to_rapier(pose));
                let (lo, hi) = (vec_from_rapier(b.mins), vec_from_rapier(b.maxs));
                let far = (lo - airframe.com_base_m)
                    .abs()
                    .sup(&(hi - airframe.com_base_m).abs());
                far.norm()
            })
            .fold(0.0, f64::max);
        Self {
            com_base_m: airframe.com_base_m,
            parts,
            reach_m,
        }
    }

    /// No point of the geometry is farther than this from the centre of mass, m.
    pub fn reach_m(&self) -> f64 {
        self.reach_m
    }

    /// Whether the geometry reaches z = 0 or below in `state` (false without collision
    /// geometry): [`CollisionGeometry::lowest_point_m`] `<= 0`, without computing it while the
    /// centre of mass is higher than the geometry's reach.
    pub fn reaches_ground(&self, state: &State) -> bool {
        self.lowest_point_near_ground_m(state)
            .is_some_and(|z| z <= 0.0)
    }

    /// [`CollisionGeometry::lowest_point_m`] when it can be 1 µm or lower, `None` when the
    /// centre of mass is higher than the geometry's reach plus 1 µm (the lowest point is then
    /// surely above 1 µm) or there is no geometry.
    pub fn lowest_point_near_ground_m(&self, state: &State) -> Option<f64> {
        if state.position_earth_m.z > self.reach_m + 1e-6 {
            return None;
        }
        self.lowest_point_m(state)
    }

    /// The primitives, each with its pose in the base-link frame.
    pub(crate) fn parts(&self) -> &[(SharedShape, Isometry3<f64>)] {
        &self.parts
    }

    /// All primitives as one compound shape in the base-link frame (`None` without any).
    pub(crate) fn compound(&self) -> Option<SharedShape> {
        (!self.parts.is_empty()).then(|| {
            SharedShape::compound(
                self.parts
                    .iter()
                    .map(|(shape, pose)| (pose_to_rapier(pose), shape.clone()))
                    .collect(),
            )
        })
    }

    /// The base link's pose, earth frame, with the centre of mass as `state` says.
    fn base_pose(&self, state: &State) -> Isometry3<f64> {
        let q = state.attitude.q_earth_body();
        Isometry3::from_parts(
            Translation3::from(state.position_earth_m - q * self.com_base_m),
            q,
        )
    }

    /// Whether some primitive of the geometry in `state` overlaps `shape` placed at
    /// `pose_earth` (false without collision geometry).
    pub(crate) fn overlaps_shape(
        &self,
        state: &State,
        shape: &SharedShape,
        pose_earth: &Isometry3<f64>,
    ) -> bool {
        let base = self.base_pose(state);
        let other = pose_to_rapier(pose_earth);
        self.parts.iter().any(|(part, pose)| {
            rapier3d::parry::query::intersection_test(
                &pose_to_rapier(&(base * pose)),
                part.as_ref(),
                &other,
                shape.as_ref(),
            )
            .is_ok_and(|i| i.intersecting)
        })
    }

    /// Whether the geometry in `state` overlaps `other`'s in `other_state`.
    pub(crate) fn overlaps(
        &self,
        state: &State,
        other: &CollisionGeometry,
        other_state: &State,
    ) -> bool {
        let base = other.base_pose(other_state);
        other
            .parts
            .iter()
            .any(|(part, pose)| self.overlaps_shape(state, part, &(base * pose)))
    }

    /// Elevation of the lowest point of the geometry in `state`, m (`None` without collision
    /// geometry). Taken per primitive: a compound's own bounding box is loose once tilted. A
    /// model without a ground is valid while this is > 0.
    pub fn lowest_point_m(&self, state: &State) -> Option<f64> {
        let base = self.base_pose(state);
        self.parts
            .iter()
            .map(|(shape, pose)| shape.compute_aabb(&pose_to_rapier(&(base * pose))).mins.z)
            .reduce(f64::min)
    }
}

impl std::fmt::Debug for CollisionGeometry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "CollisionGeometry({} primitives)", self.parts.len())
    }
}
