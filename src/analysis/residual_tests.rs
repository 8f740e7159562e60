//! The residual tests a user reads first (Ljung, *System Identification*, 2nd ed. 1999, §16.6, as MATLAB's `resid`
//! draws them): per compared channel, the autocorrelation of the re-tuned baseline's residual over the first lags
//! and its cross-correlation with the drive, each with the band a white residual independent of the drive stays
//! inside with 99 % probability. With a noisy drive the correlations its noise makes through the model are drawn
//! too: the diagnosis tests against them, not against zero.

use crate::analysis::diagnose::autocorrelation;
use serde::Serialize;

/// Two-sided 99 % point of the standard normal distribution (`resid`'s default confidence).
pub const Z_99: f64 = 2.5758;

/// Lags shown, in samples, each side.
pub const LAGS: usize = 25;

/// Lags over which the input's and the residual's autocorrelations enter the cross-correlation's band.
const BAND_LAGS: usize = 100;

/// A correlation function over lags (samples), its 99 % band and what a known coloured part makes of it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Correlation {
    pub lags: Vec<i64>,
    pub values: Vec<f64>,
    /// Half-width of the 99 % band (the same at every lag).
    pub band: f64,
    /// The correlation the drive's noise through the model makes (when the drive is noisy), else empty.
    pub expected: Vec<f64>,
}

impl Correlation {
    /// Lags where the value less the expected part leaves the band.
    pub fn outside(&self) -> usize {
        (0..self.lags.len()).filter(|&i| (self.values[i] - self.expected.get(i).copied().unwrap_or(0.0)).abs() > self.band).count()
    }
}

/// The two tests of one compared channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResidualTests {
    pub channel: String,
    /// The drive the cross-correlation is taken with.
    pub input: String,
    /// Sample step (s): lag × dt is the lag in seconds.
    pub dt: f64,
    /// Degree of the slow shapes removed from the residual before the tests (`drift::describe`).
    pub slow_degree: usize,
    pub samples: usize,
    /// ρ_e(τ), τ = 1..=LAGS (ρ_e(0) = 1).
    pub autocorrelation: Correlation,
    /// ρ_eu(τ) = Σ e_k u_{k−τ} / (N σ_e σ_u), τ = −LAGS..=LAGS (a positive lag: the residual after the input).
    pub cross_correlation: Correlation,
}

fn centred(x: &[f64]) -> Vec<f64> {
    let m = x.iter().sum::<f64>() / x.len().max(1) as f64;
    x.iter().map(|v| v - m).collect()
}

/// Σ a_k b_{k−τ} / N over the overlap, τ of either sign.
fn cross(a: &[f64], b: &[f64], tau: i64) -> f64 {
    let n = a.len().min(b.len());
    let sum: f64 = if tau >= 0 {
        let t = tau as usize;
        (t..n).map(|k| a[k] * b[k - t]).sum()
    } else {
        let t = (-tau) as usize;
        (0..n.saturating_sub(t)).map(|k| a[k] * b[k + t]).sum()
    };
    sum / n.max(1) as f64
}

/// The tests of residual `r` (one channel, its slow shapes of `slow_degree` removed) against drive `u`; `noise` = (a realisation of the drive noise through the
/// model, the drive noise that made it), when the drive is noisy.
pub fn of(channel: &str, input: &str, r: &[f64], u: &[f64], dt: f64, slow_degree: usize, noise: Option<(&[f64], &[f64])>) -> ResidualTests {
    let n = r.len().min(u.len());
    let (e, uc) = (centred(&r[..n]), centred(&u[..n]));
    let (se, su) = (cross(&e, &e, 0).sqrt(), cross(&uc, &uc, 0).sqrt());
    let band_acf = Z_99 / (n.max(1) as f64).sqrt();
    let known = noise.map(|(part, drive_noise)| (centred(&part[..n.min(part.len())]), centred(&drive_noise[..n.min(drive_noise.len())])));
    let auto_expected = known.as_ref().map_or(Vec::new(), |(p, _)| {
        let scale = cross(p, p, 0) / (se * se).max(1e-300);
        autocorrelation(p, LAGS).into_iter().skip(1).map(|v| v * scale).collect()
    });
    let lags: Vec<i64> = (-(LAGS as i64)..=LAGS as i64).collect();
    let norm = (se * su).max(1e-300);
    let cross_values: Vec<f64> = lags.iter().map(|&t| cross(&e, &uc, t) / norm).collect();
    let cross_expected = known.as_ref().map_or(Vec::new(), |(p, w)| lags.iter().map(|&t| cross(p, w, t) / norm).collect());
    // Under independence var ρ̂_eu(τ) ≈ (1/N) Σ_k ρ_e(k) ρ_u(k) (Ljung §16.6): a coloured residual against a
    // coloured input widens the band; white residual: 1/N.
    let (re, ru) = (autocorrelation(&e, BAND_LAGS), autocorrelation(&uc, BAND_LAGS));
    let sum = re[0] * ru[0] + 2.0 * (1..re.len().min(ru.len())).map(|k| re[k] * ru[k]).sum::<f64>();
    let band_ccf = Z_99 * (sum.max(1.0) / n.max(1) as f64).sqrt();
    ResidualTests {
        channel: channel.to_string(),
        input: input.to_string(),
        dt,
        slow_degree,
        samples: n,
        autocorrelation: Correlation {
            lags: (1..=LAGS as i64).collect(),
            values: autocorrelation(&e, LAGS)[1..].to_vec(),
            band: band_acf,
            expected: auto_expected,
        },
        cross_correlation: Correlation { lags, values: cross_values, band: band_ccf, expected: cross_expected },
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::synthetic::normal;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    fn white(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| normal(&mut rng)).collect()
    }

    #[test]
    fn white_noise_stays_in_its_band_and_a_lagged_copy_of_the_input_leaves_it_at_its_lag() {
        let n = 20_000;
        let u = white(n, 1);
        let e = white(n, 2);
        let t = of("y", "u", &e, &u, 1e-3, 0, None);
        // 99 % bands: of 25 + 51 lags about 0.8 leave by chance; more than 4 is below 1e-3 probability.
        assert!(t.autocorrelation.outside() + t.cross_correlation.outside() <= 4, "{t:?}");
        assert!((t.autocorrelation.band - Z_99 / (n as f64).sqrt()).abs() < 1e-12);
        // The residual holds 0.2 of the input 3 samples late: ρ_eu(3) = 0.2/√(1 + 0.04), far outside the band.
        let e2: Vec<f64> = (0..n).map(|k| e[k] + if k >= 3 { 0.2 * u[k - 3] } else { 0.0 }).collect();
        let t2 = of("y", "u", &e2, &u, 1e-3, 0, None);
        let i3 = t2.cross_correlation.lags.iter().position(|&l| l == 3).unwrap();
        assert!((t2.cross_correlation.values[i3] - 0.2 / 1.04f64.sqrt()).abs() < 0.02, "{}", t2.cross_correlation.values[i3]);
        assert!(t2.cross_correlation.values[i3] > 10.0 * t2.cross_correlation.band);
        assert!((1..=4).contains(&t2.cross_correlation.outside()), "lag 3 and at most chance besides");
    }

    #[test]
    fn a_coloured_input_and_residual_widen_the_cross_correlation_band_as_their_autocorrelations_say() {
        // AR(1) input and residual with a = 0.9: Σ_k ρ_e ρ_u = (1 + a²)/(1 − a²) = 9.53, the band √9.53 = 3.09× wider.
        let n = 40_000;
        let ar = |w: Vec<f64>| -> Vec<f64> {
            let mut x = 0.0;
            w.into_iter()
                .map(|v| {
                    x = 0.9 * x + v;
                    x
                })
                .collect()
        };
        let (u, e) = (ar(white(n, 3)), ar(white(n, 4)));
        let t = of("y", "u", &e, &u, 1e-3, 0, None);
        let ratio = t.cross_correlation.band / (Z_99 / (n as f64).sqrt());
        assert!((ratio - 9.526f64.sqrt()).abs() < 0.25, "ratio {ratio}");
    }
}
