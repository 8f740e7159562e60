//! ISO/TS 18571 rating (`analysis::iso18571`) against the closed-form facts of docs/diagnosis.md §4: identical curves
//! rate 1; a pure time shift of n samples gives E_P = (ε_pN − n)/(ε_pN); a constant +5 % amplitude error on a
//! piecewise-constant curve (where DTW cannot re-match) gives E_M = 1 − 0.05/0.5 = 0.9; a constant offset of
//! 0.2·max|T| (between the inner 0.05 and outer 0.5 corridors) gives Z = ((0.5−0.2)/(0.5−0.05))² = 4/9.
//! Also: the banded DTW leaves identical curves on the diagonal, and long records are block-averaged.
use wheelload::analysis::iso18571::{corridor, dtw_band, magnitude, phase, rate, IsoOptions};

fn pulse(t: f64) -> f64 {
    // Smooth pulse of width ~0.15 s centred at 0.5 s.
    (-((t - 0.5) / 0.04).powi(2)).exp()
}

fn sampled(n: usize, dt: f64, delay: f64) -> Vec<f64> {
    (0..n).map(|k| pulse(k as f64 * dt - delay)).collect()
}

#[test]
fn identical_curves_rate_one() {
    let t = sampled(1000, 1e-3, 0.0);
    let r = rate(&t, &t, &IsoOptions::default());
    assert_eq!((r.corridor, r.phase, r.magnitude, r.slope, r.shift), (1.0, 1.0, 1.0, 1.0, 0));
    assert!((r.rating - 1.0).abs() < 1e-12);
    assert_eq!(r.grade, "excellent");
}

#[test]
fn pure_time_shift_gives_the_phase_formula() {
    let n = 1000;
    let o = IsoOptions::default();
    for shift in [5usize, 20, 60] {
        let t = sampled(n, 1e-3, 0.0);
        let c = sampled(n, 1e-3, shift as f64 * 1e-3);
        let (got, ep) = phase(&c, &t, &o);
        let lim = 0.2 * n as f64;
        assert_eq!(got, shift as i64, "shift found");
        let want = (lim - shift as f64) / lim;
        assert!((ep - want).abs() < 1e-12, "E_P {ep} vs {want}");
        // After the shift the curves coincide: E_M and E_S are 1 up to the truncation.
        let r = rate(&c, &t, &o);
        assert!(r.magnitude > 0.999 && r.slope > 0.999, "{r:?}");
    }
    // Model leading the test: negative shift.
    let t = sampled(n, 1e-3, 0.0);
    let c = sampled(n, 1e-3, -0.01);
    assert_eq!(phase(&c, &t, &o).0, -10);
}

#[test]
fn constant_amplitude_error_gives_magnitude_0_9() {
    // Square wave with levels 1 and 2: every DTW match pairs equal levels, so |Cw−Tw| = 0.05|Tw| exactly.
    let t: Vec<f64> = (0..800).map(|k| if (k / 100) % 2 == 0 { 1.0 } else { 2.0 }).collect();
    let c: Vec<f64> = t.iter().map(|v| 1.05 * v).collect();
    let em = magnitude(&c, &t, &IsoOptions::default());
    assert!((em - 0.9).abs() < 1e-12, "E_M = {em}");
    // On a smooth pulse DTW re-matches flank samples and absorbs most of the error (documented limit).
    let t = sampled(1000, 1e-3, 0.0);
    let c: Vec<f64> = t.iter().map(|v| 1.05 * v).collect();
    let r = rate(&c, &t, &IsoOptions::default());
    assert!(r.magnitude > 0.9 && r.magnitude <= 1.0, "{r:?}");
    assert!((r.slope - (1.0 - 0.05 / 2.0)).abs() < 1e-9, "E_S = 1 − 0.05/2: {}", r.slope);
    assert_eq!(r.corridor, 1.0);
}

#[test]
fn corridor_between_inner_and_outer_by_hand() {
    let t = sampled(1000, 1e-3, 0.0);
    let tmax = t.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let c: Vec<f64> = t.iter().map(|v| v + 0.2 * tmax).collect();
    let z = corridor(&c, &t, &IsoOptions::default());
    let want = ((0.5 - 0.2) / (0.5 - 0.05f64)).powi(2);
    assert!((z - want).abs() < 1e-12, "Z {z} vs {want}");
}

#[test]
fn banded_dtw_and_downsampling() {
    let t = sampled(500, 2e-3, 0.0);
    let (cw, tw) = dtw_band(&t, &t, 50);
    assert_eq!(cw.len(), t.len());
    assert_eq!(cw, tw);
    let long = sampled(10_000, 1e-4, 0.0);
    let r = rate(&long, &long, &IsoOptions::default());
    assert_eq!(r.downsampled_by, 5);
    assert!((r.rating - 1.0).abs() < 1e-12);
}
