//! `wheelload simulate`: one manoeuvre, every output channel streamed to CSV, the manoeuvre's metrics to the
//! terminal (and JSON).

use super::CliError;
use crate::output;
use crate::sim::error::SimError;
use crate::sim::maneuver;
use crate::sim::metrics::sink::MetricsSink;
use crate::sim::record::RecordError;
use crate::sim::record_sink::{CsvStream, Tee};
use crate::sim::run::{self, RunOptions};
use std::path::Path;

pub struct Args<'a> {
    pub vehicle: Option<&'a Path>,
    pub maneuver: &'a str,
    pub set: &'a [String],
    pub out: &'a Path,
    pub json: Option<&'a Path>,
    pub sample_rate: Option<f64>,
    pub progress: bool,
}

pub fn run(a: &Args) -> Result<(), CliError> {
    if let Some(r) = a.sample_rate {
        if !(r.is_finite() && r > 0.0) {
            return Err(format!("--sample-rate {r}: must be a positive number of samples per second").into());
        }
    }
    let vehicle = super::load_vehicle(a.vehicle, a.set)?;
    let (m, base) = maneuver::load(a.maneuver)?;
    let t0 = std::time::Instant::now();
    for note in crate::cli::tire_notes(&vehicle)? {
        eprintln!("note: {}: {note}", vehicle.tire_source);
    }
    // Streamed: the samples go to the staged CSV as they are produced and only the metrics' running state stays
    // in memory, so a long run's memory does not grow with its duration.
    let named = |cause: std::io::Error| CliError::from(RecordError::Io { path: a.out.to_path_buf(), cause });
    let mut out = output::Staged::create(a.out).map_err(named)?;
    let mut metrics = MetricsSink::new(m.metrics_spec());
    let mut csv = CsvStream::new(out.file());
    let opt = RunOptions { sample_rate: a.sample_rate, progress: a.progress };
    let run = run::run_into(&vehicle, &m, &base, &opt, &mut Tee(&mut csv, &mut metrics)).and_then(|s| csv.finish().map(|_| s).map_err(SimError::Output));
    let summary = run.map_err(|e| match e {
        SimError::Output(cause) => named(cause),
        e => e.into(),
    })?;
    for note in &summary.notes {
        eprintln!("note: {note}");
    }
    let wall = t0.elapsed().as_secs_f64();
    // Samples fall on integration steps: say so when that is not the rate asked for.
    let requested = a.sample_rate.unwrap_or_else(|| m.sample_rate());
    let actual = 1.0 / summary.sample_interval;
    if (actual / requested - 1.0).abs() > 1e-6 {
        eprintln!("note: recording at {actual:.4} Hz, the nearest whole number of integration steps to the {requested} Hz asked for");
    }
    // The driver samples on integration steps too.
    let (h, period) = (summary.step, summary.driver_period);
    if (period / m.driver_sample_time - 1.0).abs() > 1e-6 {
        eprintln!(
            "note: the driver samples every {:.4} ms, the nearest whole number of {:.4} ms steps to its driver_sample_time of {:.4} ms",
            1e3 * period,
            1e3 * h,
            1e3 * m.driver_sample_time
        );
    }
    let metrics = metrics.finish(&summary.info)?;
    out.commit().map_err(named)?;
    if let Some(j) = a.json {
        metrics.write_json(j)?;
    }
    println!(
        "{}: {:.1} s simulated in {:.2} s ({:.0}x real time), {} channels -> {}",
        m.name,
        m.duration,
        wall,
        m.duration / wall.max(1e-9),
        summary.channels,
        a.out.display()
    );
    print!("{metrics}");
    Ok(())
}
