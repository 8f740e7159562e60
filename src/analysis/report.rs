//! `wheelload report EXPERIMENT --out report.html`: one self-contained HTML page (inline SVG, no network)
//! telling the story of a bench or vehicle experiment: how well the vehicle as given matches (per-channel
//! metrics, overlays of every compared channel, force–travel loops on the bench, where the residual sits over
//! the driving channel × its rate, the worst windows and their events), which effect the diagnosis names, and
//! the error before and after refitting with it, per channel.

use crate::analysis::add_effect::AddedFit;
use crate::analysis::compare::{compare_records, simulate_with, Comparison, ResidualMap};
use crate::analysis::diagnose::Diagnosis;
use crate::analysis::drift::DriftBasis;
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::{Experiment, Rig};
use crate::analysis::plot;
use crate::analysis::residual_tests::{self, ResidualTests};
use crate::model::road::FlatRoad;
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::record::Record;
use crate::sim::simulation::Simulation;
use std::fmt::Write;

pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// Every k-th sample so a chart holds at most `max` points.
fn thin(x: &[f64], max: usize) -> Vec<f64> {
    let k = x.len().div_ceil(max).max(1);
    x.iter().step_by(k).copied().collect()
}

/// One table row of already escaped or formatted cells.
fn row(cells: &[String]) -> String {
    let mut s = String::from("<tr>");
    for c in cells {
        let _ = write!(s, "<td>{c}</td>");
    }
    s + "</tr>"
}

fn metrics_table(title: &str, c: &Comparison) -> String {
    let mut s = format!("<h3>{}</h3><table><tr><th>channel</th><th>NRMSE</th><th>peak error</th><th>correlation</th><th>ISO/TS 18571 R</th><th>grade</th><th>damage ratio</th><th>verdict</th></tr>", esc(title));
    for ch in &c.channels {
        let m = &ch.metrics;
        s.push_str(&row(&[
            esc(&m.channel),
            format!("{:.4}", m.nrmse),
            format!("{:.4e}", m.peak_error),
            format!("{:.4}", m.correlation),
            format!("{:.3}", m.iso18571.rating),
            esc(&m.iso18571.grade),
            format!("{:.3}", m.damage_ratio),
            esc(&m.verdict),
        ]));
    }
    s + "</table>"
}

/// The units of a page's channels: as the measurement or the model's record gives them, else as the vehicle's
/// output table does (built once, when first needed; a record without units is SI, `analysis::experiment`), else
/// "SI".
struct Units<'a> {
    e: &'a Experiment,
    model: &'a Record,
    ports: std::cell::OnceCell<Vec<crate::ports::Port>>,
}

impl Units<'_> {
    fn of(&self, name: &str) -> String {
        let in_record = |r: &Record| r.names.iter().position(|n| n == name).map(|i| r.units[i].clone()).filter(|u| !u.is_empty());
        let ports = || {
            self.ports.get_or_init(|| match VehicleModel::new(&self.e.vehicle, SteeringInput::Angle) {
                Ok(model) => Simulation::at_design(model, Box::new(FlatRoad), 0.0).output_ports(),
                Err(_) => Vec::new(),
            })
        };
        in_record(&self.e.meas)
            .or_else(|| in_record(self.model))
            .or_else(|| ports().iter().find(|p| p.name == name).map(|p| p.unit.clone()))
            .unwrap_or_else(|| "SI".to_string())
    }
}

/// The residual map as a coloured table (blue: model below the measurement, red: above) with its colour bar;
/// `unit` is the residual's, `x_unit` the drive's.
fn map_table(title: &str, m: &ResidualMap, unit: &str, x_unit: &str) -> String {
    let peak = m.mean.iter().flatten().flatten().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-12);
    let mut s = format!(
        "<h3>{}</h3><p>Mean residual (model − measured, {unit}) over {} ({x_unit}, rows) × its rate ({x_unit}/s, columns, {:.3} … {:.3}); blank: fewer than 10 samples.</p>\
         <div class=colourbar><span>−{peak:.3e} {unit}</span><span class=bar></span><span>+{peak:.3e} {unit}</span></div><table class=map>",
        esc(title),
        esc(&m.x_channel),
        m.y_edges[0],
        m.y_edges[m.y_edges.len() - 1],
    );
    for (i, row) in m.mean.iter().enumerate() {
        let _ = write!(s, "<tr><th>{:.4}</th>", m.x_edges[i]);
        for v in row {
            match v {
                Some(x) => {
                    let a = (x / peak).clamp(-1.0, 1.0);
                    let (r, b) = if a > 0.0 { (255, (255.0 * (1.0 - a)) as u8) } else { ((255.0 * (1.0 + a)) as u8, 255) };
                    let g = (255.0 * (1.0 - a.abs())) as u8;
                    let _ = write!(s, "<td style=\"background:rgb({r},{g},{b})\" title=\"{x:.3e}\"></td>");
                }
                None => s.push_str("<td></td>"),
            }
        }
        s.push_str("</tr>");
    }
    s + "</table>"
}

fn with_channel(e: &Experiment, name: &str, y: &[f64]) -> Record {
    let mut r = Record::new(&[name], &[""]);
    for (t, v) in e.meas.time.iter().zip(y) {
        r.push(*t, &[*v]);
    }
    r
}

/// Per channel: where the residual's power sits and how much of it is coherent with each input, as given and
/// with the added effect (a share above the 1 % level means the residual still follows that input).
fn spectrum_table(given: &Comparison, after: Option<&Comparison>) -> String {
    let mut s = String::from("<h3>Residual spectrum and coherence with the inputs</h3><table><tr><th>channel</th><th>model</th><th>peak [Hz]</th><th>coherent share of the residual power, per input (1 % level)</th></tr>");
    let rows = given.channels.iter().map(|c| ("as given", c)).chain(after.into_iter().flat_map(|a| a.channels.iter().map(|c| ("with the effect", c))));
    for (label, c) in rows {
        let Some(sp) = &c.spectrum else { continue };
        let co: Vec<String> = sp.coherence.iter().map(|i| format!("{}: {:.2} ({:.2})", esc(&i.input), i.coherent_share, i.threshold)).collect();
        let _ = write!(s, "<tr><td>{}</td><td>{label}</td><td>{:.3}</td><td>{}</td></tr>", esc(&c.metrics.channel), sp.peak_hz, co.join("; "));
    }
    s + "</table>"
}

/// How many compared channels get their own overlays (the metrics tables list them all).
const OVERLAID_CHANNELS: usize = 6;

/// The page. `model_given` is the model as given on the measurement instants (`compare::simulate`).
pub fn html(e: &Experiment, model_given: &Record, diagnosis: &Diagnosis, added: Option<&AddedFit>) -> Result<String, AnalysisError> {
    let given = compare_records(e, model_given)?;
    // The model after the refit, on the measurement instants: the bench force the refit computed (it holds the
    // bench's force offset too), or the fitted vehicle driven through the manoeuvre again.
    let model_after = match added {
        Some(a) => Some(match e.spec.rig {
            Rig::SuspensionBench => with_channel(e, "bench.force", &a.model_after),
            Rig::Vehicle | Rig::KcRig | Rig::TireRig | Rig::SteeringRig => simulate_with(e, &a.vehicle)?,
        }),
        None => None,
    };
    let after = model_after.as_ref().map(|m| compare_records(e, m)).transpose()?;
    let units = Units { e, model: model_given, ports: std::cell::OnceCell::new() };
    let mut s = String::from(
        "<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>wheelload report</title><style>body{font-family:sans-serif;max-width:80em;margin:2em auto;padding:0 1em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:2px 6px;font-size:90%}table.map td{width:1.6em;height:1.1em;padding:0}.big{font-size:130%}.pair{display:flex;flex-wrap:wrap;gap:1em}figure{margin:1em 0}.legend{font-size:90%;margin:0.2em 0 0 60px}.key{margin-right:1.5em;white-space:nowrap}.swatch{display:inline-block;width:2em;margin-right:0.4em;vertical-align:middle}.colourbar{display:flex;align-items:center;gap:0.5em;font-size:90%;margin:0.3em 0}.colourbar .bar{display:inline-block;width:16em;height:0.9em;border:1px solid #999;background:linear-gradient(to right,rgb(0,0,255),rgb(255,255,255),rgb(255,0,0))}</style></head><body>",
    );
    let what = match &e.spec.maneuver {
        Some(m) if e.spec.rig == Rig::Vehicle => format!("{}, manoeuvre {m}", e.spec.rig.title()),
        _ => e.spec.rig.title().to_string(),
    };
    let _ = write!(
        s,
        "<h1>Model against measurement</h1><p>Experiment <code>{}</code> ({}), {} samples at {:.4} s; vehicle <i>{}</i>.</p>",
        esc(&e.file.display().to_string()),
        esc(&what),
        e.meas.len(),
        e.dt,
        esc(&e.vehicle.params.name)
    );
    for n in &given.notes {
        let _ = write!(s, "<p>note: {}</p>", esc(n));
    }
    // The story in numbers.
    s.push_str("<h2>Summary</h2><p class=big>");
    let _ = write!(s, "Diagnosis: <b>{}</b>.<br>", esc(&diagnosis.verdict));
    if let Some(a) = added {
        let of = match e.spec.rig {
            Rig::SuspensionBench => "bench.force".to_string(),
            Rig::Vehicle | Rig::KcRig | Rig::TireRig | Rig::SteeringRig => {
                format!("the {} compared channels (each over its range, stacked)", e.spec.compare.len())
            }
        };
        let _ = write!(
            s,
            "NRMSE of {}: vehicle as given {:.4} → base parameters re-tuned {:.4} → with <b>{}</b> added {:.4} ({:.1}× lower than re-tuned).",
            esc(&of),
            a.nrmse_given,
            a.nrmse_retuned,
            esc(&a.effect),
            a.nrmse_after,
            a.nrmse_retuned / a.nrmse_after.max(1e-12)
        );
    }
    s.push_str("</p>");
    s.push_str(&sensors(diagnosis));
    s.push_str(&metrics_table("Vehicle as given", &given));
    if let Some(c) = &after {
        s.push_str(&metrics_table("With the added effect (refitted)", c));
    }
    // Overlays per compared channel: the whole record, then the channel's worst window of the vehicle as given.
    s.push_str("<h2>Where it fails</h2>");
    let t = &e.meas.time;
    for (k, ch) in given.channels.iter().take(OVERLAID_CHANNELS).enumerate() {
        let name = ch.metrics.channel.as_str();
        let (Some(meas), Some(model0)) = (e.meas.channel(name), model_given.channel(name)) else { continue };
        let unit = units.of(name);
        let mut series: Vec<(&str, Vec<f64>)> = vec![("measured", meas), ("model as given", model0)];
        if let Some(y) = model_after.as_ref().and_then(|m| m.channel(name)) {
            series.push(("with the added effect", y));
        }
        let thin_series: Vec<(&str, Vec<f64>)> = series.iter().map(|(n, y)| (*n, thin(y, 3000))).collect();
        let refs: Vec<(&str, &[f64])> = thin_series.iter().map(|(n, y)| (*n, y.as_slice())).collect();
        s.push_str(&plot::overlay(&format!("{name}, whole record"), &unit, &thin(t, 3000), &refs)?);
        if let Some(w) = ch.worst_windows.first() {
            let idx: Vec<usize> = (0..t.len()).filter(|&k| t[k] >= w.t_start && t[k] <= w.t_end).collect();
            let tw: Vec<f64> = idx.iter().map(|&k| t[k]).collect();
            let cut: Vec<(&str, Vec<f64>)> = series.iter().map(|(n, y)| (*n, idx.iter().map(|&k| y[k]).collect())).collect();
            let refs: Vec<(&str, &[f64])> = cut.iter().map(|(n, y)| (*n, y.as_slice())).collect();
            s.push_str(&plot::overlay(&format!("{name}, worst window {:.2}–{:.2} s (NRMSE {:.4})", w.t_start, w.t_end, w.nrmse), &unit, &tw, &refs)?);
        }
        if k == 0 && e.spec.rig == Rig::SuspensionBench {
            // Loops over the slow triangle (the first quarter of the record).
            let drive = e.meas.channel(&e.spec.drive[0]).ok_or("report: no drive channel")?;
            let n4 = t.len() / 4;
            let loop_curves: Vec<(&str, Vec<f64>, Vec<f64>)> = series.iter().map(|(n, y)| (*n, thin(&drive[..n4], 3000), thin(&y[..n4], 3000))).collect();
            let refs: Vec<(&str, &[f64], &[f64])> = loop_curves.iter().map(|(n, x, y)| (*n, x.as_slice(), y.as_slice())).collect();
            s.push_str(&plot::xy("force against travel, first quarter of the record", "travel [m]", "force [N]", &refs)?);
        }
    }
    s.push_str("<h3>Worst windows of the vehicle as given, with their events</h3><ul>");
    for ch in &given.channels {
        for w in &ch.worst_windows {
            let evs: Vec<String> = w.events.iter().map(|ev| format!("{:.3} s {}", ev.t, esc(&ev.kind))).collect();
            let _ = write!(
                s,
                "<li>{}: {:.3}–{:.3} s: NRMSE {:.4}; {}</li>",
                esc(&ch.metrics.channel),
                w.t_start,
                w.t_end,
                w.nrmse,
                if evs.is_empty() { "no event".into() } else { evs.join(", ") }
            );
        }
    }
    s.push_str("</ul>");
    if let Some(c) = given.channels.first() {
        let (unit, x_unit) = (units.of(&c.metrics.channel), units.of(&c.map.x_channel));
        s.push_str(&map_table(&format!("Residual map of {}, vehicle as given", c.metrics.channel), &c.map, &unit, &x_unit));
        if let Some(a) = after.as_ref().and_then(|a| a.channels.first()) {
            s.push_str(&map_table(&format!("Residual map of {}, with the added effect", a.metrics.channel), &a.map, &unit, &x_unit));
        }
    }
    s.push_str(&spectrum_table(&given, after.as_ref()));
    // The diagnosis.
    s.push_str(
        "<h2>Which effect is missing</h2><table><tr><th>candidate</th><th>ERR</th><th>amplitude</th><th>± σ</th><th>κ</th><th>LM</th><th>flags</th></tr>",
    );
    for c in &diagnosis.candidates {
        s.push_str(&row(&[
            esc(&c.name),
            format!("{:.4}", c.err),
            format!("{:.4}", c.amplitude),
            format!("{:.2e}", c.amplitude_std),
            format!("{:.3}", c.kappa),
            format!("{:.1}", c.lm),
            esc(&c.flags.join("; ")),
        ]));
    }
    let _ = write!(
        s,
        "</table><p>Residual of the re-tuned baseline: whiteness Ljung–Box Q(20) = {:.1}; cross-correlation with the input Q = {:.1} (threshold {:.1}).</p>",
        diagnosis.whiteness_q, diagnosis.input_q, diagnosis.input_threshold
    );
    s.push_str(&residual_figures("Residual tests of the re-tuned baseline", &diagnosis.residual_tests)?);
    if let Some(m) = &model_after {
        let slow_degree = diagnosis.residual_tests.first().map_or(crate::analysis::drift::DRIFT_DEGREE, |t| t.slow_degree);
        s.push_str(&residual_figures("Residual tests with the added effect (refitted)", &refit_tests(e, m, slow_degree))?);
    }
    if !diagnosis.not_identifiable.is_empty() {
        let _ = write!(
            s,
            "<p>Not identifiable with this data (not excited, absorbed by the re-tune, or below the noise at a typical amplitude): {}.</p>",
            esc(&diagnosis.not_identifiable.join(", "))
        );
    }
    if let Some(a) = added {
        s.push_str("<h2>Refit with the effect added</h2><table><tr><th>parameter</th><th>value</th><th>standard deviation</th></tr>");
        for ((n, v), sd) in a.names.iter().zip(&a.values).zip(&a.std_dev) {
            let sd = if sd.is_finite() { format!("{sd:.3e}") } else { "not identified by this record".to_string() };
            let _ = write!(s, "<tr><td><code>{}</code></td><td>{v:.6}</td><td>{sd}</td></tr>", esc(n));
        }
        s.push_str("</table>");
    }
    s.push_str("</body></html>");
    Ok(s)
}

/// The residual tests of the refitted model on each compared channel: measured less model, the slow shapes of
/// `slow_degree` removed, as the diagnosis's noise tests remove them.
fn refit_tests(e: &Experiment, model: &Record, slow_degree: usize) -> Vec<ResidualTests> {
    let Some(u) = e.meas.channel(&e.spec.drive[0]) else { return Vec::new() };
    e.spec
        .compare
        .iter()
        .filter_map(|name| {
            let (y, m) = (e.meas.channel(name)?, model.channel(name)?);
            let r: Vec<f64> = y.iter().zip(&m).map(|(a, b)| a - b).collect();
            let r = DriftBasis::new(r.len(), 1, slow_degree).remove(&r);
            Some(residual_tests::of(name, &e.spec.drive[0], &r, &u, e.dt, slow_degree, None))
        })
        .collect()
}

/// The residual tests of each compared channel (`analysis::residual_tests`): autocorrelation and cross-correlation
/// with the drive, side by side.
fn residual_figures(title: &str, tests: &[ResidualTests]) -> Result<String, AnalysisError> {
    let mut s = format!(
        "<h3>{}</h3><p>A residual the model explains stays inside the dashed 99 % bands: \
         its autocorrelation (is it white?) and its cross-correlation with the drive (does the model miss something the drive does?). \
         A positive lag is the residual after the drive.</p>",
        esc(title)
    );
    for t in tests.iter().take(OVERLAID_CHANNELS) {
        let (a, c) = (&t.autocorrelation, &t.cross_correlation);
        let _ = write!(
            s,
            "<div class=pair>{}{}</div>",
            plot::correlation(&format!("{}: autocorrelation", t.channel), t.dt, a)?,
            plot::correlation(&format!("{} against {}: cross-correlation", t.channel, t.input), t.dt, c)?
        );
        let _ = write!(
            s,
            "<p>{}: {} of {} lags of the autocorrelation and {} of {} of the cross-correlation outside their bands ({} samples).</p>",
            esc(&t.channel),
            a.outside(),
            a.lags.len(),
            c.outside(),
            c.lags.len(),
            t.samples
        );
    }
    Ok(s)
}

/// What the record shows of its sensors and what the catalogue leaves (`diagnose`'s `sensors` and `unexplained`).
fn sensors(d: &Diagnosis) -> String {
    let mut items: Vec<String> = d.sensors.declared.iter().map(|x| format!("declared: {}", esc(x))).collect();
    items.extend(d.sensors.gains.iter().map(|x| esc(&x.to_string())));
    items.extend(d.sensors.caveats.iter().map(|x| esc(x)));
    items.extend(d.sensors.delays.iter().map(|x| esc(&x.to_string())));
    items.push(format!("slow drift: {}, estimated with the base parameters", crate::analysis::drift::describe(d.sensors.drift_degree)));
    for x in &d.sensors.drives {
        items.push(if x.noise_std > 0.0 {
            format!(
                "drive {}: Savitzky–Golay derivative over {} samples (content to {:.1} Hz, sensor noise {:.3e} rms)",
                esc(&x.channel),
                2 * x.half_window + 1,
                x.signal_band_hz,
                x.noise_std
            )
        } else {
            format!("drive {}: no noise plateau, five-point derivative", esc(&x.channel))
        });
    }
    if let Some(u) = &d.unexplained {
        for r in &u.region {
            items.push(format!(
                "unexplained: {} holds {:.0} % of the residual in {:.0} % of the record",
                esc(&r.description),
                100.0 * r.energy_share,
                100.0 * r.sample_share
            ));
        }
    }
    format!("<h2>Sensors and what is left</h2><ul>{}</ul>", items.iter().map(|i| format!("<li>{i}</li>")).collect::<String>())
}
