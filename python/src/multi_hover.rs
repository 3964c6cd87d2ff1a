//! The multi-drone environment's binding: `quadsim.gym.MultiHoverEnv` wraps the core
//! library's MultiHoverAviary task ([`quadsim::tasks::MultiHoverTask`]), one call per
//! environment step. The task itself lives and is tested in the core library.

use crate::errors::StepError;
use crate::hover::{hover_err, PyHoverConfig};
use numpy::{IntoPyArray, PyArray2, PyArrayMethods};
use pyo3::prelude::*;
use quadsim::tasks::{MultiHoverConfig, MultiHoverTask};

/// One multi-drone hover environment (see the module text).
#[pyclass(module = "quadsim")]
pub struct MultiHoverCore {
    task: MultiHoverTask,
}

/// `flat` as an array of `n` rows.
fn rows<'py, T: numpy::Element>(
    py: Python<'py>,
    n: usize,
    flat: Vec<T>,
) -> PyResult<Bound<'py, PyArray2<T>>> {
    let k = flat.len() / n.max(1);
    Ok(numpy::ndarray::Array2::from_shape_vec((n, k), flat)
        .map_err(|e| StepError::new_err(e.to_string()))?
        .into_pyarray(py))
}

#[pymethods]
impl MultiHoverCore {
    /// `config`'s settings for `num_drones` drones starting at `initial_xyzs` (an (N, 3)
    /// list; default MultiHoverAviary's).
    #[new]
    #[pyo3(signature = (config, num_drones=2, initial_xyzs=None))]
    fn new(
        config: &PyHoverConfig,
        num_drones: usize,
        initial_xyzs: Option<Vec<[f64; 3]>>,
    ) -> PyResult<Self> {
        let config = MultiHoverConfig {
            hover: config.inner.clone(),
            num_drones,
            initial_xyzs_m: initial_xyzs,
        };
        Ok(Self {
            task: MultiHoverTask::new(&config).map_err(hover_err)?,
        })
    }

    /// How many drones.
    #[getter]
    fn num_drones(&self) -> usize {
        self.task.num_drones()
    }

    /// Length of one drone's observation.
    #[getter]
    fn obs_size(&self) -> usize {
        self.task.obs_size()
    }

    /// Length of one drone's action.
    #[getter]
    fn act_size(&self) -> usize {
        self.task.act().size()
    }

    /// Starts a new episode: the observations, (num_drones, obs_size).
    fn reset<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f32>>> {
        let obs = self.task.reset().map_err(hover_err)?;
        rows(py, self.task.num_drones(), obs)
    }

    /// Gymnasium's step in one call: `actions` any (num_drones, act_size) array (float32 or
    /// float64 read as they are, anything else through `numpy.ascontiguousarray`); returns
    /// `(obs, reward, terminated, truncated, {})`.
    #[allow(clippy::type_complexity)]
    fn step_env<'py>(
        &mut self,
        py: Python<'py>,
        actions: &Bound<'py, PyAny>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f32>>,
        f64,
        bool,
        bool,
        Bound<'py, pyo3::types::PyDict>,
    )> {
        let (n, k) = (self.task.num_drones(), self.task.act().size());
        let f32s = actions
            .cast::<numpy::PyArrayDyn<f32>>()
            .ok()
            .and_then(|x| x.to_vec().ok());
        let f64s = actions
            .cast::<numpy::PyArrayDyn<f64>>()
            .ok()
            .and_then(|x| x.to_vec().ok());
        let a: Vec<f64> = if let Some(v) = f32s {
            v.into_iter().map(f64::from).collect()
        } else if let Some(v) = f64s {
            v
        } else {
            let converted = py
                .import("numpy")?
                .call_method1("ascontiguousarray", (actions, "float64"))?;
            converted
                .cast::<numpy::PyArrayDyn<f64>>()
                .map_err(|e| StepError::new_err(e.to_string()))?
                .to_vec()
                .map_err(|e| StepError::new_err(e.to_string()))?
        };
        if a.len() != n * k {
            return Err(StepError::new_err(format!(
                "actions must be {n} x {k} numbers, got {}",
                a.len()
            )));
        }
        let out = self.task.step(&a).map_err(hover_err)?;
        Ok((
            rows(py, n, out.observation)?,
            out.reward,
            out.terminated,
            out.truncated,
            pyo3::types::PyDict::new(py),
        ))
    }

    /// The drones' states (num_drones, 12), `quadsim.Model.state`'s order.
    #[getter]
    fn states<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let states = self.task.states();
        let flat: Vec<f64> = states
            .iter()
            .flat_map(|s| s.to_vector().as_slice().to_vec())
            .collect();
        Ok(
            numpy::ndarray::Array2::from_shape_vec((states.len(), 12), flat)
                .map_err(|e| StepError::new_err(e.to_string()))?
                .into_pyarray(py),
        )
    }

    /// The drones' targets (num_drones, 3), m: each 1/(i+1) m above its start.
    #[getter]
    fn targets<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let t = self.task.targets();
        let flat: Vec<f64> = t.iter().flat_map(|p| [p.x, p.y, p.z]).collect();
        rows(py, t.len(), flat)
    }
}
