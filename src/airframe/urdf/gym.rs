//! gym-pybullet-drones' dialect: `<properties kf km thrust2weight ..>` and the massless links
//! `prop0_link` .. `prop3_link` (model notes, "URDFs of gym-pybullet-drones").

use super::super::{AirframeError, GymProperties, Rotor, N_ROTORS, STANDARD_GRAVITY_MPS2};
use super::tree::{pose_of, Ctx};
use nalgebra::{Isometry3, Vector3};
use std::collections::HashMap;

impl Ctx<'_> {
    pub(super) fn gym_rotors(
        &self,
        robot: &urdf_rs::Robot,
        line: u32,
        props: &HashMap<String, String>,
        poses: &HashMap<String, Isometry3<f64>>,
        com: &Vector3<f64>,
        mass_kg: f64,
    ) -> Result<([Rotor; N_ROTORS], GymProperties), AirframeError> {
        let get = |k: &str| -> Result<f64, AirframeError> {
            let field = format!("<properties {k}> (line {line})");
            let s = props.get(k).ok_or_else(|| self.err(&field, "is missing"))?;
            let v: f64 = s
                .trim()
                .parse()
                .map_err(|_| self.err(&field, format!("is not a number: '{s}'")))?;
            if !(v.is_finite() && v >= 0.0) {
                return Err(self.err(&field, format!("must be finite and >= 0, got {s}")));
            }
            Ok(v)
        };
        let kf = get("kf")?;
        let km = get("km")?;
        let t2w = get("thrust2weight")?;
        let drag_z = get("drag_coeff_z")?;
        if kf <= 0.0 {
            return Err(self.err("<properties kf>", "must be > 0"));
        }
        let g = STANDARD_GRAVITY_MPS2;
        // Full throttle = max thrust per rotor: kf * max_rpm² with max_rpm² = t2w m g / (4 kf).
        let thrust_per_throttle_n = t2w * mass_kg * g / 4.0;
        let hover_rpm = (mass_kg * g / (4.0 * kf)).sqrt();
        // Axial drag -drag_coeff_z * Σ(2π rpm_i / 60) * w, shared out per rotor at hover RPM.
        let inflow_coeff_n_per_mps = -drag_z * 2.0 * std::f64::consts::PI * hover_rpm / 60.0;
        // drag_coeff_xy: gym-pybullet-drones applies -drag_coeff_xy Σω_i v at the centre of
        // mass (ω in rad/s); quadsim applies it per hub as the rotor drag k_d, with
        // ω_max = 2π max_rpm / 60, max_rpm² = thrust2weight m g / (4 kf).
        let drag_xy = match props.get("drag_coeff_xy") {
            Some(_) => get("drag_coeff_xy")?,
            None => 0.0,
        };
        let max_speed_radps = (drag_xy > 0.0).then(|| {
            let max_rpm = (t2w * mass_kg * g / (4.0 * kf)).sqrt();
            2.0 * std::f64::consts::PI * max_rpm / 60.0
        });
        let spin_flip = if robot.name == "racer" { -1.0 } else { 1.0 };
        let mut rotors: [Option<Rotor>; N_ROTORS] = Default::default();
        for (i, sign) in [-1.0, 1.0, -1.0, 1.0].into_iter().enumerate() {
            let link_name = format!("prop{i}_link");
            let link = robot
                .links
                .iter()
                .find(|l| l.name == link_name)
                .ok_or_else(|| {
                    self.err(
                        format!("link '{link_name}'"),
                        "is missing (gym-pybullet-drones dialect needs prop0_link..prop3_link)",
                    )
                })?;
            let field = format!("link '{link_name}' <inertial>");
            self.check_pose(&field, &link.inertial.origin)?;
            let at = poses[&link_name] * pose_of(&link.inertial.origin);
            rotors[i] = Some(Rotor {
                link: link_name,
                position_body_m: at.translation.vector - com,
                yaw_sign: sign * spin_flip,
                thrust_per_throttle_n,
                yaw_torque_per_throttle_nm: km / kf * thrust_per_throttle_n,
                inflow_coeff_n_per_mps,
                inflow_yaw_torque_coeff_nm_per_mps: 0.0,
                radius_m: props.get("prop_radius").and_then(|v| v.trim().parse().ok()),
                max_speed_radps,
                inflow_coeff_kg_per_rad: None,
                rotor_drag_coeff_kg_per_rad: drag_xy,
                flapping_coeff_kg_m_per_rad: 0.0,
                motor_time_constant_s: 0.0,
                command_map: None,
                motor_time_constant_down_s: 0.0,
            });
        }
        let optional = |k: &str| -> Result<f64, AirframeError> {
            match props.get(k) {
                Some(_) => get(k),
                None => Ok(0.0),
            }
        };
        // dw_coeff_3 is negative in cf2x (-0.11): read it as written, finite.
        let signed = |k: &str| -> Result<f64, AirframeError> {
            let Some(s) = props.get(k) else {
                return Ok(0.0);
            };
            let field = format!("<properties {k}> (line {line})");
            match s.trim().parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(self.err(&field, format!("is not a finite number: '{s}'"))),
            }
        };
        let properties = GymProperties {
            kf,
            km,
            thrust2weight: t2w,
            arm_m: optional("arm")?,
            gnd_eff_coeff: optional("gnd_eff_coeff")?,
            prop_radius_m: optional("prop_radius")?,
            drag_coeff_xy: drag_xy,
            drag_coeff_z: drag_z,
            dw_coeff: [
                signed("dw_coeff_1")?,
                signed("dw_coeff_2")?,
                signed("dw_coeff_3")?,
            ],
        };
        match rotors {
            [Some(a), Some(b), Some(c), Some(d)] => Ok(([a, b, c, d], properties)),
            _ => Err(self.err("<properties>", "prop0_link..prop3_link were not all read")),
        }
    }
}
