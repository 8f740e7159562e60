//! Rates of measured channels: a measured travel drives the model through its value and its rate, and a raw
//! difference of a noisy record multiplies the sensor noise by 1/dt (20 µm rms at 1 kHz is 14 mm/s rms of rate,
//! 40 N of damper force at 3 kN s/m). The rate therefore comes from a Savitzky–Golay filter (a local least-squares
//! polynomial of degree 4 over 2m + 1 samples, differentiated; Savitzky & Golay, Anal. Chem. 36 (1964); Schafer,
//! IEEE Signal Process. Mag. 28(4) 2011 for its frequency response), whose window comes from the record:
//! 1. the Welch PSD of the channel (`analysis::spectrum`); its noise plateau is the median density over the top
//!    two fifths of the band (0.6–1 × Nyquist), if it is flat there (the medians of 0.6–0.8 and 0.8–1 within
//!    a factor 1.3), and σ² = plateau × f_Nyquist estimates the sensor noise (white noise of variance σ² has
//!    the one-sided density 2σ²dt); without a plateau the record has no measurable noise;
//! 2. the signal band ends at the highest frequency whose density stands 30× (15 dB) above the plateau;
//! 3. m is the widest window whose derivative gain and smoothing gain stay within 0.2 % of exact up to that
//!    frequency (the response of each window is computed, not taken from a rule of thumb): the record's own
//!    content passes, the noise above it does not.
//!
//! A clean record (no plateau above rounding) gets the narrowest window, five samples. The
//! value is smoothed by the same window, so value and rate stay consistent. Within m samples of either end the
//! polynomial is fitted to the first (last) 2m + 1 samples and evaluated at the sample's own position.

use crate::analysis::spectrum::psd;
use crate::sim::rigs::derivative::{apply, rows};
use serde::Serialize;

/// Gain tolerance over the signal band.
const TOLERANCE: f64 = 0.002;
/// The signal band ends where the density falls below this multiple of the noise plateau.
const ABOVE_PLATEAU: f64 = 30.0;
/// The density's fall across the top of the band (0.6–0.8 against 0.8–1 × Nyquist, medians) below which it
/// is a noise plateau: white noise gives 1 within the Welch scatter, a 1/f² content 1.6.
const FLAT: f64 = 1.3;
/// Widest half-window considered, in samples.
const MAX_HALF_WINDOW: usize = 200;

/// How a measured channel was differentiated, for the report.
#[derive(Debug, Clone, Serialize)]
pub struct Differentiator {
    pub channel: String,
    /// Half-window m (samples): the filter spans 2m + 1.
    pub half_window: usize,
    /// Highest frequency of the record's own content (Hz).
    pub signal_band_hz: f64,
    /// The sensor noise the plateau implies (channel units, rms).
    pub noise_std: f64,
}

/// A channel smoothed and differentiated, with how.
#[derive(Debug, Clone)]
pub struct Derived {
    pub value: Vec<f64>,
    pub rate: Vec<f64>,
    pub how: Differentiator,
}

/// Largest relative gain error of the centred window of half-width m up to normalised frequency `f` (cycles per
/// sample), for the derivative and the value.
fn gain_error(m: usize, f: f64) -> f64 {
    let (value, rate) = rows(m);
    let (cv, cr) = (&value[m], &rate[m]);
    (1..=32)
        .map(|k| {
            let w = 2.0 * std::f64::consts::PI * f * k as f64 / 32.0;
            let d: f64 = cr.iter().enumerate().map(|(i, c)| c * (w * (i as f64 - m as f64)).sin()).sum::<f64>() / w;
            let v: f64 = cv.iter().enumerate().map(|(i, c)| c * (w * (i as f64 - m as f64)).cos()).sum();
            (d - 1.0).abs().max((v - 1.0).abs())
        })
        .fold(0.0, f64::max)
}

/// The window for a record (see the module doc): (half-window, signal band in Hz, noise std).
fn choose(x: &[f64], dt: f64) -> (usize, f64, f64) {
    let nyquist = 0.5 / dt;
    let Some((freq, p)) = psd(x, dt) else { return (2, nyquist, 0.0) };
    let median = |lo: f64, hi: f64| {
        let mut band: Vec<f64> = freq.iter().zip(&p).filter(|(f, _)| **f >= lo * nyquist && **f <= hi * nyquist).map(|(_, p)| *p).collect();
        band.sort_by(f64::total_cmp);
        band.get(band.len() / 2).copied().unwrap_or(0.0)
    };
    let plateau = median(0.6, 1.0);
    // A plateau is noise only when it is flat: the record's own content still falling there (the harmonics of a
    // triangle's corners, 1/f²) is not noise, and such a record gets the narrowest window.
    let flat = median(0.6, 0.8) < FLAT * median(0.8, 1.0);
    if !(plateau > 0.0) || !flat {
        return (2, nyquist, 0.0);
    }
    let noise_std = (plateau * nyquist).sqrt();
    let band = freq.iter().zip(&p).filter(|(_, p)| **p > ABOVE_PLATEAU * plateau).map(|(f, _)| *f).fold(0.0, f64::max).max(freq[1]);
    let fn_norm = band * dt;
    // At least the five-point window (exact for quartics): more accurate than a central difference at every
    // frequency of the band, for a noise gain of the same order.
    let limit = MAX_HALF_WINDOW.min(x.len().saturating_sub(1) / 4).max(2);
    let mut m = 2;
    while m < limit && gain_error(m + 1, fn_norm) <= TOLERANCE {
        m += 1;
    }
    (m, band, noise_std)
}

/// The channel `name` (samples `x` at step `dt`) smoothed and differentiated with the window its record supports.
pub fn derive(name: &str, x: &[f64], dt: f64) -> Derived {
    let (m, band, noise_std) = choose(x, dt);
    let (value, rate) = apply(x, dt, m);
    Derived { value, rate, how: Differentiator { channel: name.to_string(), half_window: m, signal_band_hz: band, noise_std } }
}

/// `x` smoothed and differentiated with the window `how` chose for another record of the same channel.
pub fn derive_as(how: &Differentiator, x: &[f64], dt: f64) -> Derived {
    let (value, rate) = apply(x, dt, how.half_window);
    Derived { value, rate, how: how.clone() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::synthetic::normal;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn polynomial_of_the_degree_is_differentiated_exactly_up_to_the_ends() {
        let dt = 0.01;
        let x: Vec<f64> = (0..200).map(|k| (k as f64 * dt).powi(4) - 2.0 * (k as f64 * dt)).collect();
        let (_, r) = apply(&x, dt, 7);
        for (k, r) in r.iter().enumerate() {
            let t = k as f64 * dt;
            assert!((r - (4.0 * t.powi(3) - 2.0)).abs() < 1e-9, "k {k}: {r}");
        }
    }

    #[test]
    fn noisy_sine_rate_is_within_a_fraction_of_the_raw_difference_error() {
        // 2 Hz sine of 10 mm at 1 kHz with 20 µm rms noise: central differences give 14 mm/s rms of rate noise.
        let (dt, a, f) = (1e-3, 0.01, 2.0);
        let w = 2.0 * std::f64::consts::PI * f;
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let x: Vec<f64> = (0..20000).map(|k| a * (w * k as f64 * dt).sin() + 20e-6 * normal(&mut rng)).collect();
        let d = derive("x", &x, dt);
        let err = |r: &[f64]| (r.iter().enumerate().map(|(k, r)| (r - a * w * (w * k as f64 * dt).cos()).powi(2)).sum::<f64>() / r.len() as f64).sqrt();
        let central: Vec<f64> = (1..x.len() - 1).map(|k| (x[k + 1] - x[k - 1]) / (2.0 * dt)).collect();
        let raw = (central.iter().enumerate().map(|(k, r)| (r - a * w * (w * (k + 1) as f64 * dt).cos()).powi(2)).sum::<f64>() / central.len() as f64).sqrt();
        let sg = err(&d.rate);
        assert!((raw - 20e-6 / dt / 2f64.sqrt()).abs() < 0.05 * raw, "raw {raw}");
        assert!(sg < 0.05 * raw, "Savitzky–Golay {sg} vs raw {raw} (m = {})", d.how.half_window);
        assert!((d.how.noise_std / 20e-6 - 1.0).abs() < 0.15, "noise estimate {}", d.how.noise_std);
        assert!(d.how.signal_band_hz >= f && d.how.signal_band_hz < 20.0, "band {}", d.how.signal_band_hz);
    }

    #[test]
    fn clean_record_keeps_a_narrow_window() {
        let dt = 1e-3;
        let x: Vec<f64> = (0..20000).map(|k| 0.01 * (2.0 * std::f64::consts::PI * 40.0 * k as f64 * dt).sin()).collect();
        let d = derive("x", &x, dt);
        let w = 2.0 * std::f64::consts::PI * 40.0;
        let worst = d.rate[100..19900].iter().enumerate().map(|(k, r)| (r - 0.01 * w * (w * (k + 100) as f64 * dt).cos()).abs()).fold(0.0, f64::max);
        assert!(worst < 0.003 * 0.01 * w, "worst rate error {worst} (m = {})", d.how.half_window);
    }
}
