//! `analysis::compare` on a suspension-bench experiment generated here (seeded, not copied output): the
//! "measurement" is the bench of the default car with strut friction switched on, driven by a 0.5 Hz travel
//! sine at 10 and 25 mm (dt = 1 ms, 12 s), plus white force noise of σ = 1 % of the force range (NRMSE noise
//! floor 0.01). Against the frictionless baseline, NRMSE must exceed the noise and the worst windows must hold
//! velocity reversals; against the model with friction, NRMSE within 1.5× the floor and ISO/TS 18571 R > 0.9.
//! Also: units mapping (mm, kN) gives the SI metrics; bad data errors name what is wrong; non-uniform time is
//! resampled with a note; a short NaN gap is interpolated with a note; the JSON is written.
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::path::{Path, PathBuf};
use wheelload::analysis::compare::{compare_command, compare_experiment, Comparison};
use wheelload::model::corner::Corner;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::{SteeringInput, VehicleModel};
use wheelload::sim::rigs::suspension_bench;

const DT: f64 = 1e-3;
const NOISE: f64 = 0.01;

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

#[path = "common/scratch.rs"]
mod scratch;
use scratch::Scratch;

fn dir(name: &str) -> Scratch {
    Scratch::new(&format!("compare-{name}"))
}

/// (time, travel, measured force) of the true bench with friction and noise.
fn measurement(seed: u64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = (12.0 / DT) as usize;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * DT).collect();
    let z: Vec<f64> = t
        .iter()
        .map(|&t| {
            let a = if t < 6.0 { 0.010 } else { 0.025 };
            a * (2.0 * std::f64::consts::PI * 0.5 * t).sin()
        })
        .collect();
    let mut truth = Vehicle::default_car();
    truth.set("effects.strut_friction.enabled=true").unwrap();
    let model = VehicleModel::new(&truth, SteeringInput::Angle).unwrap();
    let mut f = suspension_bench::run(&model, Corner::FL, &z, DT);
    let lo = f.iter().cloned().fold(f64::INFINITY, f64::min);
    let hi = f.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    f.iter_mut().for_each(|v| *v += NOISE * (hi - lo) * normal(&mut rng));
    (t, z, f)
}

fn write_csv(path: &Path, header: &str, rows: impl Iterator<Item = String>) {
    let mut s = format!("{header}\n");
    for r in rows {
        s.push_str(&r);
        s.push('\n');
    }
    std::fs::write(path, s).unwrap();
}

fn si_csv(d: &Path, t: &[f64], z: &[f64], f: &[f64]) {
    write_csv(&d.join("meas.csv"), "time,susp.FL.travel,bench.force", (0..t.len()).map(|k| format!("{:?},{:?},{:?}", t[k], z[k], f[k])));
}

fn experiment(d: &Path, extra: &str) -> PathBuf {
    let p = d.join("exp.toml");
    std::fs::write(
        &p,
        format!("rig = \"suspension_bench\"\nmeasurements = \"meas.csv\"\ncorner = \"FL\"\ndrive = [\"susp.FL.travel\"]\ncompare = [\"bench.force\"]\n{extra}"),
    )
    .unwrap();
    p
}

fn run(d: &Path, extra: &str) -> Comparison {
    compare_experiment(&experiment(d, extra)).unwrap()
}

#[test]
fn baseline_without_friction_fails_at_reversals_and_friction_model_reaches_the_noise_floor() {
    let d = dir("bench");
    let (t, z, f) = measurement(7);
    si_csv(&d, &t, &z, &f);
    let base = run(&d, "");
    let m = &base.channels[0].metrics;
    println!(
        "baseline: NRMSE {:.4}, R {:.4} ({}), corr {:.4}, D ratio {:.4}, verdict {}",
        m.nrmse, m.iso18571.rating, m.iso18571.grade, m.correlation, m.damage_ratio, m.verdict
    );
    assert!(m.nrmse > 2.0 * NOISE, "baseline NRMSE {} should exceed the noise {NOISE}", m.nrmse);
    for w in &base.channels[0].worst_windows {
        println!("  window {:.2}-{:.2} s NRMSE {:.4}: {:?}", w.t_start, w.t_end, w.nrmse, w.events.iter().map(|e| e.kind.as_str()).collect::<Vec<_>>());
        assert!(w.events.iter().any(|e| e.kind == "velocity reversal"), "window {w:?} has no reversal");
    }
    assert_eq!(base.channels[0].worst_windows.len(), 3);
    let map = &base.channels[0].map;
    assert_eq!(map.count.iter().flatten().sum::<usize>(), t.len());
    assert!(map.mean.iter().flatten().any(|v| v.is_none()), "sparse bins are masked");
    // Coulomb signature (docs/diagnosis.md §2): the mean residual flips sign across zero rate; away from the reversal
    // bins (|rate| > 0.15 max) model − meas is +F_c for falling and −F_c for rising travel.
    let ymax = map.y_edges[10].max(-map.y_edges[0]);
    let (mut pos, mut neg) = (0, 0);
    for row in &map.mean {
        for (j, v) in row.iter().enumerate() {
            let (Some(v), centre) = (v, 0.5 * (map.y_edges[j] + map.y_edges[j + 1])) else { continue };
            if centre < -0.15 * ymax {
                assert!(*v > 50.0, "falling travel: mean residual {v}");
                pos += 1;
            } else if centre > 0.15 * ymax {
                assert!(*v < -50.0, "rising travel: mean residual {v}");
                neg += 1;
            }
        }
    }
    assert!(pos > 5 && neg > 5);
    // In frequency: the missing friction's square wave is locked to the travel, most of the residual power is
    // coherent with it.
    let sp = base.channels[0].spectrum.as_ref().unwrap();
    println!("baseline residual: peak {:.2} Hz, coherence with travel {:?}", sp.peak_hz, sp.coherence[0]);
    assert!(sp.coherence[0].coherent_share > sp.coherence[0].threshold, "{sp:?}");

    let fric = run(&d, "set = [\"effects.strut_friction.enabled=true\"]\n");
    // With the friction the residual is the sensor noise: incoherent with the travel.
    let sp = fric.channels[0].spectrum.as_ref().unwrap();
    println!("with friction: coherence with travel {:?}", sp.coherence[0]);
    assert!(sp.coherence[0].coherent_share < sp.coherence[0].threshold, "{sp:?}");
    let m = &fric.channels[0].metrics;
    let i = &m.iso18571;
    println!(
        "with friction: NRMSE {:.4}, R {:.4} (Z {:.4} EP {:.4} EM {:.4} ES {:.4}), D ratio {:.4}, verdict {}",
        m.nrmse, i.rating, i.corridor, i.phase, i.magnitude, i.slope, m.damage_ratio, m.verdict
    );
    assert!(m.nrmse < 1.5 * NOISE && m.nrmse > 0.8 * NOISE, "NRMSE {} vs noise floor {NOISE}", m.nrmse);
    assert!(i.rating > 0.9, "ISO rating {}", i.rating);
    assert!(fric.notes.iter().any(|n| n.contains("ISO/TS 18571 rated on block means")), "{:?}", fric.notes);

    // JSON and report through the command.
    let json = d.join("out.json");
    let text = compare_command(&experiment(&d, ""), Some(&json)).unwrap();
    assert!(text.contains("bench.force") && text.contains("worst"), "{text}");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert!(v["channels"][0]["metrics"]["nrmse"].as_f64().unwrap() > 0.02);
    println!("{text}");
}

#[test]
fn mapped_units_give_the_si_metrics() {
    let (t, z, f) = measurement(8);
    let d = dir("units_si");
    si_csv(&d, &t, &z, &f);
    let si = run(&d, "");
    let d2 = dir("units_mm");
    write_csv(&d2.join("meas.csv"), "z_mm,time,F_kN", (0..t.len()).map(|k| format!("{:?},{:?},{:?}", z[k] * 1e3, t[k], f[k] * 1e-3)));
    let mapped = run(&d2, "[channels.\"susp.FL.travel\"]\ncolumn = \"z_mm\"\nunit = \"mm\"\n[channels.\"bench.force\"]\ncolumn = \"F_kN\"\nunit = \"kN\"\n");
    let (a, b) = (&si.channels[0].metrics, &mapped.channels[0].metrics);
    for (x, y, what) in [
        (a.nrmse, b.nrmse, "nrmse"),
        (a.iso18571.rating, b.iso18571.rating, "iso"),
        (a.damage_ratio, b.damage_ratio, "damage"),
        (a.correlation, b.correlation, "corr"),
    ] {
        assert!((x - y).abs() <= 1e-6 * x.abs().max(1e-12), "{what}: {x} vs {y}");
    }
}

fn err(d: &Path, csv: &str, extra: &str) -> String {
    std::fs::write(d.join("meas.csv"), csv).unwrap();
    wheelload::error::chain(&compare_experiment(&experiment(d, extra)).unwrap_err())
}

fn csv_rows(n: usize, time: impl Fn(usize) -> f64, header: &str) -> String {
    let mut s = format!("{header}\n");
    for k in 0..n {
        let t = time(k);
        s.push_str(&format!("{t:?},{:?},{:?}\n", 0.01 * (3.0 * t).sin(), 3000.0 + 100.0 * (3.0 * t).sin()));
    }
    s
}

#[test]
fn bad_data_errors_name_what_is_wrong() {
    let d = dir("bad");
    let e = err(&d, &csv_rows(2000, |k| k as f64 * DT, "time,susp.FL.travel,force"), "");
    assert!(e.contains("bench.force") && e.contains("meas.csv"), "{e}");
    let e = err(&d, &csv_rows(2000, |k| if k == 700 { 0.5 } else { k as f64 * DT }, "time,susp.FL.travel,bench.force"), "");
    assert!(e.contains("not strictly increasing") && e.contains("701"), "{e}");
    let good = csv_rows(2000, |k| k as f64 * DT, "time,susp.FL.travel,bench.force");
    let e = err(&d, &good, "[channels.\"bench.force\"]\nunit = \"furlong\"\n");
    assert!(e.contains("furlong") && e.contains("channels.bench.force.unit") && e.contains("exp.toml"), "{e}");
    let e = err(&d, &good, "colour = \"red\"\n");
    assert!(e.contains("colour") && e.contains("exp.toml"), "{e}");
    let e = err(&d, &csv_rows(100, |k| k as f64 * DT, "time,susp.FL.travel,bench.force"), "");
    assert!(e.contains("at least 1 s"), "{e}");
    let mut gap = good.lines().map(String::from).collect::<Vec<_>>();
    for l in gap.iter_mut().skip(500).take(30) {
        *l = format!("{},NaN,NaN", l.split(',').next().unwrap());
    }
    let e = err(&d, &(gap.join("\n") + "\n"), "");
    assert!(e.contains("gap of 30") && e.contains("susp.FL.travel"), "{e}");
}

#[test]
fn non_uniform_time_is_resampled_and_short_gaps_filled_with_notes() {
    let d = dir("resample");
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut t = 0.0;
    let times: Vec<f64> = (0..3000)
        .map(|_| {
            let v = t;
            t += DT * (1.0 + 0.2 * (rng.random::<f64>() - 0.5));
            v
        })
        .collect();
    let mut lines: Vec<String> = csv_rows(3000, |k| times[k], "time,susp.FL.travel,bench.force").lines().map(String::from).collect();
    for l in lines.iter_mut().skip(1000).take(3) {
        let tcell = l.split(',').next().unwrap().to_string();
        let fcell = l.split(',').nth(2).unwrap().to_string();
        *l = format!("{tcell},NaN,{fcell}");
    }
    std::fs::write(d.join("meas.csv"), lines.join("\n") + "\n").unwrap();
    let c = compare_experiment(&experiment(&d, "")).unwrap();
    println!("{:?}", c.notes);
    assert!(c.notes.iter().any(|n| n.contains("resampled linearly")), "{:?}", c.notes);
    assert!(c.notes.iter().any(|n| n.contains("susp.FL.travel") && n.contains("filled")), "{:?}", c.notes);
    let steps: Vec<f64> = (1..c.samples).map(|_| c.dt).collect();
    assert!(!steps.is_empty() && (c.dt - DT).abs() < 0.05 * DT);
}

#[test]
fn bump_stop_contact_is_where_the_frictionless_baseline_fails() {
    // Truth: bump stop on; travel 0.5 Hz at 30 mm for 6 s, then 75 mm (beyond the 60 mm jounce clearance).
    let d = dir("bump");
    let n = (12.0 / DT) as usize;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * DT).collect();
    let z: Vec<f64> = t.iter().map(|&t| if t < 6.0 { 0.030 } else { 0.075 } * (std::f64::consts::PI * t).sin()).collect();
    let mut truth = Vehicle::default_car();
    truth.set("effects.bump_stop.enabled=true").unwrap();
    let f = suspension_bench::run(&VehicleModel::new(&truth, SteeringInput::Angle).unwrap(), Corner::FL, &z, DT);
    si_csv(&d, &t, &z, &f);
    let c = run(&d, "");
    for w in &c.channels[0].worst_windows {
        println!("  window {:.2}-{:.2} s NRMSE {:.4}: {:?}", w.t_start, w.t_end, w.nrmse, w.events.iter().map(|e| e.kind.as_str()).collect::<Vec<_>>());
        assert!(w.t_start >= 6.0 && w.events.iter().any(|e| e.kind.starts_with("bump-stop contact")), "{w:?}");
    }
    let m = &c.channels[0].metrics;
    println!("bump baseline: NRMSE {:.4}, R {:.4}, D ratio {:.4}, verdict {}", m.nrmse, m.iso18571.rating, m.damage_ratio, m.verdict);
    assert!(m.damage_ratio < 0.5, "the missing bump stop under-predicts damage: {}", m.damage_ratio);
}
