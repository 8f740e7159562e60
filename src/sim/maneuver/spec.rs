//! The manoeuvre file schema (TOML, SI units, `deny_unknown_fields` everywhere) and its range checks.
//!
//! A manoeuvre is: top-level keys `name`, `description`, `duration` (s), `initial_speed` (m/s, the integrator starts
//! the vehicle at this forward speed, straight ahead), `steering_mode` ("angle" | "torque"), `driver_sample_time` (s,
//! default 0.01: the closed-loop driver's fixed sample period, see `sim::run`), `inputs_within_step` ("ramp" |
//! "hold", default "ramp": open-loop inputs ramp between the ends of each integration step, or are held over it as
//! an FMU without input derivatives holds them; "hold" reproduces such a co-simulation), an optional raw `[road]`
//! table (handed unchanged to the road module), `[steering]` (tag `kind`), `[speed]` (tag `kind`), `[output]` and
//! `[metrics]` (tag `kind`, see `sim::metrics::MetricsSpec`). Angles are rad of steering-wheel angle (+ = left turn,
//! ISO 8855); in `steering_mode = "torque"` the open-loop signal values are steering-wheel torques (Nm) instead.
//! Which standard each built-in follows is said in its file under `maneuvers/`.
use serde::Deserialize;

use super::error::ManeuverError;
use crate::sim::metrics::MetricsSpec;

/// One manoeuvre, as read from a TOML file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Maneuver {
    pub name: String,
    /// The file it was read from (`builtin:NAME` for a built-in), to name it in errors found later (its road).
    #[serde(skip)]
    pub source: String,
    #[serde(default)]
    pub description: String,
    /// Simulated time (s), > 0.
    pub duration: f64,
    /// Forward speed at t = 0 (m/s), >= 0.
    pub initial_speed: f64,
    #[serde(default)]
    pub steering_mode: SteeringMode,
    /// Sample period (s) of the closed-loop driver (path follower, speed and deceleration control), > 0.
    #[serde(default = "d_driver_sample_time")]
    pub driver_sample_time: f64,
    /// How open-loop inputs vary within an integration step.
    #[serde(default)]
    pub inputs_within_step: InputsWithinStep,
    /// Road description, passed unchanged to the road module (`kind = "flat" | "trapezoid_bump" | "iso8608" ...`).
    #[serde(default)]
    pub road: Option<toml::Table>,
    #[serde(default)]
    pub steering: SteeringSpec,
    #[serde(default)]
    pub speed: SpeedSpec,
    #[serde(default)]
    pub output: OutputSpec,
    #[serde(default)]
    pub metrics: MetricsSpec,
}

/// How the driver's open-loop inputs vary within one integration step (`sim::run`).
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum InputsWithinStep {
    /// Linear between their values at the step's ends (keeps the integrator's order).
    #[default]
    Ramp,
    /// Held at the step's start value (zero-order hold, as an FMU holds inputs over a communication step).
    Hold,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SteeringMode {
    /// `DriverCommand::steer` is the steering-wheel angle (rad).
    #[default]
    Angle,
    /// `DriverCommand::steer` is the steering-wheel torque (Nm).
    Torque,
}

/// Steering input.
#[derive(Clone, Debug, Default, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SteeringSpec {
    /// Zero angle (or zero torque = hands off in torque mode).
    #[default]
    None,
    /// Linear ramp from 0 at `t_start` to `angle` at `t_start + rise_time` (10-90 % time = 0.8 rise_time), then hold.
    Step {
        angle: f64,
        #[serde(default)]
        t_start: f64,
        #[serde(default = "d_rise")]
        rise_time: f64,
    },
    /// Triangular pulse: 0 at `t_start`, `amplitude` at `t_start + width/2`, 0 at `t_start + width`.
    Pulse { amplitude: f64, t_start: f64, width: f64 },
    /// `amplitude sin(2 pi frequency (t - t_start))` for `cycles` periods (continuous if absent), 0 before/after.
    Sine {
        amplitude: f64,
        frequency: f64,
        #[serde(default)]
        t_start: f64,
        #[serde(default)]
        cycles: Option<f64>,
    },
    /// Time table, linear interpolation, first/last value held outside.
    Table(TableSpec),
    /// Closed-loop path following (see `follower.rs`).
    Path(PathSpec),
}

fn d_driver_sample_time() -> f64 {
    0.01
}

fn d_rise() -> f64 {
    0.15
}

/// A time history: either `file` (CSV with a `time` column and `column`) or inline `time` / `value` arrays.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableSpec {
    #[serde(default)]
    pub file: Option<String>,
    #[serde(default = "d_steer_col")]
    pub column: String,
    #[serde(default)]
    pub time: Option<Vec<f64>>,
    #[serde(default)]
    pub value: Option<Vec<f64>>,
}

fn d_steer_col() -> String {
    "steer".into()
}

/// Path geometry (exactly one of `file`, `circle`, `lane_change`, `slalom`, `straight`) and the follower's settings.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PathSpec {
    /// x y centre line (m): plain columns, or Chrono's Bezier format (`n 9` header); relative to the manoeuvre file.
    #[serde(default)]
    pub file: Option<String>,
    #[serde(default)]
    pub circle: Option<CircleSpec>,
    #[serde(default)]
    pub lane_change: Option<LaneChangeSpec>,
    #[serde(default)]
    pub slalom: Option<SlalomSpec>,
    /// `straight = true`: the straight line the vehicle starts on (lane keeping on a straight-ahead run).
    #[serde(default)]
    pub straight: bool,
    /// "start": the path is moved so that its first point and direction coincide with the vehicle at t = 0;
    /// "world": path coordinates are world coordinates.
    #[serde(default)]
    pub anchor: Anchor,
    /// Preview distance = max(`preview_min` (m), speed x `preview_time` (s)).
    #[serde(default = "d_preview_time")]
    pub preview_time: f64,
    #[serde(default = "d_preview_min")]
    pub preview_min: f64,
    /// Curvature feed-forward taken this far ahead in time (s), compensating the vehicle's lateral lag.
    #[serde(default = "d_ff_time")]
    pub ff_time: f64,
    /// Integral time (s) of the curvature servo: integral of (commanded curvature - yaw rate / speed) added to the
    /// road-wheel angle; it learns the vehicle's understeer within about this time. 0 disables it.
    #[serde(default = "d_curvature_time")]
    pub curvature_time: f64,
    /// Integral time of the lateral-error integral (s); 0 disables it.
    #[serde(default = "d_integral_time")]
    pub integral_time: f64,
    /// Understeer gradient used in the feed-forward (rad road-wheel per m/s^2); 0 = kinematic.
    #[serde(default)]
    pub understeer_gradient: f64,
    /// Steering-wheel angle limit (rad).
    #[serde(default = "d_max_sw")]
    pub max_sw_angle: f64,
    /// Torque mode only: PID from SW-angle error to SW torque (Nm/rad, Nm/(rad s), Nm s/rad).
    #[serde(default = "d_tkp")]
    pub torque_kp: f64,
    #[serde(default = "d_tki")]
    pub torque_ki: f64,
    #[serde(default = "d_tkd")]
    pub torque_kd: f64,
}

fn d_preview_time() -> f64 {
    0.5
}
fn d_preview_min() -> f64 {
    5.0
}
fn d_curvature_time() -> f64 {
    0.1
}
fn d_ff_time() -> f64 {
    0.05
}
fn d_integral_time() -> f64 {
    2.0
}
fn d_max_sw() -> f64 {
    9.42
}
fn d_tkp() -> f64 {
    50.0
}
fn d_tki() -> f64 {
    100.0
}
fn d_tkd() -> f64 {
    2.0
}

#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Anchor {
    #[default]
    Start,
    World,
}

/// Circle through the start point, tangent to the initial heading; closed (laps repeat).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CircleSpec {
    /// Radius (m), > 0.
    pub radius: f64,
    /// "left" (counter-clockwise, a_y > 0) or "right".
    #[serde(default)]
    pub direction: Turn,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Turn {
    #[default]
    Left,
    Right,
}

/// ISO 3888-1 double lane change centre line: straight `run_in`, then sections 15 m (lane 1), 30 m (half-cosine
/// transition), 25 m (lane 3, lateral `offset`), 25 m (transition back), 15 m + 15 m (lanes 5, 6), then straight.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LaneChangeSpec {
    #[serde(default = "d_run")]
    pub run_in: f64,
    /// Lateral offset of lane 3 centre line (m, + = left).
    #[serde(default = "d_offset")]
    pub offset: f64,
    #[serde(default = "d_run")]
    pub run_out: f64,
}

fn d_run() -> f64 {
    50.0
}
fn d_offset() -> f64 {
    3.5
}

/// Slalom centre line past `cones` cones `pitch` apart on the line y = 0: straight `run_in`, a half-cosine entry of
/// length pitch/sqrt(2) to y = amplitude at the first cone, y = amplitude cos(pi (x - x_c0)/pitch) (|y| = amplitude
/// at every cone, alternating sides), a mirrored exit and a straight `run_out`. First cone at run_in + pitch/sqrt 2.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SlalomSpec {
    #[serde(default = "d_pitch")]
    pub pitch: f64,
    #[serde(default = "d_cones")]
    pub cones: u32,
    #[serde(default = "d_amp")]
    pub amplitude: f64,
    #[serde(default = "d_run")]
    pub run_in: f64,
    #[serde(default = "d_run")]
    pub run_out: f64,
}

fn d_pitch() -> f64 {
    30.0
}
fn d_cones() -> u32 {
    10
}
fn d_amp() -> f64 {
    1.25
}

/// Longitudinal input. Torques are totals at the wheels (Nm).
#[derive(Clone, Debug, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum SpeedSpec {
    /// PI control to `initial_speed`.
    Hold {
        #[serde(default = "d_kp")]
        kp: f64,
        #[serde(default = "d_ki")]
        ki: f64,
    },
    /// Target speed ramps from `from` (default `initial_speed`) to `to` at `rate` (m/s^2) or in `over` (s),
    /// starting at `t_start`; PI control with the ramp acceleration as feed-forward.
    Ramp {
        #[serde(default)]
        from: Option<f64>,
        to: f64,
        #[serde(default)]
        rate: Option<f64>,
        #[serde(default)]
        over: Option<f64>,
        #[serde(default)]
        t_start: f64,
        #[serde(default = "d_kp")]
        kp: f64,
        #[serde(default = "d_ki")]
        ki: f64,
    },
    /// Hold speed until `t_start`, then brake (drive torque 0) with deceleration target `decel` (m/s^2, > 0) or
    /// constant `torque` (Nm), built up linearly over `ramp_time` (s).
    Brake {
        t_start: f64,
        #[serde(default)]
        decel: Option<f64>,
        #[serde(default)]
        torque: Option<f64>,
        #[serde(default = "d_brake_ramp")]
        ramp_time: f64,
        /// true: torque = m r decel held constant (open loop, no ABS-like modulation);
        /// false: closed loop on the measured deceleration.
        #[serde(default)]
        hold: bool,
        #[serde(default = "d_kp")]
        kp: f64,
        #[serde(default = "d_ki")]
        ki: f64,
    },
    /// Open-loop torques from a table.
    Open(TorqueTableSpec),
    /// Target speed from a measured history (inline `time` and `speed` arrays, m/s): PI control with the
    /// history's slope as feed-forward (a vehicle test replayed on its measured speed).
    Follow {
        time: Vec<f64>,
        speed: Vec<f64>,
        #[serde(default = "d_kp")]
        kp: f64,
        #[serde(default = "d_ki")]
        ki: f64,
    },
    /// No drive, no brake.
    Coast,
}

impl SpeedSpec {
    /// Follow the speed history (`time`, `speed`) with the default gains.
    pub fn follow(time: Vec<f64>, speed: Vec<f64>) -> Self {
        SpeedSpec::Follow { time, speed, kp: d_kp(), ki: d_ki() }
    }
}

impl Default for SpeedSpec {
    fn default() -> Self {
        SpeedSpec::Hold { kp: d_kp(), ki: d_ki() }
    }
}

fn d_kp() -> f64 {
    2.0
}
fn d_ki() -> f64 {
    1.0
}
fn d_brake_ramp() -> f64 {
    0.2
}

/// Drive (and optional brake) torque history: `file` (CSV with `time`, `drive_column`, optional `brake_column`)
/// or inline `time`, `drive_torque`, optional `brake_torque` arrays (Nm).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TorqueTableSpec {
    #[serde(default)]
    pub file: Option<String>,
    #[serde(default = "d_drive_col")]
    pub drive_column: String,
    #[serde(default = "d_brake_col")]
    pub brake_column: String,
    #[serde(default)]
    pub time: Option<Vec<f64>>,
    #[serde(default)]
    pub drive_torque: Option<Vec<f64>>,
    #[serde(default)]
    pub brake_torque: Option<Vec<f64>>,
}

fn d_drive_col() -> String {
    "drive_torque".into()
}
fn d_brake_col() -> String {
    "brake_torque".into()
}

/// Recording.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Samples per second written to the record (Hz), > 0.
    #[serde(default = "d_rate")]
    pub sample_rate: f64,
}

impl Default for OutputSpec {
    fn default() -> Self {
        OutputSpec { sample_rate: d_rate() }
    }
}

fn d_rate() -> f64 {
    100.0
}

/// The key of a `[road]` table whose value gives the spec's error `message`: the one without which the error is
/// another or gone (an error in a value is raised as the value is read, before any missing field is). A missing
/// field is at no key, and its message names it.
fn road_key_at_fault(road: &toml::Table, message: &str) -> Option<String> {
    if message.starts_with("missing field") {
        return None;
    }
    road.keys().filter(|k| k.as_str() != "kind").find_map(|k| {
        let mut without = road.clone();
        without.remove(k);
        let still = toml::Value::Table(without).try_into::<crate::model::road::RoadSpec>().err().map(|e| e.message().to_string());
        (still.as_deref() != Some(message)).then(|| k.clone())
    })
}

/// The longest run a manoeuvre may ask for (s): a day of driving at the default step is 35 million steps.
pub const MAX_DURATION: f64 = 86_400.0;

impl Maneuver {
    /// Parse and check a manoeuvre; `file` names the source in errors.
    pub fn from_toml(text: &str, file: &str) -> Result<Maneuver, ManeuverError> {
        let parse = |e: toml::de::Error| ManeuverError::Parse { file: file.to_string(), msg: e.to_string() };
        let mut m: Maneuver = toml::from_str(text).map_err(parse)?;
        m.source = file.to_string();
        // The road is kept as a table for the road module; read it as its spec here too, from the text, so a
        // wrong field is named with its line (`seed = -1`) rather than later without one.
        #[derive(serde::Deserialize)]
        struct Road {
            #[allow(dead_code)]
            road: Option<crate::model::road::RoadSpec>,
        }
        if let Err(e) = toml::from_str::<Road>(text) {
            // The road is internally tagged, so toml's message loses the key: name the one whose removal clears it.
            return Err(match m.road.as_ref().and_then(|road| road_key_at_fault(road, e.message())) {
                Some(key) => ManeuverError::invalid(file, &format!("road.{key}"), e.message()),
                None => parse(e),
            });
        }
        m.validate(file)?;
        Ok(m)
    }

    /// Range and consistency checks; errors name `file` and the field.
    pub fn validate(&self, file: &str) -> Result<(), ManeuverError> {
        let bad = |field: &str, msg: String| Err(ManeuverError::invalid(file, field, msg));
        let pos = |field: &str, v: f64| if v.is_finite() && v > 0.0 { Ok(()) } else { bad(field, format!("must be > 0, got {v}")) };
        let nonneg = |field: &str, v: f64| if v.is_finite() && v >= 0.0 { Ok(()) } else { bad(field, format!("must be >= 0, got {v}")) };
        let finite = |field: &str, v: f64| if v.is_finite() { Ok(()) } else { bad(field, format!("must be finite, got {v}")) };
        pos("duration", self.duration)?;
        if self.duration > MAX_DURATION {
            return bad("duration", format!("{} s is more than a day ({MAX_DURATION} s): split the run", self.duration));
        }
        nonneg("initial_speed", self.initial_speed)?;
        pos("output.sample_rate", self.output.sample_rate)?;
        pos("driver_sample_time", self.driver_sample_time)?;
        match &self.steering {
            SteeringSpec::None => {}
            SteeringSpec::Step { angle, t_start, rise_time } => {
                finite("steering.angle", *angle)?;
                nonneg("steering.t_start", *t_start)?;
                nonneg("steering.rise_time", *rise_time)?;
            }
            SteeringSpec::Pulse { amplitude, t_start, width } => {
                finite("steering.amplitude", *amplitude)?;
                nonneg("steering.t_start", *t_start)?;
                pos("steering.width", *width)?;
            }
            SteeringSpec::Sine { amplitude, frequency, t_start, cycles } => {
                finite("steering.amplitude", *amplitude)?;
                pos("steering.frequency", *frequency)?;
                nonneg("steering.t_start", *t_start)?;
                if let Some(c) = cycles {
                    pos("steering.cycles", *c)?;
                }
            }
            SteeringSpec::Table(t) => {
                check_table(file, "steering", &t.file, &t.time, &[("value", &t.value)])?;
            }
            SteeringSpec::Path(p) => {
                let n = p.file.is_some() as u8 + p.circle.is_some() as u8 + p.lane_change.is_some() as u8 + p.slalom.is_some() as u8 + p.straight as u8;
                if n != 1 {
                    return bad("steering", format!("a path needs exactly one of `file`, `circle`, `lane_change`, `slalom`, `straight` ({n} given)"));
                }
                if let Some(c) = &p.circle {
                    pos("steering.circle.radius", c.radius)?;
                }
                if let Some(l) = &p.lane_change {
                    nonneg("steering.lane_change.run_in", l.run_in)?;
                    nonneg("steering.lane_change.run_out", l.run_out)?;
                    finite("steering.lane_change.offset", l.offset)?;
                }
                if let Some(s) = &p.slalom {
                    pos("steering.slalom.pitch", s.pitch)?;
                    finite("steering.slalom.amplitude", s.amplitude)?;
                    nonneg("steering.slalom.run_in", s.run_in)?;
                    nonneg("steering.slalom.run_out", s.run_out)?;
                    if s.cones == 0 {
                        return bad("steering.slalom.cones", "must be >= 1".into());
                    }
                }
                nonneg("steering.preview_time", p.preview_time)?;
                pos("steering.preview_min", p.preview_min)?;
                nonneg("steering.ff_time", p.ff_time)?;
                nonneg("steering.integral_time", p.integral_time)?;
                nonneg("steering.curvature_time", p.curvature_time)?;
                finite("steering.understeer_gradient", p.understeer_gradient)?;
                pos("steering.max_sw_angle", p.max_sw_angle)?;
                nonneg("steering.torque_kp", p.torque_kp)?;
                nonneg("steering.torque_ki", p.torque_ki)?;
                nonneg("steering.torque_kd", p.torque_kd)?;
            }
        }
        match &self.speed {
            SpeedSpec::Hold { kp, ki } => {
                nonneg("speed.kp", *kp)?;
                nonneg("speed.ki", *ki)?;
            }
            SpeedSpec::Ramp { from, to, rate, over, t_start, kp, ki } => {
                if let Some(f) = from {
                    nonneg("speed.from", *f)?;
                }
                nonneg("speed.to", *to)?;
                match (rate, over) {
                    (Some(r), None) => pos("speed.rate", *r)?,
                    (None, Some(o)) => pos("speed.over", *o)?,
                    _ => return bad("speed", "a ramp needs exactly one of `rate` (m/s^2) and `over` (s)".into()),
                }
                nonneg("speed.t_start", *t_start)?;
                nonneg("speed.kp", *kp)?;
                nonneg("speed.ki", *ki)?;
            }
            SpeedSpec::Brake { t_start, decel, torque, ramp_time, kp, ki, .. } => {
                nonneg("speed.t_start", *t_start)?;
                match (decel, torque) {
                    (Some(d), None) => pos("speed.decel", *d)?,
                    (None, Some(t)) => nonneg("speed.torque", *t)?,
                    _ => return bad("speed", "brake needs exactly one of `decel` (m/s^2) and `torque` (Nm)".into()),
                }
                nonneg("speed.ramp_time", *ramp_time)?;
                nonneg("speed.kp", *kp)?;
                nonneg("speed.ki", *ki)?;
            }
            SpeedSpec::Open(t) => {
                check_table(file, "speed", &t.file, &t.time, &[("drive_torque", &t.drive_torque), ("brake_torque", &t.brake_torque)])?;
                if t.file.is_none() && t.drive_torque.is_none() {
                    return bad("speed.drive_torque", "missing (or give `file`)".into());
                }
            }
            SpeedSpec::Follow { time, speed, kp, ki } => {
                check_table(file, "speed", &None, &Some(time.clone()), &[("speed", &Some(speed.clone()))])?;
                if let Some(v) = speed.iter().find(|v| !v.is_finite()) {
                    return bad("speed.speed", format!("{v} m/s: a followed speed must be finite"));
                }
                nonneg("speed.kp", *kp)?;
                nonneg("speed.ki", *ki)?;
            }
            SpeedSpec::Coast => {}
        }
        self.metrics.validate().map_err(|(field, msg)| ManeuverError::invalid(file, &format!("metrics.{field}"), msg))
    }
}

/// Either a file, or inline `time` + value arrays of equal length with strictly increasing time.
fn check_table(file: &str, table: &str, src: &Option<String>, time: &Option<Vec<f64>>, values: &[(&str, &Option<Vec<f64>>)]) -> Result<(), ManeuverError> {
    let inline = time.is_some() || values.iter().any(|(_, v)| v.is_some());
    match (src, inline) {
        (Some(_), true) => return Err(ManeuverError::invalid(file, table, "give either `file` or inline arrays, not both")),
        (None, false) => return Err(ManeuverError::invalid(file, table, "needs `file` or inline `time` and value arrays")),
        (Some(_), false) => return Ok(()),
        (None, true) => {}
    }
    let t = time.as_ref().ok_or_else(|| ManeuverError::invalid(file, &format!("{table}.time"), "missing"))?;
    if t.len() < 2 || t.windows(2).any(|w| w[1] <= w[0]) || t.iter().any(|x| !x.is_finite()) {
        return Err(ManeuverError::invalid(file, &format!("{table}.time"), "needs >= 2 finite, strictly increasing values"));
    }
    for (name, v) in values {
        if let Some(v) = v {
            if v.len() != t.len() || v.iter().any(|x| !x.is_finite()) {
                return Err(ManeuverError::invalid(
                    file,
                    &format!("{table}.{name}"),
                    format!("needs {} finite values (one per `time`), got {}", t.len(), v.len()),
                ));
            }
        } else if *name == "value" {
            return Err(ManeuverError::invalid(file, &format!("{table}.{name}"), "missing"));
        }
    }
    Ok(())
}
