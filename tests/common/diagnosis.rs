//! Helpers shared by the diagnosis tests on generated records (included with `#[path = "common/diagnosis.rs"] mod common_diagnosis;`).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use wheelload::analysis::diagnose::{diagnose, report, Diagnosis};
use wheelload::analysis::experiment::{self, Experiment};
use wheelload::model::vehicle::Vehicle;

/// Sensor noise of the generated records, as a share of each channel's range.
pub const NOISE: f64 = 0.01;

/// The NRMSE floor of a generated record: its noise and its drift (`synthetic::DRIFT`, a sine of amplitude D and
/// half to one cycle over the record: mean square D²/2 within a third, the floor within 1 %).
pub fn floor() -> f64 {
    let d = wheelload::analysis::synthetic::DRIFT;
    (NOISE * NOISE + d * d / 2.0).sqrt()
}

/// The experiment a generator (`synthetic::*Data::write`) writes for the default car, loaded; its scratch
/// directory is removed again.
pub fn generated(name: &str, write: impl FnOnce(&Vehicle, &Path) -> Result<PathBuf, wheelload::analysis::error::AnalysisError>) -> Experiment {
    let d = std::env::temp_dir().join(format!("wheelload_diagnose_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let e = experiment::load(&write(&Vehicle::default_car(), &d).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(&d);
    e
}

/// The fitted value of `key` in a refit.
pub fn fitted(a: &wheelload::analysis::add_effect::AddedFit, key: &str) -> f64 {
    a.names.iter().position(|n| n == key).map(|i| a.values[i]).unwrap_or_else(|| panic!("{key} not in the refit"))
}

/// Diagnoses `e` and checks that `effect` ranks first and is confirmed by its refit (ΔBIC < −10, lower SSE on
/// the held-out blocks).
pub fn assert_named(e: &Experiment, effect: &str) -> Diagnosis {
    let dg = diagnose(e).unwrap();
    println!("{}", report(&dg));
    assert_eq!(dg.candidates[0].name, effect, "{}", report(&dg));
    let w = dg.winner.as_ref().unwrap_or_else(|| panic!("no winner\n{}", report(&dg)));
    assert!(w.name == effect && w.delta_bic < -10.0 && w.holdout_ratio < 1.0, "{}", report(&dg));
    dg
}

/// Diagnoses a record with no hidden effect: no winner, and the verdict says so.
pub fn assert_nothing_found(e: &Experiment) {
    let dg = diagnose(e).unwrap();
    println!("{}", report(&dg));
    assert!(dg.winner.is_none(), "{}", report(&dg));
    assert_eq!(dg.verdict, "no missing effect found", "{}", report(&dg));
}
