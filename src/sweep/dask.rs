//! Runs on a `dask.distributed` cluster: the embedded driver (`dask_driver.py`) is started with the Python that
//! has Dask, gets the runs to do, submits one task per run (the native binary shipped to the workers, each task
//! `wheelload sweep SPEC --worker-run N`), and prints each finished run's row as one JSON line; the rows are kept
//! here as they come, as the local engine keeps them. Dask reschedules the tasks of a worker that dies
//! (`retries`); a run's row is kept once whatever a retry does.

use super::case::Row;
use super::error::SweepError;
use std::io::{BufRead, Write};
use std::path::Path;
use std::process::{Command, Stdio};

const DRIVER: &str = include_str!("dask_driver.py");

/// Retries of a task whose worker fails (Dask's `retries`).
const RETRIES: u32 = 3;

pub struct Cluster<'a> {
    /// The scheduler's address (`tcp://host:8786`).
    pub address: &'a str,
    /// The Python with `dask.distributed`.
    pub python: &'a str,
}

/// Runs `runs` of the spec at `spec` (an absolute path the workers can read) on the cluster; `on_row` gets every
/// row as it arrives.
pub fn run(cluster: &Cluster, spec: &Path, runs: &[usize], on_row: &mut dyn FnMut(Row) -> Result<(), SweepError>) -> Result<(), SweepError> {
    let fail = |msg: String| SweepError::Cluster { address: cluster.address.to_string(), msg };
    let binary = std::env::current_exe().map_err(|e| fail(format!("cannot locate this program to ship it: {e}")))?;
    let config = serde_json::json!({
        "address": cluster.address,
        "binary": binary.display().to_string(),
        "spec": spec.display().to_string(),
        "runs": runs,
        "retries": RETRIES,
    });
    let mut child = Command::new(cluster.python)
        .args(["-c", DRIVER])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| fail(format!("cannot start {} (the Python with dask.distributed; --python names another): {e}", cluster.python)))?;
    child.stdin.take().expect("piped").write_all(config.to_string().as_bytes()).map_err(|e| fail(format!("cannot hand the runs to the driver: {e}")))?;
    let stderr = child.stderr.take().expect("piped");
    // Read the driver's messages beside its rows, so neither pipe fills.
    let messages = std::thread::spawn(move || std::io::read_to_string(stderr).unwrap_or_default());
    let mut outcome = Ok(());
    for line in std::io::BufReader::new(child.stdout.take().expect("piped")).lines() {
        let line = line.map_err(|e| fail(format!("reading the driver: {e}")))?;
        if line.trim().is_empty() || outcome.is_err() {
            continue;
        }
        outcome = parse(&line).map_err(&fail).and_then(&mut *on_row);
    }
    let status = child.wait().map_err(|e| fail(e.to_string()))?;
    let messages = messages.join().unwrap_or_default();
    if !status.success() {
        let last = messages.lines().rev().find(|l| !l.trim().is_empty()).unwrap_or("no message");
        return Err(fail(format!("the Dask driver failed ({status}): {last}")));
    }
    outcome
}

/// A row, or a failed row for a run the cluster could not do.
fn parse(line: &str) -> Result<Row, String> {
    #[derive(serde::Deserialize)]
    struct ClusterError {
        cluster_error: String,
        run: usize,
    }
    if let Ok(e) = serde_json::from_str::<ClusterError>(line) {
        return Ok(Row {
            run: e.run,
            point: 0,
            maneuver: String::new(),
            values: Vec::new(),
            status: "failed".into(),
            error: format!("on the cluster: {}", e.cluster_error),
            metrics: Vec::new(),
        });
    }
    serde_json::from_str::<Row>(line).map_err(|e| format!("the driver printed what is not a run ({e}): {line}"))
}
