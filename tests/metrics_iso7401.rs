//! ISO 7401 metrics against closed-form responses: a first-order lag K(1 - exp(-(t - t0)/tau)) to a step has
//! response time tau ln 10 from the 50 % input instant and no overshoot; an underdamped second-order step response
//! has overshoot exp(-pi zeta / sqrt(1 - zeta^2)) and peak time pi / (omega_n sqrt(1 - zeta^2)); the pulse FRF of
//! K omega_n^2 / (s^2 + 2 zeta omega_n s + omega_n^2) gives static gain K, resonance omega_n sqrt(1 - 2 zeta^2) and
//! peak ratio 1 / (2 zeta sqrt(1 - zeta^2)).
use wheelload::sim::maneuver::VehicleInfo;
use wheelload::sim::metrics::{compute_spec, MetricsSpec};
use wheelload::sim::record::Record;

const DT: f64 = 1e-3;
const T0: f64 = 1.0005; // step instant, midway between samples: the interpolated 50 % crossing is exact

fn info() -> VehicleInfo {
    VehicleInfo { wheelbase: 2.65, steer_ratio: 15.0, mass: 1500.0, wheel_radius: 0.3, max_drive_torque: 3000.0, max_brake_torque: 9000.0, settled_start: true }
}

fn step_record(sw: f64, yaw: impl Fn(f64) -> f64, ay: impl Fn(f64) -> f64, duration: f64) -> Record {
    let mut r = Record::new(&["steer.sw_angle", "body.yaw_rate", "body.ay"], &["rad", "rad/s", "m/s^2"]);
    for k in 0..=(duration / DT).round() as usize {
        let t = k as f64 * DT;
        let (d, y, a) = if t < T0 { (0.0, 0.0, 0.0) } else { (sw, yaw(t - T0), ay(t - T0)) };
        r.push(t, &[d, y, a]);
    }
    r
}

#[test]
fn first_order_lag_response_time() {
    let (tau, k_yaw, tau_ay, k_ay) = (0.12, 0.25, 0.2, 4.0);
    let sw = 0.5;
    let rec = step_record(sw, |t| k_yaw * (1.0 - (-t / tau).exp()), |t| k_ay * (1.0 - (-t / tau_ay).exp()), 8.0);
    let m = compute_spec(&rec, &MetricsSpec::Iso7401Step { ss_window: 1.0 }, &info()).unwrap();
    let g = |n: &str| m.get(n).unwrap_or_else(|| panic!("{n} missing"));
    assert!((g("sw_angle.t0") - T0).abs() < 1e-12);
    assert!((g("yaw_rate.response_time") - tau * 10f64.ln()).abs() < 1e-6, "{}", g("yaw_rate.response_time"));
    assert!((g("ay.response_time") - tau_ay * 10f64.ln()).abs() < 1e-6);
    assert!(g("yaw_rate.overshoot").abs() < 1e-9);
    assert!((g("yaw_rate.gain") - k_yaw / sw).abs() < 1e-9);
    assert!((g("ay.gain") - k_ay / sw).abs() < 1e-6);
    assert!((g("ay.gain_per_deg") - k_ay / (sw * 180.0 / std::f64::consts::PI)).abs() < 1e-6);
}

#[test]
fn second_order_overshoot_and_peak_time() {
    let (zeta, wn) = (0.4f64, 2.0 * std::f64::consts::PI * 1.2);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let phi = zeta.acos();
    let resp = |k: f64| move |t: f64| k * (1.0 - (-zeta * wn * t).exp() / (1.0 - zeta * zeta).sqrt() * (wd * t + phi).sin());
    let rec = step_record(-0.4, resp(-0.3), resp(-4.0), 8.0); // a right turn: signs handled
    let m = compute_spec(&rec, &MetricsSpec::Iso7401Step { ss_window: 1.5 }, &info()).unwrap();
    let g = |n: &str| m.get(n).unwrap();
    let u = (-std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()).exp();
    let tp = std::f64::consts::PI / wd;
    for c in ["yaw_rate", "ay"] {
        assert!((g(&format!("{c}.overshoot")) - u).abs() < 1e-5, "{c}: {} vs {u}", g(&format!("{c}.overshoot")));
        assert!((g(&format!("{c}.peak_response_time")) - tp).abs() < 1e-5, "{c}: {} vs {tp}", g(&format!("{c}.peak_response_time")));
    }
    assert!((g("yaw_rate.gain") - 0.75).abs() < 1e-7, "{}", g("yaw_rate.gain"));
    assert!((g("yaw_rate.peak") + 0.3 * (1.0 + u)).abs() < 1e-6);
}

/// Response of K wn^2 / (s^2 + 2 zeta wn s + wn^2) to a triangular pulse (RK4, 10 sub-steps per sample).
fn pulse_record(k: f64, zeta: f64, wn: f64, amp: f64, width: f64) -> Record {
    let u = |t: f64| {
        let s = (t - 1.0) / width;
        if (0.0..=1.0).contains(&s) {
            amp * (1.0 - (2.0 * s - 1.0).abs())
        } else {
            0.0
        }
    };
    let f = |t: f64, x: [f64; 2]| [x[1], wn * wn * (k * u(t) - x[0]) - 2.0 * zeta * wn * x[1]];
    let mut r = Record::new(&["steer.sw_angle", "body.yaw_rate", "body.ay"], &[]);
    let (mut x, h) = ([0.0f64; 2], DT / 10.0);
    for n in 0..=12000 {
        let t = n as f64 * DT;
        r.push(t, &[u(t), x[0], 16.0 * x[0]]);
        for j in 0..10 {
            let s = t + j as f64 * h;
            let k1 = f(s, x);
            let k2 = f(s + h / 2.0, [x[0] + h / 2.0 * k1[0], x[1] + h / 2.0 * k1[1]]);
            let k3 = f(s + h / 2.0, [x[0] + h / 2.0 * k2[0], x[1] + h / 2.0 * k2[1]]);
            let k4 = f(s + h, [x[0] + h * k3[0], x[1] + h * k3[1]]);
            for i in 0..2 {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
    }
    r
}

#[test]
fn pulse_frf_of_second_order_system() {
    let (k, zeta, fnat) = (0.25, 0.3, 1.1);
    let wn = 2.0 * std::f64::consts::PI * fnat;
    let rec = pulse_record(k, zeta, wn, 1.0, 0.4);
    let m = compute_spec(&rec, &MetricsSpec::Iso7401Pulse { f_max: 3.0, df: 0.01, f_phase: 1.0 }, &info()).unwrap();
    let g = |n: &str| m.get(n).unwrap();
    let fr = fnat * (1.0 - 2.0 * zeta * zeta).sqrt();
    let ratio = 1.0 / (2.0 * zeta * (1.0 - zeta * zeta).sqrt());
    assert!((g("yaw_rate.static_gain") - k).abs() < 1e-4 * k, "{}", g("yaw_rate.static_gain"));
    assert!((g("yaw_rate.resonance_frequency") - fr).abs() < 2e-3, "{} vs {fr}", g("yaw_rate.resonance_frequency"));
    assert!((g("yaw_rate.peak_ratio") - ratio).abs() < 2e-3 * ratio, "{} vs {ratio}", g("yaw_rate.peak_ratio"));
    // phase lag at 1 Hz: atan2(2 zeta r, 1 - r^2), r = f / f_n
    let r = 1.0 / fnat;
    let lag = (2.0 * zeta * r).atan2(1.0 - r * r).to_degrees();
    assert!((g("yaw_rate.phase_lag_at_f_phase") - lag).abs() < 0.3, "{} vs {lag}", g("yaw_rate.phase_lag_at_f_phase"));
    assert!((g("ay.static_gain") - 16.0 * k).abs() < 1e-3 * 16.0 * k);
    // printable and serialisable
    assert!(m.to_string().contains("yaw_rate.resonance_frequency"));
    let v: serde_json::Value = serde_json::from_str(&m.to_json()).unwrap();
    assert_eq!(v["kind"], "iso7401_pulse");
}

#[test]
fn overdamped_pulse_has_no_resonance() {
    let rec = pulse_record(0.25, 1.0, 2.0 * std::f64::consts::PI, 1.0, 0.4);
    let m = compute_spec(&rec, &MetricsSpec::Iso7401Pulse { f_max: 3.0, df: 0.01, f_phase: 1.0 }, &info()).unwrap();
    assert!(m.get("yaw_rate.resonance_frequency").unwrap().is_nan());
    assert!((m.get("yaw_rate.peak_ratio").unwrap() - 1.0).abs() < 1e-6);
}
