//! Manoeuvre files and drivers: every built-in parses and runs; the path follower keeps a kinematic bicycle
//! (rear-axle reference, L = 2.65 m, steer ratio 15, written here) within 0.2 m of the ISO 4138 circle, the
//! ISO 3888-1 lane change and the GB/T 6323 slalom, and a linear single-track model with tyre slip within 0.25 m of
//! the lane change; the speed controller holds / tracks speed on a point mass (1500 kg, r = 0.3 m) within
//! 0.3 m/s; braking reaches its deceleration target; bad files give errors naming the field.
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use wheelload::sim::maneuver::{self, Driver, Maneuver, SteeringSpec, VehicleInfo, VehicleView, BUILTIN_DIR};

const L: f64 = 2.65;
const LR: f64 = 0.0; // reference point to rear axle: the classic kinematic bicycle
const RATIO: f64 = 15.0;

fn info() -> VehicleInfo {
    VehicleInfo { wheelbase: L, steer_ratio: RATIO, mass: 1500.0, wheel_radius: 0.3, max_drive_torque: 3000.0, max_brake_torque: 9000.0, settled_start: true }
}

/// Point-mass longitudinal model + kinematic bicycle driven by `driver`; returns the CG track
/// (t, x, y, v) every step. Resistance 150 N + 0.4 v^2 N; the brake holds at standstill.
fn drive(driver: &mut dyn Driver, v0: f64, duration: f64) -> Vec<(f64, f64, f64, f64)> {
    let (dt, m, r) = (1e-3, 1500.0, 0.3);
    let (mut x, mut y, mut yaw, mut v) = (0.0, 0.0, 0.0, v0);
    let (mut sw, mut ax) = (0.0f64, 0.0);
    let mut out = Vec::new();
    let n = (duration / dt).round() as usize;
    for k in 0..=n {
        let t = k as f64 * dt;
        let delta = sw / RATIO;
        let beta = (LR / L * delta.tan()).atan();
        let yaw_rate = v * beta.cos() * delta.tan() / L;
        let view = VehicleView { t, x, y, yaw, vx: v * beta.cos(), vy: v * beta.sin(), yaw_rate, ax, ay: v * yaw_rate, sw_angle: sw };
        let c = driver.command(&view);
        out.push((t, x, y, v));
        sw = c.steer;
        let f = (c.drive_torque - c.brake_torque) / r - 150.0 - 0.4 * v * v;
        ax = f / m;
        x += v * (yaw + beta).cos() * dt;
        y += v * (yaw + beta).sin() * dt;
        yaw += yaw_rate * dt;
        v += ax * dt;
        if v < 0.0 {
            v = 0.0;
            ax = 0.0;
        }
    }
    out
}

#[test]
fn every_builtin_parses_and_runs() {
    let list = maneuver::builtin();
    assert!(list.len() >= 9);
    for (name, _) in &list {
        let (m, base) = maneuver::load(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(&m.name, name);
        assert_eq!(base, PathBuf::from(BUILTIN_DIR));
        let mut d = m.driver(&info(), &base).unwrap_or_else(|e| panic!("{name}: {e}"));
        let track = drive(d.as_mut(), m.initial_speed, m.duration.min(3.0));
        assert!(track.iter().all(|p| p.1.is_finite() && p.2.is_finite()), "{name}");
    }
    let (m, _) = maneuver::load("ride_bump").unwrap();
    assert_eq!(m.road.as_ref().unwrap()["kind"].as_str(), Some("trapezoid_bump"));
    let (m, _) = maneuver::load("iso8608_road").unwrap();
    assert_eq!(m.road.as_ref().unwrap()["class"].as_str(), Some("C"));
}

#[test]
fn open_loop_signals() {
    let view = |t: f64| VehicleView { t, ..Default::default() };
    let (m, base) = maneuver::load("iso7401_step").unwrap();
    let SteeringSpec::Step { angle, t_start, rise_time } = m.steering else { panic!("not a step") };
    assert!((angle - 0.63).abs() < 1e-12 && t_start == 1.0 && rise_time == 0.15);
    let mut d = m.driver(&info(), &base).unwrap();
    assert_eq!(d.command(&view(0.5)).steer, 0.0);
    assert!((d.command(&view(1.075)).steer - 0.5 * angle).abs() < 1e-12);
    assert!((d.command(&view(3.0)).steer - angle).abs() < 1e-12);
    let (m, base) = maneuver::load("iso7401_pulse").unwrap();
    let SteeringSpec::Pulse { amplitude, width, .. } = m.steering else { panic!("not a pulse") };
    assert_eq!(width, 0.4);
    let mut d = m.driver(&info(), &base).unwrap();
    assert!((d.command(&view(1.2)).steer - amplitude).abs() < 1e-12);
    assert!((d.command(&view(1.1)).steer - 0.5 * amplitude).abs() < 1e-12);
    assert_eq!(d.command(&view(1.5)).steer, 0.0);
    let (m, base) = maneuver::load("csv_inputs").unwrap();
    let mut d = m.driver(&info(), &base).unwrap();
    let c = d.command(&view(2.25));
    assert!((c.steer - 0.175).abs() < 1e-12);
    assert_eq!(c.drive_torque, 250.0);
    let c = d.command(&view(8.0));
    assert_eq!((c.drive_torque, c.brake_torque), (0.0, 1500.0));
}

#[test]
fn follower_stays_on_the_iso4138_circle() {
    let (m, base) = maneuver::load("iso4138_circle").unwrap();
    let mut d = m.driver(&info(), &base).unwrap();
    let track = drive(d.as_mut(), m.initial_speed, m.duration);
    let worst = track.iter().map(|&(_, x, y, _)| ((x * x + (y - 100.0).powi(2)).sqrt() - 100.0).abs()).fold(0.0, f64::max);
    eprintln!("circle: max radial error {worst} m");
    assert!(worst < 0.2, "max radial error {worst} m");
    let v_end = track.last().unwrap().3;
    assert!((v_end - 26.5).abs() < 0.3, "end speed {v_end}");
}

/// Distance from (x, y) to the curve y = f(x) (sampled every 1 cm within +-3 m of x).
fn dist_to_curve(f: &dyn Fn(f64) -> f64, x: f64, y: f64) -> f64 {
    (-300..=300).map(|i| x + i as f64 * 0.01).map(|xs| (xs - x).hypot(f(xs) - y)).fold(f64::INFINITY, f64::min)
}

/// ISO 3888-1 centre line, written independently of the crate: lane 1 ends at run-in + 15 m, 30 m transition,
/// 25 m at 3.5 m, 25 m back.
fn iso3888_line(x: f64) -> f64 {
    let x1 = 65.0;
    match x {
        x if x <= x1 || x >= x1 + 80.0 => 0.0,
        x if x < x1 + 30.0 => 1.75 * (1.0 - (PI * (x - x1) / 30.0).cos()),
        x if x <= x1 + 55.0 => 3.5,
        x => 1.75 * (1.0 + (PI * (x - x1 - 55.0) / 25.0).cos()),
    }
}

#[test]
fn follower_stays_on_the_iso3888_lane_change() {
    let (m, base) = maneuver::load("iso3888_lane_change").unwrap();
    let mut d = m.driver(&info(), &base).unwrap();
    let track = drive(d.as_mut(), m.initial_speed, m.duration);
    let worst = track.iter().map(|&(_, x, y, _)| dist_to_curve(&iso3888_line, x, y)).fold(0.0, f64::max);
    eprintln!("lane change: max lateral error {worst} m");
    assert!(worst < 0.2, "max lateral error {worst} m");
    assert!(track.last().unwrap().1 > 200.0, "course not completed");
}

/// Linear single-track model (m 1500 kg, Izz 2400 kg m^2, a 1.15 m, b 1.5 m, cornering stiffness 110 / 130 kN/rad
/// per axle, 20 ms steering lag) at constant speed; returns (x, y) every step.
fn single_track(driver: &mut dyn Driver, v: f64, duration: f64) -> Vec<(f64, f64)> {
    let (m, iz, a, b, cf, cr, dt) = (1500.0, 2400.0, 1.15, 1.5, 110e3, 130e3, 1e-3);
    let (mut x, mut y, mut yaw, mut vy, mut r, mut sw, mut ay) = (0.0f64, 0.0f64, 0.0f64, 0.0, 0.0, 0.0, 0.0);
    let mut out = Vec::new();
    for k in 0..(duration / dt) as usize {
        let view = VehicleView { t: k as f64 * dt, x, y, yaw, vx: v, vy, yaw_rate: r, ax: 0.0, ay, sw_angle: sw };
        sw += (driver.command(&view).steer - sw) * dt / 0.02;
        let delta = sw / RATIO;
        let (fyf, fyr) = (cf * (delta - (vy + a * r) / v), -cr * (vy - b * r) / v);
        ay = (fyf + fyr) / m;
        x += (v * yaw.cos() - vy * yaw.sin()) * dt;
        y += (v * yaw.sin() + vy * yaw.cos()) * dt;
        yaw += r * dt;
        vy += (ay - v * r) * dt;
        r += (a * fyf - b * fyr) / iz * dt;
        out.push((x, y));
    }
    out
}

#[test]
fn follower_drives_a_single_track_model_through_the_lane_change() {
    let (m, base) = maneuver::load("iso3888_lane_change").unwrap();
    let mut d = m.driver(&info(), &base).unwrap();
    let track = single_track(d.as_mut(), m.initial_speed, m.duration);
    let worst = track.iter().map(|&(x, y)| dist_to_curve(&iso3888_line, x, y)).fold(0.0, f64::max);
    eprintln!("single track, lane change: max lateral error {worst} m");
    assert!(worst < 0.25, "max lateral error {worst} m");
}

#[test]
fn torque_mode_follower_on_the_circle() {
    // steering wheel J = 0.04 kg m^2, damping 0.5 Nm s/rad, aligning stiffness 20 Nm/rad (at the SW)
    let toml = "name = \"t\"\nduration = 30.0\ninitial_speed = 15.0\nsteering_mode = \"torque\"\n\
                [steering]\nkind = \"path\"\ncircle = { radius = 60.0 }\n";
    let m = Maneuver::from_toml(toml, "inline").unwrap();
    let mut d = m.driver(&info(), Path::new(".")).unwrap();
    let (dt, v) = (1e-3, 15.0);
    let (mut x, mut y, mut yaw, mut sw, mut sw_rate) = (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut worst: f64 = 0.0;
    for k in 0..30000 {
        let yaw_rate = v * (sw / RATIO).tan() / L;
        let view = VehicleView { t: k as f64 * dt, x, y, yaw, vx: v, yaw_rate, sw_angle: sw, ..Default::default() };
        let torque = d.command(&view).steer;
        sw_rate += (torque - 0.5 * sw_rate - 20.0 * sw) / 0.04 * dt;
        sw += sw_rate * dt;
        x += v * yaw.cos() * dt;
        y += v * yaw.sin() * dt;
        yaw += yaw_rate * dt;
        if k > 5000 {
            worst = worst.max(((x * x + (y - 60.0).powi(2)).sqrt() - 60.0).abs());
        }
    }
    assert!(worst < 0.2, "max radial error {worst} m");
}

#[test]
fn follower_stays_on_the_gbt6323_slalom() {
    let (m, base) = maneuver::load("gbt6323_slalom").unwrap();
    let mut d = m.driver(&info(), &base).unwrap();
    let track = drive(d.as_mut(), m.initial_speed, m.duration);
    // cones at x = 50 + 30/sqrt(2) + 30 k: the path passes at |y| = 1.25 m, alternating sides
    for k in 0..10 {
        let xc = 50.0 + 30.0 / 2f64.sqrt() + 30.0 * k as f64;
        let p = track.iter().min_by(|a, b| (a.1 - xc).abs().total_cmp(&(b.1 - xc).abs())).unwrap();
        let want = if k % 2 == 0 { 1.25 } else { -1.25 };
        assert!((p.2 - want).abs() < 0.2, "cone {k}: y = {} m, want {want}", p.2);
    }
}

#[test]
fn follower_on_the_chrono_lane_change_file() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/paths/ISO_double_lane_change.txt");
    if !file.exists() {
        eprintln!("skipped: {} not found", file.display());
        return;
    }
    let toml = format!("name = \"chrono_dlc\"\nduration = 14.0\ninitial_speed = 12.0\n[steering]\nkind = \"path\"\nfile = \"{}\"\n", file.display());
    let m = Maneuver::from_toml(&toml, "inline").unwrap();
    let mut d = m.driver(&info(), Path::new(".")).unwrap();
    let track = drive(d.as_mut(), m.initial_speed, m.duration);
    // the file's path starts at (-125, -125) heading +x; anchored at the start: y offset 4 m from x = 102..115.5
    let mid = track.iter().find(|p| p.1 > 125.0 - 5.0).unwrap();
    assert!((mid.2 - 4.0).abs() < 0.2, "y on the offset lane {} m", mid.2);
    let end = track.last().unwrap();
    assert!(end.1 > 160.0 && end.2.abs() < 0.2, "end {end:?}");
}

fn speed_of(toml: &str, v0: f64) -> Vec<(f64, f64, f64, f64)> {
    let m = Maneuver::from_toml(toml, "inline").unwrap();
    let mut d = m.driver(&info(), Path::new(".")).unwrap();
    drive(d.as_mut(), v0, m.duration)
}

#[test]
fn speed_hold_and_reach() {
    let hold = "name = \"h\"\nduration = 30.0\ninitial_speed = 22.2222\n[speed]\nkind = \"hold\"\n";
    let tr = speed_of(hold, 22.2222);
    let worst = tr.iter().map(|p| (p.3 - 22.2222).abs()).fold(0.0, f64::max);
    eprintln!("hold: max error {worst} m/s");
    assert!(worst < 0.3, "hold error {worst}");
    // start 5 m/s slow: reaches the target, then stays within 0.3 m/s
    let tr = speed_of(hold, 17.2222);
    let k = tr.iter().position(|p| p.3 >= 22.2222 - 0.05).expect("target reached");
    assert!(tr[k].0 < 6.0, "reached only at {} s", tr[k].0);
    let worst = tr[k..].iter().map(|p| (p.3 - 22.2222).abs()).fold(0.0, f64::max);
    eprintln!("reach: max error after reaching {worst} m/s at {} s", tr[k].0);
    assert!(worst < 0.3, "error after reaching {worst}");
}

#[test]
fn speed_ramp_tracks() {
    let ramp = "name = \"r\"\nduration = 30.0\ninitial_speed = 10.0\n[speed]\nkind = \"ramp\"\nto = 25.0\nrate = 1.0\nt_start = 1.0\n";
    let tr = speed_of(ramp, 10.0);
    for p in &tr {
        let target = (10.0 + (p.0 - 1.0).max(0.0)).min(25.0);
        assert!((p.3 - target).abs() < 0.3, "t = {}: v = {}, target {target}", p.0, p.3);
    }
    let over = "name = \"r\"\nduration = 20.0\ninitial_speed = 20.0\n[speed]\nkind = \"ramp\"\nto = 10.0\nover = 10.0\n";
    let tr = speed_of(over, 20.0);
    assert!((tr.last().unwrap().3 - 10.0).abs() < 0.3);
}

#[test]
fn braking_reaches_target_deceleration_and_holds() {
    let (m, base) = maneuver::load("braking").unwrap();
    let mut d = m.driver(&info(), &base).unwrap();
    let tr = drive(d.as_mut(), m.initial_speed, m.duration);
    let at = |t: f64| tr.iter().find(|p| p.0 >= t).unwrap().3;
    let decel = (at(1.5) - at(3.5)) / 2.0;
    assert!((decel - 8.0).abs() < 0.3, "deceleration {decel}");
    assert!(tr.last().unwrap().3 == 0.0, "not stopped");
    let x_stop = tr.last().unwrap().1;
    let expected = 27.7778 + 27.7778f64.powi(2) / 16.0; // 1 s at speed, then ~v^2/(2a) (+ ramp)
    assert!((x_stop - expected).abs() < 3.0, "stop at {x_stop} m, expected about {expected}");
}

fn err_of(text: &str) -> String {
    let dir = std::env::temp_dir().join(format!("wl_man_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.toml");
    std::fs::write(&f, text).unwrap();
    let e = maneuver::load(f.to_str().unwrap()).map(|_| ()).expect_err("must fail").to_string();
    assert!(e.contains("bad.toml"), "error does not name the file: {e}");
    e
}

#[test]
fn bad_files_name_the_field() {
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\nspeeed = 3\n");
    assert!(e.contains("speeed"), "{e}");
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\n[steering]\nkind = \"step\"\nangel = 0.1\n");
    assert!(e.contains("angel"), "{e}");
    let e = err_of("name = \"x\"\ninitial_speed = 1.0\n");
    assert!(e.contains("duration"), "{e}");
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = -3.0\n");
    assert!(e.contains("initial_speed"), "{e}");
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\n[speed]\nkind = \"ramp\"\nto = 3.0\n");
    assert!(e.contains("speed") && e.contains("rate"), "{e}");
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\n[steering]\nkind = \"path\"\ncircle = { radius = -5.0 }\n");
    assert!(e.contains("steering.circle.radius"), "{e}");
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\n[steering]\nkind = \"warp\"\n");
    assert!(e.contains("warp"), "{e}");
    let e = err_of("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\n[metrics]\nkind = \"iso4138\"\nfit_range = [3.0, 1.0]\n");
    assert!(e.contains("metrics.fit_range"), "{e}");
    let e = maneuver::load("no_such_manoeuvre").map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("no_such_manoeuvre") && e.contains("iso7401_step"), "{e}");
}

#[test]
fn missing_table_file_names_it() {
    let m = Maneuver::from_toml("name = \"x\"\nduration = 1.0\ninitial_speed = 1.0\n[steering]\nkind = \"table\"\nfile = \"nope.csv\"\n", "inline").unwrap();
    let e = m.driver(&info(), Path::new("/tmp")).map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("nope.csv"), "{e}");
}
