//! Input derivatives (fmi2SetRealInputDerivatives, `canInterpolateInputs = true`) on the full-vehicle FMU model,
//! through the FMI layer's `Instance`: with each input's slope to its next sample set at every communication
//! point, the FMU ramps its inputs within the step as `wheelload simulate` ramps its open-loop inputs, and
//! reproduces the native run; an input whose value is set again falls back to the hold; misuse is refused.

use std::path::Path;
use wheelload::fmi::instance::Instance;
use wheelload::fmi::logging::Logger;
use wheelload::fmi::status::Status;
use wheelload::fmu::vehicle_fmu::VehicleFmu;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver::Maneuver;
use wheelload::sim::run::{run, RunOptions};

const NAMES: [&str; 6] = ["wheel.FL.Fz", "wheel.FR.Fy", "wheel.RL.Fx", "wheel.RR.Mz", "wheel.FL.My", "body.yaw_rate"];

/// The FMU equivalence manoeuvre with its inputs ramped within each step (the native default).
fn ramped_maneuver() -> Maneuver {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fmu/step_open_loop.toml");
    let text = std::fs::read_to_string(file).unwrap().replace("inputs_within_step = \"hold\"", "");
    Maneuver::from_toml(&text, "step_open_loop (ramped)").unwrap()
}

fn vr(inst: &Instance, name: &str) -> u32 {
    inst.model().variables().iter().position(|v| v.name == name).unwrap_or_else(|| panic!("{name}")) as u32
}

/// An initialised instance rolling at `speed`, with the steering angle and drive torque of the start time set in
/// Initialization Mode (the FMU starts in equilibrium with them).
fn started_with(speed: f64, sw: f64, drive: f64) -> Instance {
    let model = VehicleFmu::new(Vehicle::default_car(), None, Path::new(".")).unwrap();
    let mut inst = Instance::new("derivatives", Box::new(model), Logger::capture("derivatives", true));
    assert_eq!(inst.setup_experiment(None, 0.0, None), Status::Ok);
    let v = vr(&inst, "fmu.initial_speed");
    assert_eq!(inst.set_real(&[v], &[speed]), Status::Ok);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    let inputs = [vr(&inst, "driver.sw_angle"), vr(&inst, "driver.drive_torque")];
    assert_eq!(inst.set_real(&inputs, &[sw, drive]), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

fn started(speed: f64) -> Instance {
    started_with(speed, 0.0, 0.0)
}

/// Worst difference, relative to each channel's peak, between the FMU stepped at `h` and the native run.
fn worst_against_native(with_derivatives: bool) -> f64 {
    let m = ramped_maneuver();
    let h = Vehicle::default_car().params.solver.step;
    let native = run(&Vehicle::default_car(), &m, Path::new("."), &RunOptions { sample_rate: Some(1.0 / h), progress: false }).unwrap();
    let (sw, drive) = (native.channel("driver.sw_angle").unwrap(), native.channel("driver.drive_torque").unwrap());
    let cols: Vec<Vec<f64>> = NAMES.iter().map(|n| native.channel(n).unwrap()).collect();
    let mut inst = started_with(m.initial_speed, sw[0], drive[0]);
    let (v_sw, v_drive) = (vr(&inst, "driver.sw_angle"), vr(&inst, "driver.drive_torque"));
    let vrs: Vec<u32> = NAMES.iter().map(|n| vr(&inst, n)).collect();
    let mut worst = 0.0f64;
    for k in 0..native.len() {
        assert_eq!(inst.set_real(&[v_sw, v_drive], &[sw[k], drive[k]]), Status::Ok);
        let mut out = vec![0.0; NAMES.len()];
        assert_eq!(inst.get_real(&vrs, &mut out), Status::Ok);
        for (j, c) in cols.iter().enumerate() {
            let scale = c.iter().fold(1e-9f64, |a, b| a.max(b.abs()));
            worst = worst.max((out[j] - c[k]).abs() / scale);
        }
        if k + 1 < native.len() {
            if with_derivatives {
                let slopes = [(sw[k + 1] - sw[k]) / h, (drive[k + 1] - drive[k]) / h];
                assert_eq!(inst.set_real_input_derivatives(&[v_sw, v_drive], &[1, 1], &slopes), Status::Ok);
            }
            assert_eq!(inst.do_step(k as f64 * h, h, true), Status::Ok);
        }
    }
    worst
}

#[test]
fn with_input_derivatives_the_fmu_reproduces_the_native_ramped_run() {
    let with = worst_against_native(true);
    let held = worst_against_native(false);
    println!("worst relative difference to the native run: with input derivatives {with:.2e}, inputs held {held:.2e}");
    assert!(with < 1e-9, "{with}");
    // Without them the FMU holds the steering over each step, which the native run does not.
    assert!(held > 1e-4, "{held}");
}

#[test]
fn an_input_set_again_is_held_and_a_step_continues_the_ramp() {
    let mut inst = started(20.0);
    let v = vr(&inst, "driver.drive_torque");
    assert_eq!(inst.set_real(&[v], &[100.0]), Status::Ok);
    assert_eq!(inst.set_real_input_derivatives(&[v], &[1], &[50.0]), Status::Ok);
    assert_eq!(inst.do_step(0.0, 0.01, true), Status::Ok);
    let mut u = [0.0];
    assert_eq!(inst.get_real(&[v], &mut u), Status::Ok);
    // u(t_c + h) = 100 + 50·0.01.
    assert!((u[0] - 100.5).abs() < 1e-12, "{}", u[0]);
    assert_eq!(inst.set_real(&[v], &[80.0]), Status::Ok);
    assert_eq!(inst.do_step(0.01, 0.01, true), Status::Ok);
    assert_eq!(inst.get_real(&[v], &mut u), Status::Ok);
    assert_eq!(u[0], 80.0, "a value set without a derivative is held");
}

#[test]
fn input_derivative_misuse_is_refused() {
    let mut inst = started(20.0);
    let (v, out) = (vr(&inst, "driver.drive_torque"), vr(&inst, "wheel.FL.Fz"));
    assert_eq!(inst.set_real_input_derivatives(&[v], &[2], &[1.0]), Status::Error, "second derivative");
    assert!(inst.logger().records().last().unwrap().message.contains("only 1 is supported"));
    let mut inst = started(20.0);
    assert_eq!(inst.set_real_input_derivatives(&[out], &[1], &[1.0]), Status::Error, "an output");
    assert!(inst.logger().records().last().unwrap().message.contains("is not an input"));
    let mut inst = started(20.0);
    assert_eq!(inst.set_real_input_derivatives(&[v], &[1], &[f64::NAN]), Status::Error, "not finite");
    // Before fmi2EnterInitializationMode (state Instantiated) the call is not allowed.
    let model = VehicleFmu::new(Vehicle::default_car(), None, Path::new(".")).unwrap();
    let mut inst = Instance::new("early", Box::new(model), Logger::capture("early", true));
    assert_eq!(inst.set_real_input_derivatives(&[v], &[1], &[1.0]), Status::Error, "before initialisation");
}
