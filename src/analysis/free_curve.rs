//! A base table freed point by point (docs/diagnosis.md §6, "The damper table as a free curve"): on a suspension bench, the damper's F–v table in
//! place of its one scale. A damper whose curve is not the vehicle's table leaves a residual that the
//! catalogue's damper effects (a blow-off knee, an asymmetry) may explain in part; whether the record supports
//! such an effect or only a different curve is what this refit tells: the curve's points are free parameters of
//! their own (Δp = the points less the scale they replace), weighed against the best effect's refit by ΔBIC. An
//! effect is named only when it fits better than the free curve; a curve that fits best is reported as such,
//! with its points, for `fit --free` to write.

use crate::analysis::diagnose::BaseValue;
use crate::analysis::fit::{fit, FitError, FreeParam};
use serde::Serialize;

/// The residual at the full base θ with further keys set (None where the model does not run).
pub type ResidualFn<'a> = dyn Fn(&[f64], &[(String, f64)]) -> Option<Vec<f64>> + 'a;

/// A table of the base the diagnosis may free point by point in place of one base scale.
#[derive(Debug, Clone)]
pub struct FreeCurve {
    /// The table's key (`axle.front.damper.force`), its points `key[i]` (1-based).
    pub table: String,
    /// The base parameter (a scale on the whole table) the points replace, by index.
    pub replaces: usize,
    /// The table's values at a scale of 1; the points freed are those not zero (a damper's zero at rest stays).
    pub values: Vec<f64>,
}

/// A free curve's refit, as the diagnosis reports it.
#[derive(Debug, Clone, Serialize)]
pub struct CurveFit {
    /// The table's key.
    pub table: String,
    /// Its freed points ± σ.
    pub points: Vec<BaseValue>,
    /// The base parameters as the curve's refit left them (the scale the points replace held, σ NaN).
    pub base: Vec<BaseValue>,
    /// NRMSE with the curve's refit.
    pub nrmse_after: f64,
    /// ΔBIC against the baseline: N ln(SSE₁/SSE₀) + Δp ln N, Δp the points less the scale they replace.
    pub delta_bic: f64,
    /// The refit it was weighed against: an effect's name, or "baseline".
    pub against: String,
    /// Evidence for the curve against it: the difference of their BICs counted with the effective samples of
    /// the curve's residual (positive: the curve fits better by more than its extra parameters cost).
    pub evidence: f64,
    /// The energy the curve's residual has less than `against`'s, as a share of the noise's energy.
    pub noise_share: f64,
    /// Evidence of 10 or more, and at least 5 % of the noise's energy taken beyond `against` (`drift::WORTH`): the
    /// record supports the curve rather than `against`.
    pub preferred: bool,
}

/// The outcome of the refit: the report's figures but for the weighing, and the refit's residual.
pub struct Refitted {
    pub points: Vec<BaseValue>,
    /// The base parameters as the refit left them, the replaced scale held at its baseline value (σ NaN).
    pub base: Vec<BaseValue>,
    pub residual: Vec<f64>,
    /// The extra parameters against the baseline.
    pub delta_p: usize,
}

impl FreeCurve {
    fn point_key(&self, i: usize) -> String {
        format!("{}[{}]", self.table, i + 1)
    }

    /// The freed points at a scale: free parameters between 0.2 and 5 times their value (a damper's force keeps
    /// its sign on either side of rest).
    fn points(&self, scale: f64) -> Vec<FreeParam> {
        self.values
            .iter()
            .enumerate()
            .filter(|(_, f)| **f != 0.0)
            .map(|(i, f)| {
                let (a, b) = (0.2 * f * scale, 5.0 * f * scale);
                FreeParam::new(self.point_key(i), f * scale, a.min(b), a.max(b))
            })
            .collect()
    }

    /// Refits the base with the table's points free: `residual(θ, extra)` is the residual of the model at the full
    /// base θ with the keys `extra` set; `theta0` the baseline's values of `base`.
    pub fn refit(&self, base: &[FreeParam], theta0: &[f64], residual: &ResidualFn) -> Result<Refitted, FitError> {
        let held = theta0[self.replaces];
        let base_names: Vec<String> = base.iter().map(|p| p.name.clone()).collect();
        let points = self.points(held);
        let others: Vec<FreeParam> = base
            .iter()
            .zip(theta0)
            .enumerate()
            .filter(|(i, _)| *i != self.replaces)
            .map(|(_, (p, v))| FreeParam { start: p.inside(*v), ..p.clone() })
            .collect();
        let nb = others.len();
        let split = |x: &[f64]| -> (Vec<f64>, Vec<(String, f64)>) {
            let mut theta = x[..nb].to_vec();
            theta.insert(self.replaces, held);
            (theta, points.iter().zip(&x[nb..]).map(|(p, v)| (p.name.clone(), *v)).collect())
        };
        let all: Vec<FreeParam> = others.iter().chain(&points).cloned().collect();
        let r = fit(&all, &mut |x: &[f64]| {
            let (theta, extra) = split(x);
            residual(&theta, &extra)
        })?;
        let (theta, extra) = split(&r.values);
        let residual = residual(&theta, &extra).ok_or(FitError::UndefinedEnd)?;
        let value = |(p, (v, s)): (&FreeParam, (&f64, &f64))| BaseValue { name: p.name.clone(), value: *v, std_dev: *s };
        let mut base: Vec<BaseValue> = others.iter().zip(r.values.iter().zip(&r.std_dev)).map(value).collect();
        base.insert(self.replaces, BaseValue { name: base_names[self.replaces].clone(), value: held, std_dev: f64::NAN });
        Ok(Refitted { base, points: points.iter().zip(r.values[nb..].iter().zip(&r.std_dev[nb..])).map(value).collect(), residual, delta_p: points.len() - 1 })
    }
}

/// The evidence for a refit of SSE `sse` with `dp` extra parameters against another of `sse_other` with
/// `dp_other`, counted with `n_eff` effective samples: n_eff ln(SSE_other/SSE) − (dp − dp_other) ln n_eff.
pub fn evidence(n_eff: f64, sse: f64, dp: usize, sse_other: f64, dp_other: usize) -> f64 {
    n_eff * (sse_other.max(1e-300) / sse.max(1e-300)).ln() - (dp as f64 - dp_other as f64) * n_eff.ln()
}

/// The verdict when the curve is preferred: what it is, how well it fits, how to write it.
pub fn verdict(c: &CurveFit, nrmse_before: f64, floor: f64, rest: Option<&str>) -> String {
    let free: Vec<String> = c.points.iter().map(|p| format!("--free '{}'", p.name)).collect();
    let mut v = format!(
        "the damper's curve is not the vehicle's {}: freed point by point ({} points) it fits best, NRMSE {:.4} -> {:.4} with the floor at {:.4} (evidence {:.1} against {}); `wheelload fit EXP {}` writes it",
        c.table,
        c.points.len(),
        nrmse_before,
        c.nrmse_after,
        floor,
        c.evidence,
        c.against,
        free.join(" ")
    );
    if let Some(rest) = rest {
        v.push_str("; ");
        v.push_str(rest);
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_points_replace_the_scale_and_a_linear_model_is_refitted_exactly() {
        // y = a x² + the two table points' hat functions: the free points recover a curve the scale cannot (one
        // point 30 % up, the other 10 % down).
        let curve = FreeCurve { table: "t".into(), replaces: 1, values: vec![-2.0, 0.0, 1.0] };
        let base = vec![FreeParam::new("a", 0.0, -10.0, 10.0), FreeParam::new("t[*] scale", 1.0, 0.05, 20.0)];
        let truth = [-2.0 * 0.9, 1.0 * 1.3];
        let xs: Vec<f64> = (0..50).map(|k| k as f64 / 49.0).collect();
        let model = |a: f64, p1: f64, p3: f64| -> Vec<f64> { xs.iter().map(|x| a * x * x + p1 * (1.0 - x) + p3 * x).collect() };
        let y = model(0.5, truth[0], truth[1]);
        let residual = |theta: &[f64], extra: &[(String, f64)]| -> Option<Vec<f64>> {
            assert_eq!(theta[1], 1.0, "the replaced scale is held");
            let get = |k: &str| extra.iter().find(|(n, _)| n == k).map(|(_, v)| *v);
            let (p1, p3) = (get("t[1]")?, get("t[3]")?);
            Some(y.iter().zip(model(theta[0], p1, p3)).map(|(a, b)| a - b).collect())
        };
        let r = curve.refit(&base, &[0.0, 1.0], &residual).unwrap();
        assert_eq!(r.delta_p, 1);
        assert_eq!(r.points.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(), ["t[1]", "t[3]"]);
        assert!((r.points[0].value - truth[0]).abs() < 1e-6 && (r.points[1].value - truth[1]).abs() < 1e-6, "{:?}", r.points);
        assert!((r.base[0].value - 0.5).abs() < 1e-6 && r.base[1].value == 1.0 && r.base[1].std_dev.is_nan());
        // Equal errors: the extra parameters cost ln n_eff each; a hundredth of the SSE gains n_eff ln 100.
        assert!((evidence(100.0, 1.0, 3, 1.0, 1) + 2.0 * 100f64.ln()).abs() < 1e-12);
        assert!((evidence(100.0, 0.01, 1, 1.0, 1) - 100.0 * 100f64.ln()).abs() < 1e-9);
    }
}
