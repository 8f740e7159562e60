//! Benchmark: a 10 s step-steer manoeuvre at 1 ms communication step, natively and through the FMU with the
//! Rust `fmi` crate as importer (set inputs, doStep, get the 24 wheel-centre loads at every step), and how
//! much of the importer run is spent inside fmi2DoStep. Each path runs 5 times; the fastest run is reported
//! (the machine is shared, the minimum is the least disturbed). Run: `cargo run --release --example bench_fmu`.
//! (fmpy: `scripts/bench_fmu.py`.)

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::{FmiImport, FmiInstance};
use std::time::{Duration, Instant};
use wheelload::fmu::package;
use wheelload::fmu::resources::ResourceFiles;
use wheelload::model::road::FlatRoad;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::{Inputs, SteeringInput, VehicleModel};
use wheelload::sim::simulation::Simulation;

const H: f64 = 0.001;
const T_END: f64 = 10.0;

fn steer(t: f64) -> f64 {
    0.63 * ((t - 1.0) / 0.15).clamp(0.0, 1.0)
}

fn main() {
    let v = Vehicle::default_car();
    let n = (T_END / H) as usize;

    // Native: the same simulation the FMU wraps, outputs evaluated at every step as the importer asks.
    let mut native = f64::INFINITY;
    for _ in 0..5 {
        let model = VehicleModel::new(&v, SteeringInput::Angle).unwrap();
        let mut sim = Simulation::new(model, Box::new(FlatRoad), 22.2222);
        let mut values = Vec::new();
        let t0 = Instant::now();
        for k in 0..n {
            let inp = Inputs { steer: steer(k as f64 * H), drive_torque: 160.0, ..Default::default() };
            sim.step(&inp, H);
            sim.refresh(&inp);
            sim.output_values(&inp, &mut values);
        }
        native = native.min(t0.elapsed().as_secs_f64());
    }

    let dir = std::env::temp_dir().join(format!("wheelload-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fmu = dir.join("wheelload.fmu");
    let files = ResourceFiles::for_vehicle(&v, None).unwrap();
    package::write_fmu(&files, "wheelload", "bench", H, &wheelload::fmu::binaries::find().unwrap(), &fmu).unwrap();
    let import: Fmi2Import = fmi::import::from_path(&fmu).unwrap();
    let vr = |s: &str| import.model_description().model_variable_by_name(s).unwrap().value_reference;
    let loads: Vec<_> =
        ["FL", "FR", "RL", "RR"].iter().flat_map(|c| ["Fx", "Fy", "Fz", "Mx", "My", "Mz"].map(|q| format!("wheel.{c}.{q}"))).map(|s| vr(&s)).collect();
    let (v_sw, v_drive) = (vr("driver.sw_angle"), vr("driver.drive_torque"));
    let (mut imported, mut in_step) = (f64::INFINITY, Duration::ZERO);
    for run in 0..5 {
        let mut inst = import.instantiate_cs(&format!("bench{run}"), false, true).unwrap();
        inst.set_real(&[vr("fmu.initial_speed")], &[22.2222]).unwrap();
        FmiInstance::enter_initialization_mode(&mut inst, None, 0.0, None).unwrap();
        FmiInstance::exit_initialization_mode(&mut inst).unwrap();
        let mut out = vec![0.0; loads.len()];
        let mut inside = Duration::ZERO;
        let t0 = Instant::now();
        for k in 0..n {
            let t = k as f64 * H;
            inst.set_real(&[v_sw, v_drive], &[steer(t), 160.0]).unwrap();
            let s = Instant::now();
            inst.do_step(t, H, true).unwrap();
            inside += s.elapsed();
            inst.get_real(&loads, &mut out).unwrap();
        }
        let wall = t0.elapsed().as_secs_f64();
        if wall < imported {
            imported = wall;
            in_step = inside;
        }
    }
    println!("10 s step steer at 1 ms communication step:");
    println!("  native                 {native:.3} s wall, {:.0}x real time", T_END / native);
    println!(
        "  FMU via the fmi crate  {imported:.3} s wall, {:.0}x real time ({:.1} % inside fmi2DoStep, {:+.1} % vs native)",
        T_END / imported,
        100.0 * in_step.as_secs_f64() / imported,
        100.0 * (imported / native - 1.0)
    );
    let _ = std::fs::remove_dir_all(&dir);
}
