//! The generic FMI 2.0 co-simulation layer, written once for every model (the role of the Reference FMUs'
//! fmi2Functions.c + cosimulation.c). It holds no physics: a model implements [`model::CoSimModel`], and
//! `fmi2Instantiate` builds it with a model factory the packaging crate provides (`abi::ModelFactory`, exported
//! with `export_fmi2_instantiate!`; wheelload's is `fmu::factory`).
//!
//! - [`model`]: the contract with the models (variable table, do_step, state bytes).
//! - [`abi`]: the 34 exported `fmi2…` C functions; pointer checks, `catch_unwind`, then [`instance`].
//! - [`instance`]: one instance: the FMI 2.0 CS state machine and argument rules, free of C types.
//! - [`snapshot`]: the FMU state (fmi2FMUstate) and its versioned serialized byte format.
//! - [`registry`]: which instances and FMU states are live (handed to C, not yet freed), so that a freed or
//!   foreign pointer is recognised without reading through it.
//! - [`state_bytes`]: the byte format of a model's part of that state (magic, version, values).
//! - [`table`]: value references of a table ordered parameters, inputs, outputs.
//! - [`logging`]: the importer's logger, loggingOn and the log categories ([`logging::LOG_CATEGORIES`]).
//! - [`uri`]: fmuResourceLocation (`file:` URI) → directory path.
//! - [`status`]: fmi2Status as a Rust enum.
//! - [`toy`]: a toy oscillator model for the layer's tests.
//!
//! State: each instance owns all of its state (no model state is shared between instances). The one
//! process-wide structure is the [`registry`] of live pointers: bookkeeping of addresses, behind a lock.
//!
//! Unsafe code: only [`abi`] (the C boundary) and [`registry`] (the pointers handed to C) and the logger's call
//! into the importer ([`logging`]) use `unsafe`; every `unsafe` block says why it is sound in a `// SAFETY:`
//! comment (`clippy::undocumented_unsafe_blocks`, denied crate-wide), and every `unsafe fn` its contract in
//! `# Safety`.
//!
//! For modelDescription.xml: `<LogCategories>` from [`logging::LOG_CATEGORIES`], the `<CoSimulation>`
//! capability attributes from [`abi::COSIMULATION_CAPABILITIES`].
pub mod abi;
pub mod feedthrough;
pub mod instance;
pub mod logging;
pub mod model;
pub mod registry;
pub mod snapshot;
pub mod source_id;
pub mod state_bytes;
pub mod status;
pub mod table;
#[doc(hidden)]
pub mod toy;
pub mod uri;
