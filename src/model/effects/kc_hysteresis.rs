//! K&C hysteresis (thesis ch. 5, K&C correction model with hysteresis): Fancher loops (`fancher`, docs/physics.md
//! §3.3) of toe, camber and the wheel centre's lateral and longitudinal position, against the travel and
//! against the contact forces (toe, camber and lateral position against the lateral force towards the vehicle
//! centre, longitudinal position against the longitudinal force), between envelopes ±h/2 about the midline (the
//! K&C curve and compliance). Structural: the corner's pose adds the offsets (`EffectState::kc_total`), held
//! over a step like the compliance; updated after each step from the travel and from the held contact forces.
//! Not in the split packaging.

use crate::params::RelationError;
use super::{BuildContext, Component, Descriptor, Effect, Screening};
use crate::params;
use crate::rig::Rig;

params! {
    /// K&C hysteresis: Fancher loops of toe, camber and wheel-centre position against travel and force.
    pub struct KcHysteresis {
        enabled: bool = false => flag("", 0.0, 1.0, "switch the effect on"),
        amplitude: f64 = 1.0 => real("-", 0.0, 10.0, "scale on the loop heights"),
        toe_loop: f64 = 0.0015 => real("rad", 0.0, 0.05, "height of the toe-travel loop (upper minus lower envelope)"),
        camber_loop: f64 = 0.0015 => real("rad", 0.0, 0.05, "height of the camber-travel loop"),
        lateral_loop: f64 = 0.0008 => real("m", 0.0, 0.05, "height of the loop of wheel-centre lateral position against travel"),
        longitudinal_loop: f64 = 0.0010 => real("m", 0.0, 0.05, "height of the loop of wheel-centre longitudinal position against travel"),
        beta: f64 = 0.004 => real("m", 1e-5, 0.2, "Fancher transition length β: travel after a reversal to reach the other envelope within e^-1"),
        toe_force_loop: f64 = 0.0005 => real("rad", 0.0, 0.05, "height of the toe loop against the lateral force towards the vehicle centre"),
        camber_force_loop: f64 = 0.0005 => real("rad", 0.0, 0.05, "height of the camber loop against the lateral force"),
        lateral_force_loop: f64 = 0.0002 => real("m", 0.0, 0.05, "height of the loop of wheel-centre lateral position against the lateral force"),
        longitudinal_force_loop: f64 = 0.0003 => real("m", 0.0, 0.05, "height of the loop of wheel-centre longitudinal position against the longitudinal force"),
        beta_force: f64 = 300.0 => real("N", 1.0, 1e5, "Fancher transition in force: force change after a reversal to reach the other envelope within e^-1"),
    }
}

/// The loops' memory per corner.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct KcMemory {
    /// Offsets from the midline against travel per corner: toe, camber (rad), lateral, longitudinal (m).
    pub offset: [[f64; 4]; 4],
    /// Travel at the last update and its direction (+1 rising, −1 falling) per corner.
    pub travel: [f64; 4],
    pub direction: [f64; 4],
    /// Offsets against force per corner (toe, camber, lateral, longitudinal), the last lateral (towards the
    /// centre) and longitudinal contact force (N) and their directions of change.
    pub force_offset: [[f64; 4]; 4],
    pub force: [[f64; 2]; 4],
    pub force_direction: [[f64; 2]; 4],
}

impl KcMemory {
    /// Offsets of corner i, against travel and against force together.
    pub fn total(&self, i: usize) -> [f64; 4] {
        std::array::from_fn(|j| self.offset[i][j] + self.force_offset[i][j])
    }
}

impl super::memory::Memory for KcMemory {
    const LEN: usize = 16 + 4 + 4 + 16 + 8 + 8;
    fn write(&self, out: &mut Vec<f64>) {
        out.extend(self.offset.iter().flatten());
        out.extend_from_slice(&self.travel);
        out.extend_from_slice(&self.direction);
        out.extend(self.force_offset.iter().flatten());
        out.extend(self.force.iter().flatten());
        out.extend(self.force_direction.iter().flatten());
    }
    fn read(s: &[f64]) -> Self {
        use super::memory::Memory;
        Self {
            offset: Memory::read(&s[0..16]),
            travel: Memory::read(&s[16..20]),
            direction: Memory::read(&s[20..24]),
            force_offset: Memory::read(&s[24..40]),
            force: Memory::read(&s[40..48]),
            force_direction: Memory::read(&s[48..56]),
        }
    }
}

impl KcHysteresis {
    /// Loop heights (toe, camber, lateral, longitudinal) scaled by the amplitude.
    pub fn heights(&self, amplitude: f64) -> [f64; 4] {
        [self.toe_loop, self.camber_loop, self.lateral_loop, self.longitudinal_loop].map(|h| amplitude * h)
    }

    /// Fancher update of corner i's offsets against travel for a travel `z` at the end of a step.
    pub fn update_travel(&self, amplitude: f64, mem: &mut KcMemory, i: usize, z: f64) {
        fancher_step(&mut mem.offset[i], &self.heights(amplitude), self.beta, z - mem.travel[i], &mut mem.direction[i]);
        mem.travel[i] = z;
    }

    /// Fancher update of corner i's offsets against force for the carrier-frame contact forces `f` (lateral
    /// towards the vehicle centre, longitudinal) at the end of a step: toe, camber and lateral position loop
    /// against the lateral force, longitudinal position against the longitudinal force (transition `beta_force`).
    pub fn update_force(&self, amplitude: f64, mem: &mut KcMemory, i: usize, f: [f64; 2]) {
        let lateral = [self.toe_force_loop, self.camber_force_loop, self.lateral_force_loop].map(|h| amplitude * h);
        let (offsets, old, direction) = (&mut mem.force_offset[i], mem.force[i], &mut mem.force_direction[i]);
        fancher_step(&mut offsets[..3], &lateral, self.beta_force, f[0] - old[0], &mut direction[0]);
        fancher_step(&mut offsets[3..], &[amplitude * self.longitudinal_force_loop], self.beta_force, f[1] - old[1], &mut direction[1]);
        mem.force[i] = f;
    }
}

/// One Fancher step (docs/physics.md §3.3) of offsets from the midline, envelopes ±h/2, for an input change dx:
/// o ← e + (o − e)·exp(−|dx|/β), e = ±h/2 by the direction of motion (kept through dx = 0).
fn fancher_step(offsets: &mut [f64], heights: &[f64], beta: f64, dx: f64, direction: &mut f64) {
    if dx == 0.0 {
        return;
    }
    *direction = dx.signum();
    let decay = (-dx.abs() / beta).exp();
    for (o, h) in offsets.iter_mut().zip(heights) {
        let env = 0.5 * h * *direction;
        *o = env + (*o - env) * decay;
    }
}

impl Effect for KcHysteresis {
    const DESCRIPTOR: Descriptor = Descriptor {
        name: "kc_hysteresis",
        group_doc: "K&C correction with Fancher hysteresis against travel (thesis ch. 5)",
        models: "Fancher loops of toe, camber and wheel-centre position against travel and against the contact forces, between upper and lower envelopes (midline = the K&C curve and compliance)",
        thesis: "ch. 5, K&C correction model with hysteresis (Fancher formula, one-shot fit)",
        signature: "rate-independent loop of toe/camber against travel; after a reversal the error decays over a travel β (exponential, not a step)",
        isolated_by: "kc_rig (bounce)",
        acts_in: &[Component::Corner],
        split: false,
        acts_with: None,
        screening: Some(Screening { shape: &["beta", "beta_force"], ..Screening::linear(&[Rig::KcRig], 0.2) }),
    };
    type Memory = KcMemory;
    type Built = ();

    crate::effect_switch!();

    fn build(&self, _: &BuildContext) -> Result<(), RelationError> {
        Ok(())
    }
}
