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
//! - Either may lag (`delay_ms`, the acquisition's skew): the reading at t is the signal at t − τ.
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
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Frame {
    /// Fixed to the body, uncorrected.
    #[default]
    Body,
    /// Yaw-aligned and horizontal (ISO 8855 intermediate axes); an accelerometer so is gravity-compensated.
    Levelled,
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
}

/// The largest declared lag (ms) and offset (m) a vehicle sensor can have.
pub const MAX_DELAY_MS: f64 = 100.0;
pub const MAX_OFFSET_M: f64 = 5.0;

/// The axis a channel measures, 0 = x, 1 = y, 2 = z, for each kind.
fn axis(kind: SensorKind, channel: &str) -> Option<usize> {
    let names: [&str; 3] = match kind {
        SensorKind::Accelerometer => ["body.ax", "body.ay", "body.az"],
        SensorKind::Gyro => ["body.roll_rate", "body.pitch_rate", "body.yaw_rate"],
    };
    names.iter().position(|n| *n == channel)
}

impl SensorSpec {
    /// What is wrong with the declaration for `channel`, in words naming the field.
    pub fn problem(&self, channel: &str) -> Option<String> {
        if axis(self.kind, channel).is_none() {
            let what = match self.kind {
                SensorKind::Accelerometer => "an accelerometer measures body.ax, body.ay or body.az",
                SensorKind::Gyro => "a gyro measures body.roll_rate, body.pitch_rate or body.yaw_rate",
            };
            return Some(format!("kind: {what}, not {channel}"));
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
        };
        let frame = match (self.kind, self.frame) {
            (SensorKind::Accelerometer, Frame::Body) => "body-fixed, uncorrected (gravity's share from roll and pitch included)",
            (SensorKind::Accelerometer, Frame::Levelled) => "levelled and gravity-compensated",
            (SensorKind::Gyro, Frame::Body) => "body axes",
            (SensorKind::Gyro, Frame::Levelled) => "levelled (intermediate axes)",
        };
        let delay = if self.delay_ms != 0.0 { format!(", lagging by {} ms", self.delay_ms) } else { String::new() };
        format!("{channel}: {kind}, {frame}{delay}")
    }

    /// The sensor's reading of the model record `rec` (sampled at `dt`), on its time base; None when a channel
    /// the sensor needs is missing.
    pub fn reading(&self, channel: &str, rec: &Record, dt: f64) -> Option<Vec<f64>> {
        let k = axis(self.kind, channel)?;
        let ch = |n: &str| rec.channel(n);
        let (roll, pitch) = (ch("body.roll")?, ch("body.pitch")?);
        let w: Vec<Vector3<f64>> = zip3(ch("body.roll_rate")?, ch("body.pitch_rate")?, ch("body.yaw_rate")?);
        let levelled = |i: usize, v: Vector3<f64>| Rotation3::from_euler_angles(roll[i], pitch[i], 0.0) * v;
        let value: Vec<f64> = match self.kind {
            SensorKind::Gyro => (0..w.len()).map(|i| if self.frame == Frame::Levelled { levelled(i, w[i])[k] } else { w[i][k] }).collect(),
            SensorKind::Accelerometer => {
                let a = zip3(ch("body.ax")?, ch("body.ay")?, ch("body.az")?);
                let rate = |c: usize| crate::sim::rigs::rate(&w.iter().map(|v| v[c]).collect::<Vec<_>>(), dt);
                let w_dot = zip3(rate(0), rate(1), rate(2));
                let r = Vector3::from(self.position);
                (0..a.len())
                    .map(|i| {
                        let at_sensor = a[i] + w_dot[i].cross(&r) + w[i].cross(&w[i].cross(&r));
                        match self.frame {
                            Frame::Levelled => levelled(i, at_sensor)[k],
                            Frame::Body => {
                                let to_body = Rotation3::from_euler_angles(roll[i], pitch[i], 0.0).inverse();
                                (at_sensor - to_body * Vector3::new(0.0, 0.0, -G))[k]
                            }
                        }
                    })
                    .collect()
            }
        };
        Some(crate::analysis::sensors::delayed(&value, dt, self.delay_ms * 1e-3))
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
        SensorSpec { kind, position, frame, delay_ms: 0.0 }
    }

    #[test]
    fn a_body_fixed_accelerometer_reads_gravitys_share_of_the_roll_and_a_levelled_one_does_not() {
        let roll = 0.05;
        let rec = record(50, &[("body.roll", &|_| roll)]);
        let body = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Body).reading("body.ay", &rec, 0.01).unwrap();
        let levelled = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Levelled).reading("body.ay", &rec, 0.01).unwrap();
        let vertical = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Body).reading("body.az", &rec, 0.01).unwrap();
        assert!((body[10] - G * roll.sin()).abs() < 1e-12 && levelled[10].abs() < 1e-12, "{} {}", body[10], levelled[10]);
        assert!((vertical[10] - G * roll.cos()).abs() < 1e-12);
    }

    #[test]
    fn an_accelerometer_ahead_of_the_cg_reads_the_yaw_acceleration_and_the_centripetal_share() {
        // Yaw rate r(t) = 0.3 + 0.2 t: at x = 0.4 m ahead, a_y = ṙ x = 0.08 m/s², a_x = −r² x.
        let rec = record(100, &[("body.yaw_rate", &|t| 0.3 + 0.2 * t)]);
        let s = spec(SensorKind::Accelerometer, [0.4, 0.0, 0.0], Frame::Levelled);
        let (ax, ay) = (s.reading("body.ax", &rec, 0.01).unwrap(), s.reading("body.ay", &rec, 0.01).unwrap());
        let r: f64 = 0.3 + 0.2 * 0.5;
        assert!((ay[50] - 0.08).abs() < 1e-9 && (ax[50] + r * r * 0.4).abs() < 1e-9, "{} {}", ax[50], ay[50]);
        // A gyro lagging 20 ms reads the rate 20 ms earlier.
        let g = SensorSpec { delay_ms: 20.0, ..spec(SensorKind::Gyro, [0.0; 3], Frame::Body) };
        assert!((g.reading("body.yaw_rate", &rec, 0.01).unwrap()[50] - (0.3 + 0.2 * 0.48)).abs() < 1e-9);
    }

    #[test]
    fn declarations_that_cannot_be_are_named() {
        let acc = spec(SensorKind::Accelerometer, [0.0; 3], Frame::Body);
        assert!(acc.problem("body.yaw_rate").unwrap().contains("an accelerometer measures body.ax"));
        assert!(SensorSpec { delay_ms: 500.0, ..acc.clone() }.problem("body.ay").unwrap().contains("delay_ms = 500"));
        assert!(spec(SensorKind::Accelerometer, [9.0, 0.0, 0.0], Frame::Body).problem("body.ay").unwrap().contains("position"));
        assert!(spec(SensorKind::Gyro, [0.4, 0.0, 0.0], Frame::Body).problem("body.yaw_rate").unwrap().contains("a gyro reads the same"));
        assert_eq!(acc.problem("body.ay"), None);
    }
}
