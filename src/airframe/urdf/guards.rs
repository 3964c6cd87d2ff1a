//! Guards run before any parser builds a tree: the nesting depth (quick-xml's streaming
//! reader) and every numeric attribute of the standard elements, named by element and line.

use super::super::AirframeError;
use std::path::Path;

/// Deepest element nesting accepted. A URDF nests five levels at most
/// (`robot/link/collision/geometry/box`); 64 leaves room for any extension, and keeps
/// `urdf-rs`, whose reader recurses once per level, far from the end of the stack.
pub const MAX_XML_DEPTH: usize = 64;

/// Refuses a document nested deeper than [`MAX_XML_DEPTH`], naming the line where it goes
/// past it. Read with quick-xml's streaming reader, which keeps no stack of its own; a
/// malformed document is left for roxmltree to locate.
pub(super) fn check_depth(text: &str, path: &Path) -> Result<(), AirframeError> {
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
pub(super) fn check_numbers(
    doc: &roxmltree::Document<'_>,
    path: &Path,
) -> Result<(), AirframeError> {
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
