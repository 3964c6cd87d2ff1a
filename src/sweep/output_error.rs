//! Why a sweep's files could not be written, read back or merged.

use super::file::SweepError;
use super::table::RunTableError;
use crate::report::{FigureError, ReportError};
use std::path::{Path, PathBuf};

/// Why a sweep's files could not be written, read back or merged.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// A file that is not what it should be, or a combination that cannot be merged.
    #[error("{0}")]
    Refused(String),
    /// A table or series, with the file it came from when it was read.
    #[error("{}{error}", path.as_ref().map(|p| format!("{}: ", p.display())).unwrap_or_default())]
    Table {
        path: Option<PathBuf>,
        error: RunTableError,
    },
    #[error(transparent)]
    Figure(#[from] FigureError),
    #[error(transparent)]
    Output(#[from] ReportError),
    #[error(transparent)]
    Sweep(#[from] SweepError),
    #[error("{path}: {what}: {error}")]
    Io {
        path: PathBuf,
        what: &'static str,
        error: std::io::Error,
    },
}

impl From<RunTableError> for OutputError {
    fn from(error: RunTableError) -> Self {
        OutputError::Table { path: None, error }
    }
}

impl OutputError {
    /// The error of reading the table or series at `path`.
    pub(crate) fn read(path: &Path) -> impl Fn(RunTableError) -> OutputError + '_ {
        move |error| OutputError::Table {
            path: Some(path.to_path_buf()),
            error,
        }
    }
}
