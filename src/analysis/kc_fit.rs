//! K&C rig identification (thesis ch. 5): a corner's kinematic curves, compliances and the K&C hysteresis from
//! a kc_rig record, all in one shot by Levenberg–Marquardt on the rig model itself (`sim::rigs::kc_rig`).
//!
//! The record holds the travel (and the pad forces when it is a compliance test) and the measured toe,
//! camber, wheel-centre lateral and longitudinal displacement (any of them; `wheelload rig kc_rig` writes
//! this format). Free parameters, chosen from what the record excites:
//! - travel varying (range > 1 mm): the axle's curves `axle.<a>.kinematics.{static_toe, toe_gradient,
//!   toe_curvature, static_camber, camber_gradient, camber_curvature, half_track_*, recession_*}` (the Fancher
//!   midline of each channel) and, with `hysteresis`, `effects.kc_hysteresis.{toe,camber,lateral,
//!   longitudinal}_loop` and `beta` (the envelopes' distance and the transition, docs/physics.md §3.3) — the
//!   thesis's one-shot fit of envelopes and β together, with β shared by the four channels as the effect has it;
//!   pad forces varying, with `hysteresis`: the loops against force (`*_force_loop`, `beta_force`) likewise;
//! - lateral force varying: `toe_per_lateral_force`, `camber_per_lateral_force`, `lateral_per_lateral_force`;
//!   longitudinal force: `toe_per_longitudinal_force`, `longitudinal_per_longitudinal_force`; aligning
//!   torque: `steer_per_aligning_torque` (`axle.<a>.compliance.*`).
//!
//! Residual: each measured channel minus the rig's, divided by the channel's range (so radians and metres
//! weigh alike), stacked. Parameters start at the vehicle's values, bounds from the parameter table; σ from
//! the final Jacobian (`analysis::fit`). Limits: the loop heights are constant along the travel (the effect's
//! form), both axles share the hysteresis parameters, the pad radius of the rig is fixed (0.3 m).

use crate::analysis::error::AnalysisError;
use crate::analysis::fit::{fit, FitResult, FreeParam};
use crate::analysis::keys::free_by_key;
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::sim::record::Record;
use crate::sim::rigs::kc_rig::{self, KcInput, KcOutput};
use std::path::Path;

/// Output channels of the rig, in `KcOutput::values` order.
const CHANNELS: [&str; 4] = kc_rig::OUTPUTS;

fn output(o: &KcOutput, k: usize) -> f64 {
    o.values()[k]
}

/// A kc_rig record of one corner: inputs per sample and the measured outputs (None: not measured).
#[derive(Debug, Clone)]
pub struct KcRecord {
    pub inputs: Vec<KcInput>,
    pub measured: [Option<Vec<f64>>; 4],
}

impl KcRecord {
    /// Reads `susp.<c>.travel` (required), `tire.<c>.Fx/Fy/Mz` (optional, N and N m) and any of
    /// `wheel.<c>.toe/camber` (rad), `wheel.<c>.lateral/longitudinal` (m).
    pub fn from_csv(path: &Path, corner: Corner) -> Result<Self, AnalysisError> {
        let ctx = |e: String| format!("{}: {e}", path.display());
        let rec = Record::read_csv(path).map_err(|e| ctx(e.to_string()))?;
        let c = corner.name();
        let travel = rec.channel(&format!("susp.{c}.travel")).ok_or_else(|| ctx(format!("no column 'susp.{c}.travel'")))?;
        let opt = |q: &str| rec.channel(&format!("tire.{c}.{q}")).unwrap_or_else(|| vec![0.0; rec.len()]);
        let (fx, fy, mz) = (opt("Fx"), opt("Fy"), opt("Mz"));
        let inputs = (0..rec.len()).map(|k| KcInput { travel: travel[k], fx: fx[k], fy: fy[k], mz: mz[k] }).collect();
        let measured = CHANNELS.map(|q| rec.channel(&format!("wheel.{c}.{q}")));
        if measured.iter().all(|m| m.is_none()) {
            return Err(ctx(format!("no measured channel: give at least one of wheel.{c}.toe, .camber, .lateral, .longitudinal")).into());
        }
        let r = KcRecord { inputs, measured };
        if let Some((q, k)) = r.first_non_finite() {
            return Err(ctx(format!("{q} is not finite at sample {k}")).into());
        }
        Ok(r)
    }

    fn first_non_finite(&self) -> Option<(String, usize)> {
        for (k, i) in self.inputs.iter().enumerate() {
            if ![i.travel, i.fx, i.fy, i.mz].iter().all(|v| v.is_finite()) {
                return Some(("an input".into(), k));
            }
        }
        for (q, m) in CHANNELS.iter().zip(&self.measured) {
            if let Some(k) = m.as_ref().and_then(|m| m.iter().position(|v| !v.is_finite())) {
                return Some((q.to_string(), k));
            }
        }
        None
    }

    fn range_of(&self, f: impl Fn(&KcInput) -> f64) -> f64 {
        let (lo, hi) = self.inputs.iter().map(f).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
        hi - lo
    }
}

/// The fitted vehicle and the fit's detail (names are vehicle keys).
#[derive(Debug, Clone)]
pub struct KcFit {
    /// Values and σ by vehicle key.
    pub result: FitResult,
    pub vehicle: Vehicle,
    /// Per measured channel: name and RMS error before and after, as a fraction of the channel's range.
    pub channels: Vec<(String, f64, f64)>,
}

/// Kinematic curves with the output channel each shapes (index into `CHANNELS`).
const CURVES: [(&str, usize); 10] = [
    ("static_toe", 0),
    ("toe_gradient", 0),
    ("toe_curvature", 0),
    ("static_camber", 1),
    ("camber_gradient", 1),
    ("camber_curvature", 1),
    ("half_track_gradient", 2),
    ("half_track_curvature", 2),
    ("recession_gradient", 3),
    ("recession_curvature", 3),
];
/// K&C hysteresis loop heights per channel (β is shared).
const LOOPS: [(&str, usize); 4] = [("toe_loop", 0), ("camber_loop", 1), ("lateral_loop", 2), ("longitudinal_loop", 3)];
/// K&C hysteresis loops against force, per exciting pad input (0 Fx, 1 Fy) and the channel each shapes.
const FORCE_LOOPS: [(&str, usize, usize); 4] =
    [("toe_force_loop", 1, 0), ("camber_force_loop", 1, 1), ("lateral_force_loop", 1, 2), ("longitudinal_force_loop", 0, 3)];
/// Compliances per exciting pad input (0 Fx, 1 Fy, 2 Mz) with the channel each shapes.
const COMPLIANCES: [(&str, usize, usize); 6] = [
    ("toe_per_lateral_force", 1, 0),
    ("camber_per_lateral_force", 1, 1),
    ("lateral_per_lateral_force", 1, 2),
    ("toe_per_longitudinal_force", 0, 0),
    ("longitudinal_per_longitudinal_force", 0, 3),
    ("steer_per_aligning_torque", 2, 0),
];

fn axle_of(corner: Corner) -> &'static str {
    if corner.is_front() {
        "front"
    } else {
        "rear"
    }
}

/// The keys of the corner axle's curves that shape the measured channels (toe, camber, lateral, longitudinal).
pub fn curve_keys(corner: Corner, measured: [bool; 4]) -> Vec<String> {
    CURVES.iter().filter(|(_, ch)| measured[*ch]).map(|(q, _)| format!("axle.{}.kinematics.{q}", axle_of(corner))).collect()
}

/// The keys the record excites and measures (see the module doc).
fn free_keys(r: &KcRecord, corner: Corner, hysteresis: bool) -> Vec<String> {
    let a = axle_of(corner);
    let measured = |ch: usize| r.measured[ch].is_some();
    let mut keys = Vec::new();
    if r.range_of(|i| i.travel) > 1e-3 {
        keys.extend(curve_keys(corner, [0, 1, 2, 3].map(measured)));
        if hysteresis {
            keys.extend(LOOPS.iter().filter(|(_, ch)| measured(*ch)).map(|(q, _)| format!("effects.kc_hysteresis.{q}")));
            keys.push("effects.kc_hysteresis.beta".into());
        }
    }
    let excited = [r.range_of(|i| i.fx) > 1.0, r.range_of(|i| i.fy) > 1.0, r.range_of(|i| i.mz) > 0.1];
    keys.extend(COMPLIANCES.iter().filter(|(_, input, ch)| excited[*input] && measured(*ch)).map(|(q, _, _)| format!("axle.{a}.compliance.{q}")));
    if hysteresis && (excited[0] || excited[1]) {
        let before = keys.len();
        keys.extend(FORCE_LOOPS.iter().filter(|(_, input, ch)| excited[*input] && measured(*ch)).map(|(q, _, _)| format!("effects.kc_hysteresis.{q}")));
        if keys.len() > before {
            keys.push("effects.kc_hysteresis.beta_force".into());
        }
    }
    keys
}

/// Fits the corner's K&C parameters to the record, starting from `base`; `hysteresis` frees the K&C hysteresis
/// effect (switched on) with the curves.
pub fn fit_kc(base: &Vehicle, corner: Corner, record: &KcRecord, hysteresis: bool) -> Result<KcFit, AnalysisError> {
    let mut start = base.clone();
    if hysteresis {
        start.set_effect("kc_hysteresis", 1.0)?;
    }
    let keys = free_keys(record, corner, hysteresis);
    if keys.is_empty() {
        return Err("kc fit: the record excites nothing to fit (travel range under 1 mm and no pad forces)".into());
    }
    let free: Vec<FreeParam> = keys.iter().map(|k| free_by_key(&start, k)).collect::<Result<_, AnalysisError>>()?;
    let ranges: Vec<Option<f64>> = record
        .measured
        .iter()
        .map(|m| m.as_ref().map(|m| (m.iter().cloned().fold(f64::MIN, f64::max) - m.iter().cloned().fold(f64::MAX, f64::min)).max(1e-12)))
        .collect();
    let vehicle_at = |theta: &[f64]| -> Result<Vehicle, AnalysisError> {
        let mut v = start.clone();
        for (k, x) in keys.iter().zip(theta) {
            v.set_value(k, *x)?;
        }
        Ok(v)
    };
    let residual_of = |v: &Vehicle| -> Vec<f64> {
        let out = kc_rig::run(&v.params, corner, &record.inputs);
        let mut r = Vec::with_capacity(out.len() * 4);
        for (k, m) in record.measured.iter().enumerate() {
            if let (Some(m), Some(range)) = (m, ranges[k]) {
                r.extend(out.iter().zip(m).map(|(o, y)| (output(o, k) - y) / range));
            }
        }
        r
    };
    let channel_rms = |v: &Vehicle| -> Vec<(String, f64)> {
        let out = kc_rig::run(&v.params, corner, &record.inputs);
        CHANNELS
            .iter()
            .enumerate()
            .filter_map(|(k, q)| {
                let (m, range) = (record.measured[k].as_ref()?, ranges[k]?);
                let ss: f64 = out.iter().zip(m).map(|(o, y)| ((output(o, k) - y) / range).powi(2)).sum();
                Some((format!("wheel.{}.{q}", corner.name()), (ss / m.len() as f64).sqrt()))
            })
            .collect()
    };
    let before = channel_rms(&start);
    let result = fit(&free, &mut |theta| vehicle_at(theta).ok().map(|v| residual_of(&v)))?;
    let vehicle = vehicle_at(&result.values)?;
    let channels = before.into_iter().zip(channel_rms(&vehicle)).map(|((n, b), (_, a))| (n, b, a)).collect();
    Ok(KcFit { result, vehicle, channels })
}
