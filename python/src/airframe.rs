//! `quadsim.Airframe` (read from URDF or built in) and `quadsim.linearize`.

use crate::errors::airframe_err;
use numpy::{PyArray1, PyArray2, ToPyArray};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadsim::airframe::Airframe;
use std::path::PathBuf;

/// An airframe read from URDF (quadsim's dialect or gym-pybullet-drones').
#[pyclass(name = "Airframe", module = "quadsim", frozen)]
#[derive(Clone)]
pub struct PyAirframe {
    pub(crate) inner: Airframe,
}

#[pymethods]
impl PyAirframe {
    /// Reads `path`; FileNotFoundError if it does not exist, AirframeInvalid if it is malformed.
    #[staticmethod]
    fn from_urdf(path: PathBuf) -> PyResult<Self> {
        Airframe::from_urdf(&path)
            .map(|inner| Self { inner })
            .map_err(airframe_err)
    }

    /// A built-in airframe by name (`quadrotor`, `crazyflie`, `cf2x`, `cf2p`, `racer`, ...;
    /// `Airframe.builtin_names()` lists them): carried inside the package, so it needs no
    /// file. AirframeInvalid for an unknown name.
    #[staticmethod]
    fn builtin(name: &str) -> PyResult<Self> {
        Airframe::builtin(name)
            .map(|inner| Self { inner })
            .map_err(airframe_err)
    }

    /// The airframe as URDF text in quadsim's dialect (what `flightlog fit` writes as
    /// fitted.urdf), `comment` at its head: `Airframe.from_urdf` reads it back.
    #[pyo3(signature = (comment=""))]
    fn to_urdf(&self, comment: &str) -> String {
        self.inner.to_urdf(comment)
    }

    /// The names of the built-in airframes, sorted.
    #[staticmethod]
    fn builtin_names() -> Vec<&'static str> {
        quadsim::airframe::BuiltinAirframe::names().collect()
    }

    /// The robot's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// Total mass, kg.
    #[getter]
    fn mass_kg(&self) -> f64 {
        self.inner.mass_kg
    }

    /// Inertia tensor about the centre of mass, body axes, kg·m² (3 × 3).
    #[getter]
    fn inertia<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let i = &self.inner.inertia_body_kgm2;
        let rows: Vec<Vec<f64>> = (0..3)
            .map(|r| (0..3).map(|c| i[(r, c)]).collect())
            .collect();
        PyArray2::from_vec2(py, &rows).unwrap_or_else(|_| PyArray2::zeros(py, [3, 3], false))
    }

    /// The four rotors, quadsim's numbering: dicts of their position (m, body axes from the
    /// centre of mass), spin ('cw'/'ccw' seen from above) and coefficients.
    #[getter]
    fn rotors<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        self.inner
            .rotors
            .iter()
            .map(|r| {
                let d = PyDict::new(py);
                d.set_item("link", &r.link)?;
                let p = r.position_body_m;
                d.set_item("position_body_m", [p.x, p.y, p.z])?;
                d.set_item("spin", if r.yaw_sign > 0.0 { "cw" } else { "ccw" })?;
                d.set_item("thrust_per_throttle_n", r.thrust_per_throttle_n)?;
                d.set_item("yaw_torque_per_throttle_nm", r.yaw_torque_per_throttle_nm)?;
                d.set_item("inflow_coeff_n_per_mps", r.inflow_coeff_n_per_mps)?;
                d.set_item("max_speed_radps", r.max_speed_radps)?;
                d.set_item("radius_m", r.radius_m)?;
                Ok(d)
            })
            .collect()
    }

    /// Hover-trim throttles, 0..1 (4,).
    fn hover_trim<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.hover_trim().to_pyarray(py)
    }

    fn __repr__(&self) -> String {
        format!(
            "Airframe(name={:?}, mass_kg={})",
            self.inner.name, self.inner.mass_kg
        )
    }
}

/// `(A, B)` of the exact model at hover: 12 × 12 and 12 × 4, state order x y z φ θ ψ u v w p q r.
#[pyfunction]
pub(crate) fn linearize<'py>(
    py: Python<'py>,
    airframe: &PyAirframe,
) -> (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>) {
    let (a, b) = quadsim::models::linearize(&airframe.inner);
    let rows = |m: &dyn Fn(usize, usize) -> f64, r: usize, c: usize| -> Vec<Vec<f64>> {
        (0..r).map(|i| (0..c).map(|j| m(i, j)).collect()).collect()
    };
    let a = rows(&|i, j| a[(i, j)], 12, 12);
    let b = rows(&|i, j| b[(i, j)], 12, 4);
    (
        PyArray2::from_vec2(py, &a).unwrap_or_else(|_| PyArray2::zeros(py, [12, 12], false)),
        PyArray2::from_vec2(py, &b).unwrap_or_else(|_| PyArray2::zeros(py, [12, 4], false)),
    )
}
