//! Inline SVG line charts with plotters (no fonts, no network): overlays of time histories for HTML pages.

use crate::analysis::error::AnalysisError;
use plotters::prelude::*;

/// The range of the values with 5 % padding (a unit range when they are all equal).
fn padded_range(vals: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vals {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(hi > lo) {
        hi = lo + 1.0;
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// An SVG chart of several named series over a common time axis.
pub fn overlay(title: &str, unit: &str, t: &[f64], series: &[(&str, &[f64])]) -> Result<String, AnalysisError> {
    let curves: Vec<(&str, &[f64], &[f64])> = series.iter().map(|(n, y)| (*n, t, *y)).collect();
    lines(title, "time [s]", unit, (900, 300), &curves)
}

/// An SVG chart of several named (x, y) curves (e.g. force against travel loops).
pub fn xy(title: &str, x_unit: &str, y_unit: &str, curves: &[(&str, &[f64], &[f64])]) -> Result<String, AnalysisError> {
    lines(title, x_unit, y_unit, (450, 360), curves)
}

fn lines(title: &str, x_desc: &str, y_desc: &str, size: (u32, u32), curves: &[(&str, &[f64], &[f64])]) -> Result<String, AnalysisError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, size).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (x0, x1) = padded_range(curves.iter().flat_map(|c| c.1.iter().copied()));
        let (y0, y1) = padded_range(curves.iter().flat_map(|c| c.2.iter().copied()));
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart.configure_mesh().x_desc(x_desc).y_desc(y_desc).draw().map_err(|e| e.to_string())?;
        let colors = [BLACK, RED, BLUE, GREEN, MAGENTA, CYAN, RGBColor(255, 128, 0), RGBColor(128, 0, 128)];
        for (k, (name, x, y)) in curves.iter().enumerate() {
            let c = colors[k % colors.len()];
            chart
                .draw_series(LineSeries::new(x.iter().copied().zip(y.iter().copied()), c.stroke_width(1)))
                .map_err(|e| e.to_string())?
                .label(*name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 15, y)], c));
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(svg)
}
