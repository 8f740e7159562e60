//! The suspension-bench identification problem of an experiment: the bench force of the experiment's corner
//! as a function of the base parameters θ = (spring rate of its axle, scale on every force of its damper
//! table), optionally with one effect of the catalogue at an amplitude and further parameters by key.

use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::fit::FreeParam;
use crate::analysis::metrics::nrmse;
use crate::analysis::problem::{EffectAt, RigProblem};
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::rigs::suspension_bench;

pub struct Bench {
    /// The experiment's vehicle (with the effects the caller switched off).
    pub base: Vehicle,
    pub corner: Corner,
    pub travel: Vec<f64>,
    pub dt: f64,
    pub spring_key: String,
    pub damper_key: String,
    pub damper_table: Vec<f64>,
    /// The measured bench force (N) and the base parameters.
    pub y: Vec<f64>,
    pub free: Vec<FreeParam>,
}

impl Bench {
    /// The problem of a bench experiment on the vehicle `base`: the measured force and the base parameters.
    pub fn from_experiment(exp: &Experiment, base: Vehicle) -> Result<Bench, AnalysisError> {
        let f = exp.file.display();
        if exp.spec.rig != Rig::SuspensionBench {
            return Err(format!("{f}: not a rig = \"suspension_bench\" experiment").into());
        }
        let corner = exp.corner.ok_or_else(|| format!("{f}: no corner"))?;
        let travel = exp.meas.channel(&exp.spec.drive[0]).ok_or_else(|| format!("{f}: no drive channel"))?;
        let y = exp.meas.channel("bench.force").ok_or_else(|| format!("{f}: the bench experiment must compare 'bench.force'"))?;
        let axle = if corner.is_front() { "front" } else { "rear" };
        let a = if corner.is_front() { &exp.vehicle.params.axle.front } else { &exp.vehicle.params.axle.rear };
        let (damper_table, k0) = (a.damper.force.clone(), a.spring.rate);
        let spring_key = format!("axle.{axle}.spring.rate");
        let damper_key = format!("axle.{axle}.damper.force");
        let free = vec![FreeParam::new(spring_key.clone(), k0, 0.2 * k0, 5.0 * k0), FreeParam::new(format!("{damper_key}[*] scale"), 1.0, 0.05, 20.0)];
        Ok(Bench { base, corner, travel, dt: exp.dt, spring_key, damper_key, damper_table, y, free })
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

    /// The vehicle for θ = [spring rate, damper scale], an optional (effect, amplitude) and extra (key, value).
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
        let v = self.vehicle(theta, effect, extra).ok()?;
        let model = VehicleModel::new(&v, SteeringInput::Angle).ok()?;
        Some(suspension_bench::run(&model, self.corner, &self.travel, self.dt))
    }

    fn score(&self, model: &[f64]) -> f64 {
        nrmse(&self.y, model)
    }

    fn segments(&self) -> usize {
        1
    }
}
