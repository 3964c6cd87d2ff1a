//! quadsim for Python: airframes, the linearisation, single and batched models, scenarios, and
//! the stepping core of the Gymnasium environments. Every entry point checks its input and
//! returns a Python exception carrying the Rust message; nothing here panics.

use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
    ToPyArray,
};
use pyo3::create_exception;
use pyo3::exceptions::{PyFileNotFoundError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadsim::airframe::{Airframe, AirframeError, Throttles};
use quadsim::control::{CascadedPid, Controller, Measurement, PidGains, Reference};
use quadsim::frames::{EulerZyx, State, StateVector};
use quadsim::models::{build, GroundOptions, Model, ModelKind, ModelOptions, RapierOptions};
use quadsim::nalgebra::Vector3;
use quadsim::scenario::{Overrides, Scenario, ScenarioError};
use rayon::prelude::*;
use std::path::PathBuf;

mod hover;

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

/// The largest batch: 2^24 vehicles (2 GiB of state), so that a typo cannot exhaust memory.
const MAX_BATCH: usize = 1 << 24;

pub(crate) fn airframe_err(e: AirframeError) -> PyErr {
    match &e {
        AirframeError::Io { error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        _ => AirframeInvalid::new_err(e.to_string()),
    }
}

fn scenario_err(e: ScenarioError) -> PyErr {
    match e {
        ScenarioError::Io { ref error, .. } if error.kind() == std::io::ErrorKind::NotFound => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        ScenarioError::Airframe(a) => airframe_err(a),
        e => ScenarioInvalid::new_err(e.to_string()),
    }
}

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
fn linearize<'py>(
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

pub(crate) fn kind_of(kind: &str) -> PyResult<ModelKind> {
    kind.parse::<ModelKind>()
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

pub(crate) fn state_of(x: &[f64]) -> PyResult<State> {
    if x.len() != 12 {
        return Err(PyValueError::new_err(format!(
            "a state has 12 entries (x y z phi theta psi u v w p q r), got {}",
            x.len()
        )));
    }
    if x.iter().any(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "the state must be finite, got {x:?}"
        )));
    }
    Ok(State::from_vector(&StateVector::from_column_slice(x)))
}

pub(crate) fn check_throttles(d: &[f64]) -> PyResult<Throttles> {
    if d.len() != 4 {
        return Err(StepError::new_err(format!(
            "throttles have 4 entries, got {}",
            d.len()
        )));
    }
    if d.iter()
        .any(|v| !(v.is_finite() && (0.0..=1.0).contains(v)))
    {
        return Err(StepError::new_err(format!(
            "each throttle must be a finite number in [0, 1], got {d:?}"
        )));
    }
    Ok([d[0], d[1], d[2], d[3]])
}

pub(crate) fn check_dt(dt: f64) -> PyResult<()> {
    if !(dt.is_finite() && dt > 0.0 && dt <= 1.0) {
        return Err(StepError::new_err(format!(
            "dt must be a finite number in (0, 1] s, got {dt}"
        )));
    }
    Ok(())
}

/// The rapier options for `ground` (rapier only; the analytic models have no ground).
pub(crate) fn options_for(kind: ModelKind, ground: bool) -> PyResult<RapierOptions> {
    if ground && kind != ModelKind::Rapier {
        return Err(PyValueError::new_err(format!(
            "ground=True needs model 'rapier': the {kind} model has no ground"
        )));
    }
    Ok(RapierOptions {
        ground: ground.then(GroundOptions::default),
        ..RapierOptions::default()
    })
}

/// A pool of `threads` workers (1 to 1024), or `None` for rayon's own (RAYON_NUM_THREADS or
/// every core).
pub(crate) fn pool_of(threads: Option<usize>) -> PyResult<Option<rayon::ThreadPool>> {
    match threads {
        None => Ok(None),
        Some(t) if (1..=1024).contains(&t) => rayon::ThreadPoolBuilder::new()
            .num_threads(t)
            .build()
            .map(Some)
            .map_err(|e| PyValueError::new_err(e.to_string())),
        Some(t) => Err(PyValueError::new_err(format!(
            "threads must be 1 to 1024, got {t}"
        ))),
    }
}

/// The state at rest 10 m up (the paper's start), when none is given.
fn default_state() -> State {
    State::at_rest(Vector3::new(0.0, 0.0, 10.0))
}

/// One model of one airframe, stepped from Python.
#[pyclass(name = "Model", module = "quadsim")]
pub struct PyModel {
    model: Box<dyn Model>,
    kind: ModelKind,
    t_s: f64,
    ended: Option<String>,
}

impl PyModel {
    fn step_inner(&mut self, throttles: &Throttles, dt: f64) -> PyResult<()> {
        if let Some(why) = &self.ended {
            return Err(StepError::new_err(format!(
                "the {} model ended ({why}): call reset(state) before stepping again",
                self.kind
            )));
        }
        self.model.step(self.t_s, throttles, dt);
        self.t_s += dt;
        if !self.model.state().is_finite() {
            let why = format!("its state is no longer finite at t = {} s", self.t_s);
            self.ended = Some(why.clone());
            return Err(StepError::new_err(format!(
                "the {} model: {why}",
                self.kind
            )));
        }
        Ok(())
    }
}

#[pymethods]
impl PyModel {
    /// `kind`: 'rapier', 'full', 'nonlinear' or 'linear'; `state`: 12 numbers (default at rest
    /// 10 m up); `ground`: a ground plane at z = 0 (rapier only).
    #[new]
    #[pyo3(signature = (kind, airframe, state=None, ground=false))]
    fn new(
        kind: &str,
        airframe: &PyAirframe,
        state: Option<PyReadonlyArray1<'_, f64>>,
        ground: bool,
    ) -> PyResult<Self> {
        let kind = kind_of(kind)?;
        let start = match state {
            Some(s) => state_of(s.as_slice()?)?,
            None => default_state(),
        };
        let model = build(
            kind,
            &airframe.inner,
            &start,
            &ModelOptions {
                rapier: options_for(kind, ground)?,
                ..ModelOptions::default()
            },
        );
        Ok(Self {
            model,
            kind,
            t_s: 0.0,
            ended: None,
        })
    }

    /// Starts again from `state` (12 numbers) at t = 0.
    fn reset(&mut self, state: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let s = state_of(state.as_slice()?)?;
        self.model.reset(&s);
        self.t_s = 0.0;
        self.ended = None;
        Ok(())
    }

    /// Advances by `dt` seconds with `throttles` (4 numbers in [0, 1]) held.
    fn step(&mut self, throttles: PyReadonlyArray1<'_, f64>, dt: f64) -> PyResult<()> {
        check_dt(dt)?;
        let d = check_throttles(throttles.as_slice()?)?;
        self.step_inner(&d, dt)
    }

    /// `n` steps of `dt` with `throttles` held (one call for many steps).
    fn step_n(&mut self, throttles: PyReadonlyArray1<'_, f64>, dt: f64, n: u64) -> PyResult<()> {
        check_dt(dt)?;
        let d = check_throttles(throttles.as_slice()?)?;
        for _ in 0..n {
            self.step_inner(&d, dt)?;
        }
        Ok(())
    }

    /// The state, (12,): x y z (m, earth, z up), phi theta psi (rad, Z-Y-X), u v w (m/s, body),
    /// p q r (rad/s, body).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.model.state().to_vector().as_slice().to_pyarray(py)
    }

    /// Centre of mass, earth frame, m.
    #[getter]
    fn position_earth_m(&self) -> [f64; 3] {
        let p = self.model.state().position_earth_m;
        [p.x, p.y, p.z]
    }

    /// Roll, pitch, yaw (Z-Y-X), rad.
    #[getter]
    fn attitude_rad(&self) -> [f64; 3] {
        let a: EulerZyx = self.model.state().attitude;
        [a.roll_rad, a.pitch_rad, a.yaw_rad]
    }

    /// Velocity, body axes, m/s.
    #[getter]
    fn velocity_body_mps(&self) -> [f64; 3] {
        let v = self.model.state().velocity_body_mps;
        [v.x, v.y, v.z]
    }

    /// Angular velocity, body axes, rad/s.
    #[getter]
    fn rates_body_radps(&self) -> [f64; 3] {
        let w = self.model.state().rates_body_radps;
        [w.x, w.y, w.z]
    }

    /// Time since the start or the last reset, s.
    #[getter]
    fn t(&self) -> f64 {
        self.t_s
    }

    /// Which model this is.
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind.name()
    }

    fn __repr__(&self) -> String {
        format!("Model(kind={:?}, t={})", self.kind.name(), self.t_s)
    }
}

/// N models of one airframe stepped in one call, in parallel, with the GIL released.
#[pyclass(name = "BatchModel", module = "quadsim")]
pub struct PyBatchModel {
    models: Vec<Box<dyn Model>>,
    kind: ModelKind,
    pool: Option<rayon::ThreadPool>,
    ended: Option<String>,
}

#[pymethods]
impl PyBatchModel {
    /// `n` vehicles (1 to 2^24) of `kind`; `states`: (n, 12) (default all at rest 10 m up);
    /// `threads`: the worker threads (default rayon's: RAYON_NUM_THREADS or every core).
    #[new]
    #[pyo3(signature = (n, kind, airframe, states=None, ground=false, threads=None))]
    fn new(
        n: usize,
        kind: &str,
        airframe: &PyAirframe,
        states: Option<PyReadonlyArray2<'_, f64>>,
        ground: bool,
        threads: Option<usize>,
    ) -> PyResult<Self> {
        if n == 0 || n > MAX_BATCH {
            return Err(PyValueError::new_err(format!(
                "n must be 1 to {MAX_BATCH}, got {n}"
            )));
        }
        let kind = kind_of(kind)?;
        let options = options_for(kind, ground)?;
        let starts: Vec<State> = match &states {
            Some(s) => {
                let shape = s.shape();
                if shape != [n, 12] {
                    return Err(PyValueError::new_err(format!(
                        "states must have shape ({n}, 12), got {shape:?}"
                    )));
                }
                let flat = s.as_slice()?;
                flat.chunks_exact(12)
                    .map(state_of)
                    .collect::<PyResult<_>>()?
            }
            None => vec![default_state(); n],
        };
        let pool = pool_of(threads)?;
        let models = starts
            .iter()
            .map(|s| {
                build(
                    kind,
                    &airframe.inner,
                    s,
                    &ModelOptions {
                        rapier: options,
                        ..ModelOptions::default()
                    },
                )
            })
            .collect();
        Ok(Self {
            models,
            kind,
            pool,
            ended: None,
        })
    }

    /// How many vehicles.
    fn __len__(&self) -> usize {
        self.models.len()
    }

    /// Advances every vehicle by `dt` (s) with its row of `throttles` ((n, 4), in [0, 1]).
    fn step(
        &mut self,
        py: Python<'_>,
        throttles: PyReadonlyArray2<'_, f64>,
        dt: f64,
    ) -> PyResult<()> {
        check_dt(dt)?;
        if let Some(why) = &self.ended {
            return Err(StepError::new_err(format!(
                "the batch ended ({why}): call reset(states) before stepping again"
            )));
        }
        let n = self.models.len();
        if throttles.shape() != [n, 4] {
            return Err(StepError::new_err(format!(
                "throttles must have shape ({n}, 4), got {:?}",
                throttles.shape()
            )));
        }
        let flat = throttles.as_slice()?;
        let rows: Vec<Throttles> = flat
            .chunks_exact(4)
            .map(check_throttles)
            .collect::<PyResult<_>>()?;
        let models = &mut self.models;
        let pool = &self.pool;
        let bad = py.detach(|| {
            let mut work = || {
                models
                    .par_iter_mut()
                    .zip(rows.par_iter())
                    .enumerate()
                    .map(|(i, (m, d))| {
                        m.step(0.0, d, dt);
                        (!m.state().is_finite()).then_some(i)
                    })
                    .min_by_key(|i| i.unwrap_or(usize::MAX))
                    .flatten()
            };
            match pool {
                Some(p) => p.install(work),
                None => work(),
            }
        });
        if let Some(i) = bad {
            let why = format!("vehicle {i}'s state is no longer finite");
            self.ended = Some(why.clone());
            return Err(StepError::new_err(format!(
                "the {} batch: {why}",
                self.kind
            )));
        }
        Ok(())
    }

    /// Every vehicle's state, (n, 12), in `Model.state`'s order.
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let mut flat = Vec::new();
        for m in &self.models {
            flat.extend_from_slice(m.state().to_vector().as_slice());
        }
        let n = self.models.len();
        numpy::PyArray1::from_vec(py, flat)
            .reshape([n, 12])
            .unwrap_or_else(|_| PyArray2::zeros(py, [n, 12], false))
    }

    /// Starts every vehicle again from its row of `states` ((n, 12)).
    fn reset(&mut self, states: PyReadonlyArray2<'_, f64>) -> PyResult<()> {
        let n = self.models.len();
        if states.shape() != [n, 12] {
            return Err(PyValueError::new_err(format!(
                "states must have shape ({n}, 12), got {:?}",
                states.shape()
            )));
        }
        let starts: Vec<State> = states
            .as_slice()?
            .chunks_exact(12)
            .map(state_of)
            .collect::<PyResult<_>>()?;
        for (m, s) in self.models.iter_mut().zip(&starts) {
            m.reset(s);
        }
        self.ended = None;
        Ok(())
    }
}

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

/// Runs a scenario (a built-in name or a path) and returns, per model, its CSV columns as
/// numpy arrays (`t`, `x`, ..., `delta4`, and the optional columns).
#[pyfunction]
#[pyo3(signature = (name_or_path, models=None, dt_s=None, duration_s=None, sample_s=None, airframe=None))]
fn run_scenario<'py>(
    py: Python<'py>,
    name_or_path: &str,
    models: Option<Vec<String>>,
    dt_s: Option<f64>,
    duration_s: Option<f64>,
    sample_s: Option<f64>,
    airframe: Option<PathBuf>,
) -> PyResult<Bound<'py, PyDict>> {
    let models = models
        .map(|m| m.iter().map(|k| kind_of(k)).collect::<PyResult<Vec<_>>>())
        .transpose()?;
    let overrides = Overrides {
        models,
        airframe,
        dt_s,
        duration_s,
        sample_s,
        ..Overrides::default()
    };
    let scenario = match Scenario::builtin(name_or_path, &overrides) {
        Some(s) => s,
        None => {
            let path = PathBuf::from(name_or_path);
            if !path.exists() {
                return Err(PyFileNotFoundError::new_err(format!(
                    "no built-in scenario or file named '{name_or_path}'; built-in: {}",
                    Scenario::builtin_names().join(", ")
                )));
            }
            Scenario::load_with(&path, &overrides)
        }
    }
    .map_err(scenario_err)?;
    let outcome = py.detach(|| scenario.simulate()).map_err(scenario_err)?;
    let columns = outcome.csv_columns();
    let header = columns.header();
    let out = PyDict::new(py);
    for t in &outcome.trajectories {
        let mut cols: Vec<Vec<f64>> = vec![Vec::new(); header.len() - 1];
        for s in &t.samples {
            for (c, v) in cols.iter_mut().zip(columns.values(s)) {
                c.push(v);
            }
        }
        let d = PyDict::new(py);
        for (name, c) in header[1..].iter().zip(cols) {
            d.set_item(*name, PyArray1::from_vec(py, c))?;
        }
        out.set_item(t.model.name(), d)?;
    }
    Ok(out)
}

/// The Rust part of the `quadsim` package.
#[pymodule]
fn _quadsim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyAirframe>()?;
    m.add_class::<PyModel>()?;
    m.add_class::<PyBatchModel>()?;
    m.add_class::<PyPid>()?;
    m.add_class::<hover::PyHoverConfig>()?;
    m.add_class::<hover::HoverCore>()?;
    m.add_class::<hover::HoverBatch>()?;
    m.add_function(wrap_pyfunction!(linearize, m)?)?;
    m.add_function(wrap_pyfunction!(run_scenario, m)?)?;
    m.add("QuadsimError", m.py().get_type::<QuadsimError>())?;
    m.add("AirframeInvalid", m.py().get_type::<AirframeInvalid>())?;
    m.add("ScenarioInvalid", m.py().get_type::<ScenarioInvalid>())?;
    m.add("StepError", m.py().get_type::<StepError>())?;
    Ok(())
}
