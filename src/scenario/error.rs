//! Why a scenario was refused or failed: every error names the file and, where there is one,
//! the key at fault.

use crate::airframe::AirframeError;
use crate::sim::RunError;
use std::path::{Path, PathBuf};

/// Why a scenario was refused or failed.
#[derive(Debug, thiserror::Error)]
pub enum ScenarioError {
    #[error("{path}: cannot read: {error}")]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{path}: {message}")]
    Parse { path: PathBuf, message: String },
    #[error("{path}: {key}: {problem}")]
    Invalid {
        path: PathBuf,
        key: String,
        problem: String,
    },
    #[error(transparent)]
    Airframe(#[from] AirframeError),
    #[error("vehicle '{name}': {error}")]
    Vehicle {
        name: String,
        error: Box<ScenarioError>,
    },
    #[error("{path}: {error}")]
    Run { path: PathBuf, error: RunError },
    /// A word that names neither a built-in scenario nor a file ([`super::Scenario::resolve`]).
    #[error("unknown scenario '{word}': no built-in scenario or file of that name; built-in scenarios: {builtins} (or give a path to a .toml file)")]
    Unknown { word: String, builtins: String },
    #[error("two scenarios of this invocation are named '{name}' ({first} and {second}): their outputs would overwrite each other; rename one file")]
    DuplicateName {
        name: String,
        first: PathBuf,
        second: PathBuf,
    },
}

impl ScenarioError {
    /// The value of `key` in the file at `path` is refused, and why.
    pub(crate) fn invalid(path: &Path, key: impl Into<String>, problem: impl Into<String>) -> Self {
        ScenarioError::Invalid {
            path: path.to_path_buf(),
            key: key.into(),
            problem: problem.into(),
        }
    }
}
