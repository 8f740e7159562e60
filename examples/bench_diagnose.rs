//! Benchmark: diagnose plus the refit with the named effect on a 60 s suspension-bench record at 1 kHz
//! (generated with a hidden strut friction, 3 % spring mismatch, 1 % noise). Best of three.
//! Run: `cargo run --release --example bench_diagnose` (figures in docs/validation.md).

use std::time::Instant;
use wheelload::analysis::add_effect::fit_with_effect;
use wheelload::analysis::diagnose::diagnose;
use wheelload::analysis::experiment;
use wheelload::analysis::synthetic::BenchData;
use wheelload::model::vehicle::Vehicle;

fn main() {
    let dir = std::env::temp_dir().join(format!("wheelload-bench-diagnose-{}", std::process::id()));
    let data = BenchData { hidden: &["effects.strut_friction.enabled=true"], dt: 1e-3, duration: Some(60.0), ..BenchData::default() };
    let e = experiment::load(&data.write(&Vehicle::default_car(), &dir).unwrap()).unwrap();
    let t_rec = e.meas.time.last().copied().unwrap_or(0.0);
    let (mut best_d, mut best_f) = (f64::INFINITY, f64::INFINITY);
    for _ in 0..3 {
        let t0 = Instant::now();
        let d = diagnose(&e).unwrap();
        let t1 = Instant::now();
        let a = fit_with_effect(&e, &d.candidates[0].name, &[]).unwrap();
        let t2 = Instant::now();
        best_d = best_d.min((t1 - t0).as_secs_f64());
        best_f = best_f.min((t2 - t1).as_secs_f64());
        assert!(a.nrmse_after < a.nrmse_retuned);
    }
    println!(
        "{:.1} s record at 1 kHz ({} samples): diagnose {:.2} s, refit with the named effect {:.2} s, total {:.2} s (best of 3)",
        t_rec,
        e.meas.len(),
        best_d,
        best_f,
        best_d + best_f
    );
    let _ = std::fs::remove_dir_all(&dir);
}
