//! Kingpin dry friction (thesis ch. 2): LuGre friction in rotation at each front kingpin (top-mount bearing,
//! ball joints), on the kingpin rate δ̇ = g ẋ_r with g = ∂δ/∂x_r the steer curve's slope, reacted at the rack
//! through the same slope: F_rack = −Σ g·T_LuGre(g ẋ_r). It reaches the rack through the tie rods (the
//! steering rig's tie-rod force carries it), where the rack's own friction does not.

use crate::params::RelationError;
use super::friction::LuGreParams;
use super::{BuildContext, Component, Descriptor, Effect, LookAlike, RackMotion, Screening};
use crate::model::steering::SteeringParams;
use crate::params;
use crate::rig::Rig;

params! {
    /// Kingpin dry friction (top-mount bearing, ball joints).
    pub struct KingpinFriction {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the friction torque"),
        lugre: LuGreParams = LuGreParams { coulomb: 3.0, stiction: 4.0, stribeck_velocity: 0.01, presliding: 5e-4, viscous: 0.0 } => group("LuGre friction per kingpin (torque N.m, rate rad/s, deflection rad)"),
    }
}

/// The two front wheels: left (+1), right (−1), the order of the memory.
const SIDES: [f64; 2] = [1.0, -1.0];

impl KingpinFriction {
    /// Both kingpins' friction reflected to the rack (N, + steers left) at amplitude `a`.
    pub fn at_rack(&self, a: f64, bristles: &[f64; 2], steering: &SteeringParams, rack: f64, rack_rate: f64, h: f64) -> f64 {
        SIDES
            .into_iter()
            .enumerate()
            .map(|(k, side)| {
                let (_, g) = steering.wheel_angle(rack, side);
                -g * self.lugre.force(bristles[k], g * rack_rate, h, a)
            })
            .sum()
    }
}

impl Effect for KingpinFriction {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "kingpin_friction",
        group_doc: "kingpin dry friction with stick (thesis ch. 2)",
        models: "dry friction with stick at each kingpin (LuGre in rotation), reacted through the steer curve at the rack",
        thesis: "ch. 2, kingpin dry friction",
        signature: "torque steps at steering-rate reversals; flat on-centre dead band; loop width 2Tf in torque-angle",
        isolated_by: "steering_rig (on-centre weave)",
        acts_in: &[Component::Steering],
        split: true,
        acts_with: None,
        screening: Some(Screening {
            stick_slip: true,
            shape: super::friction::SHAPE,
            look_alikes: &[LookAlike {
                other: Some("rack_friction"),
                separate_by: "the tie-rod force (steer.tie_rod_force on the steering rig: it carries the kingpins' friction, not the rack's) or a kingpin's rotation against the rack (at the rack both are dry friction on its travel)",
            }],
            ..Screening::linear(&[Rig::Vehicle, Rig::SteeringRig], 0.2)
        }),
    };
    /// Bristle deflection per front kingpin, left then right (rad).
    type Memory = [f64; 2];
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }

    fn validate(&self) -> Result<(), RelationError> {
        params::Params::check(&self.lugre).map_err(|e| e.within("lugre"))
    }

    fn rack_force(&self, a: f64, mem: &[f64; 2], m: &RackMotion) -> Option<f64> {
        Some(self.at_rack(a, mem, m.steering, m.rack, m.rate, m.step))
    }

    fn after_steering_step(&self, _: f64, mem: &mut [f64; 2], m: &RackMotion) {
        for (k, side) in SIDES.into_iter().enumerate() {
            let (_, g) = m.steering.wheel_angle(m.rack, side);
            mem[k] = self.lugre.bristle_after(mem[k], g * m.rate, m.step);
        }
    }
}
