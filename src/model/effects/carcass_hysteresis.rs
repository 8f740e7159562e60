//! The rate-independent (Dahl) hysteresis of the ring carcass (thesis ch. 3, nonlinear hysteretic carcass), as
//! an effect of its own so its absence can be diagnosed: the amplitude scales the ring's Dahl forces and
//! moments in all six directions, F_h = a·Fh·z, dz/dd = (1 − z sgn ḋ)/δh. Acts only where `carcass` is on. On by
//! default: the ring's data include it. Structural (`Ring` is built with the scaled hysteresis); no memory of
//! its own (the carcass holds the Dahl states).

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// The rate-independent (Dahl) hysteresis of the ring carcass, as an effect of its own so its absence can be
    /// diagnosed; acts only where the `carcass` effect is on. On by default: the ring's data include it.
    pub struct CarcassHysteresis {
        enabled: bool = true => flag("", 0.0, 1.0, "switch the effect on (on by default; no effect without the carcass)"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the ring's Dahl hysteresis forces and moments in all six directions (0 = elastic and viscous carcass only)"),
    }
}

impl Effect for CarcassHysteresis {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "carcass_hysteresis",
        group_doc: "carcass hysteresis: the ring's Dahl loops in six directions (thesis ch. 3)",
        models: "Dahl hysteresis of the ring carcass in all six directions, F_h = a·Fh·z, dz/dd = (1 − z sgn ḋ)/δh: a load-unload loop of width 2 a Fh independent of rate (with the carcass on)",
        thesis: "ch. 3, nonlinear hysteretic carcass",
        signature: "wheel-load error in phase with the deflection rate's sign, not its size: the same loop width at every frequency of a sweep (viscous damping's grows with frequency)",
        isolated_by: "tire_rig (vertical sweep, load-unload)",
        acts_in: &[Component::Tire],
        split: false,
        acts_with: Some("carcass"),
        screening: Some(Screening::linear(&[Rig::TireRig], 0.2)),
    };
    type Memory = ();
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }
}
