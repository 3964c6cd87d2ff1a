//! The second XML pass (roxmltree): what urdf-rs drops, namely which links really have an
//! `<inertial>`, the `<quadsim_rotor>` and `<quadsim_body_drag>` elements and
//! gym-pybullet-drones' `<properties>`.

use super::super::AirframeError;
use super::guards::{check_depth, check_numbers};
use nalgebra::Vector3;
use std::collections::{HashMap, HashSet};
use std::path::Path;

/// One `<quadsim_rotor>` element, as written.
pub(super) struct RotorElement {
    pub(super) line: u32,
    pub(super) attrs: HashMap<String, String>,
}

/// What `urdf-rs` does not keep.
pub(super) struct Extras {
    pub(super) has_inertial: HashSet<String>,
    pub(super) quadsim_rotors: Vec<RotorElement>,
    pub(super) gym_properties: Option<(u32, HashMap<String, String>)>,
    pub(super) body_drag: Option<Vector3<f64>>,
}

impl Extras {
    pub(super) fn read(text: &str, path: &Path) -> Result<Self, AirframeError> {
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
