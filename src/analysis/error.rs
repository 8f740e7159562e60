//! What can stop an analysis: the experiment file, the vehicle or simulation behind it, a record, a fit that
//! cannot start, or a step of the analysis that cannot go on (its message names the file and the step). The
//! lower layers' errors keep their type (`crate::error`).

use crate::analysis::experiment::ExperimentError;
use crate::analysis::fit::FitError;
use crate::model::vehicle::VehicleError;
use crate::params::ParamError;
use crate::sim::error::SimError;
use crate::sim::record::RecordError;

#[derive(Debug, thiserror::Error)]
pub enum AnalysisError {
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
    Fit(#[from] FitError),
    /// A stage of a bench fit that failed, its cause as the source.
    #[error("bench fit, stage '{stage}'")]
    BenchStage {
        stage: String,
        #[source]
        cause: Box<AnalysisError>,
    },
    /// A step of the analysis that cannot go on; the message names the file and the step.
    #[error("{0}")]
    Step(String),
}

crate::error::boxed_from!(AnalysisError: Experiment(ExperimentError), Vehicle(VehicleError), Sim(SimError), Record(RecordError));

impl From<String> for AnalysisError {
    fn from(message: String) -> Self {
        AnalysisError::Step(message)
    }
}

impl From<&str> for AnalysisError {
    fn from(message: &str) -> Self {
        AnalysisError::Step(message.to_string())
    }
}
