//! Strut friction: dry friction of strut seals, guides and bushings with stick (thesis ch. 4, suspension
//! bearing characteristic, transient model with friction), the LuGre element of `friction` at the damper rod.
//! Force at the wheel F = a·MR_d·F_LuGre(v = MR_d ż) (+ pushes the wheel down), bristle updated after each step.

use crate::params::RelationError;
use super::friction::LuGreParams;
use super::{BuildContext, Component, CornerMotion, Descriptor, Effect, LookAlike, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// Strut and bushing dry friction (LuGre), per corner at the damper.
    pub struct StrutFriction {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the friction force (0 = no friction)"),
        lugre: LuGreParams = LuGreParams::default() => group("LuGre friction at the damper rod"),
    }
}

impl Effect for StrutFriction {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "strut_friction",
        group_doc: "strut friction: LuGre dry friction in strut and bushings (thesis ch. 4)",
        models: "dry friction of strut seals, guides and bushings with stick (LuGre): F = σ0 z, ż = v − σ0|v|z/g(v)",
        thesis: "ch. 4, suspension bearing characteristic, transient model with friction",
        signature: "step of 2Fc at every velocity reversal; force-travel loop a rectangle of height 2Fc; largest relative error at small amplitude",
        isolated_by: "suspension_bench (quasi-static triangle wave)",
        acts_in: &[Component::Corner],
        split: true,
        acts_with: None,
        screening: Some(Screening { stick_slip: true, shape: super::friction::SHAPE, scan: super::friction::SHAPE_SCAN,
            look_alikes: &[
                LookAlike {
                    other: Some("damper_asymmetry"),
                    separate_by: "sweeps at several amplitudes and frequencies (friction is rate-independent, asymmetry grows with compression speed)",
                },
                LookAlike { other: Some("bump_stop"), separate_by: "small-stroke cycles inside the jounce clearance (only friction acts there)" },
            ], ..Screening::linear(&[Rig::SuspensionBench], 0.2) }),
    };
    /// Bristle deflection per corner (m, at the damper).
    type Memory = [f64; 4];
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }

    fn validate(&self) -> Result<(), RelationError> {
        params::Params::check(&self.lugre).map_err(|e| e.within("lugre"))
    }

    fn wheel_force(&self, a: f64, _: &(), mem: &[f64; 4], m: &CornerMotion) -> Option<f64> {
        let mr = m.damper.motion_ratio();
        Some(mr * self.lugre.force(mem[m.index], mr * m.rate, m.step, a))
    }

    fn after_corner_step(&self, _: f64, mem: &mut [f64; 4], m: &CornerMotion) {
        let mr = m.damper.motion_ratio();
        mem[m.index] = self.lugre.bristle_after(mem[m.index], mr * m.rate, m.step);
    }
}
