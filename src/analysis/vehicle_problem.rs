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
//!   the rigid-ring carcass and its hysteresis, the load-dependent relaxation (flat-track).

use crate::analysis::add_effect::free_by_key;
use crate::analysis::compare::simulate_with;
use crate::analysis::diagnose::Lib;
use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::fit::FreeParam;
use crate::analysis::kc_fit;
use crate::model::vehicle::Vehicle;

/// Candidates a manoeuvre record can reveal: steering friction and assist, the load-dependent relaxation, and
/// the force transfer through the links (a candidate only for a vehicle file that switched it off).
pub const VEHICLE_LIBRARY: [Lib; 5] = [
    Lib { name: "kingpin_friction", delta: 0.2, min: 0.0, max: 10.0, signed: false },
    Lib { name: "rack_friction", delta: 0.2, min: 0.0, max: 10.0, signed: false },
    Lib { name: "tire_relaxation", delta: 0.2, min: 0.0, max: 5.0, signed: false },
    Lib { name: "steering_assist", delta: 0.2, min: 0.0, max: 5.0, signed: false },
    Lib { name: "force_transfer", delta: 0.2, min: 0.0, max: 2.0, signed: false },
];

/// Candidates a K&C rig record can reveal.
pub const KC_LIBRARY: [Lib; 1] = [Lib { name: "kc_hysteresis", delta: 0.2, min: 0.0, max: 10.0, signed: false }];

/// Candidates a tyre-rig record can reveal (the carcass's amplitude is the free fraction of the ring, at most 1;
/// its hysteresis is a candidate for a vehicle whose carcass is on without it; the load-dependent relaxation shows
/// on the flat-track).
pub const TIRE_LIBRARY: [Lib; 3] = [
    Lib { name: "carcass", delta: 0.2, min: 0.0, max: 1.0, signed: false },
    Lib { name: "carcass_hysteresis", delta: 0.2, min: 0.0, max: 10.0, signed: false },
    Lib { name: "tire_relaxation", delta: 0.2, min: 0.0, max: 5.0, signed: false },
];

/// Candidates a steering-rig record can reveal (freeplay's amplitude is its width in rad; it is screened by the
/// secant over a typical lash, 1 deg: the response to a lash is far from linear in it, and the secant over a
/// fraction of it points the wrong way once the torsion-bar rate has re-tuned).
pub const STEERING_LIBRARY: [Lib; 4] = [
    Lib { name: "kingpin_friction", delta: 0.2, min: 0.0, max: 10.0, signed: false },
    Lib { name: "rack_friction", delta: 0.2, min: 0.0, max: 10.0, signed: false },
    Lib { name: "steering_assist", delta: 0.2, min: 0.0, max: 5.0, signed: false },
    Lib { name: "steering_freeplay", delta: 0.017, min: 0.0, max: 0.5, signed: false },
];

/// The candidate library of a multi-channel rig.
pub fn library(rig: Rig) -> &'static [Lib] {
    match rig {
        Rig::KcRig => &KC_LIBRARY,
        Rig::TireRig => &TIRE_LIBRARY,
        Rig::SteeringRig => &STEERING_LIBRARY,
        _ => &VEHICLE_LIBRARY,
    }
}

pub struct VehicleProblem<'a> {
    exp: &'a Experiment,
    pub base_vehicle: Vehicle,
    scales: Vec<f64>,
    pub y: Vec<f64>,
    pub base: Vec<FreeParam>,
}

impl<'a> VehicleProblem<'a> {
    pub fn from_experiment(exp: &'a Experiment) -> Result<Self, String> {
        let f = exp.file.display();
        let base_vehicle = exp.vehicle.clone();
        let mut y = Vec::new();
        let mut scales = Vec::new();
        for c in &exp.spec.compare {
            let m = exp.meas.channel(c).ok_or_else(|| format!("{f}: compare: no measured '{c}'"))?;
            let range = m.iter().cloned().fold(f64::MIN, f64::max) - m.iter().cloned().fold(f64::MAX, f64::min);
            if range.is_nan() || range <= 0.0 {
                return Err(format!("{f}: compare: '{c}' is constant in the record (nothing to identify from)"));
            }
            scales.push(1.0 / range);
            y.extend(m.iter().map(|v| v / range));
        }
        let p = &exp.vehicle.params;
        let base = match exp.spec.rig {
            Rig::KcRig => {
                let corner = exp.corner.ok_or_else(|| format!("{f}: no corner"))?;
                let measured = crate::sim::rigs::kc_rig::OUTPUTS.map(|q| exp.spec.compare.contains(&format!("wheel.{}.{q}", corner.name())));
                kc_fit::curve_keys(corner, measured).iter().map(|k| free_by_key(&base_vehicle, k)).collect::<Result<_, _>>()?
            }
            Rig::TireRig => vec![free_by_key(&base_vehicle, "tire.vertical_stiffness_scale")?, free_by_key(&base_vehicle, "tire.vertical_damping_scale")?],
            Rig::SteeringRig => vec![free_by_key(&base_vehicle, "steering.torsion_bar_rate")?, free_by_key(&base_vehicle, "steering.rack_damping")?],
            _ => vec![
                FreeParam::new("body.izz", p.body.izz, 0.5 * p.body.izz, 2.0 * p.body.izz),
                FreeParam::new("steering.steer_gain", p.steering.steer_gain, 0.5 * p.steering.steer_gain, 2.0 * p.steering.steer_gain),
            ],
        };
        Ok(Self { exp, base_vehicle, scales, y, base })
    }

    /// The vehicle for base parameters θ, an optional (effect, amplitude) and extra (key, value).
    pub fn vehicle(&self, theta: &[f64], effect: Option<(&str, f64)>, extra: &[(String, f64)]) -> Result<Vehicle, String> {
        let mut v = self.base_vehicle.clone();
        for (k, x) in extra {
            v.set(&format!("{k}={x:?}"))?;
        }
        for (k, x) in self.base.iter().zip(theta) {
            v.set(&format!("{}={x:?}", k.name))?;
        }
        if let Some((name, a)) = effect {
            v.set(&format!("effects.{name}.enabled=true"))?;
            v.set(&format!("effects.{name}.amplitude={a:?}"))?;
        }
        Ok(v)
    }

    /// Stacked, range-scaled model channels; None when the vehicle is invalid or the run fails.
    pub fn response(&self, theta: &[f64], effect: Option<(&str, f64)>, extra: &[(String, f64)]) -> Option<Vec<f64>> {
        let v = self.vehicle(theta, effect, extra).ok()?;
        let rec = simulate_with(self.exp, &v).ok()?;
        let mut out = Vec::with_capacity(self.y.len());
        for (c, s) in self.exp.spec.compare.iter().zip(&self.scales) {
            out.extend(rec.channel(c)?.iter().map(|v| v * s));
        }
        Some(out)
    }

    /// RMS of the stacked range-normalised residual.
    pub fn score(&self, model: &[f64]) -> f64 {
        crate::analysis::metrics::rms_diff(&self.y, model)
    }
}
