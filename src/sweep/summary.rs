//! The sweep's summary page (`DIR/summary.html`, inline SVG, nothing fetched): per manoeuvre, the ranking of the
//! factors by their standardised regression coefficients on every metric, the vertical loads' peak and damage
//! against each factor, and the distribution of each wheel's vertical-load damage over the runs.
//!
//! A standardised regression coefficient is the least-squares slope of the metric on the factors, both scaled
//! by their standard deviations: SRC_j = b_j σ_j / σ_y. With the factors drawn independently (a Latin hypercube,
//! Monte Carlo, a full factorial), SRC_j² is the share of the metric's variance factor j explains linearly, and
//! their sum is the fit's R² (Saltelli et al., Global Sensitivity Analysis: The Primer, 2008, §1.2.5); an R² well
//! below 1 says the metric is not linear in the factors and the ranking is rough. A Saltelli design adds the
//! variance-based indices of every metric (`sobol`), which need no linearity.

use super::case::Row;
use super::spec::Spec;
use crate::analysis::plot;
use crate::analysis::report::esc;
use nalgebra::{DMatrix, DVector};

/// SRC of each factor on one metric, and the fit's R² (None when fewer runs than factors or a constant metric).
pub struct Ranking {
    pub metric: String,
    pub src: Vec<f64>,
    pub r2: f64,
}

/// The numeric factors' values per run (text factors are not ranked: they have no scale).
fn numeric_columns(spec: &Spec, rows: &[&Row]) -> Vec<(String, Vec<f64>)> {
    spec.factors
        .iter()
        .enumerate()
        .filter_map(|(j, f)| {
            let x: Option<Vec<f64>> = rows.iter().map(|r| r.values.get(j).and_then(|v| v.as_f64())).collect();
            x.filter(|x| spread(x) > 0.0).map(|x| (f.key.clone(), x))
        })
        .collect()
}

fn mean(x: &[f64]) -> f64 {
    x.iter().sum::<f64>() / x.len().max(1) as f64
}

fn spread(x: &[f64]) -> f64 {
    let m = mean(x);
    (x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len().max(1) as f64).sqrt()
}

/// The standardised regression of `y` on the columns `x`.
pub fn ranking(metric: &str, x: &[&[f64]], y: &[f64]) -> Option<Ranking> {
    let (n, p) = (y.len(), x.len());
    let sy = spread(y);
    if p == 0 || n <= p + 1 || !(sy > 0.0) {
        return None;
    }
    let my = mean(y);
    let a = DMatrix::from_fn(n, p, |i, j| (x[j][i] - mean(x[j])) / spread(x[j]));
    let b = DVector::from_fn(n, |i, _| (y[i] - my) / sy);
    let coef = a.clone().svd(true, true).solve(&b, 1e-12).ok()?;
    let residual = &b - &a * &coef;
    let r2 = 1.0 - residual.norm_squared() / b.norm_squared();
    Some(Ranking { metric: metric.to_string(), src: coef.iter().copied().collect(), r2 })
}

/// The metrics the page plots against the factors: each wheel's vertical-load peak and damage.
fn headline(metric: &str) -> bool {
    metric.starts_with("wheel.") && (metric.ends_with(".Fz.peak") || metric.ends_with(".Fz.damage"))
}

pub fn page(spec: &Spec, rows: &[Row]) -> Result<String, crate::analysis::error::AnalysisError> {
    let failed = rows.iter().filter(|r| r.status != "ok").count();
    let mut html = format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>wheelload sweep: {title}</title><style>\
         body{{font-family:sans-serif;max-width:80em;margin:2em auto}}figure{{display:inline-block;margin:0.3em}}\
         table{{border-collapse:collapse;font-size:85%}}td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}\
         th:first-child,td:first-child{{text-align:left}}.legend{{font-size:80%}}</style></head><body>\
         <h1>Sweep: {title}</h1><p>{runs} runs ({failed} failed) of {points} design points on {m} manoeuvre(s); design {design}; \
         pseudo-damage Σ n R<sup>k</sup> with k = {k}.</p>",
        title = esc(&spec.file.display().to_string()),
        runs = rows.len(),
        points = rows.iter().map(|r| r.point).max().map_or(0, |p| p + 1),
        m = spec.maneuvers.len(),
        design = esc(&spec.design.to_string()),
        k = spec.metrics.basquin,
    );
    if !spec.description.is_empty() {
        html.push_str(&format!("<p>{}</p>", esc(&spec.description)));
    }
    for sm in &spec.maneuvers {
        let ok: Vec<&Row> = rows.iter().filter(|r| r.maneuver == sm.name && r.status == "ok").collect();
        html.push_str(&format!("<h2>{}</h2>", esc(&sm.name)));
        if ok.is_empty() {
            html.push_str("<p>No run of this manoeuvre succeeded.</p>");
            continue;
        }
        let factors = numeric_columns(spec, &ok);
        let metrics = super::table::metric_columns(ok.iter().copied());
        let value = |r: &Row, m: &str| r.metrics.iter().find(|(n, _)| n == m).and_then(|(_, v)| *v);
        // Ranking.
        let xs: Vec<&[f64]> = factors.iter().map(|(_, x)| x.as_slice()).collect();
        let rankings: Vec<Ranking> = metrics
            .iter()
            .filter_map(|m| {
                let y: Option<Vec<f64>> = ok.iter().map(|r| value(r, m)).collect();
                y.and_then(|y| ranking(m, &xs, &y))
            })
            .collect();
        html.push_str("<h3>Factors ranked by their standardised regression coefficients</h3>");
        if rankings.is_empty() {
            html.push_str("<p>Not ranked: the design has fewer runs than numeric factors plus two, or no factor varies.</p>");
        } else {
            html.push_str("<table class=ranking><tr><th>metric</th>");
            for (k, _) in &factors {
                html.push_str(&format!("<th>{}</th>", esc(k)));
            }
            html.push_str("<th>R²</th><th>first</th></tr>");
            for r in &rankings {
                html.push_str(&format!("<tr><td>{}</td>", esc(&r.metric)));
                for s in &r.src {
                    html.push_str(&format!("<td>{s:+.3}</td>"));
                }
                let first = r.src.iter().enumerate().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).map_or("", |(j, _)| factors[j].0.as_str());
                html.push_str(&format!("<td>{:.3}</td><td>{}</td></tr>", r.r2, esc(first)));
            }
            html.push_str("</table>");
        }
        if matches!(spec.design, super::spec::Design::Saltelli { .. }) {
            html.push_str(&sobol_table(spec, rows, &sm.name, &metrics));
        }
        // Headline metrics against each factor.
        html.push_str("<h3>Vertical loads against the factors</h3>");
        for m in metrics.iter().filter(|m| headline(m)) {
            let pairs: Vec<(usize, f64)> = ok.iter().enumerate().filter_map(|(i, r)| value(r, m).map(|v| (i, v))).collect();
            for (key, x) in &factors {
                let (xv, yv): (Vec<f64>, Vec<f64>) = pairs.iter().map(|&(i, v)| (x[i], v)).unzip();
                html.push_str(&plot::scatter(m, key, m.rsplit('.').next().unwrap_or(""), &xv, &yv)?);
            }
        }
        // Damage distribution per wheel.
        html.push_str("<h3>Vertical-load pseudo-damage over the runs, per wheel</h3>");
        for c in ["FL", "FR", "RL", "RR"] {
            let m = format!("wheel.{c}.Fz.damage");
            let d: Vec<f64> = ok.iter().filter_map(|r| value(r, &m)).collect();
            if !d.is_empty() {
                let bins = ((d.len() as f64).sqrt().ceil() as usize).clamp(3, 30);
                html.push_str(&plot::histogram(&m, "pseudo-damage [N^k]", &d, bins)?);
            }
        }
    }
    html.push_str("</body></html>\n");
    Ok(html)
}

/// The Sobol indices of every metric on manoeuvre `maneuver` (every run of it must have succeeded: the
/// estimators pair the points).
fn sobol_table(spec: &Spec, rows: &[Row], maneuver: &str, metrics: &[String]) -> String {
    let mut of: Vec<&Row> = rows.iter().filter(|r| r.maneuver == maneuver).collect();
    of.sort_by_key(|r| r.point);
    let k = spec.factors.len();
    let mut html = String::from("<h3>Sobol indices (Saltelli 2010: first order S, total ST)</h3>");
    if of.iter().any(|r| r.status != "ok") {
        html.push_str("<p>Not computed: a run of this manoeuvre failed, and the estimators pair every point with others.</p>");
        return html;
    }
    html.push_str("<table class=sobol><tr><th>metric</th>");
    for f in &spec.factors {
        html.push_str(&format!("<th>S {0}</th><th>ST {0}</th>", esc(&f.key)));
    }
    html.push_str("</tr>");
    for m in metrics {
        let y: Option<Vec<f64>> = of.iter().map(|r| r.metrics.iter().find(|(n, _)| n == m).and_then(|(_, v)| *v)).collect();
        let Some(ix) = y.and_then(|y| super::sobol::indices(k, &y)) else { continue };
        html.push_str(&format!("<tr><td>{}</td>", esc(m)));
        for (s, t) in ix.first.iter().zip(&ix.total) {
            html.push_str(&format!("<td>{s:.3}</td><td>{t:.3}</td>"));
        }
        html.push_str("</tr>");
    }
    html.push_str("</table>");
    html
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_src_of_a_linear_metric_are_its_scaled_slopes_and_r2_is_one() {
        // y = 3 a − 2 b on independent a, b: SRC = (3 σa, −2 σb) / σy, their squares summing to R² = 1.
        let a: Vec<f64> = (0..50).map(|i| (i as f64 * 0.37).sin()).collect();
        let b: Vec<f64> = (0..50).map(|i| (i as f64 * 1.91).cos() * 2.0).collect();
        let y: Vec<f64> = a.iter().zip(&b).map(|(a, b)| 3.0 * a - 2.0 * b + 7.0).collect();
        let r = ranking("y", &[&a, &b], &y).unwrap();
        let (sa, sb, sy) = (spread(&a), spread(&b), spread(&y));
        assert!((r.src[0] - 3.0 * sa / sy).abs() < 1e-9 && (r.src[1] + 2.0 * sb / sy).abs() < 1e-9, "{:?}", r.src);
        assert!((r.r2 - 1.0).abs() < 1e-12);
        assert!(ranking("y", &[&a, &b], &[1.0; 50]).is_none(), "a constant metric is not ranked");
    }
}
