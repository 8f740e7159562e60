//! The rigid-ring carcass effect in the full vehicle (`effects.carcass`, src/model/tire/ring.rs wired in
//! src/sim/assembly.rs): off = amplitude 0 bit for bit, stable on every built-in manoeuvre at 1 ms, and on the
//! short cleat it changes the peak wheel-centre loads (the 40–80 Hz ring modes reach the wheel centre).

#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use std::path::Path;
use wheelload::model::corner::Corner;
use wheelload::sim::assembly::layout;
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

const ON: &str = "effects.carcass.enabled=true";

fn peak(rec: &wheelload::sim::record::Record, name: &str) -> f64 {
    rec.channel(name).unwrap().iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

#[test]
fn carcass_at_amplitude_zero_is_the_model_without_it_and_keeps_the_ring_states_zero() {
    let opt = RunOptions { sample_rate: Some(500.0), progress: false };
    let (m, base) = maneuver::load("study_cleat").unwrap();
    let off = run(&vehicle_with(&[]), &m, &base, &opt).unwrap();
    let zero = run(&vehicle_with(&[ON, "effects.carcass.amplitude=0"]), &m, &base, &opt).unwrap();
    assert!(zero.rows == off.rows);
    let mut sim = flat_sim(&vehicle_with(&[ON, "effects.carcass.amplitude=0"]), 20.0);
    hold(&mut sim, &Default::default(), 0.5);
    assert!(sim.x[layout::RING0..].iter().all(|&v| v == 0.0));
}

#[test]
fn carcass_on_starts_in_equilibrium_and_keeps_the_static_loads() {
    let v = vehicle_with(&[ON]);
    let mut sim = flat_sim(&v, 0.0);
    let inp = Default::default();
    let s0 = Snapshot::take(&mut sim, &inp);
    hold(&mut sim, &inp, 1.0);
    let s1 = Snapshot::take(&mut sim, &inp);
    for c in Corner::ALL {
        let n = format!("wheel.{}.Fz", c.name());
        let d = sim.model.design[c.index()].static_load;
        let wm = v.params.axle.front.wheel_mass.min(v.params.axle.rear.wheel_mass);
        println!("{n}: start {:.2} N, after 1 s {:.2} N (static wheel load {d:.1} N)", s0.get(&n), s1.get(&n));
        // The WFT reads the static load minus the weight outboard of it, within a few N of settling.
        assert!((s1.get(&n) - s0.get(&n)).abs() < 5.0, "{n}");
        assert!(s1.get(&n) < d && s1.get(&n) > d - 2.0 * wm * 9.81, "{n}");
    }
    // The ring carries the load: its vertical deflection is (F_z − m_b g)/c_bz.
    let ring = sim.model.ring(Corner::FL);
    let dz = sim.x[layout::ring(0, 2)];
    let expect = (sim.model.design[0].static_load - ring.params.mass * 9.81) / ring.stiffness()[2];
    println!("FL ring deflection {:.4} mm, closed form {:.4} mm", 1e3 * dz, 1e3 * expect);
    assert!((dz / expect - 1.0).abs() < 0.01);
    // And the output channel reports it.
    let out = s1.get("tire.FL.carcass_dz");
    assert!((out / expect - 1.0).abs() < 0.01, "tire.FL.carcass_dz = {out}, closed form {expect}");
}

#[test]
fn carcass_changes_the_peak_wheel_centre_loads_on_the_cleat() {
    let opt = RunOptions { sample_rate: Some(1000.0), progress: false };
    let (m, base) = maneuver::load("study_cleat").unwrap();
    let off = run(&vehicle_with(&[]), &m, &base, &opt).unwrap();
    let on = run(&vehicle_with(&[ON]), &m, &base, &opt).unwrap();
    for ch in ["wheel.FL.Fz", "wheel.FL.Fx", "wheel.RL.Fz", "wheel.RL.Fx"] {
        let (a, b) = (peak(&off, ch), peak(&on, ch));
        println!("{ch}: peak |F| rigid tyre {a:.0} N, with carcass {b:.0} N ({:+.1} %)", 100.0 * (b / a - 1.0));
        assert!((b / a - 1.0).abs() > 0.01, "{ch}: {a} vs {b}");
    }
}

#[test]
fn carcass_on_stays_finite_on_every_manoeuvre_at_its_divided_step() {
    let v = vehicle_with(&[ON]);
    // The default step is divided by a whole number for the ring's highest mode (RK3 bound, tire::ring
    // "Integration"): 2.5 ms / 2 = 1.25 ms for the default ring.
    let model = wheelload::sim::assembly::VehicleModel::new(&v, wheelload::sim::assembly::SteeringInput::Angle).unwrap();
    let divisor = v.params.solver.step / model.step;
    assert!(divisor > 1.5 && (divisor - divisor.round()).abs() < 1e-9, "step {} s", model.step);
    for (name, _) in maneuver::builtin() {
        let (m, base) = maneuver::load(name).unwrap();
        let rec = run(&v, &m, Path::new(&base), &RunOptions { sample_rate: Some(50.0), progress: false }).unwrap_or_else(|e| panic!("{name}: {e}"));
        for (i, n) in rec.names.iter().enumerate() {
            assert!(rec.rows.iter().all(|r| r[i].is_finite()), "{name}: {n} not finite");
        }
    }
}

#[test]
fn an_asymmetric_carcass_gives_mirror_image_loads_left_and_right_on_a_symmetric_road() {
    // Ring data are a left wheel's; the right wheels carry the mirror image, so a straight run over a bump
    // across both tracks loads FL and FR as mirror images (Fy, Mx, Mz change sign) even with asymmetric
    // lateral and camber branches.
    let v = vehicle_with(&[ON, "effects.carcass.ring.lateral.negative_ratio=2", "effects.carcass.ring.camber.negative_ratio=0.5"]);
    let (m, dir) = maneuver::load("ride_bump").unwrap();
    let rec = run(&v, &m, &dir, &RunOptions { sample_rate: Some(200.0), progress: false }).unwrap();
    for (q, mirror) in [("Fy", -1.0), ("Mx", -1.0), ("Mz", -1.0), ("Fz", 1.0)] {
        let (l, r) = (rec.channel(&format!("wheel.FL.{q}")).unwrap(), rec.channel(&format!("wheel.FR.{q}")).unwrap());
        let range = l.iter().cloned().fold(f64::MIN, f64::max) - l.iter().cloned().fold(f64::MAX, f64::min);
        let worst = l.iter().zip(&r).map(|(a, b)| (a - mirror * b).abs()).fold(0.0, f64::max);
        assert!(range > 1.0 && worst <= 1e-9 * range, "{q}: FL and mirrored FR differ by {worst} (range {range})");
    }
}
