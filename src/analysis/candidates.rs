//! The diagnosis's candidate effects, from the effect descriptors (`model::effects::CATALOGUE`): which effects a
//! record of each experiment can reveal, how their sensitivity is probed, their amplitudes' bounds (from the
//! parameter table), their typical size and the excitation that separates two look-alikes. Used by `diagnose`
//! and `fit --add`.

use crate::model::effects::{Descriptor, Grid, Probe, CATALOGUE};
use crate::model::vehicle::{Vehicle, VehicleParams};
use crate::params;
use crate::rig::Rig;

/// One candidate effect of a diagnosis.
#[derive(Debug, Clone, Copy)]
pub struct CandidateEffect {
    pub name: &'static str,
    /// The amplitude step of its sensitivity (units of `effects.<name>.amplitude`).
    pub delta: f64,
    /// The amplitude's bounds in the parameter table.
    pub min: f64,
    pub max: f64,
    /// Whether the amplitude may take either sign.
    pub signed: bool,
    pub descriptor: &'static Descriptor,
}

impl CandidateEffect {
    /// A start amplitude strictly inside the bounds (the bounded LM needs one), and a tenth of the span below the
    /// upper bound: the LM's transform flattens the error near a bound, and a one-step amplitude that overshoots
    /// (a blow-off's share at 1.17 of its 0..1) would start it where it cannot move.
    pub fn start(&self, a: f64) -> f64 {
        let span = self.max - self.min;
        a.clamp(self.min + 1e-3 * span, self.max - 0.1 * span)
    }

    /// Whether its response is not smooth in the parameters (dry friction, lash): see `Screening::stick_slip`.
    pub fn stick_slip(&self) -> bool {
        self.descriptor.screening.is_some_and(|s| s.stick_slip)
    }

    /// Whether its force is a function of the damper's velocity alone: see `Screening::velocity_curve`.
    pub fn velocity_curve(&self) -> bool {
        self.descriptor.screening.is_some_and(|s| s.velocity_curve)
    }

    fn of(d: &'static Descriptor, defaults: &[params::FlatParam]) -> Option<Self> {
        let s = d.screening?;
        let key = d.amplitude_key();
        let amp = defaults.iter().find(|f| f.key == key)?;
        let delta = match s.probe {
            Probe::Linear(step) => step,
            Probe::Secant => amp.value,
        };
        Some(CandidateEffect { name: d.name, delta, min: amp.meta.min, max: amp.meta.max, signed: s.sign.is_some(), descriptor: d })
    }
}

/// The default car's flattened parameters (bounds and typical amplitudes).
fn defaults() -> Vec<params::FlatParam> {
    params::flatten(&mut VehicleParams::default())
}

/// The effects a record of `rig` can reveal, in catalogue order.
pub fn library(rig: Rig) -> Vec<CandidateEffect> {
    let flat = defaults();
    CATALOGUE.iter().filter(|d| d.revealed_by(rig)).filter_map(|d| CandidateEffect::of(d, &flat)).collect()
}

/// The catalogue's default amplitude of an effect (1 for the scales, the typical lash for freeplay, the
/// default Δc for the damper asymmetry): the size the identifiability check assumes.
pub fn typical_amplitude(name: &str) -> f64 {
    VehicleParams::default().effects.switch_of(name).map_or(1.0, |s| s.amplitude)
}

/// The excitation that separates two candidates (for the look-alike flags): what either descriptor says of the
/// other, else what either says of any other, else the bench's general advice.
pub fn separating(a: &str, b: &str) -> &'static str {
    let alikes = |x: &str| crate::model::effects::descriptor(x).and_then(|d| d.screening).map_or(&[][..], |s| s.look_alikes);
    let named = |x: &str, y: &str| alikes(x).iter().find(|l| l.other == Some(y)).map(|l| l.separate_by);
    let any = |x: &str| alikes(x).iter().find(|l| l.other.is_none()).map(|l| l.separate_by);
    named(a, b).or_else(|| named(b, a)).or_else(|| any(a)).or_else(|| any(b)).unwrap_or("slow strokes past the jounce clearance and fast strokes inside it")
}

/// `effects.<name>.amplitude` of the rig's candidate effects this vehicle has on and the default car has off: an
/// earlier `fit --add` added them, fitted on a record on which the next missing effect was still missing, so
/// their amplitudes carry its share. They re-tune with the base parameters in the next `diagnose` and in the
/// next `fit --add` (FROLS re-estimates every selected term at each step; held at the first round's value, a
/// bump stop fitted while the friction was missing kept 6 % too much and the third round read "not white").
/// With each amplitude come the effect's scanned continuous shape keys (`Grid::Factors`): a bump stop's clearance
/// fitted while the friction was missing is as biased as its amplitude (held, it left the amplitude 4.5 % low).
pub fn added_effect_keys(v: &Vehicle, rig: Rig) -> Vec<String> {
    let default = Vehicle::default_car();
    let scanned = |l: &CandidateEffect| -> Vec<String> {
        let scans = l.descriptor.screening.map_or(&[][..], |s| s.scan);
        scans.iter().filter(|s| matches!(s.grid, Grid::Factors(_))).map(|s| format!("effects.{}.{}", l.name, s.key)).collect()
    };
    library(rig)
        .iter()
        .filter(|l| v.effect_enabled(l.name) && !default.effect_enabled(l.name))
        .flat_map(|l| std::iter::once(l.descriptor.amplitude_key()).chain(scanned(l)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_rig_proposes_the_effects_its_records_reveal() {
        let names = |r: Rig| library(r).iter().map(|l| l.name).collect::<Vec<_>>();
        assert_eq!(names(Rig::SuspensionBench), ["strut_friction", "bump_stop", "damper_asymmetry", "top_mount", "damper_blow_off"]);
        assert_eq!(names(Rig::KcRig), ["kc_hysteresis"]);
        assert_eq!(names(Rig::TireRig), ["tire_relaxation", "carcass", "carcass_hysteresis"]);
        assert_eq!(names(Rig::SteeringRig), ["kingpin_friction", "rack_friction", "steering_assist", "steering_freeplay"]);
        assert_eq!(names(Rig::Vehicle), ["tire_relaxation", "kingpin_friction", "rack_friction", "steering_assist", "force_transfer"]);
        let freeplay = library(Rig::SteeringRig).into_iter().find(|l| l.name == "steering_freeplay").unwrap();
        assert_eq!(freeplay.delta, typical_amplitude("steering_freeplay"), "a lash is probed by the secant over its typical width");
    }

    #[test]
    fn look_alikes_name_what_separates_them_either_way_round() {
        assert_eq!(separating("bump_stop", "strut_friction"), separating("strut_friction", "bump_stop"));
        assert!(separating("rack_friction", "kingpin_friction").contains("tie-rod force"));
        assert!(separating("strut_friction", "top_mount").contains("higher frequency"));
    }
}
