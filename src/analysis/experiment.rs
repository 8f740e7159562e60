//! Experiment files (docs/architecture.md §7): which rig, vehicle and measurement CSV, which channels
//! drive the model and which are compared, and how non-canonical CSV columns and units map to canonical SI names.
//!
//! ```toml
//! rig = "suspension_bench"          # or "kc_rig", "tire_rig", "steering_rig", "vehicle"
//! vehicle = "car.toml"              # optional: the embedded default car
//! set = ["effects.strut_friction.enabled=true"]   # optional `--set` overrides on the vehicle
//! measurements = "meas.csv"         # CSV with a `time` column (Record format)
//! delimiter = ";"                   # optional: the CSV's field delimiter (one ASCII character, "\t" for tab);
//!                                   # default: `,`, `;` or tab, found from the header line
//! corner = "FL"                     # suspension_bench, kc_rig, tire_rig
//! rack_stiffness = 30000.0          # steering_rig only (N/m, the tyres' stand-in at the rack); speed = 10.0 (m/s;
//!                                   # tire_rig: the flat-track's belt speed, default 0 = the standing pad)
//! maneuver = "iso8608_road"         # vehicle only: built-in name or file (relative to this file)
//! drive = ["susp.FL.travel"]        # bench: exactly one travel channel; vehicle: see below
//! compare = ["bench.force"]
//! basquin_exponent = 5.0            # optional
//! max_gap = 10                      # optional: longest NaN gap (samples) bridged by linear interpolation
//! [channels."bench.force"]          # optional, per canonical name
//! column = "F_kN"                   # CSV column (default: the canonical name)
//! unit = "kN"                       # unit of that column (default SI)
//! ```
//! A vehicle test may declare the sensor of a compared channel (`[sensors."body.ay"]`: kind, position, frame,
//! delay_ms, estimate_gain; `analysis::vehicle_sensors`, docs/diagnosis.md §6).
//! Vehicle rig: the manoeuvre file is used as given (road, initial speed, duration, speed control), except that
//! drive channels replace its inputs: `driver.sw_angle` (rad) or `driver.sw_torque` (N.m) become a `table`
//! steering input, `driver.drive_torque` + `driver.brake_torque` (both, N.m) an `open` speed input, or the
//! measured speed `body.vx` (m/s) a `follow` speed input (the run starts at its first value). The duration
//! is cut to the measurement's. The bench's force channel is `bench.force` (N).
//! Rig channels (drive → compare): kc_rig `susp.<c>.travel` [+ `tire.<c>.Fx/Fy/Mz`] → any of
//! `wheel.<c>.toe/camber/lateral/longitudinal`; tire_rig any of `pad.z/x/y/yaw` → any of `wheel.<c>.Fx … Mz`;
//! steering_rig `steer.sw_angle` [+ `steer.rack_load`] → any of `steer.sw_torque/rack/assist_torque/tie_rod_force` (the
//! column names `wheelload rig NAME` writes, so a rig's own output is an experiment's measurement as it is).
//!
//! Data checks: missing column (error naming it and the file), non-finite or non-increasing time (error), NaN
//! gaps up to `max_gap` samples interior to the record are interpolated linearly (note), longer or at the ends
//! (error); non-uniform steps (any step off the median by > 1e-6 relative) are resampled linearly onto the
//! median step (note); fewer than 50 samples or less than 1 s (error). Relative paths resolve against the
//! experiment file's directory. Units: m, mm, cm, km, N, kN, rad, deg, s, ms, m/s, mm/s, km/h, rad/s, deg/s,
//! m/s^2, g, N.m (Nm), kN.m, bar, Pa, kPa, "-" and "" (SI as is); anything else is an error naming it, and so is a
//! unit of another dimension than the channel's (`analysis::channel_units`).
use crate::analysis::channel_units::{to_si, ChannelUnits};
use crate::analysis::vehicle_sensors::SensorSpec;
use crate::model::corner::Corner;
use crate::model::vehicle::Vehicle;
pub use crate::sim::record::interp;
use crate::sim::record::Record;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use crate::rig::Rig;

#[derive(Clone, Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChannelMap {
    pub column: Option<String>,
    pub unit: Option<String>,
}

/// The experiment file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentSpec {
    pub rig: Rig,
    #[serde(default)]
    pub vehicle: Option<String>,
    #[serde(default)]
    pub set: Vec<String>,
    pub measurements: String,
    /// Field delimiter of the measurement CSV (one ASCII character); None: found from its header line.
    #[serde(default)]
    pub delimiter: Option<String>,
    #[serde(default)]
    pub corner: Option<String>,
    #[serde(default)]
    pub maneuver: Option<String>,
    pub drive: Vec<String>,
    pub compare: Vec<String>,
    /// steering_rig: stiffness of the tyre stand-in at the rack (N/m) and the vehicle speed (m/s, default 10),
    /// as `wheelload rig steering_rig` takes them; tire_rig: the flat-track's belt speed (m/s, default 0 =
    /// the standing pad).
    #[serde(default = "d_rack_stiffness")]
    pub rack_stiffness: f64,
    #[serde(default)]
    pub speed: Option<f64>,
    #[serde(default = "d_basquin")]
    pub basquin_exponent: f64,
    #[serde(default = "d_gap")]
    pub max_gap: usize,
    #[serde(default)]
    pub channels: BTreeMap<String, ChannelMap>,
    /// The sensors compared vehicle channels were measured with (`analysis::vehicle_sensors`), by channel.
    #[serde(default)]
    pub sensors: BTreeMap<String, SensorSpec>,
}

fn d_rack_stiffness() -> f64 {
    30000.0
}
fn d_basquin() -> f64 {
    5.0
}
fn d_gap() -> usize {
    10
}

/// What can be wrong with an experiment: its file, a field, the vehicle it names, its measurements. Each names
/// the file and the field, column or sample.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    #[error("{}: cannot read experiment file: {cause}", path.display())]
    Read { path: PathBuf, cause: std::io::Error },
    /// TOML syntax, an unknown key, a missing field or a wrong type (the message names the key).
    #[error("{file}: {message}")]
    Toml { file: String, message: String },
    #[error("{file}: {field}: {problem}")]
    Field { file: String, field: String, problem: String },
    #[error("{file}: {field}")]
    Vehicle { file: String, field: &'static str, source: Box<crate::model::vehicle::VehicleError> },
    #[error("{file}: measurements: {cause}")]
    Measurements { file: String, cause: Box<crate::sim::record::RecordError> },
    /// The measured data (time, gaps, columns).
    #[error("{file}: {problem}")]
    Data { file: String, problem: String },
}

fn field(file: &str, field: &str, problem: impl Into<String>) -> ExperimentError {
    ExperimentError::Field { file: file.to_string(), field: field.to_string(), problem: problem.into() }
}

fn data(file: &str, problem: impl Into<String>) -> ExperimentError {
    ExperimentError::Data { file: file.to_string(), problem: problem.into() }
}

/// A loaded experiment: resolved vehicle, cleaned measurement (canonical names, SI, uniform step) and notes.
#[derive(Clone, Debug)]
pub struct Experiment {
    pub spec: ExperimentSpec,
    pub file: PathBuf,
    pub base_dir: PathBuf,
    pub vehicle: Vehicle,
    pub corner: Option<Corner>,
    /// Measured channels `drive`, `compare`, then the sensors' wheel angles (deduplicated), canonical names, SI, uniform time.
    pub meas: Record,
    pub dt: f64,
    pub notes: Vec<String>,
}

/// Reads and checks an experiment file.
pub fn load(path: &Path) -> Result<Experiment, ExperimentError> {
    let text = crate::input::read_to_string(path).map_err(|cause| ExperimentError::Read { path: path.to_path_buf(), cause })?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    from_toml_str(&text, path, &base)
}

/// As [`load`], from text; `file` is used in messages, `base_dir` resolves relative paths.
pub fn from_toml_str(text: &str, file: &Path, base_dir: &Path) -> Result<Experiment, ExperimentError> {
    let f = file.display().to_string();
    let spec: ExperimentSpec = toml::from_str(text).map_err(|e| ExperimentError::Toml { file: f.clone(), message: e.to_string().trim_end().to_string() })?;
    let resolve = |p: &str| if Path::new(p).is_absolute() { PathBuf::from(p) } else { base_dir.join(p) };
    let mut vehicle = match &spec.vehicle {
        None => Vehicle::default_car(),
        Some(v) => Vehicle::load(&resolve(v)).map_err(|cause| ExperimentError::Vehicle { file: f.clone(), field: "vehicle", source: Box::new(cause) })?,
    };
    vehicle.set_all(&spec.set).map_err(|cause| ExperimentError::Vehicle { file: f.clone(), field: "set", source: Box::new(cause) })?;
    if spec.drive.is_empty() {
        return Err(field(&f, "drive", "needs at least one channel"));
    }
    if spec.compare.is_empty() {
        return Err(field(&f, "compare", "needs at least one channel"));
    }
    for (channel, sensor) in &spec.sensors {
        let at = format!("sensors.\"{channel}\"");
        if spec.rig != Rig::Vehicle {
            return Err(field(&f, &at, "only a vehicle test declares its sensors"));
        }
        if !spec.compare.contains(channel) {
            return Err(field(&f, &at, format!("'{channel}' is not a compared channel")));
        }
        if let Some(problem) = sensor.problem(channel) {
            return Err(field(&f, &at, problem));
        }
    }
    if !spec.basquin_exponent.is_finite() || spec.basquin_exponent <= 0.0 {
        return Err(field(&f, "basquin_exponent", "must be > 0"));
    }
    let corner = match spec.rig {
        Rig::SuspensionBench => {
            let c = spec.corner.as_deref().ok_or_else(|| field(&f, "corner", "required for rig = \"suspension_bench\""))?;
            let c = Corner::parse(c).ok_or_else(|| field(&f, "corner", format!("'{c}' is not FL, FR, RL or RR")))?;
            if spec.drive.len() != 1 {
                return Err(field(&f, "drive", "the suspension bench takes exactly one travel channel"));
            }
            Some(c)
        }
        Rig::KcRig => {
            let c = spec.corner.as_deref().ok_or_else(|| field(&f, "corner", "required for rig = \"kc_rig\""))?;
            let c = Corner::parse(c).ok_or_else(|| field(&f, "corner", format!("'{c}' is not FL, FR, RL or RR")))?;
            let n = c.name();
            let inputs = [format!("susp.{n}.travel"), format!("tire.{n}.Fx"), format!("tire.{n}.Fy"), format!("tire.{n}.Mz")];
            if spec.drive.first() != Some(&inputs[0]) || spec.drive.iter().any(|d| !inputs.contains(d)) {
                return Err(field(&f, "drive", format!("the kc_rig takes susp.{n}.travel first, then any of tire.{n}.Fx, .Fy, .Mz")));
            }
            let outputs = crate::sim::rigs::kc_rig::OUTPUTS.map(|q| format!("wheel.{n}.{q}"));
            if let Some(c) = spec.compare.iter().find(|c| !outputs.contains(c)) {
                return Err(field(&f, "compare", format!("'{c}' is not a kc_rig output (wheel.{n}.toe, .camber, .lateral, .longitudinal)")));
            }
            Some(c)
        }
        Rig::TireRig => {
            let c = spec.corner.as_deref().ok_or_else(|| field(&f, "corner", "required for rig = \"tire_rig\""))?;
            let c = Corner::parse(c).ok_or_else(|| field(&f, "corner", format!("'{c}' is not FL, FR, RL or RR")))?;
            if let Some(d) = spec.drive.iter().find(|d| !["pad.z", "pad.x", "pad.y", "pad.yaw"].contains(&d.as_str())) {
                return Err(field(&f, "drive", format!("'{d}' is not a tyre-rig input (pad.z, pad.x, pad.y, pad.yaw)")));
            }
            let outputs = crate::sim::rigs::tire_rig::WRENCH.map(|q| format!("wheel.{}.{q}", c.name()));
            if let Some(x) = spec.compare.iter().find(|x| !outputs.contains(x)) {
                return Err(field(&f, "compare", format!("'{x}' is not a tyre-rig output (wheel.{}.Fx … .Mz)", c.name())));
            }
            if !spec.speed.is_none_or(|v| v.is_finite() && v >= 0.0) {
                return Err(field(&f, "speed", "the flat-track's belt speed must be finite and ≥ 0 m/s"));
            }
            Some(c)
        }
        Rig::SteeringRig => {
            if spec.drive.first().map(String::as_str) != Some("steer.sw_angle") || spec.drive.iter().skip(1).any(|d| d != "steer.rack_load") {
                return Err(field(&f, "drive", "the steering rig takes steer.sw_angle, then optionally steer.rack_load"));
            }
            let outputs = crate::sim::rigs::steering_rig::OUTPUTS.map(|o| o.0);
            if let Some(c) = spec.compare.iter().find(|c| !outputs.contains(&c.as_str())) {
                return Err(field(&f, "compare", format!("'{c}' is not a steering-rig output ({})", outputs.join(", "))));
            }
            if !(spec.rack_stiffness.is_finite() && spec.rack_stiffness >= 0.0) || spec.speed.is_some_and(|v| !v.is_finite()) {
                return Err(field(&f, "rack_stiffness", "must be ≥ 0 N/m and speed finite"));
            }
            None
        }
        Rig::Vehicle => {
            if spec.maneuver.is_none() {
                return Err(field(&f, "maneuver", "required for rig = \"vehicle\""));
            }
            None
        }
    };
    for name in spec.channels.keys() {
        let angle = spec.sensors.values().any(|s| s.angle.as_ref() == Some(name));
        if !spec.drive.contains(name) && !spec.compare.contains(name) && !angle {
            return Err(field(&f, &format!("channels.{name}"), "not a drive, compare or sensor angle channel"));
        }
    }
    let delimiter = match spec.delimiter.as_deref() {
        None => None,
        Some(d) => match d.as_bytes() {
            [b] if b.is_ascii() && !matches!(b, b'"' | b'\n' | b'\r') => Some(*b),
            _ => return Err(field(&f, "delimiter", format!("{d:?} is not one ASCII character other than a quote or a line break"))),
        },
    };
    let mpath = resolve(&spec.measurements);
    let raw = Record::read_csv_with(&mpath, delimiter).map_err(|cause| ExperimentError::Measurements { file: f.clone(), cause: Box::new(cause) })?;
    let mut names: Vec<String> = spec.drive.clone();
    // The compared channels, then the wheel angles rotating transducers are read with.
    for c in spec.compare.iter().chain(spec.sensors.values().filter_map(|s| s.angle.as_ref())) {
        if !names.contains(c) {
            names.push(c.clone());
        }
    }
    let units = ChannelUnits::of(spec.rig, &vehicle);
    let mut cols = Vec::new();
    for n in &names {
        let map = spec.channels.get(n).cloned().unwrap_or_default();
        let col = map.column.clone().unwrap_or_else(|| n.clone());
        let x = raw.channel(&col).ok_or_else(|| data(&mpath.display().to_string(), format!("no column '{col}' (channel {n} of {f})")))?;
        // The experiment's unit, or else the one the CSV's units row gives the column.
        let (unit, at) = match &map.unit {
            Some(u) => (u.clone(), (f.clone(), format!("channels.{n}.unit"))),
            None => (raw.unit(&col).unwrap_or_default().to_string(), (mpath.display().to_string(), format!("units row, column '{col}'"))),
        };
        let (k, _) = to_si(&unit).ok_or_else(|| field(&at.0, &at.1, format!("unknown unit '{unit}'")))?;
        if let Some(problem) = units.mismatch(n, &unit) {
            return Err(field(&at.0, &at.1, problem));
        }
        cols.push(x.into_iter().map(|v| v * k).collect::<Vec<f64>>());
    }
    let mut notes = Vec::new();
    let (time, cols) = clean(&raw.time, cols, &names, spec.max_gap, &mpath.display().to_string(), &mut notes)?;
    // A compared channel that never moves is a dead or unplugged sensor: its error measures (normalised by its
    // range) are undefined, and nothing could be fitted to it.
    for (n, c) in names.iter().zip(&cols).filter(|(n, _)| spec.compare.contains(n)) {
        let (lo, hi) = c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
        if !(hi > lo) {
            let col = spec.channels.get(n).and_then(|m| m.column.clone()).unwrap_or_else(|| n.clone());
            return Err(data(
                &mpath.display().to_string(),
                format!("column '{col}' (compared channel {n} of {f}) is constant ({lo}) over the whole record: nothing to compare with"),
            ));
        }
    }
    let dt = (time[time.len() - 1] - time[0]) / (time.len() - 1) as f64;
    let refs: Vec<&str> = names.iter().map(String::as_str).collect();
    let mut meas = Record::new(&refs, &[]);
    for k in 0..time.len() {
        let row: Vec<f64> = cols.iter().map(|c| c[k]).collect();
        meas.push(time[k], &row);
    }
    Ok(Experiment { spec, file: file.to_path_buf(), base_dir: base_dir.to_path_buf(), vehicle, corner, meas, dt, notes })
}

/// Time checks, NaN gap filling and resampling to a uniform step (see the module header).
pub fn clean(
    time: &[f64],
    mut cols: Vec<Vec<f64>>,
    names: &[String],
    max_gap: usize,
    file: &str,
    notes: &mut Vec<String>,
) -> Result<(Vec<f64>, Vec<Vec<f64>>), ExperimentError> {
    let n = time.len();
    if n < 50 {
        return Err(data(file, format!("{n} samples; at least 50 are needed")));
    }
    for k in 0..n {
        if !time[k].is_finite() {
            return Err(data(file, format!("time is not finite at sample {} (data line {})", k + 1, k + 1)));
        }
        if k > 0 && time[k] <= time[k - 1] {
            return Err(data(file, format!("time is not strictly increasing at sample {} ({} after {})", k + 1, time[k], time[k - 1])));
        }
    }
    if time[n - 1] - time[0] < 1.0 {
        return Err(data(file, format!("the record lasts {:.3} s; at least 1 s is needed", time[n - 1] - time[0])));
    }
    for (c, name) in cols.iter_mut().zip(names) {
        let mut k = 0;
        let (mut gaps, mut longest) = (0, 0);
        while k < n {
            if c[k].is_finite() {
                k += 1;
                continue;
            }
            let s = k;
            while k < n && !c[k].is_finite() {
                k += 1;
            }
            let len = k - s;
            if s == 0 || k == n {
                return Err(data(file, format!("channel {name}: {len} non-finite samples at the {} of the record", if s == 0 { "start" } else { "end" })));
            }
            if len > max_gap {
                return Err(data(file, format!("channel {name}: gap of {len} non-finite samples from t = {} s (max_gap = {max_gap})", time[s])));
            }
            let (t0, t1, y0, y1) = (time[s - 1], time[k], c[s - 1], c[k]);
            for j in s..k {
                c[j] = y0 + (y1 - y0) * (time[j] - t0) / (t1 - t0);
            }
            gaps += 1;
            longest = longest.max(len);
        }
        if gaps > 0 {
            notes.push(format!("{name}: {gaps} gap(s) of non-finite samples (longest {longest}) filled by linear interpolation"));
        }
    }
    let mut steps: Vec<f64> = time.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let med = steps[steps.len() / 2];
    let off = steps.iter().fold(0.0f64, |m, s| m.max((s - med).abs()));
    if off <= 1e-6 * med {
        return Ok((time.to_vec(), cols));
    }
    let m = ((time[n - 1] - time[0]) / med).floor() as usize + 1;
    let t_new: Vec<f64> = (0..m).map(|k| time[0] + k as f64 * med).collect();
    let cols = cols.iter().map(|c| interp(time, c, &t_new)).collect();
    notes.push(format!("time steps are not uniform (median {med:.6e} s, largest deviation {off:.3e} s): resampled linearly to {m} samples at the median step"));
    Ok((t_new, cols))
}
