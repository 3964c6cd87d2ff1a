//! `quadsim.MinSnap` (a minimum-snap trajectory through waypoints) and
//! `quadsim.Se3Controller` (the geometric controller's thrust and moment), with RotorPy's
//! names: a `flat_output` dict of `x, x_dot, x_ddot, x_dddot, x_ddddot, yaw, yaw_dot,
//! yaw_ddot`.

use crate::airframe::PyAirframe;
use crate::errors::QuadsimError;
use numpy::{PyArray1, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods, ToPyArray};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadsim::control::{FeedForward, Se3Controller, Se3Gains};
use quadsim::nalgebra::{Quaternion, UnitQuaternion, Vector3};
use quadsim::trajectory::{FlatOutput, MinSnap, Timing, MAX_WAYPOINTS};

/// A minimum-snap trajectory through `waypoints` ((n, 3), m, earth frame), timed by `times`
/// (n, s, increasing) or an average `speed` (m/s, RotorPy's `v_avg`), with a heading per
/// waypoint `yaw` (n, rad; default 0), at rest at both ends; polynomial `order` 7, 9 or 11.
#[pyclass(name = "MinSnap", module = "quadsim")]
pub struct PyMinSnap {
    inner: MinSnap,
}

fn vector3(v: &[f64], what: &str) -> PyResult<Vector3<f64>> {
    if v.len() != 3 || v.iter().any(|x| !x.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{what} must be 3 finite numbers, got {v:?}"
        )));
    }
    Ok(Vector3::new(v[0], v[1], v[2]))
}

#[pymethods]
impl PyMinSnap {
    #[new]
    #[pyo3(signature = (waypoints, times=None, speed=None, yaw=None, order=7))]
    fn new(
        waypoints: PyReadonlyArray2<'_, f64>,
        times: Option<Vec<f64>>,
        speed: Option<f64>,
        yaw: Option<Vec<f64>>,
        order: usize,
    ) -> PyResult<Self> {
        let shape = waypoints.shape();
        if shape.len() != 2 || shape[1] != 3 || shape[0] > MAX_WAYPOINTS {
            return Err(QuadsimError::new_err(format!(
                "waypoints must have shape (n, 3) with n at most {MAX_WAYPOINTS}, got {shape:?}"
            )));
        }
        let flat = waypoints.as_slice()?;
        let points: Vec<Vector3<f64>> = flat
            .chunks_exact(3)
            .map(|w| Vector3::new(w[0], w[1], w[2]))
            .collect();
        let timing = match (times, speed) {
            (Some(t), None) => Timing::Times(t),
            (None, Some(v)) => Timing::Speed(v),
            _ => {
                return Err(QuadsimError::new_err(
                    "give exactly one of times (s, one per waypoint) and speed (m/s)",
                ))
            }
        };
        let inner = MinSnap::new(&points, yaw.as_deref(), &timing, order)
            .map_err(|e| QuadsimError::new_err(e.to_string()))?;
        Ok(Self { inner })
    }

    /// The flat outputs at `t` (s): a dict of `x, x_dot, x_ddot, x_dddot, x_ddddot` ((3,)
    /// arrays, earth frame, m and its derivatives) and `yaw, yaw_dot, yaw_ddot` (floats, rad
    /// and its derivatives), RotorPy's `flat_output`. Outside the span: the end waypoint at
    /// rest.
    fn sample<'py>(&self, py: Python<'py>, t: f64) -> PyResult<Bound<'py, PyDict>> {
        if !t.is_finite() {
            return Err(PyValueError::new_err(format!("t must be finite, got {t}")));
        }
        let f = self.inner.sample(t);
        let d = PyDict::new(py);
        d.set_item("x", f.position_m.as_slice().to_pyarray(py))?;
        d.set_item("x_dot", f.velocity_mps.as_slice().to_pyarray(py))?;
        d.set_item("x_ddot", f.acceleration_mps2.as_slice().to_pyarray(py))?;
        d.set_item("x_dddot", f.jerk_mps3.as_slice().to_pyarray(py))?;
        d.set_item("x_ddddot", f.snap_mps4.as_slice().to_pyarray(py))?;
        d.set_item("yaw", f.yaw_rad)?;
        d.set_item("yaw_dot", f.yaw_rate_radps)?;
        d.set_item("yaw_ddot", f.yaw_accel_radps2)?;
        Ok(d)
    }

    /// The time at each waypoint, s.
    #[getter]
    fn knots<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.inner.knots_s().to_pyarray(py)
    }

    /// The polynomial order.
    #[getter]
    fn order(&self) -> usize {
        self.inner.order()
    }
}

/// The flat output of a RotorPy-style dict (`yaw_ddot` optional).
fn flat_of(flat: &Bound<'_, PyDict>) -> PyResult<FlatOutput> {
    let vec = |key: &str| -> PyResult<Vector3<f64>> {
        let item = flat
            .get_item(key)?
            .ok_or_else(|| PyValueError::new_err(format!("flat has no '{key}'")))?;
        let v: Vec<f64> = item.extract()?;
        vector3(&v, &format!("flat['{key}']"))
    };
    let num = |key: &str, default: Option<f64>| -> PyResult<f64> {
        match (flat.get_item(key)?, default) {
            (Some(v), _) => {
                let x: f64 = v.extract()?;
                if !x.is_finite() {
                    return Err(PyValueError::new_err(format!(
                        "flat['{key}'] must be finite"
                    )));
                }
                Ok(x)
            }
            (None, Some(d)) => Ok(d),
            (None, None) => Err(PyValueError::new_err(format!("flat has no '{key}'"))),
        }
    };
    Ok(FlatOutput {
        position_m: vec("x")?,
        velocity_mps: vec("x_dot")?,
        acceleration_mps2: vec("x_ddot")?,
        jerk_mps3: vec("x_dddot")?,
        snap_mps4: vec("x_ddddot")?,
        yaw_rad: num("yaw", None)?,
        yaw_rate_radps: num("yaw_dot", None)?,
        yaw_accel_radps2: num("yaw_ddot", Some(0.0))?,
    })
}

/// The SE(3) geometric controller of `airframe` (Lee et al. 2010, as RotorPy's
/// `SE3Control`): gains per unit mass and inertia, `kp_pos` and `kd_pos` (3 each, 1/s² and
/// 1/s), `kp_att` (1/s²) and `kd_att` (1/s), RotorPy's Crazyflie gains by default;
/// `feed_forward` 'flatness' (body rates and angular accelerations from the reference's jerk
/// and snap) or 'yaw_rate' (RotorPy's: the heading rate alone); `rotor_drag`: the rotors' and
/// the body's drag at the reference velocity fed forward, in the force asked for and in the
/// flatness of the reference (RotorPy's controller has none).
#[pyclass(name = "Se3Controller", module = "quadsim")]
pub struct PySe3 {
    inner: Se3Controller,
}

#[pymethods]
impl PySe3 {
    #[new]
    #[pyo3(signature = (airframe, kp_pos=None, kd_pos=None, kp_att=None, kd_att=None, feed_forward="flatness", rotor_drag=true))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        airframe: &PyAirframe,
        kp_pos: Option<[f64; 3]>,
        kd_pos: Option<[f64; 3]>,
        kp_att: Option<f64>,
        kd_att: Option<f64>,
        feed_forward: &str,
        rotor_drag: bool,
    ) -> PyResult<Self> {
        let mut gains = Se3Gains::default();
        gains.rotor_drag_feed_forward = rotor_drag;
        if let Some(k) = kp_pos {
            gains.kp_pos_per_s2 = k;
        }
        if let Some(k) = kd_pos {
            gains.kd_pos_per_s = k;
        }
        if let Some(k) = kp_att {
            gains.kp_att_per_s2 = k;
        }
        if let Some(k) = kd_att {
            gains.kd_att_per_s = k;
        }
        gains.feed_forward = match feed_forward {
            "flatness" => FeedForward::Flatness,
            "yaw_rate" => FeedForward::YawRate,
            other => {
                return Err(PyValueError::new_err(format!(
                    "unknown feed_forward '{other}': 'flatness' or 'yaw_rate'"
                )))
            }
        };
        gains.check().map_err(|(key, v)| {
            PyValueError::new_err(format!("{key} must be finite and >= 0, got {v}"))
        })?;
        Ok(Self {
            inner: Se3Controller::new(&airframe.inner, gains),
        })
    }

    /// `(thrust_n, moment_body_nm)` for a vehicle at `position` (3, m, earth) with `velocity`
    /// (3, m/s, earth), attitude `quaternion_wxyz` (body to earth) and `rates_body` (3,
    /// rad/s), asked to fly `flat` (a `MinSnap.sample` dict, or RotorPy's `flat_output`).
    fn wrench<'py>(
        &self,
        py: Python<'py>,
        position: PyReadonlyArray1<'_, f64>,
        velocity: PyReadonlyArray1<'_, f64>,
        quaternion_wxyz: PyReadonlyArray1<'_, f64>,
        rates_body: PyReadonlyArray1<'_, f64>,
        flat: &Bound<'_, PyDict>,
    ) -> PyResult<(f64, Bound<'py, PyArray1<f64>>)> {
        let p = vector3(position.as_slice()?, "position")?;
        let v = vector3(velocity.as_slice()?, "velocity")?;
        let w = vector3(rates_body.as_slice()?, "rates_body")?;
        let q = quaternion_wxyz.as_slice()?;
        if q.len() != 4 || q.iter().any(|x| !x.is_finite()) || q.iter().all(|x| *x == 0.0) {
            return Err(PyValueError::new_err(format!(
                "quaternion_wxyz must be 4 finite numbers, not all zero, got {q:?}"
            )));
        }
        let rotation = UnitQuaternion::from_quaternion(Quaternion::new(q[0], q[1], q[2], q[3]))
            .to_rotation_matrix();
        let c = self.inner.command(&p, &v, &rotation, &w, &flat_of(flat)?);
        Ok((c.thrust_n, c.moment_body_nm.as_slice().to_pyarray(py)))
    }
}
