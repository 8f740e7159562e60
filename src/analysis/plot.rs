//! Inline SVG charts with plotters (no fonts, no network) for HTML pages: overlays of time histories, x–y loops,
//! correlation functions with their bands, scatter charts and histograms. Each chart's legend is HTML under it, outside the plotting area, so it
//! never hides the data.

use crate::analysis::error::AnalysisError;
use crate::analysis::residual_tests::Correlation;
use plotters::prelude::*;

/// The series' colours in order (the SVG's strokes and the legend's swatches).
const COLOURS: [RGBColor; 8] = [BLACK, RED, BLUE, GREEN, MAGENTA, CYAN, RGBColor(255, 128, 0), RGBColor(128, 0, 128)];

fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// The legend of a chart: a swatch of each series' colour and its name (`dashed` draws the swatch dashed).
fn legend(entries: &[(&str, RGBColor, bool)]) -> String {
    let items: String = entries
        .iter()
        .map(|(name, c, dashed)| {
            let style = if *dashed { "dashed" } else { "solid" };
            format!("<span class=key><span class=swatch style=\"border-top:3px {style} {}\"></span>{}</span>", hex(*c), super::report::esc(name))
        })
        .collect();
    format!("<div class=legend>{items}</div>")
}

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
        for (k, (_, x, y)) in curves.iter().enumerate() {
            let c = COLOURS[k % COLOURS.len()];
            chart.draw_series(LineSeries::new(x.iter().copied().zip(y.iter().copied()), c.stroke_width(1))).map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    let keys: Vec<(&str, RGBColor, bool)> = curves.iter().enumerate().map(|(k, c)| (c.0, COLOURS[k % COLOURS.len()], false)).collect();
    Ok(figure(&svg, &legend(&keys)))
}

/// An SVG scatter chart of y against x (a metric against a factor, one dot per run).
pub fn scatter(title: &str, x_desc: &str, y_desc: &str, x: &[f64], y: &[f64]) -> Result<String, AnalysisError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (300, 240)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (x0, x1) = padded_range(x.iter().copied());
        let (y0, y1) = padded_range(y.iter().copied());
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 13))
            .margin(6)
            .x_label_area_size(28)
            .y_label_area_size(56)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        chart
            .configure_mesh()
            .x_desc(x_desc)
            .y_desc(y_desc)
            .x_labels(4)
            .y_labels(5)
            .x_label_formatter(&|v| tick(*v))
            .y_label_formatter(&|v| tick(*v))
            .draw()
            .map_err(|e| e.to_string())?;
        chart.draw_series(x.iter().zip(y).map(|(&a, &b)| Circle::new((a, b), 2, BLUE.filled()))).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(figure(&svg, ""))
}

/// An SVG histogram of `values` in `bins` equal bins over their range (the count of runs in each).
pub fn histogram(title: &str, x_desc: &str, values: &[f64], bins: usize) -> Result<String, AnalysisError> {
    let bins = bins.max(1);
    let (lo, hi) = padded_range(values.iter().copied());
    let width = (hi - lo) / bins as f64;
    let mut counts = vec![0usize; bins];
    for v in values {
        counts[(((v - lo) / width) as usize).min(bins - 1)] += 1;
    }
    let top = counts.iter().copied().max().unwrap_or(0).max(1) as f64 * 1.1;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (300, 240)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 13))
            .margin(6)
            .x_label_area_size(28)
            .y_label_area_size(40)
            .build_cartesian_2d(lo..hi, 0.0..top)
            .map_err(|e| e.to_string())?;
        chart.configure_mesh().x_desc(x_desc).y_desc("runs").x_labels(4).x_label_formatter(&|v| tick(*v)).draw().map_err(|e| e.to_string())?;
        let bars = counts.iter().enumerate().map(|(k, &n)| {
            let x = lo + k as f64 * width;
            Rectangle::new([(x, 0.0), (x + width, n as f64)], BLUE.mix(0.5).filled())
        });
        chart.draw_series(bars).map_err(|e| e.to_string())?;
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(figure(&svg, ""))
}

/// A tick label short enough for a small chart: plain between 0.01 and 1e5, else in scientific notation.
fn tick(v: f64) -> String {
    if v == 0.0 || (1e-2..1e5).contains(&v.abs()) {
        format!("{v:.4}").trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.2e}")
    }
}

/// A chart and its legend as one figure of the page.
fn figure(svg: &str, legend: &str) -> String {
    format!("<figure>{svg}{legend}</figure>")
}

/// A correlation function as stems over the lag (in ms, `dt` the sample step), its 99 % band dashed, and the
/// correlation a known coloured part makes when there is one.
pub fn correlation(title: &str, dt: f64, c: &Correlation) -> Result<String, AnalysisError> {
    let ms: Vec<f64> = c.lags.iter().map(|&l| l as f64 * dt * 1e3).collect();
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (450, 300)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| e.to_string())?;
        let (x0, x1) = padded_range(ms.iter().copied());
        let top = c.values.iter().chain(&c.expected).fold(1.5 * c.band, |a, v| a.max(v.abs())) * 1.1;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, -top..top)
            .map_err(|e| e.to_string())?;
        chart.configure_mesh().x_desc("lag [ms]").y_desc("correlation [-]").draw().map_err(|e| e.to_string())?;
        chart
            .draw_series(ms.iter().zip(&c.values).map(|(&x, &v)| PathElement::new(vec![(x, 0.0), (x, v)], BLACK.stroke_width(2))))
            .map_err(|e| e.to_string())?;
        for side in [1.0, -1.0] {
            let line = [(x0, side * c.band), (x1, side * c.band)];
            chart.draw_series(DashedLineSeries::new(line, 6, 4, RED.stroke_width(1))).map_err(|e| e.to_string())?;
        }
        if !c.expected.is_empty() {
            chart.draw_series(LineSeries::new(ms.iter().copied().zip(c.expected.iter().copied()), BLUE.stroke_width(1))).map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    let mut keys = vec![("residual", BLACK, false), ("99 % band of a white residual independent of the drive", RED, true)];
    if !c.expected.is_empty() {
        keys.push(("what the drive's own noise makes through the model", BLUE, false));
    }
    Ok(figure(&svg, &legend(&keys)))
}
