//! Uniaxial suspension bench (thesis ch. 4): the corner is fixed at the body, an actuator moves the wheel
//! centre through a prescribed travel history z(t); the bench measures the vertical force at the wheel
//! (spring, damper and the switched-on suspension effects; anti-roll bar disconnected, unsprung inertia
//! excluded as a force-corrected bench reports it).

use crate::model::corner::Corner;
use crate::model::effects::EffectState;
use crate::sim::assembly::VehicleModel;

/// Force at the wheel for each sample of a travel history sampled at `dt` (travel rate by the five-point
/// derivative, `rigs::rate`: a prescribed, noise-free history; a measured one is differentiated by the analysis,
/// `analysis::differentiate`, and run with [`run_with_rate`]).
pub fn run(model: &VehicleModel, corner: Corner, travel: &[f64], dt: f64) -> Vec<f64> {
    run_with_rate(model, corner, travel, &super::rate(travel, dt), dt)
}

/// As [`run`], with the travel rate given. The effects' memory advances sample by sample with the rate at the
/// end of each interval, as the vehicle advances it after each step.
pub fn run_with_rate(model: &VehicleModel, corner: Corner, travel: &[f64], rate: &[f64], dt: f64) -> Vec<f64> {
    let n = travel.len();
    let mut st = EffectState::default();
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        out.push(model.bench_force(corner, travel[k], rate[k], &st, dt));
        let next = (k + 1).min(n - 1);
        model.bench_update(corner, travel[next], rate[next], dt, &mut st);
    }
    out
}

/// A triangle wave of amplitude `a` (m) and travel speed `v` (m/s), starting at 0 going up, `cycles` long.
pub fn triangle(a: f64, v: f64, cycles: f64, dt: f64) -> Vec<f64> {
    let period = 4.0 * a / v;
    let n = (cycles * period / dt).round() as usize;
    (0..=n)
        .map(|k| {
            let p = (k as f64 * dt / period).fract();
            let x = if p < 0.25 {
                4.0 * p
            } else if p < 0.75 {
                2.0 - 4.0 * p
            } else {
                4.0 * p - 4.0
            };
            a * x
        })
        .collect()
}

/// Sine sweeps at several amplitudes (m), each a linear chirp from f0 to f1 (Hz) over `duration` seconds,
/// one after the other with 1 s rest between them.
pub fn sweeps(amplitudes: &[f64], f0: f64, f1: f64, duration: f64, dt: f64) -> Vec<f64> {
    let mut z = Vec::new();
    for &a in amplitudes {
        let n = (duration / dt).round() as usize;
        for k in 0..n {
            let t = k as f64 * dt;
            let phase = 2.0 * std::f64::consts::PI * (f0 * t + 0.5 * (f1 - f0) / duration * t * t);
            z.push(a * phase.sin());
        }
        z.extend(std::iter::repeat_n(0.0, (1.0 / dt).round() as usize));
    }
    z
}

/// The built-in programs a user can start from.
pub fn program(name: &str, dt: f64) -> Result<Vec<f64>, String> {
    match name {
        // Quasi-static: ±40 mm at 2 mm/s, two cycles (static characteristic and friction loop).
        "triangle" => Ok(triangle(0.04, 0.002, 2.0, dt)),
        // Dynamic: chirps 0.5 → 15 Hz over 20 s at 5, 10 and 20 mm.
        "sweep" => Ok(sweeps(&[0.005, 0.010, 0.020], 0.5, 15.0, 20.0, dt)),
        other => Err(format!("unknown suspension_bench program '{other}' (triangle, sweep)")),
    }
}
