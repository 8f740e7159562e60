//! `fit EXPERIMENT --staged` (`analysis::staging`): the thesis's separation of static and dynamic parameters on
//! generated rig records (seeded, two base mismatches, 1 % noise, 0.5 % drift): the static parameters come from
//! the record's quasi-static part alone, the dynamic ones after with those held, and both land on the truth.
#[path = "common/diagnosis.rs"]
mod common_diagnosis;
use common_diagnosis::*;
use wheelload::analysis::add_effect::{fit_staged, report, AddedFit};
use wheelload::analysis::synthetic::{SteeringData, TireData};
use wheelload::model::vehicle::Vehicle;

/// The staged refit of a generated experiment with `effect` added, printed.
fn staged(e: &wheelload::analysis::experiment::Experiment, effect: &str) -> AddedFit {
    let a = fit_staged(e, Some(effect), &[]).unwrap();
    println!("{}", report(&a));
    a
}

/// True when the staged refit fitted `key` in its static stage.
fn is_static(a: &AddedFit, key: &str) -> bool {
    a.static_keys.iter().any(|s| s == key)
}

#[test]
fn steering_rig_assist_from_the_slow_sweep_then_the_rack_damping_from_the_weave() {
    let e = generated("staged_steering", |v, d| {
        SteeringData { hidden: &["effects.steering_assist.enabled=true"], seed: 21, ..SteeringData::default() }.write(v, d)
    });
    let a = staged(&e, "steering_assist");
    // The boost curve acts at any speed: static; the rack damping only while the rack moves: dynamic.
    assert!(is_static(&a, "effects.steering_assist.amplitude") && !is_static(&a, "steering.rack_damping"), "{:?}", a.static_keys);
    // The ±0.5 rad sweep at 0.25 rad/s and the slow start of the weave are the quasi-static part.
    assert!(a.quasi_static_share > 0.25 && a.quasi_static_share < 0.7, "quasi-static share {}", a.quasi_static_share);
    let s = Vehicle::default_car().params.steering;
    let k = fitted(&a, "steering.torsion_bar_rate") / s.torsion_bar_rate;
    let assist = fitted(&a, "effects.steering_assist.amplitude");
    assert!((k - 1.05).abs() < 0.01 && (assist - 1.0).abs() < 0.02, "torsion bar {k}, assist {assist}");
    // The rack damping is weakly determined once the assist's motor lag is in (σ ≈ 6 % from the second stage's
    // Jacobian, which does not count the uncertainty of the assist held from the first): with the assist held
    // 0.1–1 % high the damping comes out 6–30 % low (seeds 21–24, with or without drift; the one-stage fit
    // gives −13 % to +8 %). Within 35 %.
    let i = a.names.iter().position(|n| n == "steering.rack_damping").unwrap();
    assert!((a.values[i] / (1.10 * s.rack_damping) - 1.0).abs() < 0.35, "rack damping {} ± {}", a.values[i], a.std_dev[i]);
    assert!(a.nrmse_after <= 1.5 * floor(), "NRMSE {}", a.nrmse_after);
}

#[test]
fn tyre_rig_stiffness_from_the_press_then_damping_and_carcass_from_the_sweep() {
    let e = generated("staged_tire", |v, d| TireData { hidden: &["effects.carcass.enabled=true"], seed: 22, ..TireData::default() }.write(v, d));
    let a = staged(&e, "carcass");
    assert!(is_static(&a, "tire.vertical_stiffness_scale"), "{:?}", a.static_keys);
    assert!(!is_static(&a, "tire.vertical_damping_scale") && !is_static(&a, "effects.carcass.amplitude"), "{:?}", a.static_keys);
    let stiffness = fitted(&a, "tire.vertical_stiffness_scale");
    let ring = fitted(&a, "effects.carcass.amplitude");
    assert!((stiffness - 1.04).abs() < 0.005 && (ring - 1.0).abs() < 0.05, "stiffness {stiffness}, ring {ring}");
    assert!(a.nrmse_after <= 1.5 * floor(), "NRMSE {}", a.nrmse_after);
}
