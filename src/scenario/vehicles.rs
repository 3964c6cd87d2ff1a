//! The tables of a world of vehicles: `[[vehicle]]` (each one's name, airframe, start,
//! controller and pulses), `[[obstacle]]` (static shapes) and `[downwash]`, turned into the
//! world's runtime types and checked by name.
//!
//! ```toml
//! [[vehicle]]
//! name = "cf1"
//! airframe = "cf2x"                              # default: the file's `airframe`
//! initial_position_m = [0.0, 0.0, 1.0]
//! initial_velocity_earth_mps = [0.0, 0.0, 0.0]   # optional
//! [vehicle.controller]                           # optional; default: the file's [controller]
//! kind = "cascaded_pid"
//! [vehicle.trajectory]                           # optional: its own minimum-snap course
//! waypoints_m = [[0.0, 0.0, 1.0], [2.0, 0.0, 1.0]]
//! speed_mps = 1.0
//!
//! [[obstacle]]
//! name = "wall"
//! shape = "box"                                  # box: size_m (full extents); sphere: radius_m;
//! size_m = [0.01, 4.0, 4.0]                      # cylinder, capsule: radius_m, height_m (along z)
//! position_m = [1.0, 0.0, 1.0]
//!
//! [downwash]
//! model = "gym-pybullet-drones"
//! ```

use super::controller::ControllerSpec;
use super::de::{exactly, exactly_opt, AttitudeDeg};
use super::error::ScenarioError;
use super::pulses::PulseSpec;
use super::trajectory::TrajectorySpec;
use crate::airframe::Shape;
use crate::world::{Obstacle, MAX_VEHICLES};
use nalgebra::Vector3;
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A `[[vehicle]]` table.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct VehicleTable {
    /// Its name: unique among the vehicles and obstacles, not `ground`; the CSV's `vehicle`.
    pub name: String,
    /// Its airframe: a built-in name or a URDF path relative to the file (default: the
    /// file's `airframe`, or the reference airframe).
    pub airframe: Option<PathBuf>,
    /// Initial centre-of-mass position, earth frame, m (required).
    #[serde(deserialize_with = "exactly")]
    pub initial_position_m: [f64; 3],
    /// Initial attitude, deg (default level, yaw 0).
    #[serde(default)]
    pub initial_attitude_deg: AttitudeDeg,
    /// Initial velocity, earth frame, m/s (default 0).
    #[serde(default, deserialize_with = "exactly")]
    pub initial_velocity_earth_mps: [f64; 3],
    /// Its controller (default: the file's `[controller]`, its reference from this vehicle's
    /// start; none: open loop).
    pub controller: Option<ControllerSpec>,
    /// Its minimum-snap trajectory, `[vehicle.trajectory]`, as the file's `[trajectory]` (a
    /// world's file has none: each vehicle flies its own).
    pub trajectory: Option<TrajectorySpec>,
    /// Its pulses, as the file's `[[pulse]]`.
    #[serde(default, rename = "pulse")]
    pub pulses: Vec<PulseSpec>,
    /// Throttles held instead of hover trim (open loop; default trim).
    #[serde(default, deserialize_with = "exactly_opt")]
    pub base_throttles: Option<[f64; 4]>,
}

/// An obstacle's `shape`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum ShapeKind {
    /// `size_m`: full side lengths.
    Box,
    /// `radius_m`.
    Sphere,
    /// `radius_m`, `height_m` along its z.
    Cylinder,
    /// `radius_m`, `height_m` (its cylindrical part) along its z.
    Capsule,
}

impl ShapeKind {
    /// Its name in the file.
    fn name(self) -> &'static str {
        match self {
            ShapeKind::Box => "box",
            ShapeKind::Sphere => "sphere",
            ShapeKind::Cylinder => "cylinder",
            ShapeKind::Capsule => "capsule",
        }
    }
}

/// An `[[obstacle]]` table.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObstacleTable {
    /// Its name: unique among the vehicles and obstacles, not `ground`.
    pub name: String,
    /// `box`, `sphere`, `cylinder` or `capsule`.
    pub shape: ShapeKind,
    /// A box's full side lengths, m.
    #[serde(default, deserialize_with = "exactly_opt")]
    pub size_m: Option<[f64; 3]>,
    /// A sphere's, cylinder's or capsule's radius, m.
    pub radius_m: Option<f64>,
    /// A cylinder's or capsule's height along its z (a capsule's cylindrical part), m.
    pub height_m: Option<f64>,
    /// Its centre, earth frame, m.
    #[serde(deserialize_with = "exactly")]
    pub position_m: [f64; 3],
    /// Its rotation, Z-Y-X roll, pitch, yaw, rad (default none).
    #[serde(default, deserialize_with = "exactly")]
    pub rotation_rpy_rad: [f64; 3],
}

/// The `[downwash]` table.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
#[serde(deny_unknown_fields)]
pub struct DownwashSpec {
    /// The model: `gym-pybullet-drones` (`BaseAviary._downwash`).
    pub model: DownwashModel,
}

/// The downwash models there are.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq)]
pub enum DownwashModel {
    /// gym-pybullet-drones' `BaseAviary._downwash`.
    #[serde(rename = "gym-pybullet-drones")]
    GymPybulletDrones,
}

/// The keys of a single-vehicle file that belong to a vehicle once there are `[[vehicle]]`
/// tables; `airframe` and `[controller]` stay, as the vehicles' defaults.
pub(crate) const VEHICLE_KEYS: [&str; 7] = [
    "initial_position_m",
    "initial_attitude_deg",
    "initial_velocity_body_mps",
    "initial_rates_body_radps",
    "pulse",
    "base_throttles",
    "trajectory",
];

/// Checks the vehicles' names (present, unique with the obstacles', not `ground`) and count.
pub(crate) fn check_names(
    path: &Path,
    vehicles: &[VehicleTable],
    obstacles: &[ObstacleTable],
) -> Result<(), ScenarioError> {
    if vehicles.len() > MAX_VEHICLES {
        return Err(ScenarioError::invalid(
            path,
            "vehicle",
            format!(
                "{} vehicles: a world holds at most {MAX_VEHICLES}",
                vehicles.len()
            ),
        ));
    }
    if obstacles.len() > MAX_VEHICLES {
        return Err(ScenarioError::invalid(
            path,
            "obstacle",
            format!(
                "{} obstacles: a world holds at most {MAX_VEHICLES}",
                obstacles.len()
            ),
        ));
    }
    let mut seen: Vec<(&str, String)> = Vec::new();
    let named = vehicles
        .iter()
        .enumerate()
        .map(|(i, v)| (v.name.as_str(), format!("vehicle[{}].name", i + 1)))
        .chain(
            obstacles
                .iter()
                .enumerate()
                .map(|(i, o)| (o.name.as_str(), format!("obstacle[{}].name", i + 1))),
        );
    for (name, key) in named {
        let ok = !name.is_empty()
            && name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !ok {
            return Err(ScenarioError::invalid(
                path,
                key,
                format!("'{name}' must be a non-empty word of letters, digits, '_' and '-'"),
            ));
        }
        if name == "ground" {
            return Err(ScenarioError::invalid(
                path,
                key,
                "'ground' is the ground's name; choose another",
            ));
        }
        seen.push((name, key));
    }
    seen.sort();
    if let Some(w) = seen.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(ScenarioError::invalid(
            path,
            &w[1].1,
            format!("'{}' is also the name of {}", w[0].0, w[0].1),
        ));
    }
    Ok(())
}

impl ObstacleTable {
    /// The obstacle, or the key at fault (`obstacle 'wall' radius_m`) and why.
    pub(crate) fn obstacle(&self, path: &Path) -> Result<Obstacle, ScenarioError> {
        let key = |k: &str| format!("obstacle '{}' {k}", self.name);
        let invalid = |k: &str, problem: String| ScenarioError::invalid(path, key(k), problem);
        let need = |k: &str, v: Option<f64>| {
            v.ok_or_else(|| invalid(k, format!("is needed by shape = \"{}\"", self.shape.name())))
        };
        let unused = |k: &str, given: bool| {
            if given {
                Err(invalid(
                    k,
                    format!(
                        "does not belong to shape = \"{}\" (box: size_m; sphere: radius_m; cylinder, capsule: radius_m, height_m)",
                        self.shape.name()
                    ),
                ))
            } else {
                Ok(())
            }
        };
        let shape =
            match self.shape {
                ShapeKind::Box => {
                    unused("radius_m", self.radius_m.is_some())?;
                    unused("height_m", self.height_m.is_some())?;
                    Shape::Box {
                        size_m: Vector3::from(self.size_m.ok_or_else(|| {
                            invalid("size_m", "is needed by shape = \"box\"".into())
                        })?),
                    }
                }
                ShapeKind::Sphere => {
                    unused("size_m", self.size_m.is_some())?;
                    unused("height_m", self.height_m.is_some())?;
                    Shape::Sphere {
                        radius_m: need("radius_m", self.radius_m)?,
                    }
                }
                ShapeKind::Cylinder | ShapeKind::Capsule => {
                    unused("size_m", self.size_m.is_some())?;
                    let radius_m = need("radius_m", self.radius_m)?;
                    let length_m = need("height_m", self.height_m)?;
                    if self.shape == ShapeKind::Cylinder {
                        Shape::Cylinder { radius_m, length_m }
                    } else {
                        Shape::Capsule { radius_m, length_m }
                    }
                }
            };
        let obstacle = Obstacle {
            name: self.name.clone(),
            shape,
            position_m: Vector3::from(self.position_m),
            rotation_rpy_rad: self.rotation_rpy_rad,
        };
        if let Some(why) = obstacle.problem() {
            return Err(ScenarioError::invalid(
                path,
                format!("obstacle '{}'", self.name),
                why,
            ));
        }
        Ok(obstacle)
    }
}

/// `e`, raised by vehicle `name`'s part of the file, named by the vehicle.
pub(crate) fn in_vehicle(name: &str, e: ScenarioError) -> ScenarioError {
    match e {
        ScenarioError::Invalid { path, key, problem } => ScenarioError::Invalid {
            path,
            key: format!("vehicle '{name}' {key}"),
            problem,
        },
        ScenarioError::Run { path, error } => ScenarioError::Invalid {
            path,
            key: format!("vehicle '{name}'"),
            problem: error.to_string(),
        },
        other => ScenarioError::Vehicle {
            name: name.to_string(),
            error: Box::new(other),
        },
    }
}
