//! The sweep's summary page (`DIR/summary.html`, inline SVG, nothing fetched): per manoeuvre, the ranking of the
//! factors by their standardised regression coefficients on every metric, every metric against every factor (a
//! grid of small scatter charts; the vertical loads' peak and damage also with their axes), and the distribution
//! of each wheel-load channel's pseudo-damage over the runs, per wheel.
//!
//! A standardised regression coefficient is the least-squares slope of the metric on the factors, both scaled
//! by their standard deviations: SRC_j = b_j σ_j / σ_y. With the factors drawn independently (a Latin hypercube,
//! Monte Carlo, a full factorial), SRC_j² is the share of the metric's variance factor j explains linearly, and
//! their sum is the fit's R² (Saltelli et al., Global Sensitivity Analysis: The Primer, 2008, §1.2.5); an R² well
//! below 1 says the metric is not linear in the factors and the ranking is rough. A Saltelli design adds the
//! variance-based indices of every metric (`sobol`), which need no linearity.

use super::case::Row;
use super::spec::Spec;
use crate::analysis::error::AnalysisError;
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

fn value(r: &Row, metric: &str) -> Option<f64> {
    r.metrics.iter().find(|(n, _)| n == metric).and_then(|(_, v)| *v)
}

/// The most dots a small scatter chart of the grid draws.
const MINI_DOTS: usize = 200;

/// Every metric against every numeric factor: a row per metric (its range over the runs), a small scatter per
/// factor (the factor's range in the column's head) with the factor's SRC on the metric under it.
fn metric_grid(factors: &[(String, Vec<f64>)], metrics: &[String], rankings: &[Ranking], ok: &[&Row]) -> Result<String, AnalysisError> {
    let mut html = String::from("<h3>Each metric against each factor, the factors ranked by their standardised regression coefficients</h3>");
    if factors.is_empty() {
        html.push_str("<p>No numeric factor varies.</p>");
        return Ok(html);
    }
    let dots = if ok.len() > MINI_DOTS { format!("{MINI_DOTS} of the {} runs, evenly spaced in run order", ok.len()) } else { "One dot per run".to_string() };
    html.push_str(&format!("<p class=legend>{dots}; the metric's range is in its row, the factor's in its column; SRC: the factor's standardised regression coefficient on the metric (from every run).</p>"));
    if rankings.is_empty() {
        html.push_str("<p>Not ranked: the design has fewer runs than numeric factors plus two.</p>");
    }
    html.push_str("<table class=ranking><tr><th>metric</th><th>min</th><th>max</th>");
    for (key, x) in factors {
        let (lo, hi) = range(x);
        html.push_str(&format!("<th>{}<br>{} – {}</th>", esc(key), number(lo), number(hi)));
    }
    html.push_str("<th>R²</th><th>first</th></tr>");
    for m in metrics {
        let pairs: Vec<(usize, f64)> = ok.iter().enumerate().filter_map(|(i, r)| value(r, m).map(|v| (i, v))).collect();
        if pairs.is_empty() {
            continue;
        }
        let (lo, hi) = range(&pairs.iter().map(|p| p.1).collect::<Vec<_>>());
        html.push_str(&format!("<tr><td>{}</td><td>{}</td><td>{}</td>", esc(m), number(lo), number(hi)));
        let ranked = rankings.iter().find(|r| &r.metric == m);
        let src = ranked.map(|r| &r.src);
        // A campaign's thousands of runs would make the page heavy: at most MINI_DOTS, evenly spaced in run order.
        let shown: Vec<(usize, f64)> = (0..pairs.len().min(MINI_DOTS)).map(|k| pairs[k * pairs.len() / pairs.len().min(MINI_DOTS)]).collect();
        for (j, (key, x)) in factors.iter().enumerate() {
            let (xv, yv): (Vec<f64>, Vec<f64>) = shown.iter().map(|&(i, v)| (x[i], v)).unzip();
            let coefficient = src.map_or(String::new(), |s| format!("SRC {:+.2}", s[j]));
            html.push_str(&format!("<td>{}<div class=legend>{coefficient}</div></td>", plot::mini_scatter(&format!("{m} against {key}"), &xv, &yv)?));
        }
        match ranked {
            Some(r) => {
                let first = r.src.iter().enumerate().max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).map_or("", |(j, _)| factors[j].0.as_str());
                html.push_str(&format!("<td>{:.3}</td><td>{}</td></tr>", r.r2, esc(first)));
            }
            None => html.push_str("<td></td><td></td></tr>"),
        }
    }
    html.push_str("</table>");
    Ok(html)
}

/// The distribution of each wheel-load channel's pseudo-damage over the runs: a histogram per channel (rows) and
/// wheel (columns).
fn damage_distributions(metrics: &[String], ok: &[&Row]) -> Result<String, AnalysisError> {
    let mut html = String::from("<h3>Pseudo-damage over the runs, per wheel and channel</h3><table class=damage><tr><th></th>");
    let corners = crate::model::corner::Corner::ALL.map(|c| c.name());
    for c in corners {
        html.push_str(&format!("<th>{c}</th>"));
    }
    html.push_str("</tr>");
    let mut channels: Vec<&str> = Vec::new();
    for m in metrics {
        if let Some(ch) = m.strip_prefix("wheel.").and_then(|r| r.strip_suffix(".damage")).and_then(|r| r.split_once('.')).map(|(_, ch)| ch) {
            if !channels.contains(&ch) {
                channels.push(ch);
            }
        }
    }
    for ch in channels {
        html.push_str(&format!("<tr><th>{}</th>", esc(ch)));
        for c in corners {
            let m = format!("wheel.{c}.{ch}.damage");
            let d: Vec<f64> = ok.iter().filter_map(|r| value(r, &m)).collect();
            html.push_str("<td>");
            if !d.is_empty() {
                let bins = ((d.len() as f64).sqrt().ceil() as usize).clamp(3, 30);
                let unit = if ch.starts_with('M') { "(N.m)^k" } else { "N^k" };
                html.push_str(&plot::histogram(&m, &format!("pseudo-damage [{unit}]"), &d, bins)?);
            }
            html.push_str("</td>");
        }
        html.push_str("</tr>");
    }
    html.push_str("</table>");
    Ok(html)
}

fn range(x: &[f64]) -> (f64, f64) {
    x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)))
}

/// A value for a table cell: four significant digits.
fn number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return v.to_string();
    }
    if !(1e-3..1e6).contains(&v.abs()) {
        return format!("{v:.3e}");
    }
    let decimals = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    format!("{v:.decimals$}")
}

pub fn page(spec: &Spec, rows: &[Row]) -> Result<String, AnalysisError> {
    let failed = rows.iter().filter(|r| r.status != "ok").count();
    let mut html = format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>wheelload sweep: {title}</title><style>\
         body{{font-family:sans-serif;max-width:80em;margin:2em auto}}figure{{display:inline-block;margin:0.3em}}figure.mini{{margin:0}}table.ranking td,table.damage td{{padding:1px 4px}}\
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
        // Ranking.
        let xs: Vec<&[f64]> = factors.iter().map(|(_, x)| x.as_slice()).collect();
        let rankings: Vec<Ranking> = metrics
            .iter()
            .filter_map(|m| {
                let y: Option<Vec<f64>> = ok.iter().map(|r| value(r, m)).collect();
                y.and_then(|y| ranking(m, &xs, &y))
            })
            .collect();
        html.push_str(&metric_grid(&factors, &metrics, &rankings, &ok)?);
        if matches!(spec.design, super::spec::Design::Saltelli { .. }) {
            html.push_str(&sobol_table(spec, rows, &sm.name, &metrics));
        }
        // Headline metrics against each factor, with their axes.
        html.push_str("<h3>Vertical loads against the factors</h3>");
        for m in metrics.iter().filter(|m| headline(m)) {
            let pairs: Vec<(usize, f64)> = ok.iter().enumerate().filter_map(|(i, r)| value(r, m).map(|v| (i, v))).collect();
            for (key, x) in &factors {
                let (xv, yv): (Vec<f64>, Vec<f64>) = pairs.iter().map(|&(i, v)| (x[i], v)).unzip();
                html.push_str(&plot::scatter(m, key, m.rsplit('.').next().unwrap_or(""), &xv, &yv)?);
            }
        }
        html.push_str(&damage_distributions(&metrics, &ok)?);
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
