//! `quadsim.Model` (one model, stepped through the library's `Simulator`) and
//! `quadsim.BatchModel` (N models stepped in parallel), with the argument checks they share.

use crate::airframe::PyAirframe;
use crate::errors::StepError;
use numpy::{
    PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2, PyUntypedArrayMethods,
    ToPyArray,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use quadsim::airframe::Throttles;
use quadsim::frames::{EulerZyx, State, StateVector};
use quadsim::models::{build, GroundOptions, ModelKind, ModelOptions, RapierOptions};
use quadsim::nalgebra::Vector3;
use quadsim::sim::{RunError, Simulator};
use rayon::prelude::*;

/// The largest batch: 2^24 vehicles (2 GiB of state), so that a typo cannot exhaust memory.
const MAX_BATCH: usize = 1 << 24;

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
    if !quadsim::airframe::throttles_in_range(d) {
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
    Ok(RapierOptions::default().with(|o| o.ground = ground.then(GroundOptions::default)))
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

/// One model of one airframe, stepped from Python through the library's [`Simulator`]: its
/// clock (steps × dt), its finite-throttle and finite-state checks.
#[pyclass(name = "Model", module = "quadsim")]
pub struct PyModel {
    sim: Simulator,
    ended: Option<String>,
}

impl PyModel {
    fn step_inner(&mut self, throttles: &Throttles, dt: f64) -> PyResult<()> {
        if let Some(why) = &self.ended {
            return Err(StepError::new_err(format!(
                "the {} model ended ({why}): call reset(state) before stepping again",
                self.sim.kind()
            )));
        }
        // Any dt before an episode's first step; the same one after it.
        self.sim
            .set_dt_s(dt)
            .map_err(|e| StepError::new_err(e.to_string()))?;
        self.sim.step(throttles).map_err(|e| {
            let why = e.to_string();
            self.ended = Some(why.clone());
            StepError::new_err(why)
        })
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
        let rapier = options_for(kind, ground)?;
        let model = build(
            kind,
            &airframe.inner,
            &start,
            &ModelOptions::default().with(|o| o.rapier = rapier),
        );
        // The step is the first call's dt ([`Simulator::set_dt_s`]); 1 ms until then.
        let sim = Simulator::new(model, 0.001).map_err(|e| StepError::new_err(e.to_string()))?;
        Ok(Self { sim, ended: None })
    }

    /// Starts again from `state` (12 numbers) at t = 0.
    fn reset(&mut self, state: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let s = state_of(state.as_slice()?)?;
        self.sim.reset(&s);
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
        self.sim.state().to_vector().as_slice().to_pyarray(py)
    }

    /// Centre of mass, earth frame, m.
    #[getter]
    fn position_earth_m(&self) -> [f64; 3] {
        let p = self.sim.state().position_earth_m;
        [p.x, p.y, p.z]
    }

    /// Roll, pitch, yaw (Z-Y-X), rad.
    #[getter]
    fn attitude_rad(&self) -> [f64; 3] {
        let a: EulerZyx = self.sim.state().attitude;
        [a.roll_rad, a.pitch_rad, a.yaw_rad]
    }

    /// Velocity, body axes, m/s.
    #[getter]
    fn velocity_body_mps(&self) -> [f64; 3] {
        let v = self.sim.state().velocity_body_mps;
        [v.x, v.y, v.z]
    }

    /// Angular velocity, body axes, rad/s.
    #[getter]
    fn rates_body_radps(&self) -> [f64; 3] {
        let w = self.sim.state().rates_body_radps;
        [w.x, w.y, w.z]
    }

    /// Time since the start or the last reset, s.
    #[getter]
    fn t(&self) -> f64 {
        self.sim.t_s()
    }

    /// Which model this is.
    #[getter]
    fn kind(&self) -> &'static str {
        self.sim.kind().name()
    }

    fn __repr__(&self) -> String {
        format!(
            "Model(kind={:?}, t={})",
            self.sim.kind().name(),
            self.sim.t_s()
        )
    }
}

/// N models of one airframe stepped in one call, in parallel, with the GIL released; each
/// through the library's [`Simulator`], as [`PyModel`] is: its clock and its checks.
#[pyclass(name = "BatchModel", module = "quadsim")]
pub struct PyBatchModel {
    sims: Vec<Simulator>,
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
        let sims = starts
            .iter()
            .map(|s| {
                let model = build(
                    kind,
                    &airframe.inner,
                    s,
                    &ModelOptions::default().with(|o| o.rapier = options),
                );
                // The step is the first call's dt, as for `Model`; 1 ms until then.
                Simulator::new(model, 0.001).map_err(|e| StepError::new_err(e.to_string()))
            })
            .collect::<PyResult<_>>()?;
        Ok(Self {
            sims,
            kind,
            pool,
            ended: None,
        })
    }

    /// How many vehicles.
    fn __len__(&self) -> usize {
        self.sims.len()
    }

    /// Advances every vehicle by `dt` (s: any before the first step after a start or a reset,
    /// the same one after it) with its row of `throttles` ((n, 4), in [0, 1]).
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
        let n = self.sims.len();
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
        let sims = &mut self.sims;
        let pool = &self.pool;
        // The first vehicle (by index) that could not step, whatever the thread count.
        let bad = py.detach(|| {
            let mut work = || {
                sims.par_iter_mut()
                    .zip(rows.par_iter())
                    .enumerate()
                    .filter_map(|(i, (sim, d))| {
                        sim.set_dt_s(dt)
                            .and_then(|()| sim.step(d))
                            .err()
                            .map(|e| (i, e))
                    })
                    .min_by_key(|(i, _)| *i)
            };
            match pool {
                Some(p) => p.install(work),
                None => work(),
            }
        });
        if let Some((i, e)) = bad {
            let why = match e {
                RunError::Diverged { .. } => format!("vehicle {i}'s state is no longer finite"),
                e => format!("vehicle {i}: {e}"),
            };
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
        for sim in &self.sims {
            flat.extend_from_slice(sim.state().to_vector().as_slice());
        }
        let n = self.sims.len();
        numpy::PyArray1::from_vec(py, flat)
            .reshape([n, 12])
            .unwrap_or_else(|_| PyArray2::zeros(py, [n, 12], false))
    }

    /// Starts every vehicle again from its row of `states` ((n, 12)).
    fn reset(&mut self, states: PyReadonlyArray2<'_, f64>) -> PyResult<()> {
        let n = self.sims.len();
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
        for (sim, s) in self.sims.iter_mut().zip(&starts) {
            sim.reset(s);
        }
        self.ended = None;
        Ok(())
    }
}
