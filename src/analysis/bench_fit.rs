//! Identification of the suspension bearing characteristic (thesis ch. 4) from uniaxial bench records: travel
//! z(t) imposed at the wheel centre, force F(t) measured at the wheel, fixed sample time dt.
//!
//! Model (the bench of `sim::rigs::suspension_bench`, force at the wheel, jounce +):
//!   F(z, ż) = MR_s(z)·(F_pre + k·d(z)) + MR_d·s·F_d(MR_d ż) + MR_d·F_LuGre(MR_d ż; Fc, Fs) + MR_d·Δc·max(MR_d ż, 0) + F_0
//! with k the spring rate, F_d the damper table, s a scale on its forces, Fc/Fs the strut friction's Coulomb and
//! break-away force, Δc the damper asymmetry and F_0 a force offset (load-cell zero, preload mismatch; not a
//! vehicle parameter). The candidate vehicle is built with `Vehicle::set` for every evaluation, then
//! `VehicleModel::new` and `suspension_bench::run`; the residual is F_model − F_measured over all samples
//! of the stage's records (after `skip` seconds each: the friction state at a record's start is unknown).
//!
//! **Separation of static and dynamic parameters** (the thesis's procedure): stages run in order, each fitting
//! its free parameters with the others held at the values reached so far.
//! - static stage on quasi-static data (slow triangle wave, |ż| of a few mm/s): spring rate k from the loop's
//!   slope, Coulomb force Fc from its width (2·MR_d·g(v) between the branches, g the Stribeck curve), offset F_0
//!   from its level. The break-away force is tied, Fs = ratio·Fc ([`StictionTie`]), or left to the user as a
//!   free key. Velocity-dependent forces are small but not zero at quasi-static speed: the damper's share of the
//!   loop width (≈ MR_d²(c_comp + c_reb)·v) is taken from the current table, so an error in the table biases Fc
//!   by about that share times the table's relative error; repeating the stages ([static, dynamic, static,
//!   dynamic], block-coordinate descent) removes it.
//! - dynamic stage on sine sweeps with the static parameters fixed: damper table scale s (one multiplier on
//!   every `axle.<front|rear>.damper.force[i]`, relative to the table at the stage start) and the damper
//!   asymmetry Δc (`effects.damper_asymmetry.amplitude`, compression only, so separable from s).
//!
//! A stage whose free keys lie under `effects.<name>.` switches that effect on. Free-key bounds are the
//! parameter table's physical bounds (`params::Meta`) unless given. Uncertainty: `analysis::fit` (white-noise
//! assumption; a measured record's noise is rarely white, so treat σ as a lower bound).
//!
//! Records in CSV (`crate::sim::record`): columns `time` (s, uniform step), `susp.<corner>.travel` (m, jounce
//! +), `bench.force` (N, + pushes the wheel down), as `wheelload rig suspension_bench` writes them.
//!
//! Limits: one corner; the bench's travel rate comes from central differences of the recorded travel (noisy
//! travel signals need low-pass filtering first); the LuGre pre-sliding deflection and Stribeck velocity stay
//! at their vehicle values unless made free keys.

use crate::analysis::error::AnalysisError;
use crate::analysis::fit::{fit, FitResult, FreeParam};
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
use crate::params::{self, ParamError};
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::record::Record;
use crate::sim::rigs::suspension_bench;
use std::path::Path;

/// Name of the bench force channel (N).
pub const FORCE_CHANNEL: &str = "bench.force";

/// Name of the travel channel of a corner (m), e.g. `susp.FL.travel`.
pub fn travel_channel(corner: Corner) -> String {
    format!("susp.{}.travel", corner.name())
}

const COULOMB: &str = "effects.strut_friction.lugre.coulomb";
const STICTION: &str = "effects.strut_friction.lugre.stiction";

/// One bench record: travel and force sampled at a fixed step.
#[derive(Debug, Clone, PartialEq)]
pub struct BenchRecord {
    pub travel: Vec<f64>,
    pub force: Vec<f64>,
    pub dt: f64,
    /// Where it came from (for messages).
    pub source: String,
}

impl BenchRecord {
    pub fn new(travel: Vec<f64>, force: Vec<f64>, dt: f64, source: &str) -> Result<Self, AnalysisError> {
        if travel.len() != force.len() {
            return Err(format!("{source}: {} travel samples but {} force samples", travel.len(), force.len()).into());
        }
        if travel.len() < 3 {
            return Err(format!("{source}: {} samples, need at least 3", travel.len()).into());
        }
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(format!("{source}: sample time {dt} s must be positive").into());
        }
        if let Some(k) = travel.iter().zip(&force).position(|(z, f)| !z.is_finite() || !f.is_finite()) {
            return Err(format!("{source}: sample {k} is not finite").into());
        }
        Ok(Self { travel, force, dt, source: source.to_string() })
    }

    /// From a record with `time`, `susp.<corner>.travel` and `bench.force` columns (uniform time step).
    pub fn from_record(rec: &Record, corner: Corner, source: &str) -> Result<Self, AnalysisError> {
        let tname = travel_channel(corner);
        let travel = rec.channel(&tname).ok_or_else(|| format!("{source}: no column '{tname}' (m)"))?;
        let force = rec.channel(FORCE_CHANNEL).ok_or_else(|| format!("{source}: no column '{FORCE_CHANNEL}' (N)"))?;
        let t = &rec.time;
        if t.len() < 3 {
            return Err(format!("{source}: {} samples, need at least 3", t.len()).into());
        }
        let dt = (t[t.len() - 1] - t[0]) / (t.len() - 1) as f64;
        if dt.is_nan() || dt <= 0.0 {
            return Err(format!("{source}: time does not increase").into());
        }
        if let Some(k) = t.windows(2).position(|w| ((w[1] - w[0]) - dt).abs() > 1e-6 * dt + 1e-12) {
            return Err(format!("{source}: non-uniform time at data row {} (t = {} s): resample to a fixed step", k + 2, t[k + 1]).into());
        }
        Self::new(travel, force, dt, source)
    }

    /// Reads a bench CSV (see the module doc for the columns); errors name the file.
    pub fn from_csv(path: &Path, corner: Corner) -> Result<Self, AnalysisError> {
        let rec = Record::read_csv(path).map_err(|e| e.to_string())?;
        Self::from_record(&rec, corner, &path.display().to_string())
    }

    /// As a record with the canonical channel names (for `write_csv`).
    pub fn to_record(&self, corner: Corner) -> Record {
        let tname = travel_channel(corner);
        let mut rec = Record::new(&[tname.as_str(), FORCE_CHANNEL], &["m", "N"]);
        for (k, (z, f)) in self.travel.iter().zip(&self.force).enumerate() {
            rec.push(k as f64 * self.dt, &[*z, *f]);
        }
        rec
    }

    /// The bench force of `vehicle` for a travel history (synthetic record; noise is the caller's).
    pub fn simulate(vehicle: &Vehicle, corner: Corner, travel: Vec<f64>, dt: f64, source: &str) -> Result<Self, AnalysisError> {
        let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
        let force = suspension_bench::run(&model, corner, &travel, dt);
        Self::new(travel, force, dt, source)
    }
}

/// The records of a bench test, by kind.
#[derive(Debug, Clone, Default)]
pub struct BenchRecords {
    /// Slow triangle waves (static characteristic and friction loop).
    pub quasi_static: Vec<BenchRecord>,
    /// Sine sweeps (damping).
    pub dynamic: Vec<BenchRecord>,
}

/// Which records a stage fits.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Data {
    QuasiStatic,
    Dynamic,
    All,
}

/// A quantity the bench fit can identify.
#[derive(Debug, Clone, PartialEq)]
pub enum BenchParam {
    /// Any real vehicle key (`axle.front.spring.rate`, `effects.strut_friction.lugre.coulomb`, ...).
    Key(String),
    /// Multiplier on every force of the corner's damper table (relative to the table at the stage start).
    DamperScale,
    /// Additive force offset at the bench (N), not a vehicle parameter.
    ForceOffset,
}

/// A free parameter of a stage: start from the current value (None) or a given one; bounds from the
/// parameter table (None) or given.
#[derive(Debug, Clone, PartialEq)]
pub struct StageParam {
    pub param: BenchParam,
    pub start: Option<f64>,
    pub bounds: Option<(f64, f64)>,
}

impl StageParam {
    pub fn key(k: &str) -> Self {
        Self { param: BenchParam::Key(k.to_string()), start: None, bounds: None }
    }
    pub fn of(param: BenchParam) -> Self {
        Self { param, start: None, bounds: None }
    }
}

/// How the strut friction's break-away force follows the Coulomb force when the latter is fitted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StictionTie {
    /// Untied: stiction keeps its value (or is a free key itself).
    Untied,
    /// Fs = (Fs/Fc of the vehicle at the stage start)·Fc.
    BaseRatio,
    /// Fs = ratio·Fc (ratio ≥ 1).
    Ratio(f64),
}

/// One stage of the identification.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    pub name: String,
    pub data: Data,
    pub free: Vec<StageParam>,
    pub stiction: StictionTie,
    /// Seconds at the start of each record left out of the residual.
    pub skip: f64,
}

impl Stage {
    /// Static stage: spring rate of the corner's axle, strut-friction Coulomb force (stiction tied at the base
    /// ratio) and force offset, on the quasi-static records.
    pub fn static_default(corner: Corner) -> Self {
        Self {
            name: "static".into(),
            data: Data::QuasiStatic,
            free: vec![StageParam::key(&format!("axle.{}.spring.rate", axle_name(corner))), StageParam::key(COULOMB), StageParam::of(BenchParam::ForceOffset)],
            stiction: StictionTie::BaseRatio,
            skip: 0.0,
        }
    }

    /// Dynamic stage: damper table scale and damper asymmetry on the sweeps, statics fixed.
    pub fn dynamic_default() -> Self {
        Self {
            name: "dynamic".into(),
            data: Data::Dynamic,
            free: vec![StageParam::of(BenchParam::DamperScale), StageParam::key("effects.damper_asymmetry.amplitude")],
            stiction: StictionTie::Untied,
            skip: 0.0,
        }
    }
}

/// The result of all stages: one `FitResult` per stage (in order), the vehicle with every fitted value and the
/// fitted force offset.
#[derive(Debug, Clone)]
pub struct BenchFit {
    pub stages: Vec<FitResult>,
    pub vehicle: Vehicle,
    pub force_offset: f64,
}

fn axle_name(c: Corner) -> &'static str {
    if c.is_front() {
        "front"
    } else {
        "rear"
    }
}

/// Applies `key=value` assignments; ones that fail only because of a relation with a later one
/// (e.g. coulomb above the old stiction) are retried after the others.
fn apply(v: &mut Vehicle, assignments: &[(String, f64)]) -> Result<(), AnalysisError> {
    let mut pending: Vec<&(String, f64)> = assignments.iter().collect();
    loop {
        let mut failed = Vec::new();
        let mut last_err = None;
        for a in &pending {
            if let Err(e) = v.set_value(&a.0, a.1) {
                failed.push(*a);
                last_err = Some(e);
            }
        }
        if failed.is_empty() {
            return Ok(());
        }
        if failed.len() == pending.len() {
            return Err(last_err.expect("a failed assignment left its error").into());
        }
        pending = failed;
    }
}

fn flat_value(v: &mut Vehicle, key: &str) -> Result<(f64, params::Meta), ParamError> {
    params::find_flat(&v.params, key).map(|p| (p.value, p.meta)).ok_or_else(|| ParamError::Unknown(key.to_string()))
}

/// Runs the stages in order from `base`; see the module doc.
pub fn fit_bench(base: &Vehicle, corner: Corner, records: &BenchRecords, stages: &[Stage]) -> Result<BenchFit, AnalysisError> {
    let mut vehicle = base.clone();
    let mut offset = 0.0;
    let mut results = Vec::new();
    for stage in stages {
        let ctx = |cause: AnalysisError| AnalysisError::BenchStage { stage: stage.name.to_string(), cause: Box::new(cause) };
        let recs: Vec<&BenchRecord> = match stage.data {
            Data::QuasiStatic => records.quasi_static.iter().collect(),
            Data::Dynamic => records.dynamic.iter().collect(),
            Data::All => records.quasi_static.iter().chain(&records.dynamic).collect(),
        };
        if recs.is_empty() {
            return Err(ctx(format!("no {:?} records", stage.data).into()));
        }
        // Switch on the effects whose parameters are free.
        for sp in &stage.free {
            if let BenchParam::Key(k) = &sp.param {
                if let Some(rest) = k.strip_prefix("effects.") {
                    let effect = rest.split('.').next().unwrap_or_default();
                    vehicle.set_value(&format!("effects.{effect}.enabled"), 1.0).map_err(|e| ctx(e.into()))?;
                }
            }
        }
        let damper_key = format!("axle.{}.damper.force", axle_name(corner));
        let damper_table = match axle_name(corner) {
            "front" => vehicle.params.axle.front.damper.force.clone(),
            _ => vehicle.params.axle.rear.damper.force.clone(),
        };
        let ratio = match stage.stiction {
            StictionTie::Untied => None,
            StictionTie::Ratio(r) => Some(r),
            StictionTie::BaseRatio => {
                let l = &vehicle.params.effects.strut_friction.lugre;
                Some(if l.coulomb > 0.0 { l.stiction / l.coulomb } else { 1.0 })
            }
        };
        let mut free = Vec::new();
        for sp in &stage.free {
            let (name, current, min, max) = match &sp.param {
                BenchParam::Key(k) => {
                    let (v, meta) = flat_value(&mut vehicle, k).map_err(|e| ctx(e.into()))?;
                    (k.clone(), v, meta.min, meta.max)
                }
                BenchParam::DamperScale => (format!("{damper_key}[*] scale"), 1.0, 0.0, f64::INFINITY),
                BenchParam::ForceOffset => ("bench.force offset".to_string(), offset, f64::NEG_INFINITY, f64::INFINITY),
            };
            let (min, max) = sp.bounds.unwrap_or((min, max));
            free.push(FreeParam { name, start: sp.start.unwrap_or(current), min, max });
        }

        // Residual samples: all records after `skip`.
        let skips: Vec<usize> = recs.iter().map(|r| ((stage.skip / r.dt).round() as usize).min(r.force.len())).collect();
        let stage_vehicle = vehicle.clone();
        let assignments = |x: &[f64]| -> (Vec<(String, f64)>, f64) {
            let mut a = Vec::new();
            let mut off = offset;
            for (sp, xi) in stage.free.iter().zip(x) {
                match &sp.param {
                    BenchParam::Key(k) => {
                        a.push((k.clone(), *xi));
                        if k == COULOMB {
                            if let Some(r) = ratio {
                                a.push((STICTION.to_string(), r * xi));
                            }
                        }
                    }
                    BenchParam::DamperScale => {
                        for (i, f) in damper_table.iter().enumerate() {
                            a.push((format!("{damper_key}[{}]", i + 1), f * xi));
                        }
                    }
                    BenchParam::ForceOffset => off = *xi,
                }
            }
            (a, off)
        };
        let mut residual = |x: &[f64]| -> Option<Vec<f64>> {
            let (a, off) = assignments(x);
            let mut v = stage_vehicle.clone();
            apply(&mut v, &a).ok()?;
            let model = VehicleModel::new(&v, SteeringInput::Angle).ok()?;
            let mut r = Vec::new();
            for (rec, &s) in recs.iter().zip(&skips) {
                let f = suspension_bench::run(&model, corner, &rec.travel, rec.dt);
                r.extend(f[s..].iter().zip(&rec.force[s..]).map(|(m, y)| m + off - y));
            }
            Some(r)
        };
        let result = fit(&free, &mut residual).map_err(|e| ctx(e.into()))?;
        let (a, off) = assignments(&result.values);
        apply(&mut vehicle, &a).map_err(ctx)?;
        offset = off;
        results.push(result);
    }
    Ok(BenchFit { stages: results, vehicle, force_offset: offset })
}
