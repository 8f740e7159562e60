//! ISO 4138 understeer gradient from a synthetic quasi-steady circular run on R = 100 m with a known
//! delta_H(a_y) = i_s (L/R + K a_y) and roll phi = G_phi a_y: the fit must return K and G_phi exactly.
use wheelload::sim::maneuver::VehicleInfo;
use wheelload::sim::metrics::{compute_spec, MetricsSpec};
use wheelload::sim::record::Record;

fn info() -> VehicleInfo {
    VehicleInfo { wheelbase: 2.65, steer_ratio: 15.0, mass: 1500.0, wheel_radius: 0.3, max_drive_torque: 3000.0, max_brake_torque: 9000.0, settled_start: true }
}

fn circular_run(sign: f64, k_us: f64, g_phi: f64) -> Record {
    let (l, is, r) = (2.65, 15.0, 100.0);
    let mut rec = Record::new(&["steer.sw_angle", "body.ay", "body.yaw_rate", "body.vx", "body.roll"], &[]);
    for n in 0..=2000 {
        let t = n as f64 * 0.05;
        let v = 5.0 + 0.2 * t; // 5 -> 25 m/s
        let ay = v * v / r;
        let yaw = v / r;
        let sw = is * (l / r + k_us * ay);
        rec.push(t, &[sign * sw, sign * ay, sign * yaw, v, sign * g_phi * ay]);
    }
    rec
}

#[test]
fn understeer_and_roll_gradient_exact() {
    let (k_us, g_phi) = (0.0035, 0.0075); // rad/(m/s^2): 1.97 deg/g, 4.2 deg/g
    let g = 9.80665;
    for sign in [1.0, -1.0] {
        let rec = circular_run(sign, k_us, g_phi);
        let spec = MetricsSpec::Iso4138 { fit_range: [0.5, 3.0], radius: None };
        let m = compute_spec(&rec, &spec, &info()).unwrap();
        assert!((m.get("understeer_gradient").unwrap() - k_us).abs() < 1e-12, "{}", m.get("understeer_gradient").unwrap());
        assert!((m.get("understeer_gradient_deg_per_g").unwrap() - k_us * g * 180.0 / std::f64::consts::PI).abs() < 1e-9);
        assert!((m.get("roll_gradient").unwrap() - g_phi * g * 180.0 / std::f64::consts::PI).abs() < 1e-9);
        let spec = MetricsSpec::Iso4138 { fit_range: [0.5, 3.0], radius: Some(100.0) };
        let m = compute_spec(&rec, &spec, &info()).unwrap();
        assert!((m.get("understeer_gradient").unwrap() - k_us).abs() < 1e-12);
    }
}

#[test]
fn speed_varying_radius_is_removed() {
    // R = v / r grows with speed: K must still come out exactly (the L/R term is subtracted)
    let (l, is, k_us) = (2.65, 15.0, 0.004);
    let mut rec = Record::new(&["steer.sw_angle", "body.ay", "body.yaw_rate", "body.vx"], &[]);
    for n in 0..=1000 {
        let v = 8.0 + 0.02 * n as f64;
        let radius = 60.0 + 2.0 * v;
        let ay = v * v / radius;
        rec.push(n as f64 * 0.1, &[is * (l / radius + k_us * ay), ay, v / radius, v]);
    }
    let m = compute_spec(&rec, &MetricsSpec::Iso4138 { fit_range: [0.5, 3.0], radius: None }, &info()).unwrap();
    assert!((m.get("understeer_gradient").unwrap() - k_us).abs() < 1e-12);
}

#[test]
fn too_few_points_is_an_error() {
    let rec = circular_run(1.0, 0.003, 0.0);
    let spec = MetricsSpec::Iso4138 { fit_range: [20.0, 30.0], radius: None };
    assert!(compute_spec(&rec, &spec, &info()).unwrap_err().to_string().contains("fewer than 3"));
}
