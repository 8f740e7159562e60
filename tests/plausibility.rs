//! The plausibility guard of `simulate` (src/sim/plausibility.rs): a car its tyres cannot carry is refused
//! before it runs, with the load the lever rule gives; a run that breaks down stops with the quantity, the time and
//! the cause; where the cause is the step, the step it advises runs.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, wheelload, Scratch};
use std::path::Path;

fn scratch(name: &str) -> Scratch {
    scratch_in("plausibility", name)
}

/// `simulate` of `maneuver` with `--set`s; returns (exit ok, stderr, output exists).
fn simulate(dir: &Path, maneuver: &str, sets: &[&str]) -> (bool, String, bool) {
    let out = dir.join("out.csv");
    let _ = std::fs::remove_file(&out);
    let mut cmd = wheelload();
    cmd.args(["simulate", "--quiet", "--maneuver", maneuver, "--out"]).arg(&out);
    for s in sets {
        cmd.args(["--set", s]);
    }
    let o = cmd.output().unwrap();
    (o.status.success(), String::from_utf8_lossy(&o.stderr).into_owned(), out.exists())
}

/// The built-in random road shortened to `duration` s, as a manoeuvre file.
fn short_random_road(dir: &Path, duration: f64) -> String {
    let o = wheelload().args(["maneuvers", "iso8608_road"]).output().unwrap();
    let mut m: toml::Table = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
    m.insert("duration".into(), toml::Value::Float(duration));
    let f = dir.join("short_road.toml");
    std::fs::write(&f, toml::to_string(&m).unwrap()).unwrap();
    f.to_str().unwrap().to_string()
}

/// The built-in random road without its lane-keeping driver (the car on its own, as a user without a path has it).
fn random_road_without_steering(dir: &Path) -> String {
    let o = wheelload().args(["maneuvers", "iso8608_road"]).output().unwrap();
    let mut m: toml::Table = toml::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap();
    m.insert("steering".into(), toml::Value::Table(toml::toml! { kind = "none" }));
    let f = dir.join("no_steering.toml");
    std::fs::write(&f, toml::to_string(&m).unwrap()).unwrap();
    f.to_str().unwrap().to_string()
}

/// The step the error advises (`solver.step = … s keeps …`).
fn advised_step(err: &str) -> f64 {
    let after = err.rsplit("solver.step = ").next().filter(|_| err.contains("keeps")).unwrap_or_else(|| panic!("no advised step in: {err}"));
    after.split(' ').next().unwrap().parse().unwrap()
}

fn default_param(key: &str) -> f64 {
    let o = wheelload().arg("params").output().unwrap();
    let mut v: &toml::Value = &toml::from_str::<toml::Value>(&String::from_utf8(o.stdout).unwrap()).unwrap();
    for part in key.split('.') {
        v = &v[part];
    }
    v.as_float().unwrap()
}

#[test]
fn a_car_the_tyres_cannot_carry_is_refused_with_its_lever_rule_load() {
    let dir = scratch("mass");
    let (ok, err, exists) = simulate(&dir, "ride_bump", &["body.mass=50000"]);
    assert!(!ok && !exists, "{err}");
    assert!(err.contains("body.mass") && err.contains("wheel FL"), "{err}");
    // Front-left static load: the sprung share by the lever rule, half per side, plus the unsprung weight.
    let (l, a, unsprung) = (default_param("body.wheelbase"), default_param("body.cg_to_front_axle"), default_param("axle.front.unsprung_mass"));
    let expected_kn = (50000.0 * 9.81 * (l - a) / l * 0.5 + unsprung * 9.81) / 1e3;
    assert!(err.contains(&format!("{expected_kn:.1} kN")), "expected {expected_kn:.1} kN in: {err}");
}

/// The time of the breach an error names.
fn breach_time(err: &str) -> f64 {
    err.split(" at t = ").nth(1).unwrap_or_else(|| panic!("no time in: {err}")).split(' ').next().unwrap().parse().unwrap()
}

/// Height excursion (largest distance from the first sample, m) and RMS about the mean of `body.z` in `csv`.
fn body_height_excursion_and_rms(csv: &Path) -> (f64, f64) {
    let z = wheelload::sim::record::Record::read_csv(csv).unwrap().channel("body.z").unwrap();
    let mean = z.iter().sum::<f64>() / z.len() as f64;
    let rms = (z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / z.len() as f64).sqrt();
    (z.iter().map(|v| (v - z[0]).abs()).fold(0.0, f64::max), rms)
}

#[test]
fn stiff_springs_are_a_car_hopping_on_its_tyres_not_a_numerical_blow_up() {
    // Springs of 1e7 N/m lock the suspension: the car bounces on its tyres alone (ride mode about 4 Hz with only
    // the tyres' damping) and on a class C road at 80 km/h its wheels leave the ground. That is physics the guard
    // must let run: the wheel-hop mode (ω² ≈ 1e7 / 40 kg, h_max = √3 / ω = 3.5 ms) is stable at the default
    // 2.5 ms step, so the motion stays bounded and a quarter of the step gives the same hop.
    let dir = scratch("springs");
    let road = random_road_without_steering(&dir);
    let sets = ["axle.front.spring.rate=1e7", "axle.rear.spring.rate=1e7"];
    let (ok, err, exists) = simulate(&dir, &road, &sets);
    assert!(ok && exists, "{err}");
    let (excursion, rms) = body_height_excursion_and_rms(&dir.join("out.csv"));
    let quarter = format!("solver.step={}", default_param("solver.step") / 4.0);
    let (ok, err, _) = simulate(&dir, &road, &[sets[0], sets[1], &quarter]);
    assert!(ok, "{err}");
    let (excursion_fine, rms_fine) = body_height_excursion_and_rms(&dir.join("out.csv"));
    println!("body height: excursion {excursion:.3} m, RMS {rms:.4} m at the default step; {excursion_fine:.3} m, {rms_fine:.4} m at a quarter of it");
    // Bounded: the hop is centimetres, where a numerical energy gain throws the body metres.
    assert!(excursion < 0.3 && excursion_fine < 0.3, "body height excursion {excursion} m, {excursion_fine} m");
    // The hop is chaotic (the wheels leave the ground), so sample by sample the runs part; their statistics agree.
    assert!((rms / rms_fine).ln().abs() < 1.5f64.ln(), "body height RMS {rms} m at the default step, {rms_fine} m at a quarter of it");
}

#[test]
fn stiff_strut_friction_is_named_a_step_too_large_and_the_advised_step_runs_past_the_breach() {
    let dir = scratch("friction");
    let road = short_random_road(&dir, 1.0);
    let sets = ["effects.strut_friction.enabled=true", "effects.strut_friction.lugre.coulomb=1e5", "effects.strut_friction.lugre.stiction=1e5"];
    let (ok, err, exists) = simulate(&dir, &road, &sets);
    assert!(!ok && !exists, "{err}");
    assert!(err.contains("is too large for the stiffest mode") && err.contains("amplifies it"), "{err}");
    let t_breach = breach_time(&err);
    assert!(t_breach < 1.0, "{err}");
    // Pre-sliding stiffness σ0 = Fs / presliding = 5e8 N/m on a wheel of tens of kg: ω ≈ 3500 1/s, so RK3's
    // imaginary-axis bound √3 needs h < 0.5 ms.
    let h = advised_step(&err);
    assert!(h < 5e-4, "{err}");
    let step = format!("solver.step={h}");
    let (ok, err, exists) = simulate(&dir, &road, &[sets[0], sets[1], sets[2], &step]);
    assert!(ok && exists, "the advised step {h} s does not run past t = {t_breach} s: {err}");
}

#[test]
fn a_negative_stiffness_is_named_a_growth_at_every_step() {
    let dir = scratch("cubic");
    let (ok, err, exists) = simulate(&dir, "iso8608_road", &["axle.front.spring.cubic=-1e9"]);
    assert!(!ok && !exists, "{err}");
    assert!(err.contains("grows at") && err.contains("at every step tried") && err.contains("negative stiffness"), "{err}");
}

/// A case the guard's thresholds were not set on: anti-roll bars of 1e7 N/m lock each axle's wheels together, so
/// the unsprung masses' anti-phase mode has ω² = 2 k_arb / m_u (tyre and damper neglected): 790 1/s at the rear
/// (32 kg), beyond RK3's imaginary-axis bound √3 / h at the default 2.5 ms step (h_max = 2.2 ms).
#[test]
fn locked_anti_roll_bars_are_named_a_step_too_large_and_the_advised_step_runs() {
    let dir = scratch("anti_roll_bars");
    let road = short_random_road(&dir, 2.0);
    let sets = ["axle.front.anti_roll_bar_rate=1e7", "axle.rear.anti_roll_bar_rate=1e7"];
    let (ok, err, exists) = simulate(&dir, &road, &sets);
    assert!(!ok && !exists, "{err}");
    assert!(err.contains("is too large for the stiffest mode"), "{err}");
    let omega = (2.0 * 1e7 / default_param("axle.rear.unsprung_mass")).sqrt();
    let h_max = 3f64.sqrt() / omega;
    assert!(default_param("solver.step") > h_max, "the case no longer exceeds the bound");
    let h = advised_step(&err);
    assert!(h <= 0.5 * h_max && h > h_max / 8.0, "advised {h} s for a mode whose bound is {h_max:.5} s: {err}");
    let step = format!("solver.step={h}");
    let (ok, err, exists) = simulate(&dir, &road, &[sets[0], sets[1], &step]);
    assert!(ok && exists, "the advised step {h} s does not run: {err}");
}
