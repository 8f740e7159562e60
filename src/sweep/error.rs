//! What a sweep can fail on before or around its runs (a run's own failure is a row, `case::Row`).

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// The spec: unreadable, malformed, or a factor, manoeuvre or design it cannot have.
    #[error("{}: {msg}", file.display())]
    Spec { file: PathBuf, msg: String },
    /// The output directory cannot take the sweep.
    #[error("{}: {msg}", dir.display())]
    Dir { dir: PathBuf, msg: String },
    /// The cluster, or the driver that talks to it.
    #[error("--dask {address}: {msg}")]
    Cluster { address: String, msg: String },
    #[error("{}: {cause}", path.display())]
    Io { path: PathBuf, cause: std::io::Error },
}

impl SweepError {
    pub fn spec(file: &std::path::Path, msg: impl Into<String>) -> SweepError {
        SweepError::Spec { file: file.to_path_buf(), msg: msg.into() }
    }
}
