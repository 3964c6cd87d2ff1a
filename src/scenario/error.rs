//! Why a scenario was refused or failed: every error names the file and, where there is one,
//! the key at fault.

use crate::airframe::AirframeError;
use crate::sim::RunError;
use std::path::{Path, PathBuf};

/// Why a scenario was refused or failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The file cannot be read.
    #[error("{path}: cannot read: {error}")]
    Io {
        /// The scenario file.
        path: PathBuf,
        /// The underlying error.
        error: std::io::Error,
    },
    /// The file is not valid TOML of a scenario.
    #[error("{path}: {message}")]
    Parse {
        /// The scenario file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
    /// A key has a value the scenario cannot use.
    #[error("{path}: {key}: {problem}")]
    Invalid {
        /// The scenario file.
        path: PathBuf,
        /// The key at fault.
        key: String,
        /// What is wrong with it.
        problem: String,
    },
    /// The airframe cannot be loaded.
    #[error(transparent)]
    Airframe(#[from] AirframeError),
    /// A vehicle of a world cannot be set up.
    #[error("vehicle '{name}': {error}")]
    Vehicle {
        /// The vehicle's name, or the scenarios' shared name.
        name: String,
        /// The underlying error.
        error: Box<ScenarioError>,
    },
    /// The run cannot be set up.
    #[error("{path}: {error}")]
    Run {
        /// The scenario file.
        path: PathBuf,
        /// The underlying error.
        error: RunError,
    },
    /// A word that names neither a built-in scenario nor a file ([`super::Scenario::resolve`]).
    #[error("unknown scenario '{word}': no built-in scenario or file of that name; built-in scenarios: {builtins} (or give a path to a .toml file)")]
    Unknown {
        /// The word given.
        word: String,
        /// The built-in scenarios.
        builtins: String,
    },
    /// Two scenarios of one invocation share a name, so their outputs would collide.
    #[error("two scenarios of this invocation are named '{name}' ({first} and {second}): their outputs would overwrite each other; rename one file")]
    DuplicateName {
        /// The vehicle's name, or the scenarios' shared name.
        name: String,
        /// The first file.
        first: PathBuf,
        /// The second file.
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
