//! Errors of manoeuvre loading, validation and driver construction. Every variant names the file (for a built-in:
//! `builtin:NAME`) and, where it applies, the field (dotted TOML path, e.g. `steering.rise_time`).
use crate::sim::record::RecordError;

#[derive(Debug, thiserror::Error)]
pub enum ManeuverError {
    /// TOML syntax or schema error (unknown key, missing field, wrong type); the message from `toml` names the key.
    #[error("{file}: {msg}")]
    Parse { file: String, msg: String },
    /// A value outside its allowed range, or inconsistent fields.
    #[error("{file}: field `{field}`: {msg}")]
    Invalid { file: String, field: String, msg: String },
    /// A path that the points of the file cannot make.
    #[error("{file}: {problem}")]
    Path { file: String, problem: super::path::TooFewPoints },
    #[error("{file}: {cause}")]
    Io { file: String, cause: std::io::Error },
    #[error(transparent)]
    Record(#[from] RecordError),
    #[error("`{name}` is neither a built-in manoeuvre ({list}) nor a readable file")]
    NotFound { name: String, list: String },
}

impl ManeuverError {
    pub(crate) fn invalid(file: &str, field: &str, msg: impl Into<String>) -> Self {
        ManeuverError::Invalid { file: file.to_string(), field: field.to_string(), msg: msg.into() }
    }
}
