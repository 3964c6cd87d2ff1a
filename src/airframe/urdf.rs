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

use super::{
    check_inertia, Airframe, AirframeError, CollisionShape, Rotor, Shape, N_ROTORS,
    STANDARD_GRAVITY_MPS2,
};
use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use std::collections::{HashMap, HashSet};
use std::path::Path;

/// Reads and checks an airframe file.
pub fn load(path: &Path) -> Result<Airframe, AirframeError> {
    let text = std::fs::read_to_string(path).map_err(|error| AirframeError::Io {
        path: path.to_path_buf(),
        error,
    })?;
    let mut airframe = parse(&text, path)?;
    airframe.source = Some(path.to_path_buf());
    Ok(airframe)
}

/// Parses URDF text; `path` is only used to name the file in errors.
pub fn parse(text: &str, path: &Path) -> Result<Airframe, AirframeError> {
    let extras = Extras::read(text, path)?;
    let robot = urdf_rs::read_from_string(text).map_err(|e| AirframeError::Urdf {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    let ctx = Ctx { path };
    let poses = ctx.link_poses(&robot)?;
    let (mass_kg, com_base_m, inertia) = ctx.merge_inertia(&robot, &poses, &extras.has_inertial)?;
    let rotors = if !extras.quadsim_rotors.is_empty() {
        ctx.quadsim_rotors(&extras.quadsim_rotors, &poses, &com_base_m)?
    } else if let Some((line, props)) = &extras.gym_properties {
        ctx.gym_rotors(&robot, *line, props, &poses, &com_base_m, mass_kg)?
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
        warnings,
    };
    airframe.validate()?;
    Ok(airframe)
}

/// Deepest element nesting accepted. A URDF nests five levels at most
/// (`robot/link/collision/geometry/box`); 64 leaves room for any extension, and keeps
/// `urdf-rs`, whose reader recurses once per level, far from the end of the stack.
pub const MAX_XML_DEPTH: usize = 64;

/// Refuses a document nested deeper than [`MAX_XML_DEPTH`], naming the line where it goes
/// past it. Read with quick-xml's streaming reader, which keeps no stack of its own; a
/// malformed document is left for roxmltree to locate.
fn check_depth(text: &str, path: &Path) -> Result<(), AirframeError> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(text);
    let mut depth = 0usize;
    loop {
        let at = reader.buffer_position() as usize;
        match reader.read_event() {
            Ok(Event::Start(_)) => {
                depth += 1;
                if depth > MAX_XML_DEPTH {
                    let before = &text.as_bytes()[..at.min(text.len())];
                    let line = 1 + before.iter().filter(|b| **b == b'\n').count();
                    let column = 1 + before.iter().rev().take_while(|b| **b != b'\n').count();
                    return Err(AirframeError::Xml {
                        path: path.to_path_buf(),
                        line: line as u32,
                        column: column as u32,
                        message: format!(
                            "elements nested more than {MAX_XML_DEPTH} deep; a URDF needs five levels"
                        ),
                    });
                }
            }
            Ok(Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(Event::Eof) | Err(_) => return Ok(()),
            Ok(_) => {}
        }
    }
}

/// The numeric attributes of the standard URDF elements quadsim reads, with how many numbers
/// each holds. urdf-rs reports a bad one without naming it ("invalid float literal"), so they
/// are checked here first, by element, attribute and line.
const NUMERIC_ATTRIBUTES: &[(&str, &[(&str, usize)])] = &[
    ("mass", &[("value", 1)]),
    (
        "inertia",
        &[
            ("ixx", 1),
            ("ixy", 1),
            ("ixz", 1),
            ("iyy", 1),
            ("iyz", 1),
            ("izz", 1),
        ],
    ),
    ("origin", &[("xyz", 3), ("rpy", 3)]),
    ("box", &[("size", 3)]),
    ("cylinder", &[("radius", 1), ("length", 1)]),
    ("capsule", &[("radius", 1), ("length", 1)]),
    ("sphere", &[("radius", 1)]),
];

/// Every attribute of [`NUMERIC_ATTRIBUTES`] that is present holds that many numbers.
fn check_numbers(doc: &roxmltree::Document<'_>, path: &Path) -> Result<(), AirframeError> {
    for node in doc.descendants().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        let Some((_, attrs)) = NUMERIC_ATTRIBUTES.iter().find(|(t, _)| *t == tag) else {
            continue;
        };
        for (attr, count) in *attrs {
            let Some(value) = node.attribute(*attr) else {
                continue;
            };
            let words: Vec<&str> = value.split_whitespace().collect();
            let numbers = words.iter().all(|w| w.parse::<f64>().is_ok());
            if words.len() != *count || !numbers {
                let line = doc.text_pos_at(node.range().start).row;
                let what = if *count == 1 {
                    "a number".to_string()
                } else {
                    format!("{count} numbers")
                };
                return Err(AirframeError::field(
                    path,
                    format!("<{tag} {attr}> (line {line})"),
                    format!("must be {what}, got '{value}'"),
                ));
            }
        }
    }
    Ok(())
}

/// One `<quadsim_rotor>` element, as written.
struct RotorElement {
    line: u32,
    attrs: HashMap<String, String>,
}

/// What `urdf-rs` does not keep.
struct Extras {
    has_inertial: HashSet<String>,
    quadsim_rotors: Vec<RotorElement>,
    gym_properties: Option<(u32, HashMap<String, String>)>,
    body_drag: Option<Vector3<f64>>,
}

impl Extras {
    fn read(text: &str, path: &Path) -> Result<Self, AirframeError> {
        check_depth(text, path)?;
        let doc = roxmltree::Document::parse(text).map_err(|e| {
            let pos = e.pos();
            AirframeError::Xml {
                path: path.to_path_buf(),
                line: pos.row,
                column: pos.col,
                message: e.to_string(),
            }
        })?;
        check_numbers(&doc, path)?;
        let root = doc.root_element();
        if root.tag_name().name() != "robot" {
            return Err(AirframeError::Urdf {
                path: path.to_path_buf(),
                message: format!(
                    "the root element is <{}>, expected <robot>",
                    root.tag_name().name()
                ),
            });
        }
        let attrs = |n: roxmltree::Node| {
            n.attributes()
                .map(|a| (a.name().to_string(), a.value().to_string()))
                .collect::<HashMap<_, _>>()
        };
        let mut out = Self {
            has_inertial: HashSet::new(),
            quadsim_rotors: Vec::new(),
            gym_properties: None,
            body_drag: None,
        };
        for child in root.children().filter(|n| n.is_element()) {
            match child.tag_name().name() {
                "link" if child.children().any(|c| c.has_tag_name("inertial")) => {
                    if let Some(name) = child.attribute("name") {
                        out.has_inertial.insert(name.to_string());
                    }
                }
                "quadsim_body_drag" => {
                    let line = doc.text_pos_at(child.range().start).row;
                    let field = format!("<quadsim_body_drag coeff_n_per_mps2> (line {line})");
                    let value = child
                        .attribute("coeff_n_per_mps2")
                        .ok_or_else(|| AirframeError::field(path, &field, "is missing"))?;
                    let v: Vec<f64> = value
                        .split_whitespace()
                        .map(|w| w.parse::<f64>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| {
                            AirframeError::field(
                                path,
                                &field,
                                format!("must be 3 numbers, got '{value}'"),
                            )
                        })?;
                    if v.len() != 3 {
                        return Err(AirframeError::field(
                            path,
                            &field,
                            format!("must be 3 numbers, got '{value}'"),
                        ));
                    }
                    out.body_drag = Some(Vector3::new(v[0], v[1], v[2]));
                }
                "quadsim_rotor" => out.quadsim_rotors.push(RotorElement {
                    line: doc.text_pos_at(child.range().start).row,
                    attrs: attrs(child),
                }),
                "properties" => {
                    out.gym_properties =
                        Some((doc.text_pos_at(child.range().start).row, attrs(child)))
                }
                _ => {}
            }
        }
        Ok(out)
    }
}

struct Ctx<'a> {
    path: &'a Path,
}

fn finite3(v: &[f64; 3]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn pose_of(p: &urdf_rs::Pose) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(p.xyz[0], p.xyz[1], p.xyz[2]),
        UnitQuaternion::from_euler_angles(p.rpy[0], p.rpy[1], p.rpy[2]),
    )
}

impl Ctx<'_> {
    fn err(&self, field: impl Into<String>, problem: impl Into<String>) -> AirframeError {
        AirframeError::field(self.path, field, problem)
    }

    fn check_pose(&self, field: &str, p: &urdf_rs::Pose) -> Result<(), AirframeError> {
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
    fn link_poses(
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
    fn merge_inertia(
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

    fn quadsim_rotors(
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
            slots[slot] = Some(Rotor {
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

    fn gym_rotors(
        &self,
        robot: &urdf_rs::Robot,
        line: u32,
        props: &HashMap<String, String>,
        poses: &HashMap<String, Isometry3<f64>>,
        com: &Vector3<f64>,
        mass_kg: f64,
    ) -> Result<[Rotor; N_ROTORS], AirframeError> {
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
                motor_time_constant_down_s: 0.0,
            });
        }
        match rotors {
            [Some(a), Some(b), Some(c), Some(d)] => Ok([a, b, c, d]),
            _ => Err(self.err("<properties>", "prop0_link..prop3_link were not all read")),
        }
    }

    fn collision(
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
