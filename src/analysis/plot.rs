//! Inline SVG charts with plotters (no fonts, no network) for HTML pages: overlays of time histories, x–y loops,
//! correlation functions with their bands, scatter charts (also small ones for grids) and histograms. Each chart's legend is HTML under it, outside the plotting area, so it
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
    let x = padded_range(curves.iter().flat_map(|c| c.1.iter().copied()));
    let y = padded_range(curves.iter().flat_map(|c| c.2.iter().copied()));
    let frame = Frame { size, caption: Some((title, 16)), margin: 8, label_areas: (30, 60) };
    let svg = frame.draw(x, y, |chart| {
        chart.configure_mesh().x_desc(x_desc).y_desc(y_desc).draw().map_err(|e| e.to_string())?;
        for (k, (_, x, y)) in curves.iter().enumerate() {
            let c = COLOURS[k % COLOURS.len()];
            chart.draw_series(LineSeries::new(x.iter().copied().zip(y.iter().copied()), c.stroke_width(1))).map_err(|e| e.to_string())?;
        }
        Ok(())
    })?;
    let keys: Vec<(&str, RGBColor, bool)> = curves.iter().enumerate().map(|(k, c)| (c.0, COLOURS[k % COLOURS.len()], false)).collect();
    Ok(figure(&svg, &legend(&keys)))
}

/// The drawing area of a chart in f64 coordinates, as each chart here draws on.
type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// What every chart shares: the SVG's size, the caption (text and font size), the margin and the label areas
/// (x below, y left) around the plotting area.
struct Frame<'t> {
    size: (u32, u32),
    caption: Option<(&'t str, u32)>,
    margin: u32,
    label_areas: (u32, u32),
}

impl Frame<'_> {
    /// The SVG of a chart over the ranges `x` and `y` that `draw` fills (axes included).
    fn draw(&self, x: (f64, f64), y: (f64, f64), draw: impl FnOnce(&mut Chart<'_, '_>) -> Result<(), String>) -> Result<String, AnalysisError> {
        let mut svg = String::new();
        {
            let root = SVGBackend::with_string(&mut svg, self.size).into_drawing_area();
            root.fill(&WHITE).map_err(|e| e.to_string())?;
            let mut builder = ChartBuilder::on(&root);
            builder.margin(self.margin).x_label_area_size(self.label_areas.0).y_label_area_size(self.label_areas.1);
            if let Some((text, font)) = self.caption {
                builder.caption(text, ("sans-serif", font));
            }
            let mut chart = builder.build_cartesian_2d(x.0..x.1, y.0..y.1).map_err(|e| e.to_string())?;
            draw(&mut chart)?;
            root.present().map_err(|e| e.to_string())?;
        }
        Ok(svg)
    }
}

/// An SVG scatter chart of y against x (a metric against a factor, one dot per run).
pub fn scatter(title: &str, x_desc: &str, y_desc: &str, x: &[f64], y: &[f64]) -> Result<String, AnalysisError> {
    let frame = Frame { size: (300, 240), caption: Some((title, 13)), margin: 6, label_areas: (28, 56) };
    let svg = frame.draw(padded_range(x.iter().copied()), padded_range(y.iter().copied()), |chart| {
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
        Ok(())
    })?;
    Ok(figure(&svg, ""))
}

/// A small scatter chart without axes (a cell of a grid whose row and column name the ranges): the dots in a
/// frame, `tooltip` on hover.
pub fn mini_scatter(tooltip: &str, x: &[f64], y: &[f64]) -> Result<String, AnalysisError> {
    let (xr, yr) = (padded_range(x.iter().copied()), padded_range(y.iter().copied()));
    let frame = Frame { size: (110, 70), caption: None, margin: 2, label_areas: (0, 0) };
    let svg = frame.draw(xr, yr, |chart| {
        let border = Rectangle::new([(xr.0, yr.0), (xr.1, yr.1)], BLACK.mix(0.3).stroke_width(1));
        chart.draw_series(std::iter::once(border)).map_err(|e| e.to_string())?;
        chart.draw_series(x.iter().zip(y).map(|(&a, &b)| Circle::new((a, b), 2, BLUE.filled()))).map_err(|e| e.to_string())?;
        Ok(())
    })?;
    Ok(format!("<figure class=mini title=\"{}\">{svg}</figure>", super::report::esc(tooltip)))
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
    let frame = Frame { size: (260, 200), caption: Some((title, 12)), margin: 6, label_areas: (28, 36) };
    let svg = frame.draw((lo, hi), (0.0, top), |chart| {
        chart.configure_mesh().x_desc(x_desc).y_desc("runs").x_labels(3).x_label_formatter(&|v| tick(*v)).draw().map_err(|e| e.to_string())?;
        let bars = counts.iter().enumerate().map(|(k, &n)| {
            let x = lo + k as f64 * width;
            Rectangle::new([(x, 0.0), (x + width, n as f64)], BLUE.mix(0.5).filled())
        });
        chart.draw_series(bars).map_err(|e| e.to_string())?;
        Ok(())
    })?;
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
    let (x0, x1) = padded_range(ms.iter().copied());
    let top = c.values.iter().chain(&c.expected).fold(1.5 * c.band, |a, v| a.max(v.abs())) * 1.1;
    let frame = Frame { size: (450, 300), caption: Some((title, 16)), margin: 8, label_areas: (30, 60) };
    let svg = frame.draw((x0, x1), (-top, top), |chart| {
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
        Ok(())
    })?;
    let mut keys = vec![("residual", BLACK, false), ("99 % band of a white residual independent of the drive", RED, true)];
    if !c.expected.is_empty() {
        keys.push(("what the drive's own noise makes through the model", BLUE, false));
    }
    Ok(figure(&svg, &legend(&keys)))
}
