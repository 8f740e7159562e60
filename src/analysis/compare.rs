//! `wheelload compare EXPERIMENT`: runs the model for an experiment, aligns it to the measurement time base,
//! scores every compared channel (`metrics`) and shows where it fails (docs/diagnosis.md §2 items 1–3).
//!
//! - Bench: `suspension_bench::run` driven by the measured travel at the measurement step.
//! - Vehicle: the manoeuvre with the measured driver inputs (`experiment` header), recorded at the measurement
//!   rate, then linearly interpolated onto the measurement instants.
//! - Worst windows: sliding NRMSE (window RMS error / range of the whole measurement) over 1 s windows with
//!   50 % overlap; the 3 worst, non-overlapping, with the events in them: velocity reversals of the driving
//!   channel (turning points with a hysteresis of 2 % of its range), its peak |value|, bump-stop contact
//!   (a travel channel beyond `effects.bump_stop.stop.jounce_clearance`, whether or not the effect is on) and
//!   steering reversals (`driver.sw_angle` or `driver.sw_torque`, same hysteresis).
//! - Residual map: mean and RMS of (model − meas) over (drive value × its rate, central differences) in 10×10
//!   equal bins spanning the data; bins with fewer than 10 samples are masked (null).
//!
//! Limits: one map per compared channel, over the first drive channel only; no spectra, loops or attribution yet.
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::{self, interp, Experiment, Rig};
use crate::analysis::metrics::{channel_metrics, range, rms_diff, ChannelMetrics, MetricOptions};
use crate::analysis::spectrum::{residual_spectrum, ResidualSpectrum};
use crate::sim::assembly::{SteeringInput, VehicleModel};
use crate::sim::maneuver::{self, SpeedSpec, SteeringMode, SteeringSpec, TableSpec, TorqueTableSpec};
use crate::sim::record::{write_atomic, Record};
use crate::sim::rigs::kc_rig::{self, KcInput};
use crate::sim::rigs::tire_rig::{self, Pad, TireRig};
use crate::sim::rigs::{steering_rig, suspension_bench};
use crate::sim::run::{run, RunOptions};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

pub const WINDOW_S: f64 = 1.0;
pub const TOP_WINDOWS: usize = 3;
pub const MAP_BINS: usize = 10;
pub const MAP_MIN_COUNT: usize = 10;

#[derive(Clone, Debug, Serialize)]
pub struct Event {
    pub t: f64,
    pub kind: String,
    pub channel: String,
    pub value: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Window {
    pub t_start: f64,
    pub t_end: f64,
    pub nrmse: f64,
    pub events: Vec<Event>,
}

/// Residual statistics over (x = drive value, y = its rate); `mean[i][j]` is x-bin i, y-bin j.
#[derive(Clone, Debug, Serialize)]
pub struct ResidualMap {
    pub x_channel: String,
    pub x_edges: Vec<f64>,
    pub y_edges: Vec<f64>,
    pub count: Vec<Vec<usize>>,
    pub mean: Vec<Vec<Option<f64>>>,
    pub rms: Vec<Vec<Option<f64>>>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ChannelReport {
    pub metrics: ChannelMetrics,
    pub worst_windows: Vec<Window>,
    pub map: ResidualMap,
    /// Residual spectrum in octave bands and its coherence with each drive channel (None: record too short).
    pub spectrum: Option<ResidualSpectrum>,
}

#[derive(Clone, Debug, Serialize)]
pub struct Comparison {
    pub experiment: String,
    pub rig: Rig,
    pub samples: usize,
    pub dt: f64,
    pub notes: Vec<String>,
    pub events: Vec<Event>,
    pub channels: Vec<ChannelReport>,
}

/// Model channels on the measurement instants, by name (drive and compare channels that the model has).
pub fn simulate(e: &Experiment) -> Result<Record, AnalysisError> {
    simulate_with(e, &e.vehicle)
}

/// [`simulate`] for another vehicle (identification, the refitted vehicle of a report).
pub fn simulate_with(e: &Experiment, vehicle: &crate::model::vehicle::Vehicle) -> Result<Record, AnalysisError> {
    let f = e.file.display();
    match e.spec.rig {
        Rig::SuspensionBench => {
            let corner = e.corner.ok_or("no corner")?;
            let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
            let drive = crate::analysis::problem::bench::drive(e)?;
            let force = suspension_bench::run_with_rate(&model, corner, &drive.value, &drive.rate, e.dt);
            for c in &e.spec.compare {
                if c != "bench.force" {
                    return Err(format!("{f}: compare: the suspension bench outputs only bench.force, not '{c}'").into());
                }
            }
            let mut r = Record::new(&["bench.force"], &["N"]);
            for (k, t) in e.meas.time.iter().enumerate() {
                r.push(*t, &[force[k]]);
            }
            Ok(r)
        }
        Rig::KcRig => {
            let corner = e.corner.ok_or("no corner")?;
            let c = corner.name();
            let input = |q: &str| e.meas.channel(&format!("tire.{c}.{q}")).unwrap_or_else(|| vec![0.0; e.meas.len()]);
            let travel = e.meas.channel(&e.spec.drive[0]).ok_or("no drive channel")?;
            let (fx, fy, mz) = (input("Fx"), input("Fy"), input("Mz"));
            let inputs: Vec<KcInput> = (0..travel.len()).map(|k| KcInput { travel: travel[k], fx: fx[k], fy: fy[k], mz: mz[k] }).collect();
            let out = kc_rig::run(&vehicle.params, corner, &inputs);
            let names = kc_rig::OUTPUTS.map(|q| format!("wheel.{c}.{q}"));
            let refs: Vec<&str> = names.iter().map(|n| n.as_str()).collect();
            let mut r = Record::new(&refs, &["rad", "rad", "m", "m"]);
            for (k, t) in e.meas.time.iter().enumerate() {
                r.push(*t, &out[k].values());
            }
            Ok(r)
        }
        Rig::TireRig => {
            let corner = e.corner.ok_or("no corner")?;
            let model = VehicleModel::new(vehicle, SteeringInput::Angle)?;
            let pad_of = |q: &str| e.meas.channel(&format!("pad.{q}")).unwrap_or_else(|| vec![0.0; e.meas.len()]);
            let (z, x, y, yaw) = (pad_of("z"), pad_of("x"), pad_of("y"), pad_of("yaw"));
            let pads: Vec<Pad> = (0..e.meas.len()).map(|k| Pad { z: z[k], x: x[k], y: y[k], yaw: yaw[k] }).collect();
            let out = TireRig::new(&model, corner).rolling(e.spec.speed.unwrap_or(0.0)).run(&pads, e.dt);
            let names = tire_rig::WRENCH.map(|q| format!("wheel.{}.{q}", corner.name()));
            let refs: Vec<&str> = names.iter().map(|n| n.as_str()).collect();
            let mut r = Record::new(&refs, &["N", "N", "N", "N m", "N m", "N m"]);
            for (k, t) in e.meas.time.iter().enumerate() {
                r.push(*t, &out[k].wheel);
            }
            Ok(r)
        }
        Rig::SteeringRig => {
            let sw = e.meas.channel("steer.sw_angle").ok_or("no steer.sw_angle")?;
            let load = e.meas.channel("steer.rack_load").unwrap_or_default();
            let out = steering_rig::run(vehicle, &sw, &load, e.spec.rack_stiffness, e.spec.speed.unwrap_or(steering_rig::DEFAULT_SPEED), e.dt)?;
            let mut r = Record::new(&steering_rig::OUTPUTS.map(|o| o.0), &steering_rig::OUTPUTS.map(|o| o.1));
            for (k, t) in e.meas.time.iter().enumerate() {
                r.push(*t, &out.row(k));
            }
            Ok(r)
        }
        Rig::Vehicle => simulate_vehicle(e, vehicle),
    }
}

/// A vehicle experiment's compared channels for another vehicle (identification).
pub fn simulate_vehicle(e: &Experiment, vehicle: &crate::model::vehicle::Vehicle) -> Result<Record, AnalysisError> {
    let f = e.file.display();
    let name = e.spec.maneuver.as_deref().unwrap_or_default();
    let local = e.base_dir.join(name);
    let arg = if local.is_file() { local.display().to_string() } else { name.to_string() };
    let (mut m, mdir) = maneuver::load(&arg).map_err(|er| format!("{f}: maneuver: {er}"))?;
    let time = e.meas.time.clone();
    let ch = |n: &str| e.meas.channel(n);
    let has = |n: &str| e.spec.drive.iter().any(|d| d == n);
    const DRIVES: [&str; 5] = ["driver.sw_angle", "driver.sw_torque", "driver.drive_torque", "driver.brake_torque", "body.vx"];
    for d in &e.spec.drive {
        if !DRIVES.contains(&d.as_str()) {
            return Err(format!("{f}: drive: the vehicle rig cannot be driven by '{d}' ({})", DRIVES.join(", ")).into());
        }
    }
    if has("driver.sw_angle") && has("driver.sw_torque") {
        return Err(format!("{f}: drive: give driver.sw_angle or driver.sw_torque, not both").into());
    }
    for (n, mode) in [("driver.sw_angle", SteeringMode::Angle), ("driver.sw_torque", SteeringMode::Torque)] {
        if has(n) {
            m.steering_mode = mode;
            m.steering = SteeringSpec::Table(TableSpec { file: None, column: "steer".into(), time: Some(time.clone()), value: ch(n) });
        }
    }
    if has("driver.drive_torque") != has("driver.brake_torque") {
        return Err(format!("{f}: drive: driver.drive_torque and driver.brake_torque go together").into());
    }
    if has("body.vx") && has("driver.drive_torque") {
        return Err(format!("{f}: drive: give the measured speed body.vx or the drive and brake torques, not both").into());
    }
    if let Some(v) = has("body.vx").then(|| ch("body.vx")).flatten() {
        // The measured speed: the run starts at its first value and the speed driver follows it (a slightly
        // negative reading at standstill is a sensor's zero: the driver has no reverse, it holds the car).
        if let Some(bad) = v.iter().find(|x| !x.is_finite()) {
            return Err(format!("{f}: body.vx: {bad} m/s: a measured speed must be finite").into());
        }
        m.initial_speed = v[0].max(0.0);
        m.speed = SpeedSpec::follow(time.clone(), v);
    }
    if has("driver.drive_torque") {
        m.speed = SpeedSpec::Open(TorqueTableSpec {
            file: None,
            drive_column: "drive_torque".into(),
            brake_column: "brake_torque".into(),
            time: Some(time.clone()),
            drive_torque: ch("driver.drive_torque"),
            brake_torque: ch("driver.brake_torque"),
        });
    }
    m.duration = m.duration.min(time[time.len() - 1]);
    let rec = run(vehicle, &m, &mdir, &RunOptions { sample_rate: Some(1.0 / e.dt), progress: false })?;
    let mut out = Record::new(&[], &[]);
    out.time = time.clone();
    out.rows = vec![Vec::new(); time.len()];
    let step = rec.time.get(1).zip(rec.time.first()).map_or(e.dt, |(b, a)| b - a);
    for c in &e.spec.compare {
        // A declared sensor reads the model's motion as it would read the car's.
        let y = match e.spec.sensors.get(c) {
            Some(s) => {
                let angle = s.angle.as_ref().and_then(|a| e.meas.channel(a)).map(|a| interp(&e.meas.time, &a, &rec.time));
                s.reading(c, &rec, step, angle.as_deref())
            }
            None => rec.channel(c),
        };
        let y = y.ok_or_else(|| format!("{f}: compare: the model has no channel '{c}'"))?;
        let yi = interp(&rec.time, &y, &time);
        out.names.push(c.clone());
        out.units.push(String::new());
        for (row, v) in out.rows.iter_mut().zip(yi) {
            row.push(v);
        }
    }
    Ok(out)
}

pub use crate::sim::rigs::rate;

/// Turning points with hysteresis `h`: indices where the signal reverses after moving at least `h`.
pub fn turning_points(x: &[f64], h: f64) -> Vec<usize> {
    let mut out = Vec::new();
    if x.is_empty() {
        return out;
    }
    let (mut ext, mut dir) = (0usize, 0i8);
    for k in 1..x.len() {
        match dir {
            0 => {
                if x[k] - x[ext] > h {
                    dir = 1;
                    ext = k;
                } else if x[ext] - x[k] > h {
                    dir = -1;
                    ext = k;
                }
            }
            1 => {
                if x[k] > x[ext] {
                    ext = k;
                } else if x[ext] - x[k] > h {
                    out.push(ext);
                    dir = -1;
                    ext = k;
                }
            }
            _ => {
                if x[k] < x[ext] {
                    ext = k;
                } else if x[k] - x[ext] > h {
                    out.push(ext);
                    dir = 1;
                    ext = k;
                }
            }
        }
    }
    out
}

/// Events over the whole record (sorted by time).
fn events(e: &Experiment) -> Vec<Event> {
    let t = &e.meas.time;
    let mut ev = Vec::new();
    let clearance = e.vehicle.params.effects.bump_stop.stop.jounce_clearance;
    // Drive channels, and measured steering channels even when they are only compared.
    let names: Vec<&String> = e.meas.names.iter().filter(|n| e.spec.drive.contains(n) || n.starts_with("driver.sw_")).collect();
    for name in names {
        let Some(x) = e.meas.channel(name) else { continue };
        let steer = name.starts_with("driver.sw_");
        let kind = if steer { "steering reversal" } else { "velocity reversal" };
        for k in turning_points(&x, 0.02 * range(&x)) {
            ev.push(Event { t: t[k], kind: kind.into(), channel: name.clone(), value: x[k] });
        }
        if name.ends_with(".travel") {
            let mut inside = false;
            for k in 0..x.len() {
                if x[k] > clearance && !inside {
                    ev.push(Event { t: t[k], kind: format!("bump-stop contact (travel > {clearance} m)"), channel: name.clone(), value: x[k] });
                }
                inside = x[k] > clearance;
            }
        }
    }
    ev.sort_by(|a, b| a.t.total_cmp(&b.t));
    ev
}

/// The `top` worst windows by NRMSE, non-overlapping, with their events and the drive channel's peak.
pub fn worst_windows(e: &Experiment, meas: &[f64], model: &[f64], all: &[Event], top: usize) -> Vec<Window> {
    let n = meas.len();
    let w = ((WINDOW_S / e.dt).round() as usize).clamp(2, n);
    let hop = (w / 2).max(1);
    let rng = range(meas).max(f64::MIN_POSITIVE);
    let mut cand: Vec<(usize, f64)> = Vec::new();
    let mut s = 0;
    while s + w <= n {
        cand.push((s, rms_diff(&meas[s..s + w], &model[s..s + w]) / rng));
        s += hop;
    }
    cand.sort_by(|a, b| b.1.total_cmp(&a.1));
    let mut chosen: Vec<(usize, f64)> = Vec::new();
    for c in cand {
        if chosen.len() >= top {
            break;
        }
        if chosen.iter().all(|(s0, _)| c.0 + w <= *s0 || *s0 + w <= c.0) {
            chosen.push(c);
        }
    }
    let t = &e.meas.time;
    let drive = e.meas.channel(&e.spec.drive[0]).unwrap_or_default();
    chosen
        .into_iter()
        .map(|(s, v)| {
            let (t0, t1) = (t[s], t[s + w - 1]);
            let mut events: Vec<Event> = all.iter().filter(|ev| ev.t >= t0 && ev.t <= t1).cloned().collect();
            if let Some(k) = (s..s + w).max_by(|a, b| drive[*a].abs().total_cmp(&drive[*b].abs())) {
                events.push(Event { t: t[k], kind: "peak |drive|".into(), channel: e.spec.drive[0].clone(), value: drive[k] });
            }
            Window { t_start: t0, t_end: t1, nrmse: v, events }
        })
        .collect()
}

fn edges(x: &[f64], bins: usize) -> Vec<f64> {
    let lo = x.iter().cloned().fold(f64::INFINITY, f64::min);
    let mut hi = x.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    if hi <= lo {
        hi = lo + 1.0;
    }
    (0..=bins).map(|k| lo + (hi - lo) * k as f64 / bins as f64).collect()
}

/// Residual map over (x × ẋ).
pub fn residual_map(x_channel: &str, x: &[f64], dt: f64, residual: &[f64]) -> ResidualMap {
    let xd = rate(x, dt);
    let (ex, ey) = (edges(x, MAP_BINS), edges(&xd, MAP_BINS));
    let bin = |v: f64, e: &[f64]| (((v - e[0]) / (e[MAP_BINS] - e[0]) * MAP_BINS as f64) as usize).min(MAP_BINS - 1);
    let mut count = vec![vec![0usize; MAP_BINS]; MAP_BINS];
    let mut sum = vec![vec![0.0; MAP_BINS]; MAP_BINS];
    let mut sq = vec![vec![0.0; MAP_BINS]; MAP_BINS];
    for k in 0..x.len() {
        let (i, j) = (bin(x[k], &ex), bin(xd[k], &ey));
        count[i][j] += 1;
        sum[i][j] += residual[k];
        sq[i][j] += residual[k] * residual[k];
    }
    let stat = |f: &dyn Fn(usize, usize) -> f64| -> Vec<Vec<Option<f64>>> {
        (0..MAP_BINS).map(|i| (0..MAP_BINS).map(|j| (count[i][j] >= MAP_MIN_COUNT).then(|| f(i, j))).collect()).collect()
    };
    let mean = stat(&|i, j| sum[i][j] / count[i][j] as f64);
    let rms = stat(&|i, j| (sq[i][j] / count[i][j] as f64).sqrt());
    ResidualMap { x_channel: x_channel.into(), x_edges: ex, y_edges: ey, count, mean, rms }
}

/// Compares a loaded experiment against a model record on the same instants.
pub fn compare_records(e: &Experiment, model: &Record) -> Result<Comparison, AnalysisError> {
    let opt = MetricOptions { basquin_exponent: e.spec.basquin_exponent, ..MetricOptions::default() };
    let all = events(e);
    let drive = e.meas.channel(&e.spec.drive[0]).ok_or("no drive channel")?;
    let mut notes = e.notes.clone();
    let n = e.meas.len();
    if n > opt.iso.max_samples {
        notes.push(format!(
            "ISO/TS 18571 rated on block means of {} samples ({} -> {} samples)",
            n.div_ceil(opt.iso.max_samples),
            n,
            n.div_ceil(n.div_ceil(opt.iso.max_samples))
        ));
    }
    let inputs: Vec<(String, Vec<f64>)> = e.spec.drive.iter().filter_map(|d| Some((d.clone(), e.meas.channel(d)?))).collect();
    let input_refs: Vec<(&str, &[f64])> = inputs.iter().map(|(n, u)| (n.as_str(), u.as_slice())).collect();
    let mut channels = Vec::new();
    for c in &e.spec.compare {
        let meas = e.meas.channel(c).ok_or_else(|| format!("measurement has no channel '{c}'"))?;
        let sim = model.channel(c).ok_or_else(|| format!("model has no channel '{c}'"))?;
        if sim.len() != meas.len() {
            return Err(format!("model channel '{c}' has {} samples, the measurement {}", sim.len(), meas.len()).into());
        }
        let metrics = channel_metrics(c, &meas, &sim, &opt);
        let residual: Vec<f64> = sim.iter().zip(&meas).map(|(a, b)| a - b).collect();
        channels.push(ChannelReport {
            worst_windows: worst_windows(e, &meas, &sim, &all, TOP_WINDOWS),
            map: residual_map(&e.spec.drive[0], &drive, e.dt, &residual),
            spectrum: residual_spectrum(&residual, &input_refs, e.dt),
            metrics,
        });
    }
    Ok(Comparison { experiment: e.file.display().to_string(), rig: e.spec.rig, samples: n, dt: e.dt, notes, events: all, channels })
}

/// Loads, simulates and compares.
pub fn compare_experiment(path: &Path) -> Result<Comparison, AnalysisError> {
    let e = experiment::load(path)?;
    let model = simulate(&e)?;
    compare_records(&e, &model)
}

/// The printable report.
pub fn report(c: &Comparison) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "compare {} ({:?}, {} samples at {:.4e} s)", c.experiment, c.rig, c.samples, c.dt);
    for n in &c.notes {
        let _ = writeln!(s, "note: {n}");
    }
    let _ = writeln!(s, "{:<22} {:>8} {:>10} {:>7} {:>7} {:>10} {:>10}  verdict", "channel", "NRMSE", "max err", "corr", "ISO R", "grade", "D mod/meas");
    for ch in &c.channels {
        let m = &ch.metrics;
        let _ = writeln!(
            s,
            "{:<22} {:>8.4} {:>10.4e} {:>7.4} {:>7.4} {:>10} {:>10.4}  {}",
            m.channel, m.nrmse, m.max_error, m.correlation, m.iso18571.rating, m.iso18571.grade, m.damage_ratio, m.verdict
        );
        let i = &m.iso18571;
        let _ = writeln!(s, "  ISO 18571: Z {:.4}  E_P {:.4} (shift {})  E_M {:.4}  E_S {:.4}", i.corridor, i.phase, i.shift, i.magnitude, i.slope);
        let _ = writeln!(s, "  worst {WINDOW_S} s windows (NRMSE within the window, normalised by the record's range):");
        for w in &ch.worst_windows {
            let _ = writeln!(s, "    {:8.3}-{:8.3} s  NRMSE {:.4}", w.t_start, w.t_end, w.nrmse);
            for ev in &w.events {
                let _ = writeln!(s, "      {:8.3} s  {} ({} = {:.4e})", ev.t, ev.kind, ev.channel, ev.value);
            }
        }
        let _ = writeln!(
            s,
            "  mean residual (model - meas) over {} (rows, bin lower edge) x its rate (columns, {:.3e} .. {:.3e}); '.' = fewer than {MAP_MIN_COUNT} samples:",
            ch.map.x_channel, ch.map.y_edges[0], ch.map.y_edges[MAP_BINS]
        );
        for (i, row) in ch.map.mean.iter().enumerate() {
            let cells: Vec<String> = row.iter().map(|v| v.map(|x| format!("{x:9.3e}")).unwrap_or_else(|| format!("{:>9}", "."))).collect();
            let _ = writeln!(s, "    {:>10.3e} {}", ch.map.x_edges[i], cells.join(" "));
        }
        if let Some(sp) = &ch.spectrum {
            let bands: Vec<String> = sp.bands.iter().map(|b| format!("{:.3}-{:.3} Hz {:.0} %", b.f_low, b.f_high, 100.0 * b.share)).collect();
            let _ = writeln!(s, "  residual spectrum ({} Welch segments): peak at {:.3} Hz; power by octave: {}", sp.segments, sp.peak_hz, bands.join(", "));
            for c in &sp.coherence {
                let _ = writeln!(
                    s,
                    "  coherence with {}: peak γ² {:.3} at {:.3} Hz; {:.0} % of the residual power coherent (1 % level {:.3}){}",
                    c.input,
                    c.peak,
                    c.peak_hz,
                    100.0 * c.coherent_share,
                    c.threshold,
                    if c.coherent_share > c.threshold { ": the residual follows this input, a missing input-driven effect" } else { "" }
                );
            }
        }
    }
    s
}

/// `wheelload compare EXPERIMENT [--json FILE]`: the printed report; the JSON is written atomically.
pub fn compare_command(experiment: &Path, json: Option<&Path>) -> Result<String, AnalysisError> {
    let c = compare_experiment(experiment)?;
    if let Some(p) = json {
        let text = serde_json::to_string_pretty(&c).map_err(|e| format!("{}: {e}", p.display()))?;
        write_atomic(p, text.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(report(&c))
}
