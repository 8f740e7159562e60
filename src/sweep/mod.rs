//! Design-of-experiment and durability sweeps (`wheelload sweep`, docs/sweep.md): a spec names manoeuvres, a
//! vehicle and factors by key; the design gives the points; every point runs on every manoeuvre with the native
//! engine, on as many threads as asked; each finished run is kept at once, and the table of all of them is
//! written in run order, so the same spec gives the same table whatever the number of workers or their order.

pub mod case;
pub mod design;
pub mod error;
pub mod factor;
pub mod spec;
pub mod table;

use case::{Row, RunId};
use error::SweepError;
use factor::Level;
use spec::Spec;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

pub struct Options {
    /// Threads running at once (at least 1).
    pub workers: usize,
    /// Continue the sweep already in the output directory: its finished runs are kept, the rest run.
    pub resume: bool,
}

pub struct Outcome {
    /// Every run, in run order.
    pub rows: Vec<Row>,
    /// Runs done by this call, and runs found finished in the directory.
    pub ran: usize,
    pub resumed: usize,
}

/// Every run of the sweep, in run order: each design point on each manoeuvre.
pub fn runs(spec: &Spec) -> Vec<(RunId, Vec<Level>)> {
    let points = design::points(&spec.design, &spec.factors);
    let nm = spec.maneuvers.len();
    points.into_iter().enumerate().flat_map(|(p, values)| (0..nm).map(move |m| (RunId { index: p * nm + m, point: p, maneuver: m }, values.clone()))).collect()
}

/// Runs what is not finished yet in `out`, `progress` told of every run as it ends, and writes `out/runs.csv`.
pub fn run(spec: &Spec, out: &Path, opt: &Options, progress: &(dyn Fn(&Row, usize, usize) + Sync)) -> Result<Outcome, SweepError> {
    prepare(spec, out, opt.resume)?;
    let all = runs(spec);
    let finished: Vec<Row> =
        table::finished_runs(out).into_iter().filter(|r| all.get(r.run).is_some_and(|(id, _)| spec.maneuvers[id.maneuver].name == r.maneuver)).collect();
    let pending: Vec<&(RunId, Vec<Level>)> = all.iter().filter(|(id, _)| finished.binary_search_by_key(&id.index, |r| r.run).is_err()).collect();
    if spec.metrics.histories {
        std::fs::create_dir_all(out.join("histories")).map_err(|cause| SweepError::Io { path: out.join("histories"), cause })?;
    }
    let next = AtomicUsize::new(0);
    let rows = Mutex::new(Vec::with_capacity(pending.len()));
    let failure: Mutex<Option<SweepError>> = Mutex::new(None);
    let workers = opt.workers.max(1).min(pending.len().max(1));
    std::thread::scope(|s| {
        for _ in 0..workers {
            s.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some((id, values)) = pending.get(k) else { break };
                let history = spec.metrics.histories.then(|| out.join("histories").join(format!("run-{:06}.csv", id.index)));
                let row = case::run(spec, *id, values, history.as_deref());
                if let Err(e) = table::save_run(out, &row) {
                    failure.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(e);
                }
                let mut done = rows.lock().unwrap_or_else(|p| p.into_inner());
                done.push(row);
                progress(done.last().expect("just pushed"), finished.len() + done.len(), all.len());
            });
        }
    });
    if let Some(e) = failure.into_inner().unwrap_or_else(|p| p.into_inner()) {
        return Err(e);
    }
    let ran = rows.into_inner().unwrap_or_else(|p| p.into_inner());
    let (n_ran, resumed) = (ran.len(), finished.len());
    let mut rows: Vec<Row> = finished.into_iter().chain(ran).collect();
    rows.sort_by_key(|r| r.run);
    let keys: Vec<String> = spec.factors.iter().map(|f| f.key.clone()).collect();
    table::write_csv(&out.join("runs.csv"), &keys, &rows)?;
    Ok(Outcome { rows, ran: n_ran, resumed })
}

/// The output directory for `spec`: new or empty (the spec is copied in), or, with `resume`, holding this spec's
/// sweep already.
fn prepare(spec: &Spec, out: &Path, resume: bool) -> Result<(), SweepError> {
    let dir_error = |msg: String| SweepError::Dir { dir: out.to_path_buf(), msg };
    let copy = out.join("spec.toml");
    if copy.is_file() {
        let text = std::fs::read_to_string(&copy).map_err(|cause| SweepError::Io { path: copy.clone(), cause })?;
        if text != spec.text {
            return Err(dir_error("holds the sweep of another spec (its spec.toml differs): name another directory".into()));
        }
        if !resume {
            return Err(dir_error("holds this sweep already: --resume continues it, or name another directory".into()));
        }
    } else {
        if out.read_dir().is_ok_and(|mut d| d.next().is_some()) {
            return Err(dir_error("is not empty and holds no sweep (no spec.toml): name a new or empty directory".into()));
        }
        std::fs::create_dir_all(out.join("runs")).map_err(|cause| SweepError::Io { path: out.join("runs"), cause })?;
        table::persist(&copy, |f| std::io::Write::write_all(f, spec.text.as_bytes()))?;
    }
    std::fs::create_dir_all(out.join("runs")).map_err(|cause| SweepError::Io { path: out.join("runs"), cause })
}
