//! `quadsim.FlightLog` (read, imported from a Crazyflie uSD log, written) and `quadsim.predict`.

use crate::airframe::PyAirframe;
use crate::errors::QuadsimError;
use crate::model::kind_of;
use numpy::PyArray1;
use pyo3::exceptions::PyFileNotFoundError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use quadsim::flightlog::{
    fit, import_cfusd, import_idsia, import_nanobench, import_ulog, predict, CfusdOptions,
    FitOptions, FitParameter, FlightLog, ImportError, PredictOptions, TableError, UlogOptions,
};
use std::path::PathBuf;

fn table_err(e: TableError) -> PyErr {
    match &e {
        TableError::File { path, .. } if !path.exists() => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        _ => QuadsimError::new_err(e.to_string()),
    }
}

/// A flight log: `t` (s) and named columns of numbers (the standard ones in quadsim's units
/// and frames; docs/flightlog.md).
#[pyclass(name = "FlightLog", module = "quadsim", frozen)]
pub struct PyFlightLog {
    pub(crate) inner: FlightLog,
}

#[pymethods]
impl PyFlightLog {
    /// Reads a flight-log table, .csv or .parquet (as `flightlog import` writes them).
    #[staticmethod]
    fn read(path: PathBuf) -> PyResult<Self> {
        FlightLog::read(&path)
            .map(|inner| Self { inner })
            .map_err(table_err)
    }

    /// Imports a Crazyflie uSD-card log: every variable under its firmware name and the
    /// standard columns. `event` picks an event type when the log has several; `check_crc`
    /// False decodes a damaged log as far as its records are whole.
    #[staticmethod]
    #[pyo3(signature = (path, event=None, check_crc=true))]
    fn from_cfusd(path: PathBuf, event: Option<&str>, check_crc: bool) -> PyResult<Self> {
        import_cfusd(
            &path,
            &CfusdOptions::default().with(|o| o.check_crc = check_crc),
            event,
        )
        .map(|inner| Self { inner })
        .map_err(|e| match &e {
            ImportError::Read { path, .. } if !path.exists() => {
                PyFileNotFoundError::new_err(e.to_string())
            }
            _ => QuadsimError::new_err(e.to_string()),
        })
    }

    /// Imports a PX4 ULog (.ulg): the standard columns, from PX4's frames (NED, FRD) to
    /// quadsim's. `keep_partial` True keeps the valid part of a cut or damaged log.
    #[staticmethod]
    #[pyo3(signature = (path, keep_partial=false))]
    fn from_ulog(path: PathBuf, keep_partial: bool) -> PyResult<Self> {
        import_ulog(
            &path,
            &UlogOptions::default().with(|o| o.keep_partial = keep_partial),
        )
        .map(|inner| Self { inner })
        .map_err(|e| match &e {
            ImportError::Read { path, .. } if !path.exists() => {
                PyFileNotFoundError::new_err(e.to_string())
            }
            _ => QuadsimError::new_err(e.to_string()),
        })
    }

    /// Imports a NanoBench flight (its .csv, or a .parquet with its columns, as in
    /// data/nanobench): the standard columns in quadsim's units and rotor order.
    #[staticmethod]
    fn from_nanobench(path: PathBuf) -> PyResult<Self> {
        import_nanobench(&path)
            .map(|inner| Self { inner })
            .map_err(import_err)
    }

    /// Imports a raw flight of the IDSIA nano-drone benchmark (.parquet): the rotor speeds
    /// from eRPM, in quadsim's rotor order, and the motion capture's state.
    #[staticmethod]
    fn from_idsia(path: PathBuf) -> PyResult<Self> {
        import_idsia(&path)
            .map(|inner| Self { inner })
            .map_err(import_err)
    }

    /// Writes the table, .csv or .parquet by the extension, whole or not at all.
    fn write(&self, path: PathBuf) -> PyResult<()> {
        self.inner.write(&path).map_err(table_err)
    }

    /// The column names, `t` first.
    #[getter]
    fn names(&self) -> Vec<String> {
        std::iter::once("t".to_string())
            .chain(self.inner.columns().iter().map(|c| c.name.clone()))
            .collect()
    }

    /// The standard columns the log has.
    #[getter]
    fn standard_columns(&self) -> Vec<String> {
        self.inner.standard_columns()
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __contains__(&self, name: &str) -> bool {
        self.inner.column(name).is_some()
    }

    /// A column as a numpy array (NaN where a value is missing); KeyError if there is none.
    fn __getitem__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.inner
            .column(name)
            .map(|c| PyArray1::from_slice(py, c))
            .ok_or_else(|| pyo3::exceptions::PyKeyError::new_err(name.to_string()))
    }

    /// Every column as numpy arrays, `t` first.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("t", PyArray1::from_slice(py, self.inner.t_s()))?;
        for c in self.inner.columns() {
            d.set_item(&c.name, PyArray1::from_slice(py, &c.values))?;
        }
        Ok(d)
    }

    /// The table as a pandas DataFrame (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py.import("pandas")?
            .call_method1("DataFrame", (self.to_dict(py)?,))
    }

    fn __repr__(&self) -> String {
        let t = self.inner.t_s();
        let span = if t.is_empty() {
            0.0
        } else {
            t[t.len() - 1] - t[0]
        };
        format!(
            "FlightLog({} rows over {:.2} s, {} columns; standard: {})",
            self.inner.len(),
            span,
            self.inner.columns().len(),
            self.inner.standard_columns().join(" ")
        )
    }
}

/// Replays `log` through `airframe`'s models (see `flightlog predict`): a list of rows
/// `{model, horizon_s, state, rmse}` (SI units), and the summary's facts.
#[pyfunction]
#[pyo3(signature = (log, airframe, models=None, horizons_s=None, every_s=0.1, dt_s=0.001, min_height_m=0.1, command_delay_s=0.0))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn predict_log<'py>(
    py: Python<'py>,
    log: &PyFlightLog,
    airframe: &PyAirframe,
    models: Option<Vec<String>>,
    horizons_s: Option<Vec<f64>>,
    every_s: f64,
    dt_s: f64,
    min_height_m: f64,
    command_delay_s: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let mut options = PredictOptions::default();
    if let Some(m) = models {
        options.models = m.iter().map(|k| kind_of(k)).collect::<PyResult<Vec<_>>>()?;
    }
    if let Some(h) = horizons_s {
        options.horizons_s = h;
    }
    options.every_s = every_s;
    options.dt_s = dt_s;
    options.min_height_m = min_height_m;
    options.command_delay_s = command_delay_s;
    // The replay runs without the GIL: other Python threads go on meanwhile.
    let p = py
        .detach(|| predict(&log.inner, &airframe.inner, &options))
        .map_err(|e| QuadsimError::new_err(e.to_string()))?;
    let rows = PyList::empty(py);
    for r in &p.rows {
        let d = PyDict::new(py);
        d.set_item("model", r.model.to_string())?;
        d.set_item("horizon_s", r.horizon_s)?;
        d.set_item("state", r.state.name())?;
        d.set_item("rmse", r.rmse)?;
        rows.append(d)?;
    }
    let out = PyDict::new(py);
    out.set_item("rows", rows)?;
    out.set_item("starts", p.starts)?;
    out.set_item(
        "compared",
        p.compared.iter().map(|c| c.name()).collect::<Vec<_>>(),
    )?;
    out.set_item("filled", p.filled.clone())?;
    out.set_item("commands", &p.commands)?;
    out.set_item("clamped_share", p.clamped_share)?;
    // The commanded thrust against what the vehicle felt, and the warning when they differ.
    out.set_item("thrust_ratio", p.thrust_check.as_ref().map(|c| c.ratio))?;
    out.set_item(
        "thrust_warning",
        p.thrust_check.as_ref().and_then(|c| c.warning()),
    )?;
    Ok(out)
}

/// Fits `airframe` to `logs` (see `flightlog fit`): the estimates (dicts of name, unit,
/// nominal, value, std_error, lower, upper, at_bound), their correlations, the fitted
/// airframe and its URDF text, and the fit's facts.
#[pyfunction]
#[pyo3(signature = (logs, airframe, parameters=None, model="full", horizons_s=None, every_s=0.2, dt_s=0.001, min_height_m=0.1, max_evaluations=400))]
#[allow(clippy::too_many_arguments)]
pub(crate) fn fit_logs<'py>(
    py: Python<'py>,
    logs: Vec<PyRef<'py, PyFlightLog>>,
    airframe: &PyAirframe,
    parameters: Option<Vec<String>>,
    model: &str,
    horizons_s: Option<Vec<f64>>,
    every_s: f64,
    dt_s: f64,
    min_height_m: f64,
    max_evaluations: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let mut options = FitOptions::default();
    options.parameters = match parameters {
        Some(p) => p
            .iter()
            .map(|k| k.parse::<FitParameter>().map_err(QuadsimError::new_err))
            .collect::<PyResult<Vec<_>>>()?,
        None => FitParameter::defaults_for(&airframe.inner),
    };
    options.model = kind_of(model)?;
    if let Some(h) = horizons_s {
        options.horizons_s = h;
    }
    options.every_s = every_s;
    options.dt_s = dt_s;
    options.min_height_m = min_height_m;
    options.max_evaluations = max_evaluations;
    let logs: Vec<FlightLog> = logs.iter().map(|l| l.inner.clone()).collect();
    // The fit (seconds to minutes) runs without the GIL.
    let f = py
        .detach(|| fit(&logs, &airframe.inner, &options, &|_| {}))
        .map_err(|e| QuadsimError::new_err(e.to_string()))?;
    let estimates = PyList::empty(py);
    for e in &f.estimates {
        let d = PyDict::new(py);
        d.set_item("name", &e.name)?;
        d.set_item("unit", e.unit)?;
        d.set_item("nominal", e.nominal)?;
        d.set_item("value", e.value)?;
        d.set_item("std_error", e.std_error)?;
        d.set_item("lower", e.bounds.0)?;
        d.set_item("upper", e.bounds.1)?;
        d.set_item("at_bound", e.at_bound)?;
        estimates.append(d)?;
    }
    let out = PyDict::new(py);
    out.set_item("estimates", estimates)?;
    out.set_item("correlations", f.correlations.clone())?;
    out.set_item(
        "urdf",
        f.airframe
            .to_urdf(&format!("{} fitted by quadsim.fit", airframe.inner.name)),
    )?;
    out.set_item(
        "airframe",
        Py::new(
            py,
            PyAirframe {
                inner: f.airframe.clone(),
            },
        )?,
    )?;
    out.set_item("starts", f.starts)?;
    out.set_item("residuals", f.residuals)?;
    out.set_item("evaluations", f.evaluations)?;
    out.set_item("termination", &f.termination)?;
    out.set_item("notes", f.notes.clone())?;
    // The fitted command delay, s (0 when not fitted), for predict(command_delay_s=...).
    out.set_item("command_delay_s", f.command_delay_s)?;
    // What the logged commands explain of the rotation, per airframe and body axis.
    let explained = PyList::empty(py);
    for e in &f.explained {
        let d = PyDict::new(py);
        d.set_item("airframe", e.airframe)?;
        d.set_item("axis", e.axis.name())?;
        d.set_item("horizon_s", e.horizon_s)?;
        d.set_item("correlation", e.correlation)?;
        d.set_item("effective_gain", e.effective_gain)?;
        d.set_item("starts", e.starts)?;
        explained.append(d)?;
    }
    out.set_item("explained", explained)?;
    // Why the fitted airframe is not offered as trustworthy (empty when it is).
    out.set_item("distrust", f.distrust.clone())?;
    out.set_item("trustworthy", f.trustworthy())?;
    Ok(out)
}

/// An importer's error: FileNotFoundError for a file that is not there, else QuadsimError.
fn import_err(e: ImportError) -> PyErr {
    match &e {
        ImportError::Read { path, .. } if !path.exists() => {
            PyFileNotFoundError::new_err(e.to_string())
        }
        _ => QuadsimError::new_err(e.to_string()),
    }
}
