//! A vehicle test measured with the sensors real tests use: an ISO 7401 step steer whose lateral acceleration
//! comes from a body-fixed, uncorrected accelerometer 0.4 m ahead of and 0.3 m above the CG. The record is made
//! here: the truth (yaw inertia 5 % higher, steer gain 3 % lower than the vehicle file, nothing hidden) runs
//! through the manoeuvre, and this file turns its CG motion into the sensor's reading from the rigid-body
//! equations in scalar form (its own central differences for the angular accelerations), then adds 1 % white
//! noise and a slow drift of 0.5 % of each channel's range. Declared in the experiment, the sensor leaves no
//! missing effect; ignored, the comparison sees the sensor's own kinematics and gravity's share as model error.
//! The same generator with the CG's acceleration (no sensor) is the drift control; with the FL wheel load read
//! by a transducer turning with the rim (the record carries the wheel angle), the rotating-frame case.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use wheelload::analysis::diagnose::{diagnose, report, Diagnosis};
use wheelload::analysis::experiment;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

const G: f64 = 9.80665;
const POSITION: [f64; 3] = [0.4, 0.0, 0.3];
const DRIVE: [&str; 3] = ["driver.sw_angle", "driver.drive_torque", "driver.brake_torque"];
const COMPARED: [&str; 4] = ["body.yaw_rate", "body.ay", "steer.sw_torque", "wheel.FL.Fz"];

fn normal(rng: &mut impl Rng) -> f64 {
    let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
    (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
}

/// Central difference (one-sided at the ends).
fn derivative(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    (0..n).map(|k| (x[(k + 1).min(n - 1)] - x[k.saturating_sub(1)]) / (dt * ((k + 1).min(n - 1) - k.saturating_sub(1)) as f64)).collect()
}

/// The lateral reading of a body-fixed accelerometer at r = (x, y, z) from the CG: a_y + (ω̇ × r)_y +
/// (ω × (ω × r))_y + g sin φ cos θ (specific force; the car's z axis up, φ > 0 right side down).
fn accelerometer_y(ch: &dyn Fn(&str) -> Vec<f64>, dt: f64) -> Vec<f64> {
    let (ay, p, q, r) = (ch("body.ay"), ch("body.roll_rate"), ch("body.pitch_rate"), ch("body.yaw_rate"));
    let (roll, pitch) = (ch("body.roll"), ch("body.pitch"));
    let (pd, rd) = (derivative(&p, dt), derivative(&r, dt));
    let [x, y, z] = POSITION;
    (0..ay.len())
        .map(|k| {
            let euler = rd[k] * x - pd[k] * z;
            let centripetal = q[k] * (p[k] * x + q[k] * y + r[k] * z) - y * (p[k] * p[k] + q[k] * q[k] + r[k] * r[k]);
            ay[k] + euler + centripetal + G * roll[k].sin() * pitch[k].cos()
        })
        .collect()
}

/// How the lateral acceleration was measured and what the experiment says of it.
#[derive(Clone, Copy, PartialEq)]
enum Ay {
    /// The CG's kinematic acceleration (as the model writes it), nothing declared.
    AtCg,
    /// The offset body-fixed accelerometer, declared or not.
    Accelerometer { declared: bool },
    /// The same accelerometer, declared, reading (1 + gain) times its signal, with `estimate_gain` or not.
    Miscalibrated { gain: f64, estimated: bool },
}

/// How the FL wheel's vertical load was measured: in the carrier frame (as the model writes it) or by a
/// transducer turning with the rim, read with the wheel angle channel `wft.FL.angle`, declared or not.
#[derive(Clone, Copy, PartialEq)]
enum Fz {
    Carrier,
    Rotating { declared: bool },
}

/// The rim's angle (rad, + rolling forward): the speed over a 0.31 m rolling radius, integrated.
fn wheel_angle(vx: &[f64], dt: f64) -> Vec<f64> {
    let mut theta = 0.0;
    vx.iter()
        .map(|v| {
            let now = theta;
            theta += v / 0.31 * dt;
            now
        })
        .collect()
}

/// Writes the record and its experiment; returns the experiment file.
fn write(dir: &Path, ay: Ay, fz: Fz, seed: u64) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let mut truth = Vehicle::default_car();
    let (izz, gain) = (truth.params.body.izz, truth.params.steering.steer_gain);
    truth.set_value("body.izz", izz * 1.05).unwrap();
    truth.set_value("steering.steer_gain", gain * 0.97).unwrap();
    let (m, mdir) = maneuver::load("iso7401_step").unwrap();
    let dt = 0.005;
    let rec = run(&truth, &m, &mdir, &RunOptions { sample_rate: Some(1.0 / dt), progress: false }).unwrap();
    let ch = |n: &str| rec.channel(n).unwrap_or_else(|| panic!("no {n}"));
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut cols: Vec<Vec<f64>> = DRIVE.iter().map(|n| ch(n)).collect();
    for n in COMPARED {
        let theta = wheel_angle(&ch("body.vx"), dt);
        let mut c = match n {
            "body.ay" => match ay {
                Ay::AtCg => ch(n),
                Ay::Accelerometer { .. } => accelerometer_y(&ch, dt),
                Ay::Miscalibrated { gain, .. } => accelerometer_y(&ch, dt).iter().map(|a| a * (1.0 + gain)).collect(),
            },
            // The rim's axes turned by θ about the spin axis: F′z = Fx sin θ + Fz cos θ.
            "wheel.FL.Fz" if fz != Fz::Carrier => {
                let (fx, fz) = (ch("wheel.FL.Fx"), ch("wheel.FL.Fz"));
                (0..fz.len()).map(|k| fx[k] * theta[k].sin() + fz[k] * theta[k].cos()).collect()
            }
            _ => ch(n),
        };
        let range = c.iter().cloned().fold(f64::MIN, f64::max) - c.iter().cloned().fold(f64::MAX, f64::min);
        let (f, phase) = (0.5 + 0.5 * rng.random::<f64>(), 2.0 * PI * rng.random::<f64>());
        let len = c.len() as f64;
        for (k, v) in c.iter_mut().enumerate() {
            *v += 0.01 * range * normal(&mut rng) + 0.005 * range * (2.0 * PI * f * k as f64 / len + phase).sin();
        }
        cols.push(c);
    }
    cols.push(wheel_angle(&ch("body.vx"), dt));
    let names: Vec<&str> = DRIVE.iter().chain(&COMPARED).copied().chain(["wft.FL.angle"]).collect();
    let mut csv = format!("time,{}\n", names.join(","));
    for k in 0..rec.time.len() {
        csv.push_str(&format!("{}", rec.time[k]));
        for c in &cols {
            csv.push_str(&format!(",{}", c[k]));
        }
        csv.push('\n');
    }
    std::fs::write(dir.join("meas.csv"), csv).unwrap();
    let list = |v: &[&str]| v.iter().map(|s| format!("{s:?}")).collect::<Vec<_>>().join(", ");
    let mut exp =
        format!("rig = \"vehicle\"\nmaneuver = \"iso7401_step\"\nmeasurements = \"meas.csv\"\ndrive = [{}]\ncompare = [{}]\n", list(&DRIVE), list(&COMPARED));
    if fz == (Fz::Rotating { declared: true }) {
        exp.push_str("\n[sensors.\"wheel.FL.Fz\"]\nkind = \"wheel_force_transducer\"\nframe = \"rotating\"\nangle = \"wft.FL.angle\"\n");
    }
    if matches!(ay, Ay::Accelerometer { declared: true } | Ay::Miscalibrated { .. }) {
        exp.push_str(&format!(
            "\n[sensors.\"body.ay\"]\nkind = \"accelerometer\"\nposition = [{}, {}, {}]\nframe = \"body\"\n",
            POSITION[0], POSITION[1], POSITION[2]
        ));
    }
    if let Ay::Miscalibrated { estimated: true, .. } = ay {
        exp.push_str("estimate_gain = true\n");
    }
    let file = dir.join("exp.toml");
    std::fs::write(&file, exp).unwrap();
    file
}

fn diagnosed(name: &str, ay: Ay, fz: Fz, seed: u64) -> Diagnosis {
    let dir = std::env::temp_dir().join(format!("wheelload_sensor_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let e = experiment::load(&write(&dir, ay, fz, seed)).unwrap();
    let dg = diagnose(&e).unwrap();
    println!("== {name}\n{}", report(&dg));
    let _ = std::fs::remove_dir_all(&dir);
    dg
}

#[test]
fn a_step_steer_measured_by_an_offset_body_fixed_accelerometer_names_no_effect_once_the_sensor_is_declared() {
    // Seeds 71 and 72 were looked at while the diagnosis was built; 79 and 80 were not.
    for seed in [71, 72, 79, 80] {
        let dg = diagnosed(&format!("declared_{seed}"), Ay::Accelerometer { declared: true }, Fz::Carrier, seed);
        assert!(dg.winner.is_none() && dg.verdict == "no missing effect found", "{}", report(&dg));
        assert!(dg.sensors.declared.iter().any(|d| d.contains("body.ay: accelerometer at (0.400, 0.000, 0.300) m")), "{:?}", dg.sensors.declared);
    }
    // The same record with the sensor ignored: what the comparison would have said (for the validation notes).
    let ignored = diagnosed("ignored", Ay::Accelerometer { declared: false }, Fz::Carrier, 71);
    println!("ignoring the sensor: {}", ignored.verdict);
    assert_ne!(ignored.verdict, "no missing effect found", "the sensor's share is far above the noise");
}

#[test]
fn a_slow_drift_on_a_step_steer_is_not_taken_for_an_effect() {
    // Half a cycle to a cycle of drift on channels that are themselves slow steps (no drift removed there): its
    // evidence is slow only. Seeds 72 and 74 named the assist or the relaxation at a fraction of a per cent of
    // their typical amplitude before that guard; 81 and 82 are held out.
    // (Seed 82's residual then fails the input cross-correlation test at its 1 % level, Q 45.4 > 43.8, at 1.05x
    // the noise floor: the verdict says so, and names nothing.)
    for seed in [72, 74, 81, 82] {
        let dg = diagnosed(&format!("drift_{seed}"), Ay::AtCg, Fz::Carrier, seed);
        assert!(dg.winner.is_none() && !dg.verdict.starts_with("missing effect"), "{}", report(&dg));
    }
}

#[test]
fn a_sensor_declaration_that_cannot_be_is_refused_naming_it() {
    let dir = std::env::temp_dir().join(format!("wheelload_sensor_bad_{}", std::process::id()));
    let file = write(&dir, Ay::AtCg, Fz::Carrier, 1);
    let base = std::fs::read_to_string(&file).unwrap();
    for (table, expected) in [
        ("[sensors.\"body.yaw_rate\"]\nkind = \"accelerometer\"\n", "sensors.\"body.yaw_rate\": kind: an accelerometer measures body.ax, body.ay or body.az"),
        ("[sensors.\"body.ax\"]\nkind = \"accelerometer\"\n", "sensors.\"body.ax\": 'body.ax' is not a compared channel"),
        ("[sensors.\"body.ay\"]\nkind = \"accelerometer\"\ndelay_ms = 250\n", "delay_ms = 250: must be within ±100 ms"),
        ("[sensors.\"body.ay\"]\nkind = \"accelerometer\"\npositon = [0.4, 0, 0]\n", "unknown field `positon`"),
    ] {
        std::fs::write(&file, format!("{base}\n{table}")).unwrap();
        let e = experiment::load(&file).expect_err("refused");
        let message = wheelload::error::chain(&e);
        assert!(message.contains(expected), "{message}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_wheel_load_measured_in_the_rotating_rim_frame_names_no_effect_once_the_transducer_is_declared() {
    // Seeds 91 and 92 held out (the transducer was added after the accelerometer's tuning).
    for seed in [91, 92] {
        let dg = diagnosed(&format!("wft_{seed}"), Ay::AtCg, Fz::Rotating { declared: true }, seed);
        assert!(dg.winner.is_none() && dg.verdict.starts_with("no missing effect"), "{}", report(&dg));
        assert!(dg.sensors.declared.iter().any(|d| d.contains("rotating with the rim by wft.FL.angle")), "{:?}", dg.sensors.declared);
    }
    let ignored = diagnosed("wft_ignored", Ay::AtCg, Fz::Rotating { declared: false }, 91);
    println!("ignoring the transducer's rotation: {}", ignored.verdict);
    assert!(!ignored.verdict.starts_with("no missing effect"), "the turning frame is far above the noise");
}

#[test]
fn a_miscalibrated_accelerometer_declared_uncertain_has_its_gain_estimated_and_names_no_effect() {
    // The body-fixed accelerometer reading 4 % high (within a calibration's ±5 %); seeds 83 and 84 were run once
    // this test was written, nothing tuned on them.
    for seed in [83, 84] {
        let dg = diagnosed(&format!("gain_{seed}"), Ay::Miscalibrated { gain: 0.04, estimated: true }, Fz::Carrier, seed);
        let g = dg.sensors.gains.iter().find(|g| g.channel == "body.ay").unwrap_or_else(|| panic!("{}", report(&dg)));
        println!("seed {seed}: {g}; {}", dg.verdict);
        assert!(dg.winner.is_none() && dg.verdict.starts_with("no missing effect"), "{}", report(&dg));
        // σ is the noise's alone: the drift (0.5 % of the range) stays on a channel that is itself a slow step
        // (docs/diagnosis.md §6), where it cannot be told from a gain, and moves the gain by up to its size.
        assert!((g.gain_error - 0.04).abs() < 0.005 + 3.0 * g.std, "{g}");
    }
    // Not declared uncertain: what the comparison would have said (for the validation notes).
    let fixed = diagnosed("gain_fixed", Ay::Miscalibrated { gain: 0.04, estimated: false }, Fz::Carrier, 83);
    println!("gain not estimated: {}", fixed.verdict);
}
