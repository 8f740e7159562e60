//! The generic FMI 2.0 co-simulation layer, written once for every model (the role of the Reference FMUs'
//! fmi2Functions.c + cosimulation.c). It holds no physics: a model implements [`model::CoSimModel`], and
//! `fmi2Instantiate` builds it with a model factory the packaging crate provides (`abi::ModelFactory`, exported
//! with `export_fmi2_instantiate!`; wheelload's is `fmu::factory`).
//!
//! - [`model`]: the contract with the models (variable table, do_step, state bytes).
//! - [`abi`]: the 34 exported `fmi2…` C functions; pointer checks, `catch_unwind`, then [`instance`].
//! - [`instance`]: one instance: the FMI 2.0 CS state machine and argument rules, free of C types.
//! - [`snapshot`]: the FMU state (fmi2FMUstate) and its versioned serialized byte format.
//! - [`state_bytes`]: the byte format of a model's part of that state (magic, version, values).
//! - [`table`]: value references of a table ordered parameters, inputs, outputs.
//! - [`logging`]: the importer's logger, loggingOn and the log categories ([`logging::LOG_CATEGORIES`]).
//! - [`uri`]: fmuResourceLocation (`file:` URI) → directory path.
//! - [`status`]: fmi2Status as a Rust enum.
//! - [`toy`]: a toy oscillator model for the layer's tests.
//!
//! For modelDescription.xml: `<LogCategories>` from [`logging::LOG_CATEGORIES`], the `<CoSimulation>`
//! capability attributes from [`abi::COSIMULATION_CAPABILITIES`].
pub mod abi;
pub mod instance;
pub mod logging;
pub mod model;
pub mod snapshot;
pub mod state_bytes;
pub mod status;
pub mod table;
#[doc(hidden)]
pub mod toy;
pub mod uri;
