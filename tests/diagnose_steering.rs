//! `diagnose` and `fit --add` on steering-rig experiments generated here (seeded, `synthetic::SteeringData`):
//! the truth is the default steering with its torsion bar 5 % stiffer, its rack damping 10 % higher and, hidden,
//! rack friction, the assist or 1 deg of freeplay (or nothing); a slow ±0.5 rad sweep and a ±0.15 rad 0.2–2 Hz
//! weave against the rig's rack spring; white noise of 1 % and a slow drift of 0.5 % of the range on
//! steering-wheel torque and rack travel. The hidden effect must be named and confirmed and its refit must at
//! least halve the error and end within 1.5x the floor of noise and drift; the control finds nothing.
#[path = "common/diagnosis.rs"]
mod common_diagnosis;
use common_diagnosis::*;
use wheelload::analysis::add_effect::fit_with_effect;
use wheelload::analysis::diagnose::report;
use wheelload::analysis::synthetic::SteeringData;
use wheelload::model::vehicle::Vehicle;

fn load(name: &str, data: SteeringData) -> wheelload::analysis::experiment::Experiment {
    generated(&format!("steering_{name}"), |v, d| data.write(v, d))
}

fn found(name: &str, effect: &str, amplitude: f64, seed: u64) {
    let hidden = [format!("effects.{effect}.enabled=true")];
    let refs: Vec<&str> = hidden.iter().map(|s| s.as_str()).collect();
    let e = load(name, SteeringData { hidden: &refs, noise: NOISE, seed, ..SteeringData::default() });
    assert_named(&e, effect);
    let a = fit_with_effect(&e, effect, &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    assert!((a.values[2] / amplitude - 1.0).abs() < 0.05, "{effect} amplitude {} (truth {amplitude})", a.values[2]);
    assert!(a.nrmse_after <= 0.5 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
    let k0 = Vehicle::default_car().params.steering.torsion_bar_rate;
    assert!((a.values[0] / k0 - 1.05).abs() < 0.01, "torsion bar {}", a.values[0] / k0);
}

#[test]
fn hidden_rack_friction_is_told_from_kingpin_friction_by_the_tie_rod_force() {
    // At the rack the two frictions are the same force (the steer curve's Ackermann terms cancel over the two
    // kingpins); the tie rods carry the kingpins' friction, not the rack's, so with the tie-rod force measured
    // the diagnosis names the right one.
    let e = load("rack", SteeringData { hidden: &["effects.rack_friction.enabled=true"], noise: NOISE, seed: 7, ..SteeringData::default() });
    let dg = assert_named(&e, "rack_friction");
    assert!(!dg.candidates[0].flags.iter().any(|f| f.starts_with("ambiguous")), "{}", report(&dg));
    let a = fit_with_effect(&e, "rack_friction", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    let amplitude = fitted(&a, "effects.rack_friction.amplitude");
    assert!((amplitude - 1.0).abs() < 0.05, "amplitude {amplitude}");
    assert!(a.nrmse_after <= 0.5 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
    // The slow sweep's stick-slip makes the error a plateau a few per cent off the torsion-bar rate (from the
    // vehicle file's values alone the LM stopped with the rack damping at 3x its truth); from the start scan's
    // best point both mismatches come back: torsion bar +5 %, rack damping +10 %.
    let s = Vehicle::default_car().params.steering;
    let (k, c) = (fitted(&a, "steering.torsion_bar_rate") / s.torsion_bar_rate, fitted(&a, "steering.rack_damping") / s.rack_damping);
    assert!((k - 1.05).abs() < 0.01 && (c - 1.10).abs() < 0.03, "torsion bar {k}, rack damping {c}");
}

#[test]
fn hidden_kingpin_friction_is_found_on_the_rig() {
    found("kingpin", "kingpin_friction", 1.0, 17);
}

#[test]
fn hidden_assist_is_found_on_the_rig() {
    found("assist", "steering_assist", 1.0, 8);
}

#[test]
fn control_steering_record_finds_no_missing_effect() {
    assert_nothing_found(&load("control", SteeringData { noise: NOISE, seed: 9, ..SteeringData::default() }));
}

#[test]
fn hidden_freeplay_is_found_on_the_rig() {
    // 1 deg of lash at the steering wheel (amplitude = the lash in rad).
    found("freeplay", "steering_freeplay", 0.017, 10);
}
