//! The suspension-bench identification problem of an experiment: the bench force of the experiment's corner
//! as a function of the base parameters θ = (spring rate of its axle, scale on every force of its damper
//! table), optionally with one effect of the catalogue at an amplitude and further parameters by key. Shared
//! by `diagnose` (which effect is missing) and `add_effect` (refit with it).

use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::fit::FreeParam;
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::rigs::suspension_bench;

pub struct Bench {
    /// The experiment's vehicle with the candidate effects switched off.
    pub base: Vehicle,
    pub corner: Corner,
    pub travel: Vec<f64>,
    pub dt: f64,
    pub spring_key: String,
    pub damper_key: String,
    pub damper_table: Vec<f64>,
}

impl Bench {
    /// The problem of a bench experiment, with the measured force and the base parameters to re-tune;
    /// `off` are the effects switched off in the baseline.
    pub fn from_experiment(exp: &Experiment, off: &[&str]) -> Result<(Bench, Vec<f64>, Vec<FreeParam>), String> {
        let f = exp.file.display();
        if exp.spec.rig != Rig::SuspensionBench {
            return Err(format!("{f}: only rig = \"suspension_bench\" experiments are supported so far"));
        }
        let corner = exp.corner.ok_or_else(|| format!("{f}: no corner"))?;
        let travel = exp.meas.channel(&exp.spec.drive[0]).ok_or_else(|| format!("{f}: no drive channel"))?;
        let y = exp.meas.channel("bench.force").ok_or_else(|| format!("{f}: the bench experiment must compare 'bench.force'"))?;
        let axle = if corner.is_front() { "front" } else { "rear" };
        let a = if corner.is_front() { &exp.vehicle.params.axle.front } else { &exp.vehicle.params.axle.rear };
        let (damper_table, k0) = (a.damper.force.clone(), a.spring.rate);
        let mut base = exp.vehicle.clone();
        for name in off {
            base.set(&format!("effects.{name}.enabled=false")).map_err(|e| format!("{f}: {e}"))?;
        }
        let bench = Bench { base, corner, travel, dt: exp.dt, spring_key: format!("axle.{axle}.spring.rate"), damper_key: format!("axle.{axle}.damper.force"), damper_table };
        let free = vec![
            FreeParam::new(bench.spring_key.clone(), k0, 0.2 * k0, 5.0 * k0),
            FreeParam::new(format!("{}[*] scale", bench.damper_key), 1.0, 0.05, 20.0),
        ];
        Ok((bench, y, free))
    }

    /// The vehicle for θ = [spring rate, damper scale], an optional (effect, amplitude) and extra (key, value).
    pub fn vehicle(&self, theta: &[f64], effect: Option<(&str, f64)>, extra: &[(String, f64)]) -> Result<Vehicle, String> {
        let mut v = self.base.clone();
        v.set(&format!("{}={:?}", self.spring_key, theta[0]))?;
        for (i, f) in self.damper_table.iter().enumerate() {
            v.set(&format!("{}[{}]={:?}", self.damper_key, i + 1, f * theta[1]))?;
        }
        if let Some((name, a)) = effect {
            v.set(&format!("effects.{name}.enabled=true"))?;
            v.set(&format!("effects.{name}.amplitude={a:?}"))?;
        }
        for (k, x) in extra {
            v.set(&format!("{k}={x:?}"))?;
        }
        Ok(v)
    }

    /// Bench force for θ and an optional (effect, amplitude); None when the vehicle is invalid.
    pub fn force(&self, theta: &[f64], effect: Option<(&str, f64)>) -> Option<Vec<f64>> {
        self.force_with(theta, effect, &[])
    }

    pub fn force_with(&self, theta: &[f64], effect: Option<(&str, f64)>, extra: &[(String, f64)]) -> Option<Vec<f64>> {
        let v = self.vehicle(theta, effect, extra).ok()?;
        let model = VehicleModel::new(&v, SteeringInput::Angle).ok()?;
        Some(suspension_bench::run(&model, self.corner, &self.travel, self.dt))
    }
}
