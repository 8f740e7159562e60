//! Design-of-experiment and durability sweeps (`wheelload sweep`, docs/sweep.md): a spec names manoeuvres, a
//! vehicle and factors by key; the design gives the points; every point runs on every manoeuvre with the native
//! engine, on threads of this process or on a Dask cluster's workers; each finished run is kept at once, and the
//! table of all of them (CSV and Parquet) and the summary page are written in run order, so the same spec gives
//! the same table whatever the number of workers, where they ran, or their order.

pub mod case;
pub mod dask;
pub mod design;
pub mod error;
pub mod factor;
pub mod parquet;
pub mod sobol;
pub mod spec;
pub mod summary;
pub mod table;

use case::{Row, RunId};
use error::SweepError;
use factor::Level;
use spec::Spec;
use std::collections::HashSet;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

pub struct Options<'a> {
    pub engine: Engine<'a>,
    /// Continue the sweep already in the output directory: its finished runs are kept, the rest run.
    pub resume: bool,
}

/// Where the runs run.
pub enum Engine<'a> {
    /// Threads of this process, at least 1.
    Local { workers: usize },
    /// A `dask.distributed` cluster; the workers read the spec at `spec` (absolute) and the files it names.
    Dask { cluster: dask::Cluster<'a>, spec: &'a Path },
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

/// Runs what is not finished yet in `out`, `progress` told of every run as it ends, and writes `out/runs.csv`,
/// `out/runs.parquet` and `out/summary.html`.
pub fn run(spec: &Spec, out: &Path, opt: &Options, progress: &(dyn Fn(&Row, usize, usize) + Sync)) -> Result<Outcome, SweepError> {
    if matches!(opt.engine, Engine::Dask { .. }) && spec.metrics.histories {
        return Err(SweepError::spec(&spec.file, "metrics.histories: the time histories are written by local runs only (run without --dask)"));
    }
    let fresh = prepare(spec, out, opt.resume)?;
    let all = runs(spec);
    let finished: Vec<Row> =
        table::finished_runs(out).into_iter().filter(|r| all.get(r.run).is_some_and(|(id, _)| spec.maneuvers[id.maneuver].name == r.maneuver)).collect();
    let pending: Vec<&(RunId, Vec<Level>)> = all.iter().filter(|(id, _)| finished.binary_search_by_key(&id.index, |r| r.run).is_err()).collect();
    if spec.metrics.histories {
        std::fs::create_dir_all(out.join("histories")).map_err(|cause| SweepError::Io { path: out.join("histories"), cause })?;
    }
    let rows: Mutex<(Vec<Row>, HashSet<usize>)> = Mutex::new((Vec::with_capacity(pending.len()), HashSet::new()));
    // Kept at once, told, and counted once (a run a cluster reports twice is kept the first time).
    let keep = |row: Row| -> Result<(), SweepError> {
        let mut guard = rows.lock().unwrap_or_else(|p| p.into_inner());
        let (done, seen) = &mut *guard;
        if !seen.insert(row.run) {
            return Ok(());
        }
        table::save_run(out, &row)?;
        done.push(row);
        progress(done.last().expect("just pushed"), finished.len() + done.len(), all.len());
        Ok(())
    };
    let engine = match &opt.engine {
        Engine::Local { workers } => run_local(spec, out, &pending, *workers, &keep),
        Engine::Dask { cluster, spec: at } => {
            let indices: Vec<usize> = pending.iter().map(|(id, _)| id.index).collect();
            dask::run(cluster, at, &indices, &mut |row| keep(complete(row, &all, spec)))
        }
    };
    let (ran, seen) = rows.into_inner().unwrap_or_else(|p| p.into_inner());
    if let Err(e) = engine {
        // An engine that could not start (no Python with Dask, no scheduler there) leaves no sweep behind.
        if ran.is_empty() {
            unprepare(out, fresh);
        }
        return Err(e);
    }
    if let Some((id, _)) = pending.iter().find(|(id, _)| !seen.contains(&id.index)) {
        return Err(SweepError::Dir { dir: out.to_path_buf(), msg: format!("run {} was not reported by the engine: --resume runs what is missing", id.index) });
    }
    let (n_ran, resumed) = (ran.len(), finished.len());
    let mut rows: Vec<Row> = finished.into_iter().chain(ran).collect();
    rows.sort_by_key(|r| r.run);
    let keys: Vec<String> = spec.factors.iter().map(|f| f.key.clone()).collect();
    table::write_csv(&out.join("runs.csv"), &keys, &rows)?;
    parquet::write(&out.join("runs.parquet"), &keys, &rows)?;
    let page = summary::page(spec, &rows).map_err(|e| SweepError::Dir { dir: out.to_path_buf(), msg: format!("summary page: {e}") })?;
    crate::output::write_with(&out.join("summary.html"), |f| std::io::Write::write_all(f, page.as_bytes()))
        .map_err(|cause| SweepError::Io { path: out.join("summary.html"), cause })?;
    Ok(Outcome { rows, ran: n_ran, resumed })
}

/// Runs `pending` on `workers` threads of this process, each row to `keep` as it ends.
fn run_local(
    spec: &Spec,
    out: &Path,
    pending: &[&(RunId, Vec<Level>)],
    workers: usize,
    keep: &(dyn Fn(Row) -> Result<(), SweepError> + Sync),
) -> Result<(), SweepError> {
    let next = AtomicUsize::new(0);
    let failure: Mutex<Option<SweepError>> = Mutex::new(None);
    std::thread::scope(|s| {
        for _ in 0..workers.max(1).min(pending.len().max(1)) {
            s.spawn(|| loop {
                let k = next.fetch_add(1, Ordering::Relaxed);
                let Some((id, values)) = pending.get(k) else { break };
                let history = spec.metrics.histories.then(|| out.join("histories").join(format!("run-{:06}.csv", id.index)));
                if let Err(e) = keep(case::run(spec, *id, values, history.as_deref())) {
                    failure.lock().unwrap_or_else(|p| p.into_inner()).get_or_insert(e);
                }
            });
        }
    });
    failure.into_inner().unwrap_or_else(|p| p.into_inner()).map_or(Ok(()), Err)
}

/// A row the cluster could not run, with the run's manoeuvre and values from the design.
fn complete(mut row: Row, all: &[(RunId, Vec<Level>)], spec: &Spec) -> Row {
    if let Some((id, values)) = all.get(row.run).filter(|_| row.maneuver.is_empty()) {
        row.point = id.point;
        row.maneuver = spec.maneuvers[id.maneuver].name.clone();
        row.values = values.iter().map(case::json_of).collect();
    }
    row
}

/// The row of run `index` of `all` (the sweep's `runs`) alone, as a cluster worker's task: nothing written.
pub fn one_run(spec: &Spec, all: &[(RunId, Vec<Level>)], index: usize) -> Result<Row, SweepError> {
    let (id, values) =
        all.get(index).ok_or_else(|| SweepError::spec(&spec.file, format!("--worker-run {index}: the sweep has runs 0 to {}", all.len().saturating_sub(1))))?;
    Ok(case::run(spec, *id, values, None))
}

/// The output directory for `spec`: new or empty (the spec is copied in), or, with `resume`, holding this spec's
/// sweep already. Returns how a fresh sweep found it (None when resumed).
fn prepare(spec: &Spec, out: &Path, resume: bool) -> Result<Option<Fresh>, SweepError> {
    let dir_error = |msg: String| SweepError::Dir { dir: out.to_path_buf(), msg };
    let copy = out.join("spec.toml");
    let mut fresh = None;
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
        fresh = Some(if out.exists() { Fresh::EmptyDirectory } else { Fresh::NewDirectory });
        std::fs::create_dir_all(out.join("runs")).map_err(|cause| SweepError::Io { path: out.join("runs"), cause })?;
        table::persist(&copy, |f| std::io::Write::write_all(f, spec.text.as_bytes()))?;
    }
    std::fs::create_dir_all(out.join("runs")).map_err(|cause| SweepError::Io { path: out.join("runs"), cause })?;
    Ok(fresh)
}

/// What a fresh sweep's output directory was before it.
#[derive(Clone, Copy)]
enum Fresh {
    NewDirectory,
    EmptyDirectory,
}

/// Removes what `prepare` made of a fresh sweep's directory.
fn unprepare(out: &Path, fresh: Option<Fresh>) {
    match fresh {
        Some(Fresh::NewDirectory) => {
            let _ = std::fs::remove_dir_all(out);
        }
        Some(Fresh::EmptyDirectory) => {
            let _ = std::fs::remove_file(out.join("spec.toml"));
            let _ = std::fs::remove_dir_all(out.join("runs"));
            let _ = std::fs::remove_dir_all(out.join("histories"));
        }
        None => {}
    }
}
