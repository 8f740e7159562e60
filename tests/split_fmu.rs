//! The split vehicle (ten subsystem FMUs) through the Rust `fmi` crate as importer, composed by the
//! co-simulation master of `sim::subsystem::master`, against the full-vehicle FMU on the ISO 7401 step and
//! the ride bump; the error against the communication step; replacing the tyre FMUs by ones with another
//! tyre; and every subsystem FMU run alone on inputs recorded from the composed run (open-loop replay).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiInstance};
use std::path::{Path, PathBuf};
use wheelload::cli::export;
use wheelload::fmu::package;
use wheelload::fmu::resources::{ResourceFiles, ResourceRoad};
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};
use wheelload::sim::subsystem::master::{Master, Member};
use wheelload::sim::subsystem::split_members;

#[path = "common/scratch.rs"]
mod scratch;
use scratch::Scratch;

fn scratch(name: &str) -> Scratch {
    Scratch::new(&format!("split-{name}"))
}

/// An imported FMU as a member of the master; records what it was given and what it gave.
struct FmuMember {
    name: String,
    inst: InstanceCS,
    inputs: Vec<(String, u32)>,
    outputs: Vec<(String, u32)>,
    record: Option<Vec<(Vec<f64>, Vec<f64>)>>,
    last_inputs: Vec<f64>,
}

/// An initialised instance of the FMU at `path`, starting at `speed`, with the Boolean parameters `flags` set.
fn instantiate(path: &Path, name: &str, speed: f64, flags: &[(&str, bool)]) -> (&'static Fmi2Import, InstanceCS) {
    let import: &'static Fmi2Import = Box::leak(Box::new(fmi::import::from_path(path).unwrap()));
    let mut inst = import.instantiate_cs(name, false, true).unwrap();
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    inst.set_real(&[vr("fmu.initial_speed")], &[speed]).unwrap();
    for (n, on) in flags {
        inst.set_boolean(&[vr(n)], &[*on as i32]).unwrap();
    }
    FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
    FmiInstance::exit_initialization_mode(&mut inst).unwrap();
    // The import is leaked (the instance borrows it for the whole test), so its TempDir is never dropped: remove
    // the extracted archive now that the library is loaded and the resources are read, or every run leaves
    // ~20 MB per FMU in the temp directory.
    let _ = std::fs::remove_dir_all(fmi::traits::FmiImport::archive_path(import));
    (import, inst)
}

fn variables(import: &Fmi2Import, causality: &str) -> Vec<(String, u32)> {
    import
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| format!("{:?}", v.causality).eq_ignore_ascii_case(causality))
        .map(|v| (v.name.clone(), v.value_reference))
        .collect()
}

impl FmuMember {
    fn new(path: &Path, name: &str, speed: f64, record: bool) -> Self {
        let (import, inst) = instantiate(path, name, speed, &[]);
        Self {
            name: name.into(),
            inst,
            inputs: variables(import, "input"),
            outputs: variables(import, "output"),
            record: record.then(Vec::new),
            last_inputs: Vec::new(),
        }
    }
}

impl Member for FmuMember {
    type Error = fmi::fmi2::Fmi2Error;
    fn name(&self) -> &str {
        &self.name
    }
    fn input_names(&self) -> Vec<String> {
        self.inputs.iter().map(|v| v.0.clone()).collect()
    }
    fn output_names(&self) -> Vec<String> {
        self.outputs.iter().map(|v| v.0.clone()).collect()
    }
    fn set_inputs(&mut self, values: &[f64]) -> Result<(), Self::Error> {
        let vrs: Vec<u32> = self.inputs.iter().map(|v| v.1).collect();
        self.last_inputs = values.to_vec();
        self.inst.set_real(&vrs, values).map(|_| ())
    }
    fn outputs(&mut self) -> Result<Vec<f64>, Self::Error> {
        let vrs: Vec<u32> = self.outputs.iter().map(|v| v.1).collect();
        let mut out = vec![0.0; vrs.len()];
        self.inst.get_real(&vrs, &mut out)?;
        Ok(out)
    }
    fn step(&mut self, t: f64, h: f64) -> Result<(), Self::Error> {
        if self.record.is_some() {
            let y = self.outputs()?;
            let u = self.last_inputs.clone();
            self.record.as_mut().unwrap().push((u, y));
        }
        self.inst.do_step(t, h, true).map(|_| ())
    }
}

const LOADS: [&str; 6] = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"];

fn load_names() -> Vec<String> {
    ["FL", "FR", "RL", "RR"].iter().flat_map(|c| LOADS.map(|q| format!("wheel.{c}.{q}"))).collect()
}

/// The recorded driver inputs of a manoeuvre at the communication points (native run, same inputs as the FMUs get).
fn driver_inputs(name: &str, h: f64) -> (f64, f64, Vec<[f64; 3]>) {
    let (m, dir) = maneuver::load(name).unwrap();
    let rec = run(&Vehicle::default_car(), &m, &dir, &RunOptions { sample_rate: Some(1000.0), progress: false }).unwrap();
    let ch = |n: &str| rec.channel(n).unwrap();
    let (sw, dr, br) = (ch("driver.sw_angle"), ch("driver.drive_torque"), ch("driver.brake_torque"));
    let n = (m.duration / h).round() as usize;
    let at = |c: &[f64], t: f64| wheelload::analysis::experiment::interp(&rec.time, c, &[t])[0];
    (m.duration, m.initial_speed, (0..=n).map(|k| [at(&sw, k as f64 * h), at(&dr, k as f64 * h), at(&br, k as f64 * h)]).collect())
}

/// Wheel loads of the full-vehicle FMU at communication step h, started at the design state as the split is.
fn monolithic(fmu: &Path, speed: f64, inputs: &[[f64; 3]], h: f64) -> Vec<Vec<f64>> {
    let (import, mut inst) = instantiate(fmu, "mono", speed, &[("solver.static_equilibrium", false)]);
    let vr = |n: &str| import.model_description().model_variable_by_name(n).unwrap().value_reference;
    let ins = [vr("driver.sw_angle"), vr("driver.drive_torque"), vr("driver.brake_torque")];
    let outs: Vec<u32> = load_names().iter().map(|n| vr(n)).collect();
    let mut rows = Vec::new();
    for (k, u) in inputs.iter().enumerate() {
        inst.set_real(&ins, u).unwrap();
        let mut y = vec![0.0; outs.len()];
        inst.get_real(&outs, &mut y).unwrap();
        rows.push(y);
        if k + 1 < inputs.len() {
            inst.do_step(k as f64 * h, h, true).unwrap();
        }
    }
    rows
}

/// Wheel loads of the composed split at communication step h (and the master, for the members' records).
fn composed(dir: &Path, speed: f64, inputs: &[[f64; 3]], h: f64, record: bool) -> (Vec<Vec<f64>>, Master<FmuMember>) {
    let members: Vec<FmuMember> = split_members()
        .into_iter()
        .map(|(k, c)| {
            let name = k.instance(c);
            FmuMember::new(&dir.join(format!("{name}.fmu")), &name, speed, record)
        })
        .collect();
    let mut master = Master::new(members, 4).unwrap();
    let at: Vec<_> = load_names().iter().map(|n| master.locate(n).unwrap()).collect();
    let sys = master.system_inputs.clone();
    let mut rows = Vec::new();
    for (k, u) in inputs.iter().enumerate() {
        let values: Vec<f64> = sys
            .iter()
            .map(|s| match s.as_str() {
                "driver.sw_angle" => u[0],
                "driver.drive_torque" => u[1],
                "driver.brake_torque" => u[2],
                _ => 0.0, // road.<corner>.height: the tyres' own road only
            })
            .collect();
        master.exchange(&values).unwrap();
        rows.push(at.iter().map(|&a| master.value(a)).collect());
        if k + 1 < inputs.len() {
            master.step(h).unwrap();
        }
    }
    (rows, master)
}

/// Worst RMS difference over the reference's range, over the 24 wheel loads.
fn worst_error(a: &[Vec<f64>], b: &[Vec<f64>]) -> (f64, String) {
    let names = load_names();
    let mut worst = (0.0, String::new());
    for j in 0..names.len() {
        let (x, y): (Vec<f64>, Vec<f64>) = a.iter().zip(b).map(|(p, q)| (p[j], q[j])).unzip();
        let range = y.iter().cloned().fold(f64::MIN, f64::max) - y.iter().cloned().fold(f64::MAX, f64::min);
        let rms = (x.iter().zip(&y).map(|(p, q)| (p - q).powi(2)).sum::<f64>() / x.len() as f64).sqrt();
        if rms / range > worst.0 {
            worst = (rms / range, names[j].clone());
        }
    }
    worst
}

fn export_all(v: &Vehicle, road_from: Option<&str>, dir: &Path) -> PathBuf {
    let road = road_from.map(|m| {
        let (m, base) = maneuver::load(m).unwrap();
        ResourceRoad::of(m.road.as_ref().unwrap(), &base).unwrap()
    });
    export::split(v, road.as_ref(), &wheelload::fmu::binaries::find().unwrap(), dir).unwrap();
    let files = ResourceFiles::for_vehicle(v, road.as_ref()).unwrap();
    let mono = dir.join("wheelload.fmu");
    package::write_fmu(&files, "wheelload", "monolithic", v.params.solver.step, &wheelload::fmu::binaries::find().unwrap(), &mono).unwrap();
    mono
}

#[test]
fn composed_split_matches_the_full_vehicle_within_one_percent_at_1ms() {
    for (case, road) in [("tests/fmu/step_open_loop.toml", None), ("ride_bump", Some("ride_bump"))] {
        let file = Path::new(env!("CARGO_MANIFEST_DIR")).join(case);
        let name = if case.ends_with(".toml") { file.to_str().unwrap().to_string() } else { case.to_string() };
        let dir = scratch(&format!("match-{}", road.unwrap_or("step")));
        let mono_fmu = export_all(&Vehicle::default_car(), road, &dir);
        let mut errors = Vec::new();
        for h in [0.001, 0.002, 0.005] {
            let (_, speed, inputs) = driver_inputs(&name, h);
            let mono = monolithic(&mono_fmu, speed, &inputs, h);
            let (split, _) = composed(&dir, speed, &inputs, h, false);
            let (e, ch) = worst_error(&split, &mono);
            println!("{case}: communication step {} ms: worst wheel-load RMS error {e:.2e} of range ({ch})", h * 1e3);
            errors.push(e);
        }
        assert!(errors[0] < 0.01, "{case}: {errors:?}");
        assert!(errors[1] > errors[0] && errors[2] > errors[1], "{case}: the error grows with the step: {errors:?}");
    }
}

/// The split system starts in the whole car's static equilibrium at rest (the export's `fmu.start_offset`), and
/// stays in it: parked, with the explicit exchange at 1 ms, its loads stay within 0.5 N of their first values and
/// the car does not creep.
#[test]
fn the_parked_split_vehicle_keeps_its_loads_and_its_place() {
    let dir = scratch("parked");
    export_all(&Vehicle::default_car(), None, &dir);
    let (h, duration) = (0.001, 60.0);
    let inputs = vec![[0.0; 3]; (duration / h) as usize + 1];
    let (rows, master) = composed(&dir, 0.0, &inputs, h, false);
    let worst = rows.iter().flat_map(|r| r.iter().zip(&rows[0]).map(|(a, b)| (a - b).abs())).fold(0.0f64, f64::max);
    let fz: Vec<String> = load_names().iter().zip(&rows[0]).filter(|(n, _)| n.ends_with("Fz")).map(|(n, v)| format!("{n} {v:.2}")).collect();
    let moved = ["body.x", "body.y"].map(|n| master.output(n).unwrap_or_else(|| panic!("{n}: not an output of the split")));
    let moved = moved[0].hypot(moved[1]);
    println!("split parked {duration} s: wheel loads within {worst:.2e} N of t = 0 ({}), moved {moved:.2e} m", fz.join(", "));
    assert!(worst < 0.5, "a wheel load moved {worst} N");
    assert!(moved < 1e-3, "the car moved {moved} m");
}

#[test]
fn another_tyre_fmu_changes_the_loads_as_the_full_vehicle_with_that_tyre() {
    // The same car with 30 % less cornering stiffness (LKY) and 10 % less lateral friction (LMUY).
    let mut other = Vehicle::default_car();
    other.tire_text = other
        .tire_text
        .replace("LKY                      = 1 ", "LKY                      = 0.7 ")
        .replace("LMUY                     = 1 ", "LMUY                     = 0.9 ");
    assert_ne!(other.tire_text, Vehicle::default_car().tire_text);
    let base_dir = scratch("swap-base");
    let other_dir = scratch("swap-other");
    let base_mono = export_all(&Vehicle::default_car(), None, &base_dir);
    let other_mono = export_all(&other, None, &other_dir);
    // The OEM's system with the supplier's new tyre FMUs dropped in.
    for c in ["FL", "FR", "RL", "RR"] {
        std::fs::copy(other_dir.join(format!("tire_{c}.fmu")), base_dir.join(format!("tire_{c}.fmu"))).unwrap();
    }
    let name = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fmu/step_open_loop.toml");
    let h = 0.001;
    let (_, speed, inputs) = driver_inputs(name.to_str().unwrap(), h);
    let (swapped, _) = composed(&base_dir, speed, &inputs, h, false);
    let mono_other = monolithic(&other_mono, speed, &inputs, h);
    let mono_base = monolithic(&base_mono, speed, &inputs, h);
    let (e, ch) = worst_error(&swapped, &mono_other);
    let (change, ch2) = worst_error(&mono_base, &mono_other);
    println!("swapped tyres vs full vehicle with that tyre: {e:.2e} ({ch}); the tyre change itself: {change:.2e} ({ch2})");
    assert!(e < 0.01, "{e}");
    assert!(change > 10.0 * e, "the swap must matter: change {change}, error {e}");
}

#[test]
fn every_subsystem_fmu_alone_reproduces_its_recorded_outputs() {
    let dir = scratch("replay");
    export_all(&Vehicle::default_car(), Some("ride_bump"), &dir);
    let h = 0.001;
    let (_, speed, inputs) = driver_inputs("ride_bump", h);
    let inputs = &inputs[..2600.min(inputs.len())]; // through the front wheels' bump
    let (_, master) = composed(&dir, speed, inputs, h, true);
    for m in &master.members {
        let record = m.record.as_ref().unwrap();
        let mut alone = FmuMember::new(&dir.join(format!("{}.fmu", m.name)), &m.name, speed, false);
        let mut worst = 0.0f64;
        for (k, (u, y)) in record.iter().enumerate() {
            alone.set_inputs(u).unwrap();
            let out = alone.outputs().unwrap();
            for (a, b) in out.iter().zip(y) {
                worst = worst.max((a - b).abs() / b.abs().max(1.0));
            }
            alone.step(k as f64 * h, h).unwrap();
        }
        println!("{}: {} steps replayed, worst relative output difference {worst:.1e}", m.name, record.len());
        assert!(worst < 1e-6, "{}: {worst}", m.name);
    }
}
