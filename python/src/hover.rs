//! The Gymnasium environments' binding: `quadsim.gym.HoverEnv` and `HoverVectorEnv` wrap the
//! core library's HoverAviary task ([`quadsim::tasks::HoverTask`]), one call per environment
//! step, and N of them in parallel with auto-reset. The task itself (actions, observation,
//! reward, termination) lives and is tested in the core library.

use crate::airframe::PyAirframe;
use crate::errors::{airframe_err, StepError};
use crate::model::{kind_of, pool_of};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods, ToPyArray,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use quadsim::models::ModelKind;
use quadsim::tasks::{HoverBatchTask, HoverConfig, HoverError, HoverStep, HoverTask, Physics};
use rayon::prelude::*;

/// A vector step's arrays: observations (n, obs_size), rewards, terminated, truncated (n,).
type StepArrays<'py> = (
    Bound<'py, PyArray2<f32>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
);

/// The largest vector environment.
const MAX_ENVS: usize = 1 << 20;

pub(crate) fn hover_err(e: HoverError) -> PyErr {
    match e {
        HoverError::Config { .. } => PyValueError::new_err(e.to_string()),
        HoverError::Airframe(a) => airframe_err(a),
        e => StepError::new_err(e.to_string()),
    }
}

/// A hover task's settings, checked once: HoverAviary's keyword arguments where they mean the
/// same (`pyb_freq`, `ctrl_freq`, `act`, the start), plus the model, airframe and ground.
#[pyclass(name = "HoverConfig", module = "quadsim", frozen)]
#[derive(Clone)]
pub struct PyHoverConfig {
    pub(crate) inner: HoverConfig,
}

#[pymethods]
impl PyHoverConfig {
    #[new]
    #[pyo3(signature = (model="rapier", airframe=None, ground=None, act="rpm", pyb_freq=240, ctrl_freq=30, initial_xyz=None, initial_rpy=None, initial_xyz_noise_m=0.0, physics=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        model: &str,
        airframe: Option<&PyAirframe>,
        ground: Option<bool>,
        act: &str,
        pyb_freq: u32,
        ctrl_freq: u32,
        initial_xyz: Option<[f64; 3]>,
        initial_rpy: Option<[f64; 3]>,
        initial_xyz_noise_m: f64,
        physics: Option<&str>,
    ) -> PyResult<Self> {
        let defaults = match airframe {
            Some(a) => HoverConfig::new(ModelKind::Rapier, a.inner.clone()),
            None => HoverConfig::hover_aviary().map_err(hover_err)?,
        };
        let inner = HoverConfig {
            model: kind_of(model)?,
            ground,
            act: act.parse().map_err(hover_err)?,
            pyb_freq_hz: pyb_freq,
            ctrl_freq_hz: ctrl_freq,
            initial_xyz_m: initial_xyz,
            initial_rpy_rad: initial_rpy,
            initial_xyz_noise_m,
            physics: physics
                .map(|p| p.parse::<Physics>())
                .transpose()
                .map_err(|problem| {
                    hover_err(HoverError::Config {
                        field: "physics",
                        problem,
                    })
                })?,
            ..defaults
        };
        inner.validate().map_err(hover_err)?;
        Ok(Self { inner })
    }

    /// The airframe flown (HoverAviary's cf2x unless one was given).
    #[getter]
    fn airframe(&self) -> PyAirframe {
        PyAirframe {
            inner: self.inner.airframe.clone(),
        }
    }

    /// The physics mode flown (gym-pybullet-drones' `Physics` name, or "quadsim").
    #[getter]
    fn physics(&self) -> &'static str {
        self.inner.physics().name()
    }

    /// The gravity flown, m/s² (9.8 in the pyb modes, as gym-pybullet-drones).
    #[getter]
    fn gravity_mps2(&self) -> f64 {
        self.inner.physics().gravity_mps2(&self.inner.airframe)
    }

    /// Length of an observation.
    #[getter]
    fn obs_size(&self) -> usize {
        self.inner.obs_size()
    }

    /// Length of an action.
    #[getter]
    fn act_size(&self) -> usize {
        self.inner.act.size()
    }
}

/// Copies the first four numbers of `action` into `a` and returns how many it has: straight
/// from a contiguous float32 or float64 array, else through `numpy.ascontiguousarray` (a
/// list, another dtype, a strided view).
fn read_action<'py>(
    py: Python<'py>,
    action: &Bound<'py, PyAny>,
    a: &mut [f64; 4],
) -> PyResult<usize> {
    if let Some(n) = copy_small::<f32>(action, a) {
        return Ok(n);
    }
    if let Some(n) = copy_small::<f64>(action, a) {
        return Ok(n);
    }
    // Anything else numpy reads as numbers: a list, another dtype, a strided view.
    let converted = py
        .import("numpy")?
        .call_method1("ascontiguousarray", (action, "float64"))?;
    copy_small::<f64>(&converted, a).ok_or_else(|| {
        StepError::new_err("numpy.ascontiguousarray gave no contiguous float64 array")
    })
}

/// When `action` is an array of `T`: its length, and its numbers in `a` if it is contiguous
/// and has at most 4 (copied with `to_vec`, no borrow taken, and only once the length is known
/// to be small); `None` when it is not an array of `T`, or is a strided one.
fn copy_small<T: numpy::Element + Copy + Into<f64>>(
    action: &Bound<'_, PyAny>,
    a: &mut [f64; 4],
) -> Option<usize> {
    let x = action.cast::<numpy::PyArrayDyn<T>>().ok()?;
    if x.len() > 4 {
        return Some(x.len());
    }
    let v = x.to_vec().ok()?;
    for (d, v) in a.iter_mut().zip(&v) {
        *d = (*v).into();
    }
    Some(v.len())
}

/// One hover environment (see the module text); `quadsim.gym.HoverEnv` wraps it.
#[pyclass(module = "quadsim")]
pub struct HoverCore {
    task: HoverTask,
}

#[pymethods]
impl HoverCore {
    #[new]
    fn new(config: &PyHoverConfig) -> PyResult<Self> {
        Ok(Self {
            task: HoverTask::new(&config.inner).map_err(hover_err)?,
        })
    }

    /// Length of an observation.
    #[getter]
    fn obs_size(&self) -> usize {
        self.task.obs_size()
    }

    /// Length of an action.
    #[getter]
    fn act_size(&self) -> usize {
        self.task.act().size()
    }

    /// Starts a new episode (reseeding the start's noise when `seed` is given).
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(&mut self, py: Python<'py>, seed: Option<u64>) -> Bound<'py, PyArray1<f32>> {
        self.task.reset(seed).to_pyarray(py)
    }

    /// One environment step: `(obs, reward, terminated, truncated)`.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<(Bound<'py, PyArray1<f32>>, f64, bool, bool)> {
        let out = self.task.step(action.as_slice()?).map_err(hover_err)?;
        Ok((
            out.observation.to_pyarray(py),
            out.reward,
            out.terminated,
            out.truncated,
        ))
    }

    /// Gymnasium's step in one call: `action` any float32 or float64 array of `act_size`
    /// numbers; returns `(obs (1, obs_size), reward, terminated, truncated, {})`.
    #[allow(clippy::type_complexity)]
    fn step_env<'py>(
        &mut self,
        py: Python<'py>,
        action: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        f64,
        bool,
        bool,
        Bound<'py, pyo3::types::PyDict>,
    )> {
        let mut a = [0.0f64; 4];
        let k = self.task.act().size();
        let n = read_action(py, action, &mut a).map_err(|e| {
            StepError::new_err(format!("an action is an array of {k} numbers: {e}"))
        })?;
        if n != k {
            return Err(StepError::new_err(format!(
                "an action has {k} numbers, got {n}"
            )));
        }
        let out = self.task.step(&a[..k]).map_err(hover_err)?;
        let len = out.observation.len();
        let obs = numpy::ndarray::Array2::from_shape_vec((1, len), out.observation)
            .map_err(|e| StepError::new_err(e.to_string()))?
            .into_pyarray(py);
        Ok((
            obs,
            out.reward,
            out.terminated,
            out.truncated,
            pyo3::types::PyDict::new(py),
        ))
    }

    /// The model's state (12,), `quadsim.Model.state`'s order.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.task.state().to_vector().as_slice().to_pyarray(py)
    }
}

/// N hover environments stepped together in parallel (GIL released), each auto-reset on the
/// step after its episode ends (Gymnasium's next-step mode: that step's action is ignored, its
/// reward is 0 and its flags false).
#[pyclass(module = "quadsim")]
pub struct HoverBatch {
    /// On `rapier`: the environments' vehicles in shared worlds (`tasks` is then empty).
    shared: Option<HoverBatchTask>,
    tasks: Vec<HoverTask>,
    needs_reset: Vec<bool>,
    obs_size: usize,
    act_size: usize,
    pool: Option<rayon::ThreadPool>,
}

#[pymethods]
impl HoverBatch {
    #[new]
    #[pyo3(signature = (n, config, threads=None))]
    fn new(n: usize, config: &PyHoverConfig, threads: Option<usize>) -> PyResult<Self> {
        if n == 0 || n > MAX_ENVS {
            return Err(PyValueError::new_err(format!(
                "n must be 1 to {MAX_ENVS}, got {n}"
            )));
        }
        let pool = pool_of(threads)?;
        if config.inner.model == ModelKind::Rapier {
            return Ok(Self {
                shared: Some(HoverBatchTask::new(&config.inner, n).map_err(hover_err)?),
                tasks: Vec::new(),
                needs_reset: Vec::new(),
                obs_size: config.inner.obs_size(),
                act_size: config.inner.act.size(),
                pool,
            });
        }
        let tasks = (0..n)
            .map(|_| HoverTask::new(&config.inner))
            .collect::<Result<Vec<_>, _>>()
            .map_err(hover_err)?;
        Ok(Self {
            shared: None,
            needs_reset: vec![false; n],
            obs_size: config.inner.obs_size(),
            act_size: config.inner.act.size(),
            tasks,
            pool,
        })
    }

    /// Resets every environment, environment i seeded with `seed + i` when a seed is given.
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(
        &mut self,
        py: Python<'py>,
        seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray2<f32>>> {
        if let Some(b) = self.shared.as_mut() {
            let flat = b.reset(seed).map_err(hover_err)?;
            let n = b.len();
            return PyArray1::from_vec(py, flat).reshape([n, self.obs_size]);
        }
        let mut flat = Vec::new();
        for (i, c) in self.tasks.iter_mut().enumerate() {
            flat.extend(c.reset(seed.map(|s| s.wrapping_add(i as u64))));
        }
        self.needs_reset.iter_mut().for_each(|r| *r = false);
        let n = self.tasks.len();
        PyArray1::from_vec(py, flat).reshape([n, self.obs_size])
    }

    /// One step of every environment from `actions` ((n, act_size)): `(obs (n, obs_size),
    /// rewards (n,), terminated (n,), truncated (n,))`. Every action is checked before any
    /// environment steps.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<StepArrays<'py>> {
        let n = self
            .shared
            .as_ref()
            .map_or(self.tasks.len(), HoverBatchTask::len);
        if actions.shape() != [n, self.act_size] {
            return Err(StepError::new_err(format!(
                "actions must have shape ({n}, {}), got {:?}",
                self.act_size,
                actions.shape()
            )));
        }
        let flat = actions.as_slice()?;
        if let Some(b) = self.shared.as_mut() {
            let pool = &self.pool;
            let results = py
                .detach(|| match pool {
                    Some(p) => p.install(|| b.step(flat)),
                    None => b.step(flat),
                })
                .map_err(|(i, e)| StepError::new_err(format!("env {i}: {e}")))?;
            return self.outputs(py, n, results);
        }
        for (i, a) in flat.chunks_exact(self.act_size).enumerate() {
            self.tasks[0]
                .check_action(a)
                .map_err(|e| StepError::new_err(format!("env {i}: {e}")))?;
        }
        let k = self.act_size;
        let tasks = &mut self.tasks;
        let needs = &mut self.needs_reset;
        let pool = &self.pool;
        let results: Vec<Result<HoverStep, HoverError>> = py.detach(|| {
            let mut work = || {
                tasks
                    .par_iter_mut()
                    .zip(needs.par_iter_mut())
                    .zip(flat.par_chunks_exact(k))
                    .map(|((c, need), a)| {
                        if *need {
                            *need = false;
                            return Ok(HoverStep {
                                observation: c.reset(None),
                                reward: 0.0,
                                terminated: false,
                                truncated: false,
                            });
                        }
                        let out = c.step(a)?;
                        *need = out.terminated || out.truncated;
                        Ok(out)
                    })
                    .collect()
            };
            match pool {
                Some(p) => p.install(work),
                None => work(),
            }
        });
        self.outputs(py, n, results)
    }

    /// Every environment's model state, (n, 12).
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mut flat = Vec::new();
        if let Some(b) = &self.shared {
            for i in 0..b.len() {
                flat.extend_from_slice(b.state(i).unwrap_or_default().to_vector().as_slice());
            }
            return PyArray1::from_vec(py, flat).reshape([b.len(), 12]);
        }
        for c in &self.tasks {
            flat.extend_from_slice(c.state().to_vector().as_slice());
        }
        PyArray1::from_vec(py, flat).reshape([self.tasks.len(), 12])
    }

    #[getter]
    fn obs_size(&self) -> usize {
        self.obs_size
    }

    #[getter]
    fn act_size(&self) -> usize {
        self.act_size
    }
}

impl HoverBatch {
    /// The step's arrays from every environment's result: `(obs (n, obs_size), rewards (n,),
    /// terminated (n,), truncated (n,))`, or the first environment's error.
    fn outputs<'py>(
        &self,
        py: Python<'py>,
        n: usize,
        results: Vec<Result<HoverStep, HoverError>>,
    ) -> PyResult<StepArrays<'py>> {
        let mut obs = Vec::new();
        let mut rewards = Vec::new();
        let mut term = Vec::new();
        let mut trunc = Vec::new();
        for (i, r) in results.into_iter().enumerate() {
            let r = r.map_err(|e| StepError::new_err(format!("env {i}: {e}")))?;
            obs.extend(r.observation);
            rewards.push(r.reward);
            term.push(r.terminated);
            trunc.push(r.truncated);
        }
        Ok((
            PyArray1::from_vec(py, obs).reshape([n, self.obs_size])?,
            PyArray1::from_vec(py, rewards),
            PyArray1::from_vec(py, term),
            PyArray1::from_vec(py, trunc),
        ))
    }
}
