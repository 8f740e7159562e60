//! Bump and braking metrics on synthetic records with known answers: per-wheel peak / min / static ratios; a
//! constant deceleration a from v0 gives MFDD = a, stopping distance v0^2/(2a), stopping time v0/a.
use wheelload::sim::maneuver::{self, VehicleInfo};
use wheelload::sim::metrics::{compute, compute_spec, MetricsSpec};
use wheelload::sim::record::Record;

fn info() -> VehicleInfo {
    VehicleInfo { wheelbase: 2.65, steer_ratio: 15.0, mass: 1500.0, wheel_radius: 0.3, max_drive_torque: 3000.0, max_brake_torque: 9000.0, settled_start: true }
}

#[test]
fn bump_peaks_and_ratios() {
    let names = ["wheel.FL.Fz", "wheel.FR.Fz", "wheel.RL.Fz", "wheel.RR.Fz"];
    let mut rec = Record::new(&names, &[]);
    for n in 0..=500 {
        let t = n as f64 * 0.01;
        let pulse = |tc: f64| if (t - tc).abs() < 0.05 { 1.0 } else { 0.0 };
        let fl = 4400.0 + 6600.0 * pulse(2.3) - 3000.0 * pulse(2.5);
        let rl = 2900.0 + 2900.0 * pulse(2.6);
        rec.push(t, &[fl, fl, rl, rl]);
    }
    let m = compute_spec(&rec, &MetricsSpec::Bump { static_window: Some([0.5, 1.5]) }, &info()).unwrap();
    assert_eq!(m.get("FL.Fz_static"), Some(4400.0));
    assert_eq!(m.get("FL.Fz_max"), Some(11000.0));
    assert_eq!(m.get("FL.Fz_min"), Some(1400.0));
    assert!((m.get("FL.peak_ratio").unwrap() - 2.5).abs() < 1e-12);
    assert!((m.get("RR.peak_ratio").unwrap() - 2.0).abs() < 1e-12);
    assert!((m.get("RR.min_ratio").unwrap() - 1.0).abs() < 1e-12);
    assert!(m.get("FR.dynamic_load_coefficient").unwrap() > 0.0);
}

#[test]
fn braking_constant_deceleration() {
    let (v0, a, tb, dt) = (27.5, 8.0, 1.0, 1e-3);
    let mut rec = Record::new(&["body.vx", "body.ax", "body.pitch"], &[]);
    for n in 0..=6000 {
        let t = n as f64 * dt;
        let (v, ax) = if t < tb { (v0, 0.0) } else { ((v0 - a * (t - tb)).max(0.0), if v0 - a * (t - tb) > 0.0 { -a } else { 0.0 }) };
        let pitch = if t < tb { 0.001 } else { 0.001 + 0.03 * (1.0 - (-(t - tb) / 0.2).exp()) };
        rec.push(t, &[v, ax, pitch]);
    }
    let m = compute_spec(&rec, &MetricsSpec::Braking { t_start: Some(tb), stop_speed: 0.0 }, &info()).unwrap();
    let g = |n: &str| m.get(n).unwrap();
    assert!((g("mfdd") - a).abs() < 1e-6, "{}", g("mfdd"));
    assert!((g("mean_decel") - a).abs() < 2e-3, "{}", g("mean_decel"));
    assert!((g("stopping_distance") - v0 * v0 / (2.0 * a)).abs() < 1e-3, "{}", g("stopping_distance"));
    assert!((g("stopping_time") - v0 / a).abs() < 1.5e-3);
    assert_eq!(g("v0"), v0);
    assert!((g("peak_decel") - a).abs() < 1e-12);
    assert!((g("peak_pitch") - 0.03f64.to_degrees()).abs() < 1e-3);
    // brake start found from body.ax when not given, and from the manoeuvre's [speed] block
    let m = compute_spec(&rec, &MetricsSpec::Braking { t_start: None, stop_speed: 0.0 }, &info()).unwrap();
    assert!((m.get("t_start").unwrap() - tb).abs() < dt);
    let (man, _) = maneuver::load("braking").unwrap();
    let m = compute(&man, &rec, &info()).unwrap();
    assert_eq!(m.get("t_start"), Some(1.0));
}

#[test]
fn missing_channel_is_named() {
    let rec = Record::new(&["body.vx"], &[]);
    let e = compute_spec(&rec, &MetricsSpec::Bump { static_window: None }, &info()).unwrap_err().to_string();
    assert!(e.contains("wheel.FL.Fz"), "{e}");
}
