//! `wheelload fit suspension_bench`: identification of a corner's bearing characteristic from bench
//! records, static parameters first (quasi-static triangle: spring rate, strut friction), then dynamic ones
//! (sine sweeps: damper scale, damper asymmetry), as the thesis separates them; writes the updated vehicle.
//! `wheelload fit kc_rig --input FILE`: the corner's K&C curves, compliances and K&C hysteresis in one shot
//! (`analysis::kc_fit`).

use super::CliError;
use crate::analysis::bench_fit::{fit_bench, BenchRecord, BenchRecords, Stage};
use crate::analysis::kc_fit::{fit_kc, KcRecord};
use crate::model::corner::Corner;
use std::path::Path;

pub struct Args<'a> {
    pub rig: &'a str,
    pub vehicle: Option<&'a Path>,
    pub set: &'a [String],
    pub corner: &'a str,
    pub quasi_static: &'a [std::path::PathBuf],
    pub dynamic: &'a [std::path::PathBuf],
    pub input: Option<&'a Path>,
    pub hysteresis: bool,
    pub out: Option<&'a Path>,
    pub json: Option<&'a Path>,
}

pub fn run(a: &Args) -> Result<(), CliError> {
    let corner = Corner::parse(a.corner).ok_or_else(|| format!("--corner {}: one of FL FR RL RR", a.corner))?;
    match a.rig {
        "suspension_bench" => bench(a, corner),
        "kc_rig" => kc(a, corner),
        other => Err(format!(
            "fit: rig '{other}' is not supported (suspension_bench, kc_rig), nor is it an experiment file; records of the \
             tire_rig, steering_rig or a vehicle go through an experiment TOML: `wheelload fit exp.toml --free KEY [--add EFFECT]`"
        )
        .into()),
    }
}

fn kc(a: &Args, corner: Corner) -> Result<(), CliError> {
    let input = a.input.ok_or("fit kc_rig: give --input FILE.csv (a kc_rig record)")?;
    let vehicle = super::load_vehicle(a.vehicle, a.set)?;
    let record = KcRecord::from_csv(input, corner)?;
    let t0 = std::time::Instant::now();
    let fit = fit_kc(&vehicle, corner, &record, a.hysteresis)?;
    println!("{}", fit.result);
    println!("{:<28} {:>14} {:>14}", "channel", "RMS/range before", "after");
    for (n, b, after) in &fit.channels {
        println!("{n:<28} {b:>14.3e} {after:>14.3e}");
    }
    println!("fitted in {:.2} s", t0.elapsed().as_secs_f64());
    if let Some(j) = a.json {
        let channels: Vec<_> = fit.channels.iter().map(|(n, b, after)| serde_json::json!({"name": n, "rms_before": b, "rms_after": after})).collect();
        let mut doc = fit_json(&fit.result);
        doc["channels"] = serde_json::json!(channels);
        super::close_loop::write_json(Some(j), &doc)?;
    }
    write_vehicle(a.out, &fit.vehicle)
}

/// The JSON fields of one LM fit (docs/json.md: fit).
fn fit_json(r: &crate::analysis::fit::FitResult) -> serde_json::Value {
    serde_json::json!({"names": r.names, "values": r.values, "std_dev": r.std_dev, "rms_before": r.rms_before, "rms_after": r.rms_after, "evaluations": r.evaluations, "termination": r.termination})
}

fn write_vehicle(out: Option<&Path>, vehicle: &crate::model::vehicle::Vehicle) -> Result<(), CliError> {
    if let Some(out) = out {
        let mut v = vehicle.clone();
        let text = v.to_documented_toml();
        crate::sim::record::write_atomic(out, text.as_bytes())?;
        println!("updated vehicle file: {}", out.display());
    }
    Ok(())
}

fn bench(a: &Args, corner: Corner) -> Result<(), CliError> {
    if a.quasi_static.is_empty() && a.dynamic.is_empty() {
        return Err("give --static FILE.csv (slow triangle wave) and/or --dynamic FILE.csv (sine sweeps)".into());
    }
    let vehicle = super::load_vehicle(a.vehicle, a.set)?;
    let read = |files: &[std::path::PathBuf]| -> Result<Vec<BenchRecord>, CliError> {
        files.iter().map(|f| BenchRecord::from_csv(f, corner)).collect::<Result<_, _>>().map_err(CliError::from)
    };
    let records = BenchRecords { quasi_static: read(a.quasi_static)?, dynamic: read(a.dynamic)? };
    let mut stages = Vec::new();
    if !records.quasi_static.is_empty() {
        stages.push(Stage::static_default(corner));
    }
    if !records.dynamic.is_empty() {
        stages.push(Stage::dynamic_default());
    }
    let t0 = std::time::Instant::now();
    let fit = fit_bench(&vehicle, corner, &records, &stages)?;
    for (s, r) in stages.iter().zip(&fit.stages) {
        println!("stage {}:\n{r}", s.name);
    }
    println!("fitted in {:.2} s", t0.elapsed().as_secs_f64());
    if let Some(j) = a.json {
        let stages: Vec<_> = fit.stages.iter().map(fit_json).collect();
        super::close_loop::write_json(Some(j), &serde_json::json!({ "stages": stages }))?;
    }
    write_vehicle(a.out, &fit.vehicle)
}
