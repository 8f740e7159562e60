//! Tyre component: what the road does to one wheel through its contact patch.
//!
//! - [`tir`]: reader for MF-Tyre / ADAMS `.tir` property files (TeimOrbit format, docs/physics.md §2.2),
//!   with `[UNITS]` conversion to SI and errors that name file and line.
//! - [`magic_formula`]: steady-state Magic Formula (MF 5.2 / PAC2002 and MF 6.1, docs/physics.md §2.1):
//!   combined-slip Fx, Fy, Mz, Mx, My at the contact point from (Fz, kappa, alpha, gamma, vx), plus
//!   the characteristics the vehicle needs around it: cornering and slip stiffness, relaxation
//!   lengths (§2.3), vertical force from deflection, effective rolling radius, peak friction, and
//!   left/right mirroring.
//!
//! Axes: ISO 8855 / TYDEX-W contact frame (x forward in the wheel plane, y left, z up), SI units.
//! - [`contact`]: the transient contact-slip model (first-order relaxation of kappa and alpha,
//!   docs/physics.md §2.3) built on top of [`MagicFormula`].
//!
//! - [`enveloping`]: the optional effective road of tandem elliptical cams (MF-Swift, §2.4).
//! - [`ring`]: the rigid-ring carcass (the `carcass` effect).
//!
//! The transfer of contact forces to the wheel centre (§2.5) belongs to the vehicle assembly.
//! Limits: single-point contact unless `tire.enveloping` is on, no turn slip, no rim bottoming; see
//! [`magic_formula`] for the full list, which `MagicFormula::from_tir` also reports per file.

pub mod contact;
pub mod enveloping;
pub mod magic_formula;
pub mod ring;
pub mod tir;

pub use magic_formula::{ContactForces, MagicFormula, MfVersion, Side, SlipState};
pub use tir::{TirFile, TirTable, TirValue, TireError};
