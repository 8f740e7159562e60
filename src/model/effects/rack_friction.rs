//! Rack dry friction (thesis ch. 2): LuGre friction in translation at the rack itself (rack-and-pinion mesh,
//! rack bushes and seals), F_rack = −F_LuGre(ẋ_r). Unlike the kingpin friction it does not pass through the tie
//! rods.

use crate::params::RelationError;
use super::friction::LuGreParams;
use super::{BuildContext, Component, Descriptor, Effect, RackMotion, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// Rack dry friction (rack-and-pinion mesh, rack bushes and seals).
    pub struct RackFriction {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the friction force"),
        lugre: LuGreParams = LuGreParams { coulomb: 150.0, stiction: 200.0, stribeck_velocity: 0.002, presliding: 5e-5, viscous: 0.0 } => group("LuGre friction at the rack (force N, rate m/s, deflection m)"),
    }
}

impl Effect for RackFriction {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "rack_friction",
        group_doc: "rack dry friction with stick (thesis ch. 2)",
        models: "dry friction with stick at the rack (LuGre in translation): mesh, bushes and seals",
        thesis: "ch. 2, rack dry friction",
        signature: "steering-torque steps of 2 F_c r_p at steering reversals, independent of the steer curve; torque-angle loop of that width",
        isolated_by: "steering_rig (on-centre weave)",
        acts_in: &[Component::Steering],
        split: true,
        acts_with: None,
        screening: Some(Screening { stick_slip: true, shape: super::friction::SHAPE, ..Screening::linear(&[Rig::Vehicle, Rig::SteeringRig], 0.2) }),
    };
    /// Bristle deflection (m).
    type Memory = f64;
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }

    fn validate(&self) -> Result<(), RelationError> {
        params::Params::check(&self.lugre).map_err(|e| e.within("lugre"))
    }

    fn rack_force(&self, a: f64, bristle: &f64, m: &RackMotion) -> Option<f64> {
        Some(-self.lugre.force(*bristle, m.rate, m.step, a))
    }

    fn after_steering_step(&self, _: f64, bristle: &mut f64, m: &RackMotion) {
        *bristle = self.lugre.bristle_after(*bristle, m.rate, m.step);
    }
}
