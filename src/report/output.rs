//! Writing a set of output files so that it replaces the previous set whole.
//!
//! Every file is first written in full to a temporary file of the output folder, created
//! exclusively with an unpredictable name (never following a symlink: `tempfile`), and synced.
//! Only when all are written are they renamed into place, one after another, while holding
//! an exclusive lock on the folder, so that two runs into one folder commit one after the
//! other and never interleave. An error, a full disk or Ctrl-C before that point leaves the
//! old set as it was; the temporary files are deleted when dropped.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use tempfile::NamedTempFile;

/// A temporary-file builder for output files: created exclusively with a random name
/// (tempfile), readable by all like any file a command writes (`0644`), not the `0600` of a
/// private temporary file.
pub(crate) fn output_file_builder() -> tempfile::Builder<'static, 'static> {
    let mut b = tempfile::Builder::new();
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o644));
    }
    b
}

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ReportError {
    /// A file cannot be written.
    #[error("{path}: cannot write: {error}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        error: std::io::Error,
    },
    /// A figure cannot be drawn.
    #[error("{path}: cannot draw the figure: {message}")]
    Plot {
        /// The file.
        path: PathBuf,
        /// The parser's message.
        message: String,
    },
}

impl ReportError {
    pub(crate) fn io(path: &Path, error: std::io::Error) -> Self {
        ReportError::Io {
            path: path.to_path_buf(),
            error,
        }
    }
}

/// Files staged for one output set.
#[derive(Debug)]
pub struct OutputSet {
    dir: PathBuf,
    staged: Vec<(NamedTempFile, PathBuf)>,
}

impl OutputSet {
    /// A set to be written into `dir` (created if missing).
    pub fn new(dir: &Path) -> Result<Self, ReportError> {
        std::fs::create_dir_all(dir).map_err(|e| ReportError::io(dir, e))?;
        Ok(Self {
            dir: dir.to_path_buf(),
            staged: Vec::new(),
        })
    }

    /// The output folder.
    pub fn dir(&self) -> &Path {
        &self.dir
    }

    /// Where file `name` of the set will go.
    pub fn path_of(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Stages `bytes` as file `name`.
    pub fn stage_bytes(&mut self, name: &str, bytes: &[u8]) -> Result<(), ReportError> {
        let target = self.path_of(name);
        let io = |e| ReportError::io(&target, e);
        let mut tmp = output_file_builder()
            .prefix(".quadsim-")
            .suffix(".tmp")
            .tempfile_in(&self.dir)
            .map_err(io)?;
        tmp.write_all(bytes).map_err(io)?;
        tmp.as_file().sync_all().map_err(io)?;
        self.staged.push((tmp, target));
        Ok(())
    }

    /// Stages a temporary file of the output folder, already written, as file `name`.
    pub fn stage_file(&mut self, name: &str, file: NamedTempFile) {
        let target = self.path_of(name);
        self.staged.push((file, target));
    }

    /// Renames every staged file into place, holding the folder's lock, and returns the
    /// paths in staging order.
    pub fn commit(self) -> Result<Vec<PathBuf>, ReportError> {
        let lock = File::open(&self.dir).map_err(|e| ReportError::io(&self.dir, e))?;
        lock.lock().map_err(|e| ReportError::io(&self.dir, e))?;
        let mut paths = Vec::new();
        for (tmp, target) in self.staged {
            tmp.persist(&target)
                .map_err(|e| ReportError::io(&target, e.error))?;
            paths.push(target);
        }
        // Dropping `lock` releases it.
        drop(lock);
        Ok(paths)
    }
}
