//! `diagnose` and `fit --add` on K&C rig experiments generated here (seeded, `synthetic::KcData`): the truth is
//! the default car with its front toe gradient 5 % and camber gradient −4 % off and, hidden, the K&C Fancher
//! hysteresis (or nothing), bounce strokes with minor loops, white noise of 1 % and a slow drift of 0.5 % of each
//! channel's range on toe, camber, wheel-centre lateral and longitudinal position. The hysteresis must be named and confirmed, its refit must at least halve
//! the error and end at the noise floor with the loop scale near the truth (1); the control finds nothing.
#[path = "common/diagnosis.rs"]
mod common_diagnosis;
use common_diagnosis::*;
use wheelload::analysis::add_effect::fit_with_effect;
use wheelload::analysis::synthetic::KcData;
use wheelload::model::vehicle::Vehicle;

fn load(name: &str, data: KcData) -> wheelload::analysis::experiment::Experiment {
    generated(&format!("kc_{name}"), |v, d| data.write(v, d))
}

#[test]
fn hidden_fancher_hysteresis_is_found_and_its_refit_reaches_the_noise_floor() {
    let e = load("hysteresis", KcData { hidden: &["effects.kc_hysteresis.enabled=true"], noise: NOISE, seed: 3, ..KcData::default() });
    let dg = assert_named(&e, "kc_hysteresis");
    let w = dg.winner.as_ref().expect("named");
    assert!((w.amplitude - 1.0).abs() < 0.05, "loop scale {}", w.amplitude);
    let a = fit_with_effect(&e, "kc_hysteresis", &[]).unwrap();
    println!("{}", wheelload::analysis::add_effect::report(&a));
    assert!(a.nrmse_after <= 0.5 * a.nrmse_retuned && a.nrmse_after <= 1.5 * floor(), "{} -> {}", a.nrmse_retuned, a.nrmse_after);
    // The toe-gradient mismatch is re-tuned on the way (truth 5 % steeper).
    let k = a.names.iter().position(|n| n == "axle.front.kinematics.toe_gradient").unwrap();
    let g0 = Vehicle::default_car().params.axle.front.kinematics.toe_gradient;
    assert!((a.values[k] / g0 - 1.05).abs() < 0.01, "toe gradient {}", a.values[k] / g0);
    // The report tells it channel by channel.
    let page = wheelload::analysis::report::html(&e, &wheelload::analysis::compare::simulate(&e).unwrap(), &dg, Some(&a)).unwrap();
    for part in ["K&amp;C rig", "wheel.FL.toe, whole record", "wheel.FL.longitudinal, whole record", "With the added effect (refitted)"] {
        assert!(page.contains(part), "report lacks '{part}'");
    }
}

#[test]
fn control_kc_record_finds_no_missing_effect() {
    assert_nothing_found(&load("control", KcData { noise: NOISE, seed: 4, ..KcData::default() }));
}
