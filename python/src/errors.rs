//! The package's exceptions and how the library's errors map onto them: a missing file is a
//! FileNotFoundError, everything else a QuadsimError (a ValueError) subclass.

use pyo3::create_exception;
use pyo3::exceptions::{PyFileNotFoundError, PyValueError};
use pyo3::prelude::*;
use quadsim::airframe::AirframeError;
use quadsim::scenario::ScenarioError;

create_exception!(
    _quadsim,
    QuadsimError,
    PyValueError,
    "Base of quadsim's errors (a ValueError)."
);
create_exception!(
    _quadsim,
    AirframeInvalid,
    QuadsimError,
    "An airframe file that cannot be used."
);
create_exception!(
    _quadsim,
    ScenarioInvalid,
    QuadsimError,
    "A scenario that cannot be run."
);
create_exception!(
    _quadsim,
    StepError,
    QuadsimError,
    "A step that cannot be taken (bad input, a diverged or ended model)."
);

pub(crate) fn airframe_err(e: AirframeError) -> PyErr {
    match &e {
        AirframeError::Io { error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        _ => AirframeInvalid::new_err(e.to_string()),
    }
}

pub(crate) fn scenario_err(e: ScenarioError) -> PyErr {
    match e {
        ScenarioError::Io { ref error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        ScenarioError::Unknown { .. } => PyFileNotFoundError::new_err(e.to_string()),
        ScenarioError::Airframe(a) => airframe_err(a),
        e => ScenarioInvalid::new_err(e.to_string()),
    }
}
