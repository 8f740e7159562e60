//! The full-vehicle FMU through the Rust `fmi` crate as importer: it runs the same manoeuvre as the native
//! simulation and matches it, and refuses misuse with error statuses.

mod common_cli;
use common_cli::scratch_in;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance};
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

fn scratch(name: &str) -> PathBuf {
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
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    let sw = native.channel("driver.sw_angle").unwrap();
    let drive = native.channel("driver.drive_torque").unwrap();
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
