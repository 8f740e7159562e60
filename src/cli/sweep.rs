//! `wheelload sweep`: a design of experiments over manoeuvres, vehicle parameters and manoeuvre keys.

use super::CliError;
use crate::sweep::{self, dask::Cluster, spec::Spec, Engine, Options};
use std::path::Path;

/// The documented example spec on the embedded default (`wheelload sweep --example`).
pub const EXAMPLE: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/sweeps/example.toml"));

pub struct Args<'a> {
    pub spec: &'a Path,
    pub out: &'a Path,
    pub workers: Option<usize>,
    /// A dask.distributed scheduler's address, and the Python with Dask.
    pub dask: Option<&'a str>,
    pub python: &'a str,
    pub resume: bool,
    pub json: Option<&'a Path>,
    pub quiet: bool,
}

pub fn run(a: &Args) -> Result<(), CliError> {
    let spec = Spec::load(a.spec)?;
    let workers = match a.workers {
        Some(0) => return Err("--workers 0: give at least one".to_string().into()),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    // The workers of a cluster read the spec where this process does.
    let at = std::fs::canonicalize(a.spec).map_err(CliError::file(a.spec))?;
    let engine = match a.dask {
        Some(address) => Engine::Dask { cluster: Cluster { address, python: a.python }, spec: &at },
        None => Engine::Local { workers },
    };
    let on = match a.dask {
        Some(address) => format!("on the Dask cluster at {address}"),
        None => format!("on {workers} worker{}", if workers == 1 { "" } else { "s" }),
    };
    let total = sweep::runs(&spec).len();
    let progress = crate::progress::Counter::start("runs", total, !a.quiet);
    let failed = std::sync::atomic::AtomicUsize::new(0);
    let outcome = sweep::run(&spec, a.out, &Options { engine, resume: a.resume }, &|row, done, _| {
        if row.status != "ok" {
            failed.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            progress.println(&format!("run {} ({}) failed: {}", row.run, row.maneuver, row.error));
        }
        progress.set(done, failed.load(std::sync::atomic::Ordering::Relaxed));
    })?;
    drop(progress);
    let failed = outcome.rows.iter().filter(|r| r.status != "ok").count();
    println!(
        "{} runs ({} ran now {on}, {} already done), {failed} failed: {}",
        outcome.rows.len(),
        outcome.ran,
        outcome.resumed,
        a.out.join("runs.csv").display()
    );
    if let Some(j) = a.json {
        let text = serde_json::to_string_pretty(&serde_json::json!({
            "spec": a.spec.display().to_string(),
            "factors": spec.factors.iter().map(|f| f.key.clone()).collect::<Vec<_>>(),
            "runs": outcome.rows,
        }))?;
        crate::sim::record::write_atomic(j, text.as_bytes())?;
    }
    Ok(())
}

/// `--worker-run N,M,...`: those runs of the spec alone, each row as a JSON line on stdout (a cluster worker's
/// task).
pub fn worker_run(spec: &Path, runs: &str) -> Result<(), CliError> {
    let spec = Spec::load(spec)?;
    let indices: Vec<usize> =
        runs.split(',').map(|r| r.trim().parse().map_err(|_| format!("--worker-run {runs}: not a list of run numbers"))).collect::<Result<_, _>>()?;
    let all = sweep::runs(&spec);
    for index in indices {
        println!("{}", serde_json::to_string(&sweep::one_run(&spec, &all, index)?)?);
    }
    Ok(())
}
