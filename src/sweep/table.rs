//! Where a sweep keeps its runs: each finished run as `DIR/runs/run-N.json` the moment it ends (so an
//! interrupted sweep resumes where it stopped), and the table of all of them, one row per run in run order,
//! as `DIR/runs.csv`.

use super::case::Row;
use super::error::SweepError;
use std::io::Write;
use std::path::{Path, PathBuf};

pub fn run_file(dir: &Path, run: usize) -> PathBuf {
    dir.join("runs").join(format!("run-{run:06}.json"))
}

/// Writes `path` through a temporary file and a rename, outside the command's output transaction: a finished
/// run stays finished whatever happens to the rest of the sweep.
pub fn persist(path: &Path, write: impl FnOnce(&mut std::fs::File) -> std::io::Result<()>) -> Result<(), SweepError> {
    let io = |cause| SweepError::Io { path: path.to_path_buf(), cause };
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    let result = std::fs::File::create(&tmp).and_then(|mut f| write(&mut f).and_then(|_| f.sync_all())).and_then(|_| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}

pub fn save_run(dir: &Path, row: &Row) -> Result<(), SweepError> {
    let text = serde_json::to_string(row).expect("plain data");
    persist(&run_file(dir, row.run), |f| f.write_all(text.as_bytes()))
}

/// The runs already finished in `dir` (a file that does not read as a run is run again).
pub fn finished_runs(dir: &Path) -> Vec<Row> {
    let Ok(entries) = std::fs::read_dir(dir.join("runs")) else { return Vec::new() };
    let mut rows: Vec<Row> = entries
        .filter_map(Result::ok)
        .filter(|e| e.file_name().to_string_lossy().ends_with(".json"))
        .filter_map(|e| std::fs::read_to_string(e.path()).ok())
        .filter_map(|t| serde_json::from_str::<Row>(&t).ok())
        .collect();
    rows.sort_by_key(|r| r.run);
    rows.dedup_by_key(|r| r.run);
    rows
}

/// The metric columns of `rows`: every name, in the order the rows first give them.
pub fn metric_columns<'a>(rows: impl IntoIterator<Item = &'a Row>) -> Vec<String> {
    let mut cols: Vec<String> = Vec::new();
    for r in rows {
        for (name, _) in &r.metrics {
            if !cols.contains(name) {
                cols.push(name.clone());
            }
        }
    }
    cols
}

/// The CSV table: run, point, manoeuvre, each factor by its key, status, error, then the metrics (empty where a
/// run has none).
pub fn write_csv(path: &Path, factors: &[String], rows: &[Row]) -> Result<(), SweepError> {
    let cols = metric_columns(rows);
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| SweepError::Io { path: path.to_path_buf(), cause: std::io::Error::other(e) };
    let header: Vec<&str> = ["run", "point", "maneuver"]
        .into_iter()
        .chain(factors.iter().map(String::as_str))
        .chain(["status", "error"])
        .chain(cols.iter().map(String::as_str))
        .collect();
    w.write_record(&header).map_err(io)?;
    for r in rows {
        let mut rec = vec![r.run.to_string(), r.point.to_string(), r.maneuver.clone()];
        rec.extend(r.values.iter().map(|v| v.as_str().map(str::to_string).unwrap_or_else(|| v.to_string())));
        rec.extend([r.status.clone(), r.error.clone()]);
        rec.extend(cols.iter().map(|c| r.metrics.iter().find(|(n, _)| n == c).and_then(|(_, v)| *v).map(|v| v.to_string()).unwrap_or_default()));
        w.write_record(&rec).map_err(io)?;
    }
    let bytes = w.into_inner().map_err(|e| SweepError::Io { path: path.to_path_buf(), cause: std::io::Error::other(e.to_string()) })?;
    crate::output::write_with(path, |f| f.write_all(&bytes)).map_err(|cause| SweepError::Io { path: path.to_path_buf(), cause })
}
