//! `diagnose` at vehicle level: an ISO 7401 step-steer record generated here (seeded) from a "truth" with the
//! yaw inertia 5 % higher and the steer gain 3 % lower than the baseline vehicle and one hidden effect (the
//! load-dependent relaxation length, rack or kingpin dry friction, the assist), white noise of 1 % of each channel's range and a slow
//! sensor drift of 0.5 % of it,
//! compared on yaw rate, lateral acceleration, steering-wheel torque and front wheel loads; driven by the
//! recorded steering-wheel angle and drive/brake torques. The hidden effect must rank first and its refit
//! must end at the noise floor; with no hidden effect nothing is found.
#[path = "common/diagnosis.rs"]
mod common_diagnosis;
use common_diagnosis::{floor, generated, NOISE};
use wheelload::analysis::diagnose::{diagnose, report, Diagnosis};
use wheelload::analysis::experiment;
use wheelload::analysis::synthetic::{VehicleData, DRIFT};
use wheelload::model::vehicle::Vehicle;

const COMPARED: [&str; 7] = VehicleData::COMPARED;

fn case(name: &str, hidden: &[&str], seed: u64) -> (Diagnosis, experiment::Experiment) {
    case_on(name, "iso7401_step", hidden, seed)
}

fn case_on(name: &str, maneuver: &str, hidden: &[&str], seed: u64) -> (Diagnosis, experiment::Experiment) {
    let e = generated(&format!("vehicle_{name}"), |v, d| VehicleData { maneuver, hidden, noise: NOISE, drift: DRIFT, seed }.write(v, d));
    let t0 = std::time::Instant::now();
    let dg = diagnose(&e).unwrap();
    println!("== {name} ({:.1} s)\n{}", t0.elapsed().as_secs_f64(), report(&dg));
    (dg, e)
}

/// Ranked first, confirmed (ΔBIC < −10), amplitude close to the truth (1), error at the noise floor; and the
/// model error proper — the RMS in excess of the noise and drift, √(NRMSE² − floor²) — at least halved. (NRMSE itself
/// cannot halve when the effect moves the channels by less than the noise does, as the relaxation here.)
fn assert_found(dg: &Diagnosis, name: &str, amplitude_tol: f64) {
    assert_eq!(dg.candidates[0].name, name, "{}", report(dg));
    let w = dg.winner.as_ref().unwrap_or_else(|| panic!("no winner\n{}", report(dg)));
    assert!(w.delta_bic < -10.0 && w.holdout_ratio < 1.0, "{}", report(dg));
    assert!(dg.verdict.starts_with("missing effect"), "{}", report(dg));
    assert!((w.amplitude - 1.0).abs() < amplitude_tol, "{}", report(dg));
    assert!(w.nrmse_after <= 1.5 * floor(), "{}", report(dg));
    let excess = |e: f64| (e * e - floor() * floor()).max(0.0).sqrt();
    assert!(excess(w.nrmse_after) <= 0.5 * excess(w.nrmse_before), "{}", report(dg));
    println!("model error in excess of the noise: {:.4} -> {:.4}", excess(w.nrmse_before), excess(w.nrmse_after));
}

#[test]
fn hidden_load_dependent_relaxation_is_found_on_a_step_steer() {
    assert_found(&case("relaxation", &["effects.tire_relaxation.enabled=true"], 41).0, "tire_relaxation", 0.25);
}

#[test]
fn hidden_load_dependent_relaxation_is_found_on_a_lane_change_within_three_percent() {
    // The lane change moves the wheel loads and slip far faster than the step: the load-dependent lengths
    // matter more there, and the amplitude comes back much closer than on the step.
    let (dg, _) = case_on("relaxation_lane_change", "iso3888_lane_change", &["effects.tire_relaxation.enabled=true"], 41);
    assert_found(&dg, "tire_relaxation", 0.03);
}

/// Per channel of `COMPARED`: the RMS of the range-scaled residual over the channel's segment (its NRMSE).
fn channel_nrmse(e: &experiment::Experiment, model: &[f64]) -> Vec<f64> {
    let p = wheelload::analysis::problem::problem(e, &[]).unwrap();
    let y = p.measured();
    let n = y.len() / COMPARED.len();
    (0..COMPARED.len()).map(|k| ((k * n..(k + 1) * n).map(|i| (y[i] - model[i]).powi(2)).sum::<f64>() / n as f64).sqrt()).collect()
}

#[test]
fn hidden_rack_friction_on_a_step_steer_is_found_and_its_fit_halves_the_error_on_every_channel() {
    // The rack's dry friction (150 N sliding, 200 N break-away) holds the rack while the driver ramps the wheel
    // in: the column twists more, the road wheels lag and stop short of where the baseline puts them, and yaw
    // rate, a_y and the wheel loads follow. The re-tuned steer gain takes the mean deficit, not the lag.
    let (dg, e) = case("rack", &["effects.rack_friction.enabled=true"], 42);
    assert_found(&dg, "rack_friction", 0.1);
    // At vehicle level the kingpins' friction acts on the same rack travel: the refits end at the same error,
    // and the diagnosis says so and names the rig measurement that separates them.
    let w = dg.winner.as_ref().unwrap();
    assert_eq!(w.look_alikes, ["kingpin_friction"], "{}", report(&dg));
    assert!(dg.verdict.contains("kingpin_friction") && dg.candidates[0].flags.iter().any(|f| f.contains("tie-rod force")), "{}", report(&dg));
    // `fit --add rack_friction`: the pooled NRMSE at least halves (from the re-tuned baseline) and every channel
    // ends at the floor with its model error (in excess of the noise) at least halved.
    let a = wheelload::analysis::add_effect::fit_with_effect(&e, "rack_friction", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    assert!(a.nrmse_after <= 0.5 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{}", wheelload::analysis::add_effect::report(&a));
    assert!((a.values[2] - 1.0).abs() < 0.1, "friction amplitude {}", a.values[2]);
    let excess = |e: f64| (e * e - floor() * floor()).max(0.0).sqrt();
    let (before, after) = (channel_nrmse(&e, &a.model_before), channel_nrmse(&e, &a.model_after));
    for (k, c) in COMPARED.iter().enumerate() {
        println!("{c:<16} NRMSE {:.4} -> {:.4}", before[k], after[k]);
        assert!(after[k] <= 1.5 * floor() && excess(after[k]) <= 0.5 * excess(before[k]), "{c}: NRMSE {:.4} -> {:.4}", before[k], after[k]);
    }
}

#[test]
fn hidden_kingpin_friction_on_a_step_steer_is_named_with_its_look_alike_the_rack_friction() {
    // Driven by the steering-wheel angle, the vehicle feels a steering friction only through the rack's travel:
    // kingpin and rack friction are told apart on the steering rig (tie-rod force), not here. Both rank on top,
    // the verdict names both, and `fit --add kingpin_friction` then recovers the truth.
    let (dg, e) = case("kingpin", &["effects.kingpin_friction.enabled=true"], 42);
    let top: Vec<&str> = dg.candidates[..2].iter().map(|c| c.name.as_str()).collect();
    assert!(top.contains(&"kingpin_friction") && top.contains(&"rack_friction"), "{}", report(&dg));
    let w = dg.winner.as_ref().unwrap_or_else(|| panic!("no winner\n{}", report(&dg)));
    let other = if w.name == "kingpin_friction" { "rack_friction" } else { "kingpin_friction" };
    assert!(w.look_alikes.iter().any(|l| l == other) && dg.verdict.contains(other), "{}", report(&dg));
    // `fit --add kingpin_friction` at vehicle level recovers the base mismatches too (izz +5 %, gain −3 %).
    let t0 = std::time::Instant::now();
    let a = wheelload::analysis::add_effect::fit_with_effect(&e, "kingpin_friction", &[]).unwrap();
    println!("{}fitted in {:.1} s", wheelload::analysis::add_effect::report(&a), t0.elapsed().as_secs_f64());
    let p = Vehicle::default_car().params;
    assert!((a.values[0] / p.body.izz - 1.05).abs() < 0.03, "izz {}", a.values[0] / p.body.izz);
    assert!((a.values[1] / p.steering.steer_gain - 0.97).abs() < 0.01, "gain {}", a.values[1] / p.steering.steer_gain);
    assert!((a.values[2] - 1.0).abs() < 0.1 && a.nrmse_after <= 1.5 * floor());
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
    // The verdict names the rack friction as the kingpin friction's look-alike on this record.
    for part in [
        "Vehicle as given",
        "With the added effect (refitted)",
        "Which effect is missing",
        "kingpin_friction",
        "look-alike rack_friction",
        "cross-correlation with the input",
        "<svg",
    ] {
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

#[test]
fn hidden_kingpin_friction_on_an_on_centre_weave_halves_the_steering_torque_error() {
    // The weave reverses the steering every second: the friction's share of the steering torque is far above
    // the noise there, while the pooled error stays near it (yaw rate, a_y and wheel loads hardly feel it).
    let (dg, e) = case_on("kingpin_weave", "study_weave", &["effects.kingpin_friction.enabled=true"], 42);
    assert_found(&dg, "kingpin_friction", 0.05);
    let a = wheelload::analysis::add_effect::fit_with_effect(&e, "kingpin_friction", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    let (before, after) = (channel_nrmse(&e, &a.model_before), channel_nrmse(&e, &a.model_after));
    for (k, c) in COMPARED.iter().enumerate() {
        println!("{c:<16} NRMSE {:.4} -> {:.4}", before[k], after[k]);
    }
    let k = COMPARED.iter().position(|c| *c == "steer.sw_torque").unwrap();
    let (before, after) = (before[k], after[k]);
    assert!(after <= 0.5 * before && after <= 1.5 * floor(), "steering torque NRMSE {before:.4} -> {after:.4}");
    assert!((a.values[2] - 1.0).abs() < 0.05, "friction amplitude {}", a.values[2]);
}

#[test]
fn missing_force_transfer_is_found_on_a_step_steer() {
    // The truth's links carry the tyre forces into the travel (jacking, anti-dive); the experiment's vehicle
    // file has them off (roll and pitch centres at the ground).
    let d = std::env::temp_dir().join(format!("wheelload_diagnose_vehicle_force_transfer_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let file = VehicleData { maneuver: "iso7401_step", hidden: &[], noise: NOISE, drift: DRIFT, seed: 45 }.write(&Vehicle::default_car(), &d).unwrap();
    let mut text = std::fs::read_to_string(&file).unwrap();
    text.push_str("set = [\"effects.force_transfer.enabled=false\"]\n");
    std::fs::write(&file, text).unwrap();
    let dg = diagnose(&experiment::load(&file).unwrap()).unwrap();
    println!("{}", report(&dg));
    let _ = std::fs::remove_dir_all(&d);
    assert_found(&dg, "force_transfer", 0.06);
    let w = dg.winner.as_ref().unwrap();
    assert!(w.nrmse_after <= 0.5 * w.nrmse_before, "{}", report(&dg));
}
