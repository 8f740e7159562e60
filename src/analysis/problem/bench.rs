//! The suspension-bench identification problem of an experiment: the bench force of the experiment's corner
//! as a function of the base parameters θ = (spring rate of its axle, scale on every force of its damper
//! table, the force channel's delay against the travel), optionally with one effect of the catalogue at an
//! amplitude and further parameters by key. The measured travel drives the model through its value and its
//! rate, both from the record's own Savitzky–Golay window (`analysis::differentiate`); the delay is a sensor
//! nuisance (`analysis::sensors`): a shift of the response, which is therefore kept for the last few
//! parameter sets instead of being simulated again when only the delay moves.

use crate::analysis::differentiate::{derive, derive_as, Derived, Differentiator};
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::fit::FreeParam;
use crate::analysis::free_curve::FreeCurve;
use crate::analysis::metrics::nrmse;
use crate::analysis::problem::kept::Kept;
use crate::analysis::problem::{EffectAt, RigProblem};
use crate::analysis::sensors::{delayed, ChannelDelay, MAX_DELAY_MS};
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::rigs::suspension_bench;

/// The delay parameter's name (ms).
pub const DELAY_NAME: &str = "bench.force delay (ms)";

#[derive(Clone)]
pub struct Bench {
    /// The experiment's vehicle (with the effects the caller switched off).
    pub base: Vehicle,
    pub corner: Corner,
    /// The measured travel as recorded, and smoothed with its rate (`analysis::differentiate`).
    pub travel: Vec<f64>,
    pub drive: Derived,
    pub dt: f64,
    pub spring_key: String,
    pub damper_key: String,
    pub damper_table: Vec<f64>,
    /// The measured bench force (N) and the base parameters.
    pub y: Vec<f64>,
    pub free: Vec<FreeParam>,
    /// The drive channel's name (the delay's report times the force against it).
    drive_name: String,
    /// Undelayed responses by (θ without the delay, effect, extra).
    kept: Kept,
}

/// The bench's drive: the experiment's travel channel smoothed and differentiated.
pub fn drive(exp: &Experiment) -> Result<Derived, AnalysisError> {
    let travel = travel(exp)?;
    Ok(derive(&exp.spec.drive[0], &travel, exp.dt))
}

fn travel(exp: &Experiment) -> Result<Vec<f64>, AnalysisError> {
    let name = exp.spec.drive.first().ok_or_else(|| format!("{}: no drive channel", exp.file.display()))?;
    Ok(exp.meas.channel(name).ok_or_else(|| format!("{}: no drive channel '{name}'", exp.file.display()))?)
}

/// Seed of the drive-noise realisation (fixed: a diagnosis is repeatable).
const DRIVE_NOISE_SEED: u64 = 0x5eed;

impl Bench {
    /// The problem of a bench experiment on the vehicle `base`: the measured force and the base parameters.
    pub fn from_experiment(exp: &Experiment, base: Vehicle) -> Result<Bench, AnalysisError> {
        let f = exp.file.display();
        if exp.spec.rig != Rig::SuspensionBench {
            return Err(format!("{f}: not a rig = \"suspension_bench\" experiment").into());
        }
        let corner = exp.corner.ok_or_else(|| format!("{f}: no corner"))?;
        let travel = travel(exp)?;
        let drive = derive(&exp.spec.drive[0], &travel, exp.dt);
        let y = exp.meas.channel("bench.force").ok_or_else(|| format!("{f}: the bench experiment must compare 'bench.force'"))?;
        let axle = if corner.is_front() { "front" } else { "rear" };
        let a = if corner.is_front() { &exp.vehicle.params.axle.front } else { &exp.vehicle.params.axle.rear };
        let (damper_table, k0) = (a.damper.force.clone(), a.spring.rate);
        let spring_key = format!("axle.{axle}.spring.rate");
        let damper_key = format!("axle.{axle}.damper.force");
        let free = vec![
            FreeParam::new(spring_key.clone(), k0, 0.2 * k0, 5.0 * k0),
            FreeParam::new(format!("{damper_key}[*] scale"), 1.0, 0.05, 20.0),
            FreeParam::new(DELAY_NAME, 0.0, -MAX_DELAY_MS, MAX_DELAY_MS),
        ];
        let drive_name = exp.spec.drive[0].clone();
        Ok(Bench { base, corner, travel, drive, dt: exp.dt, spring_key, damper_key, damper_table, y, free, drive_name, kept: Kept::default() })
    }
}

impl RigProblem for Bench {
    fn measured(&self) -> &[f64] {
        &self.y
    }

    fn base(&self) -> &[FreeParam] {
        &self.free
    }

    fn base_vehicle(&self) -> &Vehicle {
        &self.base
    }

    /// The vehicle for θ = [spring rate, damper scale, delay], an optional (effect, amplitude) and extra (key,
    /// value); the delay belongs to the sensor, not the vehicle.
    fn vehicle(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)]) -> Result<Vehicle, AnalysisError> {
        let mut v = self.base.clone();
        v.set_value(&self.spring_key, theta[0])?;
        for (i, f) in self.damper_table.iter().enumerate() {
            v.set_value(&format!("{}[{}]", self.damper_key, i + 1), f * theta[1])?;
        }
        if let Some((name, a)) = effect {
            v.set_effect(name, a)?;
        }
        for (k, x) in extra {
            v.set_value(k, *x)?;
        }
        Ok(v)
    }

    fn response(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)]) -> Option<Vec<f64>> {
        let undelayed = self.kept.get_or(&theta[..2], effect, extra, || {
            let v = self.vehicle(theta, effect, extra).ok()?;
            let model = VehicleModel::new(&v, SteeringInput::Angle).ok()?;
            Some(suspension_bench::run_with_rate(&model, self.corner, &self.drive.value, &self.drive.rate, self.dt))
        })?;
        Some(delayed(&undelayed, self.dt, theta[2] * 1e-3))
    }

    fn delays(&self, theta: &[f64], std: &[f64]) -> Vec<ChannelDelay> {
        vec![ChannelDelay { channel: "bench.force".into(), reference: self.drive_name.clone(), delay_ms: theta[2], std_ms: std[2] }]
    }

    /// Up to cubic B-splines on 30 knot intervals (2 s apart on a 60 s record): a random walk of the load cell's
    /// zero is followed as well as a few cycles of a sine.
    fn drift_max_degree(&self) -> usize {
        16
    }

    fn with_more_drive_noise(&self) -> Option<(Box<dyn RigProblem + '_>, Vec<f64>)> {
        use rand::SeedableRng;
        let sigma = self.drive.how.noise_std;
        if !(sigma > 0.0) {
            return None;
        }
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(DRIVE_NOISE_SEED);
        let noise: Vec<f64> = self.travel.iter().map(|_| sigma * crate::analysis::synthetic::normal(&mut rng)).collect();
        let noisier: Vec<f64> = self.travel.iter().zip(&noise).map(|(z, n)| z + n).collect();
        let drive = derive_as(&self.drive.how, &noisier, self.dt);
        Some((Box::new(Bench { travel: noisier, drive, kept: Kept::default(), ..self.clone() }), noise))
    }

    fn drives(&self) -> Vec<Differentiator> {
        vec![self.drive.how.clone()]
    }

    /// The damper's F–v points in place of its scale (base parameter 1).
    fn free_curve(&self) -> Option<FreeCurve> {
        Some(FreeCurve { table: self.damper_key.clone(), replaces: 1, values: self.damper_table.clone() })
    }

    fn score(&self, model: &[f64]) -> f64 {
        nrmse(&self.y, model)
    }

    fn segments(&self) -> usize {
        1
    }
}
