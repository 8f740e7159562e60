//! Assembly, integration, manoeuvres, recording.
pub mod assembly;
pub mod equilibrium;
pub mod error;
pub mod inputs;
pub mod integrator;
pub mod interface;
pub mod maneuver;
pub mod metrics;
pub mod outputs;
pub mod plausibility;
pub mod record;
pub mod record_sink;
pub mod rigs;
pub mod run;
pub mod simulation;
pub mod subsystem;
pub mod track_watch;
