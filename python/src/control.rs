//! `quadsim.CascadedPid`: the shipped controller, driven from Python.

use crate::airframe::PyAirframe;
use crate::model::state_of;
use numpy::{PyArray1, PyReadonlyArray1, ToPyArray};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use quadsim::control::{CascadedPid, Controller, Measurement, PidGains, Reference};
use quadsim::nalgebra::Vector3;

/// quadsim's cascaded PID (the scenarios' `cascaded_pid`, default gains), called from Python:
/// `update(t, state, position_earth_m, yaw_rad)` gives the four throttles to hold for one
/// controller period (`period_s`, 0.004 s).
#[pyclass(name = "CascadedPid", module = "quadsim")]
pub struct PyPid {
    pid: CascadedPid,
}

#[pymethods]
impl PyPid {
    #[new]
    fn new(airframe: &PyAirframe) -> Self {
        Self {
            pid: CascadedPid::new(&airframe.inner, PidGains::default()),
        }
    }

    /// The controller's period, s: hold its output this long.
    #[getter]
    fn period_s(&self) -> f64 {
        self.pid.period_s()
    }

    /// Throttles (4,) for the measured `state` (12,) at `t` (s), to hold `position_earth_m`
    /// (3, m) and `yaw_rad`.
    fn update<'py>(
        &mut self,
        py: Python<'py>,
        t: f64,
        state: PyReadonlyArray1<'_, f64>,
        position_earth_m: [f64; 3],
        yaw_rad: f64,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let s = state_of(state.as_slice()?)?;
        if !(t.is_finite() && yaw_rad.is_finite() && position_earth_m.iter().all(|v| v.is_finite()))
        {
            return Err(PyValueError::new_err(
                "t, position_earth_m and yaw_rad must be finite",
            ));
        }
        let measured = Measurement {
            state: s,
            specific_force_body_mps2: None,
            rotor_speeds_radps: None,
            contact: None,
        };
        let r = Reference::hold(Vector3::from(position_earth_m), yaw_rad);
        Ok(self.pid.update(t, &measured, &r).to_pyarray(py))
    }

    /// Forgets the integrators.
    fn reset(&mut self) {
        self.pid.reset();
    }
}
