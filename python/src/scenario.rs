//! `quadsim.run_scenario`: a built-in or file scenario, its CSV columns as numpy arrays.

use crate::errors::scenario_err;
use crate::model::kind_of;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use quadsim::models::ModelKind;
use quadsim::report::CsvColumns;
use quadsim::scenario::{Hooks, Overrides, Scenario, WorldSink};
use quadsim::sim::{RunError, Sample};
use std::path::{Path, PathBuf};

/// Runs a scenario (a built-in name or a path) and returns, per model, its CSV columns as
/// numpy arrays (`t`, `x`, ..., `delta4`, and the optional columns); for a world of
/// vehicles (`[[vehicle]]` tables), per model and vehicle.
#[pyfunction]
#[pyo3(signature = (name_or_path, models=None, dt_s=None, duration_s=None, sample_s=None, airframe=None))]
pub(crate) fn run_scenario<'py>(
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
    let scenario =
        Scenario::resolve(name_or_path, Path::new(""), &overrides).map_err(scenario_err)?;
    if scenario.world.is_some() {
        return run_world(py, &scenario);
    }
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

/// Each (model, vehicle)'s samples as CSV columns, as they come.
struct Columns {
    columns: CsvColumns,
    models: Vec<ModelKind>,
    /// Per model, per vehicle, per column.
    values: Vec<Vec<Vec<Vec<f64>>>>,
}

impl WorldSink for Columns {
    fn sample(&mut self, model: ModelKind, vehicle: usize, s: &Sample) -> Result<(), RunError> {
        if let Some(m) = self.models.iter().position(|k| *k == model) {
            if let Some(cols) = self.values[m].get_mut(vehicle) {
                for (c, v) in cols.iter_mut().zip(self.columns.values(s)) {
                    c.push(v);
                }
            }
        }
        Ok(())
    }
}

/// A world scenario: `{model: {vehicle: {column: array}}}`.
fn run_world<'py>(py: Python<'py>, scenario: &Scenario) -> PyResult<Bound<'py, PyDict>> {
    scenario.check_samples_held().map_err(scenario_err)?;
    let world = scenario.prepare_world().map_err(scenario_err)?;
    // The vehicle is a key of the dict, not a column.
    let columns = CsvColumns {
        vehicle: false,
        ..world.csv_columns()
    };
    let header = columns.header();
    let n = world.vehicles.len();
    let mut sink = Columns {
        columns,
        models: scenario.models.clone(),
        values: scenario
            .models
            .iter()
            .map(|_| vec![vec![Vec::new(); header.len() - 1]; n])
            .collect(),
    };
    let outcome = py
        .detach(|| world.run(&mut sink, Hooks::default()))
        .map_err(scenario_err)?;
    let out = PyDict::new(py);
    for run in &outcome.models {
        let Some(m) = sink.models.iter().position(|k| *k == run.model) else {
            continue;
        };
        let per_vehicle = PyDict::new(py);
        for ((name, _), cols) in world
            .vehicles
            .iter()
            .zip(std::mem::take(&mut sink.values[m]))
        {
            let d = PyDict::new(py);
            for (column, c) in header[1..].iter().zip(cols) {
                d.set_item(*column, PyArray1::from_vec(py, c))?;
            }
            per_vehicle.set_item(name, d)?;
        }
        out.set_item(run.model.name(), per_vehicle)?;
    }
    Ok(out)
}
