//! Rigs: test set-ups with prescribed inputs and measured outputs (docs/architecture.md §7).
pub mod derivative;
pub mod kc_rig;
pub mod steering_rig;
pub mod suspension_bench;
pub mod tire_rig;

/// Rate of a uniformly sampled, noise-free history: the five-point Savitzky–Golay derivative (`derivative`).
pub fn rate(x: &[f64], dt: f64) -> Vec<f64> {
    derivative::apply(x, dt, 2).1
}
