//! Benchmark: a vehicle-level refit with 6 free parameters on a 10 s manoeuvre (ISO 3888-1 double lane change
//! at 80 km/h, recorded every 6 ms with a hidden kingpin friction, 5 % yaw-inertia and −3 % steer-gain mismatch,
//! 1 % noise on yaw rate, a_y, steering torque and front wheel loads): the two base parameters, the friction
//! amplitude and three further keys. Best of three; prints the wall time and the fitted values.
//! Run: `cargo run --release --example bench_vehicle_fit` (figures in docs/validation.md).

use std::time::Instant;
use wheelload::analysis::add_effect::{fit_with_effect, report};
use wheelload::analysis::experiment;
use wheelload::analysis::synthetic::VehicleData;
use wheelload::model::vehicle::Vehicle;

fn main() {
    let dir = std::env::temp_dir().join(format!("wheelload-bench-vehicle-fit-{}", std::process::id()));
    let data = VehicleData {
        maneuver: "iso3888_lane_change",
        hidden: &["effects.kingpin_friction.enabled=true"],
        noise: 0.01,
        drift: wheelload::analysis::synthetic::DRIFT,
        seed: 3,
    };
    let e = experiment::load(&data.write(&Vehicle::default_car(), &dir).unwrap()).unwrap();
    let free: Vec<String> =
        ["steering.torsion_bar_rate", "steering.rack_damping", "axle.front.compliance.toe_per_lateral_force"].iter().map(|s| s.to_string()).collect();
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..3 {
        let t0 = Instant::now();
        let a = fit_with_effect(&e, "kingpin_friction", &free).unwrap();
        best = best.min(t0.elapsed().as_secs_f64());
        last = Some(a);
    }
    let a = last.unwrap();
    print!("{}", report(&a));
    println!(
        "{:.1} s manoeuvre, {} samples x {} channels, {} free parameters: refit {:.2} s (best of 3)",
        e.meas.time.last().copied().unwrap_or(0.0),
        e.meas.len(),
        e.spec.compare.len(),
        a.names.len(),
        best
    );
    let _ = std::fs::remove_dir_all(&dir);
}
