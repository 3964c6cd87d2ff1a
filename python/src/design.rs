//! `quadsim.design_lqr`: the LQR design of `scenario design lqr`, with the analysis of the
//! loop that will fly, as numpy arrays and floats.

use crate::airframe::PyAirframe;
use crate::errors::QuadsimError;
use pyo3::prelude::*;
use quadsim::control::{analyse, DesignReport, LqrDesign};
use quadsim::scenario::{IntegralValues, LqrSpec, StateValues};
use std::collections::HashMap;

/// Designs the discrete LQR of `scenario design lqr` for `airframe` at hover and analyses the
/// loop it closes on the airframe's full linear plant.
///
/// - ``period_s``: controller period (default 0.004 s, 250 Hz).
/// - ``model``: 16 (body states and rotor speeds; the default when every rotor lags) or 12
///   (body states only).
/// - ``integral``: axes with integral action, any of ``"x" "y" "z" "yaw"``; ``integral_weights``
///   their Q entries by axis (default 100 each: 0.1 m·s).
/// - ``computation_delay``: design for a one-period computation delay.
/// - ``rotor_speeds``: ``"observer"`` (default) or ``"telemetry"``: where the controller gets
///   the rotor speeds, which changes the loop analysed.
/// - ``q``: diagonal entries of Q by state name (``{"x": 50.0}``), ``r``: the diagonal of R.
///
/// Returns the design report as plain Python values, in the shape of the command's
/// ``lqr_design.json`` (``quadsim.control::DesignReport``); the Python wrapper turns its
/// matrices and eigenvalues into numpy arrays.
#[pyfunction]
#[pyo3(signature = (airframe, period_s=0.004, model=None, integral=Vec::new(), integral_weights=None, computation_delay=false, q=None, r=None, rotor_speeds=None))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn design_lqr<'py>(
    py: Python<'py>,
    airframe: &PyAirframe,
    period_s: f64,
    model: Option<u32>,
    integral: Vec<String>,
    integral_weights: Option<HashMap<String, f64>>,
    computation_delay: bool,
    q: Option<HashMap<String, f64>>,
    r: Option<f64>,
    rotor_speeds: Option<String>,
) -> PyResult<Bound<'py, PyAny>> {
    let bad = |m: String| QuadsimError::new_err(m);
    // The options are a `[controller.lqr]` table, read by the scenario file's parser.
    let mut spec = LqrSpec {
        r,
        model,
        computation_delay,
        rotor_speeds,
        ..LqrSpec::default()
    };
    if let Some(q) = q {
        let mut values = StateValues::default();
        for (name, v) in q {
            values.set(&name, v).map_err(|e| bad(format!("q: {e}")))?;
        }
        spec.q = Some(values);
    }
    if !integral.is_empty() {
        spec.integral = Some(integral);
    }
    if let Some(w) = integral_weights {
        let mut values = IntegralValues::default();
        for (axis, v) in w {
            values
                .set(&axis, v)
                .map_err(|e| bad(format!("integral_weights: {e}")))?;
        }
        spec.integral_weights = Some(values);
    }
    let options = spec.options().map_err(|(key, problem)| {
        bad(format!(
            "{}: {problem}",
            key.trim_start_matches("controller.lqr.")
        ))
    })?;
    let af = &airframe.inner;
    let d = LqrDesign::new(af, &options, period_s)
        .map_err(|e| bad(format!("LQR design for {}: {e}", af.name)))?;
    let analysis = analyse(&d, af);
    let report = DesignReport::new(&af.name, &d, &analysis);
    pythonize::pythonize(py, &report).map_err(|e| bad(format!("the design report: {e}")))
}
