//! Benchmark: real-time factor of every built-in manoeuvre on one core at the default step, and how much the
//! wheel loads change against a quarter of that step (RMS difference over the channel's range, worst channel).
//! Run: `cargo run --release --example bench_maneuvers` (figures in docs/validation.md).

use std::time::Instant;
use wheelload::model::vehicle::Vehicle;
use wheelload::sim::assembly::{SteeringInput, VehicleModel};
use wheelload::sim::maneuver;
use wheelload::sim::run::{run, RunOptions};

fn main() {
    let mut base = Vehicle::default_car();
    // Arguments: an integration step (s) to benchmark instead of the default, `key=value` settings (e.g.
    // `solver.order=4`), `--all-effects` to switch every effect of the catalogue on, and built-in manoeuvre
    // names to benchmark only those.
    let mut only: Vec<String> = Vec::new();
    for arg in std::env::args().skip(1) {
        if maneuver::builtin().iter().any(|(n, _)| *n == arg) {
            only.push(arg);
        } else if arg == "--all-effects" {
            for e in wheelload::model::effects::CATALOGUE {
                base.set(&format!("effects.{}.enabled=true", e.name)).expect("effect");
            }
        } else if arg.contains('=') {
            base.set(&arg).expect("key=value");
        } else {
            base.set(&format!("solver.step={arg}")).expect("step");
        }
    }
    // The step the model integrates (the vehicle's step, divided where the ring carcass needs it), and
    // references at half and a quarter of it (the effects' accuracy criterion is h/4).
    let h = VehicleModel::new(&base, SteeringInput::Angle).expect("vehicle").step;
    let at_step = |f: f64| {
        let mut v = base.clone();
        v.set(&format!("solver.step={}", h * f)).unwrap();
        v
    };
    let (half, quarter) = (at_step(0.5), at_step(0.25));
    println!("{:<22} {:>9} {:>10} {:>12}   worst wheel-load change (RMS over range) against h/2 | h/4", "manoeuvre", "sim time", "wall", "x real time");
    let opt = RunOptions { sample_rate: Some(100.0), progress: false };
    // One untimed run first: the first timed manoeuvre would otherwise pay for cold caches and page faults.
    let (m, dir) = maneuver::load("ride_bump").unwrap();
    run(&base, &m, &dir, &opt).expect("warm-up run");
    for (name, _) in maneuver::builtin() {
        if !only.is_empty() && !only.iter().any(|o| o == name) {
            continue;
        }
        let (m, dir) = maneuver::load(name).unwrap();
        // Best of three runs: the machine's other load only ever adds time.
        let mut wall = f64::INFINITY;
        let mut rec = None;
        for _ in 0..3 {
            let t0 = Instant::now();
            match run(&base, &m, &dir, &opt) {
                Ok(r) => rec = Some(r),
                Err(e) => {
                    println!("{name:<22} failed: {e}");
                    break;
                }
            }
            wall = wall.min(t0.elapsed().as_secs_f64());
        }
        if rec.is_none() {
            continue;
        }
        // The accuracy runs record at every step of h, so the references (h/2, h/4) hold samples at the very same
        // instants: no interpolation between samples enters the comparison.
        let every_step = RunOptions { sample_rate: Some(1.0 / h), progress: false };
        let at_h = run(&base, &m, &dir, &every_step).unwrap();
        let w2 = at_h.wheel_load_change(&run(&half, &m, &dir, &every_step).unwrap());
        let w4 = at_h.wheel_load_change(&run(&quarter, &m, &dir, &every_step).unwrap());
        println!("{name:<22} {:>7.1} s {:>8.3} s {:>11.0}x   {:.2e} ({}) | {:.2e} ({})", m.duration, wall, m.duration / wall, w2.0, w2.1, w4.0, w4.1);
    }
    println!(
        "step h = {h} s (Runge-Kutta order {}), timed runs recording at 100 Hz, wall time best of 3; changes at every step of h",
        base.params.solver.order
    );
}
