//! URDF reading: the one place that sees XML. Everything else gets an [`Airframe`].
//!
//! Two passes over the same text: `urdf-rs` for the standard elements (links, fixed joints,
//! `<inertial>`, `<collision>`), then `roxmltree` for what `urdf-rs` drops: which links really
//! have an `<inertial>` element, quadsim's `<quadsim_rotor>` elements, and the
//! gym-pybullet-drones `<properties>` element. Two dialects are understood:
//!
//! - **quadsim**: one `<quadsim_rotor link=".." number="1..4" spin="cw|ccw"
//!   thrust_per_throttle_n=".." yaw_torque_per_throttle_nm=".." inflow_coeff_n_per_mps=".."
//!   [inflow_yaw_torque_coeff_nm_per_mps=".."] [radius_m=".."]/>` per rotor, as a child of `<robot>`; the rotor sits at the origin of its link's frame,
//!   placed by fixed joints.
//! - **gym-pybullet-drones**: `<properties kf km thrust2weight drag_coeff_z ..>` and massless
//!   links `prop0_link` .. `prop3_link` whose `<inertial><origin>` is the rotor position.
//!
//! One file per job: `guards` (depth and numbers, before any tree is built), `extras` (the
//! second pass), `tree` (link poses and the merged inertia), `quadsim` and `gym` (the two
//! rotor dialects), `collision` (the collision primitives), `write` (an airframe written back
//! in quadsim's dialect).

mod collision;
mod extras;
mod guards;
mod gym;
mod quadsim;
mod tree;
mod write;

pub(super) use write::write;

use super::{Airframe, AirframeError, STANDARD_GRAVITY_MPS2};
use extras::Extras;
use std::path::Path;
use tree::Ctx;

/// Reads and checks an airframe file.
pub(super) fn load(path: &Path) -> Result<Airframe, AirframeError> {
    let text = crate::text::read_text_file(path).map_err(|error| AirframeError::Io {
        path: path.to_path_buf(),
        error,
    })?;
    let mut airframe = parse(&text, path)?;
    airframe.source = Some(path.to_path_buf());
    Ok(airframe)
}

/// Parses URDF text; `path` is only used to name the file in errors.
pub(super) fn parse(text: &str, path: &Path) -> Result<Airframe, AirframeError> {
    let extras = Extras::read(text, path)?;
    let robot = urdf_rs::read_from_string(text).map_err(|e| AirframeError::Urdf {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let ctx = Ctx { path };
    let poses = ctx.link_poses(&robot)?;
    let (mass_kg, com_base_m, inertia) = ctx.merge_inertia(&robot, &poses, &extras.has_inertial)?;
    let mut gym = None;
    let rotors = if !extras.quadsim_rotors.is_empty() {
        ctx.quadsim_rotors(&extras.quadsim_rotors, &poses, &com_base_m)?
    } else if let Some((line, props)) = &extras.gym_properties {
        let (rotors, properties) =
            ctx.gym_rotors(&robot, *line, props, &poses, &com_base_m, mass_kg)?;
        gym = Some(properties);
        rotors
    } else {
        return Err(AirframeError::NoRotors {
            path: path.to_path_buf(),
        });
    };
    let mut warnings = Vec::new();
    let collision = ctx.collision(&robot, &poses, &mut warnings)?;
    let airframe = Airframe {
        name: robot.name.clone(),
        source: Some(path.to_path_buf()),
        mass_kg,
        com_base_m,
        inertia_body_kgm2: inertia,
        rotors,
        collision,
        gravity_mps2: STANDARD_GRAVITY_MPS2,
        body_drag_coeff_n_per_mps2: extras.body_drag,
        gym,
        warnings,
    };
    airframe.validate()?;
    Ok(airframe)
}
