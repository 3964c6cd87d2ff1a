//! `quadsim.design_lqr`: the LQR design of `scenario design lqr`, with the analysis of the
//! loop that will fly, as numpy arrays and floats.

use crate::airframe::PyAirframe;
use crate::errors::QuadsimError;
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use quadsim::control::{
    analyse, eigenvalues, integral_axis, DesignModel, LqrDesign, LqrOptions, BODY_STATE_NAMES,
    DEFAULT_INTEGRAL_WEIGHT, INPUT_NAMES,
};
use quadsim::nalgebra::{Complex, DMatrix};
use std::collections::HashMap;

fn array2<'py>(py: Python<'py>, m: &DMatrix<f64>) -> Bound<'py, PyArray2<f64>> {
    let rows: Vec<Vec<f64>> = (0..m.nrows())
        .map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect())
        .collect();
    PyArray2::from_vec2(py, &rows)
        .unwrap_or_else(|_| PyArray2::zeros(py, [m.nrows(), m.ncols()], false))
}

fn complex<'py>(py: Python<'py>, v: &[Complex<f64>]) -> Bound<'py, PyArray1<numpy::Complex64>> {
    PyArray1::from_vec(
        py,
        v.iter()
            .map(|z| numpy::Complex64::new(z.re, z.im))
            .collect(),
    )
}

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
/// Returns a dict: ``K`` (4 × n), ``A``, ``B`` (the continuous plant), ``A_d``, ``B_d`` (the
/// discrete design model), ``Q``, ``R``, ``P``, ``state_order``, ``input_order``, ``period_s``,
/// ``delta0``, ``dare_residual``, ``eigenvalues`` (complex, the design model's closed loop),
/// ``loop_eigenvalues`` (the loop that will fly), ``spectral_radius``, ``stable``,
/// ``margins`` (one dict per rotor, or None when the loop is unstable) and ``warnings``.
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
) -> PyResult<Bound<'py, PyDict>> {
    let bad = |m: String| QuadsimError::new_err(m);
    let mut options = LqrOptions {
        computation_delay,
        ..LqrOptions::default()
    };
    if let Some(n) = model {
        options.model = DesignModel::from_states(n).map_err(|e| bad(format!("model {e}")))?;
    }
    for axis in &integral {
        let i = integral_axis(axis).map_err(|e| bad(format!("integral: {e}")))?;
        options.integral[i] = Some(DEFAULT_INTEGRAL_WEIGHT);
    }
    for (axis, w) in integral_weights.unwrap_or_default() {
        let i = integral_axis(&axis).map_err(|e| bad(format!("integral_weights: {e}")))?;
        if options.integral[i].is_none() {
            return Err(bad(format!(
                "integral_weights: {axis:?} is not in integral"
            )));
        }
        options.integral[i] = Some(w);
    }
    for (name, v) in q.unwrap_or_default() {
        let i = BODY_STATE_NAMES
            .iter()
            .position(|n| *n == name)
            .ok_or_else(|| {
                bad(format!(
                    "q: unknown state {name:?}; states: {}",
                    BODY_STATE_NAMES.join(", ")
                ))
            })?;
        if !(v.is_finite() && v >= 0.0) {
            return Err(bad(format!(
                "q: {name} must be a finite number >= 0, got {v}"
            )));
        }
        options.weights.q_diag[i] = v;
    }
    if let Some(r) = r {
        if !(r.is_finite() && r > 0.0) {
            return Err(bad(format!("r must be a finite number > 0, got {r}")));
        }
        options.weights.r_diag = [r; 4];
    }
    if let Some(word) = rotor_speeds.as_deref() {
        options.rotor_speeds = word.parse().map_err(|e| bad(format!("rotor_speeds {e}")))?;
    }
    let af = &airframe.inner;
    let d = LqrDesign::new(af, &options, period_s)
        .map_err(|e| bad(format!("LQR design for {}: {e}", af.name)))?;
    let analysis = analyse(&d, af);
    let design_eig = eigenvalues(&d.closed_loop()).unwrap_or_default();
    let out = PyDict::new(py);
    out.set_item("K", array2(py, &d.k))?;
    out.set_item("A", array2(py, &d.a))?;
    out.set_item("B", array2(py, &d.b))?;
    out.set_item("A_d", array2(py, &d.a_d))?;
    out.set_item("B_d", array2(py, &d.b_d))?;
    out.set_item("Q", array2(py, &d.q))?;
    out.set_item("R", array2(py, &d.r))?;
    out.set_item("P", array2(py, &d.p))?;
    out.set_item("state_order", PyList::new(py, d.state_names())?)?;
    out.set_item("input_order", PyList::new(py, INPUT_NAMES)?)?;
    out.set_item("period_s", period_s)?;
    out.set_item("delta0", PyArray1::from_slice(py, &d.trim))?;
    out.set_item("dare_residual", d.residual())?;
    out.set_item("eigenvalues", complex(py, &design_eig))?;
    out.set_item("loop_eigenvalues", complex(py, &analysis.eigenvalues))?;
    out.set_item("spectral_radius", analysis.spectral_radius)?;
    out.set_item("stable", analysis.stable())?;
    match &analysis.margins {
        None => out.set_item("margins", py.None())?,
        Some(m) => {
            let list = PyList::empty(py);
            for c in m {
                let e = PyDict::new(py);
                e.set_item("gain_margin_up", c.gain_up)?;
                e.set_item("gain_margin_down", c.gain_down)?;
                e.set_item("gain_margin_up_db", c.gain_up_db())?;
                e.set_item("gain_margin_down_db", c.gain_down_db())?;
                e.set_item("phase_margin_deg", c.phase_deg)?;
                e.set_item("crossover_radps", c.crossover_radps)?;
                e.set_item("delay_margin_s", c.delay_s)?;
                e.set_item("disk_margin_alpha", c.disk_alpha)?;
                e.set_item("disk_phase_deg", c.disk_phase_deg())?;
                list.append(e)?;
            }
            out.set_item("margins", list)?;
        }
    }
    out.set_item("warnings", PyList::new(py, &analysis.warnings)?)?;
    Ok(out)
}
