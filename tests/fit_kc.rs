//! K&C rig identification (`analysis::kc_fit`, `wheelload fit kc_rig`): a "truth" vehicle with other kinematic
//! curves and K&C hysteresis (loops and β) drives the rig along bounce strokes with minor loops; the record
//! gets white noise of 1 % of each channel's range. The one-shot fit from the default car must recover every
//! curve coefficient and the hysteresis within 4σ and a few per cent, and bring each channel's error to the
//! noise floor. A lateral-compliance record recovers the compliances. Bad records are named.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};
use std::process::Command;
use wheelload::analysis::kc_fit::{fit_kc, KcRecord};
use wheelload::model::corner::Corner;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::record::Record;
use wheelload::sim::rigs::kc_rig::{self, KcInput};

const NOISE: f64 = 0.01;

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

fn truth() -> Vehicle {
    let mut v = Vehicle::default_car();
    for s in [
        "axle.front.kinematics.toe_gradient=-0.05",
        "axle.front.kinematics.toe_curvature=0.4",
        "axle.front.kinematics.camber_gradient=-0.30",
        "axle.front.kinematics.half_track_gradient=0.12",
        "axle.front.kinematics.recession_gradient=-0.03",
        "effects.kc_hysteresis.enabled=true",
        "effects.kc_hysteresis.toe_loop=0.002",
        "effects.kc_hysteresis.camber_loop=0.001",
        "effects.kc_hysteresis.lateral_loop=0.0005",
        "effects.kc_hysteresis.longitudinal_loop=0.0012",
        "effects.kc_hysteresis.beta=0.006",
    ] {
        v.set(s).unwrap();
    }
    v
}

/// Bounce strokes ±60 mm with minor loops (two incommensurate sines), 40 s at 200 Hz, pad forces `force`.
fn inputs(force: impl Fn(f64) -> (f64, f64, f64)) -> (Vec<f64>, Vec<KcInput>) {
    let dt = 0.005;
    let t: Vec<f64> = (0..8000).map(|k| k as f64 * dt).collect();
    let tau = std::f64::consts::TAU;
    let i = t
        .iter()
        .map(|&t| {
            let (fx, fy, mz) = force(t);
            KcInput { travel: 0.045 * (tau * 0.1 * t).sin() + 0.015 * (tau * 0.37 * t).sin(), fx, fy, mz }
        })
        .collect();
    (t, i)
}

/// The rig's record of `v` with noise, written as `wheelload rig kc_rig` writes it.
fn write_record(v: &Vehicle, time: &[f64], inp: &[KcInput], seed: u64, path: &Path) {
    let out = kc_rig::run(&v.params, Corner::FL, inp);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let chans: Vec<Vec<f64>> = (0..4).map(|k| out.iter().map(|o| [o.toe, o.camber, o.lateral, o.longitudinal][k]).collect()).collect();
    let sigma: Vec<f64> = chans.iter().map(|c| NOISE * (c.iter().cloned().fold(f64::MIN, f64::max) - c.iter().cloned().fold(f64::MAX, f64::min))).collect();
    let names = ["susp.FL.travel", "tire.FL.Fx", "tire.FL.Fy", "tire.FL.Mz", "wheel.FL.toe", "wheel.FL.camber", "wheel.FL.lateral", "wheel.FL.longitudinal"];
    let mut rec = Record::new(&names, &["m", "N", "N", "N m", "rad", "rad", "m", "m"]);
    for (k, i) in inp.iter().enumerate() {
        let mut row = vec![i.travel, i.fx, i.fy, i.mz];
        row.extend((0..4).map(|c| chans[c][k] + sigma[c] * normal(&mut rng)));
        rec.push(time[k], &row);
    }
    rec.write_csv(path).unwrap();
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("wheelload_fit_kc_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn flat(v: &mut Vehicle, key: &str) -> f64 {
    wheelload::params::flatten(&mut v.params).into_iter().find(|p| p.key == key).unwrap().value
}

#[test]
fn one_shot_fit_recovers_the_curves_and_the_hysteresis() {
    let d = tmp("bounce");
    let (t, inp) = inputs(|_| (0.0, 0.0, 0.0));
    let mut truth = truth();
    write_record(&truth, &t, &inp, 7, &d.join("kc.csv"));
    let rec = KcRecord::from_csv(&d.join("kc.csv"), Corner::FL).unwrap();
    let fit = fit_kc(&Vehicle::default_car(), Corner::FL, &rec, true).unwrap();
    println!("{}", fit.result);
    for (n, b, a) in &fit.channels {
        println!("{n}: {b:.3e} -> {a:.3e}");
        assert!(*a < 1.2 * NOISE, "{n} ends at {a:.3e}, noise {NOISE}");
    }
    for (k, value) in fit.result.names.iter().zip(&fit.result.values) {
        let sigma = fit.result.std_of(k).unwrap();
        let expected = flat(&mut truth, k);
        let tol = 4.0 * sigma + 1e-9;
        println!("{k}: {value:.5e} ± {sigma:.1e} (truth {expected:.5e})");
        assert!((value - expected).abs() <= tol, "{k}: {value:e}, truth {expected:e}, σ {sigma:e}");
    }
    let beta = fit.result.value("effects.kc_hysteresis.beta").unwrap();
    assert!((beta / 0.006 - 1.0).abs() < 0.05, "β {beta}");
    let toe_loop = fit.result.value("effects.kc_hysteresis.toe_loop").unwrap();
    assert!((toe_loop / 0.002 - 1.0).abs() < 0.05, "toe loop {toe_loop}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn lateral_compliance_record_gives_the_compliances() {
    let d = tmp("lateral");
    // No travel, a lateral force triangle ±4 kN: only the lateral compliances are excited.
    let (t, mut inp) = inputs(|t| (0.0, 4000.0 * (std::f64::consts::TAU * 0.05 * t).sin(), 0.0));
    inp.iter_mut().for_each(|i| i.travel = 0.0);
    let mut truth = Vehicle::default_car();
    truth.set("axle.front.compliance.toe_per_lateral_force=-2.5e-6").unwrap();
    truth.set("axle.front.compliance.lateral_per_lateral_force=8e-7").unwrap();
    write_record(&truth, &t, &inp, 8, &d.join("kc.csv"));
    let rec = KcRecord::from_csv(&d.join("kc.csv"), Corner::FL).unwrap();
    let fit = fit_kc(&Vehicle::default_car(), Corner::FL, &rec, false).unwrap();
    println!("{}", fit.result);
    assert_eq!(fit.result.names.len(), 3, "only the lateral compliances are free: {:?}", fit.result.names);
    for k in ["toe_per_lateral_force", "camber_per_lateral_force", "lateral_per_lateral_force"] {
        let key = format!("axle.front.compliance.{k}");
        let (v, s) = (fit.result.value(&key).unwrap(), fit.result.std_of(&key).unwrap());
        let e = flat(&mut truth, &key);
        assert!((v - e).abs() < 4.0 * s && (v / e - 1.0).abs() < 0.02, "{k}: {v:e} ± {s:e}, truth {e:e}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn force_hysteresis_loops_come_back_from_a_compliance_record() {
    // Lateral force triangles ±4 kN with minor loops at zero travel; the truth has the K&C hysteresis against
    // force (toe loop 0.8 mrad, lateral 0.3 mm, β_F 400 N) besides its compliances.
    let d = tmp("force_loops");
    let tau = std::f64::consts::TAU;
    let (t, mut inp) = inputs(|t| (0.0, 3000.0 * (tau * 0.05 * t).sin() + 1000.0 * (tau * 0.17 * t).sin(), 0.0));
    inp.iter_mut().for_each(|i| i.travel = 0.0);
    let mut truth = Vehicle::default_car();
    for s in [
        "effects.kc_hysteresis.enabled=true",
        "effects.kc_hysteresis.toe_force_loop=0.0008",
        "effects.kc_hysteresis.camber_force_loop=0.0004",
        "effects.kc_hysteresis.lateral_force_loop=0.0003",
        "effects.kc_hysteresis.beta_force=400",
    ] {
        truth.set(s).unwrap();
    }
    write_record(&truth, &t, &inp, 10, &d.join("kc.csv"));
    let rec = KcRecord::from_csv(&d.join("kc.csv"), Corner::FL).unwrap();
    let fit = fit_kc(&Vehicle::default_car(), Corner::FL, &rec, true).unwrap();
    println!("{}", fit.result);
    for (k, truth_value) in [("toe_force_loop", 0.0008), ("lateral_force_loop", 0.0003), ("beta_force", 400.0)] {
        let key = format!("effects.kc_hysteresis.{k}");
        let v = fit.result.value(&key).unwrap();
        assert!((v / truth_value - 1.0).abs() < 0.05, "{k}: {v} (truth {truth_value})");
    }
    for (n, _, a) in &fit.channels {
        assert!(*a < 1.2 * NOISE, "{n} ends at {a:.3e}");
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn cli_fits_a_rig_record_and_names_bad_input() {
    let d = tmp("cli");
    let (t, inp) = inputs(|_| (0.0, 0.0, 0.0));
    write_record(&truth(), &t, &inp, 9, &d.join("kc.csv"));
    let exe = env!("CARGO_BIN_EXE_wheelload");
    let out = d.join("fitted.toml");
    let json = d.join("fit.json");
    let o = Command::new(exe).args(["fit", "kc_rig", "--input"]).arg(d.join("kc.csv")).arg("--out").arg(&out).arg("--json").arg(&json).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut fitted = Vehicle::load(&out).unwrap();
    assert!((flat(&mut fitted, "effects.kc_hysteresis.beta") / 0.006 - 1.0).abs() < 0.05);
    assert!(fitted.params.effects.kc_hysteresis.enabled);
    let j: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(j["channels"].as_array().unwrap().iter().all(|c| c["rms_after"].as_f64().unwrap() < c["rms_before"].as_f64().unwrap()));

    // A record without any measured channel, and no --input: clear errors, nothing written.
    let mut bad = Record::new(&["susp.FL.travel"], &["m"]);
    bad.push(0.0, &[0.0]);
    bad.push(0.01, &[0.01]);
    bad.write_csv(&d.join("bad.csv")).unwrap();
    let out2 = d.join("never.toml");
    let o = Command::new(exe).args(["fit", "kc_rig", "--input"]).arg(d.join("bad.csv")).arg("--out").arg(&out2).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("no measured channel"), "{err}");
    assert!(!out2.exists());
    let o = Command::new(exe).args(["fit", "kc_rig"]).output().unwrap();
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("--input"));
    let _ = std::fs::remove_dir_all(&d);
}
