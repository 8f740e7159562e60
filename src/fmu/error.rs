//! What can stop an export or an FMU's model from being built: a file, the XML writer, the archive, the binary,
//! the resources an FMU carries, the vehicle or model inside. Each names the file or resource (`crate::error`).

use crate::model::vehicle::VehicleError;
use crate::sim::error::SimError;
use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum FmuError {
    #[error("{}: {cause}", path.display())]
    Io { path: PathBuf, cause: std::io::Error },
    /// Writing modelDescription.xml, the SSD or the SSV (into memory: no I/O error is expected).
    #[error("XML: {0}")]
    Xml(String),
    #[error("{}: zip: {problem}", path.display())]
    Zip { path: PathBuf, problem: String },
    /// The shared library the FMU carries.
    #[error("{0}")]
    Binary(String),
    /// A unit the modelDescription cannot define.
    #[error("unit '{unit}': {problem}")]
    Unit { unit: String, problem: String },
    /// A file of an FMU's resources that is missing or malformed.
    #[error("resources {name}: {problem}")]
    Resource { name: String, problem: String },
    #[error("GUID mismatch: the importer passed {given}, this binary and its resources give {expected} (modelDescription.xml and binary/resources do not belong together)")]
    Guid { given: String, expected: String },
    #[error(transparent)]
    Vehicle(Box<VehicleError>),
    #[error(transparent)]
    Sim(Box<SimError>),
    /// The model refused what it was given (its message names what).
    #[error("{0}")]
    Model(String),
}

impl From<VehicleError> for FmuError {
    fn from(e: VehicleError) -> Self {
        FmuError::Vehicle(Box::new(e))
    }
}

impl From<SimError> for FmuError {
    fn from(e: SimError) -> Self {
        FmuError::Sim(Box::new(e))
    }
}

impl FmuError {
    pub(crate) fn xml(e: impl std::fmt::Display) -> FmuError {
        FmuError::Xml(e.to_string())
    }
}

/// For the layers that report errors as messages (the FMI layer logs them): the whole chain.
impl From<FmuError> for String {
    fn from(e: FmuError) -> String {
        crate::error::chain(&e)
    }
}
