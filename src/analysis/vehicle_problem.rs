//! The vehicle-level identification problem of an experiment (`rig = "vehicle"`): the compared channels
//! (yaw rate, lateral acceleration, wheel loads, ...) of the manoeuvre driven by the measured inputs, each
//! scaled by its measured range and stacked, as a function of base parameters that a test engineer would
//! re-tune first — the yaw inertia `body.izz` and the steer gain `steering.steer_gain` (the overall steering
//! ratio) — and optionally one steering or tyre effect at an amplitude. The error measure is the RMS of the
//! stacked range-normalised residual (the channels' NRMSE pooled). Used by `diagnose`.

use crate::analysis::compare::simulate_vehicle;
use crate::analysis::diagnose::Lib;
use crate::analysis::experiment::Experiment;
use crate::analysis::fit::FreeParam;
use crate::model::vehicle::Vehicle;

/// Candidates a manoeuvre record can reveal: steering friction and assist, the load-dependent relaxation.
pub const VEHICLE_LIBRARY: [Lib; 3] = [
    Lib { name: "kingpin_friction", delta: 0.2, min: 0.0, max: 10.0, signed: false },
    Lib { name: "tire_relaxation", delta: 0.2, min: 0.0, max: 5.0, signed: false },
    Lib { name: "steering_assist", delta: 0.2, min: 0.0, max: 5.0, signed: false },
];

const BASE_KEYS: [&str; 2] = ["body.izz", "steering.steer_gain"];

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
        let base = vec![
            FreeParam::new(BASE_KEYS[0], p.body.izz, 0.5 * p.body.izz, 2.0 * p.body.izz),
            FreeParam::new(BASE_KEYS[1], p.steering.steer_gain, 0.5 * p.steering.steer_gain, 2.0 * p.steering.steer_gain),
        ];
        Ok(Self { exp, base_vehicle, scales, y, base })
    }

    /// The vehicle for base parameters θ, an optional (effect, amplitude) and extra (key, value).
    pub fn vehicle(&self, theta: &[f64], effect: Option<(&str, f64)>, extra: &[(String, f64)]) -> Result<Vehicle, String> {
        let mut v = self.base_vehicle.clone();
        for (k, x) in extra {
            v.set(&format!("{k}={x:?}"))?;
        }
        for (k, x) in BASE_KEYS.iter().zip(theta) {
            v.set(&format!("{k}={x:?}"))?;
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
        let rec = simulate_vehicle(self.exp, &v).ok()?;
        let mut out = Vec::with_capacity(self.y.len());
        for (c, s) in self.exp.spec.compare.iter().zip(&self.scales) {
            out.extend(rec.channel(c)?.iter().map(|v| v * s));
        }
        Some(out)
    }

    /// RMS of the stacked range-normalised residual.
    pub fn score(&self, model: &[f64]) -> f64 {
        (self.y.iter().zip(model).map(|(a, b)| (a - b).powi(2)).sum::<f64>() / self.y.len().max(1) as f64).sqrt()
    }
}
