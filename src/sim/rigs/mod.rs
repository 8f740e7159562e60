//! Rigs: test set-ups with prescribed inputs and measured outputs (docs/architecture.md §7).
pub mod kc_rig;
pub mod steering_rig;
pub mod suspension_bench;
pub mod tire_rig;

/// Central-difference rate of a uniformly sampled signal (one-sided at the ends).
pub fn rate(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            if n < 2 {
                0.0
            } else if k == 0 {
                (x[1] - x[0]) / dt
            } else if k == n - 1 {
                (x[k] - x[k - 1]) / dt
            } else {
                (x[k + 1] - x[k - 1]) / (2.0 * dt)
            }
        })
        .collect()
}
