//! Damper asymmetry beyond the F–v table (thesis ch. 4, damper characteristic): extra compression damping
//! Δc·max(v_d, 0) at the damper, v_d = MR_d ż, so at the wheel F = MR_d Δc max(MR_d ż, 0). The amplitude is Δc
//! itself (N s/m, either sign: less compression damping than the table is as possible as more). No memory.
//!
//! The smallest complete effect: parameters, descriptor, one term at one site.

use crate::params::RelationError;
use super::{BuildContext, Component, CornerMotion, Descriptor, Effect, Screening, SignMeaning};
use crate::params;
use crate::rig::Rig;

params! {
    /// Damper asymmetry beyond the F-v table.
    pub struct DamperAsymmetry {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 600.0 => real("N s/m", -1e4, 1e4, "extra compression damping Δc at the damper, F = Δc·max(v, 0)"),
    }
}

impl Effect for DamperAsymmetry {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "damper_asymmetry",
        group_doc: "damper asymmetry: extra compression damping (thesis ch. 4)",
        models: "extra compression damping Δc·max(v, 0) at the damper",
        thesis: "ch. 4, damper characteristic",
        signature: "residual proportional to velocity in one half-plane only; non-zero mean force under a symmetric sine",
        isolated_by: "suspension_bench (sine sweeps)",
        acts_in: &[Component::Corner],
        split: true,
        acts_with: None,
        screening: Some(Screening {
            sign: Some(SignMeaning { positive: "Δc > 0, extra compression damping", negative: "Δc < 0, less compression damping than the table" }),
            velocity_curve: true,
            ..Screening::linear(&[Rig::SuspensionBench], 100.0)
        }),
    };
    type Memory = ();
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }

    fn wheel_force(&self, a: f64, _: &(), _: &(), m: &CornerMotion) -> Option<f64> {
        let mr = m.damper.motion_ratio();
        Some(mr * a * (mr * m.rate).max(0.0))
    }
}
