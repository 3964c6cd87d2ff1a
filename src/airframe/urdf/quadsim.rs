//! quadsim's dialect: one `<quadsim_rotor>` element per rotor, at the origin of its link.

use super::super::{AirframeError, Rotor, N_ROTORS};
use super::extras::RotorElement;
use super::tree::Ctx;
use nalgebra::{Isometry3, Vector3};
use std::collections::HashMap;

impl Ctx<'_> {
    pub(super) fn quadsim_rotors(
        &self,
        elements: &[RotorElement],
        poses: &HashMap<String, Isometry3<f64>>,
        com: &Vector3<f64>,
    ) -> Result<[Rotor; N_ROTORS], AirframeError> {
        let mut slots: [Option<Rotor>; N_ROTORS] = Default::default();
        for el in elements {
            let field = |a: &str| format!("<quadsim_rotor> (line {}) {a}", el.line);
            let get = |a: &str| {
                el.attrs
                    .get(a)
                    .ok_or_else(|| self.err(field(a), "is missing"))
            };
            let number = |a: &str| -> Result<f64, AirframeError> {
                let s = get(a)?;
                let v: f64 = s
                    .trim()
                    .parse()
                    .map_err(|_| self.err(field(a), format!("is not a number: '{s}'")))?;
                if !v.is_finite() {
                    return Err(self.err(field(a), format!("must be finite, got {s}")));
                }
                Ok(v)
            };
            for key in el.attrs.keys() {
                if !matches!(
                    key.as_str(),
                    "link"
                        | "number"
                        | "spin"
                        | "thrust_per_throttle_n"
                        | "yaw_torque_per_throttle_nm"
                        | "inflow_yaw_torque_coeff_nm_per_mps"
                        | "radius_m"
                        | "inflow_coeff_n_per_mps"
                        | "max_speed_radps"
                        | "inflow_coeff_kg_per_rad"
                        | "rotor_drag_coeff_kg_per_rad"
                        | "flapping_coeff_kg_m_per_rad"
                        | "motor_time_constant_s"
                        | "motor_time_constant_down_s"
                        | "pwm_thrust_coeffs_n"
                        | "pwm_full_scale"
                ) {
                    return Err(self.err(field(key), "is not a known attribute"));
                }
            }
            let link = get("link")?.clone();
            let pose = poses.get(&link).ok_or_else(|| {
                self.err(
                    field("link"),
                    format!("names link '{link}', which does not exist"),
                )
            })?;
            let n = get("number")?;
            let slot = match n.trim() {
                "1" => 0,
                "2" => 1,
                "3" => 2,
                "4" => 3,
                _ => {
                    return Err(
                        self.err(field("number"), format!("must be 1, 2, 3 or 4, got '{n}'"))
                    )
                }
            };
            if slots[slot].is_some() {
                return Err(self.err(field("number"), format!("rotor {n} is described twice")));
            }
            let yaw_sign = match get("spin")?.trim() {
                "cw" => 1.0,
                "ccw" => -1.0,
                s => {
                    return Err(self.err(
                        field("spin"),
                        format!("must be 'cw' or 'ccw' (seen from above), got '{s}'"),
                    ))
                }
            };
            let axis = pose.rotation * Vector3::z();
            if (axis - Vector3::z()).norm() > 1e-9 {
                return Err(self.err(
                    field("link"),
                    format!(
                        "the frame of '{link}' is tilted; quadsim's rotors thrust along body +z"
                    ),
                ));
            }
            let optional = |a: &str| -> Result<Option<f64>, AirframeError> {
                if el.attrs.contains_key(a) {
                    number(a).map(Some)
                } else {
                    Ok(None)
                }
            };
            let k_z = optional("inflow_coeff_kg_per_rad")?;
            let f_w = optional("inflow_coeff_n_per_mps")?;
            let inflow_coeff_n_per_mps = match (f_w, k_z) {
                (Some(_), Some(_)) => {
                    return Err(self.err(
                        field("inflow_coeff_kg_per_rad"),
                        "and inflow_coeff_n_per_mps are two forms of one term: give one",
                    ))
                }
                (Some(v), None) => v,
                (None, Some(_)) => 0.0,
                (None, None) => return Err(self.err(field("inflow_coeff_n_per_mps"), "is missing")),
            };
            let tau_up = optional("motor_time_constant_s")?;
            let tau_down = optional("motor_time_constant_down_s")?;
            if tau_down.is_some() && tau_up.is_none() {
                return Err(self.err(
                    field("motor_time_constant_down_s"),
                    "needs motor_time_constant_s (the spin-up time constant)",
                ));
            }
            let motor_time_constant_s = tau_up.unwrap_or(0.0);
            let full_scale = optional("pwm_full_scale")?;
            let command_map = match el.attrs.get("pwm_thrust_coeffs_n") {
                None if full_scale.is_some() => {
                    return Err(self.err(
                        field("pwm_full_scale"),
                        "needs pwm_thrust_coeffs_n (the command map's thrust cubic)",
                    ))
                }
                None => None,
                Some(text) => {
                    let c: Vec<f64> = text
                        .split_whitespace()
                        .map(str::parse)
                        .collect::<Result<_, _>>()
                        .map_err(|_| {
                            self.err(
                                field("pwm_thrust_coeffs_n"),
                                format!("must be four numbers c0 c1 c2 c3 (N, N/V, N/V², N/V³), got '{text}'"),
                            )
                        })?;
                    let [c0, c1, c2, c3] = c[..] else {
                        return Err(self.err(
                            field("pwm_thrust_coeffs_n"),
                            format!("must be four numbers c0 c1 c2 c3, got {}", c.len()),
                        ));
                    };
                    Some(crate::airframe::CommandMap {
                        thrust_coeffs_n: [c0, c1, c2, c3],
                        full_scale: full_scale.unwrap_or(65535.0),
                    })
                }
            };
            slots[slot] = Some(Rotor {
                command_map,
                motor_time_constant_s,
                motor_time_constant_down_s: tau_down.unwrap_or(motor_time_constant_s),
                link,
                position_body_m: pose.translation.vector - com,
                yaw_sign,
                thrust_per_throttle_n: number("thrust_per_throttle_n")?,
                yaw_torque_per_throttle_nm: number("yaw_torque_per_throttle_nm")?,
                inflow_coeff_n_per_mps,
                max_speed_radps: optional("max_speed_radps")?,
                inflow_coeff_kg_per_rad: k_z,
                rotor_drag_coeff_kg_per_rad: optional("rotor_drag_coeff_kg_per_rad")?
                    .unwrap_or(0.0),
                flapping_coeff_kg_m_per_rad: optional("flapping_coeff_kg_m_per_rad")?
                    .unwrap_or(0.0),
                inflow_yaw_torque_coeff_nm_per_mps: if el
                    .attrs
                    .contains_key("inflow_yaw_torque_coeff_nm_per_mps")
                {
                    number("inflow_yaw_torque_coeff_nm_per_mps")?
                } else {
                    0.0
                },
                radius_m: if el.attrs.contains_key("radius_m") {
                    Some(number("radius_m")?)
                } else {
                    None
                },
            });
        }
        match slots {
            [Some(a), Some(b), Some(c), Some(d)] => Ok([a, b, c, d]),
            slots => {
                let missing: Vec<usize> = (0..N_ROTORS)
                    .filter(|i| slots[*i].is_none())
                    .map(|i| i + 1)
                    .collect();
                Err(self.err(
                    "<quadsim_rotor>",
                    format!("a quadrotor needs rotors 1 to 4; missing {missing:?}"),
                ))
            }
        }
    }
}
