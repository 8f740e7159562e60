//! Closing the loop on an experiment: `fit EXPERIMENT --add EFFECT`, `report EXPERIMENT` and `demo` (the whole
//! story on an embedded data set with a hidden effect).

use super::CliError;
use crate::analysis::add_effect::{self, AddedFit};
use crate::analysis::compare::{compare_records, simulate};
use crate::analysis::diagnose::{self, Diagnosis};
use crate::analysis::experiment::{self, Experiment};
use crate::analysis::synthetic::BenchData;
use crate::analysis::{compare, report};
use crate::model::vehicle::Vehicle;
use crate::sim::record::write_atomic;
use std::path::Path;

/// Writes `value` as pretty JSON atomically when a path is given (every command's `--json`).
pub(super) fn write_json(path: Option<&Path>, value: &serde_json::Value) -> Result<(), CliError> {
    if let Some(p) = path {
        let text = serde_json::to_string_pretty(value)?;
        write_atomic(p, text.as_bytes())?;
    }
    Ok(())
}

/// `wheelload fit EXPERIMENT [--add EFFECT] [--free KEY ...] [--staged] [--out vehicle.toml] [--json FILE]`
/// (without `--add`, at least one `--free`).
pub fn fit_experiment(path: &Path, effect: Option<&str>, free: &[String], staged: bool, out: Option<&Path>, json: Option<&Path>) -> Result<(), CliError> {
    let e = experiment::load(path)?;
    let a = match effect {
        _ if staged => add_effect::fit_staged(&e, effect, free)?,
        Some(effect) => add_effect::fit_with_effect(&e, effect, free)?,
        None => add_effect::fit_free(&e, free)?,
    };
    print!("{}", add_effect::report(&a));
    write_json(json, &serde_json::to_value(&a)?)?;
    if let Some(o) = out {
        write_vehicle(&a, o)?;
    }
    Ok(())
}

fn write_vehicle(a: &AddedFit, out: &Path) -> Result<(), CliError> {
    let mut v = a.vehicle.clone();
    write_atomic(out, v.to_documented_toml().as_bytes())?;
    println!("updated vehicle file: {}", out.display());
    Ok(())
}

/// Diagnosis, then the refit with `add` (or with the diagnosed winner), then the page.
/// `progress` is told each stage.
fn story(e: &Experiment, add: Option<&str>, progress: &dyn Fn(&str)) -> Result<(Diagnosis, Option<AddedFit>, String), CliError> {
    let d = diagnose::diagnose_reporting(e, &|s| progress(&format!("diagnosis: {s}")))?;
    progress("refit and page");
    let effect = add.map(str::to_string).or_else(|| d.winner.as_ref().map(|w| w.name.clone()));
    let a = match effect {
        Some(eff) => Some(add_effect::fit_with_effect(e, &eff, &[])?),
        None => None,
    };
    let page = report::html(e, &simulate(e)?, &d, a.as_ref())?;
    Ok((d, a, page))
}

/// `wheelload report EXPERIMENT --out report.html [--add EFFECT] [--json FILE]`.
pub fn report_command(path: &Path, out: &Path, add: Option<&str>, json: Option<&Path>) -> Result<(), CliError> {
    let e = experiment::load(path)?;
    let spinner = crate::progress::Spinner::start(&format!("report {}", path.display()), true);
    let (d, a, page) = story(&e, add, &|s| spinner.stage(s))?;
    drop(spinner);
    write_atomic(out, page.as_bytes())?;
    println!("verdict: {}\nreport written: {}", d.verdict, out.display());
    write_json(json, &serde_json::json!({ "diagnosis": d, "refit": a }))
}

/// `wheelload demo [--out DIR] [--json FILE]`: exports the default FMU, then on a bench record generated
/// with a hidden strut friction (plus a 3 % stiffer spring, 5 % stronger damper, 1 % noise and a slow drift) runs compare,
/// diagnose, the refit with the named effect and the report, printing the figures.
pub fn demo(dir: &Path, json: Option<&Path>) -> Result<(), CliError> {
    crate::output::create_dir_all(dir).map_err(CliError::file(dir))?;
    let bar = indicatif::ProgressBar::new(6);
    bar.set_style(indicatif::ProgressStyle::with_template("{msg:40} [{bar:30}] {pos}/{len}").unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()));
    let step = |msg: &str| {
        bar.set_message(msg.to_string());
        bar.inc(1);
    };
    step("exporting the default FMU");
    let fmu = dir.join("wheelload.fmu");
    super::export::run(&super::export::Args {
        vehicle: None,
        set: &[],
        road_from: None,
        subsystem: None,
        corners: &[],
        tire: None,
        protect: None,
        split: false,
        out: &fmu,
        json: None,
    })?;
    step("generating the bench record (hidden effect)");
    let data = BenchData { hidden: &["effects.strut_friction.enabled=true"], drift: 0.003, seed: 2026, ..BenchData::default() };
    let exp_path = data.write(&Vehicle::default_car(), &dir.join("bench"))?;
    let e = experiment::load(&exp_path)?;
    step("comparing with the default vehicle");
    let given = compare_records(&e, &simulate(&e)?)?;
    step("diagnosing, refitting, reporting");
    let (d, a, page) = story(&e, None, &|s| bar.set_message(s.to_string()))?;
    step("writing the report");
    let report_path = dir.join("report.html");
    write_atomic(&report_path, page.as_bytes())?;
    if let Some(a) = &a {
        write_vehicle(a, &dir.join("fitted_vehicle.toml"))?;
    }
    bar.finish_and_clear();
    println!("\n== 1. the default vehicle against the bench record ({})", exp_path.display());
    print!("{}", compare::report(&given).lines().take(4).collect::<Vec<_>>().join("\n"));
    println!("\n\n== 2. which effect is missing");
    print!("{}", diagnose::report(&d));
    if let Some(a) = &a {
        println!("\n== 3. refit with {} added", a.effect);
        print!("{}", add_effect::report(a));
    }
    println!("\nthe hidden effect was strut_friction (amplitude 1); report: {}", report_path.display());
    write_json(json, &serde_json::json!({ "compare": given, "diagnosis": d, "refit": a, "report": report_path }))
}
