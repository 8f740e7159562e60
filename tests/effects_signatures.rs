//! Effects: residual signatures against closed-form results, amplitude zero = switched off, stability.

#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use std::path::Path;
use wheelload::model::corner::Corner;
use wheelload::model::effects::kc_hysteresis::KcMemory;
use wheelload::sim::assembly::{Inputs, SteeringInput, VehicleModel};
use wheelload::sim::maneuver;
use wheelload::sim::rigs::suspension_bench;
use wheelload::sim::run::{run, RunOptions};

fn bench_model(sets: &[&str]) -> VehicleModel {
    VehicleModel::new(&vehicle_with(sets), SteeringInput::Angle).unwrap()
}

#[test]
fn strut_friction_loop_width_is_twice_the_coulomb_force_at_low_speed() {
    let dt = 1e-3;
    let (a, v) = (0.02, 0.002); // ±20 mm at 2 mm/s
    let z = suspension_bench::triangle(a, v, 2.0, dt);
    let on = bench_model(&["effects.strut_friction.enabled=true"]);
    let off = bench_model(&[]);
    let f_on = suspension_bench::run(&on, Corner::FL, &z, dt);
    let f_off = suspension_bench::run(&off, Corner::FL, &z, dt);
    // At z = 0 in the second cycle, going up (k1) and going down (k2).
    let period = (4.0 * a / v / dt) as usize;
    let (k1, k2) = (period, period + period / 2);
    let width = (f_on[k1] - f_off[k1]) - (f_on[k2] - f_off[k2]);
    let p = wheelload::model::vehicle::VehicleParams::default();
    let mr = p.axle.front.damper.motion_ratio;
    let lugre = &p.effects.strut_friction.lugre;
    // Sliding at v·MR = 1.9 mm/s: g(v) = Fc + (Fs − Fc) exp(−(v/vs)²), transmitted with the motion ratio.
    let vr = v * mr / lugre.stribeck_velocity;
    let g = lugre.coulomb + (lugre.stiction - lugre.coulomb) * (-vr * vr).exp();
    let expected = 2.0 * mr * g;
    println!("loop width {width:.2} N, closed form 2 MR g(v) = {expected:.2} N (2 MR Fc = {:.1} N)", 2.0 * mr * lugre.coulomb);
    assert!((width / expected - 1.0).abs() < 0.01, "{width} vs {expected}");
}

#[test]
fn bump_stop_force_only_beyond_contact() {
    let m = bench_model(&["effects.bump_stop.enabled=true"]);
    let off = bench_model(&[]);
    let p = wheelload::model::vehicle::VehicleParams::default();
    let gap = p.effects.bump_stop.stop.jounce_clearance;
    let rebound = p.effects.bump_stop.stop.rebound_clearance;
    let dt = 1e-3;
    let z = suspension_bench::triangle(0.1, 0.05, 1.0, dt);
    let f = suspension_bench::run(&m, Corner::FL, &z, dt);
    let f0 = suspension_bench::run(&off, Corner::FL, &z, dt);
    for k in 0..z.len() {
        let extra = f[k] - f0[k];
        if z[k] < gap && z[k] > -rebound {
            assert_eq!(extra, 0.0, "force inside the free travel at z = {}", z[k]);
        }
        if z[k] > gap + 0.005 {
            assert!(extra > 400.0, "no bumper force at z = {}", z[k]);
        }
        if z[k] < -rebound - 0.001 {
            assert!(extra < 0.0);
        }
    }
    // Loading above unloading at the same compression (hysteresis), by the set ratio (1+η)/(1−η).
    let eta = p.effects.bump_stop.stop.hysteresis;
    let up = (0..z.len()).find(|&k| z[k] >= gap + 0.015 && z[k + 1] > z[k]).unwrap();
    let down = (up + 1..z.len()).find(|&k| z[k] <= gap + 0.015 && z[k + 1] < z[k]).unwrap();
    let ratio = (f[up] - f0[up]) / (f[down] - f0[down]);
    let t = (0.05 / p.effects.bump_stop.stop.hysteresis_velocity).tanh();
    assert!((ratio - (1.0 + eta * t) / (1.0 - eta * t)).abs() < 0.02, "{ratio}");
}

#[test]
fn asymmetric_damper_gives_the_closed_form_mean_force_under_a_symmetric_sine() {
    let dc = 600.0;
    let m = bench_model(&["effects.damper_asymmetry.enabled=true", &format!("effects.damper_asymmetry.amplitude={dc}")]);
    let off = bench_model(&[]);
    let (amp, f) = (0.01, 2.0);
    let dt = 1e-4;
    let w = 2.0 * std::f64::consts::PI * f;
    let n = (5.0 / f / dt) as usize; // five cycles
    let z: Vec<f64> = (0..n).map(|k| amp * (w * k as f64 * dt).sin()).collect();
    let fa = suspension_bench::run(&m, Corner::FL, &z, dt);
    let fb = suspension_bench::run(&off, Corner::FL, &z, dt);
    let mean = fa.iter().zip(&fb).map(|(a, b)| a - b).sum::<f64>() / n as f64;
    let mr = wheelload::model::vehicle::VehicleParams::default().axle.front.damper.motion_ratio;
    // mean of Δc MR² max(ż, 0) over a cycle = Δc MR² A ω / π
    let expected = dc * mr * mr * amp * w / std::f64::consts::PI;
    println!("mean force {mean:.2} N, closed form {expected:.2} N");
    assert!((mean / expected - 1.0).abs() < 0.01);
}

/// The bench model with a linear front damper F = c·v (its table points on that line) and `sets`.
fn linear_damper(c: f64, sets: &[&str]) -> VehicleModel {
    let mut v = vehicle_with(sets);
    let d = &mut v.params.axle.front.damper;
    d.force = d.velocity.iter().map(|v| c * v).collect();
    VehicleModel::new(&v, SteeringInput::Angle).unwrap()
}

#[test]
fn top_mount_clearance_opens_the_damper_path_for_g_over_mr_after_each_reversal() {
    // A very stiff mount with 2 mm free play: after a stroke reversal the damper force stays zero for a wheel
    // travel of g/MR, then returns to c_d MR² ż.
    let (cd, g) = (3000.0, 0.002);
    let sets = ["effects.top_mount.enabled=true", "effects.top_mount.mount.stiffness=1e9", "effects.top_mount.mount.clearance=0.002"];
    let mount = linear_damper(cd, &sets);
    let no_damper = linear_damper(0.0, &[]);
    let mr = wheelload::model::vehicle::VehicleParams::default().axle.front.damper.motion_ratio;
    let (amp, rate, dt) = (0.02, 0.05, 1e-4);
    let z = suspension_bench::triangle(amp, rate, 2.0, dt);
    let (fa, fs) = (suspension_bench::run(&mount, Corner::FL, &z, dt), suspension_bench::run(&no_damper, Corner::FL, &z, dt));
    let damper: Vec<f64> = fa.iter().zip(&fs).map(|(a, b)| a - b).collect();
    let steady = cd * mr * mr * rate;
    // Second cycle's top reversal (travel 0 -> +A at 1/4 period): the open span until the force is back at half.
    let period = (4.0 * amp / rate / dt) as usize;
    let top = period + period / 4;
    let opened = (top..top + period / 4).find(|&k| damper[k].abs() < 0.1 * steady).unwrap();
    let back = (opened..top + period / 4).find(|&k| damper[k].abs() > 0.5 * steady).unwrap();
    let open = z[top] - z[back];
    assert!(opened - top < 10, "the gap opens at the reversal ({} samples late)", opened - top);
    println!("open over {open:.5} m of travel after the reversal (g/MR = {:.5} m); steady force {steady:.1} N", g / mr);
    assert!((open / (g / mr) - 1.0).abs() < 0.03, "open {open}");
    assert!(damper[opened + 5..back - 5].iter().all(|f| f.abs() < 1e-6 * steady));
    assert!((damper[back + 200] / -steady - 1.0).abs() < 0.01, "engaged force {}", damper[back + 200]);
}

/// Complex amplitude (phasor, e^{jωt} convention) of the ω component of `f` (whole cycles, sample k at
/// t = (k0 + k) dt).
fn phasor(f: &[f64], k0: usize, w: f64, dt: f64) -> (f64, f64) {
    let n = f.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    for (k, x) in f.iter().enumerate() {
        let (s, c) = (w * (k0 + k) as f64 * dt).sin_cos();
        re += 2.0 * x * c / n;
        im -= 2.0 * x * s / n;
    }
    (re, im)
}

#[test]
fn top_mount_gives_the_series_impedance_of_damper_and_mount() {
    // Linear damper c_d in series with a Kelvin-Voigt mount (k_t, c_t): the wheel force of the damper path under
    // z = A sin ωt is MR² Z A ω with Z = Z_d Z_t / (Z_d + Z_t), Z_d = c_d, Z_t = c_t + k_t/(jω).
    let (cd, kt, ct) = (3000.0, 1.2e6, 300.0);
    let mount = linear_damper(cd, &["effects.top_mount.enabled=true"]);
    let no_damper = linear_damper(0.0, &[]);
    let mr = wheelload::model::vehicle::VehicleParams::default().axle.front.damper.motion_ratio;
    for (f, dt, tol) in [(2.0, 1e-4, 1e-3), (20.0, 1e-4, 0.005), (40.0, 1e-4, 0.01), (20.0, 1e-3, 0.04)] {
        let w = 2.0 * std::f64::consts::PI * f;
        let per = (1.0 / f / dt).round() as usize;
        let n = 20 * per;
        let z: Vec<f64> = (0..n).map(|k| 0.005 * (w * k as f64 * dt).sin()).collect();
        let fa = suspension_bench::run(&mount, Corner::FL, &z, dt);
        let fs = suspension_bench::run(&no_damper, Corner::FL, &z, dt);
        // Steady state: the last 10 cycles, the spring path removed.
        let damper: Vec<f64> = fa.iter().zip(&fs).map(|(a, b)| a - b).skip(n - 10 * per).collect();
        let (re, im) = phasor(&damper, n - 10 * per, w, dt);
        // Closed form.
        let (zt_re, zt_im) = (ct, -kt / w);
        let (num_re, num_im) = (cd * zt_re, cd * zt_im);
        let (den_re, den_im) = (cd + zt_re, zt_im);
        let d2 = den_re * den_re + den_im * den_im;
        let (z_re, z_im) = ((num_re * den_re + num_im * den_im) / d2, (num_im * den_re - num_re * den_im) / d2);
        let g = mr * mr * 0.005 * w;
        let (ex_re, ex_im) = (g * z_re, g * z_im);
        let err = ((re - ex_re).powi(2) + (im - ex_im).powi(2)).sqrt() / (ex_re * ex_re + ex_im * ex_im).sqrt();
        let rigid = g * cd;
        println!(
            "{f} Hz, dt {dt}: |F| {:.1} N (closed form {:.1}, rigid mount {rigid:.1}), phase {:.4} rad ({:.4}); error {err:.2e}",
            (re * re + im * im).sqrt(),
            (ex_re * ex_re + ex_im * ex_im).sqrt(),
            im.atan2(re),
            ex_im.atan2(ex_re)
        );
        assert!(err < tol, "{f} Hz at dt {dt}: relative phasor error {err:.3e}");
    }
}

#[test]
fn steering_assist_lowers_the_steering_torque_by_the_boost_ratio() {
    let speed = 80.0 / 3.6;
    let steady = |sets: &[&str]| {
        let v = vehicle_with(sets);
        let mut sim = flat_sim(&v, speed);
        let inp = Inputs { steer: 0.3, drive_torque: 200.0, ..Default::default() };
        hold(&mut sim, &inp, 6.0);
        let s = Snapshot::take(&mut sim, &inp);
        (s.get("steer.sw_torque"), s.get("steer.assist_torque"), s.get("steer.rack_force"), s.get("body.vx"))
    };
    let (t0, _, f0, _) = steady(&[]);
    let (t1, ta, f1, v1) = steady(&["effects.steering_assist.enabled=true", "effects.steering_assist.eps.dead_band=0"]);
    let p = wheelload::model::vehicle::VehicleParams::default();
    let e = &p.effects.steering_assist.eps;
    let g = e.gain_high_speed + (e.gain_parking - e.gain_high_speed) / (1.0 + (v1 / e.half_gain_speed).powi(2));
    let boost = g * e.boost_gain;
    // Without dead band the driver carries 1/(1 + G k) of the rack load; normalise by the rack forces, which
    // differ a little because the assisted car steers a little more at the same steering-wheel angle.
    let ratio = (t1 / f1) / (t0 / f0);
    println!("SW torque {t0:.3} -> {t1:.3} N.m at rack forces {f0:.0}, {f1:.0} N; per unit rack force {ratio:.4}, boost curve {:.4}", 1.0 / (1.0 + boost));
    // Rack equilibrium in steady state: torsion bar + assist carry the tyres' rack force.
    assert!(((t1 + ta) + f1 * p.steering.pinion_radius).abs() < 1e-3 * t0.abs());
    assert!((ta / t1 / boost - 1.0).abs() < 1e-3, "assist/torsion bar {} vs G k {boost}", ta / t1);
    assert!((ratio * (1.0 + boost) - 1.0).abs() < 1e-3);
}

#[test]
fn hydraulic_assist_carries_the_rack_force_by_its_valve_curve() {
    // HPS variant: in steady cornering the assist is A_p Δp(|T_tb|) r_p with Δp from the valve curve, and the
    // torsion bar and the assist together carry the tyres' rack force.
    let v = vehicle_with(&["effects.steering_assist.enabled=true", "effects.steering_assist.eps.hydraulic=true"]);
    let mut sim = flat_sim(&v, 80.0 / 3.6);
    let inp = Inputs { steer: 0.3, drive_torque: 200.0, ..Default::default() };
    hold(&mut sim, &inp, 6.0);
    let s = Snapshot::take(&mut sim, &inp);
    let (t, ta, f) = (s.get("steer.sw_torque"), s.get("steer.assist_torque"), s.get("steer.rack_force"));
    let p = &v.params;
    let e = &p.effects.steering_assist.eps;
    let (x, y) = (&e.valve_torque, &e.valve_pressure);
    let i = x.iter().position(|&xi| xi > t.abs()).expect("inside the valve curve");
    let dp = y[i - 1] + (y[i] - y[i - 1]) * (t.abs() - x[i - 1]) / (x[i] - x[i - 1]);
    let expected = t.signum() * e.piston_area * dp * p.steering.pinion_radius;
    println!("torsion bar {t:.3} N.m, assist {ta:.3} N.m (valve curve {expected:.3}), rack force {f:.0} N");
    assert!((ta / expected - 1.0).abs() < 1e-3, "assist {ta} vs valve curve {expected}");
    assert!(((t + ta) + f * p.steering.pinion_radius).abs() < 1e-3 * (t.abs() + ta.abs()));
    // A valve curve that falls (its third point, 1-based as FMI arrays) is refused with a message naming it.
    let bad = vehicle_with(&[
        "effects.steering_assist.enabled=true",
        "effects.steering_assist.eps.hydraulic=true",
        "effects.steering_assist.eps.valve_pressure[3]=1e5",
    ]);
    let err = wheelload::sim::assembly::VehicleModel::new(&bad, wheelload::sim::assembly::SteeringInput::Angle).err().expect("refused");
    let falls = wheelload::params::RelationError::Falls {
        key: "effects.steering_assist.eps.valve_pressure".into(),
        along: "effects.steering_assist.eps.valve_torque".into(),
    };
    assert!(matches!(&err, wheelload::sim::error::SimError::Relation(e) if *e == falls), "{err}");
}

#[test]
fn steering_freeplay_gives_a_dead_band_of_its_width_then_the_series_stiffness() {
    // Steering rig, slow triangle of the steering-wheel angle against a rack spring k_r: quasi-statically
    // T = 0 for |θ| ≤ b/2 − b/8, beyond b/2 + b/8 T = K_s (θ − b/2) with K_s = k_tb K/(k_tb + K), K = r_p² k_r
    // (the flanks take up in between, `SteeringParams::torsion_bar_torque`).
    use wheelload::sim::rigs::{steering_rig, suspension_bench};
    let b = 0.02;
    let v = vehicle_with(&["effects.steering_freeplay.enabled=true", &format!("effects.steering_freeplay.amplitude={b}")]);
    let p = &v.params.steering;
    let (k_r, dt) = (2.0e5, 1e-3);
    let theta = suspension_bench::triangle(0.1, 0.01, 1.0, dt);
    let out = steering_rig::run(&v, &theta, &[], k_r, 0.0, dt).unwrap();
    let big_k = p.pinion_radius * p.pinion_radius * k_r;
    let ks = p.torsion_bar_rate * big_k / (p.torsion_bar_rate + big_k);
    // The first rise (0 → 0.1 rad): inside the band no torque, beyond it the line.
    let rise = (0.1 / 0.01 / dt) as usize;
    // Inside the band the rack stays at rest: exactly no torque. Beyond it a line of slope K_s through b/2; the
    // take-up excites the rack's 17 Hz mode (effective mass with the kingpin inertias ~150 kg, ζ ≈ 0.02), which
    // a least-squares line over the engaged part averages out.
    let engaged: Vec<(f64, f64)> = (1..rise).map(|k| (theta[k], out.sw_torque[k])).filter(|(th, _)| *th > 0.5 * b + 0.01).collect();
    assert!((1..rise).filter(|&k| theta[k] < 0.375 * b).all(|k| out.sw_torque[k] == 0.0));
    let n = engaged.len() as f64;
    let (mx, my) = (engaged.iter().map(|e| e.0).sum::<f64>() / n, engaged.iter().map(|e| e.1).sum::<f64>() / n);
    let slope = engaged.iter().map(|(x, y)| (x - mx) * (y - my)).sum::<f64>() / engaged.iter().map(|(x, _)| (x - mx).powi(2)).sum::<f64>();
    let intercept = mx - my / slope;
    println!("slope {slope:.4} N.m/rad (closed form {ks:.4}), band edge {intercept:.5} rad (b/2 = {})", 0.5 * b);
    assert!((slope / ks - 1.0).abs() < 0.01 && (intercept / (0.5 * b) - 1.0).abs() < 0.02);
    // The same rig without the freeplay: no band.
    let off = steering_rig::run(&vehicle_with(&[]), &theta, &[], k_r, 0.0, dt).unwrap();
    let k = (0.3 * b / 0.01 / dt) as usize;
    assert!(off.sw_torque[k] > 0.9 * ks * theta[k] && out.sw_torque[k] == 0.0);
}

fn all_effects_on() -> Vec<String> {
    wheelload::model::effects::CATALOGUE.iter().map(|e| format!("effects.{}.enabled=true", e.name)).collect()
}

#[test]
fn amplitude_zero_is_exactly_the_model_without_the_effect() {
    let opt = RunOptions { sample_rate: Some(200.0), progress: false };
    // The suspension effects on the ride bump, the tyre and steering ones on the step steer.
    for (e, man) in [
        ("strut_friction", "ride_bump"),
        ("bump_stop", "ride_bump"),
        ("damper_asymmetry", "ride_bump"),
        ("top_mount", "ride_bump"),
        ("tire_relaxation", "iso7401_step"),
        ("kingpin_friction", "iso7401_step"),
        ("steering_assist", "iso7401_step"),
        ("steering_freeplay", "iso7401_step"),
        ("rack_friction", "iso7401_step"),
        ("kc_hysteresis", "ride_bump"),
        ("carcass", "study_cleat"),
        ("force_transfer", "braking"),
        ("carcass_hysteresis", "study_cleat"),
    ] {
        let (m, base) = maneuver::load(man).unwrap();
        // The carcass hysteresis acts only on the ring carcass.
        let needs = if e == "carcass_hysteresis" { vec!["effects.carcass.enabled=true".to_string()] } else { vec![] };
        let with = |sets: &[String]| -> Vec<String> { needs.iter().chain(sets).cloned().collect() };
        let refs_of = |v: &[String]| -> wheelload::model::vehicle::Vehicle { vehicle_with(&v.iter().map(|s| s.as_str()).collect::<Vec<_>>()) };
        let off = run(&refs_of(&with(&[format!("effects.{e}.enabled=false")])), &m, &base, &opt).unwrap();
        let zero = run(&refs_of(&with(&[format!("effects.{e}.enabled=true"), format!("effects.{e}.amplitude=0")])), &m, &base, &opt).unwrap();
        assert!(zero.rows == off.rows, "{e} at amplitude 0 differs from the model without it");
        let on = run(&refs_of(&with(&[format!("effects.{e}.enabled=true")])), &m, &base, &opt).unwrap();
        assert!(on.rows != off.rows, "{e} switched on changes nothing on {man}");
    }
}

#[test]
fn every_effect_on_with_stiff_friction_stays_finite_on_every_manoeuvre_at_the_divided_step() {
    let mut sets = all_effects_on();
    sets.push("effects.strut_friction.lugre.presliding=0.00005".into());
    sets.push("effects.kingpin_friction.lugre.presliding=0.0001".into());
    let refs: Vec<&str> = sets.iter().map(|s| s.as_str()).collect();
    let v = vehicle_with(&refs);
    // The default step is divided by a whole number for the ring's highest mode (RK3 bound, tire::ring
    // "Integration"): 2.5 ms / 2 = 1.25 ms.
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
fn kc_hysteresis_loop_has_the_set_height_and_returns_to_its_envelope_over_a_few_beta() {
    let p = wheelload::model::vehicle::VehicleParams::default();
    let k = &p.effects.kc_hysteresis;
    let (mut m, mut z) = (KcMemory::default(), 0.0);
    // Up 30 mm in 0.1 mm steps: on the upper envelope (+h/2); then down: after 3β the gap to the lower
    // envelope is e^-3 of the loop height (the Fancher transition).
    for _ in 0..300 {
        z += 1e-4;
        k.update_travel(1.0, &mut m, 0, z);
    }
    let o = m.offset[0];
    assert!((o[0] - 0.5 * k.toe_loop).abs() < 1e-3 * k.toe_loop, "e^-7.5 from the upper envelope");
    let steps = (3.0 * k.beta / 1e-4).round() as usize;
    for _ in 0..steps {
        z -= 1e-4;
        k.update_travel(1.0, &mut m, 0, z);
    }
    let gap = (m.offset[0][0] + 0.5 * k.toe_loop) / k.toe_loop;
    assert!((gap - (-3.0f64).exp()).abs() < 1e-3, "{gap}");
    // The loop height scales with the amplitude.
    let mut m2 = KcMemory::default();
    k.update_travel(0.5, &mut m2, 0, 1.0);
    assert!((m2.offset[0][1] - 0.25 * k.camber_loop).abs() < 1e-12);
    // Against force: a lateral-force ramp of 10 β_F puts toe, camber and lateral position on their upper
    // envelopes (within e^-10); the longitudinal loop follows Fx only, so it stays at the midline.
    let mut mf = KcMemory { force_direction: [[1.0, 1.0]; 4], ..KcMemory::default() };
    for _ in 0..1000 {
        let next = [mf.force[0][0] + 0.01 * k.beta_force, 0.0];
        k.update_force(1.0, &mut mf, 0, next);
    }
    let of = mf.force_offset[0];
    assert!((of[0] - 0.5 * k.toe_force_loop).abs() < 1e-4 * k.toe_force_loop && (of[2] - 0.5 * k.lateral_force_loop).abs() < 1e-4 * k.lateral_force_loop);
    assert_eq!(of[3], 0.0);
}

#[test]
fn study_shows_each_effect_changing_the_loads_it_should() {
    use wheelload::analysis::study;
    let (m, base) = maneuver::load("study_large_bump").unwrap();
    let effects: Vec<String> = ["bump_stop", "steering_assist"].iter().map(|s| s.to_string()).collect();
    let st = study::run_study(&vehicle_with(&[]), &m, &base, &effects, 5.0, &|_| {}).unwrap();
    let row = |e: &str, ch: &str| st.rows.iter().find(|r| r.effect == e && r.channel == ch).unwrap().clone();
    // The large bump drives the front wheels into the bumper: removing it lowers the peak vertical load.
    let b = row("bump_stop", "wheel.FL.Fz");
    assert!(b.peak_without < b.peak_all, "{b:?}");
    // Straight ahead with no steering input the assist has nothing to do: the loads are the same (to the
    // round-off of the static solution each run starts from).
    let a = row("steering_assist", "wheel.FL.Fz");
    assert!((a.peak_without / a.peak_all - 1.0).abs() < 1e-12, "{a:?}");
    assert!((a.damage_ratio - 1.0).abs() < 1e-12);
}
