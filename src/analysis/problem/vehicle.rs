//! The multi-channel identification problem of an experiment: the compared channels, each scaled by its
//! measured range and stacked, as a function of base parameters an engineer would re-tune first, and
//! optionally one effect at an amplitude. The error measure is the RMS of the stacked range-normalised
//! residual (the channels' NRMSE pooled). Used by `diagnose` and `fit --add`.
//! - `rig = "vehicle"`: yaw rate, lateral acceleration, wheel loads, ... of the manoeuvre driven by the measured
//!   inputs; base: the yaw inertia `body.izz` and the steer gain `steering.steer_gain` (overall steering ratio);
//!   candidates: steering friction and assist, the load-dependent relaxation, the force transfer.
//! - `rig = "kc_rig"`: toe, camber, wheel-centre lateral and longitudinal position against the travel (and
//!   pad forces); base: the corner axle's K&C curves of the compared channels (`analysis::kc_fit`);
//!   candidate: the K&C hysteresis.
//! - `rig = "steering_rig"`: steering-wheel torque, rack travel and tie-rod force against the steering-wheel
//!   angle; base: the torsion-bar rate `steering.torsion_bar_rate` and the rack damping `steering.rack_damping`;
//!   candidates: kingpin and rack friction, the assist, freeplay.
//! - `rig = "tire_rig"`: the wrench on the held rim against the pad motion; base: the scales on the tyre file's
//!   vertical stiffness and damping `tire.vertical_stiffness_scale`, `tire.vertical_damping_scale`; candidates:
//!   the rigid-ring carcass and its hysteresis, the load-dependent relaxation (flat-track); and each compared
//!   channel's delay against the drives (a sensor nuisance, `analysis::sensors`: a lagging force channel must not
//!   pass for a relaxation, nor a relaxation for a lag), applied to the kept response without a new run.

use crate::analysis::compare::simulate_with;
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::fit::FreeParam;
use crate::analysis::kc_fit;
use crate::analysis::keys::free_by_key;
use crate::analysis::problem::kept::Kept;
use crate::analysis::problem::{EffectAt, RigProblem};
use crate::analysis::sensors::{delayed, ChannelDelay, ChannelGain, MAX_DELAY_MS};
use crate::analysis::vehicle_sensors::MAX_GAIN_ERROR;
use crate::model::vehicle::Vehicle;

pub struct VehicleProblem<'a> {
    exp: &'a Experiment,
    pub base_vehicle: Vehicle,
    scales: Vec<f64>,
    pub y: Vec<f64>,
    pub base: Vec<FreeParam>,
    /// How many of `base` are vehicle keys; after them the compared channels' delays (ms, the tyre rig's, in
    /// their order), then the gain errors of the channels in `gained` (indices into `compare`).
    physical: usize,
    delays: usize,
    gained: Vec<usize>,
    /// Undelayed responses by (the vehicle keys' values, effect, extra).
    kept: Kept,
}

impl<'a> VehicleProblem<'a> {
    /// The problem of a multi-channel experiment on the vehicle `base_vehicle`.
    pub fn from_experiment(exp: &'a Experiment, base_vehicle: Vehicle) -> Result<Self, AnalysisError> {
        let f = exp.file.display();
        let mut y = Vec::new();
        let mut scales = Vec::new();
        for c in &exp.spec.compare {
            let m = exp.meas.channel(c).ok_or_else(|| format!("{f}: compare: no measured '{c}'"))?;
            let range = m.iter().cloned().fold(f64::MIN, f64::max) - m.iter().cloned().fold(f64::MAX, f64::min);
            if range.is_nan() || range <= 0.0 {
                return Err(format!("{f}: compare: '{c}' is constant in the record (nothing to identify from)").into());
            }
            scales.push(1.0 / range);
            y.extend(m.iter().map(|v| v / range));
        }
        let p = &base_vehicle.params;
        let base = match exp.spec.rig {
            Rig::KcRig => {
                let corner = exp.corner.ok_or_else(|| format!("{f}: no corner"))?;
                let measured = crate::sim::rigs::kc_rig::OUTPUTS.map(|q| exp.spec.compare.contains(&format!("wheel.{}.{q}", corner.name())));
                kc_fit::curve_keys(corner, measured).iter().map(|k| free_by_key(&base_vehicle, k)).collect::<Result<_, _>>()?
            }
            Rig::TireRig => vec![free_by_key(&base_vehicle, "tire.vertical_stiffness_scale")?, free_by_key(&base_vehicle, "tire.vertical_damping_scale")?],
            Rig::SteeringRig => vec![free_by_key(&base_vehicle, "steering.torsion_bar_rate")?, free_by_key(&base_vehicle, "steering.rack_damping")?],
            Rig::Vehicle | Rig::SuspensionBench => vec![
                FreeParam::new("body.izz", p.body.izz, 0.5 * p.body.izz, 2.0 * p.body.izz),
                FreeParam::new("steering.steer_gain", p.steering.steer_gain, 0.5 * p.steering.steer_gain, 2.0 * p.steering.steer_gain),
            ],
        };
        let physical = base.len();
        let mut base = base;
        if exp.spec.rig == Rig::TireRig {
            base.extend(exp.spec.compare.iter().map(|c| FreeParam::new(delay_name(c), 0.0, -MAX_DELAY_MS, MAX_DELAY_MS)));
        }
        let delays = base.len() - physical;
        let gained: Vec<usize> = (0..exp.spec.compare.len()).filter(|&i| exp.spec.sensors.get(&exp.spec.compare[i]).is_some_and(|s| s.estimate_gain)).collect();
        base.extend(gained.iter().map(|&i| FreeParam::new(format!("{} gain error", exp.spec.compare[i]), 0.0, -MAX_GAIN_ERROR, MAX_GAIN_ERROR)));
        Ok(Self { exp, base_vehicle, scales, y, base, physical, delays, gained, kept: Kept::default() })
    }
}

impl RigProblem for VehicleProblem<'_> {
    fn measured(&self) -> &[f64] {
        &self.y
    }

    fn base(&self) -> &[FreeParam] {
        &self.base
    }

    fn base_vehicle(&self) -> &Vehicle {
        &self.base_vehicle
    }

    /// The vehicle for base parameters θ, an optional (effect, amplitude) and extra (key, value).
    fn vehicle(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)]) -> Result<Vehicle, AnalysisError> {
        let mut v = self.base_vehicle.clone();
        for (k, x) in extra {
            v.set_value(k, *x)?;
        }
        for (k, x) in self.base.iter().zip(theta).take(self.physical) {
            v.set_value(&k.name, *x)?;
        }
        if let Some((name, a)) = effect {
            v.set_effect(name, a)?;
        }
        Ok(v)
    }

    /// Stacked, range-scaled model channels; None when the vehicle is invalid or the run fails.
    fn response(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)]) -> Option<Vec<f64>> {
        let (keys, nuisances) = theta.split_at(self.physical.min(theta.len()));
        let (delays, gains) = nuisances.split_at(self.delays.min(nuisances.len()));
        let undelayed = self.kept.get_or(keys, effect, extra, || {
            let v = self.vehicle(keys, effect, extra).ok()?;
            let rec = simulate_with(self.exp, &v).ok()?;
            let mut out = Vec::with_capacity(self.y.len());
            for (c, s) in self.exp.spec.compare.iter().zip(&self.scales) {
                out.extend(rec.channel(c)?.iter().map(|v| v * s));
            }
            Some(out)
        })?;
        let len = undelayed.len() / self.segments();
        let mut out =
            if delays.is_empty() { undelayed } else { undelayed.chunks(len).zip(delays).flat_map(|(seg, ms)| delayed(seg, self.exp.dt, ms * 1e-3)).collect() };
        for (&i, g) in self.gained.iter().zip(gains) {
            out[i * len..(i + 1) * len].iter_mut().for_each(|v| *v *= 1.0 + g);
        }
        Some(out)
    }

    fn delays(&self, theta: &[f64], std: &[f64]) -> Vec<ChannelDelay> {
        let reference = self.exp.spec.drive.join(" and ");
        let at = |v: &[f64], i: usize| v.get(self.physical + i).copied().unwrap_or(f64::NAN);
        (0..self.delays)
            .map(|i| ChannelDelay { channel: self.exp.spec.compare[i].clone(), reference: reference.clone(), delay_ms: at(theta, i), std_ms: at(std, i) })
            .collect()
    }

    fn gains(&self, theta: &[f64], std: &[f64]) -> Vec<ChannelGain> {
        let at = |v: &[f64], k: usize| v.get(self.physical + self.delays + k).copied().unwrap_or(f64::NAN);
        let channel = |i: usize| self.exp.spec.compare[i].clone();
        self.gained.iter().enumerate().map(|(k, &i)| ChannelGain { channel: channel(i), gain_error: at(theta, k), std: at(std, k) }).collect()
    }

    /// RMS of the stacked range-normalised residual.
    fn score(&self, model: &[f64]) -> f64 {
        crate::analysis::metrics::rms_diff(&self.y, model)
    }

    fn segments(&self) -> usize {
        self.exp.spec.compare.len()
    }
}

/// The delay parameter of a compared channel (ms).
fn delay_name(channel: &str) -> String {
    format!("{channel} delay (ms)")
}
