//! What can stop a simulation before or while it runs: a vehicle that cannot be built from its parameters, the
//! tyre file, the road, the manoeuvre, a record. Each names the key, file or field (`crate::error`).

use crate::model::road::RoadError;
use crate::model::tire::tir::TireError;
use crate::sim::maneuver::ManeuverError;
use crate::sim::record::RecordError;

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// A part of the vehicle that its parameters cannot build, named by its key (`axle.front.damper`,
    /// `effects.carcass`, `solver.order`).
    #[error("{key}: {reason}")]
    Part { key: String, reason: String },
    #[error(transparent)]
    Tire(#[from] TireError),
    #[error("[road]: {0}")]
    Road(#[from] RoadError),
    #[error("[road]: {0}")]
    RoadSpec(String),
    #[error(transparent)]
    Maneuver(#[from] ManeuverError),
    #[error(transparent)]
    Record(#[from] RecordError),
    /// A state became NaN or infinite.
    #[error("the simulation diverged at t = {t:.4} s (a state became NaN or infinite)")]
    Diverged { t: f64 },
    /// Anything else the simulation refuses, in words that name what.
    #[error("{0}")]
    Refused(String),
}

impl SimError {
    pub fn part(key: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        SimError::Part { key: key.into(), reason: reason.to_string() }
    }
}

/// For the layers that report errors as messages: the whole chain.
impl From<SimError> for String {
    fn from(e: SimError) -> String {
        crate::error::chain(&e)
    }
}
