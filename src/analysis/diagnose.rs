//! Which physical effect is missing? Orthogonalised Sensitivity Ranking (OSR) for the experiments of every rig (docs/diagnosis.md §0–§2; the problems in `analysis::problem`).
//!
//! Algorithm (docs/diagnosis.md §1, "Recommended algorithm"):
//! 1. Baseline θ0 = spring rate `axle.<front|rear>.spring.rate` of the corner's axle and a scale on every
//!    force of its damper table `axle.<..>.damper.force[*]` (as `bench_fit` does), re-tuned by the bounded LM of
//!    `analysis::fit` on the record. Residual r = y_meas − ŷ(θ0) (bench force, N).
//! 2. Baseline Jacobian J0 = ∂ŷ/∂θ by forward differences; Q = orth(J0) (thin QR, nalgebra).
//! 3. Candidates j (library of named bench effects, each off in the baseline): strut_friction (amplitude scales
//!    the LuGre force, δ = 0.2), damper_asymmetry (Δc in N s/m, δ = 100), bump_stop (scale on the stop forces,
//!    δ = 0.2), top_mount (scale on the mount's compliance, δ = 0.2). One simulation each: s_j = (ŷ(θ0, α_j = δ_j) − ŷ(θ0))/δ_j; s̃_j = s_j − Q(Qᵀs_j);
//!    κ_j = ‖s̃_j‖/‖s_j‖; ERR_j = (s̃_jᵀr)²/(‖s̃_j‖²‖r‖²); one-step amplitude α̂_j = s̃_jᵀr/‖s̃_j‖².
//! 4. Guards: (a) sign: friction and stop amplitudes must be ≥ 0 (rejected otherwise); Δc may be either sign
//!    (said in the flags); (b) κ < 0.1: "not identifiable with this data (indistinguishable from re-tuning the
//!    base parameters)", as is a candidate the record does not excite at all; (c) collinearity:
//!    |cos(s̃_i, s̃_k)| > 0.9 with ERRs within 20 % of each other flags "ambiguous with k" and names the separating
//!    excitation;
//!    (d) noise: LM_j = N_eff·ERR_j > χ²₁(0.999) = 10.8 with N_eff = N/(1 + 2Σρ(τ)) of the residual less the
//!    candidate's one-step share (r − α̂_j s̃_j: colour from the missing effect itself is not noise), the sum of
//!    the residual autocorrelation over the first lags until it drops below 0.05. A candidate below it is
//!    absent or unseeable: it is "not identifiable with this data" when at its typical amplitude (the
//!    catalogue's default) its orthogonalised response s̃ would score N_eff‖s̃‖²/(‖s̃‖² + Nσ̂²) ≤ 10.8 too, σ̂²
//!    the sensor noise from the residual's first differences (one more simulation). Whiteness: Ljung–Box Q(20)
//!    of the residual against χ²₂₀(0.99) = 37.6.
//! 5. Verdict: once a candidate passes every guard, each screened candidate (physical sign, excited, κ ≥ 0.1,
//!    above the noise; a dry friction or lash below it too, as the one-step LM test may understate an effect
//!    whose response is not smooth in its amplitude) is
//!    refitted by LM on (θ, α_j) from α̂_j, reporting α ± σ (σ̂²(JᵀJ)⁻¹, white-noise assumption), NRMSE
//!    before/after and ΔBIC = N ln(SSE1/SSE0) + Δp ln N (Δp = 1); the refitted candidates rank by ΔBIC, the
//!    lowest wins; a runner-up that also pays for itself and whose ΔBIC is within 10 of the winner's, counted
//!    with the effective samples of the winner's residual, is its look-alike (flagged on both, named in the
//!    verdict: the record cannot tell them apart). If no candidate passes, or the best is not confirmed
//!    (ΔBIC ≥ −10 or the held-out check of step 6 fails; its flags say which): "no missing effect found" when the residual is white and
//!    uncorrelated with the input (step 6), else "residual not white / correlated with the input but unexplained".
//!
//! Every residual above has the slow sensor drift of each channel removed (slow shapes of the degree the record
//! chooses per channel, less what the base parameters span at their start; `analysis::drift`), estimated with the base
//! parameters in every fit, and Q spans the drift basis too: a record the model explains but whose sensors
//! wandered still reads as white, the drift does not bias the re-tune, and a candidate gets no credit for it.
//! The NRMSE figures are of the raw residual (drift included), as `compare` and `fit` give them. The drift is
//! removed only on channels whose own signal the drift shapes do not mimic (`DriftBasis::for_record`; a step
//! steer's channels keep it, or a missing effect's slow error would go with it); the noise tests (whiteness,
//! N_eff, input cross-correlation) remove the slow shapes on every channel. Limit: a slow model error nothing
//! in the library explains then reads as noise, not as "residual not white".
//!
//! 6. Held-out check: the baseline and the winner are refitted without every fourth of 40 blocks of each
//!    channel; the winner is confirmed only when it lowers the SSE on those blocks (`holdout_ratio` < 1).
//!    Input cross-correlation: N r̂ᵀR̂⁺r̂/σ̂² of the baseline residual with the input over lags 0..20 (Ljung §16.6,
//!    `input_correlation`) against χ²_d at 1 − 0.01/channels; "no missing effect found" needs it inside and the
//!    residual white.
//!
//! Limits: one greedy step per call (a second round runs on the vehicle with the first effect added: candidates
//! are the effects the vehicle lacks, and the amplitudes earlier rounds added re-tune with the base parameters);
//! no anti-alias filter or transient drop (step 1 of §1); only the shape keys a descriptor lists under `scan`
//! are scanned before scoring (`analysis::shape_scan`: a bump stop's clearance, a blow-off's knee, a top mount's
//! formulation; the best of M tries against the threshold at 1 − α/M, the refit freeing the continuous keys and
//! refitting each formulation); a LuGre pre-sliding length stays at its vehicle value; σ and LM assume white
//! noise (N_eff corrects LM only).
//!
//! References: Chen, Billings & Luo, Int. J. Control 50(5) 1989 (ERR/FROLS); Ljung, *System Identification*,
//! 2nd ed. 1999, §16.6 (residual whiteness, Ljung–Box); score/LM test = N·R² of the residual on the
//! orthogonalised sensitivity; Kennedy & O'Hagan, JRSS-B 63 (2001) and Brynjarsdóttir & O'Hagan, Inverse
//! Problems 30 (2014) for why the discrepancy must be parametric and named.
use crate::analysis::candidates::{added_effect_keys, separating, typical_amplitude, CandidateEffect};
use crate::analysis::differentiate::Differentiator;
use crate::analysis::drift;
use crate::analysis::error::AnalysisError;
use crate::analysis::experiment::Experiment;
use crate::analysis::fit::{fit, FreeParam};
use crate::analysis::free_curve::{self, CurveFit, FreeCurve};
use crate::analysis::keys::free_by_key;
use crate::analysis::problem::problem;
use crate::analysis::residual_tests::{self, ResidualTests};
use crate::analysis::sensors::{ChannelDelay, ChannelGain};
use crate::analysis::shape_scan::{self, Shape, ShapeAxis};
use crate::analysis::unexplained::{self, Unexplained};
use nalgebra::DMatrix;
use serde::Serialize;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// χ²₁(0.999): threshold of the LM (score) test.
pub const LM_THRESHOLD: f64 = 10.8;
/// χ²₂₀(0.99): threshold of the Ljung–Box Q(20) whiteness test.
pub const LB_THRESHOLD: f64 = 37.6;
/// Ljung–Box lags.
pub const LB_LAGS: usize = 20;

/// One ranked candidate.
#[derive(Debug, Clone, Serialize)]
pub struct Candidate {
    pub name: String,
    /// Share of the residual energy explained after the base parameters re-tune, in [0, 1].
    pub err: f64,
    /// One-step Gauss–Newton amplitude α̂ (units of `effects.<name>.amplitude`).
    pub amplitude: f64,
    /// Its standard deviation, σ̂/‖s̃‖ with the sensor noise σ̂ (first differences of the residual) and the
    /// residual's colour (×√(N/N_eff)); NaN where the record does not excite the candidate.
    pub amplitude_std: f64,
    /// ‖s̃‖/‖s‖: what re-tuning the base parameters cannot absorb.
    pub kappa: f64,
    /// Score statistic N_eff·ERR.
    pub lm: f64,
    /// Guard outcomes ("rejected: ..." makes it ineligible).
    pub flags: Vec<String>,
    /// The scanned shape parameters at the values the scores above were taken at (`analysis::shape_scan`;
    /// σ NaN: a scan gives none).
    pub shape: Vec<BaseValue>,
}

/// LM refit of the winner.
#[derive(Debug, Clone, Serialize)]
pub struct Refit {
    pub name: String,
    pub amplitude: f64,
    pub std_dev: f64,
    pub nrmse_before: f64,
    pub nrmse_after: f64,
    pub delta_bic: f64,
    /// SSE on the held-out samples with the effect, over the baseline's, both fitted without those samples.
    pub holdout_ratio: f64,
    /// The base parameters as this refit left them.
    pub base: Vec<BaseValue>,
    /// The effect's scanned shape parameters: those the refit freed with their σ, the formulation choices as the
    /// scan picked them (σ NaN).
    pub shape: Vec<BaseValue>,
    /// Refitted candidates the record cannot tell from this one: their fit is worse by less than the evidence
    /// threshold, 10, in ΔBIC counted with the effective samples of this refit's residual.
    pub look_alikes: Vec<String>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Diagnosis {
    pub candidates: Vec<Candidate>,
    pub winner: Option<Refit>,
    pub verdict: String,
    /// Ljung–Box Q(20) of the baseline residual.
    pub whiteness_q: f64,
    /// Input cross-correlation statistic of the baseline residual and its threshold (see `input_correlation`).
    pub input_q: f64,
    pub input_threshold: f64,
    pub input_dof: usize,
    /// Candidates this record cannot reveal: not excited, absorbed by the re-tune, or (scoring below the
    /// noise) so small at their typical amplitude that they would stay below it too.
    pub not_identifiable: Vec<String>,
    /// The base parameters as the baseline re-tune left them: (name, value, σ).
    pub baseline: Vec<BaseValue>,
    /// The measurement chain as the record shows it: delays, the drives' differentiation, the drift.
    pub sensors: Sensors,
    /// What the catalogue leaves: the best candidate's share, the error against the floor and where the rest
    /// lives (`analysis::unexplained`); None when a confirmed candidate brings the error within the floor or the
    /// residual is noise.
    pub unexplained: Option<Unexplained>,
    /// Per compared channel, the baseline residual's autocorrelation and its cross-correlation with the drive,
    /// with their 99 % bands (`analysis::residual_tests`).
    pub residual_tests: Vec<ResidualTests>,
    /// The base table freed point by point (`analysis::free_curve`), weighed against the best effect or the
    /// baseline; `preferred`: the verdict is the curve's, no effect is named.
    pub free_curve: Option<CurveFit>,
}

/// A re-tuned base parameter.
#[derive(Debug, Clone, Serialize)]
pub struct BaseValue {
    pub name: String,
    pub value: f64,
    /// NaN: a value held (a formulation choice); infinite: a freed shape parameter that ended on its scan's
    /// bound, which the record does not fix (null in the JSON).
    pub std_dev: f64,
}

/// Sensor nuisances estimated with the baseline (`analysis::sensors`, `analysis::drift`,
/// `analysis::differentiate`).
#[derive(Debug, Clone, Default, Serialize)]
pub struct Sensors {
    /// Delays of the compared channels, from the winner's refit when there is one (a missing effect's lag would
    /// otherwise be read as a delay), else from the baseline.
    pub delays: Vec<ChannelDelay>,
    /// Gain errors of the channels whose sensors declare them uncertain, taken as the delays are.
    pub gains: Vec<ChannelGain>,
    pub drives: Vec<Differentiator>,
    /// Degree of the drift shapes the record chose (`drift::describe`).
    pub drift_degree: usize,
    /// The sensors the experiment declares, as the comparison modelled them (`analysis::vehicle_sensors`).
    pub declared: Vec<String>,
    /// What the estimates above assume that the record does not fix (`delay_caveats`).
    pub caveats: Vec<String>,
}

/// When the named effect has shape keys that trade with a channel's delay (`Screening::trades_with_delay`), held at
/// the vehicle's values: the delays were estimated with them so held.
fn delay_caveats(winner: Option<&str>, delays: &[ChannelDelay], v: &crate::model::vehicle::Vehicle) -> Vec<String> {
    let Some(d) = winner.and_then(crate::model::effects::descriptor).filter(|_| !delays.is_empty()) else { return Vec::new() };
    let Some(s) = d.screening else { return Vec::new() };
    s.trades_with_delay
        .iter()
        .filter_map(|key| {
            let key = format!("effects.{}.{key}", d.name);
            let f = crate::params::find_flat(&v.params, &key)?;
            let (value, unit) = (f.value, f.meta.unit);
            Some(format!(
                "the delay is estimated with {key} held at the vehicle's {value} {unit} (not scanned: the two trade; a delay known from another channel, or the value from a test of the part, separates them)"
            ))
        })
        .collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Normalised autocorrelation ρ(τ) for τ = 0..=lags (biased estimate, mean removed).
pub fn autocorrelation(r: &[f64], lags: usize) -> Vec<f64> {
    let n = r.len();
    let m = r.iter().sum::<f64>() / n.max(1) as f64;
    let e: Vec<f64> = r.iter().map(|v| v - m).collect();
    let r0 = dot(&e, &e);
    (0..=lags.min(n.saturating_sub(1))).map(|t| if r0 > 0.0 { dot(&e[t..], &e[..n - t]) / r0 } else { 0.0 }).collect()
}

/// Ljung–Box Q(M) = N(N+2) Σ ρ(τ)²/(N−τ).
pub fn ljung_box(r: &[f64], m: usize) -> f64 {
    ljung_box_against(r, m, None)
}

/// Ljung–Box of `r` against the autocorrelation a known coloured part of it has: with `expected` a realisation
/// of that part (the drive noise through the model), ρ(τ) − γ_e(τ)/γ_r(0) takes the place of ρ(τ).
pub fn ljung_box_against(r: &[f64], m: usize, expected: Option<&[f64]>) -> f64 {
    let n = r.len() as f64;
    let rho = autocorrelation(r, m);
    let known = expected.map(|e| {
        let scale = variance(e) / variance(r).max(1e-300);
        autocorrelation(e, m).into_iter().map(|v| v * scale).collect::<Vec<_>>()
    });
    let at = |t: usize| rho[t] - known.as_ref().map_or(0.0, |k| k.get(t).copied().unwrap_or(0.0));
    n * (n + 2.0) * (1..rho.len()).map(|t| at(t) * at(t) / (n - t as f64)).sum::<f64>()
}

fn variance(x: &[f64]) -> f64 {
    let m = x.iter().sum::<f64>() / x.len().max(1) as f64;
    x.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / x.len().max(1) as f64
}

/// N_eff = N/(1 + 2Σρ(τ)), summing from lag 1 until ρ drops below 0.05 (at most 1000 lags), within [1, N].
pub fn effective_samples(r: &[f64]) -> f64 {
    let n = r.len() as f64;
    let rho = autocorrelation(r, 1000);
    let mut s = 0.0;
    for &p in rho.iter().skip(1) {
        if p < 0.05 {
            break;
        }
        s += p;
    }
    (n / (1.0 + 2.0 * s)).clamp(1.0, n)
}

/// Runs OSR on an experiment of any rig (see the module doc).
pub fn diagnose(exp: &Experiment) -> Result<Diagnosis, AnalysisError> {
    diagnose_reporting(exp, &|_| {})
}

/// As [`diagnose`], telling `progress` each stage as it starts (a long record takes minutes).
pub fn diagnose_reporting(exp: &Experiment, progress: &dyn Fn(&str)) -> Result<Diagnosis, AnalysisError> {
    let file = exp.file.display().to_string();
    // Candidates are the rig's effects the vehicle does not have yet; those it has stay in the baseline (a
    // second round after `fit --add` looks for the next effect), their amplitudes re-tuned with the base
    // parameters when an earlier round added them (`added_effect_keys`).
    let library: Vec<CandidateEffect> =
        crate::analysis::candidates::library(exp.spec.rig).into_iter().filter(|l| !exp.vehicle.effect_enabled(l.name)).collect();
    let added = added_effect_keys(&exp.vehicle, exp.spec.rig);
    let p = problem(exp, &[])?;
    let nb = p.base().len();
    let mut free = p.base().to_vec();
    for k in &added {
        free.push(free_by_key(&exp.vehicle, k)?);
    }
    let extra = |x: &[f64]| -> Vec<(String, f64)> { added.iter().cloned().zip(x[nb..].iter().copied()).collect() };
    let model = |x: &[f64], effect: Option<(&str, f64)>, shape: &[(String, f64)]| p.response(&x[..nb], effect, &[extra(x), shape.to_vec()].concat());
    let score = |m: &[f64]| p.score(m);
    let segments = p.segments();
    let y = p.measured();
    let holdout = held_out_blocks(y.len(), segments);
    let input = exp.meas.channel(&exp.spec.drive[0]).ok_or("diagnose: no drive channel")?;
    let more_noise = p.with_more_drive_noise();
    let noisier = more_noise.as_ref().map(|(q, _)| {
        move |x: &[f64], effect: Option<(&str, f64)>, shape: &[(String, f64)]| q.response(&x[..nb], effect, &[extra(x), shape.to_vec()].concat())
    });
    let shapes: Vec<Vec<ShapeAxis>> = library.iter().map(|l| shape_scan::axes(&exp.vehicle, l.descriptor)).collect::<Result<_, _>>()?;
    let curve = p.free_curve();
    let mut d = osr(&Problem {
        file: &file,
        y,
        base: &free,
        library: &library,
        shapes: &shapes,
        model: &model,
        score: &score,
        holdout: &holdout,
        input: &input,
        segments,
        drift_max_degree: p.drift_max_degree(),
        input_name: &exp.spec.drive[0],
        dt: exp.dt,
        noisier: noisier.as_ref().map(|m| m as &ModelFn),
        added_drive_noise: more_noise.as_ref().map(|(_, n)| n.as_slice()),
        free_curve: curve.as_ref(),
        progress,
    })?;
    let curve_base = d.free_curve.as_ref().filter(|c| c.preferred).map(|c| &c.base);
    let base = d.winner.as_ref().map(|w| &w.base).or(curve_base).unwrap_or(&d.baseline);
    let (values, std): (Vec<f64>, Vec<f64>) = base.iter().take(nb).map(|b| (b.value, b.std_dev)).unzip();
    d.sensors.delays = p.delays(&values, &std);
    d.sensors.gains = p.gains(&values, &std);
    d.sensors.caveats = delay_caveats(d.winner.as_ref().map(|w| w.name.as_str()), &d.sensors.delays, p.base_vehicle());
    d.sensors.drives = p.drives();
    d.sensors.declared = exp.spec.sensors.iter().map(|(c, s)| s.describe(c)).collect();
    for (t, name) in d.residual_tests.iter_mut().zip(&exp.spec.compare) {
        t.channel = name.clone();
    }
    Ok(d)
}

/// ŷ(θ, optional (effect, amplitude), the effect's shape parameters by key); None when that model cannot run.
pub type ModelFn<'a> = dyn Fn(&[f64], Option<(&str, f64)>, &[(String, f64)]) -> Option<Vec<f64>> + 'a;

/// An identification problem for the OSR: measured y, the base parameters, the candidate effects, the model
/// ŷ(θ, effect) on the same samples, and the error measure reported (NRMSE).
pub struct Problem<'a> {
    pub file: &'a str,
    pub y: &'a [f64],
    pub base: &'a [FreeParam],
    pub library: &'a [CandidateEffect],
    /// The scanned shape parameters of each library entry (`analysis::shape_scan`).
    pub shapes: &'a [Vec<ShapeAxis>],
    pub model: &'a ModelFn<'a>,
    pub score: &'a dyn Fn(&[f64]) -> f64,
    /// Samples held out of the confirming refit (true), for the held-out check.
    pub holdout: &'a [bool],
    /// The driving input (one record) and how many stacked channel segments y has, for the input
    /// cross-correlation test.
    pub input: &'a [f64],
    pub segments: usize,
    /// Highest degree of drift the record may choose.
    pub drift_max_degree: usize,
    /// The drive channel's name and the sample step (to say where an unexplained residual lives).
    pub input_name: &'a str,
    pub dt: f64,
    /// ŷ on the drive with its measured noise added once more (`RigProblem::with_more_drive_noise`), and that
    /// noise.
    pub noisier: Option<&'a ModelFn<'a>>,
    pub added_drive_noise: Option<&'a [f64]>,
    /// A base table the record may show a curve of other than the vehicle's (`analysis::free_curve`).
    pub free_curve: Option<&'a FreeCurve>,
    /// Told each stage as it starts.
    pub progress: &'a dyn Fn(&str),
}

/// Held-out samples: every fourth of 40 blocks in each of `segments` equal stacked segments of `n` samples,
/// so the held-out data sees every kind of excitation the record has (a single end segment would not).
pub fn held_out_blocks(n: usize, segments: usize) -> Vec<bool> {
    let len = (n / segments.max(1)).max(1);
    let block = (len / 40).max(1);
    (0..n).map(|k| ((k % len) / block) % 4 == 3).collect()
}

/// The input cross-correlation test of a residual (Ljung, *System Identification*, 2nd ed. 1999, §16.6): per
/// stacked channel segment, ζ = N r̂ᵀ R̂⁺ r̂ / σ̂² with r̂(τ) = (1/N) Σ_k r_k u_{k−τ} for τ = 0..m, R̂ the Toeplitz
/// autocovariance matrix of the (centred) input over the same lags and σ̂² the residual variance; ζ ≈ χ²_d for a
/// white residual independent of the input, whatever the input's colour (R̂⁺ whitens it). A smooth input
/// makes R̂ nearly singular: its eigen-directions below 1e-8 of the largest carry no information and are dropped,
/// d is the rank kept. The test is the largest ζ over the segments against χ²_d at 1 − 0.01/segments
/// (Bonferroni: 1 % false alarms for the whole record, not per channel).
#[derive(Debug, Clone, Copy)]
pub struct InputCorrelation {
    pub q: f64,
    pub threshold: f64,
    /// Degrees of freedom d (input directions kept).
    pub dof: usize,
}

pub fn input_correlation(r: &[f64], u: &[f64], segments: usize, m: usize) -> InputCorrelation {
    input_correlation_against(r, u, segments, m, None)
}

/// [`input_correlation`] less the cross-correlation a known part of the residual has with the input: with
/// `expected` = (a realisation e of that part, the input noise n that made it), r̂(τ) − ê_n(τ) takes the place
/// of r̂(τ) (a noisy drive correlates with the residual its own noise makes).
pub fn input_correlation_against(r: &[f64], u: &[f64], segments: usize, m: usize, expected: Option<(&[f64], &[f64])>) -> InputCorrelation {
    let segments = segments.max(1);
    let len = r.len() / segments;
    let n = len.min(u.len());
    let centred = |x: &[f64]| -> Vec<f64> {
        let mean = x.iter().sum::<f64>() / x.len().max(1) as f64;
        x.iter().map(|v| v - mean).collect()
    };
    let uc = centred(&u[..n]);
    let lags = m.min(n.saturating_sub(1)) + 1;
    let cov = |a: &[f64], b: &[f64], tau: usize| (tau..n).map(|k| a[k] * b[k - tau]).sum::<f64>() / n as f64;
    let ru = DMatrix::from_fn(lags, lags, |i, j| cov(&uc, &uc, i.abs_diff(j)));
    let eig = ru.symmetric_eigen();
    let top = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
    let kept: Vec<usize> = (0..lags).filter(|&i| eig.eigenvalues[i] > 1e-8 * top).collect();
    let dof = kept.len().max(1) as f64;
    let q = (0..segments)
        .map(|s| {
            let rc = centred(&r[s * len..s * len + n]);
            let var = cov(&rc, &rc, 0);
            if !(var > 0.0) {
                return 0.0;
            }
            let known = |tau: usize| match expected {
                Some((e, noise)) if e.len() >= s * len + n && noise.len() >= n => cov(&centred(&e[s * len..s * len + n]), &centred(&noise[..n]), tau),
                _ => 0.0,
            };
            let rhat = nalgebra::DVector::from_fn(lags, |tau, _| cov(&rc, &uc, tau) - known(tau));
            kept.iter().map(|&i| eig.eigenvectors.column(i).dot(&rhat).powi(2) / eig.eigenvalues[i]).sum::<f64>() * n as f64 / var
        })
        .fold(0.0, f64::max);
    let threshold = ChiSquared::new(dof).map(|c| c.inverse_cdf(1.0 - 0.01 / segments as f64)).unwrap_or(f64::INFINITY);
    InputCorrelation { q, threshold, dof: kept.len() }
}

/// The orthogonalised sensitivity ranking of the module doc on a problem.
pub fn osr(pb: &Problem) -> Result<Diagnosis, AnalysisError> {
    let f = pb.file;
    let (y, free) = (pb.y, pb.base);
    let n = y.len();
    let model = pb.model;
    let base_model = |x: &[f64]| model(x, None, &[]);
    // The slow sensor drift of each channel (`analysis::drift`), less what the base parameters make at their
    // start, is a nuisance estimated with them: every residual below has it removed.
    let start: Vec<f64> = free.iter().map(|p| p.start).collect();
    // (The candidates' shapes only matter where the record may choose the drift's degree.)
    let candidate_shapes: Vec<Vec<f64>> = if pb.drift_max_degree > drift::DRIFT_DEGREE {
        pb.library.iter().filter_map(|l| model(&start, Some((l.name, l.delta)), &[])).collect()
    } else {
        Vec::new()
    };
    (pb.progress)("estimating the sensor drift");
    let drift = drift::nuisance(y, &base_model, free, pb.segments, pb.drift_max_degree, &candidate_shapes)
        .ok_or_else(|| format!("{f}: diagnose: the vehicle as given does not run"))?;
    let resid = |m: &[f64]| -> Vec<f64> { drift.remove(&y.iter().zip(m).map(|(a, b)| a - b).collect::<Vec<_>>()) };

    // 1. Baseline re-tune.
    (pb.progress)("re-tuning the base parameters");
    let base_fit = fit(free, &mut |x: &[f64]| base_model(x).map(|m| resid(&m))).map_err(|e| format!("{f}: diagnose: baseline fit: {e}"))?;
    let theta0 = base_fit.values.clone();
    let baseline: Vec<BaseValue> =
        free.iter().zip(base_fit.values.iter().zip(&base_fit.std_dev)).map(|(p, (v, s))| BaseValue { name: p.name.clone(), value: *v, std_dev: *s }).collect();
    let y0 = base_model(&theta0).ok_or_else(|| format!("{f}: diagnose: baseline model failed"))?;
    let r = resid(&y0);
    let sse0 = dot(&r, &r);
    let rnorm2 = sse0.max(1e-300);

    // 2. Baseline Jacobian and its orthonormal basis, with the drift basis (a candidate's share of the drift is
    // not its signature).
    let mut jcols =
        crate::analysis::fit::forward_jacobian(&base_model, &theta0, free, &y0).ok_or_else(|| format!("{f}: diagnose: Jacobian evaluation failed"))?;
    jcols.extend(drift.columns());
    let q = drift::orthonormal(&jcols, n);
    let project_out = |s: &[f64]| -> Vec<f64> {
        let sv = nalgebra::DVector::from_column_slice(s);
        let c = q.transpose() * &sv;
        (sv - &q * c).iter().copied().collect()
    };

    // What the drive's own noise makes a candidate "explain": with the noise added once more, the spurious
    // correlation of each candidate's sensitivity with the residual that extra noise causes is the bias the
    // record's noise gives its score (errors in the variables: a series compliance filters the noisy rate).
    let drive_noise = match pb.noisier {
        Some(noisier) => {
            let yn = noisier(&theta0, None, &[]).ok_or_else(|| format!("{f}: diagnose: the model on the noisier drive failed"))?;
            Some((drift.remove(&y0.iter().zip(&yn).map(|(a, b)| a - b).collect::<Vec<_>>()), yn))
        }
        None => None,
    };

    // Noise statistics of the residual.
    // The noise tests see the residual without any slow shape (the full drift basis on every channel, separable
    // or not): a slow residual may be drift, and is not counted against whiteness; the candidates' scores keep
    // the slow part of their signatures where the channel's drift cannot be told from its response.
    // The slow shapes are those of the highest drift degree the record could have chosen: a drift too weak to be
    // worth estimating (a random walk of the load cell's zero a few per cent of the noise's energy) still colours
    // the residual at the lowest frequencies.
    let slow_degree = pb.drift_max_degree.max(drift::DRIFT_DEGREE);
    let slow = drift::DriftBasis::new(n, pb.segments, slow_degree);
    let r_noise = slow.remove(&r);
    // With a noisy drive, its noise through the model is a coloured part of the residual, correlated with the
    // measured input: the tests are against the correlations a realisation of it shows, not against none.
    let e_noise = drive_noise.as_ref().map(|(e, _)| slow.remove(e));
    let whiteness_q = ljung_box_against(&r_noise, LB_LAGS, e_noise.as_deref());
    let expected = e_noise.as_deref().zip(pb.added_drive_noise);
    let InputCorrelation { q: input_q, threshold: input_threshold, dof: input_dof } =
        input_correlation_against(&r_noise, pb.input, pb.segments, LB_LAGS, expected);
    let residual_tests: Vec<ResidualTests> = (0..pb.segments.max(1))
        .map(|s| {
            let len = n / pb.segments.max(1);
            let part = |x: &[f64]| x[s * len..(s + 1) * len].to_vec();
            let noise = e_noise.as_deref().map(part).zip(pb.added_drive_noise);
            residual_tests::of(
                &format!("channel {}", s + 1),
                pb.input_name,
                &part(&r_noise),
                pb.input,
                pb.dt,
                slow_degree,
                noise.as_ref().map(|(e, w)| (e.as_slice(), *w)),
            )
        })
        .collect();
    let n_eff = effective_samples(&r_noise);
    let noise_n_eff = n_eff;
    // The sensor noise alone, for the identifiability check: a missing effect's smooth error cancels in the
    // first differences of the residual, white noise does not (von Neumann: E[(r_k − r_{k−1})²] = 2σ²).
    let noise_var = crate::analysis::metrics::noise_variance(&r);

    // Where a residual the catalogue leaves lives, over the drive's value and rate.
    let drive = crate::analysis::differentiate::derive(pb.input_name, pb.input, pb.dt);
    // Its NRMSE figures are of the residual with the drift removed (the raw ones move with the drift's degree).
    let clean_score = |res: &[f64]| (pb.score)(&y.iter().zip(res).map(|(a, e)| a - e).collect::<Vec<_>>());
    let unexplained_of = |res: &[f64], before: &[f64], share: f64| {
        let (nrmse_before, nrmse_after) = (clean_score(before), clean_score(res));
        let floor = nrmse_after * unexplained::noise_std(res) / crate::analysis::metrics::rms(res).max(1e-300);
        Unexplained { share, nrmse_before, nrmse_after, floor, region: unexplained::regions(res, pb.input_name, &drive.value, &drive.rate, pb.dt, pb.segments) }
    };

    let nrmse_before = (pb.score)(&y0);
    // 3–4. Candidate scores.
    let mut cands = Vec::new();
    let mut tildes = Vec::new();
    let mut not_identifiable = Vec::new();
    // Per library entry, the shapes the scan kept for the refit (one per formulation, the best first).
    let mut formulations: Vec<Vec<Shape>> = Vec::new();
    for (i, (l, axes)) in pb.library.iter().zip(pb.shapes).enumerate() {
        (pb.progress)(&format!("scoring candidate {} of {}: {}", i + 1, pb.library.len(), l.name));
        // The shape the effect explains the most of the residual at (`analysis::shape_scan`), and the score
        // threshold for the best of that many tries.
        let sensitivity = |shape: &[(String, f64)]| -> Option<(Vec<f64>, Vec<f64>)> {
            let yj = model(&theta0, Some((l.name, l.delta)), shape)?;
            let s: Vec<f64> = yj.iter().zip(&y0).map(|(a, b)| (a - b) / l.delta).collect();
            let st = project_out(&s);
            Some((s, st))
        };
        let scanned = shape_scan::variants(axes, &mut |shape: &[(String, f64)]| {
            let (_, st) = sensitivity(shape)?;
            let (c, stn2) = (dot(&st, &r), dot(&st, &st));
            (stn2 > 0.0).then(|| if l.signed || c > 0.0 { c * c / stn2 } else { 0.0 })
        });
        let tries = scanned.iter().map(|v| v.tries).sum();
        let shape = scanned[0].shape.clone();
        formulations.push(scanned.into_iter().map(|v| v.shape).collect());
        let lm_threshold = if axes.is_empty() { LM_THRESHOLD } else { shape_scan::threshold(tries) };
        let (s, st) = sensitivity(&shape).ok_or_else(|| format!("{f}: diagnose: candidate {} failed", l.name))?;
        let (sn2, stn2) = (dot(&s, &s), dot(&st, &st));
        let mut flags = Vec::new();
        if !axes.is_empty() {
            let at: Vec<String> = shape.iter().map(|(k, v)| format!("{k} = {}", significant(*v))).collect();
            flags.push(format!("shape scanned over {tries} tries: {} (LM threshold {lm_threshold:.1} for the best of them)", at.join(", ")));
        }
        let bias = match (&drive_noise, pb.noisier) {
            (Some((e, yn)), Some(noisier)) if stn2 > 0.0 => {
                let yjn = noisier(&theta0, Some((l.name, l.delta)), &shape).ok_or_else(|| format!("{f}: diagnose: candidate {} failed", l.name))?;
                dot(&project_out(&yjn.iter().zip(yn).map(|(a, b)| (a - b) / l.delta).collect::<Vec<_>>()), e)
            }
            _ => 0.0,
        };
        let (kappa, err, amp) = if sn2 <= 0.0 || stn2 <= 0.0 {
            flags.push("rejected: not identifiable with this data (not excited by this record: zero sensitivity)".to_string());
            not_identifiable.push(l.name.to_string());
            (0.0, 0.0, 0.0)
        } else {
            let c = dot(&st, &r) - bias;
            ((stn2 / sn2).sqrt(), c * c / (stn2 * rnorm2), c / stn2)
        };
        if bias != 0.0 {
            let raw = dot(&st, &r) / stn2;
            flags.push(format!("drive noise: one-step amplitude {raw:.4} of which {:.4} from the drive's noise", bias / stn2));
        }
        // N_eff from the residual with this candidate's share removed: a residual coloured by the missing effect
        // itself must not count as coloured noise (it would hide the strongest candidates).
        let n_eff = if amp != 0.0 { effective_samples(&slow.remove(&r.iter().zip(&st).map(|(a, b)| a - amp * b).collect::<Vec<_>>())) } else { n_eff };
        let lm = n_eff * err;
        // Evidence that is slow only: with the slow shapes removed from residual and signature on every channel
        // (also where the channel's own response kept its drift in), the score falls to the noise. A drift of
        // half a cycle over a step steer's record (the channels themselves slow steps: no drift removed there)
        // otherwise gives a candidate at 0.2 % of its typical amplitude a ΔBIC of −83.
        if lm > lm_threshold {
            let fast = slow.remove(&st);
            let (fn2, c_fast) = (dot(&fast, &fast), dot(&fast, &r_noise) - bias);
            let lm_fast = if fn2 > 0.0 { noise_n_eff * c_fast * c_fast / (fn2 * dot(&r_noise, &r_noise)).max(1e-300) } else { 0.0 };
            if lm_fast <= lm_threshold {
                flags.push(format!(
                    "rejected: slow evidence only (LM {lm_fast:.1} with the slow shapes removed, {lm:.1} with them): not told from a sensor drift on this record"
                ));
            }
        }
        if !l.signed && amp < 0.0 {
            flags.push(format!("rejected: amplitude {amp:.3} < 0 is non-physical"));
        }
        if let Some(sign) = l.descriptor.screening.and_then(|s| s.sign) {
            let meaning = if amp >= 0.0 { sign.positive } else { sign.negative };
            flags.push(format!("sign: {meaning} (either sign allowed)"));
        }
        if sn2 > 0.0 && kappa < 0.1 {
            flags.push(format!("rejected: not identifiable with this data (indistinguishable from re-tuning the base parameters: κ {kappa:.3} < 0.1)"));
            not_identifiable.push(l.name.to_string());
        }
        if lm <= lm_threshold && stn2 > 0.0 {
            // Absent, or too small for this record to show? The score the effect would get at its typical
            // amplitude (the catalogue's default), from its response there less what the re-tune absorbs.
            let typical = typical_amplitude(l.name);
            let lm_typical = model(&theta0, Some((l.name, typical)), &shape).map(|yt| {
                let st = project_out(&yt.iter().zip(&y0).map(|(a, b)| a - b).collect::<Vec<_>>());
                let signal = dot(&st, &st);
                n_eff * signal / (signal + n as f64 * noise_var).max(1e-300)
            });
            match lm_typical {
                Some(lt) if lt <= lm_threshold => {
                    flags.push(format!(
                        "rejected: LM {lm:.1} <= {lm_threshold:.1} (not above the noise); not identifiable with this data: at its typical amplitude {typical} it would score LM {lt:.1}"
                    ));
                    not_identifiable.push(l.name.to_string());
                }
                _ => flags.push(format!("rejected: LM {lm:.1} <= {lm_threshold:.1} (not above the noise)")),
            }
        }
        tildes.push(st);
        let amplitude_std = if stn2 > 0.0 { (noise_var / stn2 * n as f64 / n_eff).sqrt() } else { f64::NAN };
        let shape_values = shape.iter().map(|(k, v)| BaseValue { name: k.clone(), value: *v, std_dev: f64::NAN }).collect();
        cands.push(Candidate { name: l.name.to_string(), err, amplitude: amp, amplitude_std, kappa, lm, flags, shape: shape_values });
    }
    // A candidate can fail two identifiability guards; it is listed once (its pushes are consecutive).
    not_identifiable.dedup();
    flag_collinear(&mut cands, &tildes);
    cands.sort_by(|a, b| b.err.total_cmp(&a.err));
    let eligible = |c: &Candidate| !c.flags.iter().any(|s| s.starts_with("rejected"));
    // Screened: physical sign, excited, not absorbed by the re-tune; the LM test may still fail for effects
    // whose one-step (linearised) score understates them (dry friction and lash, `stick_slip`), which are refitted
    // all the same. The others' responses are smooth in the amplitude (linear in it for most), so their score
    // stands.
    let stick_slip = |c: &Candidate| pb.library.iter().any(|l| l.name == c.name && l.stick_slip());
    let screened = |c: &Candidate| !c.flags.iter().any(|s| s.starts_with("rejected") && !(s.starts_with("rejected: LM") && stick_slip(c)));

    // A candidate's library entry and scanned shape keys.
    let entry = |c: &Candidate| -> (&CandidateEffect, &[ShapeAxis]) {
        let i = pb.library.iter().position(|l| l.name == c.name).expect("library entry");
        (&pb.library[i], &pb.shapes[i])
    };
    // 5. Confirm by refit: every screened candidate once one passes all guards; the lowest ΔBIC wins.
    // The outcome, at any of the three exits below, with the residual tests and what the record showed.
    macro_rules! diagnosis {
        ($cands:expr, $winner:expr, $verdict:expr, $unexplained:expr) => {
            Diagnosis {
                candidates: $cands,
                winner: $winner,
                verdict: $verdict,
                whiteness_q,
                input_q,
                input_threshold,
                input_dof,
                not_identifiable,
                baseline,
                sensors: Sensors { drift_degree: drift.degree, ..Sensors::default() },
                unexplained: $unexplained,
                residual_tests: residual_tests.clone(),
                free_curve: None,
            }
        };
    }
    let residual_verdict = |verdict: String| -> (String, Option<Unexplained>) {
        if verdict == NO_EFFECT {
            return (verdict, None);
        }
        let u = unexplained_of(&r, &r, 0.0);
        // Coloured or correlated, but with less energy above the noise than a drift must take to be estimated
        // (`drift::WORTH`): the model reproduces the record to its noise (a drift faster than the drift shapes
        // follow leaves such a colour).
        if u.nrmse_after * u.nrmse_after - u.floor * u.floor <= drift::WORTH * u.floor * u.floor {
            return (
                format!(
                    "{NO_EFFECT}; {verdict}, at the noise floor (NRMSE {:.4}, floor {:.4}): less than 5 % of the noise's energy, too little for a model error",
                    u.nrmse_after, u.floor
                ),
                None,
            );
        }
        (format!("{verdict}: {}", unexplained::verdict(None, &u)), Some(u))
    };
    // The base's free curve weighed against a refit of SSE `sse_other` with `dp_other` parameters more than the
    // baseline (`against`: its name): the diagnosis when the curve is preferred, else the curve's figures.
    let weigh_curve = |against: &str, sse_other: f64, dp_other: usize| -> Result<Option<(CurveFit, Option<CurveVerdict>)>, AnalysisError> {
        let Some(curve) = pb.free_curve else { return Ok(None) };
        let refitted = curve
            .refit(free, &theta0, &|x: &[f64], extra: &[(String, f64)]| model(x, None, extra).map(|m| resid(&m)))
            .map_err(|e| format!("{f}: diagnose: refit of {} point by point: {e}", curve.table))?;
        let r1 = &refitted.residual;
        let sse1 = dot(r1, r1);
        let evidence = free_curve::evidence(effective_samples(r1), sse1, refitted.delta_p, sse_other, dp_other);
        let nf = n as f64;
        // As for a drift shape or a residual at the floor (`drift::WORTH`): a curve that takes less than 5 % of
        // the noise's energy beyond what it is weighed against is within what an imperfect drift estimate leaves
        // (a random-walk zero gave evidence 10+ for 3 % on a control); the simpler explanation stands.
        let noise_share = (sse_other - sse1) / (nf * unexplained::noise_std(r1).powi(2)).max(1e-300);
        let c = CurveFit {
            table: curve.table.clone(),
            points: refitted.points,
            base: refitted.base,
            nrmse_after: clean_score(r1),
            delta_bic: nf * (sse1.max(1e-300) / sse0.max(1e-300)).ln() + refitted.delta_p as f64 * nf.ln(),
            against: against.to_string(),
            evidence,
            noise_share,
            preferred: evidence >= 10.0 && noise_share >= drift::WORTH,
        };
        if !c.preferred {
            return Ok(Some((c, None)));
        }
        let u = unexplained_of(r1, &r, 1.0 - sse1 / sse0.max(1e-300));
        let within = unexplained::explained(r1);
        let rest = (!within).then(|| unexplained::lives(&u));
        let verdict = free_curve::verdict(&c, u.nrmse_before, u.floor, rest.as_deref());
        Ok(Some((c, Some((verdict, (!within).then_some(u))))))
    };
    // No effect explains it: the residual's verdict, or the curve's when a curve other than the table fits.
    macro_rules! residual_diagnosis {
        ($cands:expr) => {{
            let (verdict, unexplained) = residual_verdict(noise_verdict(whiteness_q, input_q, input_threshold));
            let mut d = diagnosis!($cands, None, verdict, unexplained);
            if d.unexplained.is_some() {
                if let Some((c, preferred)) = weigh_curve("baseline", sse0, 0)? {
                    if let Some((verdict, unexplained)) = preferred {
                        (d.verdict, d.unexplained) = (verdict, unexplained);
                    }
                    d.free_curve = Some(c);
                }
            }
            d
        }};
    }
    if !cands.iter().any(eligible) {
        return Ok(residual_diagnosis!(cands));
    }
    let nb = free.len();
    let nf = n as f64;
    let mut refits: Vec<(usize, Refit, f64)> = Vec::new();
    // The refit of a candidate from one scanned shape: (θ, amplitude, the continuous shape keys) by LM, with its
    // residual's effective samples and SSE.
    let refit_from = |lib: &CandidateEffect, axes: &[ShapeAxis], scanned: &[(String, f64)], start: f64| -> Result<(Refit, f64, f64), AnalysisError> {
        let mut free1 = with_amplitude(free, &theta0, lib, start);
        free1.extend(shape_scan::free(axes, scanned));
        let shape_at = |x: &[f64]| shape_scan::with_freed(axes, scanned, &x[nb + 1..]);
        let refit = fit(&free1, &mut |x: &[f64]| model(&x[..nb], Some((lib.name, x[nb])), &shape_at(x)).map(|m| resid(&m)))
            .map_err(|e| format!("{f}: diagnose: refit of {}: {e}", lib.name))?;
        let y1 = model(&refit.values[..nb], Some((lib.name, refit.values[nb])), &shape_at(&refit.values))
            .ok_or_else(|| format!("{f}: diagnose: refit model failed"))?;
        let r1 = resid(&y1);
        let sse1 = dot(&r1, &r1).max(1e-300);
        // Δp: the amplitude and each freed shape parameter.
        let delta_p = (free1.len() - nb) as f64;
        let delta_bic = nf * (sse1 / sse0.max(1e-300)).ln() + delta_p * nf.ln();
        let mut std_of_freed = refit.std_dev[nb + 1..].iter();
        let shape = shape_at(&refit.values)
            .into_iter()
            .zip(axes)
            .map(|((name, value), a)| {
                let std_dev = match a.refit {
                    // Ended on its scan's bound: the record does not fix it there (σ infinite, `shape_text`).
                    Some((lo, hi)) => {
                        let sd = *std_of_freed.next().expect("σ of each freed key");
                        if (value - lo).abs() <= 1e-6 * lo.abs() || (value - hi).abs() <= 1e-6 * hi.abs() {
                            f64::INFINITY
                        } else {
                            sd
                        }
                    }
                    None => f64::NAN,
                };
                BaseValue { name, value, std_dev }
            })
            .collect();
        let out = Refit {
            name: lib.name.to_string(),
            amplitude: refit.values[nb],
            std_dev: refit.std_dev[nb],
            nrmse_before,
            nrmse_after: (pb.score)(&y1),
            delta_bic,
            holdout_ratio: f64::NAN,
            base: free
                .iter()
                .zip(refit.values.iter().zip(&refit.std_dev))
                .map(|(p, (v, s))| BaseValue { name: p.name.clone(), value: *v, std_dev: *s })
                .collect(),
            shape,
            look_alikes: Vec::new(),
        };
        Ok((out, effective_samples(&r1), sse1))
    };
    let mut formulation_flags: Vec<(usize, String)> = Vec::new();
    for (k, c) in cands.iter().enumerate().filter(|(_, c)| screened(c)) {
        (pb.progress)(&format!("refitting with {}", c.name));
        let (lib, axes) = entry(c);
        let start = if c.amplitude > 0.0 || lib.signed { c.amplitude } else { lib.delta };
        // Each formulation the scan kept is refitted, the one of lowest error is what the data support; for a
        // candidate below the score threshold (refitted only because a linear score may understate it) the scan's
        // best alone.
        let mut tried: Vec<(Refit, f64, f64)> = Vec::new();
        let kept = &formulations[pb.library.iter().position(|l| l.name == c.name).expect("library entry")];
        let passes = !c.flags.iter().any(|s| s.starts_with("rejected: LM"));
        for scanned in kept.iter().take(if passes { kept.len() } else { 1 }) {
            tried.push(refit_from(lib, axes, scanned, start)?);
        }
        tried.sort_by(|a, b| a.2.total_cmp(&b.2));
        if tried.len() > 1 {
            let choice = |r: &Refit| r.shape.iter().filter(|b| b.std_dev.is_nan()).map(|b| format!("{} = {}", b.name, b.value)).collect::<Vec<_>>().join(", ");
            // The evidence for the best against each other, in ΔBIC (same number of parameters) counted with the
            // effective samples of the best's residual, as the look-alikes are.
            let n_eff = tried[0].1;
            let others: Vec<String> = tried[1..].iter().map(|(r, _, sse)| format!("{} (evidence {:.1})", choice(r), n_eff * (sse / tried[0].2).ln())).collect();
            let told = tried[1..].iter().all(|(_, _, sse)| n_eff * (sse / tried[0].2).ln() >= 10.0);
            let verdict = if told { "fits best" } else { "fits best, but by less than 10: the record hardly tells them apart" };
            formulation_flags.push((k, format!("formulation: {} {verdict}, against {}", choice(&tried[0].0), others.join(", "))));
        }
        let (refit, n_eff, _) = tried.swap_remove(0);
        refits.push((k, refit, n_eff));
    }
    for (k, msg) in formulation_flags {
        cands[k].flags.push(msg);
    }
    for (k, r, _) in &refits {
        let c = &mut cands[*k];
        c.flags.retain(|s| !s.starts_with("rejected: LM"));
        c.flags.push(format!(
            "refit: amplitude {:.4} ± {:.2e}, NRMSE {:.4} -> {:.4}, ΔBIC {:.1}",
            r.amplitude, r.std_dev, r.nrmse_before, r.nrmse_after, r.delta_bic
        ));
    }
    refits.sort_by(|a, b| a.1.delta_bic.total_cmp(&b.1.delta_bic));
    // A refit that pays for itself shows the record does reveal the effect (the linear score understated it).
    not_identifiable.retain(|n| !refits.iter().any(|(_, r, _)| r.name == *n && r.delta_bic < -10.0));
    // Look-alikes after the refit: the one-step scores of two dry frictions can differ fourfold while their
    // refits end at the same error (the linearisation of a friction is rough). Among the runner-ups that pay
    // for themselves (ΔBIC < −10 against the baseline), the best is told from one only when its ΔBIC is lower
    // by 10 counted with the effective samples of its residual: the colour of that residual (drift left in,
    // model error below the noise) makes its N samples worth fewer, and two look-alike refits differ by far
    // less than either differs from the baseline (where the held-out check guards the raw-N ΔBIC).
    let look_alikes = look_alikes(&refits, nf);
    let best = refits[0].0;
    for (k, name, evidence) in &look_alikes {
        let sep = separating(&cands[best].name, name);
        let best_name = cands[best].name.clone();
        cands[best].flags.push(format!("ambiguous after refit with {name} (evidence {evidence:.1} < 10); separate by {sep}"));
        cands[*k].flags.push(format!("ambiguous after refit with {best_name} (evidence {evidence:.1} < 10); separate by {sep}"));
    }
    refits[0].1.look_alikes = look_alikes.into_iter().map(|(_, name, _)| name).collect();
    // Ranking: the refitted candidates by ΔBIC, then the others by ERR.
    let order: Vec<usize> = refits.iter().map(|(k, _, _)| *k).chain((0..cands.len()).filter(|k| !refits.iter().any(|(j, _, _)| j == k))).collect();
    let cands: Vec<Candidate> = order.into_iter().map(|k| cands[k].clone()).collect();
    let mut winner = refits.into_iter().next().map(|(_, r, _)| r).expect("at least one refit");
    // Held-out check: baseline and winner refitted without the held-out samples; the effect must lower their SSE.
    let train = |m: &[f64]| -> Vec<f64> { resid(m).into_iter().zip(pb.holdout).filter(|(_, h)| !**h).map(|(v, _)| v).collect() };
    let held_sse = |m: &[f64]| -> f64 { resid(m).iter().zip(pb.holdout).filter(|(_, h)| **h).map(|(v, _)| v * v).sum() };
    let lib = pb.library.iter().find(|l| l.name == winner.name).expect("library entry");
    // (The shape held at the refit's values.)
    let shape: Shape = winner.shape.iter().map(|b| (b.name.clone(), b.value)).collect();
    let base_tr = fit(free, &mut |x: &[f64]| base_model(x).map(|m| train(&m))).map_err(|e| format!("{f}: diagnose: held-out baseline: {e}"))?;
    let free1 = with_amplitude(free, &base_tr.values, lib, winner.amplitude);
    let eff_tr = fit(&free1, &mut |x: &[f64]| model(&x[..nb], Some((lib.name, x[nb])), &shape).map(|m| train(&m)))
        .map_err(|e| format!("{f}: diagnose: held-out refit: {e}"))?;
    let h0 = base_model(&base_tr.values).map(|m| held_sse(&m)).ok_or_else(|| format!("{f}: diagnose: held-out baseline failed"))?;
    let h1 = model(&eff_tr.values[..nb], Some((lib.name, eff_tr.values[nb])), &shape)
        .map(|m| held_sse(&m))
        .ok_or_else(|| format!("{f}: diagnose: held-out refit failed"))?;
    winner.holdout_ratio = h1 / h0.max(1e-300);
    if winner.delta_bic < -10.0 && winner.holdout_ratio < 1.0 {
        // Named as the missing effect only when its refit brings the error within the floor; else it is what
        // explains most, and the verdict says what is left and where.
        let x: Vec<f64> = winner.base.iter().map(|b| b.value).chain([winner.amplitude]).collect();
        let r1 = resid(&model(&x[..nb], Some((lib.name, winner.amplitude)), &shape).ok_or_else(|| format!("{f}: diagnose: refit model failed"))?);
        // A velocity curve is named only when it fits better than the base's table freed point by point; any
        // effect that leaves the error above the floor is weighed against the table as well (a damper curve the
        // catalogue lacks). An effect with memory (friction, a mount, a stop) that explains the record is no
        // velocity curve's look-alike.
        let dp_winner = 1 + winner.shape.iter().filter(|b| !b.std_dev.is_nan()).count();
        let weighed = lib.velocity_curve() || !unexplained::explained(&r1);
        let curve = if weighed { weigh_curve(&winner.name, dot(&r1, &r1), dp_winner)? } else { None };
        if let Some((c, Some((verdict, unexplained)))) = curve {
            let mut cands = cands;
            cands[0].flags.push(format!("not named: {} point by point fits better (evidence {:.1})", c.table, c.evidence));
            let mut d = diagnosis!(cands, None, verdict, unexplained);
            d.free_curve = Some(c);
            return Ok(d);
        }
        let mut cands = cands;
        if let Some((c, _)) = &curve {
            cands[0].flags.push(if c.evidence >= 10.0 {
                format!(
                    "{} point by point fits closer (evidence {:.1}) but takes {:.1} % of the noise's energy more: too little to prefer it",
                    c.table,
                    c.evidence,
                    100.0 * c.noise_share
                )
            } else {
                format!("fits better than {} point by point (evidence {:.1} for the curve)", c.table, c.evidence)
            });
        }
        let (verdict, unexplained) = if unexplained::explained(&r1) {
            let mut verdict =
                format!("missing effect: {} (amplitude {:.4} ± {:.2e}{})", winner.name, winner.amplitude, winner.std_dev, shape_text(&winner.shape));
            if !winner.look_alikes.is_empty() {
                verdict.push_str(&format!(", or its look-alike {} (this record cannot tell them apart)", winner.look_alikes.join(" or ")));
            }
            (verdict, None)
        } else {
            let u = unexplained_of(&r1, &r, 1.0 - dot(&r1, &r1) / sse0.max(1e-300));
            (unexplained::verdict(Some(&winner.name), &u), Some(u))
        };
        let mut d = diagnosis!(cands, Some(winner), verdict, unexplained);
        d.free_curve = curve.map(|(c, _)| c);
        return Ok(d);
    }
    // Not confirmed: the candidate keeps its refit figures and says why; the verdict is the residual's.
    let mut cands = cands;
    cands[0].flags.push(if winner.delta_bic < -10.0 {
        format!("not confirmed: does not hold on the held-out segment (SSE ratio {:.3})", winner.holdout_ratio)
    } else {
        format!("not confirmed: the refit does not pay for it (ΔBIC = {:.1} >= -10)", winner.delta_bic)
    });
    Ok(residual_diagnosis!(cands))
}

/// The verdict and the unexplained rest when the free curve is preferred.
type CurveVerdict = (String, Option<Unexplained>);

/// The base parameters started at `at` and the effect's amplitude started at `start` (both moved inside their
/// bounds): the free parameters of a refit with the effect.
fn with_amplitude(free: &[FreeParam], at: &[f64], lib: &CandidateEffect, start: f64) -> Vec<FreeParam> {
    let mut all: Vec<FreeParam> = free.iter().zip(at).map(|(p, v)| FreeParam { start: p.inside(*v), ..p.clone() }).collect();
    all.push(FreeParam::new(format!("effects.{}.amplitude", lib.name), lib.start(start), lib.min, lib.max));
    all
}

/// Guard (c): candidates whose orthogonalised sensitivities are collinear (|cos| > 0.9) with ERRs within 20 % of
/// each other are flagged "ambiguous with k", with the excitation that separates them.
fn flag_collinear(cands: &mut [Candidate], tildes: &[Vec<f64>]) {
    for i in 0..cands.len() {
        for k in 0..cands.len() {
            if i == k {
                continue;
            }
            let (a, b) = (&tildes[i], &tildes[k]);
            let d = (dot(a, a) * dot(b, b)).sqrt();
            if d <= 0.0 {
                continue;
            }
            let cos = dot(a, b) / d;
            let (ei, ek) = (cands[i].err, cands[k].err);
            if cos.abs() > 0.9 && (ei - ek).abs() <= 0.2 * ei.max(ek) {
                let msg = format!("ambiguous with {} (cos {cos:.2}); separate by {}", cands[k].name, separating(&cands[i].name, &cands[k].name));
                cands[i].flags.push(msg);
            }
        }
    }
}

/// The runner-ups of `refits` (sorted by ΔBIC; each with the effective samples of its residual) the record
/// cannot tell from the best: (candidate index, name, evidence) for those that pay for themselves (ΔBIC < −10)
/// and trail the best by less than 10 in ΔBIC scaled by the best residual's effective share N_eff/N.
fn look_alikes(refits: &[(usize, Refit, f64)], n: f64) -> Vec<(usize, String, f64)> {
    let (best_dbic, best_neff) = (refits[0].1.delta_bic, refits[0].2);
    refits[1..]
        .iter()
        .filter(|(_, r, _)| r.delta_bic < -10.0)
        .map(|(k, r, _)| (*k, r.name.clone(), (r.delta_bic - best_dbic) * best_neff / n))
        .filter(|(_, _, evidence)| *evidence < 10.0)
        .collect()
}

/// "; key = value ± σ, ..." of a refit's shape parameters ("" without any); a formulation choice without σ; a
/// value on its scan's bound (σ infinite) said to be one.
pub fn shape_text(shape: &[BaseValue]) -> String {
    shape
        .iter()
        .map(|b| {
            if b.std_dev.is_nan() {
                format!("; {} = {}", b.name, b.value)
            } else if b.std_dev.is_infinite() {
                format!("; {} = {} (on the bound of its scan: the record does not fix it)", b.name, significant(b.value))
            } else {
                format!("; {} = {} ± {:.1e}", b.name, significant(b.value), b.std_dev)
            }
        })
        .collect()
}

/// `x` with four significant digits in plain notation (a clearance of 0.03216 m, a pre-sliding of 0.0003956 m).
fn significant(x: f64) -> String {
    let decimals = if x == 0.0 || !x.is_finite() { 4 } else { (3 - x.abs().log10().floor() as i32).max(0) as usize };
    format!("{x:.decimals$}")
}

/// The verdict of a record the model explains.
pub const NO_EFFECT: &str = "no missing effect found";

/// The verdict when no candidate is confirmed: what the residual looks like.
fn noise_verdict(whiteness_q: f64, input_q: f64, input_threshold: f64) -> String {
    if whiteness_q < LB_THRESHOLD && input_q < input_threshold {
        NO_EFFECT.to_string()
    } else if whiteness_q >= LB_THRESHOLD {
        format!("residual not white (Ljung–Box Q(20) = {whiteness_q:.1} > {LB_THRESHOLD}) but unexplained by the candidate library")
    } else {
        format!("residual correlated with the input (Q = {input_q:.1} > {input_threshold:.1}) but unexplained by the candidate library")
    }
}

/// Plain-text report of a diagnosis.
pub fn report(d: &Diagnosis) -> String {
    let mut s = String::new();
    s.push_str(&format!("{:<18} {:>8} {:>12} {:>9} {:>7} {:>10}  flags\n", "candidate", "ERR", "amplitude", "± σ", "kappa", "LM"));
    for c in &d.candidates {
        s.push_str(&format!(
            "{:<18} {:>8.4} {:>12.4} {:>9.2e} {:>7.3} {:>10.1}  {}\n",
            c.name,
            c.err,
            c.amplitude,
            c.amplitude_std,
            c.kappa,
            c.lm,
            c.flags.join("; ")
        ));
    }
    s.push_str(&format!(
        "residual whiteness: Ljung–Box Q({LB_LAGS}) = {:.1} ({} {LB_THRESHOLD})\n",
        d.whiteness_q,
        if d.whiteness_q < LB_THRESHOLD { "white, <" } else { "coloured, >=" }
    ));
    s.push_str(&format!(
        "input cross-correlation: Q = {:.1} ({} {:.1}, χ² with {} degrees of freedom)\n",
        d.input_q,
        if d.input_q < d.input_threshold { "inside, <" } else { "outside, >=" },
        d.input_threshold,
        d.input_dof
    ));
    if let Some(w) = &d.winner {
        s.push_str(&format!(
            "refit {}: amplitude {:.4} ± {:.2e}, NRMSE {:.4} -> {:.4}, ΔBIC {:.1}, held-out SSE ratio {:.3}\n",
            w.name, w.amplitude, w.std_dev, w.nrmse_before, w.nrmse_after, w.delta_bic, w.holdout_ratio
        ));
    }
    if let Some(c) = &d.free_curve {
        let points: Vec<String> = c.points.iter().map(|p| format!("{} = {:.1} ± {:.1}", p.name, p.value, p.std_dev)).collect();
        s.push_str(&format!(
            "{} point by point: NRMSE {:.4}, ΔBIC {:.1}, evidence {:.1} against {} ({}): {}\n",
            c.table,
            c.nrmse_after,
            c.delta_bic,
            c.evidence,
            c.against,
            if c.preferred {
                "preferred".to_string()
            } else if c.evidence >= 10.0 {
                format!("not preferred: {:.1} % of the noise's energy more", 100.0 * c.noise_share)
            } else {
                "not preferred".to_string()
            },
            points.join(", ")
        ));
    }
    if !d.not_identifiable.is_empty() {
        s.push_str(&format!("not identifiable with this data: {}\n", d.not_identifiable.join(", ")));
    }
    for sensor in &d.sensors.declared {
        s.push_str(&format!("sensor declared: {sensor}\n"));
    }
    for gain in &d.sensors.gains {
        s.push_str(&format!("sensor: {gain}\n"));
    }
    for delay in &d.sensors.delays {
        s.push_str(&format!("sensor: {delay}\n"));
    }
    for caveat in &d.sensors.caveats {
        s.push_str(&format!("sensor note: {caveat}\n"));
    }
    s.push_str(&format!("drift: {}, estimated with the base parameters\n", drift::describe(d.sensors.drift_degree)));
    for drive in &d.sensors.drives {
        if drive.noise_std > 0.0 {
            s.push_str(&format!(
                "drive {}: Savitzky–Golay over {} samples (its content to {:.1} Hz; sensor noise {:.3e} rms)\n",
                drive.channel,
                2 * drive.half_window + 1,
                drive.signal_band_hz,
                drive.noise_std
            ));
        } else {
            s.push_str(&format!("drive {}: no noise plateau; five-point derivative\n", drive.channel));
        }
    }
    if let Some(u) = &d.unexplained {
        for r in &u.region {
            s.push_str(&format!(
                "unexplained: {} holds {:.0} % of the residual in {:.0} % of the record\n",
                r.description,
                100.0 * r.energy_share,
                100.0 * r.sample_share
            ));
        }
    }
    s.push_str(&format!("verdict: {}\n", d.verdict));
    s
}
