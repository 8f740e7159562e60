//! wheelload: a characteristics-based (K&C) full-vehicle model of the dynamic loads at each wheel centre.
//!
//! Layout (docs/architecture.md):
//! - [`params`]: the parameter table mechanism (one declaration per parameter: key, unit, bounds, default, doc).
//! - [`ports`]: the port table (inputs, outputs, parameters, states) that the CLI, the CSV writer and the FMU share.
//! - [`rig`]: the kinds of experiment (test rigs and the vehicle), shared by the effect descriptors and the analysis.
//! - [`model`]: the physics components (body, suspension, tire, steering, driveline, road).
//! - [`sim`]: assembly of the full vehicle, the integrator, manoeuvres and drivers, recording.
//! - [`sweep`]: design-of-experiment and durability sweeps over many runs.
//! - [`output`]: which paths an output may replace.
// `!(x > 0.0)` is how this crate rejects NaN together with the out-of-range values; `partial_cmp` spelled out
// would hide that intent, not show it.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// Every `unsafe` block says why it is sound (the FMI layer, `fmi::abi`, is where they are), and no unsafe
// operation hides in an `unsafe fn` without a block of its own.
#![deny(clippy::undocumented_unsafe_blocks, unsafe_op_in_unsafe_fn)]

pub mod analysis;
pub mod cli;
pub mod error;
pub mod fmi;
pub mod fmu;
pub mod input;
pub mod model;
pub mod output;
pub mod params;
pub mod ports;
pub mod progress;
pub mod rig;
pub mod sim;
pub mod sweep;
