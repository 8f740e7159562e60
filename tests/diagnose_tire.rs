//! `diagnose` and `fit --add` on tyre-rig experiments generated here (seeded, `synthetic::TireData`): the
//! truth is the default tyre with its vertical stiffness 4 % and damping 20 % higher and, hidden, the rigid-ring
//! carcass, its hysteresis (on a vehicle whose ring lacks it) or nothing; the pad is pressed to the nominal load
//! and swept ±1 mm from 2 to 80 Hz through the ring's vertical mode; white noise of 1 % and a slow drift of 0.5 %
//! of the range on the wheel-centre Fz. On the flat-track, the load-dependent relaxation. The carcass must be named and confirmed, its
//! refit must halve the error to the noise floor with the ring fraction near the truth (1); the control finds
//! nothing.
#[path = "common/diagnosis.rs"]
mod common_diagnosis;
use common_diagnosis::*;
use wheelload::analysis::add_effect::fit_with_effect;
use wheelload::analysis::experiment::{self, Experiment};
use wheelload::analysis::synthetic::{FlatTrackData, TireData};
use wheelload::model::vehicle::Vehicle;

fn load(name: &str, data: TireData) -> Experiment {
    generated(&format!("tire_{name}"), |v, d| data.write(v, d))
}

fn load_flat_track(name: &str, data: FlatTrackData) -> Experiment {
    generated(&format!("flat_track_{name}"), |v, d| data.write(v, d))
}

#[test]
fn hidden_carcass_is_found_on_a_vertical_sweep_and_its_refit_reaches_the_noise_floor() {
    let e = load("carcass", TireData { hidden: &["effects.carcass.enabled=true"], noise: NOISE, seed: 5, ..TireData::default() });
    assert_named(&e, "carcass");
    let a = fit_with_effect(&e, "carcass", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    let ring = fitted(&a, "effects.carcass.amplitude");
    assert!((ring - 1.0).abs() < 0.05, "ring fraction {ring}");
    // Both base mismatches come back (stiffness +4 %, damping +20 %).
    assert!((fitted(&a, "tire.vertical_stiffness_scale") - 1.04).abs() < 0.005, "stiffness scale {}", fitted(&a, "tire.vertical_stiffness_scale"));
    assert!(a.nrmse_after <= 0.5 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
}

#[test]
fn a_hidden_carcass_on_a_slow_load_unload_is_not_identifiable_with_this_data() {
    // 0.3–1.5 Hz: far below the ring's 82 Hz vertical mode the ring moves with the rim, and what is left of it
    // after the stiffness re-tunes is below the noise, at the truth's amplitude as at any typical one. The
    // diagnosis must say that, not claim the effect absent on the strength of its low score.
    let e = load(
        "carcass_slow",
        TireData { hidden: &["effects.carcass.enabled=true"], noise: NOISE, seed: 3, sweep_from: 0.3, sweep_to: 1.5, ..TireData::default() },
    );
    let dg = wheelload::analysis::diagnose::diagnose(&e).unwrap();
    println!("{}", wheelload::analysis::diagnose::report(&dg));
    assert!(dg.winner.is_none(), "{}", wheelload::analysis::diagnose::report(&dg));
    assert!(dg.not_identifiable.iter().any(|n| n == "carcass"), "{:?}", dg.not_identifiable);
    let carcass = dg.candidates.iter().find(|c| c.name == "carcass").unwrap();
    assert!(carcass.flags.iter().any(|f| f.contains("not identifiable with this data")), "{:?}", carcass.flags);
    // The 2–80 Hz sweep of the test above excites it: there the check passes.
    let swept = wheelload::analysis::diagnose::diagnose(&load(
        "carcass_swept",
        TireData { hidden: &["effects.carcass.enabled=true"], noise: NOISE, seed: 3, ..TireData::default() },
    ))
    .unwrap();
    assert!(!swept.not_identifiable.iter().any(|n| n == "carcass"), "{}", wheelload::analysis::diagnose::report(&swept));
}

#[test]
fn control_tire_record_finds_no_missing_effect() {
    assert_nothing_found(&load("control", TireData { noise: NOISE, seed: 6, ..TireData::default() }));
}

#[test]
fn hidden_load_dependent_relaxation_is_found_on_the_flat_track_and_its_refit_reaches_the_noise_floor() {
    // Slip-angle steps at 0.5, 1 and 1.5 times the nominal load on a belt at 3 m/s: the force builds up over a
    // relaxation length that the hidden effect makes load dependent (shorter at low load, longer at high).
    let e =
        load_flat_track("relaxation", FlatTrackData { hidden: &["effects.tire_relaxation.enabled=true"], noise: NOISE, seed: 11, ..FlatTrackData::default() });
    assert_named(&e, "tire_relaxation");
    let a = fit_with_effect(&e, "tire_relaxation", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    let exponent = fitted(&a, "effects.tire_relaxation.amplitude");
    assert!((exponent - 1.0).abs() < 0.05, "relaxation exponent {exponent}");
    // The channels' delays re-tune too: without the effect they take up some of its lag (the re-tune's error
    // falls), with it they are back at zero.
    assert!(a.nrmse_after <= 0.6 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
    for (name, (x, sd)) in a.names.iter().zip(a.values.iter().zip(&a.std_dev)).filter(|(n, _)| n.ends_with("delay (ms)")) {
        assert!(x.abs() < (4.0 * sd).max(0.05), "{name} {x} ± {sd}");
    }
}

#[test]
fn a_lagging_force_channel_is_reported_as_a_delay_and_not_taken_for_a_relaxation_nor_the_other_way_round() {
    // The compared forces sampled 2 ms after the drives: the delay is estimated on each channel and nothing named.
    let lagging =
        wheelload::analysis::diagnose::diagnose(&load_flat_track("lag", FlatTrackData { lag_samples: 2, noise: NOISE, seed: 13, ..FlatTrackData::default() }))
            .unwrap();
    let text = wheelload::analysis::diagnose::report(&lagging);
    println!("{text}");
    assert!(lagging.winner.is_none() && lagging.verdict.starts_with("no missing effect"), "{text}");
    assert_eq!(lagging.sensors.delays.len(), 3, "{text}");
    for d in &lagging.sensors.delays {
        assert!((d.delay_ms - 2.0).abs() < (4.0 * d.std_ms).max(0.05), "{d}");
    }
    // A hidden load-dependent relaxation without a lag: named, and the delays stay at zero.
    let relaxation = wheelload::analysis::diagnose::diagnose(&load_flat_track(
        "relaxation_no_lag",
        FlatTrackData { hidden: &["effects.tire_relaxation.enabled=true"], noise: NOISE, seed: 14, ..FlatTrackData::default() },
    ))
    .unwrap();
    let text = wheelload::analysis::diagnose::report(&relaxation);
    println!("{text}");
    assert_eq!(relaxation.winner.as_ref().map(|w| w.name.as_str()), Some("tire_relaxation"), "{text}");
    for d in &relaxation.sensors.delays {
        assert!(d.delay_ms.abs() < (4.0 * d.std_ms).max(0.05), "{d}");
    }
}

#[test]
fn control_flat_track_record_finds_no_missing_effect() {
    assert_nothing_found(&load_flat_track("control", FlatTrackData { noise: NOISE, seed: 12, ..FlatTrackData::default() }));
}

#[test]
fn fit_free_identifies_the_rings_vertical_mode_from_the_sweep() {
    // `fit EXPERIMENT --free KEY` without `--add`: the experiment's vehicle already has the carcass (set in the
    // experiment), the truth's ring has its vertical mode at 82 Hz with 6 % damping instead of 76.63 Hz and
    // 4.9 %; the 2–80 Hz pad sweep through that mode gives both back.
    let d = std::env::temp_dir().join(format!("wheelload_fit_free_tire_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let truth = ["effects.carcass.enabled=true", "effects.carcass.ring.vertical.frequency=82", "effects.carcass.ring.vertical.damping_ratio=0.06"];
    let file = TireData { hidden: &truth, noise: NOISE, seed: 13, damping_mismatch: 0.0, ..TireData::default() }.write(&Vehicle::default_car(), &d).unwrap();
    let mut text = std::fs::read_to_string(&file).unwrap();
    text.push_str("set = [\"effects.carcass.enabled=true\"]\n");
    std::fs::write(&file, text).unwrap();
    let e = experiment::load(&file).unwrap();
    let keys = ["effects.carcass.ring.vertical.frequency".to_string(), "effects.carcass.ring.vertical.damping_ratio".to_string()];
    let a = wheelload::analysis::add_effect::fit_free(&e, &keys).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    let _ = std::fs::remove_dir_all(&d);
    let value = |k: &str| a.names.iter().position(|n| n == k).map(|i| (a.values[i], a.std_dev[i])).unwrap();
    let (f, sf) = value(&keys[0]);
    let (z, sz) = value(&keys[1]);
    assert!((f - 82.0).abs() < 0.005 * 82.0 && (f - 82.0).abs() < 4.0 * sf.max(1e-6), "frequency {f} ± {sf}");
    assert!((z - 0.06).abs() < 0.05 * 0.06, "damping ratio {z} ± {sz}");
    assert!(a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
    // Without a key to free there is nothing to identify: a clear error, not a silent no-op.
    let err = wheelload::error::chain(&wheelload::analysis::add_effect::fit_free(&e, &[]).unwrap_err());
    assert!(err.contains("--free"), "{err}");
}

#[test]
fn hidden_carcass_hysteresis_is_found_on_a_vehicle_whose_carcass_lacks_it() {
    // Truth: the ring carcass with its Dahl loops; the experiment's vehicle has the ring without them. The loops
    // act on the ring's deflection, which the residual spring in series keeps to 13 % of the pad's at low
    // frequency (a 0.3–1.5 Hz load-unload leaves them below the noise); the sweep through the ring's vertical
    // mode, 50–110 Hz, makes the ring move.
    let d = std::env::temp_dir().join(format!("wheelload_diagnose_carcass_hysteresis_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let file = TireData { hidden: &["effects.carcass.enabled=true"], noise: NOISE, seed: 14, sweep_from: 50.0, sweep_to: 110.0, ..TireData::default() }
        .write(&Vehicle::default_car(), &d)
        .unwrap();
    let mut text = std::fs::read_to_string(&file).unwrap();
    text.push_str("set = [\"effects.carcass.enabled=true\", \"effects.carcass_hysteresis.enabled=false\"]\n");
    std::fs::write(&file, text).unwrap();
    let e = experiment::load(&file).unwrap();
    let dg = assert_named(&e, "carcass_hysteresis");
    let a = wheelload::analysis::add_effect::fit_with_effect(&e, "carcass_hysteresis", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    let _ = std::fs::remove_dir_all(&d);
    let w = dg.winner.unwrap();
    let scale = fitted(&a, "effects.carcass_hysteresis.amplitude");
    assert!((w.amplitude - 1.0).abs() < 0.05 && (scale - 1.0).abs() < 0.05, "loop scale {} / {scale}", w.amplitude);
    assert!(a.nrmse_after <= 0.5 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
}
