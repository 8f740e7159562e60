//! The metrics of a run computed while it runs ([`MetricsSink`], a `RecordSink`): the `bump` metric in one pass
//! with no samples kept; the others keep only the channels they read, a handful of a run's hundreds.
use super::bump::{self, BumpStats};
use super::{compute_spec, Metrics, MetricsError, MetricsSpec};
use crate::sim::maneuver::VehicleInfo;
use crate::sim::record::Record;
use crate::sim::record_sink::RecordSink;
use std::io;

pub struct MetricsSink {
    spec: MetricsSpec,
    /// The columns of the run's channels the metric reads (in the order of `bump::CORNERS` for `bump`).
    columns: Vec<usize>,
    /// A bump metric's running state; a channel it needs and the run lacks.
    bump: Option<Result<BumpStats, MetricsError>>,
    /// The channels read, for the other metrics.
    kept: Record,
    row: Vec<f64>,
}

impl MetricsSink {
    pub fn new(spec: MetricsSpec) -> MetricsSink {
        MetricsSink { spec, columns: Vec::new(), bump: None, kept: Record::default(), row: Vec::new() }
    }

    /// The metrics of the samples received.
    pub fn finish(self, info: &VehicleInfo) -> Result<Metrics, MetricsError> {
        match self.bump {
            Some(stats) => stats?.finish(),
            None => compute_spec(&self.kept, &self.spec, info),
        }
    }
}

impl RecordSink for MetricsSink {
    fn start(&mut self, names: &[&str], units: &[&str]) -> io::Result<()> {
        let at = |c: &str| names.iter().position(|n| *n == c);
        if let MetricsSpec::Bump { static_window } = self.spec {
            let found: Result<Vec<usize>, MetricsError> =
                bump::channels().into_iter().map(|c| at(&c).ok_or(MetricsError::MissingChannel { kind: "bump", channel: c })).collect();
            self.bump = Some(found.map(|columns| {
                self.columns = columns;
                BumpStats::new(static_window)
            }));
            return Ok(());
        }
        self.columns = self.spec.channels().iter().filter_map(|c| at(c)).collect();
        let kept: Vec<&str> = self.columns.iter().map(|&j| names[j]).collect();
        let kept_units: Vec<&str> = self.columns.iter().map(|&j| units.get(j).copied().unwrap_or("")).collect();
        self.kept = Record::new(&kept, &kept_units);
        Ok(())
    }

    fn push(&mut self, t: f64, values: &[f64]) -> io::Result<()> {
        match &mut self.bump {
            Some(Ok(stats)) => {
                let fz: [f64; 4] = std::array::from_fn(|i| values[self.columns[i]]);
                stats.push(t, &fz);
            }
            Some(Err(_)) => {}
            None => {
                self.row.clear();
                self.row.extend(self.columns.iter().map(|&j| values[j]));
                self.kept.push(t, &self.row);
            }
        }
        Ok(())
    }
}
