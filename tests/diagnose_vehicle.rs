//! `diagnose` at vehicle level: an ISO 7401 step-steer record generated here (seeded) from a "truth" with the
//! yaw inertia 5 % higher and the steer gain 3 % lower than the baseline vehicle and one hidden effect (the
//! load-dependent relaxation length, or kingpin dry friction), white noise of 1 % of each channel's range,
//! compared on yaw rate, lateral acceleration, steering-wheel torque and front wheel loads; driven by the
//! recorded steering-wheel angle and drive/brake torques. The hidden effect must rank first and its refit
//! must end at the noise floor; with no hidden effect nothing is found.
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use wheelload::analysis::diagnose::{diagnose, report, Diagnosis};
use wheelload::analysis::experiment;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::record::Record;
use wheelload::sim::run::{run, RunOptions};

const COMPARED: [&str; 7] = ["body.yaw_rate", "body.ay", "steer.sw_torque", "wheel.FL.Fy", "wheel.FR.Fy", "wheel.FL.Fz", "wheel.FR.Fz"];
const NOISE: f64 = 0.01;
const DRIVE: [&str; 3] = ["driver.sw_angle", "driver.drive_torque", "driver.brake_torque"];

fn normal(rng: &mut impl Rng) -> f64 {
    let u1: f64 = rng.random::<f64>().max(1e-300);
    let u2: f64 = rng.random();
    (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
}

fn case(name: &str, hidden: &[&str], seed: u64) -> (Diagnosis, experiment::Experiment) {
    let d = std::env::temp_dir().join(format!("wheelload_diagnose_vehicle_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    let base = Vehicle::default_car();
    let mut truth = base.clone();
    truth.set(&format!("body.izz={:?}", base.params.body.izz * 1.05)).unwrap();
    truth.set(&format!("steering.steer_gain={:?}", base.params.steering.steer_gain * 0.97)).unwrap();
    for s in hidden {
        truth.set(s).unwrap();
    }
    let (m, dir) = maneuver::load("iso7401_step").unwrap();
    let rec = run(&truth, &m, &dir, &RunOptions { sample_rate: Some(200.0), progress: false }).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let names: Vec<&str> = DRIVE.iter().chain(COMPARED.iter()).copied().collect();
    let cols: Vec<Vec<f64>> = names
        .iter()
        .map(|n| {
            let mut c = rec.channel(n).unwrap();
            if COMPARED.contains(n) {
                let range = c.iter().cloned().fold(f64::MIN, f64::max) - c.iter().cloned().fold(f64::MAX, f64::min);
                c.iter_mut().for_each(|v| *v += NOISE * range * normal(&mut rng));
            }
            c
        })
        .collect();
    let mut meas = Record::new(&names, &vec![""; names.len()]);
    for (k, t) in rec.time.iter().enumerate() {
        meas.push(*t, &cols.iter().map(|c| c[k]).collect::<Vec<_>>());
    }
    meas.write_csv(&d.join("meas.csv")).unwrap();
    let list = |v: &[&str]| v.iter().map(|s| format!("{s:?}")).collect::<Vec<_>>().join(", ");
    let p = d.join("exp.toml");
    std::fs::write(&p, format!("rig = \"vehicle\"\nmaneuver = \"iso7401_step\"\nmeasurements = \"meas.csv\"\ndrive = [{}]\ncompare = [{}]\n", list(&DRIVE), list(&COMPARED))).unwrap();
    let e = experiment::load(&p).unwrap();
    let t0 = std::time::Instant::now();
    let dg = diagnose(&e).unwrap();
    println!("== {name} ({:.1} s)\n{}", t0.elapsed().as_secs_f64(), report(&dg));
    let _ = std::fs::remove_dir_all(&d);
    (dg, e)
}

/// Ranked first, confirmed (ΔBIC < −10), amplitude close to the truth (1), error at the noise floor; and the
/// model error proper — the RMS in excess of the 1 % noise, √(NRMSE² − 0.01²) — at least halved. (NRMSE itself
/// cannot halve when the effect moves the channels by less than the noise does, as the relaxation here.)
fn assert_found(dg: &Diagnosis, name: &str, amplitude_tol: f64) {
    assert_eq!(dg.candidates[0].name, name, "{}", report(dg));
    let w = dg.winner.as_ref().unwrap_or_else(|| panic!("no winner\n{}", report(dg)));
    assert!(w.delta_bic < -10.0 && w.holdout_ratio < 1.0, "{}", report(dg));
    assert!(dg.verdict.starts_with("missing effect"), "{}", report(dg));
    assert!((w.amplitude - 1.0).abs() < amplitude_tol, "{}", report(dg));
    assert!(w.nrmse_after <= 1.5 * NOISE, "{}", report(dg));
    let excess = |e: f64| (e * e - NOISE * NOISE).max(0.0).sqrt();
    assert!(excess(w.nrmse_after) <= 0.5 * excess(w.nrmse_before), "{}", report(dg));
    println!("model error in excess of the noise: {:.4} -> {:.4}", excess(w.nrmse_before), excess(w.nrmse_after));
}

#[test]
fn hidden_load_dependent_relaxation_is_found_on_a_step_steer() {
    assert_found(&case("relaxation", &["effects.tire_relaxation.enabled=true"], 41).0, "tire_relaxation", 0.25);
}

#[test]
fn hidden_kingpin_friction_is_found_on_a_step_steer() {
    let (dg, e) = case("kingpin", &["effects.kingpin_friction.enabled=true"], 42);
    assert_found(&dg, "kingpin_friction", 0.1);
    // `fit --add kingpin_friction` at vehicle level recovers the base mismatches too (izz +5 %, gain −3 %).
    let t0 = std::time::Instant::now();
    let a = wheelload::analysis::add_effect::fit_with_effect(&e, "kingpin_friction", &[]).unwrap();
    println!("{}fitted in {:.1} s", wheelload::analysis::add_effect::report(&a), t0.elapsed().as_secs_f64());
    let p = Vehicle::default_car().params;
    assert!((a.values[0] / p.body.izz - 1.05).abs() < 0.03, "izz {}", a.values[0] / p.body.izz);
    assert!((a.values[1] / p.steering.steer_gain - 0.97).abs() < 0.01, "gain {}", a.values[1] / p.steering.steer_gain);
    assert!((a.values[2] - 1.0).abs() < 0.1 && a.nrmse_after <= 1.5 * NOISE);
}

#[test]
fn control_step_steer_finds_nothing() {
    let (dg, _) = case("control", &[], 43);
    assert!(dg.winner.is_none(), "{}", report(&dg));
    assert_eq!(dg.verdict, "no missing effect found", "{}", report(&dg));
}

#[test]
fn hidden_steering_assist_is_found_on_a_step_steer() {
    assert_found(&case("assist", &["effects.steering_assist.enabled=true"], 44).0, "steering_assist", 0.1);
}

#[test]
fn report_tells_the_vehicle_story_channel_by_channel() {
    use wheelload::analysis::{add_effect, compare, report as page};
    let (dg, e) = case("report", &["effects.kingpin_friction.enabled=true"], 41);
    let a = add_effect::fit_with_effect(&e, "kingpin_friction", &[]).unwrap();
    let html = page::html(&e, &compare::simulate(&e).unwrap(), &dg, Some(&a)).unwrap();
    // Overlays of the compared channels (the first six), both metrics tables, the diagnosis and the refit.
    for ch in &COMPARED[..6] {
        assert!(html.contains(&format!("{ch}, whole record")), "no overlay of {ch}");
    }
    for part in ["Vehicle as given", "With the added effect (refitted)", "Which effect is missing", "kingpin_friction", "<svg"] {
        assert!(html.contains(part), "report lacks '{part}'");
    }
    assert!(!html.contains("src=\"http") && !html.contains("href=\"http"), "the page loads nothing from the network");
    // The channel the friction acts on most: the steering torque error falls with the fitted vehicle.
    let before = compare::compare_records(&e, &compare::simulate(&e).unwrap()).unwrap();
    let after = compare::compare_records(&e, &compare::simulate_vehicle(&e, &a.vehicle).unwrap()).unwrap();
    let nrmse = |c: &compare::Comparison, n: &str| c.channels.iter().find(|ch| ch.metrics.channel == n).unwrap().metrics.nrmse;
    println!("steer.sw_torque NRMSE {:.4} -> {:.4}", nrmse(&before, "steer.sw_torque"), nrmse(&after, "steer.sw_torque"));
    assert!(nrmse(&after, "steer.sw_torque") < 0.5 * nrmse(&before, "steer.sw_torque"));
}
