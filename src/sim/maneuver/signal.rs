//! Open-loop input signals of time: step (linear ramp), triangular pulse, sine burst, and linearly interpolated
//! tables (inline or from a CSV with a `time` column). Used for the ISO 7401 step (clause 10) and pulse (clause 13)
//! inputs and for replaying measured driver inputs. Units are those of the field they drive (rad or Nm).
//! Tables hold their first value before the first time and their last value after the last time.
use std::path::Path;

use super::builtin::read_input;
use super::error::ManeuverError;
use crate::sim::record::parse_csv;

/// y(t) by linear interpolation in a strictly increasing time table.
#[derive(Clone, Debug)]
pub struct Table1 {
    t: Vec<f64>,
    y: Vec<f64>,
}

impl Table1 {
    /// `t` strictly increasing, same length as `y`, at least one point (checked by the caller).
    pub fn new(t: Vec<f64>, y: Vec<f64>) -> Table1 {
        Table1 { t, y }
    }

    pub fn eval(&self, t: f64) -> f64 {
        let n = self.t.len();
        if t <= self.t[0] {
            return self.y[0];
        }
        if t >= self.t[n - 1] {
            return self.y[n - 1];
        }
        let k = self.t.partition_point(|&x| x <= t); // t[k-1] <= t < t[k]
        let (t0, t1) = (self.t[k - 1], self.t[k]);
        self.y[k - 1] + (self.y[k] - self.y[k - 1]) * (t - t0) / (t1 - t0)
    }

    /// Read columns `time` and `cols` of a CSV (path relative to `base_dir`); a missing optional column gives None.
    pub fn from_csv(base_dir: &Path, file: &str, cols: &[(&str, bool)]) -> Result<Vec<Option<Table1>>, ManeuverError> {
        let (text, shown) = read_input(base_dir, file)?;
        let rec = parse_csv(&text, Path::new(&shown))?;
        if rec.len() < 2 || rec.time.windows(2).any(|w| w[1].is_nan() || w[1] <= w[0]) {
            return Err(ManeuverError::invalid(&shown, "time", "needs >= 2 strictly increasing values"));
        }
        let mut out = Vec::new();
        for (name, required) in cols {
            match rec.channel(name) {
                Some(y) => out.push(Some(Table1::new(rec.time.clone(), y))),
                None if *required => return Err(ManeuverError::invalid(&shown, name, format!("no such column (have: {})", rec.names.join(", ")))),
                None => out.push(None),
            }
        }
        Ok(out)
    }
}

/// An open-loop signal of time.
#[derive(Clone, Debug)]
pub enum Signal {
    Zero,
    Step { value: f64, t_start: f64, rise_time: f64 },
    Pulse { amplitude: f64, t_start: f64, width: f64 },
    Sine { amplitude: f64, frequency: f64, t_start: f64, t_end: f64 },
    Table(Table1),
}

impl Signal {
    pub fn eval(&self, t: f64) -> f64 {
        match self {
            Signal::Zero => 0.0,
            Signal::Step { value, t_start, rise_time } => {
                if t <= *t_start {
                    0.0
                } else if t >= t_start + rise_time {
                    *value
                } else {
                    value * (t - t_start) / rise_time
                }
            }
            Signal::Pulse { amplitude, t_start, width } => {
                let u = (t - t_start) / width;
                if (0.0..=1.0).contains(&u) {
                    amplitude * (1.0 - (2.0 * u - 1.0).abs())
                } else {
                    0.0
                }
            }
            Signal::Sine { amplitude, frequency, t_start, t_end } => {
                if t >= *t_start && t <= *t_end {
                    amplitude * (2.0 * std::f64::consts::PI * frequency * (t - t_start)).sin()
                } else {
                    0.0
                }
            }
            Signal::Table(tab) => tab.eval(t),
        }
    }
}
