//! Tyre carcass as a rigid ring on the rim (thesis ch. 3, pneumatic tyre model considering the nonlinear
//! characteristic of the carcass; `model::tire::ring`): belt and tread as a rigid body on the rim in six
//! directions, with an asymmetric, progressive, hysteretic and damped carcass and a residual contact stiffness
//! in series. Structural: the vehicle evaluates the contact at the ring when the amplitude (the free fraction of
//! the ring) is above 0; the ring's 12 states per corner are in the continuous state, its Dahl memory here.
//! Not in the split packaging (its states couple tyre and corner).

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, Screening};
use crate::model::tire::ring::{RingHysteresis, RingParams};
use crate::params;
use crate::rig::Rig;

params! {
    /// Tyre carcass as a rigid ring on the rim (`model::tire::ring`): belt modes, nonlinear hysteretic carcass.
    pub struct Carcass {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 1.0, "fraction of the ring that is free (0 = rigid tyre, 1 = full rigid-ring carcass)"),
        ring: RingParams = RingParams::default() => group("rigid-ring data (the residual stiffness is recomputed from the tyre file's vertical stiffness)"),
    }
}

impl Effect for Carcass {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "carcass",
        group_doc: "tyre carcass: rigid ring with nonlinear hysteretic carcass (thesis ch. 3)",
        models: "rigid ring (belt + tread) on the rim in six directions: asymmetric, progressive, Dahl-hysteretic and viscous carcass; residual vertical spring to the road; contact evaluated at the ring",
        thesis: "ch. 3, pneumatic tyre model considering the nonlinear characteristic of the carcass",
        signature: "peak wheel-load error on short obstacles; resonance near 40–80 Hz in the wheel-load spectrum; load-unload loop",
        isolated_by: "tire_rig",
        acts_in: &[Component::Tire, Component::Corner],
        split: false,
        acts_with: None,
        screening: Some(Screening::linear(&[Rig::TireRig], 0.2)),
    };
    /// The ring's Dahl hysteresis memory per corner.
    type Memory = [RingHysteresis; 4];
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }
}
