//! The link tree: every link's pose in the root link's frame through fixed joints, and the
//! links' `<inertial>`s merged into one body.

use super::super::{check_inertia, AirframeError};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use std::collections::{HashMap, HashSet};
use std::path::Path;

/// The file being read, for errors.
pub(super) struct Ctx<'a> {
    pub(super) path: &'a Path,
}

pub(super) fn finite3(v: &[f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

pub(super) fn pose_of(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
        UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]),
    )
}

impl Ctx<'_> {
    pub(super) fn err(
        &self,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> AirframeError {
        AirframeError::field(self.path, field, problem)
    }

    pub(super) fn check_pose(&self, field: &str, p: &urdf_rs::Pose) -> Result<(), AirframeError> {
        if !finite3(&p.xyz) {
            return Err(self.err(
                format!("{field} <origin xyz>"),
                format!("must be finite, got {:?}", p.xyz.0),
            ));
        }
        if !finite3(&p.rpy) {
            return Err(self.err(
                format!("{field} <origin rpy>"),
                format!("must be finite, got {:?}", p.rpy.0),
            ));
        }
        Ok(())
    }

    /// Pose of every link in the root link's frame, following fixed joints.
    pub(super) fn link_poses(
        &self,
        robot: &urdf_rs::Robot,
    ) -> Result<HashMap<String, Isometry3<f64>>, AirframeError> {
        if robot.links.is_empty() {
            return Err(self.err("<robot>", "has no <link>"));
        }
        let names: HashSet<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
        let mut children: HashMap<&str, Vec<&urdf_rs::Joint>> = HashMap::new();
        let mut is_child = HashSet::new();
        for j in &robot.joints {
            let field = format!("joint '{}'", j.name);
            if j.joint_type != urdf_rs::JointType::Fixed {
                return Err(self.err(
                    format!("{field} type"),
                    format!(
                        "is {:?}; quadsim merges all links into one rigid body and accepts only fixed joints",
                        j.joint_type
                    ),
                ));
            }
            for end in [&j.parent.link, &j.child.link] {
                if !names.contains(end.as_str()) {
                    return Err(self.err(
                        field.clone(),
                        format!("names link '{end}', which does not exist"),
                    ));
                }
            }
            self.check_pose(&field, &j.origin)?;
            if !is_child.insert(j.child.link.as_str()) {
                return Err(self.err(
                    field,
                    format!("link '{}' has two parent joints", j.child.link),
                ));
            }
            children.entry(j.parent.link.as_str()).or_default().push(j);
        }
        let roots: Vec<&str> = robot
            .links
            .iter()
            .map(|l| l.name.as_str())
            .filter(|n| !is_child.contains(n))
            .collect();
        if roots.len() != 1 {
            return Err(self.err(
                "<joint> tree",
                format!("links must form one tree with one root; roots found: {roots:?}"),
            ));
        }
        let mut poses = HashMap::new();
        let mut stack = vec![(roots[0], Isometry3::identity())];
        while let Some((link, pose)) = stack.pop() {
            poses.insert(link.to_string(), pose);
            for j in children.get(link).into_iter().flatten() {
                stack.push((j.child.link.as_str(), pose * pose_of(&j.origin)));
            }
        }
        if poses.len() != robot.links.len() {
            return Err(self.err("<joint> tree", "the joints form a cycle"));
        }
        Ok(poses)
    }

    /// Merges every link's `<inertial>` into one body (parallel-axis theorem).
    pub(super) fn merge_inertia(
        &self,
        robot: &urdf_rs::Robot,
        poses: &HashMap<String, Isometry3<f64>>,
        has_inertial: &HashSet<String>,
    ) -> Result<(f64, Vector3<f64>, Matrix3<f64>), AirframeError> {
        let mut parts = Vec::new();
        for link in robot
            .links
            .iter()
            .filter(|l| has_inertial.contains(&l.name))
        {
            let field = format!("link '{}' <inertial>", link.name);
            let inertial = &link.inertial;
            self.check_pose(&field, &inertial.origin)?;
            let m = inertial.mass.value;
            if !m.is_finite() {
                return Err(self.err(
                    format!("{field} <mass value>"),
                    format!("must be finite, got {m}"),
                ));
            }
            if m < 0.0 {
                return Err(self.err(
                    format!("{field} <mass value>"),
                    format!("must be >= 0 kg, got {m}"),
                ));
            }
            let i = &inertial.inertia;
            let tensor = Matrix3::new(
                i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz,
            );
            if tensor.iter().any(|v| !v.is_finite()) {
                return Err(self.err(
                    format!("{field} <inertia>"),
                    format!(
                        "must be finite, got ixx={} ixy={} ixz={} iyy={} iyz={} izz={}",
                        i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz
                    ),
                ));
            }
            if m == 0.0 {
                if tensor.abs().max() != 0.0 {
                    return Err(self.err(
                        format!("{field} <inertia>"),
                        "is non-zero for a link of mass 0",
                    ));
                }
                continue;
            }
            check_inertia(&tensor).map_err(|why| self.err(format!("{field} <inertia>"), why))?;
            let frame = poses[&link.name] * pose_of(&inertial.origin);
            let rot = *frame.rotation.to_rotation_matrix().matrix();
            parts.push((m, frame.translation.vector, rot * tensor * rot.transpose()));
        }
        if has_inertial.is_empty() {
            return Err(AirframeError::NoInertial {
                path: self.path.to_path_buf(),
            });
        }
        let mass: f64 = parts.iter().map(|p| p.0).sum();
        if mass <= 0.0 {
            return Err(self.err(
                "<inertial> <mass value>",
                format!("total mass must be > 0 kg, got {mass}"),
            ));
        }
        let com = parts.iter().map(|p| p.1 * p.0).sum::<Vector3<f64>>() / mass;
        let inertia = parts
            .iter()
            .map(|(m, p, i)| {
                let d = p - com;
                i + (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * *m
            })
            .sum::<Matrix3<f64>>();
        Ok((mass, com, inertia))
    }
}
