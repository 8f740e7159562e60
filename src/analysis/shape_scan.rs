//! Shape parameters scanned before an effect is scored (docs/diagnosis.md §2.8): a bump stop's clearance, a
//! mount's damping and which parts it carries, a blow-off's knee. The vehicle file's value is a guess, and a
//! one-step score at a wrong shape can be zero (a bump stop touching at 32 mm shows nothing at the default
//! 60 mm), so each scanned key is tried over its grid (`effects::Grid`) and the value that lets the effect
//! explain the most of the residual kept; the scan runs key by key, each at the best values of those before it.
//! The best of M tries is tested against the score threshold at 1 − α/M (Bonferroni: the look-elsewhere effect
//! of a scan, Davies' problem, bounded), and the refit frees the continuous keys within their grid's span.

use crate::analysis::error::AnalysisError;
use crate::analysis::fit::FreeParam;
use crate::analysis::keys::free_by_key;
use crate::model::effects::{Descriptor, Grid};
use crate::model::vehicle::Vehicle;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// One scanned key of an effect: its whole key, the vehicle's value, the values tried, and its bounds in a refit
/// (None: a choice between formulations, held at the scan's pick).
#[derive(Debug, Clone)]
pub struct ShapeAxis {
    pub key: String,
    pub at: f64,
    pub values: Vec<f64>,
    pub refit: Option<(f64, f64)>,
}

/// Values of the shape keys by whole key.
pub type Shape = Vec<(String, f64)>;

/// What an effect explains of the residual at a shape (None where the model does not run).
pub type Gain<'a> = dyn FnMut(&[(String, f64)]) -> Option<f64> + 'a;

/// The scanned keys of an effect on a vehicle (empty for an effect without scans).
pub fn axes(v: &Vehicle, d: &Descriptor) -> Result<Vec<ShapeAxis>, AnalysisError> {
    let Some(s) = d.screening else { return Ok(Vec::new()) };
    s.scan
        .iter()
        .map(|scan| {
            let key = format!("effects.{}.{}", d.name, scan.key);
            let p = free_by_key(v, &key)?;
            let at = v_value(v, &key)?;
            let mut values: Vec<f64> = match scan.grid {
                Grid::Factors(f) => f.iter().map(|f| (f * at).clamp(p.min, p.max)).collect(),
                Grid::Choices(c) => c.to_vec(),
            };
            values.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * b.abs().max(1e-300));
            let refit = matches!(scan.grid, Grid::Factors(_))
                .then(|| (values.iter().copied().fold(f64::INFINITY, f64::min), values.iter().copied().fold(f64::NEG_INFINITY, f64::max)));
            Ok(ShapeAxis { key, at, values, refit: refit.filter(|(lo, hi)| hi > lo) })
        })
        .collect()
}

fn v_value(v: &Vehicle, key: &str) -> Result<f64, AnalysisError> {
    Ok(crate::params::find_flat(&v.params, key).map(|f| f.value).ok_or_else(|| format!("no parameter {key}"))?)
}

/// The outcome of a scan: the best shape and how many distinct shapes were tried.
#[derive(Debug, Clone)]
pub struct Scanned {
    pub shape: Shape,
    pub tries: usize,
    /// What the effect explains of the residual at `shape` (the scan's gain).
    pub gain: f64,
}

/// Key-by-key scan from the vehicle's values: `gain(shape)` is what the effect explains of the residual at that
/// shape (higher is better; None where the model does not run, skipped), tried over each key's grid in turn with
/// the keys before it at their best values. A value replaces the one held only when it explains more, so an
/// effect that explains nothing anywhere keeps the vehicle's shape.
pub fn scan(axes: &[ShapeAxis], gain: &mut Gain) -> Scanned {
    let mut shape: Shape = axes.iter().map(|a| (a.key.clone(), if a.values.len() == 1 { a.values[0] } else { a.at })).collect();
    let mut best = gain(&shape).unwrap_or(f64::NEG_INFINITY);
    let mut tries = 1;
    for (i, a) in axes.iter().enumerate() {
        let held = shape[i].1;
        let mut pick = held;
        for &x in a.values.iter().filter(|&&x| x != held) {
            shape[i].1 = x;
            tries += 1;
            if let Some(g) = gain(&shape).filter(|g| *g > best) {
                best = g;
                pick = x;
            }
        }
        shape[i].1 = pick;
    }
    Scanned { shape, tries, gain: best }
}

/// One scan per formulation: each combination of the choice keys' values held while the continuous keys are
/// scanned (`scan`). A one-step score does not tell formulations apart (it linearises each at a small amplitude,
/// where a strut-carried and a damper-only mount of the same compliance differ little); their refits do, so each
/// is kept for the refit. The first is the best by gain. Empty axes give one empty variant.
pub fn variants(axes: &[ShapeAxis], gain: &mut Gain) -> Vec<Scanned> {
    let mut held: Vec<Vec<ShapeAxis>> = vec![axes.to_vec()];
    for (i, a) in axes.iter().enumerate().filter(|(_, a)| a.refit.is_none() && a.values.len() > 1) {
        held = held
            .into_iter()
            .flat_map(|h| {
                a.values
                    .iter()
                    .map(move |&x| h.iter().enumerate().map(|(j, b)| if j == i { ShapeAxis { values: vec![x], ..b.clone() } } else { b.clone() }).collect())
            })
            .collect();
    }
    let mut out: Vec<Scanned> = held.iter().map(|h| scan(h, gain)).collect();
    out.sort_by(|a, b| b.gain.total_cmp(&a.gain));
    out
}

/// The score threshold for the best of `tries` scores, each χ²₁ under the null: χ²₁(1 − α/tries) with α = 0.001
/// (10.83 for one).
pub fn threshold(tries: usize) -> f64 {
    let alpha = 1e-3 / tries.max(1) as f64;
    ChiSquared::new(1.0).map(|c| c.inverse_cdf(1.0 - alpha)).unwrap_or(f64::INFINITY)
}

/// The continuous scanned keys as free parameters of a refit, started at the scan's values.
pub fn free(axes: &[ShapeAxis], shape: &[(String, f64)]) -> Vec<FreeParam> {
    axes.iter()
        .zip(shape)
        .filter_map(|(a, (k, x))| {
            a.refit.map(|(lo, hi)| {
                let p = FreeParam::new(k.clone(), *x, lo, hi);
                FreeParam { start: p.inside(*x), ..p }
            })
        })
        .collect()
}

/// The shape with the freed keys at the refit's values `x` (in the order of `free`).
pub fn with_freed(axes: &[ShapeAxis], shape: &[(String, f64)], x: &[f64]) -> Shape {
    let mut freed = x.iter();
    axes.iter().zip(shape).map(|(a, (k, v))| (k.clone(), if a.refit.is_some() { *freed.next().expect("one value per freed key") } else { *v })).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_score_is_tested_at_the_plain_threshold_and_more_tries_raise_it() {
        assert!((threshold(1) - 10.83).abs() < 0.01);
        // χ²₁(1 − 0.001/8) = z² with z = Φ⁻¹(1 − 0.000125/2) = 3.8361 (the normal quantile, computed apart).
        assert!((threshold(8) - 3.8361f64.powi(2)).abs() < 0.01, "{}", threshold(8));
    }

    #[test]
    fn the_scan_finds_the_best_value_of_each_key_in_turn() {
        let axes = vec![
            ShapeAxis { key: "a".into(), at: 0.0, values: vec![0.0, 1.0], refit: None },
            ShapeAxis { key: "b".into(), at: 2.0, values: vec![1.0, 2.0, 3.0, 4.0], refit: Some((1.0, 4.0)) },
        ];
        // Best at a = 1, b = 3; from (0, 2): the start, a = 1, then b = 1, 3, 4.
        let s = scan(&axes, &mut |s: &[(String, f64)]| Some(s[0].1 - (s[1].1 - 3.0).powi(2)));
        assert_eq!(s.shape, vec![("a".to_string(), 1.0), ("b".to_string(), 3.0)]);
        assert_eq!(s.tries, 1 + 1 + 3);
        // Nothing explained anywhere: the vehicle's values stay.
        assert_eq!(scan(&axes, &mut |_: &[(String, f64)]| Some(0.0)).shape, vec![("a".to_string(), 0.0), ("b".to_string(), 2.0)]);
        assert_eq!(free(&axes, &s.shape).len(), 1);
        assert_eq!(with_freed(&axes, &s.shape, &[2.5])[1].1, 2.5);
        // One variant per choice, each with its own scan of b, the better first.
        let v = variants(&axes, &mut |s: &[(String, f64)]| Some(s[0].1 - (s[1].1 - 3.0 + s[0].1).powi(2)));
        assert_eq!(v.iter().map(|s| (s.shape[0].1, s.shape[1].1)).collect::<Vec<_>>(), vec![(1.0, 2.0), (0.0, 3.0)]);
    }
}
