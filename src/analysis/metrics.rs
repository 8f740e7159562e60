//! Scorecard of one compared channel, model against measurement on a common uniform time base
//! (docs/diagnosis.md §2 item 1, §4; docs/architecture.md §8).
//!
//! - NRMSE = RMS(model − meas) / (max(meas) − min(meas)).
//! - Max error = max |model − meas|; peak error = (peak_model − peak_meas)/peak_meas with peak = max |x − static|.
//! - Pearson correlation of model and measurement.
//! - ISO/TS 18571 rating (`iso18571`) of (x − static level), static level = mean of the first 5 % of the record
//!   (at least one sample): the TS's corridor is scaled by max|T|, which would include the static wheel load.
//! - Pseudo-damage ratio D_model / D_meas, D = Σ n_i R_i^k by ASTM rainflow with residue half cycles
//!   (`rainflow::pseudo_damage`), Basquin exponent k = 5 by default.
//! - Verdict: "good" if R_iso > 0.80 and 0.5 < D ratio < 2; "fair" if R_iso > 0.58 and 0.25 < D ratio < 4;
//!   else "poor" (project thresholds: the ISO grade boundaries and a factor-2 / factor-4 damage band).
//!
//! Limits: no filtering (filter both curves alike before if the slope score matters); the damage ratio is
//! undefined (reported as NaN) when the measurement has no cycles.
use crate::analysis::iso18571::{self, IsoOptions, IsoRating};
use crate::analysis::rainflow::pseudo_damage;
use serde::Serialize;

/// Options of the scorecard.
#[derive(Clone, Debug)]
pub struct MetricOptions {
    pub basquin_exponent: f64,
    /// Fraction of the record at its start whose mean is the static level.
    pub static_fraction: f64,
    pub iso: IsoOptions,
}

impl Default for MetricOptions {
    fn default() -> Self {
        MetricOptions { basquin_exponent: 5.0, static_fraction: 0.05, iso: IsoOptions::default() }
    }
}

/// The scorecard of one channel.
#[derive(Clone, Debug, Serialize)]
pub struct ChannelMetrics {
    pub channel: String,
    pub samples: usize,
    pub nrmse: f64,
    pub rms_error: f64,
    pub range: f64,
    pub max_error: f64,
    pub peak_error: f64,
    pub correlation: f64,
    pub static_level_meas: f64,
    pub static_level_model: f64,
    pub iso18571: IsoRating,
    pub damage_model: f64,
    pub damage_meas: f64,
    pub damage_ratio: f64,
    pub verdict: String,
}

/// Mean of the first `frac` of the samples (at least one).
pub fn static_level(x: &[f64], frac: f64) -> f64 {
    let n = ((x.len() as f64 * frac).round() as usize).clamp(1, x.len().max(1));
    x[..n.min(x.len())].iter().sum::<f64>() / n as f64
}

/// RMS error over the range of the measurement.
pub fn nrmse(meas: &[f64], model: &[f64]) -> f64 {
    let range = range(meas);
    rms_diff(meas, model) / if range > 0.0 { range } else { 1.0 }
}

pub fn range(x: &[f64]) -> f64 {
    let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    if x.is_empty() {
        0.0
    } else {
        hi - lo
    }
}

/// Root mean square of `x` (0 for an empty slice).
/// The white-noise variance of a residual from its first differences (von Neumann: E[(r_k − r_{k−1})²] = 2σ²):
/// a smooth model error cancels in them, white noise does not.
pub fn noise_variance(r: &[f64]) -> f64 {
    let n = r.len().max(2) as f64;
    r.windows(2).map(|w| (w[1] - w[0]).powi(2)).sum::<f64>() / (2.0 * (n - 1.0))
}

pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt()
}

pub fn rms_diff(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()).max(1);
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / n as f64).sqrt()
}

/// Verdict from the ISO rating and the damage ratio (thresholds in the module header).
pub fn verdict(r: f64, d: f64) -> &'static str {
    if r > 0.80 && d > 0.5 && d < 2.0 {
        "good"
    } else if r > 0.58 && d > 0.25 && d < 4.0 {
        "fair"
    } else {
        "poor"
    }
}

/// Scorecard of `model` against `meas` (same length and time base).
pub fn channel_metrics(channel: &str, meas: &[f64], model: &[f64], o: &MetricOptions) -> ChannelMetrics {
    assert_eq!(meas.len(), model.len(), "channel_metrics: lengths differ");
    let rng = range(meas);
    let rms = rms_diff(meas, model);
    let max_error = meas.iter().zip(model).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let s_meas = static_level(meas, o.static_fraction);
    let s_model = static_level(model, o.static_fraction);
    let dm: Vec<f64> = meas.iter().map(|v| v - s_meas).collect();
    let dc: Vec<f64> = model.iter().map(|v| v - s_model).collect();
    let peak = |x: &[f64]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let (pm, pc) = (peak(&dm), peak(&dc));
    let peak_error = if pm > 0.0 { (pc - pm) / pm } else { f64::NAN };
    let iso = iso18571::rate(&dc, &dm, &o.iso);
    let d_model = pseudo_damage(model, o.basquin_exponent);
    let d_meas = pseudo_damage(meas, o.basquin_exponent);
    let ratio = if d_meas > 0.0 { d_model / d_meas } else { f64::NAN };
    ChannelMetrics {
        channel: channel.to_string(),
        samples: meas.len(),
        nrmse: rms / if rng > 0.0 { rng } else { 1.0 },
        rms_error: rms,
        range: rng,
        max_error,
        peak_error,
        correlation: iso18571::pearson(model, meas),
        static_level_meas: s_meas,
        static_level_model: s_model,
        verdict: verdict(iso.rating, ratio).into(),
        iso18571: iso,
        damage_model: d_model,
        damage_meas: d_meas,
        damage_ratio: ratio,
    }
}
