//! The full-vehicle FMU through the Rust `fmi` crate as importer: it runs the same manoeuvre as the native
//! simulation and matches it, and refuses misuse with error statuses.

#[path = "common/cli.rs"]
mod common_cli;
use common_cli::{scratch_in, Scratch};
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance, FmiStatus};
use std::path::{Path, PathBuf};
use wheelload::fmu::package;
use wheelload::fmu::resources::ResourceFiles;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

fn export(dir: &Path) -> PathBuf {
    let v = Vehicle::default_car();
    let files = ResourceFiles::for_vehicle(&v, None).unwrap();
    let out = dir.join("wheelload.fmu");
    package::write_fmu(&files, "wheelload", "test", v.params.solver.step, &wheelload::fmu::binaries::find().unwrap(), &out).unwrap();
    out
}

fn scratch(name: &str) -> Scratch {
    scratch_in("importer", name)
}

#[test]
fn importer_run_matches_the_native_simulation() {
    let dir = scratch("match");
    let fmu = export(&dir);
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fmu/step_open_loop.toml");
    let (m, base) = maneuver::load(file.to_str().unwrap()).unwrap();
    // One communication step = one internal step of the default vehicle, sampled at every step natively.
    let h = Vehicle::default_car().params.solver.step;
    let native = run(&Vehicle::default_car(), &m, &base, &RunOptions { sample_rate: Some(1.0 / h), progress: false }).unwrap();

    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap_or_else(|_| panic!("{n}")).value_reference;
    let names = ["wheel.FL.Fz", "wheel.FR.Fy", "wheel.RL.Fx", "wheel.RR.Mz", "wheel.FL.My", "body.yaw_rate"];
    let vrs: Vec<_> = names.iter().map(|n| vr(n)).collect();
    let (v_sw, v_drive) = (vr("driver.sw_angle"), vr("driver.drive_torque"));
    let mut inst = import.instantiate_cs("native-match", false, true).unwrap();
    inst.set_real(&[vr("fmu.initial_speed")], &[m.initial_speed]).unwrap();
    let sw = native.channel("driver.sw_angle").unwrap();
    let drive = native.channel("driver.drive_torque").unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    // The start inputs in Initialization Mode: the FMU starts in equilibrium with them, as the native run does.
    inst.set_real(&[v_sw, v_drive], &[sw[0], drive[0]]).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let cols: Vec<Vec<f64>> = names.iter().map(|n| native.channel(n).unwrap()).collect();
    let mut worst = 0.0f64;
    for k in 0..native.len() {
        // Inputs of sample k, then the outputs at t_k (before the step), as the native record holds them.
        inst.set_real(&[v_sw, v_drive], &[sw[k], drive[k]]).unwrap();
        let mut out = vec![0.0; names.len()];
        inst.get_real(&vrs, &mut out).unwrap();
        for (j, c) in cols.iter().enumerate() {
            let scale = c.iter().fold(1e-9f64, |a, b| a.max(b.abs()));
            worst = worst.max((out[j] - c[k]).abs() / scale);
        }
        if k + 1 < native.len() {
            inst.do_step(k as f64 * h, h, true).unwrap();
        }
    }
    println!("worst relative difference importer vs native: {worst:.2e}");
    assert!(worst < 1e-9, "{worst}");
}

#[test]
fn the_fmu_parked_for_an_hour_keeps_the_loads_it_gave_in_initialization_mode() {
    let dir = scratch("parked");
    let fmu = export(&dir);
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    let loads: Vec<_> = ["FL", "FR", "RL", "RR"].iter().map(|c| vr(&format!("wheel.{c}.Fz"))).collect();
    let position = [vr("body.x"), vr("body.y")];
    let mut inst = import.instantiate_cs("parked", false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    let mut at_init = [0.0; 4];
    inst.get_real(&loads, &mut at_init).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    // Communication steps of 50 ms (the FMU steps at its own 2.5 ms within them).
    let (h, mut worst, mut moved) = (0.05, 0.0f64, 0.0f64);
    let (mut now, mut xy) = ([0.0; 4], [0.0; 2]);
    for k in 0..72_000 {
        inst.do_step(k as f64 * h, h, true).unwrap();
        inst.get_real(&loads, &mut now).unwrap();
        inst.get_real(&position, &mut xy).unwrap();
        worst = now.iter().zip(&at_init).fold(worst, |w, (a, b)| w.max((a - b).abs()));
        moved = moved.max(xy[0].hypot(xy[1]));
    }
    println!("FMU parked an hour: wheel loads within {worst:.2e} N of Initialization Mode's {at_init:.1?}, moved {moved:.2e} m");
    assert!(worst < 0.5, "a wheel load moved {worst} N from its value in Initialization Mode");
    assert!(moved < 1e-3, "the car moved {moved} m");
}

#[test]
fn importer_sees_error_statuses_for_misuse() {
    let dir = scratch("misuse");
    let fmu = export(&dir);
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    let mut inst = import.instantiate_cs("misuse", false, true).unwrap();
    assert!(inst.do_step(0.0, 0.001, true).is_err(), "doStep before initialisation");
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut out = [0.0];
    assert!(inst.get_real(&[999_999], &mut out).is_err(), "unknown value reference");
    assert!(inst.set_real(&[vr("driver.sw_angle")], &[f64::INFINITY]).is_err(), "infinite input");
    assert!(inst.set_real(&[vr("body.mass")], &[1400.0]).is_err(), "fixed parameter after initialisation");
    assert!(inst.set_real(&[vr("wheel.FL.Fz")], &[1.0]).is_err(), "setting an output");
}

#[test]
fn importer_cannot_instantiate_with_a_wrong_guid() {
    use std::io::{Read, Write};
    let dir = scratch("guid");
    let fmu = export(&dir);
    // Rewrite the FMU with the GUID in modelDescription.xml changed (binary and resources untouched).
    let bad = dir.join("wrong_guid.fmu");
    let mut zin = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(&bad).unwrap());
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let name = f.name().unwrap().to_string();
        let mut bytes = Vec::new();
        f.read_to_end(&mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).unwrap();
            let start = xml.find("guid=\"{").unwrap() + 7;
            let mut x = xml.clone();
            x.replace_range(start..start + 8, "00000000");
            bytes = x.into_bytes();
        }
        zout.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
        zout.write_all(&bytes).unwrap();
    }
    zout.finish().unwrap();
    let import: Fmi2Import = fmi::import::from_path(&bad).unwrap();
    assert!(import.instantiate_cs("wrong-guid", false, true).is_err(), "fmi2Instantiate must return NULL");
}

/// FMI 2.0 §4.2.4: in Initialization Mode the initial unknowns are computed from the parameters and inputs set so
/// far. The four wheel-centre loads read there carry the car's weight less the rims and tyres outboard of the
/// wheel-force transducers (`wheel_mass`), within 1 % (the start is not yet the static equilibrium), and follow a
/// mass set in the same mode; after exit they are the values the running model starts from, bit for bit.
#[test]
fn initial_unknowns_are_computed_in_initialization_mode() {
    let dir = scratch("initial_unknowns");
    let fmu = export(&dir);
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap_or_else(|_| panic!("{n}")).value_reference;
    let loads: Vec<_> = ["FL", "FR", "RL", "RR"].iter().map(|c| vr(&format!("wheel.{c}.Fz"))).collect();
    let p = &Vehicle::default_car().params;
    let (front, rear) = (&p.axle.front, &p.axle.rear);
    let weight = |body: f64| 9.80665 * (body + 2.0 * (front.unsprung_mass - front.wheel_mass) + 2.0 * (rear.unsprung_mass - rear.wheel_mass));
    let mut inst = import.instantiate_cs("initial-unknowns", false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    let mut fz = [0.0; 4];
    inst.get_real(&loads, &mut fz).unwrap();
    let sum: f64 = fz.iter().sum();
    println!("in Initialization Mode: Fz = {fz:?} N, sum {sum:.1} N against a weight of {:.1} N", weight(p.body.mass));
    assert!((sum / weight(p.body.mass) - 1.0).abs() < 0.01, "{fz:?}");
    let heavier = p.body.mass + 300.0;
    inst.set_real(&[vr("body.mass")], &[heavier]).unwrap();
    inst.get_real(&loads, &mut fz).unwrap();
    let sum: f64 = fz.iter().sum();
    assert!((sum / weight(heavier) - 1.0).abs() < 0.01, "with body.mass = {heavier}: {fz:?}");
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let mut after = [0.0; 4];
    inst.get_real(&loads, &mut after).unwrap();
    assert_eq!(after, fz, "the model starts from what Initialization Mode reported");
}

#[test]
fn inputs_outside_their_range_and_a_fractional_solver_order_are_refused() {
    let dir = scratch("ranges");
    let fmu = export(&dir);
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    let mut inst = import.instantiate_cs("ranges", false, true).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    assert!(inst.set_real(&[vr("solver.order")], &[2.5]).is_err(), "a Runge-Kutta order of 2.5");
    assert!(inst.set_real(&[vr("solver.order")], &[4.0]).is_ok());
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    for (name, bad) in
        [("driver.brake_torque", -1.0), ("driver.sw_angle", 1e6), ("driver.sw_angle", -13.0), ("driver.drive_torque", 2e5), ("driver.sw_torque", 500.0)]
    {
        assert!(inst.set_real(&[vr(name)], &[bad]).is_err(), "{name} = {bad} accepted");
    }
    let mut u = [0.0; 2];
    inst.get_real(&[vr("driver.brake_torque"), vr("driver.sw_angle")], &mut u).unwrap();
    assert_eq!(u, [0.0, 0.0], "a refused value is not set");
    // Within the range (a full turn of the steering wheel, a hard brake application) the FMU steps on.
    inst.set_real(&[vr("driver.brake_torque"), vr("driver.sw_angle")], &[3000.0, std::f64::consts::TAU]).unwrap();
    inst.do_step(0.0, 0.01, true).unwrap();
}

#[test]
fn a_state_rolled_back_before_every_step_continues_bit_for_bit_cheaply_and_a_corrupted_one_is_refused() {
    let dir = scratch("rollback");
    let fmu = export(&dir);
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    let outs: Vec<u32> = ["wheel.FL.Fz", "wheel.FR.Fy", "wheel.RL.Fx", "body.yaw_rate"].map(vr).to_vec();
    let v_sw = vr("driver.sw_angle");
    let h = Vehicle::default_car().params.solver.step;
    let mut inst = import.instantiate_cs("rollback", false, true).unwrap();
    inst.set_real(&[vr("fmu.initial_speed")], &[22.0]).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let steer = |k: usize| 0.5 * (k as f64 * h * 2.0).sin();
    let n = 400;
    // A master that tries each step, rolls it back and takes it again (as a step-size controller does).
    let mut straight = Vec::new();
    let mut rolled = Vec::new();
    let (mut set_time, mut step_time) = (std::time::Duration::ZERO, std::time::Duration::ZERO);
    let mut second = import.instantiate_cs("rollback-straight", false, true).unwrap();
    second.set_real(&[vr("fmu.initial_speed")], &[22.0]).unwrap();
    FmiInstance::enter_initialization_mode(&mut second, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut second).unwrap();
    let mut state = inst.get_fmu_state().unwrap();
    for k in 0..n {
        let t = k as f64 * h;
        second.set_real(&[v_sw], &[steer(k)]).unwrap();
        second.do_step(t, h, true).unwrap();
        let mut y = vec![0.0; outs.len()];
        second.get_real(&outs, &mut y).unwrap();
        straight.push(y);

        inst.update_fmu_state(&state).ok().unwrap();
        inst.set_real(&[v_sw], &[steer(k) + 0.1]).unwrap();
        let clock = std::time::Instant::now();
        inst.do_step(t, h, true).unwrap();
        step_time += clock.elapsed();
        let clock = std::time::Instant::now();
        inst.set_fmu_state(&state).ok().unwrap();
        set_time += clock.elapsed();
        inst.set_real(&[v_sw], &[steer(k)]).unwrap();
        inst.do_step(t, h, true).unwrap();
        let mut y = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut y).unwrap();
        rolled.push(y);
    }
    assert!(rolled == straight, "the rolled-back run differs from the straight one");
    let (set_us, step_us) = (set_time.as_secs_f64() / n as f64 * 1e6, step_time.as_secs_f64() / n as f64 * 1e6);
    println!("fmi2SetFMUstate {set_us:.1} µs, fmi2DoStep of one internal step {step_us:.1} µs ({:.1}x)", set_us / step_us);

    // One flipped byte anywhere in a serialized state: refused, the instance goes on.
    let bytes = inst.serialize_fmu_state(&state).unwrap();
    for at in [0, 9, bytes.len() / 3, bytes.len() / 2, bytes.len() - 1] {
        let mut bad = bytes.clone();
        bad[at] ^= 0x04;
        assert!(inst.deserialize_fmu_state(&bad).is_err(), "a state with byte {at} flipped was accepted");
    }
    state = inst.deserialize_fmu_state(&bytes).unwrap();
    assert!(inst.set_fmu_state(&state).ok().is_ok());
    inst.do_step(n as f64 * h - h, h, true).unwrap();
}

#[test]
fn a_step_that_diverges_is_discarded_by_that_step_with_no_wild_output_before() {
    // Locked anti-roll bars (1e7 N/m) give the unsprung masses' anti-phase mode a frequency beyond the default
    // step's stability bound (tests/plausibility.rs): a 50 ms communication step of 20 internal steps diverges
    // inside one fmi2DoStep, which must return fmi2Discard rather than fmi2OK with wild loads.
    let dir = scratch("diverges");
    let fmu = export(&dir);
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    let loads: Vec<u32> = ["FL", "FR", "RL", "RR"].iter().flat_map(|c| ["Fx", "Fy", "Fz"].map(|q| vr(&format!("wheel.{c}.{q}")))).collect();
    let mut inst = import.instantiate_cs("diverges", false, true).unwrap();
    inst.set_real(&[vr("axle.front.anti_roll_bar_rate"), vr("axle.rear.anti_roll_bar_rate"), vr("fmu.initial_speed")], &[1e7, 1e7, 22.0]).unwrap();
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    inst.set_real(&[vr("driver.sw_angle")], &[0.5]).unwrap();
    let weight = 9.81 * (default_param("body.mass") + 2.0 * default_param("axle.front.unsprung_mass") + 2.0 * default_param("axle.rear.unsprung_mass"));
    let h = 0.05;
    let mut discarded_at = None;
    for k in 0..200 {
        match inst.do_step(k as f64 * h, h, true) {
            Ok(_) => {
                let mut y = vec![0.0; loads.len()];
                inst.get_real(&loads, &mut y).unwrap();
                let worst = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                assert!(worst <= 20.0 * weight, "fmi2OK at t = {} s with a wheel load of {worst:.3e} N", (k + 1) as f64 * h);
            }
            Err(e) => {
                discarded_at = Some((k, format!("{e:?}")));
                break;
            }
        }
    }
    let (k, status) = discarded_at.expect("the locked anti-roll bars diverge at the default step");
    assert!(status.contains("Discard"), "step {k}: {status}");
    println!("discarded by the step from t = {:.2} s", k as f64 * h);
}

fn default_param(key: &str) -> f64 {
    let flat = wheelload::params::flatten(&mut Vehicle::default_car().params);
    flat.iter().find(|f| f.key == key).unwrap_or_else(|| panic!("{key}")).value
}
