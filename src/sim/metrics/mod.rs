//! Standard manoeuvre metrics computed from a [`Record`]; a named table of (name, value, unit) printable as text and
//! serialisable to JSON.
//!
//! Channels (SI): `time` (s), `steer.sw_angle` (rad), `body.yaw_rate` (rad/s), `body.ay` (m/s^2, lateral
//! acceleration of the CG in the body frame), `body.vx`, `body.vy` (m/s, optional), `body.ax` (m/s^2), `body.roll`,
//! `body.pitch` (rad, ISO 8855: roll + = right side down, pitch + = nose down), `wheel.{FL,FR,RL,RR}.Fz` (N).
//! * `iso7401_step` (ISO 7401:2011 clause 10): t0 = first instant the SW angle reaches 50 % of its steady value;
//!   steady state = mean over the last `ss_window` s; response time = first 90 % crossing - t0 (linear
//!   interpolation); peak response time = time of the maximum - t0 (parabolic interpolation); overshoot
//!   U = (Y_max - Y_ss)/Y_ss; gains Y_ss/delta_H,ss per rad and per deg; TB = T_peak(yaw rate) x beta_ss if `body.vy`.
//! * `iso7401_pulse` (clause 13): H(f) = Y(f)/delta_H(f) with Y, delta the Fourier transforms (direct DFT at
//!   f = 0, df, ... f_max; the record must contain the whole transient, signals relative to their first sample):
//!   static gain H(0), resonance frequency (interior maximum of |H|, else NaN), peak ratio |H|max/|H(0)|, gain and
//!   phase lag at `f_phase` (deg, + = lag).
//! * `iso4138` (ISO 4138:2021, steady-state circular): least-squares slopes over samples with a_y in `fit_range`:
//!   understeer gradient K = d(delta_H/i_s)/da_y - d(L/R)/da_y with R = v/r (or the fixed `radius`), in rad/(m/s^2)
//!   and deg/g; SW-angle gradient; roll gradient dphi/da_y; sideslip gradient if `body.vy`. Left or right turns.
//! * `bump`: per wheel static (mean over `static_window`, else over the record), max, min, their ratios to static,
//!   and the dynamic load coefficient std(Fz)/static.
//! * `braking`: speed at brake start, mean deceleration to standstill (or record end), mean fully developed
//!   deceleration MFDD = (v_b^2 - v_e^2)/(2 (s_e - s_b)), v_b = 0.8 v0, v_e = 0.1 v0 (UN R13-H Annex 4),
//!   stopping distance and time (NaN if not stopped below `stop_speed`), peak deceleration, peak pitch change.
//!
//! Assumes uniform sampling for means and the DFT.
mod bump;
pub mod sink;

use std::fmt;
use std::path::Path;

use bump::BumpStats;

use serde::{Deserialize, Serialize};

use crate::sim::maneuver::{Maneuver, VehicleInfo};
use crate::sim::record::{write_atomic, Record, RecordError};

const G: f64 = 9.80665;
const DEG: f64 = 180.0 / std::f64::consts::PI;

/// `[metrics]` table of a manoeuvre.
#[derive(Clone, Debug, Default, Deserialize, PartialEq)]
#[serde(tag = "kind", deny_unknown_fields)]
pub enum MetricsSpec {
    #[default]
    #[serde(rename = "none")]
    None,
    #[serde(rename = "iso7401_step")]
    Iso7401Step {
        /// Length of the steady-state window at the record end (s).
        #[serde(default = "d_ss")]
        ss_window: f64,
    },
    #[serde(rename = "iso7401_pulse")]
    Iso7401Pulse {
        #[serde(default = "d_fmax")]
        f_max: f64,
        #[serde(default = "d_df")]
        df: f64,
        #[serde(default = "d_fphase")]
        f_phase: f64,
    },
    #[serde(rename = "iso4138")]
    Iso4138 {
        /// Lateral acceleration range of the linear fit (m/s^2).
        #[serde(default = "d_fit")]
        fit_range: [f64; 2],
        /// Fixed path radius (m) for L/R; default R = v / yaw rate.
        #[serde(default)]
        radius: Option<f64>,
    },
    #[serde(rename = "bump")]
    Bump {
        /// [t_a, t_b] (s) over which the static loads are averaged; default the whole record.
        #[serde(default)]
        static_window: Option<[f64; 2]>,
    },
    #[serde(rename = "braking")]
    Braking {
        /// Brake start (s); default from the manoeuvre's `[speed]` brake block.
        #[serde(default)]
        t_start: Option<f64>,
        #[serde(default = "d_stop")]
        stop_speed: f64,
    },
}

fn d_ss() -> f64 {
    1.0
}
fn d_fmax() -> f64 {
    3.0
}
fn d_df() -> f64 {
    0.01
}
fn d_fphase() -> f64 {
    1.0
}
fn d_fit() -> [f64; 2] {
    [0.5, 3.0]
}
fn d_stop() -> f64 {
    0.1
}

impl MetricsSpec {
    /// The channels the metric reads (required or optional); `bump` reads the four wheel loads.
    pub fn channels(&self) -> Vec<String> {
        let names: &[&str] = match self {
            MetricsSpec::None => &[],
            MetricsSpec::Iso7401Step { .. } => &["steer.sw_angle", "body.yaw_rate", "body.ay", "body.vx", "body.vy"],
            MetricsSpec::Iso7401Pulse { .. } => &["steer.sw_angle", "body.yaw_rate", "body.ay"],
            MetricsSpec::Iso4138 { .. } => &["steer.sw_angle", "body.ay", "body.yaw_rate", "body.vx", "body.vy", "body.roll"],
            MetricsSpec::Bump { .. } => return bump::channels().to_vec(),
            MetricsSpec::Braking { .. } => &["body.vx", "body.ax", "body.pitch"],
        };
        names.iter().map(|n| n.to_string()).collect()
    }

    /// Range checks; error = (field, message).
    pub fn validate(&self) -> Result<(), (String, String)> {
        let bad = |f: &str, m: &str| Err((f.to_string(), m.to_string()));
        match self {
            MetricsSpec::Iso7401Step { ss_window } if ss_window.is_nan() || *ss_window <= 0.0 => bad("ss_window", "must be > 0"),
            MetricsSpec::Iso7401Pulse { f_max, df, f_phase } => {
                if !(*df > 0.0 && *f_max > *df) {
                    bad("f_max", "needs 0 < df < f_max")
                } else if f_phase.is_nan() || *f_phase <= 0.0 {
                    bad("f_phase", "must be > 0")
                } else {
                    Ok(())
                }
            }
            MetricsSpec::Iso4138 { fit_range, radius } => {
                if !(fit_range[1] > fit_range[0] && fit_range[0] >= 0.0) {
                    bad("fit_range", "needs 0 <= lower < upper")
                } else if radius.is_some_and(|r| r.is_nan() || r <= 0.0) {
                    bad("radius", "must be > 0")
                } else {
                    Ok(())
                }
            }
            MetricsSpec::Bump { static_window: Some(w) } if w[1].is_nan() || w[1] <= w[0] => bad("static_window", "needs t_a < t_b"),
            MetricsSpec::Braking { stop_speed, .. } if stop_speed.is_nan() || *stop_speed < 0.0 => bad("stop_speed", "must be >= 0"),
            _ => Ok(()),
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum MetricsError {
    #[error("metrics `{kind}`: the record has no channel `{channel}`")]
    MissingChannel { kind: &'static str, channel: String },
    #[error("metrics `{kind}`: {msg}")]
    Invalid { kind: &'static str, msg: String },
}

/// One metric.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Metric {
    pub name: String,
    pub value: f64,
    pub unit: String,
}

/// Metrics of one manoeuvre run.
#[derive(Clone, Debug, Default, Serialize, PartialEq)]
pub struct Metrics {
    pub kind: String,
    pub values: Vec<Metric>,
}

impl Metrics {
    fn new(kind: &str) -> Metrics {
        Metrics { kind: kind.to_string(), values: Vec::new() }
    }

    fn add(&mut self, name: impl Into<String>, value: f64, unit: &str) {
        self.values.push(Metric { name: name.into(), value, unit: unit.to_string() });
    }

    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.iter().find(|m| m.name == name).map(|m| m.value)
    }

    /// Pretty JSON (`{"kind": ..., "values": [{"name", "value", "unit"}, ...]}`, NaN as null).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("plain data")
    }

    /// Write [`Metrics::to_json`] atomically (for `--json FILE`).
    pub fn write_json(&self, path: &Path) -> Result<(), RecordError> {
        write_atomic(path, self.to_json().as_bytes())
    }
}

impl fmt::Display for Metrics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let w = self.values.iter().map(|m| m.name.len()).max().unwrap_or(4).max(6);
        writeln!(f, "metrics: {}", self.kind)?;
        writeln!(f, "{:<w$}  {:>14}  unit", "metric", "value")?;
        for m in &self.values {
            writeln!(f, "{:<w$}  {:>14}  {}", m.name, fmt_num(m.value), m.unit)?;
        }
        Ok(())
    }
}

fn fmt_num(v: f64) -> String {
    if !v.is_finite() {
        format!("{v}")
    } else if v != 0.0 && (v.abs() >= 1e6 || v.abs() < 1e-3) {
        format!("{v:.5e}")
    } else {
        format!("{v:.6}")
    }
}

/// The metrics the manoeuvre's `[metrics]` table asks for (`info`: wheelbase and steer ratio, used by ISO 4138).
pub fn compute(m: &Maneuver, rec: &Record, info: &VehicleInfo) -> Result<Metrics, MetricsError> {
    compute_spec(rec, &m.metrics_spec(), info)
}

/// The metrics `spec` asks for.
pub fn compute_spec(rec: &Record, spec: &MetricsSpec, info: &VehicleInfo) -> Result<Metrics, MetricsError> {
    match spec {
        MetricsSpec::None => Ok(Metrics::new("none")),
        MetricsSpec::Iso7401Step { ss_window } => iso7401_step(rec, *ss_window),
        MetricsSpec::Iso7401Pulse { f_max, df, f_phase } => iso7401_pulse(rec, *f_max, *df, *f_phase),
        MetricsSpec::Iso4138 { fit_range, radius } => iso4138(rec, *fit_range, *radius, info),
        MetricsSpec::Bump { static_window } => BumpStats::of(rec, *static_window),
        MetricsSpec::Braking { t_start, stop_speed } => braking(rec, *t_start, *stop_speed),
    }
}

fn ch(rec: &Record, kind: &'static str, name: &str) -> Result<Vec<f64>, MetricsError> {
    rec.channel(name).ok_or_else(|| MetricsError::MissingChannel { kind, channel: name.to_string() })
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len() as f64
}

/// First time at or after index `from` where `z` reaches `level` (linear interpolation); NaN if never.
fn crossing(t: &[f64], z: &[f64], level: f64, from: usize) -> f64 {
    let from = from.min(z.len() - 1);
    if z[from] >= level {
        return t[from];
    }
    for k in from + 1..z.len() {
        if z[k] >= level {
            return t[k - 1] + (level - z[k - 1]) / (z[k] - z[k - 1]) * (t[k] - t[k - 1]);
        }
    }
    f64::NAN
}

/// Index, interpolated abscissa and value of the maximum of `z[from..]` (parabolic through the 3 samples).
fn peak(x: &[f64], z: &[f64], from: usize) -> (usize, f64, f64) {
    let k = (from..z.len()).max_by(|&a, &b| z[a].total_cmp(&z[b])).unwrap_or(from);
    if k == 0 || k + 1 >= z.len() {
        return (k, x[k], z[k]);
    }
    let (a, b, c) = (z[k - 1], z[k], z[k + 1]);
    let den = a - 2.0 * b + c;
    if den >= 0.0 {
        return (k, x[k], b);
    }
    let d = 0.5 * (a - c) / den;
    let h = if d >= 0.0 { x[k + 1] - x[k] } else { x[k] - x[k - 1] };
    (k, x[k] + d * h, b - 0.25 * (a - c) * d)
}

fn iso7401_step(rec: &Record, ss_window: f64) -> Result<Metrics, MetricsError> {
    const K: &str = "iso7401_step";
    let t = &rec.time;
    let sw = ch(rec, K, "steer.sw_angle")?;
    if t.len() < 3 {
        return Err(MetricsError::Invalid { kind: K, msg: "record too short".into() });
    }
    let t_end = t[t.len() - 1];
    let k_ss = t.partition_point(|&x| x < t_end - ss_window).min(t.len() - 1);
    let sw_ss = mean(&sw[k_ss..]);
    if sw_ss.abs() < 1e-9 {
        return Err(MetricsError::Invalid { kind: K, msg: "steady-state SW angle is zero: not a step".into() });
    }
    let sg = sw_ss.signum();
    let zsw: Vec<f64> = sw.iter().map(|v| v * sg).collect();
    let t0 = crossing(t, &zsw, 0.5 * sw_ss.abs(), 0);
    let k0 = t.partition_point(|&x| x < t0);
    let mut m = Metrics::new(K);
    m.add("sw_angle.steady_state", sw_ss, "rad");
    m.add("sw_angle.t0", t0, "s");
    m.add("sw_angle.rise_time_10_90", crossing(t, &zsw, 0.9 * sw_ss.abs(), 0) - crossing(t, &zsw, 0.1 * sw_ss.abs(), 0), "s");
    let mut t_peak_yaw = f64::NAN;
    for (name, chan, unit) in [("yaw_rate", "body.yaw_rate", "rad/s"), ("ay", "body.ay", "m/s^2")] {
        let y = ch(rec, K, chan)?;
        let y_ss = mean(&y[k_ss..]);
        let s = if y_ss < 0.0 { -1.0 } else { 1.0 };
        let z: Vec<f64> = y.iter().map(|v| v * s).collect();
        let z_ss = y_ss.abs();
        let t90 = crossing(t, &z, 0.9 * z_ss, k0);
        let (_, tp, zp) = peak(t, &z, k0);
        if name == "yaw_rate" {
            t_peak_yaw = tp - t0;
        }
        m.add(format!("{name}.steady_state"), y_ss, unit);
        m.add(format!("{name}.response_time"), t90 - t0, "s");
        m.add(format!("{name}.peak_response_time"), tp - t0, "s");
        m.add(format!("{name}.peak"), zp * s, unit);
        m.add(format!("{name}.overshoot"), (zp - z_ss) / z_ss, "-");
        m.add(format!("{name}.gain"), y_ss / sw_ss, &format!("({unit})/rad"));
        m.add(format!("{name}.gain_per_deg"), y_ss / (sw_ss * DEG), &format!("({unit})/deg"));
    }
    if let (Some(vx), Some(vy)) = (rec.channel("body.vx"), rec.channel("body.vy")) {
        let beta = mean(&vy[k_ss..]).atan2(mean(&vx[k_ss..]));
        m.add("sideslip.steady_state", beta * DEG, "deg");
        m.add("tb_factor", t_peak_yaw * beta * DEG, "s*deg");
    }
    Ok(m)
}

/// Fourier transform sum_n x_n exp(-i 2 pi f t_n) as (re, im) (dt factor omitted: it cancels in ratios).
fn dft(t: &[f64], x: &[f64], f: f64) -> (f64, f64) {
    let w = 2.0 * std::f64::consts::PI * f;
    t.iter().zip(x).fold((0.0, 0.0), |(re, im), (&tk, &xk)| {
        let (s, c) = (w * tk).sin_cos();
        (re + xk * c, im - xk * s)
    })
}

fn cdiv(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let d = b.0 * b.0 + b.1 * b.1;
    ((a.0 * b.0 + a.1 * b.1) / d, (a.1 * b.0 - a.0 * b.1) / d)
}

fn iso7401_pulse(rec: &Record, f_max: f64, df: f64, f_phase: f64) -> Result<Metrics, MetricsError> {
    const K: &str = "iso7401_pulse";
    let t = &rec.time;
    let rel = |v: Vec<f64>| -> Vec<f64> {
        let v0 = v.first().copied().unwrap_or(0.0);
        v.iter().map(|x| x - v0).collect()
    };
    let sw = rel(ch(rec, K, "steer.sw_angle")?);
    if sw.iter().all(|v| v.abs() < 1e-12) {
        return Err(MetricsError::Invalid { kind: K, msg: "SW angle does not move: no pulse".into() });
    }
    let nf = (f_max / df).round() as usize;
    let freqs: Vec<f64> = (0..=nf).map(|k| k as f64 * df).collect();
    let xs: Vec<(f64, f64)> = freqs.iter().map(|&f| dft(t, &sw, f)).collect();
    let x_ph = dft(t, &sw, f_phase);
    let mut m = Metrics::new(K);
    for (name, chan, unit) in [("yaw_rate", "body.yaw_rate", "(rad/s)/rad"), ("ay", "body.ay", "(m/s^2)/rad")] {
        let Some(y) = rec.channel(chan) else {
            if name == "yaw_rate" {
                return Err(MetricsError::MissingChannel { kind: K, channel: chan.into() });
            }
            continue;
        };
        let y = rel(y);
        let mag: Vec<f64> = freqs
            .iter()
            .zip(&xs)
            .map(|(&f, &x)| {
                let h = cdiv(dft(t, &y, f), x);
                h.0.hypot(h.1)
            })
            .collect();
        let h0 = y.iter().sum::<f64>() / sw.iter().sum::<f64>();
        let (k, fr, hmax) = peak(&freqs, &mag, 0);
        let (fr, ratio) = if k == 0 || k == nf { (f64::NAN, mag[k] / h0.abs()) } else { (fr, hmax / h0.abs()) };
        let hp = cdiv(dft(t, &y, f_phase), x_ph);
        m.add(format!("{name}.static_gain"), h0, unit);
        m.add(format!("{name}.resonance_frequency"), fr, "Hz");
        m.add(format!("{name}.peak_ratio"), ratio, "-");
        m.add(format!("{name}.gain_at_f_phase"), hp.0.hypot(hp.1), unit);
        m.add(format!("{name}.phase_lag_at_f_phase"), -hp.1.atan2(hp.0) * DEG, "deg");
    }
    m.add("f_phase", f_phase, "Hz");
    Ok(m)
}

/// Least-squares slope and intercept of y(x).
fn linfit(x: &[f64], y: &[f64]) -> (f64, f64) {
    let (mx, my) = (mean(x), mean(y));
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let k = sxy / sxx;
    (k, my - k * mx)
}

fn iso4138(rec: &Record, range: [f64; 2], radius: Option<f64>, info: &VehicleInfo) -> Result<Metrics, MetricsError> {
    const K: &str = "iso4138";
    let sw = ch(rec, K, "steer.sw_angle")?;
    let ay = ch(rec, K, "body.ay")?;
    let r = ch(rec, K, "body.yaw_rate")?;
    let vx = ch(rec, K, "body.vx")?;
    let vy = rec.channel("body.vy");
    let roll = rec.channel("body.roll");
    let s = if mean(&ay) < 0.0 { -1.0 } else { 1.0 };
    let idx: Vec<usize> = (0..ay.len()).filter(|&k| (range[0]..=range[1]).contains(&(s * ay[k])) && vx[k] > 0.5).collect();
    if idx.len() < 3 {
        return Err(MetricsError::Invalid { kind: K, msg: format!("fewer than 3 samples with a_y in {range:?} m/s^2") });
    }
    let pick = |v: &[f64], sign: f64| -> Vec<f64> { idx.iter().map(|&k| sign * v[k]).collect() };
    let a = pick(&ay, s);
    if a.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - a.iter().cloned().fold(f64::INFINITY, f64::min) < 1e-6 {
        return Err(MetricsError::Invalid { kind: K, msg: "a_y does not vary: cannot fit a gradient".into() });
    }
    let d_rw: Vec<f64> = pick(&sw, s).iter().map(|d| d / info.steer_ratio).collect();
    let l_over_r: Vec<f64> = idx
        .iter()
        .map(|&k| match radius {
            Some(rad) => info.wheelbase / rad,
            None => info.wheelbase * s * r[k] / vx[k].hypot(vy.as_ref().map_or(0.0, |v| v[k])),
        })
        .collect();
    let (kd, _) = linfit(&a, &d_rw);
    let (kr, _) = linfit(&a, &l_over_r);
    let k_us = kd - kr;
    let mut m = Metrics::new(K);
    m.add("understeer_gradient", k_us, "rad/(m/s^2)");
    m.add("understeer_gradient_deg_per_g", k_us * DEG * G, "deg/g");
    m.add("sw_angle_gradient", kd * info.steer_ratio * DEG * G, "deg/g");
    if let Some(roll) = roll {
        let (kphi, _) = linfit(&a, &pick(&roll, s));
        m.add("roll_gradient", kphi * DEG * G, "deg/g");
    }
    if let Some(vy) = vy.as_ref() {
        let beta: Vec<f64> = idx.iter().map(|&k| s * vy[k].atan2(vx[k])).collect();
        let (kb, _) = linfit(&a, &beta);
        m.add("sideslip_gradient", kb * DEG * G, "deg/g");
    }
    m.add("ay_max", ay.iter().map(|v| s * v).fold(f64::NEG_INFINITY, f64::max), "m/s^2");
    m.add("fit_samples", idx.len() as f64, "-");
    Ok(m)
}

fn braking(rec: &Record, t_start: Option<f64>, stop_speed: f64) -> Result<Metrics, MetricsError> {
    const K: &str = "braking";
    let t = &rec.time;
    let vx = ch(rec, K, "body.vx")?;
    let ax = rec.channel("body.ax");
    let t_b = match (t_start, &ax) {
        (Some(tb), _) => tb,
        (None, Some(ax)) => {
            let neg: Vec<f64> = ax.iter().map(|a| -a).collect();
            crossing(t, &neg, 1.0, 0)
        }
        (None, None) => return Err(MetricsError::Invalid { kind: K, msg: "no `t_start` and no `body.ax`".into() }),
    };
    let k0 = t.partition_point(|&x| x < t_b);
    if !t_b.is_finite() || k0 + 1 >= t.len() {
        return Err(MetricsError::Invalid { kind: K, msg: format!("brake start {t_b} s is not inside the record") });
    }
    let v0 = vx[k0];
    // distance from brake start, trapezoidal
    let mut dist = vec![0.0; t.len()];
    for k in k0 + 1..t.len() {
        dist[k] = dist[k - 1] + 0.5 * (vx[k] + vx[k - 1]) * (t[k] - t[k - 1]);
    }
    let at_speed = |v: f64| -> Option<f64> {
        (k0 + 1..t.len()).find(|&k| vx[k] <= v).map(|k| {
            let u = (vx[k - 1] - v) / (vx[k - 1] - vx[k]).max(1e-300);
            dist[k - 1] + u * (dist[k] - dist[k - 1])
        })
    };
    let k_stop = (k0 + 1..t.len()).find(|&k| vx[k] <= stop_speed);
    let k_end = k_stop.unwrap_or(t.len() - 1);
    let mut m = Metrics::new(K);
    m.add("t_start", t_b, "s");
    m.add("v0", v0, "m/s");
    m.add("mean_decel", (v0 - vx[k_end]) / (t[k_end] - t[k0]), "m/s^2");
    let (vb, ve) = (0.8 * v0, 0.1 * v0);
    let mfdd = match (at_speed(vb), at_speed(ve)) {
        (Some(sb), Some(se)) if se > sb => (vb * vb - ve * ve) / (2.0 * (se - sb)),
        _ => f64::NAN,
    };
    m.add("mfdd", mfdd, "m/s^2");
    m.add("stopping_distance", k_stop.map_or(f64::NAN, |k| dist[k]), "m");
    m.add("stopping_time", k_stop.map_or(f64::NAN, |k| t[k] - t[k0]), "s");
    if let Some(ax) = ax {
        m.add("peak_decel", ax[k0..].iter().map(|a| -a).fold(f64::NEG_INFINITY, f64::max), "m/s^2");
    }
    if let Some(p) = rec.channel("body.pitch") {
        m.add("peak_pitch", (p[k0..].iter().cloned().fold(f64::NEG_INFINITY, f64::max) - p[k0]) * DEG, "deg");
    }
    Ok(m)
}
