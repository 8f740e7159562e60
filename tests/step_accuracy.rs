//! Accuracy of the default integration step on the native manoeuvres (issue 2's criterion): the wheel loads at
//! the default step stay within 1 % of their range (RMS) of a run at a quarter of that step, and converge
//! with the integrator's order where nothing is held over a step, because open-loop inputs ramp within each step
//! and the closed-loop driver samples at its own fixed period (`sim::run`). Also: the recording rate does not
//! change the simulation.

use wheelload::model::vehicle::Vehicle;
use wheelload::sim::maneuver;
use wheelload::sim::record::Record;
use wheelload::sim::run::{run, RunOptions};

/// A run of a built-in manoeuvre at step `h` with the default car, recording at 400 Hz (every sample instant is a step of 2.5 ms,
/// 1.25 ms and 0.625 ms alike, so the runs are compared at the very same instants).
fn at_step(name: &str, h: f64) -> Record {
    at_step_of(&Vehicle::default_car(), name, h)
}

fn at_step_of(vehicle: &Vehicle, name: &str, h: f64) -> Record {
    let mut v = vehicle.clone();
    v.set(&format!("solver.step={h}")).unwrap();
    let (m, dir) = maneuver::load(name).unwrap();
    run(&v, &m, &dir, &RunOptions { sample_rate: Some(400.0), progress: false }).unwrap()
}

fn default_step() -> f64 {
    Vehicle::default_car().params.solver.step
}

#[test]
fn default_step_keeps_the_wheel_loads_within_one_percent_of_a_quarter_step() {
    let h = default_step();
    // Open-loop steering, path following with speed control, braking to a standstill held by the brakes.
    for name in ["iso7401_step", "iso3888_lane_change", "braking"] {
        let (change, channel) = at_step(name, h).wheel_load_change(&at_step(name, h / 4.0));
        assert!(change < 0.01, "{name}: {channel} changes by {change:.2e} of its range against h/4");
    }
}

#[test]
fn open_loop_inputs_keep_the_integrators_order() {
    // With the error e·h^p, the change against h/4 over the change against h/2 is (1 − 4^−p)/(1 − 2^−p):
    // 1.5 for p = 1 (what inputs held over each step give), 1.125 for the default third-order method. The one
    // per-step hold left in the model is the compliance's (tyre forces of the step's start, see
    // `suspension::kinematics`): first order, about 2e-4 of range at the default step. Without it the step
    // steer (open-loop steering ramp, speed held by the sampled driver) converges at third order.
    let mut v = Vehicle::default_car();
    for axle in ["front", "rear"] {
        for k in [
            "toe_per_lateral_force",
            "toe_per_longitudinal_force",
            "steer_per_aligning_torque",
            "camber_per_lateral_force",
            "lateral_per_lateral_force",
            "longitudinal_per_longitudinal_force",
        ] {
            v.set(&format!("axle.{axle}.compliance.{k}=0")).unwrap();
        }
    }
    let h = default_step();
    let (base, half, quarter) = (at_step_of(&v, "iso7401_step", h), at_step_of(&v, "iso7401_step", h / 2.0), at_step_of(&v, "iso7401_step", h / 4.0));
    let (c4, channel) = base.wheel_load_change(&quarter);
    let c2 = base.wheel_load_change_of(&half, &channel);
    let ratio = c4 / c2;
    assert!(ratio < 1.2, "{channel}: change vs h/4 {c4:.3e}, vs h/2 {c2:.3e}, ratio {ratio:.3} (1.5 = first order)");
}

#[test]
fn the_recording_rate_does_not_change_the_simulation() {
    // The braking manoeuvre closes a loop on the measured deceleration: the driver reads it at its own
    // sample instants, not at the recorded ones.
    let (m, dir) = maneuver::load("braking").unwrap();
    let v = Vehicle::default_car();
    let coarse = run(&v, &m, &dir, &RunOptions { sample_rate: Some(100.0), progress: false }).unwrap();
    let fine = run(&v, &m, &dir, &RunOptions { sample_rate: Some(400.0), progress: false }).unwrap();
    let mut compared = 0;
    for (k, t) in coarse.time.iter().enumerate() {
        let j = fine.time.iter().position(|tf| (tf - t).abs() < 1e-9).expect("100 Hz instants are 400 Hz instants");
        assert_eq!(coarse.rows[k], fine.rows[j], "t = {t} s");
        compared += 1;
    }
    assert_eq!(compared, coarse.time.len());
}
