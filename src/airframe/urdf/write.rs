//! Writing an airframe back as URDF in quadsim's dialect: what a fit gives, as a file every
//! command reads. One base link holds the mass, the inertia about the centre of mass and the
//! collision primitives; each rotor is an empty link on a fixed joint with its
//! `<quadsim_rotor>`. Numbers are written in Rust's shortest round-trip form, so reading the
//! file back gives the same airframe (to the last bit, poses to rounding).

use super::super::{Airframe, Shape};
use std::fmt::Write;

/// Escapes text for an XML attribute value.
fn attr(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `x y z` of three numbers.
fn xyz(v: &nalgebra::Vector3<f64>) -> String {
    format!("{} {} {}", v.x, v.y, v.z)
}

/// The airframe as URDF text in quadsim's dialect, `comment` at its head. Gravity is not in
/// URDF (every file gets the standard one), nor are gym-pybullet-drones' `<properties>`, which
/// only that project's own physics modes use.
pub(in crate::airframe) fn write(airframe: &Airframe, comment: &str) -> String {
    let mut out = String::new();
    // A comment may not hold "--".
    let comment = comment.replace("--", "- -");
    // Writing to a String cannot fail.
    let _ = writeln!(out, "<?xml version=\"1.0\"?>\n<!-- {comment} -->");
    let _ = writeln!(out, "<robot name=\"{}\">", attr(&airframe.name));
    let base = "base_link";
    let i = &airframe.inertia_body_kgm2;
    let _ = writeln!(out, "  <link name=\"{base}\">\n    <inertial>");
    let _ = writeln!(
        out,
        "      <origin xyz=\"{}\" rpy=\"0 0 0\"/>\n      <mass value=\"{}\"/>",
        xyz(&airframe.com_base_m),
        airframe.mass_kg
    );
    let _ = writeln!(
        out,
        "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>\n    </inertial>",
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 2)]
    );
    for c in &airframe.collision {
        let (r, p, y) = c.pose_base.rotation.euler_angles();
        let geometry = match &c.shape {
            Shape::Box { size_m } => format!("<box size=\"{}\"/>", xyz(size_m)),
            Shape::Cylinder { radius_m, length_m } => {
                format!("<cylinder radius=\"{radius_m}\" length=\"{length_m}\"/>")
            }
            Shape::Sphere { radius_m } => format!("<sphere radius=\"{radius_m}\"/>"),
            Shape::Capsule { radius_m, length_m } => {
                format!("<capsule radius=\"{radius_m}\" length=\"{length_m}\"/>")
            }
        };
        let _ = writeln!(
            out,
            "    <collision name=\"{}\">\n      <origin xyz=\"{}\" rpy=\"{r} {p} {y}\"/>\n      <geometry>{geometry}</geometry>\n    </collision>",
            attr(&c.name),
            xyz(&c.pose_base.translation.vector),
        );
    }
    let _ = writeln!(out, "  </link>");
    // A rotor sits at its link's origin: one on the base link itself gets a link of its own.
    let link_of = |n: usize| match airframe.rotors[n].link.as_str() {
        l if l == base => format!("rotor{}_link", n + 1),
        l => l.to_string(),
    };
    let mut links: Vec<String> = Vec::new();
    for (n, r) in airframe.rotors.iter().enumerate() {
        let link = link_of(n);
        if links.contains(&link) {
            continue;
        }
        let _ = writeln!(
            out,
            "  <link name=\"{0}\"/>\n  <joint name=\"{0}_joint\" type=\"fixed\">\n    <parent link=\"{base}\"/><child link=\"{0}\"/>\n    <origin xyz=\"{1}\" rpy=\"0 0 0\"/>\n  </joint>",
            attr(&link),
            xyz(&(airframe.com_base_m + r.position_body_m)),
        );
        links.push(link);
    }
    for (n, r) in airframe.rotors.iter().enumerate() {
        let mut a = format!(
            "link=\"{}\" number=\"{}\" spin=\"{}\" thrust_per_throttle_n=\"{}\" yaw_torque_per_throttle_nm=\"{}\"",
            attr(&link_of(n)),
            n + 1,
            if r.yaw_sign > 0.0 { "cw" } else { "ccw" },
            r.thrust_per_throttle_n,
            r.yaw_torque_per_throttle_nm,
        );
        match r.inflow_coeff_kg_per_rad {
            Some(k) => {
                let _ = write!(a, " inflow_coeff_kg_per_rad=\"{k}\"");
            }
            None => {
                let _ = write!(
                    a,
                    " inflow_coeff_n_per_mps=\"{}\"",
                    r.inflow_coeff_n_per_mps
                );
            }
        }
        if r.inflow_yaw_torque_coeff_nm_per_mps != 0.0 {
            let _ = write!(
                a,
                " inflow_yaw_torque_coeff_nm_per_mps=\"{}\"",
                r.inflow_yaw_torque_coeff_nm_per_mps
            );
        }
        if let Some(v) = r.radius_m {
            let _ = write!(a, " radius_m=\"{v}\"");
        }
        if let Some(v) = r.max_speed_radps {
            let _ = write!(a, " max_speed_radps=\"{v}\"");
        }
        if r.rotor_drag_coeff_kg_per_rad != 0.0 {
            let _ = write!(
                a,
                " rotor_drag_coeff_kg_per_rad=\"{}\"",
                r.rotor_drag_coeff_kg_per_rad
            );
        }
        if r.flapping_coeff_kg_m_per_rad != 0.0 {
            let _ = write!(
                a,
                " flapping_coeff_kg_m_per_rad=\"{}\"",
                r.flapping_coeff_kg_m_per_rad
            );
        }
        if r.has_motor_lag() {
            let _ = write!(
                a,
                " motor_time_constant_s=\"{}\" motor_time_constant_down_s=\"{}\"",
                r.motor_time_constant_s, r.motor_time_constant_down_s
            );
        }
        if let Some(m) = r.command_map {
            let [c0, c1, c2, c3] = m.thrust_coeffs_n;
            let _ = write!(
                a,
                " pwm_thrust_coeffs_n=\"{c0} {c1} {c2} {c3}\" pwm_full_scale=\"{}\"",
                m.full_scale
            );
        }
        let _ = writeln!(out, "  <quadsim_rotor {a}/>");
    }
    if let Some(c) = airframe.body_drag_coeff_n_per_mps2 {
        let _ = writeln!(
            out,
            "  <quadsim_body_drag coeff_n_per_mps2=\"{}\"/>",
            xyz(&c)
        );
    }
    out.push_str("</robot>\n");
    out
}
