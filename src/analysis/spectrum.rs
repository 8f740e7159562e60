//! Residual spectrum and its coherence with the inputs (docs/diagnosis.md §0: "where it fails" in frequency): Welch
//! estimates with a Hann window and 50 % overlap.
//!
//! For segments x_m of L samples (a power of two), window w, U = Σ w²: X_m(f_j) = Σ_k w_k x_m[k] e^{−2πijk/L}
//! (unscaled, j = 0 … L/2, by the real-input forward FFT of `realfft`),
//! one-sided auto and cross spectral densities P_xy(f_j) = (2 dt/(U M)) Σ_m X_m(f_j) conj(Y_m(f_j)) (factor 1
//! at f = 0 and Nyquist), f_j = j/(L dt), and the magnitude-squared coherence γ²_xy = |P_xy|²/(P_xx P_yy) ∈ [0, 1].
//! Significance: for a residual independent of the input, P(γ² > 1 − α^{1/(M_eff−1)}) = α (Carter, Knapp &
//! Nuttall 1973, for M_eff independent segments; with 50 % overlap the Hann segments are nearly independent,
//! M_eff ≈ M is used). References: Welch, IEEE Trans. AU-15 (1967); Bendat & Piersol, *Random Data*, 4th ed.,
//! ch. 9 (coherence, bias ≈ (1 − γ²)²/M).
//! Limits: L = the largest power of two with at least 8 segments (≥ 16 samples); the mean of each segment is
//! removed (so f = 0 says nothing); no prewhitening.

use realfft::num_complex::Complex;
use realfft::RealFftPlanner;
use serde::Serialize;

/// One-sided spectra of a set of signals sampled together, from the same Welch segments.
struct Segments {
    len: usize,
    count: usize,
    dt: f64,
    /// Per signal, per segment: the windowed transform X_m(f_j), j = 0 … L/2.
    transforms: Vec<Vec<Vec<Complex<f64>>>>,
    window_power: f64,
}

fn hann(l: usize) -> Vec<f64> {
    (0..l).map(|k| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * k as f64 / l as f64).cos()).collect()
}

/// Segment length: the largest power of two giving at least 8 half-overlapping segments.
fn segment_length(n: usize) -> Option<usize> {
    let mut l = 1usize << (usize::BITS - 1 - (n.max(1)).leading_zeros());
    while l >= 16 {
        if (n - l) / (l / 2) + 1 >= 8 {
            return Some(l);
        }
        l /= 2;
    }
    None
}

impl Segments {
    fn new(signals: &[&[f64]], dt: f64) -> Option<Segments> {
        let n = signals.iter().map(|s| s.len()).min()?;
        let len = segment_length(n)?;
        let hop = len / 2;
        let count = (n - len) / hop + 1;
        let w = hann(len);
        let window_power = w.iter().map(|v| v * v).sum();
        let forward = RealFftPlanner::<f64>::new().plan_fft_forward(len);
        let mut scratch = forward.make_scratch_vec();
        let transforms = signals
            .iter()
            .map(|x| {
                (0..count)
                    .map(|m| {
                        let seg = &x[m * hop..m * hop + len];
                        let mean = seg.iter().sum::<f64>() / len as f64;
                        let mut windowed: Vec<f64> = seg.iter().zip(&w).map(|(v, w)| (v - mean) * w).collect();
                        let mut x = forward.make_output_vec();
                        forward.process_with_scratch(&mut windowed, &mut x, &mut scratch).expect("buffers from the plan");
                        x
                    })
                    .collect()
            })
            .collect();
        Some(Segments { len, count, dt, transforms, window_power })
    }

    fn frequencies(&self) -> Vec<f64> {
        (0..=self.len / 2).map(|j| j as f64 / (self.len as f64 * self.dt)).collect()
    }

    /// Cross spectral density of signals a and b (re, im), one-sided.
    fn csd(&self, a: usize, b: usize) -> Vec<(f64, f64)> {
        let scale = 2.0 * self.dt / (self.window_power * self.count as f64);
        (0..=self.len / 2)
            .map(|j| {
                let (mut re, mut im) = (0.0, 0.0);
                for m in 0..self.count {
                    let (x, y) = (self.transforms[a][m][j], self.transforms[b][m][j]);
                    re += x.re * y.re + x.im * y.im;
                    im += x.im * y.re - x.re * y.im;
                }
                let edge = if j == 0 || j == self.len / 2 { 0.5 } else { 1.0 };
                (re * scale * edge, im * scale * edge)
            })
            .collect()
    }

    fn psd(&self, a: usize) -> Vec<f64> {
        self.csd(a, a).into_iter().map(|(re, _)| re).collect()
    }

    fn coherence(&self, a: usize, b: usize) -> Vec<f64> {
        let (pa, pb) = (self.psd(a), self.psd(b));
        self.csd(a, b)
            .iter()
            .zip(pa.iter().zip(&pb))
            .map(|((re, im), (x, y))| if *x > 0.0 && *y > 0.0 { ((re * re + im * im) / (x * y)).min(1.0) } else { 0.0 })
            .collect()
    }
}

/// Welch one-sided PSD of x: (frequencies in Hz, density in unit²/Hz); None when x is too short (< 72 samples).
pub fn psd(x: &[f64], dt: f64) -> Option<(Vec<f64>, Vec<f64>)> {
    let s = Segments::new(&[x], dt)?;
    Some((s.frequencies(), s.psd(0)))
}

/// Welch magnitude-squared coherence of x and y: (frequencies, γ², segments averaged).
pub fn coherence(x: &[f64], y: &[f64], dt: f64) -> Option<(Vec<f64>, Vec<f64>, usize)> {
    let s = Segments::new(&[x, y], dt)?;
    Some((s.frequencies(), s.coherence(0, 1), s.count))
}

/// γ² that a residual independent of the input exceeds with probability α, for M averaged segments.
pub fn coherence_threshold(segments: usize, alpha: f64) -> f64 {
    1.0 - alpha.powf(1.0 / (segments.max(2) - 1) as f64)
}

/// The residual's power per octave band.
#[derive(Clone, Debug, Serialize)]
pub struct Band {
    pub f_low: f64,
    pub f_high: f64,
    /// Share of the residual's power (variance) in the band.
    pub share: f64,
}

/// Coherence of the residual with one input.
#[derive(Clone, Debug, Serialize)]
pub struct InputCoherence {
    pub input: String,
    /// Largest γ² and its frequency (Hz), above f = 0.
    pub peak: f64,
    pub peak_hz: f64,
    /// Share of the residual's power that is linearly coherent with the input, Σ γ² P_rr / Σ P_rr (≈ 1/M
    /// for a residual independent of it).
    pub coherent_share: f64,
    /// The 1 % significance level of γ² for the segments averaged (a conservative bound for the share).
    pub threshold: f64,
}

/// Where in frequency the residual sits and how much of it the inputs explain linearly.
#[derive(Clone, Debug, Serialize)]
pub struct ResidualSpectrum {
    /// Frequency of the largest residual PSD (Hz).
    pub peak_hz: f64,
    pub bands: Vec<Band>,
    pub coherence: Vec<InputCoherence>,
    pub segments: usize,
}

/// The residual's spectrum in octave bands from the lowest resolved frequency to Nyquist, and its coherence with
/// each input; None when the record is too short for a spectral estimate.
pub fn residual_spectrum(residual: &[f64], inputs: &[(&str, &[f64])], dt: f64) -> Option<ResidualSpectrum> {
    let mut signals: Vec<&[f64]> = vec![residual];
    signals.extend(inputs.iter().map(|(_, u)| *u));
    let s = Segments::new(&signals, dt)?;
    let f = s.frequencies();
    let p = s.psd(0);
    let total: f64 = p.iter().skip(1).sum::<f64>().max(1e-300);
    let peak = (1..p.len()).max_by(|a, b| p[*a].total_cmp(&p[*b])).unwrap_or(1);
    let mut bands = Vec::new();
    let mut lo = f[1];
    let nyquist = f[f.len() - 1];
    while lo < nyquist {
        let hi = (2.0 * lo).min(nyquist);
        let share = (1..p.len()).filter(|&j| f[j] >= lo && (f[j] < hi || (hi == nyquist && f[j] <= hi))).map(|j| p[j]).sum::<f64>() / total;
        bands.push(Band { f_low: lo, f_high: hi, share });
        lo = hi;
    }
    let threshold = coherence_threshold(s.count, 0.01);
    let coherence = inputs
        .iter()
        .enumerate()
        .map(|(i, (name, _))| {
            let g = s.coherence(0, i + 1);
            let k = (1..g.len()).max_by(|a, b| g[*a].total_cmp(&g[*b])).unwrap_or(1);
            let coherent = g.iter().zip(&p).skip(1).map(|(g, p)| g * p).sum::<f64>() / total;
            InputCoherence { input: name.to_string(), peak: g[k], peak_hz: f[k], coherent_share: coherent, threshold }
        })
        .collect();
    Some(ResidualSpectrum { peak_hz: f[peak], bands, coherence, segments: s.count })
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn white(n: usize, sigma: f64, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                let (u1, u2): (f64, f64) = (rng.random::<f64>().max(1e-300), rng.random());
                sigma * (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
            })
            .collect()
    }

    #[test]
    fn white_noise_has_the_flat_one_sided_density_and_a_sine_peaks_at_its_frequency() {
        // One-sided PSD of white noise of variance σ² sampled at dt: 2σ²dt.
        let (dt, sigma) = (1e-3, 0.5);
        let (_, p) = psd(&white(1 << 16, sigma, 1), dt).unwrap();
        let mean = p[1..p.len() - 1].iter().sum::<f64>() / (p.len() - 2) as f64;
        assert!((mean / (2.0 * sigma * sigma * dt) - 1.0).abs() < 0.02, "{mean}");
        let x: Vec<f64> = (0..8192).map(|k| (2.0 * std::f64::consts::PI * 37.0 * k as f64 * dt).sin()).collect();
        let r = residual_spectrum(&x, &[], dt).unwrap();
        assert!((r.peak_hz - 37.0).abs() < 1.0, "{}", r.peak_hz);
        assert!((r.bands.iter().map(|b| b.share).sum::<f64>() - 1.0).abs() < 1e-9);
    }

    #[test]
    fn coherence_of_gain_plus_noise_is_the_closed_form_and_independent_noise_stays_below_threshold() {
        // y = g·x + n with white x, n: γ² = g²σx²/(g²σx² + σn²) at every frequency.
        let dt = 1e-3;
        let x = white(1 << 15, 1.0, 2);
        let n = white(1 << 15, 1.0, 3);
        let y: Vec<f64> = x.iter().zip(&n).map(|(a, b)| 2.0 * a + b).collect();
        let (_, g, m) = coherence(&x, &y, dt).unwrap();
        let mean = g[1..g.len() - 1].iter().sum::<f64>() / (g.len() - 2) as f64;
        assert!((mean - 0.8).abs() < 0.02, "γ² {mean}, segments {m}");
        // A residual 0.5 x − 0.5 n: half its power is coherent with x (the estimate is biased up by about
        // (1 − γ²)²/M_eff ≈ 0.03 with M_eff ≈ 8 effectively independent overlapped segments).
        let half: Vec<f64> = x.iter().zip(&n).map(|(a, b)| 0.5 * a - 0.5 * b).collect();
        let r = residual_spectrum(&half, &[("x", &x)], dt).unwrap();
        assert!((r.coherence[0].coherent_share - 0.53).abs() < 0.03, "{:?}", r.coherence[0]);
        // Independent noise: about 1/M, below the significance level.
        let r = residual_spectrum(&n, &[("x", &x)], dt).unwrap();
        let c = &r.coherence[0];
        assert!(c.coherent_share < 2.0 / r.segments as f64 && c.coherent_share < c.threshold, "{c:?}");
    }
}
