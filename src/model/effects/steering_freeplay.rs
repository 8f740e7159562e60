//! Steering freeplay (thesis ch. 2, steering system): an angular lash b in series with the torsion bar (column
//! joints, rack mesh). Structural: the torsion-bar law `SteeringParams::torsion_bar_torque` takes the amplitude
//! as its lash (no torque inside ±(b/2 − b/8) of twist, flanks taking up C¹ over ±b/8 about the band edge).
//! No memory.

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, Probe, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// Freeplay (lash) in the steering column and rack mesh.
    pub struct SteeringFreeplay {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 0.017 => real("rad", 0.0, 0.5, "total angular freeplay at the steering wheel (1 deg; 0 = none)"),
    }
}

impl Effect for SteeringFreeplay {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "steering_freeplay",
        group_doc: "steering freeplay: lash in series with the torsion bar (thesis ch. 2)",
        models: "angular lash b in series with the torsion bar: T_tb = k_tb (Δθ − sgn(Δθ) b/2) + c_tb Δθ̇ beyond |Δθ| = b/2 + b/8, 0 inside b/2 − b/8, C¹ flank take-up between",
        thesis: "ch. 2, steering system (freeplay)",
        signature: "flat zero-torque band of width b around each steering reversal in torque against angle; the rack lags the wheel by b/2",
        isolated_by: "steering_rig (slow angle sweep)",
        acts_in: &[Component::Steering],
        split: true,
        acts_with: None,
        // The response to a lash is far from linear in it: the secant over a fraction of the typical lash points
        // the wrong way once the torsion-bar rate has re-tuned, so it is probed over the whole typical lash.
        screening: Some(Screening { probe: Probe::Secant, stick_slip: true, ..Screening::linear(&[Rig::SteeringRig], 0.0) }),
    };
    type Memory = ();
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }
}
