//! The stepping core of `quadsim.gym.HoverEnv`: gym-pybullet-drones' `HoverAviary` task
//! (`envs/HoverAviary.py` and `envs/BaseRLAviary.py`) on a quadsim model, one environment
//! step (several physics steps) per call, and N of them in parallel with auto-reset.
//!
//! As HoverAviary: the observation is `[x y z, roll pitch yaw, vx vy vz (earth), wx wy wz
//! (earth)]` followed by the last `ctrl_freq // 2` actions; `rpm` actions `a ∈ [-1, 1]⁴` mean
//! `rpm = hover_rpm (1 + 0.05 a)`, i.e. throttle `δ = δ_hover (1 + 0.05 a)²` (thrust `kf rpm²`,
//! full throttle at `max_rpm`); `one_d_rpm` the same on all four rotors; the reward is
//! `max(0, 2 - |p_target - p|⁴)`, terminated within 1e-4 m of the target (0, 0, 1), truncated
//! beyond |x|, |y| > 1.5 m, z > 2 m, |roll|, |pitch| > 0.4 rad or after 8 s. quadsim's own
//! `throttle` actions are the four throttles in [0, 1]; a model without a ground is also
//! truncated when its collision geometry reaches z = 0.

use crate::{check_dt, kind_of, options_for, pool_of, state_of, PyAirframe, StepError};
use numpy::{
    IntoPyArray, PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2,
    PyUntypedArrayMethods, ToPyArray,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use quadsim::airframe::{Airframe, Throttles};
use quadsim::frames::{idx, State};
use quadsim::models::{build_with, CollisionGeometry, Model, ModelKind};
use quadsim::nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::collections::VecDeque;

/// The target of HoverAviary, m.
const TARGET_M: [f64; 3] = [0.0, 0.0, 1.0];
/// HoverAviary's episode, s.
const EPISODE_S: f64 = 8.0;
/// The largest vector environment.
const MAX_ENVS: usize = 1 << 20;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Act {
    Rpm,
    OneDRpm,
    Throttle,
}

impl Act {
    fn parse(s: &str) -> PyResult<Self> {
        match s {
            "rpm" => Ok(Act::Rpm),
            "one_d_rpm" => Ok(Act::OneDRpm),
            "throttle" => Ok(Act::Throttle),
            _ => Err(PyValueError::new_err(format!(
                "unknown act '{s}'; known: rpm, one_d_rpm, throttle"
            ))),
        }
    }
    fn size(&self) -> usize {
        match self {
            Act::OneDRpm => 1,
            _ => 4,
        }
    }
}

/// One environment, as the Rust side keeps it.
struct Core {
    model: Box<dyn Model>,
    geometry: CollisionGeometry,
    has_ground: bool,
    act: Act,
    trim: Throttles,
    dt_s: f64,
    physics_per_step: u64,
    buffer: VecDeque<[f64; 4]>,
    buffer_len: usize,
    step_counter: u64,
    pyb_freq: f64,
    start: State,
    noise_m: f64,
    rng: ChaCha8Rng,
    done: bool,
}

/// What a step gives: observation, reward, terminated, truncated.
type Outcome = (Vec<f32>, f64, bool, bool);

impl Core {
    fn throttles_of(&self, a: &[f64]) -> Throttles {
        match self.act {
            Act::Rpm => std::array::from_fn(|i| self.trim[i] * (1.0 + 0.05 * a[i]).powi(2)),
            Act::OneDRpm => std::array::from_fn(|i| self.trim[i] * (1.0 + 0.05 * a[0]).powi(2)),
            Act::Throttle => [a[0], a[1], a[2], a[3]],
        }
    }

    fn observation(&self) -> Vec<f32> {
        let s = self.model.state();
        // The state vector's order, with velocity and rates turned into the earth frame.
        let r = s.attitude.r_earth_body();
        let mut kinematic = s.to_vector();
        kinematic
            .fixed_rows_mut::<3>(idx::U)
            .copy_from(&(r * s.velocity_body_mps));
        kinematic
            .fixed_rows_mut::<3>(idx::P)
            .copy_from(&(r * s.rates_body_radps));
        let k = self.act.size();
        let mut obs = vec![0.0f32; 12 + self.buffer.len() * k];
        for (o, x) in obs.iter_mut().zip(kinematic.iter()) {
            *o = *x as f32;
        }
        for (chunk, b) in obs[12..].chunks_exact_mut(k).zip(&self.buffer) {
            for (o, x) in chunk.iter_mut().zip(b) {
                *o = *x as f32;
            }
        }
        obs
    }

    fn reset(&mut self, seed: Option<u64>) -> Vec<f32> {
        if let Some(seed) = seed {
            self.rng = ChaCha8Rng::seed_from_u64(seed);
        }
        let mut start = self.start;
        if self.noise_m > 0.0 {
            for c in start.position_earth_m.iter_mut() {
                *c += self.rng.random_range(-self.noise_m..=self.noise_m);
            }
        }
        self.model.reset(&start);
        self.buffer = std::iter::repeat_n([0.0; 4], self.buffer_len).collect();
        self.step_counter = 0;
        self.done = false;
        self.observation()
    }

    fn step(&mut self, a: &[f64]) -> Result<Outcome, String> {
        if self.done {
            return Err(
                "the episode has ended (terminated or truncated): call reset() first".into(),
            );
        }
        let throttles = self.throttles_of(a);
        let mut entry = [0.0; 4];
        entry[..a.len()].copy_from_slice(a);
        self.buffer.push_back(entry);
        while self.buffer.len() > self.buffer_len {
            self.buffer.pop_front();
        }
        let t0 = self.step_counter as f64 * self.dt_s;
        self.model
            .step_n(t0, &throttles, self.dt_s, self.physics_per_step);
        let s = self.model.state();
        if !s.is_finite() {
            self.done = true;
            return Err("the model's state is no longer finite".into());
        }
        let p = s.position_earth_m;
        let dist = (Vector3::from(TARGET_M) - p).norm();
        let reward = (2.0 - dist.powi(4)).max(0.0);
        let terminated = dist < 1e-4;
        let a_ = s.attitude;
        let below = !self.has_ground && self.geometry.reaches_ground(&s);
        let truncated = p.x.abs() > 1.5
            || p.y.abs() > 1.5
            || p.z > 2.0
            || a_.roll_rad.abs() > 0.4
            || a_.pitch_rad.abs() > 0.4
            || below
            || self.step_counter as f64 / self.pyb_freq > EPISODE_S;
        self.step_counter += self.physics_per_step;
        self.done = terminated || truncated;
        Ok((self.observation(), reward, terminated, truncated))
    }
}

/// The checked settings of a hover environment.
struct Settings {
    kind: ModelKind,
    airframe: Airframe,
    ground: bool,
    act: Act,
    pyb_freq: u32,
    ctrl_freq: u32,
    start: State,
    noise_m: f64,
}

impl Settings {
    #[allow(clippy::too_many_arguments)]
    fn new(
        kind: &str,
        airframe: &PyAirframe,
        ground: Option<bool>,
        act: &str,
        pyb_freq: u32,
        ctrl_freq: u32,
        initial_xyz: Option<[f64; 3]>,
        initial_rpy: Option<[f64; 3]>,
        initial_xyz_noise_m: f64,
    ) -> PyResult<Self> {
        let kind = kind_of(kind)?;
        let act = Act::parse(act)?;
        if ctrl_freq == 0
            || pyb_freq == 0
            || !pyb_freq.is_multiple_of(ctrl_freq)
            || pyb_freq > 100_000
        {
            return Err(PyValueError::new_err(format!(
                "pyb_freq ({pyb_freq}) must be a multiple of ctrl_freq ({ctrl_freq}), both > 0, pyb_freq at most 100000"
            )));
        }
        if !(initial_xyz_noise_m.is_finite() && (0.0..=1.0).contains(&initial_xyz_noise_m)) {
            return Err(PyValueError::new_err(format!(
                "initial_xyz_noise_m must be in [0, 1] m, got {initial_xyz_noise_m}"
            )));
        }
        let af = airframe.inner.clone();
        let trim = af.hover_trim();
        if trim
            .iter()
            .any(|d| !(d.is_finite() && (0.0..=1.0).contains(d)))
        {
            return Err(PyValueError::new_err(format!(
                "airframe {} cannot hover (trim {trim:?})",
                af.name
            )));
        }
        // HoverAviary's start: the collision geometry's bottom 0.1 m above the ground, level.
        let geometry = CollisionGeometry::new(&af);
        let rest = geometry
            .lowest_point_m(&State::at_rest(Vector3::zeros()))
            .unwrap_or(0.0);
        let xyz = initial_xyz.unwrap_or([0.0, 0.0, 0.1 - rest]);
        let rpy = initial_rpy.unwrap_or([0.0; 3]);
        let start = state_of(&[
            xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        ])?;
        Ok(Self {
            kind,
            ground: ground.unwrap_or(kind == ModelKind::Rapier),
            airframe: af,
            act,
            pyb_freq,
            ctrl_freq,
            start,
            noise_m: initial_xyz_noise_m,
        })
    }

    fn core(&self) -> PyResult<Core> {
        let options = options_for(self.kind, self.ground)?;
        let model = build_with(self.kind, &self.airframe, &self.start, options);
        let buffer_len = (self.ctrl_freq / 2) as usize;
        let dt_s = 1.0 / f64::from(self.pyb_freq);
        check_dt(dt_s)?;
        Ok(Core {
            model,
            geometry: CollisionGeometry::new(&self.airframe),
            has_ground: self.ground,
            act: self.act,
            trim: self.airframe.hover_trim(),
            dt_s,
            physics_per_step: u64::from(self.pyb_freq / self.ctrl_freq),
            buffer: std::iter::repeat_n([0.0; 4], buffer_len).collect(),
            buffer_len,
            step_counter: 0,
            pyb_freq: f64::from(self.pyb_freq),
            start: self.start,
            noise_m: self.noise_m,
            rng: ChaCha8Rng::seed_from_u64(0),
            done: false,
        })
    }
}

/// Checks an action of `k` numbers against the action space.
fn check_action(act: Act, a: &[f64]) -> Result<(), String> {
    let k = act.size();
    if a.len() != k {
        return Err(format!("an action has {k} numbers, got {}", a.len()));
    }
    let (lo, hi) = match act {
        Act::Throttle => (0.0, 1.0),
        _ => (-1.0, 1.0),
    };
    if a.iter().any(|v| !(v.is_finite() && (lo..=hi).contains(v))) {
        return Err(format!(
            "each action number must be finite and in [{lo}, {hi}], got {a:?}"
        ));
    }
    Ok(())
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

/// One hover environment's core (see the module text); `quadsim.gym.HoverEnv` wraps it.
#[pyclass(module = "quadsim")]
pub struct HoverCore {
    core: Core,
}

#[pymethods]
impl HoverCore {
    #[new]
    #[pyo3(signature = (kind, airframe, ground=None, act="rpm", pyb_freq=240, ctrl_freq=30, initial_xyz=None, initial_rpy=None, initial_xyz_noise_m=0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        kind: &str,
        airframe: &PyAirframe,
        ground: Option<bool>,
        act: &str,
        pyb_freq: u32,
        ctrl_freq: u32,
        initial_xyz: Option<[f64; 3]>,
        initial_rpy: Option<[f64; 3]>,
        initial_xyz_noise_m: f64,
    ) -> PyResult<Self> {
        let s = Settings::new(
            kind,
            airframe,
            ground,
            act,
            pyb_freq,
            ctrl_freq,
            initial_xyz,
            initial_rpy,
            initial_xyz_noise_m,
        )?;
        Ok(Self { core: s.core()? })
    }

    /// Length of an observation.
    #[getter]
    fn obs_size(&self) -> usize {
        12 + self.core.buffer_len * self.core.act.size()
    }

    /// Length of an action.
    #[getter]
    fn act_size(&self) -> usize {
        self.core.act.size()
    }

    /// Starts a new episode (reseeding the start's noise when `seed` is given).
    #[pyo3(signature = (seed=None))]
    fn reset<'py>(&mut self, py: Python<'py>, seed: Option<u64>) -> Bound<'py, PyArray1<f32>> {
        self.core.reset(seed).to_pyarray(py)
    }

    /// One environment step: `(obs, reward, terminated, truncated)`.
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        action: PyReadonlyArray1<'_, f64>,
    ) -> PyResult<(Bound<'py, PyArray1<f32>>, f64, bool, bool)> {
        let a = action.as_slice()?;
        check_action(self.core.act, a).map_err(StepError::new_err)?;
        let (obs, r, term, trunc) = self.core.step(a).map_err(StepError::new_err)?;
        Ok((obs.to_pyarray(py), r, term, trunc))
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
        let k = self.core.act.size();
        let n = read_action(py, action, &mut a).map_err(|e| {
            StepError::new_err(format!("an action is an array of {k} numbers: {e}"))
        })?;
        if n != k {
            return Err(StepError::new_err(format!(
                "an action has {k} numbers, got {n}"
            )));
        }
        check_action(self.core.act, &a[..k]).map_err(StepError::new_err)?;
        let (obs, r, term, trunc) = self.core.step(&a[..k]).map_err(StepError::new_err)?;
        let len = obs.len();
        let obs = numpy::ndarray::Array2::from_shape_vec((1, len), obs)
            .map_err(|e| StepError::new_err(e.to_string()))?
            .into_pyarray(py);
        Ok((obs, r, term, trunc, pyo3::types::PyDict::new(py)))
    }

    /// The model's state (12,), `quadsim.Model.state`'s order.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.core
            .model
            .state()
            .to_vector()
            .as_slice()
            .to_pyarray(py)
    }
}

/// N hover environments stepped together in parallel (GIL released), each auto-reset on the
/// step after its episode ends (Gymnasium's next-step mode: that step's action is ignored, its
/// reward is 0 and its flags false).
#[pyclass(module = "quadsim")]
pub struct HoverBatch {
    cores: Vec<Core>,
    needs_reset: Vec<bool>,
    obs_size: usize,
    act_size: usize,
    pool: Option<rayon::ThreadPool>,
}

#[pymethods]
impl HoverBatch {
    #[new]
    #[pyo3(signature = (n, kind, airframe, ground=None, act="rpm", pyb_freq=240, ctrl_freq=30, initial_xyz=None, initial_rpy=None, initial_xyz_noise_m=0.0, threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        n: usize,
        kind: &str,
        airframe: &PyAirframe,
        ground: Option<bool>,
        act: &str,
        pyb_freq: u32,
        ctrl_freq: u32,
        initial_xyz: Option<[f64; 3]>,
        initial_rpy: Option<[f64; 3]>,
        initial_xyz_noise_m: f64,
        threads: Option<usize>,
    ) -> PyResult<Self> {
        if n == 0 || n > MAX_ENVS {
            return Err(PyValueError::new_err(format!(
                "n must be 1 to {MAX_ENVS}, got {n}"
            )));
        }
        let s = Settings::new(
            kind,
            airframe,
            ground,
            act,
            pyb_freq,
            ctrl_freq,
            initial_xyz,
            initial_rpy,
            initial_xyz_noise_m,
        )?;
        let cores = (0..n).map(|_| s.core()).collect::<PyResult<Vec<_>>>()?;
        let pool = pool_of(threads)?;
        let obs_size = 12 + cores[0].buffer_len * cores[0].act.size();
        let act_size = cores[0].act.size();
        Ok(Self {
            needs_reset: vec![false; n],
            cores,
            obs_size,
            act_size,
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
        let mut flat = Vec::new();
        for (i, c) in self.cores.iter_mut().enumerate() {
            flat.extend(c.reset(seed.map(|s| s.wrapping_add(i as u64))));
        }
        self.needs_reset.iter_mut().for_each(|r| *r = false);
        let n = self.cores.len();
        PyArray1::from_vec(py, flat).reshape([n, self.obs_size])
    }

    /// One step of every environment from `actions` ((n, act_size)): `(obs (n, obs_size),
    /// rewards (n,), terminated (n,), truncated (n,))`.
    #[allow(clippy::type_complexity)]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'_, f64>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<bool>>,
    )> {
        let n = self.cores.len();
        if actions.shape() != [n, self.act_size] {
            return Err(StepError::new_err(format!(
                "actions must have shape ({n}, {}), got {:?}",
                self.act_size,
                actions.shape()
            )));
        }
        let flat = actions.as_slice()?;
        let act = self.cores[0].act;
        for (i, a) in flat.chunks_exact(self.act_size).enumerate() {
            check_action(act, a).map_err(|e| StepError::new_err(format!("env {i}: {e}")))?;
        }
        let k = self.act_size;
        let cores = &mut self.cores;
        let needs = &mut self.needs_reset;
        let pool = &self.pool;
        let results: Vec<Result<Outcome, String>> = py.detach(|| {
            let mut work = || {
                cores
                    .par_iter_mut()
                    .zip(needs.par_iter_mut())
                    .zip(flat.par_chunks_exact(k))
                    .map(|((c, need), a)| {
                        if *need {
                            *need = false;
                            return Ok((c.reset(None), 0.0, false, false));
                        }
                        let out = c.step(a)?;
                        *need = out.2 || out.3;
                        Ok(out)
                    })
                    .collect()
            };
            match pool {
                Some(p) => p.install(work),
                None => work(),
            }
        });
        let mut obs = Vec::new();
        let mut rewards = Vec::new();
        let mut term = Vec::new();
        let mut trunc = Vec::new();
        for (i, r) in results.into_iter().enumerate() {
            let (o, rw, te, tr) = r.map_err(|e| StepError::new_err(format!("env {i}: {e}")))?;
            obs.extend(o);
            rewards.push(rw);
            term.push(te);
            trunc.push(tr);
        }
        Ok((
            PyArray1::from_vec(py, obs).reshape([n, self.obs_size])?,
            PyArray1::from_vec(py, rewards),
            PyArray1::from_vec(py, term),
            PyArray1::from_vec(py, trunc),
        ))
    }

    /// Every environment's model state, (n, 12).
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mut flat = Vec::new();
        for c in &self.cores {
            flat.extend_from_slice(c.model.state().to_vector().as_slice());
        }
        PyArray1::from_vec(py, flat).reshape([self.cores.len(), 12])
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
