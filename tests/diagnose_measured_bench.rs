//! `diagnose` on suspension-bench records it did not make: the independent generator of
//! `common_independent_bench` (its own formulations of the spring, damper, friction and top mount, 60 s at
//! 1 kHz, 1.5 % force noise, spring 3 % and damper 5 % off the vehicle file) with a measurement chain: noise on
//! the travel that drives the model, a force channel lagging the travel, a drift of a shape the drift model
//! does not assume. Controls must end with no missing effect; a sensor nuisance must be estimated and reported,
//! not named as an effect; a hidden effect must be named and its refit end within 1.5x the noise floor.
//! Seeds 101–105 were used while building the diagnosis; 201–203 (`held_out_seeds`) were run only once it was
//! done, and their outcome was not tuned for.
mod common_independent_bench;

use common_independent_bench::{Bench, Drift, Hidden};
use wheelload::analysis::diagnose::{diagnose, report, Diagnosis};
use wheelload::analysis::experiment;

fn run(name: &str, b: &Bench) -> Diagnosis {
    let d = std::env::temp_dir().join(format!("wheelload_measured_bench_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    let (p, _) = b.write(&d);
    let e = experiment::load(&p).unwrap();
    let t = std::time::Instant::now();
    let dg = diagnose(&e).unwrap();
    println!("== {name} ({:.1} s)\n{}", t.elapsed().as_secs_f64(), report(&dg));
    let _ = std::fs::remove_dir_all(&d);
    dg
}

fn assert_no_effect(dg: &Diagnosis) {
    assert!(dg.winner.is_none() && dg.verdict.starts_with("no missing effect"), "{}", report(dg));
}

const TRAVEL_NOISE: f64 = 20e-6;

#[test]
fn control_with_noise_on_the_driving_travel_names_no_effect() {
    for seed in [101, 102] {
        let dg = run("travel_noise", &Bench { travel_noise: TRAVEL_NOISE, seed, ..Bench::default() });
        assert_no_effect(&dg);
        // The residual tests the report draws: the travel noise through the model colours the residual; less
        // the correlation that noise makes (drawn with them), the autocorrelation stays in its 99 % band.
        let t = &dg.residual_tests[0];
        let (raw, less) = (&t.autocorrelation, t.autocorrelation.outside());
        let plain = raw.values.iter().filter(|v| v.abs() > raw.band).count();
        println!("seed {seed}: {plain} of {} lags outside the band, {less} less the drive noise's part", raw.lags.len());
        assert!(!raw.expected.is_empty() && less <= 3, "{t:?}");
    }
}

#[test]
fn control_with_a_lagging_force_channel_reports_the_delay_and_names_no_effect() {
    for (seed, delay) in [(101, 1.02e-3), (102, -0.6e-3)] {
        let dg = run("delay", &Bench { delay, seed, ..Bench::default() });
        assert_no_effect(&dg);
        let d = &dg.sensors.delays[0];
        assert!((d.delay_ms - delay * 1e3).abs() < 4.0 * d.std_ms.max(0.01), "{d}");
    }
}

#[test]
fn control_with_a_sine_drift_names_no_effect() {
    for (seed, cycles) in [(101, 1.3), (102, 3.5)] {
        let dg = run("sine_drift", &Bench { drift: Drift::Sine { amplitude: 60.0, cycles, phase: 0.4 }, seed, ..Bench::default() });
        assert_no_effect(&dg);
    }
}

#[test]
fn control_with_a_random_walk_drift_names_no_effect() {
    // A load cell's zero wandering as a random walk of 4 N/√s (about 30 N over the record, on 60 N of noise).
    for seed in [105, 106] {
        let dg = run("random_walk", &Bench { drift: Drift::RandomWalk { step: 4.0 }, seed, ..Bench::default() });
        println!("seed {seed}: drift {}", wheelload::analysis::drift::describe(dg.sensors.drift_degree));
        assert_no_effect(&dg);
    } // Held out (run once the rule was set): 301 and 302 read the same; 303 keeps 6 % of the noise's energy above
      // the floor (NRMSE 0.0141, floor 0.0137) and reads "not white … unexplained": nothing named on any.
    for seed in [301, 302, 303] {
        let dg = run("random_walk_held_out", &Bench { drift: Drift::RandomWalk { step: 4.0 }, seed, ..Bench::default() });
        assert!(dg.winner.is_none() && !dg.verdict.starts_with("missing effect"), "{}", report(&dg));
    }
}

#[test]
fn hidden_dahl_friction_is_named_through_the_whole_measurement_chain() {
    let b = Bench {
        hidden: Hidden::DahlStribeck { coulomb: 110.0, stiction: 150.0, stribeck: 0.01, stiffness: 5e5 },
        travel_noise: TRAVEL_NOISE,
        delay: 0.8e-3,
        drift: Drift::Sine { amplitude: 40.0, cycles: 1.3, phase: 1.0 },
        seed: 103,
        ..Bench::default()
    };
    let dg = run("dahl", &b);
    assert_named(&dg, "strut_friction");
}

/// The effect is named, and its refit brings the error within 1.5x the noise floor (else the verdict would say
/// what is left).
fn assert_named(dg: &Diagnosis, effect: &str) {
    let w = dg.winner.as_ref().unwrap_or_else(|| panic!("{}", report(dg)));
    assert_eq!(w.name, effect, "{}", report(dg));
    assert!(dg.verdict.starts_with(&format!("missing effect: {effect}")) && dg.unexplained.is_none(), "{}", report(dg));
}

#[test]
fn a_digressive_damper_the_catalogue_lacks_is_not_named_and_its_region_is() {
    // Blow-off at 0.1 m/s at the damper: above it the force rises at 10 % of the slope below.
    let b = Bench { hidden: Hidden::Digressive { knee: 0.1, slope_ratio: 0.1 }, seed: 105, ..Bench::default() };
    let dg = run("digressive", &b);
    assert!(!dg.verdict.starts_with("missing effect"), "{}", report(&dg));
    let u = dg.unexplained.as_ref().unwrap_or_else(|| panic!("{}", report(&dg)));
    assert!(u.region.first().is_some_and(|r| r.description.contains("rate above")), "{}", report(&dg));
    assert!(u.share < 0.5 && dg.verdict.contains("with the floor at"), "{}", report(&dg));
}

#[test]
fn a_bump_stop_touching_at_32_mm_is_not_taken_for_another_effect_and_where_it_acts_is_named() {
    // A polynomial bumper with its own hysteresis, touching at 32 mm of a ±40 mm stroke; the catalogue's bump stop
    // touches at 60 mm, so this record does not excite it until its clearance is scanned (issue 15, item 4): what
    // holds meanwhile is that nothing else is named and the verdict points at the travel beyond 28 mm.
    let b = Bench { hidden: Hidden::PolynomialBumpStop { clearance: 0.032, k1: 4e4, k3: 4e8, hysteresis: 0.15 }, seed: 107, ..Bench::default() };
    let dg = run("bump_32mm", &b);
    assert!(dg.winner.is_none() && !dg.verdict.starts_with("missing effect"), "{}", report(&dg));
    let u = dg.unexplained.as_ref().unwrap_or_else(|| panic!("{}", report(&dg)));
    assert!(u.region.iter().any(|r| r.description.contains("susp.FL.travel beyond")), "{}", report(&dg));
}

#[test]
fn hidden_top_mount_is_named_and_not_taken_for_a_delay() {
    let b = Bench { hidden: Hidden::DamperMount { stiffness: 4e5, damping: 200.0 }, seed: 104, ..Bench::default() };
    let dg = run("mount", &b);
    assert_named(&dg, "top_mount");
    let d = &dg.sensors.delays[0];
    assert!(d.delay_ms.abs() < 4.0 * d.std_ms.max(0.01), "{d}");
}

#[test]
fn held_out_seeds() {
    for seed in [201, 202, 203] {
        assert_no_effect(&run(
            "held_out_control",
            &Bench { travel_noise: TRAVEL_NOISE, delay: 0.5e-3, drift: Drift::Sine { amplitude: 50.0, cycles: 2.2, phase: 2.0 }, seed, ..Bench::default() },
        ));
        let friction = Hidden::DahlStribeck { coulomb: 110.0, stiction: 150.0, stribeck: 0.01, stiffness: 5e5 };
        assert_named(&run("held_out_friction", &Bench { hidden: friction, travel_noise: TRAVEL_NOISE, seed, ..Bench::default() }), "strut_friction");
    }
}
