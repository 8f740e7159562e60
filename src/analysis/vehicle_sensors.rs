//! The sensors a vehicle test's channels were measured with, so the model's channels are turned into what those
//! sensors read before they are compared (`[sensors."<channel>"]` in the experiment). The model writes the CG's
//! kinematic acceleration and the body's angular velocity, both in body axes (ISO 8855: x forward, y left, z up;
//! roll φ, pitch θ, yaw ψ with body → world = R_z(ψ) R_y(θ) R_x(φ)).
//! - An accelerometer at `position` r from the CG (body axes) sees a_P = a + ω̇ × r + ω × (ω × r). Body-fixed and
//!   uncorrected (`frame = "body"`, the usual strap-down unit) it reads the specific force in body axes,
//!   f = a_P − Rᵀ g with g = (0, 0, −9.80665) m/s²: gravity's share g (−sin θ, sin φ cos θ, cos φ cos θ) comes with
//!   roll and pitch (in a left turn the car rolls right, φ > 0, and the lateral reading grows by g sin φ).
//!   Levelled (`frame = "levelled"`, a gravity-compensated or stabilised unit) it reads a_P in the intermediate
//!   axes (yaw-aligned, horizontal): R_y(θ) R_x(φ) a_P.
//! - A gyro (`frame = "body"`) reads ω in body axes, as the model writes it; levelled, R_y(θ) R_x(φ) ω.
//! - A wheel-force transducer reads the wheel-centre loads in the carrier frame, as the model writes them
//!   (`frame = "body"`), or, rotating with the rim (`frame = "rotating"`), in axes turned by the wheel's angle θ
//!   about its spin axis (`angle`, a measured channel, rad, + rolling forward): F′ = R_y(θ)ᵀ F, so
//!   F′x = Fx cos θ − Fz sin θ, F′z = Fx sin θ + Fz cos θ, and the same for Mx, Mz; Fy and My are unchanged.
//! - Any of them may lag (`delay_ms`, the acquisition's skew): the reading at t is the signal at t − τ.
//! - Any of them may have an uncertain calibration (`estimate_gain = true`): the reading is (1 + g) times the
//!   signal, g estimated with the base parameters within ±[`MAX_GAIN_ERROR`] and reported (`sensors::ChannelGain`).
//!   Declared only where the user doubts the calibration: a free gain absorbs any model error that scales the
//!   channel (and on the suspension bench, whose force the spring and damper scales already scale, none is
//!   offered).
//!
//! ω̇ is differentiated from the model's own (noise-free) angular velocity with the five-point
//! Savitzky–Golay derivative.

use crate::sim::record::Record;
use nalgebra::{Rotation3, Vector3};
use serde::Deserialize;

/// Standard gravity (m/s²), as the model's.
const G: f64 = 9.80665;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SensorKind {
    Accelerometer,
    Gyro,
    WheelForceTransducer,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Frame {
    /// Fixed to the body, uncorrected.
    #[default]
    Body,
    /// Yaw-aligned and horizontal (ISO 8855 intermediate axes); an accelerometer so is gravity-compensated.
    Levelled,
    /// Turning with the rim (a wheel-force transducer's own axes), by the measured wheel angle.
    Rotating,
}

/// One measured channel's sensor, as the experiment declares it.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    pub kind: SensorKind,
    /// Position relative to the CG in body axes (m); an accelerometer's only.
    #[serde(default)]
    pub position: [f64; 3],
    #[serde(default)]
    pub frame: Frame,
    /// The channel's lag behind the motion (ms).
    #[serde(default)]
    pub delay_ms: f64,
    /// A rotating wheel-force transducer's measured wheel angle channel (rad).
    #[serde(default)]
    pub angle: Option<String>,
    /// The channel's gain is uncertain: estimate it with the base parameters.
    #[serde(default)]
    pub estimate_gain: bool,
}

/// The largest gain error estimated, either way (a share of the signal).
pub const MAX_GAIN_ERROR: f64 = 0.1;

/// The largest declared lag (ms) and offset (m) a vehicle sensor can have.
pub const MAX_DELAY_MS: f64 = 100.0;
pub const MAX_OFFSET_M: f64 = 5.0;

/// The axis a channel measures, 0 = x, 1 = y, 2 = z, for each kind (a transducer's forces and moments alike).
fn axis(kind: SensorKind, channel: &str) -> Option<usize> {
    match kind {
        SensorKind::Accelerometer => ["body.ax", "body.ay", "body.az"].iter().position(|n| *n == channel),
        SensorKind::Gyro => ["body.roll_rate", "body.pitch_rate", "body.yaw_rate"].iter().position(|n| *n == channel),
        SensorKind::WheelForceTransducer => {
            let (wheel, load) = channel.strip_prefix("wheel.")?.split_once('.')?;
            crate::model::corner::Corner::ALL.iter().any(|c| c.name() == wheel).then_some(())?;
            [["Fx", "Fy", "Fz"], ["Mx", "My", "Mz"]].iter().find_map(|q| q.iter().position(|n| *n == load))
        }
    }
}

/// The other in-plane load of a transducer channel (`wheel.FL.Fx` ↔ `wheel.FL.Fz`, `Mx` ↔ `Mz`).
fn partner(channel: &str) -> Option<String> {
    let (head, load) = channel.rsplit_once('.')?;
    let other = match load {
        "Fx" => "Fz",
        "Fz" => "Fx",
        "Mx" => "Mz",
        "Mz" => "Mx",
        _ => return None,
    };
    Some(format!("{head}.{other}"))
}

impl SensorSpec {
    /// What is wrong with the declaration for `channel`, in words naming the field.
    pub fn problem(&self, channel: &str) -> Option<String> {
        if axis(self.kind, channel).is_none() {
            let what = match self.kind {
                SensorKind::Accelerometer => "an accelerometer measures body.ax, body.ay or body.az",
                SensorKind::Gyro => "a gyro measures body.roll_rate, body.pitch_rate or body.yaw_rate",
                SensorKind::WheelForceTransducer => "a wheel-force transducer measures wheel.<FL|FR|RL|RR>.Fx … Mz",
            };
            return Some(format!("kind: {what}, not {channel}"));
        }
        let transducer = self.kind == SensorKind::WheelForceTransducer;
        match (transducer, self.frame, &self.angle) {
            (true, Frame::Levelled, _) => return Some("frame: a wheel-force transducer reads \"body\" (carrier) or \"rotating\"".into()),
            (true, Frame::Rotating, None) => return Some("angle: a rotating transducer needs the measured wheel angle channel".into()),
            (true, Frame::Body, Some(_)) => return Some("angle: only a rotating transducer takes a wheel angle".into()),
            (false, Frame::Rotating, _) => return Some("frame: only a wheel-force transducer rotates with the rim".into()),
            (false, _, Some(_)) => return Some("angle: only a rotating wheel-force transducer takes a wheel angle".into()),
            _ => {}
        }
        if transducer && self.position != [0.0; 3] {
            return Some("position: a wheel-force transducer reads at the wheel centre; give none".into());
        }
        if !(self.delay_ms.abs() <= MAX_DELAY_MS) {
            return Some(format!("delay_ms = {}: must be within ±{MAX_DELAY_MS} ms", self.delay_ms));
        }
        if self.position.iter().any(|p| !(p.abs() <= MAX_OFFSET_M)) {
            return Some(format!("position = {:?}: each coordinate within ±{MAX_OFFSET_M} m of the CG", self.position));
        }
        if self.kind == SensorKind::Gyro && self.position != [0.0; 3] {
            return Some("position: a gyro reads the same angular velocity anywhere on the body; give none".into());
        }
        None
    }

    /// One line for the report: what the comparison assumed of the channel.
    pub fn describe(&self, channel: &str) -> String {
        let kind = match self.kind {
            SensorKind::Accelerometer => format!("accelerometer at ({:.3}, {:.3}, {:.3}) m from the CG", self.position[0], self.position[1], self.position[2]),
            SensorKind::Gyro => "gyro".to_string(),
            SensorKind::WheelForceTransducer => "wheel-force transducer".to_string(),
        };
        let turning;
        let frame = match (self.kind, self.frame) {
            (SensorKind::Accelerometer, Frame::Body) => "body-fixed, uncorrected (gravity's share from roll and pitch included)",
            (SensorKind::Accelerometer, Frame::Levelled) => "levelled and gravity-compensated",
            (SensorKind::Gyro, Frame::Body) => "body axes",
            (SensorKind::Gyro, Frame::Levelled) => "levelled (intermediate axes)",
            (SensorKind::WheelForceTransducer, Frame::Body) => "carrier frame (non-rotating)",
            (_, Frame::Rotating) => {
                turning = format!("rotating with the rim by {}", self.angle.as_deref().unwrap_or("?"));
                turning.as_str()
            }
            (SensorKind::WheelForceTransducer, Frame::Levelled) => "levelled",
        };
        let delay = if self.delay_ms != 0.0 { format!(", lagging by {} ms", self.delay_ms) } else { String::new() };
        let gain = if self.estimate_gain { ", gain estimated" } else { "" };
        format!("{channel}: {kind}, {frame}{delay}{gain}")
    }

    /// The sensor's reading of the model record `rec` (sampled at `dt`), on its time base; `angle` is the
    /// measured wheel angle on that time base (a rotating transducer's). None when a channel the sensor needs is
    /// missing.
    pub fn reading(&self, channel: &str, rec: &Record, dt: f64, angle: Option<&[f64]>) -> Option<Vec<f64>> {
        let k = axis(self.kind, channel)?;
        let value = match self.kind {
            SensorKind::WheelForceTransducer => self.transducer(channel, k, rec, angle)?,
            SensorKind::Accelerometer | SensorKind::Gyro => self.motion(k, rec, dt)?,
        };
        Some(crate::analysis::sensors::delayed(&value, dt, self.delay_ms * 1e-3))
    }

    /// A transducer's load `channel` (axis `k`), turned into the rim's axes when it rotates.
    fn transducer(&self, channel: &str, k: usize, rec: &Record, angle: Option<&[f64]>) -> Option<Vec<f64>> {
        let own = rec.channel(channel)?;
        match (self.frame, partner(channel)) {
            (Frame::Rotating, Some(other)) => {
                let (other, theta) = (rec.channel(&other)?, angle?);
                // F′ = R_y(θ)ᵀ F: x′ = x cos θ − z sin θ, z′ = x sin θ + z cos θ.
                let sign = if k == 0 { -1.0 } else { 1.0 };
                Some((0..own.len()).map(|i| own[i] * theta[i].cos() + sign * other[i] * theta[i].sin()).collect())
            }
            _ => Some(own),
        }
    }

    /// An accelerometer's or a gyro's axis `k` from the body's motion.
    fn motion(&self, k: usize, rec: &Record, dt: f64) -> Option<Vec<f64>> {
        let ch = |n: &str| rec.channel(n);
        let (roll, pitch) = (ch("body.roll")?, ch("body.pitch")?);
        let w: Vec<Vector3<f64>> = zip3(ch("body.roll_rate")?, ch("body.pitch_rate")?, ch("body.yaw_rate")?);
        let to_levelled = |i: usize| Rotation3::from_euler_angles(roll[i], pitch[i], 0.0);
        let levelled = self.frame == Frame::Levelled;
        if self.kind == SensorKind::Gyro {
            return Some((0..w.len()).map(|i| if levelled { (to_levelled(i) * w[i])[k] } else { w[i][k] }).collect());
        }
        let a = zip3(ch("body.ax")?, ch("body.ay")?, ch("body.az")?);
        let rate = |c: usize| crate::sim::rigs::rate(&w.iter().map(|v| v[c]).collect::<Vec<_>>(), dt);
        let w_dot = zip3(rate(0), rate(1), rate(2));
        let r = Vector3::from(self.position);
        let reading = |i: usize| {
            let at_sensor = a[i] + w_dot[i].cross(&r) + w[i].cross(&w[i].cross(&r));
            if levelled {
                (to_levelled(i) * at_sensor)[k]
            } else {
                (at_sensor - to_levelled(i).inverse() * Vector3::new(0.0, 0.0, -G))[k]
            }
        };
        Some((0..a.len()).map(reading).collect())
    }
}

fn zip3(x: Vec<f64>, y: Vec<f64>, z: Vec<f64>) -> Vec<Vector3<f64>> {
    x.into_iter().zip(y).zip(z).map(|((a, b), c)| Vector3::new(a, b, c)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model record of `n` samples at 10 ms with the given constant body channels (the rest 0).
    fn record(n: usize, set: &[(&str, &dyn Fn(f64) -> f64)]) -> Record {
        let names = ["body.ax", "body.ay", "body.az", "body.roll_rate", "body.pitch_rate", "body.yaw_rate", "body.roll", "body.pitch"];
        let mut r = Record::new(&names, &[""; 8]);
        for k in 0..n {
            let t = k as f64 * 0.01;
            let row: Vec<f64> = names.iter().map(|nm| set.iter().find(|(s, _)| s == nm).map_or(0.0, |(_, f)| f(t))).collect();
            r.push(t, &row);
        }
        r
    }

    fn spec(kind: SensorKind, position: [f64; 3], frame: Frame) -> SensorSpec {
        SensorSpec { kind, position, frame, delay_ms: 0.0, angle: None, estimate_gain: false }
    }

    #[test]
    fn a_body_fixed_accelerometer_reads_gravitys_share_of_the_roll_and_a_levelled_one_does_not() {
        let roll = 0.05;
        let rec = record(50, &[("body.roll", &|_| roll)]);
        let body = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Body).reading("body.ay", &rec, 0.01, None).unwrap();
        let levelled = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Levelled).reading("body.ay", &rec, 0.01, None).unwrap();
        let vertical = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Body).reading("body.az", &rec, 0.01, None).unwrap();
        assert!((body[10] - G * roll.sin()).abs() < 1e-12 && levelled[10].abs() < 1e-12, "{} {}", body[10], levelled[10]);
        assert!((vertical[10] - G * roll.cos()).abs() < 1e-12);
    }

    #[test]
    fn an_accelerometer_ahead_of_the_cg_reads_the_yaw_acceleration_and_the_centripetal_share() {
        // Yaw rate r(t) = 0.3 + 0.2 t: at x = 0.4 m ahead, a_y = ṙ x = 0.08 m/s², a_x = −r² x.
        let rec = record(100, &[("body.yaw_rate", &|t| 0.3 + 0.2 * t)]);
        let s = spec(SensorKind::Accelerometer, [0.4, 0.0, 0.0], Frame::Levelled);
        let (ax, ay) = (s.reading("body.ax", &rec, 0.01, None).unwrap(), s.reading("body.ay", &rec, 0.01, None).unwrap());
        let r: f64 = 0.3 + 0.2 * 0.5;
        assert!((ay[50] - 0.08).abs() < 1e-9 && (ax[50] + r * r * 0.4).abs() < 1e-9, "{} {}", ax[50], ay[50]);
        // A gyro lagging 20 ms reads the rate 20 ms earlier.
        let g = SensorSpec { delay_ms: 20.0, ..spec(SensorKind::Gyro, [0.0; 3], Frame::Body) };
        assert!((g.reading("body.yaw_rate", &rec, 0.01, None).unwrap()[50] - (0.3 + 0.2 * 0.48)).abs() < 1e-9);
    }

    #[test]
    fn a_rotating_transducer_reads_the_loads_in_the_rims_axes() {
        // Fz = 4000 N, Fx = 500 N in the carrier frame; the rim turned by θ: F′x = Fx cos θ − Fz sin θ,
        // F′z = Fx sin θ + Fz cos θ (a quarter turn forward puts the vertical load on the transducer's −x).
        let mut rec = Record::new(&["wheel.FL.Fx", "wheel.FL.Fz", "wheel.FL.Fy"], &["N"; 3]);
        for k in 0..4 {
            rec.push(k as f64 * 0.01, &[500.0, 4000.0, -800.0]);
        }
        let theta = [0.0, std::f64::consts::FRAC_PI_2, std::f64::consts::PI, 0.3];
        let s = SensorSpec {
            kind: SensorKind::WheelForceTransducer,
            position: [0.0; 3],
            frame: Frame::Rotating,
            delay_ms: 0.0,
            angle: Some("wft.FL.angle".into()),
            estimate_gain: false,
        };
        let (fx, fz, fy) = (
            s.reading("wheel.FL.Fx", &rec, 0.01, Some(&theta)).unwrap(),
            s.reading("wheel.FL.Fz", &rec, 0.01, Some(&theta)).unwrap(),
            s.reading("wheel.FL.Fy", &rec, 0.01, Some(&theta)).unwrap(),
        );
        assert!((fx[1] + 4000.0).abs() < 1e-9 && (fz[1] - 500.0).abs() < 1e-9, "{fx:?} {fz:?}");
        assert!((fx[2] + 500.0).abs() < 1e-9 && (fz[2] + 4000.0).abs() < 1e-9);
        assert!((fx[3] - (500.0 * 0.3f64.cos() - 4000.0 * 0.3f64.sin())).abs() < 1e-9);
        assert!(fy.iter().all(|v| *v == -800.0), "the spin-axis load does not turn");
        assert_eq!(s.reading("wheel.FL.Fx", &rec, 0.01, None), None, "no angle, no reading");
    }

    #[test]
    fn declarations_that_cannot_be_are_named() {
        let acc = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Body);
        assert!(acc.problem("body.yaw_rate").unwrap().contains("an accelerometer measures body.ax"));
        assert!(SensorSpec { delay_ms: 500.0, ..acc.clone() }.problem("body.ay").unwrap().contains("delay_ms = 500"));
        assert!(spec(SensorKind::Accelerometer, [9.0, 0.0, 0.0], Frame::Body).problem("body.ay").unwrap().contains("position"));
        assert!(spec(SensorKind::Gyro, [0.4, 0.0, 0.0], Frame::Body).problem("body.yaw_rate").unwrap().contains("a gyro reads the same"));
        assert_eq!(acc.problem("body.ay"), None);
        let wft =
            SensorSpec { kind: SensorKind::WheelForceTransducer, position: [0.0; 3], frame: Frame::Rotating, estimate_gain: false, delay_ms: 0.0, angle: None };
        assert!(wft.problem("wheel.FL.Fz").unwrap().contains("needs the measured wheel angle"));
        assert!(wft.problem("wheel.XX.Fz").unwrap().contains("wheel-force transducer measures"));
        assert!(spec(SensorKind::Gyro, [0.0; 3], Frame::Rotating).problem("body.yaw_rate").unwrap().contains("only a wheel-force transducer rotates"));
        assert_eq!(SensorSpec { angle: Some("a".into()), ..wft }.problem("wheel.RR.Mx"), None);
    }
}
