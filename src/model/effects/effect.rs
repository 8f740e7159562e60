//! The seam every effect plugs into. An effect is its parameter group (a `params!` struct with the switch
//! `enabled` and the `amplitude` whose zero is the model without it) implementing [`Effect`]: its descriptor,
//! its memory, what it precomputes when the vehicle is built, and its terms at the sites it acts on. The sites
//! call every switched-on effect through the catalogue's dispatch (`EffectsParams::wheel_force`, ...), in
//! catalogue order; an effect that does not act at a site keeps the default (no term).
//!
//! Effects that change a component's structure rather than add a term (the rigid-ring carcass, the K&C
//! hysteresis offsets in the corner's pose, the relaxation lengths, the force transfer through the links, the
//! freeplay in the torsion bar) are read by that component through their parameters and `active()`; their
//! memory still lives in the catalogue's state.

use super::descriptor::Descriptor;
use super::memory::Memory;
use crate::model::steering::SteeringParams;
use crate::model::suspension::damper::Damper;
use crate::model::suspension::spring::Spring;
use crate::params::{Params, RelationError};

/// A corner's suspension as its effects see it in one evaluation or after one step.
#[derive(Debug, Clone, Copy)]
pub struct CornerMotion<'a> {
    /// Corner index (`Corner::index`).
    pub index: usize,
    /// Wheel travel (m, jounce +) and its rate (m/s).
    pub travel: f64,
    pub rate: f64,
    /// The corner's damper (motion ratio and F–v table) and spring.
    pub damper: &'a Damper,
    pub spring: &'a Spring,
    /// The integration step the term is taken over, or that has just ended (s).
    pub step: f64,
}

/// The rack as the steering effects see it in one evaluation or after one step.
#[derive(Debug, Clone, Copy)]
pub struct RackMotion<'a> {
    /// Rack travel (m, + steers left) and its rate (m/s).
    pub rack: f64,
    pub rate: f64,
    pub steering: &'a SteeringParams,
    pub step: f64,
    /// Torsion-bar torque (N m) and vehicle speed (m/s): read by the memory updates only (the assist's target);
    /// 0 in an evaluation.
    pub torsion_bar: f64,
    pub speed: f64,
}

/// What an effect may read when the vehicle is built.
pub struct BuildContext<'a> {
    /// The corners' dampers, `Corner::ALL` order.
    pub dampers: &'a [Damper; 4],
}

/// The switch and amplitude every effect has.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Switch {
    pub enabled: bool,
    pub amplitude: f64,
}

/// One effect of the catalogue (module doc). Terms are forces at the wheel (N, + pushes the wheel down) and at
/// the rack (N, + steers left), scaled by the amplitude `a` the caller passes (never 0).
pub trait Effect: Params + Default + Clone + PartialEq + std::fmt::Debug {
    const DESCRIPTOR: Descriptor;
    /// What the effect remembers from one step to the next.
    type Memory: Memory;
    /// What it precomputes from its parameters when the vehicle is built.
    type Built: Clone + std::fmt::Debug;

    fn switch(&self) -> Switch;
    fn switch_mut(&mut self) -> (&mut bool, &mut f64);

    /// The amplitude when the effect is on, else 0 (so "off" and "amplitude 0" are the same model).
    fn active(&self) -> f64 {
        let s = self.switch();
        if s.enabled {
            s.amplitude
        } else {
            0.0
        }
    }

    /// Precomputes what the terms need; the error names the parameters by their whole key (`effects.<name>...`,
    /// or another group's key the effect needs something of).
    fn build(&self, ctx: &BuildContext) -> Result<Self::Built, RelationError>;

    /// Relations between the effect's parameters that single bounds cannot express, keys relative to the effect.
    fn validate(&self) -> Result<(), RelationError> {
        Ok(())
    }

    /// An additive suspension force at the wheel, parallel to spring and damper.
    fn wheel_force(&self, _a: f64, _built: &Self::Built, _mem: &Self::Memory, _m: &CornerMotion) -> Option<f64> {
        None
    }

    /// The damper path's force at the wheel when the effect replaces the damper's own F–v (a mount in series).
    fn damper_force(&self, _a: f64, _mem: &Self::Memory, _m: &CornerMotion) -> Option<f64> {
        None
    }

    /// The memory after a step of the corner that ended at `m`.
    fn after_corner_step(&self, _a: f64, _mem: &mut Self::Memory, _m: &CornerMotion) {}

    /// An additive force at the rack.
    fn rack_force(&self, _a: f64, _mem: &Self::Memory, _m: &RackMotion) -> Option<f64> {
        None
    }

    /// The memory after a step of the steering that ended at `m`.
    fn after_steering_step(&self, _a: f64, _mem: &mut Self::Memory, _m: &RackMotion) {}
}

/// The two `Switch` accessors of an effect whose parameter struct has the fields `enabled` and `amplitude`.
#[macro_export]
macro_rules! effect_switch {
    () => {
        fn switch(&self) -> $crate::model::effects::Switch {
            $crate::model::effects::Switch { enabled: self.enabled, amplitude: self.amplitude }
        }
        fn switch_mut(&mut self) -> (&mut bool, &mut f64) {
            (&mut self.enabled, &mut self.amplitude)
        }
    };
}
