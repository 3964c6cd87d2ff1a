//! Collision shapes: each link's `<collision>` primitives (box, cylinder, sphere) in the base
//! link's frame; meshes are skipped with a warning.

use super::super::{AirframeError, CollisionShape, Shape};
use super::tree::{pose_of, Ctx};
use nalgebra::{Isometry3, Vector3};
use std::collections::HashMap;

impl Ctx<'_> {
    pub(super) fn collision(
        &self,
        robot: &urdf_rs::Robot,
        poses: &HashMap<String, Isometry3<f64>>,
        warnings: &mut Vec<String>,
    ) -> Result<Vec<CollisionShape>, AirframeError> {
        let mut out = Vec::new();
        for link in &robot.links {
            for (k, c) in link.collision.iter().enumerate() {
                let name = c
                    .name
                    .clone()
                    .unwrap_or_else(|| format!("{}[{k}]", link.name));
                let field = format!("link '{}' <collision> '{name}'", link.name);
                self.check_pose(&field, &c.origin)?;
                let positive = |what: &str, v: f64| {
                    if v.is_finite() && v > 0.0 {
                        Ok(v)
                    } else {
                        Err(self.err(
                            format!("{field} {what}"),
                            format!("must be finite and > 0 m, got {v}"),
                        ))
                    }
                };
                let shape = match &c.geometry {
                    urdf_rs::Geometry::Box { size } => Shape::Box {
                        size_m: Vector3::new(
                            positive("<box size>", size[0])?,
                            positive("<box size>", size[1])?,
                            positive("<box size>", size[2])?,
                        ),
                    },
                    urdf_rs::Geometry::Cylinder { radius, length } => Shape::Cylinder {
                        radius_m: positive("<cylinder radius>", *radius)?,
                        length_m: positive("<cylinder length>", *length)?,
                    },
                    urdf_rs::Geometry::Capsule { radius, length } => Shape::Capsule {
                        radius_m: positive("<capsule radius>", *radius)?,
                        length_m: positive("<capsule length>", *length)?,
                    },
                    urdf_rs::Geometry::Sphere { radius } => Shape::Sphere {
                        radius_m: positive("<sphere radius>", *radius)?,
                    },
                    urdf_rs::Geometry::Mesh { filename, .. } => {
                        warnings.push(format!(
                            "{field}: mesh '{filename}' is not used for collision"
                        ));
                        continue;
                    }
                };
                out.push(CollisionShape {
                    name,
                    shape,
                    pose_base: poses[&link.name] * pose_of(&c.origin),
                });
            }
        }
        Ok(out)
    }
}
