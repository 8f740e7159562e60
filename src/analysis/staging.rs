//! The thesis's separation of static and dynamic parameters for any experiment (`fit EXPERIMENT --staged`):
//! the static parameters are identified first on the quasi-static part of the record, then the dynamic ones on
//! the whole record with the static ones held (as `bench_fit` does for the suspension bench with its separate
//! triangle and sweep records).
//!
//! - Quasi-static samples: where every driving input's acceleration |d²u/dt²| stays below `QUASI_STATIC_RATE`
//!   (20 %) of its peak (the 99th percentile, so the turning points of a triangle do not set it) for a run of at
//!   least `MIN_RUN` (2 %) of the record: ramps, holds, constant-rate sweeps and the slow start of a chirp (the
//!   slow steering sweep before a weave, the pad pressed to its load before a sweep).
//! - Static parameters: those whose sensitivity (RMS of ∂ŷ/∂θ per sample) over the quasi-static samples is at
//!   least `STATIC_SHARE` (half) of that over the rest — stiffnesses, friction levels, the assist curve; a
//!   damping's sensitivity scales with the rate and falls far below.
//!
//! Limits: the split is by the first-order sensitivity at the start values; a parameter the quasi-static part
//! excites weakly but the dynamic part strongly is dynamic even if it is "static" by name (a stiffness seen
//! mostly through a resonance).

/// Acceleration below which an input counts as quasi-static, as a share of its peak acceleration.
pub const QUASI_STATIC_RATE: f64 = 0.2;
/// Sensitivity over the quasi-static samples, relative to the rest, above which a parameter is static.
pub const STATIC_SHARE: f64 = 0.5;

/// Per time sample: true where every input's acceleration |d²u/dt²| is below `QUASI_STATIC_RATE` of its peak
/// (the 99th percentile), for at least `MIN_RUN` consecutive samples: ramps, holds and slow sweeps, not the
/// turning points of a triangle nor the fast part of a chirp.
pub fn quasi_static_mask(inputs: &[Vec<f64>]) -> Vec<bool> {
    let n = inputs.iter().map(|u| u.len()).min().unwrap_or(0);
    let mut mask = vec![true; n];
    for u in inputs {
        let accel: Vec<f64> = (0..n).map(|k| if k == 0 || k + 1 >= n { 0.0 } else { (u[k + 1] - 2.0 * u[k] + u[k - 1]).abs() }).collect();
        let mut sorted = accel.clone();
        sorted.sort_by(f64::total_cmp);
        let peak = sorted.get((0.99 * (n.max(1) - 1) as f64) as usize).copied().unwrap_or(0.0);
        if peak <= 0.0 {
            continue; // a constant or linear input is quasi-static everywhere
        }
        for (m, a) in mask.iter_mut().zip(&accel) {
            *m &= *a < QUASI_STATIC_RATE * peak;
        }
    }
    // Keep only runs of at least MIN_RUN of the record.
    let min_run = (MIN_RUN * n as f64).ceil() as usize;
    let mut k = 0;
    while k < n {
        if !mask[k] {
            k += 1;
            continue;
        }
        let end = (k..n).find(|&j| !mask[j]).unwrap_or(n);
        if end - k < min_run {
            mask[k..end].iter_mut().for_each(|m| *m = false);
        }
        k = end;
    }
    mask
}

/// Shortest run of quasi-static samples kept, as a share of the record.
pub const MIN_RUN: f64 = 0.02;

/// True when the sensitivity column (stacked channel segments over the same time samples as `mask`) is at least
/// `STATIC_SHARE` as large per sample on the quasi-static samples as on the others.
pub fn is_static(column: &[f64], mask: &[bool]) -> bool {
    let n = mask.len().max(1);
    let (mut qs, mut nq, mut dy, mut nd) = (0.0, 0usize, 0.0, 0usize);
    for (k, v) in column.iter().enumerate() {
        if mask[k % n] {
            qs += v * v;
            nq += 1;
        } else {
            dy += v * v;
            nd += 1;
        }
    }
    let rms = |s: f64, c: usize| (s / c.max(1) as f64).sqrt();
    // A parameter the record does not excite at all is left to the dynamic stage (where it stays put).
    rms(qs, nq) > 0.0 && rms(qs, nq) >= STATIC_SHARE * rms(dy, nd)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_slow_ramp_before_a_fast_sine_is_the_quasi_static_part() {
        // 1 s ramp at 1 unit/s, then a 10 Hz sine of amplitude 1 (peak rate 62.8/s), 1 kHz.
        let u: Vec<f64> = (0..3000)
            .map(|k| {
                let t = k as f64 * 1e-3;
                if t < 1.0 {
                    t
                } else {
                    1.0 + (2.0 * std::f64::consts::PI * 10.0 * (t - 1.0)).sin()
                }
            })
            .collect();
        let m = quasi_static_mask(&[u]);
        assert!(m[1..999].iter().all(|q| *q), "the ramp is quasi-static");
        // The sine's moments of small acceleration ((2/π) asin(0.2) = 13 % of it) come in runs of 6 samples,
        // far below the shortest run kept (2 % of the record): none of the sine is quasi-static.
        assert!(m[1001..].iter().all(|q| !*q), "the sine is dynamic");
        // A stiffness-like column (the same on both parts) is static; a damping-like one (∝ rate) is not.
        let rate: Vec<f64> =
            (0..3000).map(|k| if k < 1000 { 1.0 } else { 62.8 * (2.0 * std::f64::consts::PI * 10.0 * (k - 1000) as f64 * 1e-3).cos() }).collect();
        assert!(is_static(&vec![1.0; 3000], &m) && !is_static(&rate, &m));
    }
}
