//! Real flight logs: a tidy table of time, commands and measured state, the importers that make one (Crazyflie uSD, PX4 ULog, NanoBench, the IDSIA benchmark, any CSV), the models' multi-step prediction of it, and the airframe fitted to it.

mod cfusd;
mod csv_map;
mod delay;
mod explain;
mod filter;
mod fit;
mod fit_held_out;
mod fit_parameters;
mod fit_problem;
mod idsia;
mod nanobench;
mod predict;
mod predicted;
mod protocol;
mod replay;
mod replay_fly;
mod table;
mod ulog;

pub use cfusd::{
    decode as decode_cfusd, CfusdError, CfusdEvent, CfusdLog, CfusdOptions, CfusdVariable,
    CRAZYFLIE_COLUMNS,
};
pub use csv_map::{ColumnMap, CsvMap, CsvMapError, TimeMap};
pub use explain::RateExplained;
pub use filter::{zero_phase_lowpass, BenchmarkFilter};
pub use fit::{fit, Estimate, Fit, FitOptions, MAX_IDENTIFIED_CORRELATION};
pub use fit_held_out::{held_out, HeldOutRow};
pub use fit_parameters::{FitError, FitParameter};
pub use fit_problem::FitScore;
pub use idsia::{from_table as idsia_from_table, ERPM_MISSING, IDSIA_COLUMNS, RADPS_PER_ERPM};
pub use nanobench::{from_table as nanobench_from_table, NANOBENCH_COLUMNS};
pub use predict::{
    predict, predict_tracks, PredictRow, PredictedPoint, Prediction, ThrustCheck, Track,
    THRUST_CHECK_TOLERANCE,
};
pub use predicted::{PredictedState, Predictor, UnknownState};
pub use protocol::{
    idsia_scores, IdsiaRow, IdsiaScores, IDSIA_HORIZON_STEPS, IDSIA_PUBLISHED,
    IDSIA_PUBLISHED_BEST_SIMERR,
};
pub use replay::{PredictError, PredictOptions, MAX_STARTS};
pub use table::{
    standard_names, Column, FlightLog, TableError, MAX_COLUMNS, MAX_FILE_BYTES, MAX_ROWS,
    STANDARD_COLUMNS,
};
pub use ulog::{UlogError, UlogOptions, PX4_MOTOR};

use std::io::Read;
use std::path::{Path, PathBuf};

/// Why a raw log cannot be imported: the file, and what is wrong where.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ImportError {
    /// The file cannot be read.
    #[error("{path}: {why}")]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        why: String,
    },
    /// A uSD log that does not decode.
    #[error("{path}: {error}")]
    Cfusd {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        error: CfusdError,
    },
    /// A PX4 ULog that does not read or makes no table.
    #[error("{path}: {error}")]
    Ulog {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        error: UlogError,
    },
    /// A log that decodes but makes no table.
    #[error("{path}: {error}")]
    Table {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        error: TableError,
    },
}

/// Reads and decodes a Crazyflie uSD log at `path` (at most [`MAX_FILE_BYTES`]).
pub fn read_cfusd(path: &Path, options: &CfusdOptions) -> Result<CfusdLog, ImportError> {
    let read_err = |why: String| ImportError::Read {
        path: path.to_path_buf(),
        why,
    };
    let file = table::open_bounded(path).map_err(|e| match e {
        TableError::File { why, .. } => read_err(why),
        other => read_err(other.to_string()),
    })?;
    let mut data = Vec::new();
    file.take(MAX_FILE_BYTES)
        .read_to_end(&mut data)
        .map_err(|e| read_err(e.to_string()))?;
    decode_cfusd(&data, options).map_err(|error| ImportError::Cfusd {
        path: path.to_path_buf(),
        error,
    })
}

/// Imports a Crazyflie uSD log as a flight log (see [`CfusdLog::flight_log`]).
pub fn import_cfusd(
    path: &Path,
    options: &CfusdOptions,
    event: Option<&str>,
) -> Result<FlightLog, ImportError> {
    read_cfusd(path, options)?
        .flight_log(event)
        .map_err(|error| ImportError::Table {
            path: path.to_path_buf(),
            error,
        })
}

/// Imports a PX4 ULog as a flight log (see `ulog`'s conversions in docs/flightlog.md).
pub fn import_ulog(path: &Path, options: &UlogOptions) -> Result<FlightLog, ImportError> {
    ulog::import(path, options).map_err(|error| match error {
        UlogError::Parse(why) if !path.exists() => ImportError::Read {
            path: path.to_path_buf(),
            why,
        },
        error => ImportError::Ulog {
            path: path.to_path_buf(),
            error,
        },
    })
}

/// Imports a NanoBench flight (its `.csv`, or a `.parquet` with its columns) as a flight log
/// (see [`nanobench_from_table`]).
pub fn import_nanobench(path: &Path) -> Result<FlightLog, ImportError> {
    nanobench::import(path).map_err(|e| table_import_error(path, e))
}

/// Imports an IDSIA benchmark raw flight (its `.parquet`) as a flight log (see
/// [`idsia_from_table`]).
pub fn import_idsia(path: &Path) -> Result<FlightLog, ImportError> {
    idsia::import(path).map_err(|e| table_import_error(path, e))
}

/// A table importer's error for the file at `path`: a file's problem is a read error.
fn table_import_error(path: &Path, error: TableError) -> ImportError {
    match error {
        TableError::File { why, .. } => ImportError::Read {
            path: path.to_path_buf(),
            why,
        },
        error => ImportError::Table {
            path: path.to_path_buf(),
            error,
        },
    }
}
