//! Digressive damper: a blow-off valve that opens at a knee velocity (thesis ch. 4, damper characteristic; a
//! real damper's valving is digressive, its F–v curve flattening above a knee). Beyond the knee v_k (damper
//! velocity, either direction) the valve takes the share a of the F–v table's force rise off:
//! F_d(v) → F_d(v) − a·(F_d(v) − F_d(v_k sgn v)) for |v| > v_k, v = MR_d ż, so at the wheel the term is
//! −MR_d a (F_d(v) − F_d(v_k sgn v)). a = 0 is the table itself, a = 1 a flat force beyond the knee. No memory.
//! Limits: one knee for both directions; with a top mount the term is taken at MR_d ż (in parallel, as the
//! damper asymmetry), not at the rod velocity.

use super::{BuildContext, Component, CornerMotion, Descriptor, Effect, Grid, LookAlike, Screening, ShapeScan};
use crate::params;
use crate::params::RelationError;
use crate::rig::Rig;

params! {
    /// Digressive damper (blow-off valve).
    pub struct DamperBlowOff {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 0.5 => real("-", 0.0, 1.0, "share of the F-v table's force rise beyond the knee the valve takes off (1 = flat beyond it)"),
        knee: f64 = 0.15 => real("m/s", 0.02, 2.0, "damper velocity at which the blow-off valve opens (both directions)"),
    }
}

impl Effect for DamperBlowOff {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "damper_blow_off",
        group_doc: "damper blow-off: digressive valving beyond a knee velocity (thesis ch. 4)",
        models: "the F-v table's force rise beyond a knee velocity cut by a share a (a digressive damper)",
        thesis: "ch. 4, damper characteristic",
        signature: "residual zero below a damper velocity, then growing with |v| against the damper force; the fastest rate bins of the residual map light up",
        isolated_by: "suspension_bench (sine strokes at damper velocities either side of the knee)",
        acts_in: &[Component::Corner],
        split: true,
        acts_with: None,
        screening: Some(Screening {
            scan: &[ShapeScan { key: "knee", grid: Grid::Factors(&[0.33, 0.5, 0.7, 1.0, 1.4, 2.0]) }],
            shape: &["knee"],
            velocity_curve: true,
            look_alikes: &[LookAlike { other: Some("strut_friction"), separate_by: "strokes at several damper-velocity amplitudes (a blow-off acts only above its knee, friction at every reversal)" }],
            ..Screening::linear(&[Rig::SuspensionBench], 0.2)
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
        let v = mr * m.rate;
        if v.abs() <= self.knee {
            return Some(0.0);
        }
        let table = m.damper.table();
        Some(-mr * a * (table.eval(v) - table.eval(self.knee * v.signum())))
    }
}
