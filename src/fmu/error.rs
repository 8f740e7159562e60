//! What can stop an export or an FMU's model from being built: a file, the XML writer, the archive, the binary,
//! the resources an FMU carries, the vehicle or model inside. Each names the file or resource (`crate::error`).

use crate::fmi::state_bytes::StateError;
use crate::fmi::table::OutOfOrder;
use crate::fmu::units::UnitProblem;
use crate::model::road::RoadError;
use crate::model::vehicle::VehicleError;
use crate::params::ParamError;
use crate::sim::error::SimError;
use crate::sim::plausibility::Implausible;
use crate::sim::subsystem::{SubsystemError, Unwired};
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
    Unit { unit: String, problem: UnitProblem },
    /// A file of an FMU's resources that is missing or malformed.
    #[error("resources {name}: {problem}")]
    Resource { name: String, problem: String },
    #[error("GUID mismatch: the importer passed {given}, this binary and its resources give {expected} (modelDescription.xml and binary/resources do not belong together)")]
    Guid { given: String, expected: String },
    #[error(transparent)]
    Vehicle(Box<VehicleError>),
    #[error(transparent)]
    Sim(Box<SimError>),
    /// The FMU's model cannot be built from what the resources give.
    #[error(transparent)]
    Model(Box<RuntimeError>),
    #[error(transparent)]
    Unwired(#[from] Unwired),
    #[error("system output {name}: no component has it")]
    NoSystemOutput { name: String },
    /// The model's feedthrough declaration (ModelStructure `dependencies`) does not fit its port table.
    #[error("the outputs' dependencies on the inputs: {0}")]
    Feedthrough(String),
}

crate::error::boxed_from!(FmuError: Vehicle(VehicleError), Sim(SimError), Model(RuntimeError));

/// What an FMU's model refuses or fails at while an importer drives it (the FMI layer logs it with its chain).
#[derive(Debug, thiserror::Error)]
pub enum RuntimeError {
    #[error("{name} = {value}: not a finite number")]
    NotFinite { name: String, value: f64 },
    #[error(transparent)]
    Param(#[from] ParamError),
    /// One of the FMU's own parameters (`fmu.*`).
    #[error("{name} = {value}: must be {allowed}")]
    FmuParameter { name: &'static str, value: f64, allowed: &'static str },
    #[error("{name} is an output")]
    Output { name: String },
    #[error("{name} is not an input")]
    NotAnInput { name: String },
    #[error("not initialised")]
    NotInitialised,
    #[error("resources fmu.toml: start_offset has {found} values, the subsystem {expected} states")]
    StartOffsets { expected: usize, found: usize },
    #[error(transparent)]
    Implausible(Implausible),
    #[error("resources road.toml: {0}")]
    RoadSpec(toml::de::Error),
    #[error("resources road.toml")]
    Road(#[source] RoadError),
    #[error(transparent)]
    Vehicle(Box<SimError>),
    #[error(transparent)]
    Subsystem(Box<SubsystemError>),
    #[error(transparent)]
    Variables(#[from] OutOfOrder),
    #[error(transparent)]
    State(#[from] StateError),
    /// A parameter value in a saved state that the parameter table refuses.
    #[error("state")]
    StateParameter(#[source] ParamError),
}

crate::error::boxed_from!(RuntimeError: Vehicle(SimError), Subsystem(SubsystemError));

impl FmuError {
    pub(crate) fn xml(e: impl std::fmt::Display) -> FmuError {
        FmuError::Xml(e.to_string())
    }
}
