//! Force transfer through the guiding mechanism (thesis ch. 2, suspension guiding-mechanism model; docs/physics.md
//! §4.3): the tyre wrench reaches the travel through the two-force rods by virtual work,
//! Q_z = F_z ∂z_cp/∂z + a (F_x ∂x_cp/∂z + F_y ∂y_cp/∂z + M·∂θ/∂z), the slopes of the K&C curves re-evaluated at
//! every travel; brake forces at the contact patch (anti-dive, anti-lift), inboard drive at the wheel centre
//! (anti-squat). Structural: `sim::assembly::corner` applies the amplitude in the corner's loads; a = 0 puts
//! roll and pitch centres at the ground. On by default: part of the core model. No memory.

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// Force transfer through the guiding mechanism (two-force rods), varying with travel, with the anti-dive /
    /// anti-squat split: the virtual-work coupling of the horizontal tyre forces and the tyre moments into the
    /// wheel travel (`model::suspension` module doc, docs/physics.md §4.3). On by default: it is part of the thesis's
    /// core model; switching it off gives a model whose links carry the horizontal forces horizontally.
    pub struct ForceTransfer {
        enabled: bool = true => flag("", 0.0, 1.0, "switch the effect on (on by default: part of the core model)"),
        amplitude: f64 = 1.0 => real("-", 0.0, 2.0, "scale on the rod angles tan θ = ∂y_cp/∂z, tan φ = ∂x_cp/∂z (1 = the K&C curves' slopes; 0 = roll and pitch centres at the ground: no jacking, anti-dive or anti-squat)"),
    }
}

impl Effect for ForceTransfer {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "force_transfer",
        group_doc: "force transfer through the guiding mechanism: jacking, anti-dive, anti-squat, varying with travel (thesis ch. 2)",
        models: "two-force-rod transfer of the tyre wrench into the travel by virtual work, Q_z = F_z + a (F_x ∂x_cp/∂z + F_y ∂y_cp/∂z + M_tyre·∂θ/∂z), slopes re-evaluated at every travel; brake force at the contact patch (anti-dive, anti-lift), inboard drive at the wheel centre (anti-squat)",
        thesis: "ch. 2, suspension guiding-mechanism model (roll-centre theory)",
        signature: "spring-path force off by F_y tan θ in cornering (jacking: body heave growing with a_y) and by F_x tan φ in braking and traction (dive and squat too large by the anti-dive / anti-squat share); nothing at constant speed straight ahead",
        isolated_by: "vehicle braking and steady cornering (pitch, heave); kc_rig lateral and longitudinal force compliance",
        acts_in: &[Component::Corner],
        split: true,
        acts_with: None,
        screening: Some(Screening::linear(&[Rig::Vehicle], 0.2)),
    };
    type Memory = ();
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }
}
