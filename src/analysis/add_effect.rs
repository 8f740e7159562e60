//! `fit EXPERIMENT --add EFFECT [--free KEY ...]`: refit an experiment with an effect of the catalogue
//! added (or, without `--add`, only the base parameters and the freed keys: `fit_free`) — the base parameters (bench: spring rate, damper scale; vehicle: yaw inertia, steer gain, as
//! `diagnose` re-tunes them), the effect's
//! amplitude and any further parameters by key, by the bounded Levenberg–Marquardt of `analysis::fit` with
//! standard deviations from the final Jacobian — and give the error before and after and the updated vehicle.
//! The slow sensor drift is a nuisance estimated with the parameters (`analysis::drift`); the refit runs from the
//! re-tuned and from the vehicle file's base values (for a dry friction or lash also from the best point of a
//! ±10 % scan of each base parameter about them) and keeps the lowest error; `fit_staged` separates static from
//! dynamic parameters (`analysis::staging`).

use crate::analysis::candidates::{added_effect_keys, library, typical_amplitude};
use crate::analysis::drift;
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::Experiment;
use crate::analysis::fit::{fit, FitResult, FreeParam};
use crate::analysis::keys::free_by_key;
use crate::analysis::metrics::rms;
use crate::analysis::problem::problem;
use crate::analysis::shape_scan::{self, Shape};
use crate::analysis::staging;
use crate::model::vehicle::Vehicle;
use serde::Serialize;

/// The outcome of a refit with an added effect.
#[derive(Debug, Clone, Serialize)]
pub struct AddedFit {
    /// The effect added ("" for a refit of freed parameters only, `fit_free`).
    pub effect: String,
    pub names: Vec<String>,
    pub values: Vec<f64>,
    pub std_dev: Vec<f64>,
    /// NRMSE (RMS over the measured range) of the vehicle as given, after re-tuning the base parameters
    /// without the effect, and with the effect added.
    pub nrmse_given: f64,
    pub nrmse_retuned: f64,
    pub nrmse_after: f64,
    pub termination: String,
    /// `--staged`: the keys fitted first on the quasi-static samples (their share of the record), the others
    /// after on the whole record; empty for a one-stage fit.
    pub static_keys: Vec<String>,
    pub quasi_static_share: f64,
    /// The effect's formulation switches as the refit chose them (`analysis::shape_scan`: each formulation is
    /// refitted, the lowest error kept), by whole key.
    pub formulation: Vec<(String, f64)>,
    #[serde(skip)]
    pub vehicle: Vehicle,
    /// The model before (re-tuned, no effect) and after (with the effect), for reports: the bench force (N), or
    /// the vehicle's compared channels scaled by their ranges and stacked.
    #[serde(skip)]
    pub model_before: Vec<f64>,
    #[serde(skip)]
    pub model_after: Vec<f64>,
}

pub fn fit_with_effect(exp: &Experiment, effect: &str, free_keys: &[String]) -> Result<AddedFit, AnalysisError> {
    refit(exp, Some(effect), free_keys)
}

/// `fit EXPERIMENT --free KEY ...` without `--add`: the base parameters and the given keys refitted, no effect
/// added; the effects the experiment's vehicle has stay on (e.g. the carcass, to identify its stiffnesses and
/// damping on a tyre rig).
pub fn fit_free(exp: &Experiment, free_keys: &[String]) -> Result<AddedFit, AnalysisError> {
    if free_keys.is_empty() {
        return Err(format!("{}: fit: name the parameters to identify with --free KEY (or add an effect with --add EFFECT)", exp.file.display()).into());
    }
    refit(exp, None, free_keys)
}

/// `fit EXPERIMENT --staged`: as `fit_with_effect` / `fit_free`, but the static parameters first on the
/// record's quasi-static part, then the dynamic ones on the whole record with the static ones held
/// (`analysis::staging`).
pub fn fit_staged(exp: &Experiment, effect: Option<&str>, free_keys: &[String]) -> Result<AddedFit, AnalysisError> {
    if effect.is_none() && free_keys.is_empty() {
        return Err(format!("{}: fit: name the parameters to identify with --free KEY (or add an effect with --add EFFECT)", exp.file.display()).into());
    }
    refit_with(exp, effect, free_keys, true)
}

fn refit(exp: &Experiment, effect: Option<&str>, free_keys: &[String]) -> Result<AddedFit, AnalysisError> {
    refit_with(exp, effect, free_keys, false)
}

fn refit_with(exp: &Experiment, effect: Option<&str>, free_keys: &[String], staged: bool) -> Result<AddedFit, AnalysisError> {
    let f = exp.file.display();
    let off: Vec<&str> = effect.into_iter().collect();
    let s = problem(exp, &off)?;
    let y = s.measured();
    let base = s.base();
    // The slow sensor drift of each channel is estimated with the parameters (`analysis::drift`, as `diagnose`
    // does): a drifting sensor must not bias them. The NRMSE figures are of the raw residual.
    let start: Vec<f64> = base.iter().map(|p| p.start).collect();
    let choose_degree = s.drift_max_degree() > drift::DRIFT_DEGREE;
    let added_shape: Vec<Vec<f64>> =
        effect.filter(|_| choose_degree).and_then(|e| s.response(&start, Some((e, typical_amplitude(e))), &[])).into_iter().collect();
    let drift = drift::nuisance(y, &|x: &[f64]| s.response(x, None, &[]), base, s.segments(), s.drift_max_degree(), &added_shape)
        .ok_or_else(|| format!("{f}: the vehicle as given does not run"))?;
    let resid = |m: &[f64]| -> Vec<f64> { drift.remove(&y.iter().zip(m).map(|(a, b)| a - b).collect::<Vec<_>>()) };
    let nb = base.len();
    let theta_given: Vec<f64> = base.iter().map(|p| p.start).collect();
    let given = s.response(&theta_given, None, &[]).ok_or_else(|| format!("{f}: the vehicle as given does not run"))?;
    let retune = fit(base, &mut |x: &[f64]| s.response(x, None, &[]).map(|m| resid(&m))).map_err(|e| format!("{f}: re-tune: {e}"))?;
    let before = s.response(&retune.values, None, &[]).ok_or_else(|| format!("{f}: re-tuned model failed"))?;

    let mut free = base.to_vec();
    for (p, v) in free.iter_mut().zip(&retune.values) {
        p.start = p.inside(*v);
    }
    let candidate = match effect {
        None => None,
        Some(effect) => {
            let candidates = library(exp.spec.rig);
            let lib = candidates.iter().find(|l| l.name == effect).copied().ok_or_else(|| {
                let names: Vec<&str> = candidates.iter().map(|l| l.name).collect();
                format!("--add {effect}: not identifiable on this rig; its effects: {}", names.join(", "))
            })?;
            // Unsigned effects start at their documented default amplitude (1 for the scales, the typical width for
            // freeplay), signed ones at zero.
            let start = lib.start(if lib.signed { 0.0 } else { typical_amplitude(effect) });
            free.push(FreeParam::new(lib.descriptor.amplitude_key(), start, lib.min, lib.max));
            Some(lib)
        }
    };
    // With an effect added, those an earlier round added re-tune too (`candidates::added_effect_keys`).
    let mut free_keys = free_keys.to_vec();
    if let Some(effect) = effect {
        for k in added_effect_keys(s.base_vehicle(), exp.spec.rig) {
            if !free_keys.contains(&k) && k != format!("effects.{effect}.amplitude") {
                free_keys.push(k);
            }
        }
    }
    let n_fixed = free.len();
    for k in &free_keys {
        free.push(free_by_key(s.base_vehicle(), k)?);
    }
    // The effect's scanned shape keys (`analysis::shape_scan`, as `diagnose` scans them): every formulation is
    // refitted, with the continuous keys freed from the scan's best value unless `--free` names them.
    let axes = match candidate {
        Some(l) => shape_scan::axes(s.base_vehicle(), l.descriptor)?.into_iter().filter(|a| !free_keys.contains(&a.key)).collect(),
        None => Vec::new(),
    };
    let formulations: Vec<Shape> = match effect.filter(|_| !axes.is_empty()) {
        None => vec![Shape::new()],
        Some(e) => {
            let r0 = resid(&before);
            let amplitude = free[nb].start;
            shape_scan::variants(&axes, &mut |shape: &[(String, f64)]| {
                let yj = s.response(&retune.values, Some((e, amplitude)), shape)?;
                let d = drift.remove(&yj.iter().zip(&before).map(|(a, b)| a - b).collect::<Vec<_>>());
                let (c, d2) = (d.iter().zip(&r0).map(|(a, b)| a * b).sum::<f64>(), d.iter().map(|a| a * a).sum::<f64>());
                (d2 > 0.0).then(|| if c > 0.0 || candidate.is_some_and(|l| l.signed) { c * c / d2 } else { 0.0 })
            })
            .into_iter()
            .map(|v| v.shape)
            .collect()
        }
    };
    let what = effect.map_or("the freed parameters".to_string(), |e| format!("{e} added"));
    let added = |x: &[f64]| effect.map(|e| (e, x[nb]));
    let mut best: Option<(FitResult, Vec<String>, f64, Shape)> = None;
    for scanned in &formulations {
        let n_shape = free.len();
        let mut free = free.clone();
        free.extend(shape_scan::free(&axes, scanned));
        // The vehicle's keys beyond the base parameters and the amplitude: the freed ones, then the scanned shape.
        let extra = |x: &[f64]| -> Vec<(String, f64)> {
            let mut e: Vec<(String, f64)> = free_keys.iter().cloned().zip(x[n_fixed..n_shape].iter().copied()).collect();
            e.extend(shape_scan::with_freed(&axes, scanned, &x[n_shape..]));
            e
        };
        // Two starts for the base parameters: where the re-tune left them and where the vehicle file has them. The
        // re-tune bent them to mimic the missing effect (a softer torsion bar for a lash), and for an effect as far
        // from linear as a freeplay the refit from there can stop in a local minimum; the lower error wins (one
        // start when they coincide).
        let mut from_given = free.clone();
        for (p, v) in from_given.iter_mut().zip(&theta_given) {
            p.start = p.inside(*v);
        }
        let full = |x: &[f64]| s.response(&x[..nb], added(x), &extra(x));
        let run = |start: &[FreeParam]| -> Result<(FitResult, Vec<String>, f64), AnalysisError> {
            if staged {
                Ok(fit_in_stages(exp, start, &full, &resid, s.segments()).map_err(|e| format!("{f}: staged refit with {what}: {e}"))?)
            } else {
                let r = fit(start, &mut |x: &[f64]| full(x).map(|m| resid(&m))).map_err(|e| format!("{f}: refit with {what}: {e}"))?;
                Ok((r, Vec::new(), 0.0))
            }
        };
        let mut starts = vec![free.clone()];
        if from_given.iter().zip(&free).any(|(a, b)| a.start != b.start) {
            starts.push(from_given.clone());
        }
        // Dry friction sticks and slips, a lash opens and closes: on a slow sweep the stick-slip cycle's timing
        // follows the compliance in series with the friction (the torsion bar on the steering rig), and a few per
        // cent off it the misplaced cycles make the error a plateau. Measured on the steering rig with rack
        // friction: flat at 2.4x the floor for the torsion bar 2–5 % soft, halving within 2 % of the truth, where
        // the LM from the vehicle file's values sees no slope and stops in a far minimum (rack damping 3x its truth).
        if candidate.is_some_and(|l| l.stick_slip()) {
            starts.extend(scanned_start(&from_given, nb, &|x: &[f64]| full(x).map(|m| rms(&resid(&m)))));
        }
        for start in &starts {
            let (r, keys, share) = run(start)?;
            if best.as_ref().is_none_or(|b| r.rms_after < b.0.rms_after) {
                let shape = extra(&r.values);
                best = Some((r, keys, share, shape));
            }
        }
    }
    let (r, static_keys, quasi_static_share, extra) = best.expect("at least one start");
    let formulation = extra.iter().filter(|(k, _)| axes.iter().any(|a| a.key == *k && a.refit.is_none())).cloned().collect();
    let after = s.response(&r.values[..nb], added(&r.values), &extra).ok_or_else(|| format!("{f}: refit model failed"))?;
    let vehicle = s.vehicle(&r.values[..nb], added(&r.values), &extra)?;
    Ok(AddedFit {
        effect: effect.unwrap_or_default().to_string(),
        names: r.names.clone(),
        values: r.values.clone(),
        std_dev: r.std_dev.clone(),
        nrmse_given: s.score(&given),
        nrmse_retuned: s.score(&before),
        nrmse_after: s.score(&after),
        termination: r.termination.clone(),
        static_keys,
        quasi_static_share,
        formulation,
        vehicle,
        model_before: before,
        model_after: after,
    })
}

/// Relative offsets of the start scan: ±10 % (a vehicle file within a few per cent of the truth) in 2 % steps,
/// finer than the plateaus' basins.
const SCAN_OFFSETS: [f64; 10] = [-0.10, -0.08, -0.06, -0.04, -0.02, 0.02, 0.04, 0.06, 0.08, 0.10];

/// A further start for a stick-slip effect: each of the first `nb` (base) parameters scanned alone over
/// `SCAN_OFFSETS` about `start` (the others held), the lowest error kept; None when no scanned point beats the
/// start. One simulation per point (10 per base parameter).
fn scanned_start(start: &[FreeParam], nb: usize, rms: &dyn Fn(&[f64]) -> Option<f64>) -> Option<Vec<FreeParam>> {
    let x0: Vec<f64> = start.iter().map(|p| p.start).collect();
    let mut best = (rms(&x0)?, x0.clone());
    for i in 0..nb {
        for off in SCAN_OFFSETS {
            let mut x = x0.clone();
            x[i] = start[i].inside(x0[i] * (1.0 + off));
            if let Some(e) = rms(&x).filter(|e| *e < best.0) {
                best = (e, x);
            }
        }
    }
    (best.1 != x0).then(|| start.iter().zip(&best.1).map(|(p, x)| FreeParam { start: *x, ..p.clone() }).collect())
}

/// The two stages of `fit_staged`: the static parameters on the quasi-static samples (the others at their
/// starts), then the dynamic ones on every sample (the static ones held). Returns the combined result (σ of each
/// parameter from its own stage), the static keys and the quasi-static share of the record.
fn fit_in_stages(
    exp: &Experiment,
    free: &[FreeParam],
    model: &dyn Fn(&[f64]) -> Option<Vec<f64>>,
    resid: &dyn Fn(&[f64]) -> Vec<f64>,
    segments: usize,
) -> Result<(FitResult, Vec<String>, f64), AnalysisError> {
    let inputs: Vec<Vec<f64>> = exp.spec.drive.iter().filter_map(|d| exp.meas.channel(d)).collect();
    let mask = staging::quasi_static_mask(&inputs);
    let share = mask.iter().filter(|q| **q).count() as f64 / mask.len().max(1) as f64;
    if !(0.05..=0.95).contains(&share) {
        return Err(format!("the record has {:.0} % quasi-static samples (inputs' acceleration below 20 % of its peak for runs of 2 % of the record); a staged fit needs both parts", 100.0 * share).into());
    }
    let start: Vec<f64> = free.iter().map(|p| p.start).collect();
    let y0 = model(&start).ok_or("the start does not run")?;
    let jac = crate::analysis::fit::forward_jacobian(model, &start, free, &y0).ok_or("the sensitivities at the start do not run")?;
    if jac.first().is_some_and(|c| c.len() != mask.len() * segments.max(1)) {
        return Err("the compared channels and the drive channels have different lengths".into());
    }
    let is_static: Vec<bool> = jac.iter().map(|c| staging::is_static(c.as_slice(), &mask)).collect();
    let n_t = mask.len();
    // One stage over the parameters `which`, the others fixed at `at`, on the samples `keep`.
    let stage = |which: &[usize], at: &[f64], keep: &dyn Fn(usize) -> bool| -> Result<Option<FitResult>, AnalysisError> {
        if which.is_empty() {
            return Ok(None);
        }
        let sub: Vec<FreeParam> = which.iter().map(|&i| FreeParam { start: free[i].inside(at[i]), ..free[i].clone() }).collect();
        let r = fit(&sub, &mut |x: &[f64]| {
            let mut full = at.to_vec();
            for (k, &i) in which.iter().enumerate() {
                full[i] = x[k];
            }
            model(&full).map(|m| resid(&m).into_iter().enumerate().filter(|(k, _)| keep(*k)).map(|(_, v)| v).collect())
        })?;
        Ok(Some(r))
    };
    let statics: Vec<usize> = (0..free.len()).filter(|&i| is_static[i]).collect();
    let dynamics: Vec<usize> = (0..free.len()).filter(|&i| !is_static[i]).collect();
    let mut values = start.clone();
    let mut std_dev = vec![f64::NAN; free.len()];
    let mut termination = Vec::new();
    for (which, keep) in [(&statics, &(|k: usize| mask[k % n_t]) as &dyn Fn(usize) -> bool), (&dynamics, &|_| true)] {
        if let Some(r) = stage(which, &values, keep)? {
            for (k, &i) in which.iter().enumerate() {
                values[i] = r.values[k];
                std_dev[i] = r.std_dev[k];
            }
            termination.push(r.termination);
        }
    }
    let r_all = resid(&model(&values).ok_or("the staged result does not run")?);
    let result = FitResult {
        names: free.iter().map(|p| p.name.clone()).collect(),
        values,
        std_dev,
        rms_before: rms(&resid(&y0)),
        rms_after: rms(&r_all),
        termination: termination.join("; then "),
        ..FitResult::default()
    };
    Ok((result, statics.iter().map(|&i| free[i].name.clone()).collect(), share))
}

/// Plain-text report.
pub fn report(a: &AddedFit) -> String {
    let with = if a.effect.is_empty() { "the freed parameters".to_string() } else { a.effect.clone() };
    let mut s = if a.effect.is_empty() { "refit of the base and the freed parameters:\n".to_string() } else { format!("refit with {} added:\n", a.effect) };
    for ((n, v), sd) in a.names.iter().zip(&a.values).zip(&a.std_dev) {
        let stage = if a.static_keys.is_empty() {
            ""
        } else if a.static_keys.contains(n) {
            "  (static)"
        } else {
            "  (dynamic)"
        };
        // σ is infinite where the record does not move the compared channels with the parameter at all (the
        // tyre's own vertical damping once the ring carcass carries the load): say so rather than "± inf".
        let sd = if sd.is_finite() { format!("± {sd:.3e}") } else { "(no sensitivity: not identified by this record)".to_string() };
        s.push_str(&format!("  {n:<40} {v:>14.6} {sd}{stage}\n"));
    }
    for (k, v) in &a.formulation {
        s.push_str(&format!("  {k:<40} {v:>14} (formulation: the lower error of each refitted)\n"));
    }
    // The fit's notes after the LM's own reason (of each stage, "…; then …"): parameters that ended on a bound,
    // rank deficiency, parameters without effect.
    let notes: Vec<&str> = a.termination.split("; ").skip(1).filter(|n| !n.starts_with("then ")).collect();
    if !notes.is_empty() {
        s.push_str(&format!("notes: {}\n", notes.join("; ")));
    }
    if !a.static_keys.is_empty() {
        s.push_str(&format!(
            "staged: static parameters on the quasi-static {:.0} % of the record, then the dynamic ones on all of it\n",
            100.0 * a.quasi_static_share
        ));
    }
    s.push_str(&format!(
        "NRMSE: vehicle as given {:.4}, base parameters re-tuned {:.4}, with {} {:.4} ({:.1}x lower)\n",
        a.nrmse_given,
        a.nrmse_retuned,
        with,
        a.nrmse_after,
        a.nrmse_retuned / a.nrmse_after.max(1e-12)
    ));
    s
}
