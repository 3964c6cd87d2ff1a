//! quadsim for Python: airframes, the linearisation, single and batched models, scenarios, and
//! the Gymnasium environments' binding. Every entry point checks its input and returns a
//! Python exception carrying the Rust message; nothing here panics. One file per part: the
//! exceptions (`errors`), `airframe`, `model`, `control`, `trajectory` (MinSnap and the SE(3)
//! controller), `scenario` and `hover`.

mod airframe;
mod control;
mod design;
mod errors;
mod flightlog;
mod hover;
mod model;
mod multi_hover;
mod scenario;
mod trajectory;

use errors::{AirframeInvalid, QuadsimError, ScenarioInvalid, StepError};
use pyo3::prelude::*;

/// The Rust part of the `quadsim` package.
#[pymodule]
fn _quadsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<airframe::PyAirframe>()?;
    m.add_class::<model::PyModel>()?;
    m.add_class::<model::PyBatchModel>()?;
    m.add_class::<control::PyPid>()?;
    m.add_class::<trajectory::PyMinSnap>()?;
    m.add_class::<trajectory::PySe3>()?;
    m.add_class::<hover::PyHoverConfig>()?;
    m.add_class::<hover::HoverCore>()?;
    m.add_class::<hover::HoverBatch>()?;
    m.add_class::<multi_hover::MultiHoverCore>()?;
    m.add_class::<flightlog::PyFlightLog>()?;
    m.add_function(wrap_pyfunction!(flightlog::predict_log, m)?)?;
    m.add_function(wrap_pyfunction!(flightlog::fit_logs, m)?)?;
    m.add_function(wrap_pyfunction!(airframe::linearize, m)?)?;
    m.add_function(wrap_pyfunction!(design::design_lqr, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::run_scenario, m)?)?;
    m.add("QuadsimError", m.py().get_type::<QuadsimError>())?;
    m.add("AirframeInvalid", m.py().get_type::<AirframeInvalid>())?;
    m.add("ScenarioInvalid", m.py().get_type::<ScenarioInvalid>())?;
    m.add("StepError", m.py().get_type::<StepError>())?;
    Ok(())
}
