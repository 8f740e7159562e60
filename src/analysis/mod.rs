//! Analysis pipeline: compare, locate, diagnose, fit, report (docs/architecture.md §8). Each stage is a function
//! of data, usable from the CLI and from tests.
//!
//! - [`fit`]: bounded Levenberg–Marquardt least squares with parameter uncertainty (generic).
//! - [`bench_fit`]: identification of the suspension bearing characteristic from uniaxial bench records, static
//!   parameters (spring rate, strut friction) first, then dynamic ones (damper scale, damper asymmetry).
//! - [`fancher_fit`]: identification of Fancher hysteresis envelopes and β, one-shot and step by step.
//! - [`spectrum`]: Welch residual spectra and their coherence with the inputs (for `compare`).
//! - [`drift`]: slow sensor drift as a nuisance of the diagnosis.
//! - [`kc_fit`]: a corner's K&C curves, compliances and K&C hysteresis from a kc_rig record, in one shot.
pub mod add_effect;
pub mod bench_fit;
pub mod candidates;
pub mod channel_units;
pub mod compare;
pub mod diagnose;
pub mod differentiate;
pub mod drift;
pub mod error;
pub mod experiment;
pub mod fancher_fit;
pub mod fit;
pub mod free_curve;
pub mod iso18571;
pub mod kc_fit;
pub mod keys;
pub mod metrics;
pub mod plot;
pub mod problem;
pub mod rainflow;
pub mod report;
pub mod residual_tests;
pub mod sensors;
pub mod shape_scan;
pub mod spectrum;
pub mod staging;
pub mod study;
pub mod synthetic;
pub mod unexplained;
pub mod vehicle_sensors;
