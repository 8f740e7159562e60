//! What can stop a simulation before or while it runs: a vehicle that cannot be built from its parameters, the
//! tyre file, the road, the manoeuvre, a record. Each names the key, file or field (`crate::error`).

use crate::model::road::RoadError;
use crate::model::tire::ring::CarcassTooSoft;
use crate::model::tire::tir::TireError;
use crate::params::RelationError;
use crate::sim::maneuver::ManeuverError;
use crate::sim::plausibility::Implausible;
use crate::sim::record::RecordError;

#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// Parameters of the vehicle that cannot build it, named by their keys (`axle.front.damper.velocity`,
    /// `effects.carcass.amplitude`, `solver.order`).
    #[error(transparent)]
    Relation(#[from] RelationError),
    #[error("effects.carcass.ring: {0}")]
    CarcassTooSoft(#[from] CarcassTooSoft),
    /// The ring carcass's undamped modes need a method whose stability region covers the imaginary axis.
    #[error("effects.carcass: solver.order = {order} cannot integrate the undamped ring modes; use 3 or 4")]
    RingNeedsOrder { order: usize },
    #[error("effects.carcass: the free ring ({ring_mass:.2} kg, {ring_spin_inertia:.3} kg m2) must be lighter than the wheel ({wheel_mass} kg, {wheel_spin_inertia} kg m2)")]
    RingHeavierThanWheel { ring_mass: f64, ring_spin_inertia: f64, wheel_mass: f64, wheel_spin_inertia: f64 },
    #[error(transparent)]
    Tire(#[from] TireError),
    #[error("body.mass: the static load of wheel {wheel}, {:.1} kN (body mass, unsprung mass, CG position), is more than its tyre carries at half its radius deflected ({:.1} kN by the tyre file's load curve)", load / 1e3, capacity / 1e3)]
    Overloaded { wheel: &'static str, load: f64, capacity: f64 },
    /// (The road's error follows as the source.)
    #[error("[road]")]
    Road(#[from] RoadError),
    /// A manoeuvre's road that cannot be built, named with the manoeuvre file (the road's error follows).
    #[error("{file}: [road]")]
    ManeuverRoad { file: String, source: RoadError },
    #[error("[road]: {0}")]
    RoadSpec(toml::de::Error),
    #[error(transparent)]
    Maneuver(#[from] ManeuverError),
    #[error(transparent)]
    Record(#[from] RecordError),
    /// Writing the samples of a run as it runs (the error names the file).
    #[error("{0}")]
    Output(std::io::Error),
    /// A vehicle file's parameters that cannot build the model, named with the file (the cause follows).
    #[error("{file}")]
    InVehicle { file: String, source: Box<SimError> },
    /// A state not finite, or a wheel far into or above the road, with the likely cause.
    #[error(transparent)]
    Implausible(#[from] Implausible),
}
