//! The `bump` metric, computed as the samples arrive (one pass, memory independent of the record's length):
//! per wheel the static load (mean over the static window, else over the record), max, min, their ratios to
//! static, and the dynamic load coefficient std(Fz)/static (population standard deviation, Welford's update).
use super::{Metrics, MetricsError};
use crate::sim::record::Record;

const K: &str = "bump";
pub const CORNERS: [&str; 4] = ["FL", "FR", "RL", "RR"];

/// The channels the metric reads.
pub fn channels() -> [String; 4] {
    CORNERS.map(|c| format!("wheel.{c}.Fz"))
}

/// Running sums of one wheel's load.
#[derive(Clone, Copy)]
struct Wheel {
    n: f64,
    mean: f64,
    m2: f64,
    max: f64,
    min: f64,
    static_sum: f64,
}

/// The metric's state between samples.
pub struct BumpStats {
    window: Option<[f64; 2]>,
    wheels: [Wheel; 4],
    static_n: usize,
}

impl BumpStats {
    pub fn new(window: Option<[f64; 2]>) -> BumpStats {
        let w = Wheel { n: 0.0, mean: 0.0, m2: 0.0, max: f64::NEG_INFINITY, min: f64::INFINITY, static_sum: 0.0 };
        BumpStats { window, wheels: [w; 4], static_n: 0 }
    }

    /// The metric of a whole record.
    pub fn of(rec: &Record, window: Option<[f64; 2]>) -> Result<Metrics, MetricsError> {
        let columns = channels().map(|c| rec.index(&c).ok_or(MetricsError::MissingChannel { kind: K, channel: c }));
        let mut s = BumpStats::new(window);
        let mut fz = [0.0; 4];
        let columns: Vec<usize> = columns.into_iter().collect::<Result<_, _>>()?;
        for (t, row) in rec.time.iter().zip(&rec.rows) {
            for (f, &j) in fz.iter_mut().zip(&columns) {
                *f = row[j];
            }
            s.push(*t, &fz);
        }
        s.finish()
    }

    /// One sample of the four loads (FL, FR, RL, RR) at `t`.
    pub fn push(&mut self, t: f64, fz: &[f64; 4]) {
        let in_window = self.window.is_none_or(|[a, b]| t >= a && t <= b);
        self.static_n += usize::from(in_window);
        for (w, &f) in self.wheels.iter_mut().zip(fz) {
            w.n += 1.0;
            let d = f - w.mean;
            w.mean += d / w.n;
            w.m2 += d * (f - w.mean);
            w.max = w.max.max(f);
            w.min = w.min.min(f);
            if in_window {
                w.static_sum += f;
            }
        }
    }

    pub fn finish(&self) -> Result<Metrics, MetricsError> {
        if self.static_n == 0 {
            return Err(MetricsError::Invalid { kind: K, msg: "no samples in the static window".into() });
        }
        let mut m = Metrics::new(K);
        for (c, w) in CORNERS.iter().zip(&self.wheels) {
            let st = w.static_sum / self.static_n as f64;
            let sd = (w.m2 / w.n).sqrt();
            m.add(format!("{c}.Fz_static"), st, "N");
            m.add(format!("{c}.Fz_max"), w.max, "N");
            m.add(format!("{c}.Fz_min"), w.min, "N");
            m.add(format!("{c}.peak_ratio"), w.max / st, "-");
            m.add(format!("{c}.min_ratio"), w.min / st, "-");
            m.add(format!("{c}.dynamic_load_coefficient"), sd / st, "-");
        }
        Ok(m)
    }
}
