//! Effects: the thesis's key-link models as named, switchable physical mechanisms (docs/architecture.md §6).
//!
//! Each effect is one file here: its parameters (a `params!` group with the switch `enabled` and one
//! `amplitude` whose zero gives exactly the model without it; all of them vehicle-file keys, `--set` keys and
//! FMU parameters), its [`Descriptor`] (documentation, residual signature, the components it acts in, the records
//! that reveal it and how the diagnosis screens it) and its [`Effect`] implementation (memory, precomputed data,
//! terms at the sites it acts on). The catalogue below lists them once; from that list come the `[effects]`
//! parameter table, the effects' memory ([`EffectState`], updated once per integration step by stable
//! closed-form updates, so the continuous state vector does not change — except for `carcass`, whose 12 ring
//! states per corner always sit in the state vector and stay exactly zero when it is off), `wheelload effects`,
//! the diagnosis's candidate lists and the parameters each subsystem FMU exposes.
//!
//! Adding an effect: a file here with its parameter group, descriptor and `Effect` impl (terms through the
//! hooks of [`effect::Effect`]), and one line `file_name: TypeName,` in the catalogue below (which declares the
//! module too). `DamperAsymmetry` (`damper_asymmetry.rs`) is the smallest complete example.

mod catalogue;
pub mod descriptor;
pub mod effect;
pub mod fancher;
pub mod friction;
pub mod memory;

pub use descriptor::{Component, Descriptor, Grid, LookAlike, Probe, Screening, ShapeScan, SignMeaning};
pub use effect::{BuildContext, CornerMotion, Effect, RackMotion, Switch};
use memory::Memory;

// The catalogue: one line per effect, in the order of the `[effects]` table (and so of the FMU's variables).
crate::effect_catalogue! {
    strut_friction: StrutFriction,
    bump_stop: BumpStop,
    damper_asymmetry: DamperAsymmetry,
    top_mount: TopMount,
    tire_relaxation: TireRelaxation,
    kingpin_friction: KingpinFriction,
    rack_friction: RackFriction,
    steering_assist: SteeringAssist,
    steering_freeplay: SteeringFreeplay,
    kc_hysteresis: KcHysteresis,
    carcass: Carcass,
    carcass_hysteresis: CarcassHysteresis,
    force_transfer: ForceTransfer,
    damper_blow_off: DamperBlowOff,
}

/// The descriptor of the effect of that name.
pub fn descriptor(name: &str) -> Option<&'static Descriptor> {
    CATALOGUE.iter().find(|d| d.name == name)
}

impl EffectsParams {
    /// Whether the named effect acts in this vehicle: on at a non-zero amplitude, and so is the effect it
    /// modifies (`Descriptor::acts_with`).
    pub fn acts(&self, name: &str) -> bool {
        let on = |n: &str| self.active(n).is_some_and(|a| a != 0.0);
        on(name) && descriptor(name).and_then(|d| d.acts_with).is_none_or(on)
    }
}

impl EffectState {
    /// K&C hysteresis offsets of corner i, against travel and against force together.
    pub fn kc_total(&self, i: usize) -> [f64; 4] {
        self.kc_hysteresis.total(i)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn effect_state_round_trips_through_its_flat_form() {
        let v: Vec<f64> = (0..EffectState::LEN).map(|k| k as f64 * 0.5 - 3.0).collect();
        let s = EffectState::from_slice(&v).unwrap();
        assert_eq!(s.to_vec(), v);
        assert!(EffectState::from_slice(&v[1..]).is_none());
    }

    #[test]
    fn catalogue_keys_are_the_descriptors_names() {
        let names: Vec<&str> = CATALOGUE.iter().map(|d| d.name).collect();
        assert_eq!(names, EffectsParams::FIELD_NAMES);
    }

    #[test]
    fn either_sign_exactly_where_the_amplitude_bounds_span_zero() {
        let mut p = EffectsParams::default();
        let flat = crate::params::flatten(&mut p);
        for d in CATALOGUE {
            let Some(s) = d.screening else { continue };
            let key = format!("{}.amplitude", d.name);
            let meta = flat.iter().find(|f| f.key == key).unwrap_or_else(|| panic!("{key}")).meta;
            assert_eq!(s.sign.is_some(), meta.min < 0.0, "{}", d.name);
        }
    }
}
