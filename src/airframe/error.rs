//! Why an airframe was refused.

use std::path::PathBuf;

/// Why an airframe was refused. Every variant names the file and, where there is one, the field.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum AirframeError {
    /// The file cannot be read.
    #[error("{path}: cannot read: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        error: std::io::Error,
    },
    /// The file is not well-formed XML.
    #[error("{path}:{line}:{column}: malformed XML: {message}")]
    Xml {
        /// The file.
        path: PathBuf,
        /// Line, from 1.
        line: u32,
        /// Column, from 1.
        column: u32,
        /// The parser's message.
        message: String,
    },
    /// The XML is not a URDF.
    #[error("{path}: not a valid URDF: {message}")]
    Urdf {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A field is missing or outside its range.
    #[error("{path}: {field}: {problem}")]
    Field {
        /// The file.
        path: PathBuf,
        /// The field at fault.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
    /// No link has an `<inertial>`: no mass or inertia.
    #[error("{path}: no <inertial> element in any link: quadsim needs the mass and inertia")]
    NoInertial {
        /// The file.
        path: PathBuf,
    },
    /// The airframe has no rotors quadsim can fly.
    #[error(
        "{path}: no rotors: describe them with <quadsim_rotor> elements (docs/urdf.md) \
         or use the gym-pybullet-drones <properties> dialect"
    )]
    NoRotors {
        /// The file.
        path: PathBuf,
    },
    /// No built-in airframe has this name.
    #[error("no built-in airframe '{name}': the built-in airframes are {known}")]
    UnknownBuiltin {
        /// The name given.
        name: String,
        /// The names that exist.
        known: String,
    },
    /// Neither a file nor a built-in airframe.
    #[error("{name}: no such file, and no built-in airframe of that name (built in: {known})")]
    NotFileNorBuiltin {
        /// The name given.
        name: String,
        /// The names that exist.
        known: String,
    },
}
