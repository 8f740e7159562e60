//! `wheelload sweep`: a design of experiments over manoeuvres, vehicle parameters and manoeuvre keys.

use super::CliError;
use crate::sweep::{self, spec::Spec, Options};
use std::path::Path;

/// The documented example spec on the embedded default (`wheelload sweep --example`).
pub const EXAMPLE: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/sweeps/example.toml"));

pub struct Args<'a> {
    pub spec: &'a Path,
    pub out: &'a Path,
    pub workers: Option<usize>,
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
    let total = sweep::runs(&spec).len();
    let bar = if a.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(total as u64) };
    bar.set_style(indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} runs, {elapsed} elapsed, {eta} left  {msg}").expect("a valid template"));
    let outcome = sweep::run(&spec, a.out, &Options { workers, resume: a.resume }, &|row, done, _| {
        bar.set_position(done as u64);
        if row.status != "ok" {
            bar.println(format!("run {} ({}) failed: {}", row.run, row.maneuver, row.error));
        }
    })?;
    bar.finish_and_clear();
    let failed = outcome.rows.iter().filter(|r| r.status != "ok").count();
    println!(
        "{} runs ({} run now on {workers} worker{}, {} already done), {failed} failed: {}",
        outcome.rows.len(),
        outcome.ran,
        if workers == 1 { "" } else { "s" },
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
