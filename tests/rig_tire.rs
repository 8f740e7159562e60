//! Tyre K&C rig (src/sim/rigs/tire_rig.rs) with the rigid-ring carcass: static vertical stiffness against the
//! tyre file, the load-unload loop width against the ring's Dahl hysteresis (closed form), and the split of
//! the pad displacement into carcass and contact deflection.

#[path = "common/sim.rs"]
mod common_sim;
use common_sim::*;
use wheelload::model::corner::Corner;
use wheelload::sim::assembly::{SteeringInput, VehicleModel};
use wheelload::sim::rigs::tire_rig::{TireRig, TireRigSample};

const DT: f64 = 1e-3;

fn model(sets: &[&str]) -> VehicleModel {
    VehicleModel::new(&vehicle_with(sets), SteeringInput::Angle).unwrap()
}

/// Value of `y` where `x` first crosses `x0` in samples `range` (linear interpolation).
fn at(out: &[TireRigSample], range: std::ops::Range<usize>, x: impl Fn(&TireRigSample) -> f64, y: impl Fn(&TireRigSample) -> f64, x0: f64) -> f64 {
    for k in range.start..range.end - 1 {
        let (a, b) = (x(&out[k]), x(&out[k + 1]));
        if (a - x0) * (b - x0) <= 0.0 && a != b {
            let s = (x0 - a) / (b - a);
            return y(&out[k]) + s * (y(&out[k + 1]) - y(&out[k]));
        }
    }
    panic!("no crossing of {x0}");
}

#[test]
fn vertical_program_gives_the_tyre_stiffness_and_the_ring_hysteresis_loop() {
    // δh small so the Dahl element saturates on each branch (loop width then exactly 2 Fh).
    let m = model(&["effects.carcass.enabled=true", "effects.carcass.ring.vertical.hysteresis_deflection=0.0001"]);
    let rig = TireRig::new(&m, Corner::FL);
    let pad = rig.program("vertical", DT).unwrap();
    let out = rig.run(&pad, DT);
    let n = out.len();
    let peak = (0..n).max_by(|&i, &j| pad[i].z.total_cmp(&pad[j].z)).unwrap();
    let zmax = pad[peak].z;
    let (up, down) = (0..peak + 1, peak..n);
    let fz = |s: &TireRigSample| s.wheel[2];
    let pz = |s: &TireRigSample| s.contact[2] + s.carcass[2];
    // Static vertical stiffness: slope of the loading branch (Dahl saturated) = the tyre file's C_z.
    let cz = rig.vertical_stiffness();
    let slope = (at(&out, up.clone(), pz, fz, 0.8 * zmax) - at(&out, up.clone(), pz, fz, 0.4 * zmax)) / (0.4 * zmax);
    println!("static vertical stiffness {:.1} N/mm, tyre file {:.1} N/mm", slope / 1e3, cz / 1e3);
    assert!((slope / cz - 1.0).abs() < 0.02);
    // Loop width against the carcass deflection: 2 Fh (plus 2 k ḋ ≈ 0.5 N viscous at 5 mm/s).
    let ring = m.ring(Corner::FL);
    let fh = ring.params.vertical.hysteresis_force;
    let cb = ring.stiffness()[2];
    let cr = ring.residual_stiffness();
    let dz = |s: &TireRigSample| s.carcass[2];
    let dmid = 0.5 * out[peak].carcass[2];
    let w_carcass = at(&out, up.clone(), dz, fz, dmid) - at(&out, down.clone(), dz, fz, dmid);
    println!("loop width vs carcass deflection {w_carcass:.2} N, closed form 2 Fh = {:.2} N", 2.0 * fh);
    assert!((w_carcass / (2.0 * fh) - 1.0).abs() < 0.01);
    // Against the pad displacement the series residual spring shares it: 2 Fh c_r/(c_b + c_r).
    let w_pad = at(&out, up, pz, fz, 0.5 * zmax) - at(&out, down, pz, fz, 0.5 * zmax);
    let closed = 2.0 * fh * cr / (cb + cr);
    println!("loop width vs pad displacement {w_pad:.2} N, closed form 2 Fh c_r/(c_b + c_r) = {closed:.2} N");
    assert!((w_pad / closed - 1.0).abs() < 0.05);
    // Carcass + contact deflection = pad displacement, every sample.
    for (p, s) in pad.iter().zip(&out) {
        assert!((s.carcass[2] + s.contact[2] - p.z).abs() < 1e-12);
    }
    // Unloaded at the end of the cycle.
    assert!(out[n - 1].wheel[2].abs() < 0.02 * fh, "{}", out[n - 1].wheel[2]);
}

#[test]
fn tangential_programs_split_the_pad_displacement_and_load_the_ring() {
    let m = model(&["effects.carcass.enabled=true"]);
    let rig = TireRig::new(&m, Corner::FL);
    let ring = m.ring(Corner::FL);
    for (prog, i, c) in [("longitudinal", 0, 0), ("lateral", 1, 1), ("yaw", 3, 5)] {
        let pad = rig.program(prog, DT).unwrap();
        let out = rig.run(&pad, DT);
        let k = (0..pad.len()).max_by(|&a, &b| [pad[a].x, pad[a].y, 0.0, pad[a].yaw][i].total_cmp(&[pad[b].x, pad[b].y, 0.0, pad[b].yaw][i])).unwrap();
        let p = [pad[k].x, pad[k].y, pad[k].z, pad[k].yaw][i];
        let s = &out[k];
        assert!((s.carcass[i] + s.contact[i] - p).abs() < 1e-12, "{prog}");
        // Quasi-static: the wheel-centre force equals the carcass force of the ring (elastic + hysteresis).
        let share = s.carcass[i] / p;
        println!("{prog}: pad {p:.4}, carcass {:.5} ({:.0} %), contact {:.5}, wheel {:?}", s.carcass[i], 100.0 * share, s.contact[i], s.wheel);
        assert!(share > 0.0 && share < 1.0, "{prog}");
        let el = ring.stiffness()[c] * s.ring[c];
        let fh = [ring.params.longitudinal.hysteresis_force, ring.params.lateral.hysteresis_force, 0.0, 0.0, 0.0, ring.params.yaw.hysteresis_force][c];
        assert!((s.wheel[c] - el).abs() <= 1.05 * fh + 1e-9, "{prog}: wheel {} vs elastic {el}", s.wheel[c]);
    }
}

#[test]
fn carcass_off_rig_is_the_rigid_tyre() {
    let m = model(&[]);
    let rig = TireRig::new(&m, Corner::FL);
    let pad = rig.program("vertical", DT).unwrap();
    let out = rig.run(&pad, DT);
    let mf = m.tire(Corner::FL);
    for (p, s) in pad.iter().zip(&out).step_by(500) {
        assert_eq!(s.carcass, [0.0; 4]);
        assert_eq!(s.contact[2], p.z);
        // Quasi-static at 5 mm/s: the tyre file's force, give or take its damping at the pad rate.
        if p.z > 0.0 {
            assert!((s.wheel[2] - mf.vertical_force(p.z, 0.0)).abs() <= 0.0051 * mf.vertical_damping().abs() + 1e-9, "{} at {}", s.wheel[2], p.z);
        }
    }
}

#[test]
fn flat_track_builds_the_side_force_over_the_relaxation_length_to_the_magic_formula_value() {
    // Rigid tyre rolling at V on the belt, nominal load, slip angle stepped to 2° in one sample: in the
    // deflection form v̇ = −V sin ψ − (V/σα) v the deflection, and so (nearly linearly at 2°) the side force,
    // rises as 1 − exp(−V t/σα); its end value is the Magic Formula's Fy at α = ψ.
    use wheelload::model::tire::magic_formula::SlipState;
    use wheelload::sim::rigs::tire_rig::Pad;
    let m = model(&[]);
    let rig = TireRig::new(&m, Corner::FL).rolling(5.0);
    let fz = rig.nominal_load();
    let z = fz / rig.vertical_stiffness();
    let psi = 2f64.to_radians();
    let mut pads: Vec<Pad> = (0..500).map(|k| Pad { z: z * (k as f64 / 500.0), ..Pad::default() }).collect();
    pads.extend(std::iter::repeat_n(Pad { z, ..Pad::default() }, 200));
    let k_step = pads.len();
    pads.extend(std::iter::repeat_n(Pad { z, yaw: psi, ..Pad::default() }, 1000));
    let out = rig.run(&pads, DT);
    let mf = m.tire(Corner::FL);
    let fz_end = out.last().unwrap().wheel[2];
    let steady = mf.forces(&SlipState { fz: fz_end, kappa: 0.0, alpha: psi, gamma: 0.0, vx: 5.0 }).fy;
    let fy_end = out.last().unwrap().wheel[1];
    assert!((fy_end / steady - 1.0).abs() < 2e-3, "steady Fy {fy_end} N, Magic Formula {steady} N");
    let (_, sigma) = m.contact_settings().relaxation_lengths(mf, fz_end, 0.0, 5.0);
    let tau = sigma / 5.0;
    let k_tau = k_step + (tau / DT).round() as usize;
    // The deflection after one relaxation time, sin ψ in place of ψ's tangent, as the state equation has it.
    let v = out[k_tau].contact[1];
    let v_closed = -sigma * psi.sin() * (1.0 - (-1.0f64).exp());
    println!("σα = {sigma:.4} m, τ = {tau:.4} s: v(τ) = {v:.6e} m, closed form {v_closed:.6e} m; Fy {fy_end:.1} N vs MF {steady:.1} N");
    assert!((v / v_closed - 1.0).abs() < 0.02, "v(τ) {v} vs {v_closed}");
}
