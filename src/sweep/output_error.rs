//! Why a sweep's files could not be written, read back or merged.

use super::file::SweepError;
use super::table::RunTableError;
use crate::report::{FigureError, ReportError};
use std::path::{Path, PathBuf};

/// Why a sweep's files could not be written, read back or merged.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OutputError {
    /// A file that is not what it should be, or a combination that cannot be merged.
    #[error("{0}")]
    Refused(String),
    /// A table or series, with the file it came from when it was read.
    #[error("{}{error}", path.as_ref().map(|p| format!("{}: ", p.display())).unwrap_or_default())]
    Table {
        /// The file (none: the stream).
        path: Option<PathBuf>,
        /// The underlying error.
        error: RunTableError,
    },
    /// A figure cannot be drawn.
    #[error(transparent)]
    Figure(#[from] FigureError),
    /// An output set cannot be written.
    #[error(transparent)]
    Output(#[from] ReportError),
    /// The sweep file cannot be used.
    #[error(transparent)]
    Sweep(#[from] SweepError),
    /// A file cannot be written or read.
    #[error("{path}: {what}: {error}")]
    Io {
        /// The file (none: the stream).
        path: PathBuf,
        /// What was being done.
        what: &'static str,
        /// The underlying error.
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
