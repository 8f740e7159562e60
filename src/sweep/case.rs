//! One run of a sweep: a design point on one manoeuvre, and the row it gives: its factor values, status, and per
//! wheel-centre load channel the peak, the RMS about the mean and the rainflow pseudo-damage, with the
//! manoeuvre's standard metrics. A run that fails (a parameter set the model refuses, a divergence, a panic) is
//! a row with its error, never the end of the sweep.

use super::factor::{apply_to_maneuver, Level, Target};
use super::spec::Spec;
use crate::analysis::{rainflow, study};
use crate::sim::run::{run_with_info, RunOptions};
use serde::{Deserialize, Serialize};
use std::path::Path;

/// A run's place in the sweep: `index` = `point` × manoeuvres + the manoeuvre's index.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunId {
    pub index: usize,
    pub point: usize,
    pub maneuver: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub run: usize,
    pub point: usize,
    pub maneuver: String,
    /// The factors' values, in the spec's factor order.
    pub values: Vec<serde_json::Value>,
    /// "ok" or "failed".
    pub status: String,
    pub error: String,
    /// (column, value) in a fixed order per manoeuvre; None where the value is not a number (a metric the
    /// record does not define).
    pub metrics: Vec<(String, Option<f64>)>,
}

/// Runs `id` with the factor values `values`; its time history goes to `history` when given.
pub fn run(spec: &Spec, id: RunId, values: &[Level], history: Option<&Path>) -> Row {
    let sm = &spec.maneuvers[id.maneuver];
    let row = |status: &str, error: String, metrics| Row {
        run: id.index,
        point: id.point,
        maneuver: sm.name.clone(),
        values: values.iter().map(json_of).collect(),
        status: status.into(),
        error,
        metrics,
    };
    // A panic is a failed run like any other (an unforeseen parameter combination must not end the sweep).
    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| run_inner(spec, id, values, history)));
    match outcome {
        Ok(Ok(metrics)) => row("ok", String::new(), metrics),
        Ok(Err(e)) => row("failed", e, Vec::new()),
        Err(panic) => {
            let msg = panic.downcast_ref::<String>().cloned().or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default();
            row("failed", format!("the run panicked: {msg}"), Vec::new())
        }
    }
}

fn run_inner(spec: &Spec, id: RunId, values: &[Level], history: Option<&Path>) -> Result<Vec<(String, Option<f64>)>, String> {
    let sm = &spec.maneuvers[id.maneuver];
    let mut vehicle = spec.vehicle.clone();
    let mut on_vehicle = Vec::new();
    let mut on_maneuver = Vec::new();
    for (f, v) in spec.factors.iter().zip(values) {
        match &f.target {
            Target::Vehicle => on_vehicle.push(format!("{}={v}", f.key)),
            Target::Maneuver(path) => on_maneuver.push((path.as_slice(), v)),
        }
    }
    vehicle.set_all(&on_vehicle).map_err(|e| e.to_string())?;
    let maneuver = if on_maneuver.is_empty() { sm.maneuver.clone() } else { apply_to_maneuver(&sm.table, &sm.name, &on_maneuver)? };
    let out = run_with_info(&vehicle, &maneuver, &sm.base, &RunOptions { sample_rate: None, progress: false }).map_err(|e| e.to_string())?;
    let rec = &out.record;
    let mut metrics = Vec::new();
    for ch in study::wheel_load_channels(rec) {
        let x = rec.channel(&ch).ok_or_else(|| format!("no channel {ch}"))?;
        let (peak, rms) = study::peak_and_rms(&x);
        metrics.push((format!("{ch}.peak"), peak));
        metrics.push((format!("{ch}.rms"), rms));
        metrics.push((format!("{ch}.damage"), rainflow::pseudo_damage(&x, spec.metrics.basquin)));
    }
    let standard = crate::sim::metrics::compute(&maneuver, rec, &out.info).map_err(|e| e.to_string())?;
    metrics.extend(standard.values.into_iter().map(|m| (format!("{}.{}", standard.kind, m.name), m.value)));
    if let Some(path) = history {
        super::table::persist(path, |f| rec.write_csv_into(f)).map_err(|e| e.to_string())?;
    }
    Ok(metrics.into_iter().map(|(n, v)| (n, v.is_finite().then_some(v))).collect())
}

pub fn json_of(l: &Level) -> serde_json::Value {
    match l {
        Level::Number(x) => serde_json::json!(x),
        Level::Text(s) => serde_json::json!(s),
    }
}
