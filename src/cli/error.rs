//! What a command can fail on: the layers' own errors, kept with their type, and the command line's own
//! mistakes (an option that does not fit the command, a name that is not in a list).

use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::ExperimentError;
use crate::fmu::error::FmuError;
use crate::model::tire::tir::TireError;
use crate::model::vehicle::VehicleError;
use crate::params::ParamError;
use crate::sim::error::SimError;
use crate::sim::maneuver::ManeuverError;
use crate::sim::metrics::MetricsError;
use crate::sim::record::RecordError;
use crate::sweep::error::SweepError;
use std::path::PathBuf;

/// What a rig's input record lacks.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum InputProblem {
    /// `unit` is "" when the column's unit goes without saying.
    #[error("no column '{column}'{}", if unit.is_empty() { String::new() } else { format!(" ({unit})") })]
    NoColumn { column: String, unit: &'static str },
    #[error("none of the columns {} ({units})", columns.join(", "))]
    NoneOf { columns: Vec<&'static str>, units: &'static str },
    #[error("fewer than two samples")]
    TooFewSamples,
    #[error("time does not increase")]
    TimeNotIncreasing,
    /// `row` counts the samples from 1.
    #[error("non-uniform time at row {row} (t = {t}): resample to a fixed step")]
    NonUniformTime { row: usize, t: f64 },
}

#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Analysis(Box<AnalysisError>),
    #[error(transparent)]
    Experiment(Box<ExperimentError>),
    #[error(transparent)]
    Vehicle(Box<VehicleError>),
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Sim(Box<SimError>),
    #[error(transparent)]
    Record(Box<RecordError>),
    #[error(transparent)]
    Maneuver(Box<ManeuverError>),
    #[error(transparent)]
    Tire(Box<TireError>),
    #[error(transparent)]
    Fmu(Box<FmuError>),
    #[error(transparent)]
    Sweep(Box<SweepError>),
    #[error(transparent)]
    Metrics(#[from] MetricsError),
    #[error("cannot write JSON")]
    Json(#[source] serde_json::Error),
    /// A file or directory the command reads or creates.
    #[error("{}", path.display())]
    File {
        path: PathBuf,
        #[source]
        cause: std::io::Error,
    },
    /// A record the command reads that does not hold what it needs (a column, a uniform time).
    #[error("{}: {problem}", path.display())]
    Input { path: PathBuf, problem: InputProblem },
    /// The road of `export --road-from`, which the FMU could not build.
    #[error("--road-from {maneuver}")]
    RoadFrom {
        maneuver: String,
        #[source]
        cause: Box<SimError>,
    },
    /// The command line itself: an option that does not fit, a name not in its list.
    #[error("{0}")]
    Usage(String),
}

crate::error::boxed_from!(
    CliError:
    Analysis(AnalysisError),
    Experiment(ExperimentError),
    Vehicle(VehicleError),
    Sim(SimError),
    Record(RecordError),
    Maneuver(ManeuverError),
    Tire(TireError),
    Fmu(FmuError),
    Sweep(SweepError)
);

impl From<serde_json::Error> for CliError {
    fn from(e: serde_json::Error) -> Self {
        CliError::Json(e)
    }
}

impl CliError {
    /// For `map_err` on a file operation: the path with the system's reason as source.
    pub fn file(path: &std::path::Path) -> impl FnOnce(std::io::Error) -> CliError + '_ {
        move |cause| CliError::File { path: path.to_path_buf(), cause }
    }
}

impl From<String> for CliError {
    fn from(message: String) -> Self {
        CliError::Usage(message)
    }
}

impl From<&str> for CliError {
    fn from(message: &str) -> Self {
        CliError::Usage(message.to_string())
    }
}

impl CliError {
    /// For `map_err` on a record check: the file and what is wrong with it.
    pub fn input(path: &std::path::Path) -> impl FnOnce(InputProblem) -> CliError + '_ {
        move |problem| CliError::Input { path: path.to_path_buf(), problem }
    }
}
