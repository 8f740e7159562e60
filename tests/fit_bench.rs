//! Bench identification (`analysis::bench_fit`) on synthetic records from the bench itself: a "true" vehicle
//! with known spring rate, strut Coulomb friction, damper table scale and damper asymmetry generates a
//! quasi-static triangle and sine sweeps (1 kHz), plus white force noise of 1 % of the record's RMS force
//! (seeded). The fit starts from the default vehicle, 13–20 % off every parameter, and must recover
//! rate within 2 %, Fc within 10 %, Δc within 10 % and the damper scale within 5 % with one static and one
//! dynamic stage; a second pass removes the damper's bias on Fc (within 2 % then).
//! Also: CSV round trip and the errors for bad records and bad stages.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use wheelload::analysis::bench_fit::{fit_bench, BenchParam, BenchRecord, BenchRecords, Stage, StageParam};
use wheelload::model::corner::Corner;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::record::Record;
use wheelload::sim::rigs::suspension_bench::{sweeps, triangle};

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

struct Truth {
    rate: f64,
    coulomb: f64,
    scale: f64,
    asym: f64,
}

fn base() -> Vehicle {
    let mut v = Vehicle::default_car();
    v.set("effects.strut_friction.enabled=true").unwrap();
    v.set("effects.damper_asymmetry.enabled=true").unwrap();
    v
}

/// Records of the true rear or front vehicle with seeded noise.
fn records(corner: Corner, t: &Truth, seed: u64) -> BenchRecords {
    let axle = if corner.is_front() { "front" } else { "rear" };
    let mut truth = base();
    truth.set(&format!("axle.{axle}.spring.rate={}", t.rate)).unwrap();
    truth.set(&format!("effects.strut_friction.lugre.stiction={}", 1.25 * t.coulomb)).unwrap();
    truth.set(&format!("effects.strut_friction.lugre.coulomb={}", t.coulomb)).unwrap();
    truth.set(&format!("effects.damper_asymmetry.amplitude={}", t.asym)).unwrap();
    let table = if corner.is_front() { truth.params.axle.front.damper.force.clone() } else { truth.params.axle.rear.damper.force.clone() };
    for (i, f) in table.iter().enumerate() {
        truth.set(&format!("axle.{axle}.damper.force[{}]={}", i + 1, f * t.scale)).unwrap();
    }
    let dt = 1e-3;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut make = |z: Vec<f64>, name: &str| {
        let mut r = BenchRecord::simulate(&truth, corner, z, dt, name).unwrap();
        let rms = (r.force.iter().map(|f| f * f).sum::<f64>() / r.force.len() as f64).sqrt();
        r.force.iter_mut().for_each(|f| *f += 0.01 * rms * normal(&mut rng));
        r
    };
    BenchRecords {
        quasi_static: vec![make(triangle(0.02, 0.004, 1.0, dt), "triangle")],
        dynamic: vec![make(sweeps(&[0.010, 0.015], 0.5, 8.0, 12.0, dt), "sweeps")],
    }
}

fn errors(fit: &wheelload::analysis::bench_fit::BenchFit, corner: Corner, t: &Truth) -> [f64; 4] {
    let b = base();
    let (a, a0) = if corner.is_front() { (&fit.vehicle.params.axle.front, &b.params.axle.front) } else { (&fit.vehicle.params.axle.rear, &b.params.axle.rear) };
    let e = &fit.vehicle.params.effects;
    [
        a.spring.rate / t.rate - 1.0,
        e.strut_friction.lugre.coulomb / t.coulomb - 1.0,
        a.damper.force[0] / a0.damper.force[0] / t.scale - 1.0,
        e.damper_asymmetry.amplitude / t.asym - 1.0,
    ]
}

#[test]
fn static_then_dynamic_stages_recover_the_bearing_characteristic() {
    for (corner, seed) in [(Corner::FL, 11), (Corner::RR, 12)] {
        let b = base();
        let rate0 = if corner.is_front() { b.params.axle.front.spring.rate } else { b.params.axle.rear.spring.rate };
        // Starts from the default vehicle: rate −17 %, Fc +20 %, damper scale −13 %, Δc +20 %.
        let t = Truth { rate: 1.2 * rate0, coulomb: 100.0, scale: 1.15, asym: 500.0 };
        let recs = records(corner, &t, seed);
        let one = fit_bench(&b, corner, &recs, &[Stage::static_default(corner), Stage::dynamic_default()]).unwrap();
        for r in &one.stages {
            println!("{} {}\n{r}", corner.name(), r.names[0]);
            assert!(r.converged, "{}", r.termination);
            assert!(r.rms_after < r.rms_before);
        }
        let e = errors(&one, corner, &t);
        println!("{} one pass, relative errors: rate {:+.3e}, Fc {:+.3e}, scale {:+.3e}, Δc {:+.3e}", corner.name(), e[0], e[1], e[2], e[3]);
        for (err, tol, n) in [(e[0], 0.02, "rate"), (e[1], 0.10, "Fc"), (e[2], 0.05, "damper scale"), (e[3], 0.10, "Δc")] {
            assert!(err.abs() < tol, "{}: {n} error {err}", corner.name());
        }
        // Two passes: the static stage now sees the fitted damper, the bias on Fc goes.
        let stages = [Stage::static_default(corner), Stage::dynamic_default(), Stage::static_default(corner), Stage::dynamic_default()];
        let two = fit_bench(&b, corner, &recs, &stages).unwrap();
        let e2 = errors(&two, corner, &t);
        println!("{} two passes, relative errors: rate {:+.3e}, Fc {:+.3e}, scale {:+.3e}, Δc {:+.3e}", corner.name(), e2[0], e2[1], e2[2], e2[3]);
        assert!(e2[1].abs() < 0.02 && e2[1].abs() <= e[1].abs(), "Fc after two passes {}", e2[1]);
        for (k, err) in e2.iter().enumerate() {
            assert!(err.abs() < 0.02, "{k}: {err}");
        }
        // The stiction followed the Coulomb force at the base ratio.
        let l = &two.vehicle.params.effects.strut_friction.lugre;
        assert!((l.stiction / l.coulomb - 1.25).abs() < 1e-9);
        assert!(two.force_offset.abs() < 5.0, "offset {}", two.force_offset);
    }
}

#[test]
fn bench_csv_round_trip_and_errors() {
    let dir = std::env::temp_dir().join(format!("wheelload_fit_bench_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rec = BenchRecord::simulate(&base(), Corner::FR, triangle(0.01, 0.01, 1.0, 1e-3), 1e-3, "tri").unwrap();
    let path = dir.join("bench.csv");
    rec.to_record(Corner::FR).write_csv(&path).unwrap();
    let back = BenchRecord::from_csv(&path, Corner::FR).unwrap();
    assert_eq!(back.travel, rec.travel);
    assert_eq!(back.force, rec.force);
    assert!((back.dt - 1e-3).abs() < 1e-12);
    // Wrong corner: the error names the file and the missing column.
    let e = wheelload::error::chain(&BenchRecord::from_csv(&path, Corner::RL).unwrap_err());
    assert!(e.contains("bench.csv") && e.contains("susp.RL.travel"), "{e}");
    // Non-uniform time.
    let mut r = Record::new(&["susp.FR.travel", "bench.force"], &[]);
    for (k, t) in [0.0, 0.001, 0.002, 0.0035, 0.0045].iter().enumerate() {
        r.push(*t, &[k as f64 * 1e-3, 0.0]);
    }
    let e = wheelload::error::chain(&BenchRecord::from_record(&r, Corner::FR, "x.csv").unwrap_err());
    assert!(e.contains("x.csv") && e.contains("non-uniform"), "{e}");
    std::fs::remove_dir_all(&dir).ok();

    // A stage without records, an unknown key and a start on its bound are errors naming stage and key.
    let recs = BenchRecords { quasi_static: vec![rec], dynamic: vec![] };
    let e = wheelload::error::chain(&fit_bench(&base(), Corner::FR, &recs, &[Stage::dynamic_default()]).unwrap_err());
    assert!(e.contains("'dynamic'") && e.contains("no Dynamic records"), "{e}");
    let bad = Stage { free: vec![StageParam::key("axle.front.spring.rat")], ..Stage::static_default(Corner::FR) };
    let e = wheelload::error::chain(&fit_bench(&base(), Corner::FR, &recs, &[bad]).unwrap_err());
    assert!(e.contains("axle.front.spring.rat"), "{e}");
    let zero = Stage {
        free: vec![StageParam { param: BenchParam::Key("effects.strut_friction.lugre.coulomb".into()), start: Some(0.0), bounds: None }],
        ..Stage::static_default(Corner::FR)
    };
    let e = wheelload::error::chain(&fit_bench(&base(), Corner::FR, &recs, &[zero]).unwrap_err());
    assert!(e.contains("coulomb") && e.contains("bound"), "{e}");
}
