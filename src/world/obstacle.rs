//! Static obstacles: boxes, spheres, cylinders and capsules placed in a world.

use crate::airframe::{CollisionShape, Shape};
use crate::frames::EulerZyx;
use nalgebra::{Isometry3, Translation3, Vector3};

/// A fixed obstacle.
#[derive(Debug, Clone, PartialEq)]
pub struct Obstacle {
    /// Its name (unique among the world's vehicles and obstacles; not `ground`).
    pub name: String,
    /// Its shape: a box of full side lengths, a sphere, or a cylinder or capsule along its
    /// local z (a capsule's `length_m` is its cylindrical part), m.
    pub shape: Shape,
    /// Its centre, earth frame, m.
    pub position_m: Vector3<f64>,
    /// Its rotation, Z-Y-X roll, pitch, yaw, rad.
    pub rotation_rpy_rad: [f64; 3],
}

impl Obstacle {
    /// The obstacle as a collision primitive placed in the earth frame.
    pub(crate) fn primitive(&self) -> CollisionShape {
        let [roll_rad, pitch_rad, yaw_rad] = self.rotation_rpy_rad;
        let q = EulerZyx {
            roll_rad,
            pitch_rad,
            yaw_rad,
        }
        .q_earth_body();
        CollisionShape {
            name: self.name.clone(),
            shape: self.shape.clone(),
            pose_base: Isometry3::from_parts(Translation3::from(self.position_m), q),
        }
    }

    /// Why the obstacle cannot be: a dimension or a coordinate that is not a finite positive
    /// (or finite) number.
    pub(crate) fn problem(&self) -> Option<String> {
        let positive = |what: &str, v: f64| {
            (!(v.is_finite() && v > 0.0))
                .then(|| format!("{what} must be a positive number, not {v}"))
        };
        let shape = match &self.shape {
            Shape::Box { size_m } => {
                (0..3).find_map(|i| positive(&format!("size_m[{i}]"), size_m[i]))
            }
            Shape::Sphere { radius_m } => positive("radius_m", *radius_m),
            Shape::Cylinder { radius_m, length_m } | Shape::Capsule { radius_m, length_m } => {
                positive("radius_m", *radius_m).or_else(|| positive("height_m", *length_m))
            }
        };
        shape
            .or_else(|| {
                (!self.position_m.iter().all(|v| v.is_finite())).then(|| {
                    format!(
                        "position_m must be finite, not {:?}",
                        self.position_m.as_slice()
                    )
                })
            })
            .or_else(|| {
                (!self.rotation_rpy_rad.iter().all(|v| v.is_finite())).then(|| {
                    format!(
                        "rotation_rpy_rad must be finite, not {:?}",
                        self.rotation_rpy_rad
                    )
                })
            })
    }
}
