//! Sensor nuisances of a record: what the acquisition adds between the physics and the samples, estimated with
//! the base parameters and reported, never taken for a physical effect (docs/diagnosis.md §3).
//! - Delay: a compared channel sampled later than the drive (anti-alias filters, a skew between two
//!   acquisition cards) reads ŷ(t − τ); τ is a free parameter of the re-tune within ±[`MAX_DELAY_MS`], applied
//!   to the model's response by cubic (Catmull–Rom) interpolation between samples, so it is sub-sample. The model
//!   is not re-run for it: a shift of the response it already computed.
//! - Offset and slow drift: `analysis::drift`.
//! - Gain: on the suspension bench a gain error of the force channel scales the spring and the damper forces
//!   alike, which the base parameters already do; it is not told from them and not estimated separately. A
//!   vehicle test's channel whose sensor declares `estimate_gain` gets a free gain (`vehicle_sensors`).

use serde::Serialize;

/// Largest delay estimated, either way (ms).
pub const MAX_DELAY_MS: f64 = 10.0;

/// `y` (samples at step `dt`) as read by a sensor lagging by `tau` seconds: y(t_k − τ), held at the ends.
pub fn delayed(y: &[f64], dt: f64, tau: f64) -> Vec<f64> {
    let n = y.len();
    if n < 2 || tau == 0.0 {
        return y.to_vec();
    }
    let at = |i: isize| y[i.clamp(0, n as isize - 1) as usize];
    (0..n)
        .map(|k| {
            let x = k as f64 - tau / dt;
            let i = x.floor();
            let u = x - i;
            let i = i as isize;
            let (p0, p1, p2, p3) = (at(i - 1), at(i), at(i + 1), at(i + 2));
            // Catmull–Rom: exact for quadratics, continuous slope between samples.
            p1 + 0.5 * u * (p2 - p0 + u * (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3 + u * (3.0 * (p1 - p2) + p3 - p0)))
        })
        .collect()
}

/// A channel's estimated delay against the drive, for the report and the JSON.
#[derive(Debug, Clone, Serialize)]
pub struct ChannelDelay {
    pub channel: String,
    /// The drive channel it is timed against.
    pub reference: String,
    /// Delay (ms, positive when the channel lags) and its standard deviation.
    pub delay_ms: f64,
    pub std_ms: f64,
}

/// A channel's estimated gain error, for the report and the JSON.
#[derive(Debug, Clone, Serialize)]
pub struct ChannelGain {
    pub channel: String,
    /// The reading over the signal, less one, and its standard deviation.
    pub gain_error: f64,
    pub std: f64,
}

impl std::fmt::Display for ChannelGain {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{} reads {:.4} ± {:.4} times its signal ({:+.1} %)", self.channel, 1.0 + self.gain_error, self.std, 100.0 * self.gain_error)
    }
}

impl std::fmt::Display for ChannelDelay {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let verb = if self.delay_ms >= 0.0 { "lags" } else { "leads" };
        write!(f, "{} {verb} {} by {:.2} ± {:.2} ms", self.channel, self.reference, self.delay_ms.abs(), self.std_ms)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sine_delayed_by_a_fraction_of_a_sample_is_the_sine_at_the_earlier_time() {
        let dt = 1e-3;
        let w = 2.0 * std::f64::consts::PI * 10.0;
        let y: Vec<f64> = (0..2000).map(|k| (w * k as f64 * dt).sin()).collect();
        let tau = 1.37e-3;
        let d = delayed(&y, dt, tau);
        let worst = (10..1990).map(|k| (d[k] - (w * (k as f64 * dt - tau)).sin()).abs()).fold(0.0, f64::max);
        // Catmull–Rom's error at 10 Hz and 1 kHz is of order (ω dt)³/16 ≈ 1.6e-5.
        assert!(worst < 5e-5, "worst {worst}");
        assert_eq!(delayed(&y, dt, 0.0), y);
        let text = ChannelDelay { channel: "bench.force".into(), reference: "susp.FL.travel".into(), delay_ms: 1.02, std_ms: 0.05 }.to_string();
        assert_eq!(text, "bench.force lags susp.FL.travel by 1.02 ± 0.05 ms");
    }
}
