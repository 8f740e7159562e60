//! Load-dependent tyre relaxation lengths (thesis ch. 3, transient tyre response): the tyre's longitudinal and
//! lateral relaxation lengths σ = σ_nom (σ(Fz)/σ_nom)^a, with σ(Fz) the tyre file's load-dependent lengths and
//! σ_nom their value at the nominal load; a = 0 keeps the nominal-load lengths (the base model), 1 is the
//! file's load dependence. Structural: `tire::contact` reads the amplitude (`ContactSettings`); no memory.

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// Load-dependent tyre relaxation lengths.
    pub struct TireRelaxation {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 5.0, "exponent a of sigma = sigma_nom (sigma(Fz)/sigma_nom)^a: 0 the nominal-load lengths, 1 the tyre file's load-dependent lengths"),
    }
}

impl Effect for TireRelaxation {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "tire_relaxation",
        group_doc: "tyre relaxation length varying with load (thesis ch. 3)",
        models: "relaxation lengths σ = σ_nom (σ(Fz)/σ_nom)^a from the tyre file's σκ(Fz), σα(Fz) (a = amplitude; 1 = the file's load dependence)",
        thesis: "ch. 3, transient tyre response",
        signature: "residual ≈ −τ dF/dt that changes with wheel load; phase error growing with frequency",
        isolated_by: "tire_rig / vehicle step steer",
        acts_in: &[Component::Tire],
        split: true,
        acts_with: None,
        screening: Some(Screening::linear(&[Rig::Vehicle, Rig::TireRig], 0.2)),
    };
    type Memory = ();
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }
}
