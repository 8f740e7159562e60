//! One identification problem for every experiment: the measured samples, the base parameters an engineer
//! re-tunes first, the model's response for parameters θ with optionally one effect of the catalogue at an
//! amplitude and further parameters by key, and the error measure reported. `diagnose` and `fit` work on any
//! [`RigProblem`]; [`problem`] is the one place that picks the rig's.
//! - suspension bench: [`bench`] (the bench force; spring rate and damper scale);
//! - K&C, tyre and steering rigs and the vehicle: [`vehicle`] (the compared channels scaled by their ranges
//!   and stacked).

pub mod bench;
pub mod kept;
pub mod vehicle;

use crate::analysis::differentiate::Differentiator;
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::fit::FreeParam;
use crate::analysis::free_curve::FreeCurve;
use crate::analysis::sensors::{ChannelDelay, ChannelGain};
use crate::model::vehicle::Vehicle;
use bench::Bench;
use vehicle::VehicleProblem;

/// An effect at an amplitude, by name.
pub type EffectAt<'a> = Option<(&'a str, f64)>;

/// See the module doc.
pub trait RigProblem {
    /// The measured samples as `response` gives the model's (stacked channel segments).
    fn measured(&self) -> &[f64];
    /// The base parameters with their starts (the vehicle's values) and bounds.
    fn base(&self) -> &[FreeParam];
    /// The vehicle the problem starts from.
    fn base_vehicle(&self) -> &Vehicle;
    /// The vehicle for base parameters θ, an optional effect at an amplitude and further (key, value).
    fn vehicle(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)]) -> Result<Vehicle, AnalysisError>;
    /// The model's response for the same; None when that vehicle is invalid or its run fails.
    fn response(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)]) -> Option<Vec<f64>>;
    /// The error measure reported for a response (NRMSE, pooled over the channels).
    fn score(&self, model: &[f64]) -> f64;
    /// How many channel segments `measured` stacks.
    fn segments(&self) -> usize;
    /// The compared channels' delays among the base parameters θ (with their standard deviations `std`).
    fn delays(&self, _theta: &[f64], _std: &[f64]) -> Vec<ChannelDelay> {
        Vec::new()
    }
    /// The gain errors of the channels whose sensors declare them uncertain, among θ (with `std`).
    fn gains(&self, _theta: &[f64], _std: &[f64]) -> Vec<ChannelGain> {
        Vec::new()
    }
    /// Highest degree of the drift polynomials the record may choose (`analysis::drift::nuisance`): more than the
    /// least only where the physics' own slow shapes are told from a drift (the bench's spring and damper).
    fn drift_max_degree(&self) -> usize {
        crate::analysis::drift::DRIFT_DEGREE
    }
    /// The same problem with the drives' measured noise added once more (a fresh realisation of the noise
    /// `drives` estimates, smoothed by the same window), and that noise on the first drive channel: how much a
    /// candidate "explains" of the residual only because the drive is noisy (`diagnose`). None where no drive
    /// is measured with noise.
    fn with_more_drive_noise(&self) -> Option<(Box<dyn RigProblem + '_>, Vec<f64>)> {
        None
    }
    /// How the measured drive channels were smoothed and differentiated.
    fn drives(&self) -> Vec<Differentiator> {
        Vec::new()
    }
    /// A base table the diagnosis may free point by point in place of a base scale (`analysis::free_curve`).
    fn free_curve(&self) -> Option<FreeCurve> {
        None
    }
}

/// The experiment's problem, with the effects `off` switched off in its base vehicle.
pub fn problem<'a>(exp: &'a Experiment, off: &[&str]) -> Result<Box<dyn RigProblem + 'a>, AnalysisError> {
    let mut base = exp.vehicle.clone();
    for name in off {
        base.disable_effect(name).map_err(|e| format!("{}: {e}", exp.file.display()))?;
    }
    Ok(match exp.spec.rig {
        Rig::SuspensionBench => Box::new(Bench::from_experiment(exp, base)?),
        Rig::Vehicle | Rig::KcRig | Rig::TireRig | Rig::SteeringRig => Box::new(VehicleProblem::from_experiment(exp, base)?),
    })
}
