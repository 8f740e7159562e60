//! What the catalogue does not explain: when the best candidate's refit leaves the error above 1.5x the noise
//! floor (or no candidate is confirmed and the residual is not noise), the verdict names where the remaining
//! residual lives instead of naming a missing effect: the regions of the drive's state (its value and rate,
//! by quantiles) and the frequency band where the residual's energy per sample is highest.
//! - Noise floor: σ̂ from the residual's first differences (von Neumann: a smooth model error cancels in them,
//!   white noise does not); a candidate explains the residual when its refit leaves rms(r) ≤ 1.5 σ̂; the
//!   floor's NRMSE is the refit's NRMSE scaled by σ̂/rms(r).
//! - Regions: the samples where |rate| is in its top fifth, in its bottom fifth (reversals, stick), the value in
//!   its top or bottom quarter or tenth; a region is reported when it holds at least 1.5x its share of samples
//!   in residual energy, a tenth only when its energy per sample is 1.5x its quarter's as well (the quarter is
//!   then left out); the densest first (two at most).
//! - Band: the Welch PSD of the residual; the band around its peak where the density stays above 3x its
//!   median, when it holds at least a quarter of the energy.

use crate::analysis::spectrum::psd;
use serde::Serialize;

/// The refit is "within the floor" when rms(r) ≤ this multiple of σ̂.
pub const WITHIN_FLOOR: f64 = 1.5;
const CONCENTRATED: f64 = 1.5;
/// Least share of the samples and of the residual's energy a region must hold to be named.
const MIN_SHARE: f64 = 0.02;
const BAND_ABOVE_MEDIAN: f64 = 3.0;

#[derive(Debug, Clone, Serialize)]
pub struct Unexplained {
    /// Share of the baseline residual's energy the best candidate explains (0 when none is confirmed).
    pub share: f64,
    /// NRMSE before and after the best candidate's refit, and the noise floor's (the sensors' drift removed).
    pub nrmse_before: f64,
    pub nrmse_after: f64,
    pub floor: f64,
    /// Where the remaining residual concentrates.
    pub region: Vec<Region>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Region {
    pub description: String,
    /// Its share of the residual energy and of the samples.
    pub energy_share: f64,
    pub sample_share: f64,
}

/// The noise floor σ̂ of a residual (first differences).
pub fn noise_std(r: &[f64]) -> f64 {
    crate::analysis::metrics::noise_variance(r).sqrt()
}

/// Whether the refit residual `after` is what the missing effect leaves: within [`WITHIN_FLOOR`] of its noise
/// floor.
pub fn explained(after: &[f64]) -> bool {
    rms(after) <= WITHIN_FLOOR * noise_std(after)
}

fn rms(r: &[f64]) -> f64 {
    (r.iter().map(|v| v * v).sum::<f64>() / r.len().max(1) as f64).sqrt()
}

fn quantile(x: &[f64], q: f64) -> f64 {
    let mut s: Vec<f64> = x.iter().copied().filter(|v| v.is_finite()).collect();
    s.sort_by(f64::total_cmp);
    s.get(((s.len().saturating_sub(1)) as f64 * q).round() as usize).copied().unwrap_or(0.0)
}

/// Whether sample k of the drive lies in a region.
type SampleTest<'a> = Box<dyn Fn(usize) -> bool + 'a>;

/// The regions where the residual `r` (stacked `segments` of the drive's length) concentrates, for the drive
/// `name` with samples `value` and `rate`, and its frequency band (step `dt`).
pub fn regions(r: &[f64], name: &str, value: &[f64], rate: &[f64], dt: f64, segments: usize) -> Vec<Region> {
    let len = value.len().min(rate.len());
    if len == 0 || r.is_empty() {
        return Vec::new();
    }
    let total: f64 = r.iter().map(|v| v * v).sum::<f64>().max(1e-300);
    let speed: Vec<f64> = rate.iter().map(|v| v.abs()).collect();
    let (fast, slow) = (quantile(&speed, 0.8), quantile(&speed, 0.2));
    // (description, the samples inside, the broader regions it refines)
    let mut masks: Vec<(String, SampleTest, Vec<usize>)> = Vec::new();
    // A drive that holds still most of the record (a step steer's angle) has no fast or slow fifth to speak of.
    if fast > slow {
        masks.push((format!("{name} rate above {fast:.3} /s"), Box::new(|k| speed[k] > fast), Vec::new()));
        masks.push((format!("{name} rate below {slow:.3} /s (reversals)"), Box::new(|k| speed[k] < slow), Vec::new()));
    }
    // The value's outer quarters, then tenths (each refining its quarter; per side, the quarter's index).
    let mut quarter: [Option<usize>; 2] = [None, None];
    for q in [0.25, 0.1] {
        let (high, low) = (quantile(value, 1.0 - q), quantile(value, q));
        if high <= low {
            continue;
        }
        for (side, (word, at)) in [("beyond", high), ("below", low)].into_iter().enumerate() {
            let above = side == 0;
            let refines = if q < 0.25 { quarter[side] } else { None };
            masks.push((format!("{name} {word} {at:.4}"), Box::new(move |k| if above { value[k] > at } else { value[k] < at }), refines.into_iter().collect()));
            if q == 0.25 {
                quarter[side] = Some(masks.len() - 1);
            }
        }
    }
    let stats: Vec<(f64, f64)> = masks
        .iter()
        .map(|(_, inside, _)| {
            let (mut energy, mut count) = (0.0, 0usize);
            for (k, v) in r.iter().enumerate() {
                if inside(k % len) {
                    energy += v * v;
                    count += 1;
                }
            }
            (energy / total, count as f64 / r.len() as f64)
        })
        .collect();
    let density = |i: usize| stats[i].0 / stats[i].1.max(1e-300);
    // A handful of samples holding a sliver of the residual says nothing (a step steer's angle is below its
    // tenth quantile, 0, only where the sensor's noise dips); a region that refines a broader one is named only
    // where the residual concentrates in it further, by the same factor.
    let concentrated = |i: usize| {
        let (energy_share, sample_share) = stats[i];
        sample_share >= MIN_SHARE && energy_share >= MIN_SHARE && energy_share >= CONCENTRATED * sample_share
    };
    let named: Vec<usize> = (0..masks.len()).filter(|&i| concentrated(i) && masks[i].2.iter().all(|&p| density(i) >= CONCENTRATED * density(p))).collect();
    // The densest first, a broader region left out where one refining it is named.
    let mut found: Vec<(f64, Region)> = named
        .iter()
        .filter(|&&i| !named.iter().any(|&j| masks[j].2.contains(&i)))
        .map(|&i| (density(i), Region { description: masks[i].0.clone(), energy_share: stats[i].0, sample_share: stats[i].1 }))
        .collect();
    found.sort_by(|a, b| b.0.total_cmp(&a.0));
    let mut out: Vec<Region> = found.into_iter().take(2).map(|(_, r)| r).collect();
    out.extend(band(r, dt, segments.max(1)));
    out
}

/// The frequency band around the residual's spectral peak (first segment) where its density stays above
/// [`BAND_ABOVE_MEDIAN`] times the median, when it holds a quarter of the energy or more.
fn band(r: &[f64], dt: f64, segments: usize) -> Option<Region> {
    let len = r.len() / segments;
    let (f, p) = psd(&r[..len], dt)?;
    let mut sorted = p.clone();
    sorted.sort_by(f64::total_cmp);
    let median = sorted[sorted.len() / 2];
    let peak = (1..p.len()).max_by(|a, b| p[*a].total_cmp(&p[*b]))?;
    let above = |i: usize| p[i] > BAND_ABOVE_MEDIAN * median;
    if !above(peak) {
        return None;
    }
    let (mut lo, mut hi) = (peak, peak);
    while lo > 1 && above(lo - 1) {
        lo -= 1;
    }
    while hi + 1 < p.len() && above(hi + 1) {
        hi += 1;
    }
    let total: f64 = p[1..].iter().sum();
    let share = p[lo..=hi].iter().sum::<f64>() / total.max(1e-300);
    (share >= 0.25).then(|| Region {
        description: format!("frequencies {:.2}–{:.2} Hz", f[lo], f[hi]),
        energy_share: share,
        sample_share: (hi - lo + 1) as f64 / (p.len() - 1) as f64,
    })
}

/// The verdict's words for a best candidate that leaves the error above the floor, or for a residual nothing
/// explains (`best` None).
pub fn verdict(best: Option<&str>, u: &Unexplained) -> String {
    let lives = lives(u);
    match best {
        Some(name) => format!(
            "{name} explains {:.0} % of the residual; NRMSE {:.4} -> {:.4} with the floor at {:.4}; {lives}",
            100.0 * u.share,
            u.nrmse_before,
            u.nrmse_after,
            u.floor
        ),
        None => format!("NRMSE {:.4} with the floor at {:.4}; {lives}", u.nrmse_before, u.floor),
    }
}

/// Where the rest of the residual lives, in the verdict's words.
pub fn lives(u: &Unexplained) -> String {
    if u.region.is_empty() {
        "the rest is unexplained and spread over the record".to_string()
    } else {
        let parts: Vec<String> = u
            .region
            .iter()
            .map(|r| format!("{} ({:.0} % of it in {:.0} % of the record)", r.description, 100.0 * r.energy_share, 100.0 * r.sample_share))
            .collect();
        format!("the rest is unexplained and lives where {}", parts.join(" and "))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_residual_at_high_rates_is_placed_there() {
        let dt = 1e-3;
        let n = 20000;
        let value: Vec<f64> = (0..n).map(|k| 0.02 * (2.0 * std::f64::consts::PI * 1.5 * k as f64 * dt).sin()).collect();
        let rate = crate::sim::rigs::rate(&value, dt);
        let peak = rate.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        // A residual only where the rate is above 97 % of its peak (a blow-off valve: 16 % of the samples, all in
        // the top fifth of |rate|), plus a little zero-mean noise.
        let r: Vec<f64> =
            (0..n).map(|k| if rate[k].abs() > 0.97 * peak { 5.0 * rate[k].signum() } else { 0.0 } + 0.1 * (((k * 7919) % 13) as f64 / 12.0 - 0.5)).collect();
        let regions = regions(&r, "susp.FL.travel", &value, &rate, dt, 1);
        assert!(regions[0].description.starts_with("susp.FL.travel rate above"), "{regions:?}");
        assert!(regions[0].energy_share > 0.9, "{regions:?}");
        assert!(!explained(&r));
    }

    #[test]
    fn a_residual_on_one_side_of_the_travel_is_placed_there() {
        // A sine sweep of the travel over ±20 mm at 0.5–4 Hz with a residual where the travel is below −12 mm and
        // the rate above 0.1 m/s (a rebound stop in the damper): named by the travel's lower quarter (or tenth),
        // not by the rate, the tenth of the record where the travel is below −12 mm (a quarter below −14 mm).
        let dt = 1e-3;
        let n = 40000;
        let value: Vec<f64> = (0..n)
            .map(|k| {
                let t = k as f64 * dt;
                0.02 * (2.0 * std::f64::consts::PI * (0.5 * t + 3.5 * t * t / 80.0)).sin()
            })
            .collect();
        let rate = crate::sim::rigs::rate(&value, dt);
        let r: Vec<f64> = (0..n).map(|k| if value[k] < -0.012 && rate[k].abs() > 0.1 { 3.0 * rate[k] } else { 0.0 }).collect();
        let regions = regions(&r, "susp.FL.travel", &value, &rate, dt, 1);
        assert!(regions[0].description.starts_with("susp.FL.travel below -0.01"), "{regions:?}");
    }
}
