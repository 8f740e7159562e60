//! The plausibility guard of `simulate` (src/sim/plausibility.rs): a car its tyres cannot carry is refused
//! before it runs, with the load the lever rule gives; a run that breaks down stops with the quantity, the time and
//! the cause; where the cause is the step, the step it advises runs.

mod common_cli;
use common_cli::{scratch_in, wheelload};
use std::path::{Path, PathBuf};

fn scratch(name: &str) -> PathBuf {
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

#[test]
fn stiff_springs_are_named_a_step_near_its_limit_and_the_advised_step_gets_further() {
    // Springs of 1e7 N/m lock the suspension: the car bounces on its tyres alone (ride mode about 4 Hz with only
    // the tyres' damping) and on a class C road it leaves the ground at any step; at the default step it also
    // gains energy from the numbers (the body rises tens of metres without the guard).
    let dir = scratch("springs");
    let road = random_road_without_steering(&dir);
    let sets = ["axle.front.spring.rate=1e7", "axle.rear.spring.rate=1e7"];
    let (ok, err, exists) = simulate(&dir, &road, &sets);
    assert!(!ok && !exists, "{err}");
    assert!(err.contains("within a factor 2 of the stiffest mode's stability limit"), "{err}");
    let (h, t) = (advised_step(&err), breach_time(&err));
    assert!(h < 0.0025, "{err}");
    let step = format!("solver.step={h}");
    let (ok, err, _) = simulate(&dir, &road, &[sets[0], sets[1], &step]);
    assert!(ok || (breach_time(&err) > t && err.contains("the step is not the cause")), "the advised step {h} s ends before t = {t} s: {err}");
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
