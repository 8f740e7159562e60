//! Bounded nonlinear least squares on the `levenberg-marquardt` crate (MINPACK `lmder` port), with parameter
//! uncertainty (docs/architecture.md §8; docs/diagnosis.md §3).
//!
//! Problem: minimise S(x) = Σ_i r_i(x)² over physical parameters x_j ∈ [min_j, max_j].
//!
//! **Bounds by reparametrisation** (the crate has none). LM works on unbounded q with x = T(q):
//! - finite box:        x = min + (max − min)·σ(q),  σ(q) = 1/(1 + e^(−q)) (logistic), q = ln((x − min)/(max − x));
//! - lower bound only:  x = min + e^q  (log; (0, ∞) for min = 0);
//! - upper bound only:  x = max − e^q;
//! - unbounded:         x = q.
//!
//! A start value must lie strictly inside its bounds (the transforms cannot leave a bound they start on). An
//! optimum outside the box is approached asymptotically: x converges to the bound while q runs off.
//!
//! **Jacobian**: our own forward differences in q, ∂r/∂q_j ≈ (r(q + h_j e_j) − r(q))/h_j,
//! h_j = 1e-6·max(|q_j|, 1) (transformed) or 1e-6·max(|q_j|, |q_j,start|) (identity): n extra residual
//! evaluations per Jacobian, the residual at q being cached by `set_params` (the crate's
//! `differentiate_numerically` would cost m·n evaluations; docs/diagnosis.md §3). If the forward point is undefined
//! the backward difference is used.
//!
//! **Undefined residuals** (`None`, e.g. the simulation diverged, or a non-finite entry): at the start this is an
//! error. At a trial step the crate would stop the whole fit (`TerminationReason::User`); instead the trial is
//! reported to it as a residual vector 100× longer than the start's, which its trust-region test always rejects
//! (actual reduction −1): the step is refused, the radius shrinks ×0.1 and the fit continues from the last
//! accepted point. If no finite-difference point is defined, the Jacobian is `None` and the crate stops with
//! `User("jacobian")`, reported in `termination`.
//!
//! **Uncertainty** (asymptotic, residuals i.i.d. with equal variance, model linear near the optimum):
//!   σ̂² = S(x̂)/(N − p),   Cov(x̂) = σ̂²·(J_xᵀ J_x)⁻¹,   std_j = √Cov_jj,   corr_jk = Cov_jk/(std_j std_k),
//! with J_x = J_q·diag(dq/dx) the Jacobian in physical units (chain rule through the transform). It is evaluated
//! directly in x by forward differences at the final point (stepping inward at a bound), which is the same
//! matrix but stays accurate where the logistic/log transform saturates. Rank-deficient J_x (parameters not
//! identifiable) uses the pseudo-inverse and says so in `termination`. For a parameter that ended on a bound the
//! σ is the unconstrained curvature's and only indicative (also noted).
//!
//! Limits: local method (one start); the σ ignore correlated residual noise (time series: σ̂ is then optimistic
//! by about √(correlation length in samples)); no weights (scale residuals yourself).

use levenberg_marquardt::{LeastSquaresProblem, LevenbergMarquardt, TerminationReason};
use nalgebra::{storage::Owned, DMatrix, DVector, Dyn};
use std::cell::{Cell, RefCell};

/// The user's residual: physical parameter values -> residual vector, or None where undefined.
type Residual<'a> = &'a mut dyn FnMut(&[f64]) -> Option<Vec<f64>>;

/// A free parameter with its start value and physical bounds (±∞ for none).
#[derive(Debug, Clone, PartialEq)]
pub struct FreeParam {
    pub name: String,
    pub start: f64,
    pub min: f64,
    pub max: f64,
}

impl FreeParam {
    pub fn new(name: impl Into<String>, start: f64, min: f64, max: f64) -> Self {
        Self { name: name.into(), start, min, max }
    }
    /// Unbounded.
    pub fn free(name: impl Into<String>, start: f64) -> Self {
        Self::new(name, start, f64::NEG_INFINITY, f64::INFINITY)
    }
    /// Strictly positive, (0, ∞).
    pub fn positive(name: impl Into<String>, start: f64) -> Self {
        Self::new(name, start, 0.0, f64::INFINITY)
    }
    /// `x` as a start must be, strictly inside a finite box: kept where it is more than 1e-6 of the box's width
    /// inside (a wide physical bound must not move a start: 600 N s/m in [0, 1e6] stays 600), else moved 0.1 % of
    /// the width inside (a start on a bound, where the transformed LM cannot leave).
    pub fn inside(&self, x: f64) -> f64 {
        let span = self.max - self.min;
        if !span.is_finite() || (x > self.min + 1e-6 * span && x < self.max - 1e-6 * span) {
            x
        } else {
            x.clamp(self.min + 1e-3 * span, self.max - 1e-3 * span)
        }
    }
}

/// The outcome of a fit: values and 1σ standard deviations in physical units, in the order of the parameters.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FitResult {
    pub names: Vec<String>,
    pub values: Vec<f64>,
    pub std_dev: Vec<f64>,
    /// RMS of the residuals at the start and at the optimum.
    pub rms_before: f64,
    pub rms_after: f64,
    /// Residual evaluations, including the finite-difference Jacobians and the final covariance.
    pub evaluations: usize,
    /// Why the LM stopped (the crate's reason), plus notes (parameters on a bound, rank deficiency).
    pub termination: String,
    /// The crate reported success (converged, orthogonal gradient or zero residual).
    pub converged: bool,
    /// Correlation matrix of the estimates (p×p, 1 on the diagonal; NaN where undefined).
    pub correlation: Vec<Vec<f64>>,
}

impl FitResult {
    /// Value of a parameter by name.
    pub fn value(&self, name: &str) -> Option<f64> {
        self.names.iter().position(|n| n == name).map(|i| self.values[i])
    }
    /// Standard deviation of a parameter by name.
    pub fn std_of(&self, name: &str) -> Option<f64> {
        self.names.iter().position(|n| n == name).map(|i| self.std_dev[i])
    }
}

impl std::fmt::Display for FitResult {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for ((n, v), s) in self.names.iter().zip(&self.values).zip(&self.std_dev) {
            let rel = if *v != 0.0 { format!(" ({:.2} %)", 100.0 * s / v.abs()) } else { String::new() };
            writeln!(f, "  {n:<44} {v:>14.6e} ± {s:.3e}{rel}")?;
        }
        write!(f, "  rms {:.4e} -> {:.4e}, {} evaluations, {}", self.rms_before, self.rms_after, self.evaluations, self.termination)
    }
}

/// Tolerances of the LM (see the crate's `LevenbergMarquardt`). The defaults suit residuals from simulations
/// with finite-difference Jacobians (relative accuracy ~1e-6); the crate's own defaults (30ε) would iterate on
/// numerical noise.
#[derive(Debug, Clone, Copy)]
pub struct FitOptions {
    pub ftol: f64,
    pub xtol: f64,
    pub gtol: f64,
    /// Maximum residual evaluations of the LM proper = patience·(p + 1) (Jacobian evaluations not counted).
    pub patience: usize,
    /// Relative finite-difference step.
    pub fd_step: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        Self { ftol: 1e-10, xtol: 1e-9, gtol: 1e-10, patience: 100, fd_step: 1e-6 }
    }
}

#[derive(Debug, Clone, Copy)]
enum Transform {
    Identity,
    Lower(f64),
    Upper(f64),
    Box(f64, f64),
}

fn logistic(q: f64) -> f64 {
    if q >= 0.0 {
        1.0 / (1.0 + (-q).exp())
    } else {
        let e = q.exp();
        e / (1.0 + e)
    }
}

impl Transform {
    fn of(p: &FreeParam) -> Self {
        match (p.min.is_finite(), p.max.is_finite()) {
            (true, true) => Transform::Box(p.min, p.max),
            (true, false) => Transform::Lower(p.min),
            (false, true) => Transform::Upper(p.max),
            (false, false) => Transform::Identity,
        }
    }
    fn to_x(self, q: f64) -> f64 {
        match self {
            Transform::Identity => q,
            Transform::Lower(a) => a + q.min(700.0).exp(),
            Transform::Upper(b) => b - q.min(700.0).exp(),
            Transform::Box(a, b) => (a + (b - a) * logistic(q)).clamp(a, b),
        }
    }
    fn to_q(self, x: f64) -> f64 {
        match self {
            Transform::Identity => x,
            Transform::Lower(a) => (x - a).ln(),
            Transform::Upper(b) => (b - x).ln(),
            Transform::Box(a, b) => ((x - a) / (b - x)).ln(),
        }
    }
    fn saturated(self) -> bool {
        !matches!(self, Transform::Identity)
    }
}

/// The LM problem in q. The user's closure sits behind a RefCell because the crate's `residuals` and
/// `jacobian` take `&self`.
struct Problem<'a> {
    tr: Vec<Transform>,
    q: DVector<f64>,
    /// Residual at q (None: undefined there).
    r: Option<DVector<f64>>,
    m: usize,
    /// Norm of the residual at the start (for the rejection vector).
    norm0: f64,
    q_scale: Vec<f64>,
    fd_step: f64,
    f: RefCell<Residual<'a>>,
    evals: Cell<usize>,
}

impl Problem<'_> {
    fn x_of(&self, q: &DVector<f64>) -> Vec<f64> {
        q.iter().zip(&self.tr).map(|(qi, t)| t.to_x(*qi)).collect()
    }

    /// The user's residual at physical x: None if undefined, of the wrong length or not finite.
    fn eval_x(&self, x: &[f64]) -> Option<DVector<f64>> {
        self.evals.set(self.evals.get() + 1);
        let r = (self.f.borrow_mut())(x)?;
        (r.len() == self.m && r.iter().all(|v| v.is_finite())).then(|| DVector::from_vec(r))
    }

    fn fd_h(&self, c: usize, qc: f64) -> f64 {
        let s = if self.tr[c].saturated() { 1.0 } else { self.q_scale[c] };
        self.fd_step * qc.abs().max(s)
    }
}

impl LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;

    fn set_params(&mut self, q: &DVector<f64>) {
        self.q.copy_from(q);
        let x = self.x_of(q);
        self.r = self.eval_x(&x);
    }

    fn params(&self) -> DVector<f64> {
        self.q.clone()
    }

    fn residuals(&self) -> Option<DVector<f64>> {
        match &self.r {
            Some(r) => Some(r.clone()),
            // Undefined trial point: a residual the trust-region test rejects (‖r‖ = 100‖r_start‖).
            None => {
                let c = if self.norm0 > 0.0 { 100.0 * self.norm0 / (self.m as f64).sqrt() } else { 1.0 };
                Some(DVector::from_element(self.m, c))
            }
        }
    }

    fn jacobian(&self) -> Option<DMatrix<f64>> {
        let r = self.r.as_ref()?;
        let n = self.q.len();
        let mut j = DMatrix::zeros(self.m, n);
        for c in 0..n {
            let h = self.fd_h(c, self.q[c]);
            let mut col = None;
            for sign in [1.0, -1.0] {
                let mut qp = self.q.clone();
                qp[c] += sign * h;
                if let Some(rp) = self.eval_x(&self.x_of(&qp)) {
                    col = Some((rp - r) / (sign * h));
                    break;
                }
            }
            j.set_column(c, &col?);
        }
        Some(j)
    }
}

fn termination_text(t: &TerminationReason) -> String {
    match t {
        TerminationReason::User("jacobian") => "stopped: the residual was undefined at every finite-difference point (User(\"jacobian\"))".into(),
        TerminationReason::Converged { ftol, xtol } => format!("converged (ftol: {ftol}, xtol: {xtol})"),
        other => format!("{other:?}"),
    }
}

/// Why a fit cannot start.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum FitError {
    #[error("fit: no free parameters")]
    NoParameters,
    /// A free parameter's start or bounds (empty, not numbers, start outside or on a bound); names it.
    #[error("fit: parameter '{name}': {problem}")]
    Parameter { name: String, problem: String },
    #[error("fit: parameter '{0}' is listed twice")]
    Twice(String),
    #[error("fit: the residual is undefined at the start values")]
    UndefinedStart,
    #[error("fit: residual {index} is {value} at the start values")]
    NonFiniteStart { index: usize, value: f64 },
    #[error("fit: {residuals} residuals for {parameters} free parameters (need N >= p)")]
    TooFewResiduals { residuals: usize, parameters: usize },
    #[error("fit: the residual is undefined at the final point")]
    UndefinedEnd,
}

fn check_params(params: &[FreeParam]) -> Result<(), FitError> {
    if params.is_empty() {
        return Err(FitError::NoParameters);
    }
    for p in params {
        let bad = |problem: String| Err(FitError::Parameter { name: p.name.clone(), problem });
        if p.min.is_nan() || p.max.is_nan() || !p.start.is_finite() {
            return bad(format!("start {} and bounds [{}, {}] must be numbers", p.start, p.min, p.max));
        }
        if p.min >= p.max {
            return bad(format!("empty bounds [{}, {}] (a fixed parameter is not free)", p.min, p.max));
        }
        if p.start < p.min || p.start > p.max {
            return bad(format!("start {} is outside its bounds [{}, {}]", p.start, p.min, p.max));
        }
        if p.start == p.min || p.start == p.max {
            return bad(format!("start {} is on its bound of [{}, {}]; start strictly inside", p.start, p.min, p.max));
        }
    }
    let mut names: Vec<&str> = params.iter().map(|p| p.name.as_str()).collect();
    names.sort_unstable();
    if let Some(w) = names.windows(2).find(|w| w[0] == w[1]) {
        return Err(FitError::Twice(w[0].to_string()));
    }
    Ok(())
}

fn rms(r: &DVector<f64>) -> f64 {
    (r.norm_squared() / r.len() as f64).sqrt()
}

/// Fits the free parameters with the default [`FitOptions`]. `residual` maps physical parameter values (in the
/// order of `params`) to the residual vector (model − measurement), or None where it is undefined.
pub fn fit(params: &[FreeParam], residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>) -> Result<FitResult, FitError> {
    fit_with(params, residual, &FitOptions::default())
}

/// [`fit`] with explicit tolerances.
pub fn fit_with(params: &[FreeParam], residual: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>, opt: &FitOptions) -> Result<FitResult, FitError> {
    check_params(params)?;
    let p = params.len();
    let tr: Vec<Transform> = params.iter().map(Transform::of).collect();
    let x0: Vec<f64> = params.iter().map(|fp| fp.start).collect();
    let q0 = DVector::from_iterator(p, params.iter().zip(&tr).map(|(fp, t)| t.to_q(fp.start)));
    let q_scale: Vec<f64> = q0.iter().map(|q| if *q != 0.0 { q.abs() } else { 1.0 }).collect();

    let mut problem =
        Problem { tr: tr.clone(), q: q0.clone(), r: None, m: 0, norm0: 0.0, q_scale, fd_step: opt.fd_step, f: RefCell::new(residual), evals: Cell::new(0) };
    // Start: the residual must be defined; it fixes N.
    problem.evals.set(1);
    let r0 = (problem.f.borrow_mut())(&x0).ok_or(FitError::UndefinedStart)?;
    if let Some(i) = r0.iter().position(|v| !v.is_finite()) {
        return Err(FitError::NonFiniteStart { index: i, value: r0[i] });
    }
    let m = r0.len();
    if m < p {
        return Err(FitError::TooFewResiduals { residuals: m, parameters: p });
    }
    let r0 = DVector::from_vec(r0);
    problem.m = m;
    problem.norm0 = r0.norm();
    let rms_before = rms(&r0);
    problem.r = Some(r0);

    let lm = LevenbergMarquardt::new().with_ftol(opt.ftol).with_xtol(opt.xtol).with_gtol(opt.gtol).with_patience(opt.patience);
    let (mut problem, report) = lm.minimize(problem);
    let converged = report.termination.was_successful();
    let mut termination = termination_text(&report.termination);

    // The crate leaves the problem at the best accepted point; re-evaluate there if the last call was a trial.
    let qf = problem.q.clone();
    let xf = problem.x_of(&qf);
    if problem.r.is_none() {
        problem.set_params(&qf);
    }
    let rf = problem.r.clone().ok_or(FitError::UndefinedEnd)?;
    let rms_after = rms(&rf);

    // Jacobian in physical units at the final point (forward differences, inward at a bound).
    let mut jx = DMatrix::zeros(m, p);
    let mut at_bound = Vec::new();
    for c in 0..p {
        let fp = &params[c];
        let width = fp.max - fp.min;
        let mut h = opt.fd_step * xf[c].abs().max(fp.start.abs());
        if width.is_finite() {
            h = h.min(opt.fd_step * width).max(opt.fd_step * 1e-3 * width);
        }
        if h == 0.0 {
            h = opt.fd_step;
        }
        let tol = 1e-6 * if width.is_finite() { width } else { xf[c].abs().max(fp.start.abs()) };
        if xf[c] - fp.min <= tol || fp.max - xf[c] <= tol {
            at_bound.push(fp.name.clone());
        }
        let mut col = None;
        for sign in if xf[c] + h > fp.max { [-1.0, 1.0] } else { [1.0, -1.0] } {
            let mut xp = xf.clone();
            xp[c] += sign * h;
            if xp[c] < fp.min || xp[c] > fp.max {
                continue;
            }
            if let Some(rp) = problem.eval_x(&xp) {
                col = Some((rp - &rf) / (sign * h));
                break;
            }
        }
        match col {
            Some(col) => jx.set_column(c, &col),
            None => {
                termination.push_str(&format!("; no covariance: residual undefined next to '{}'", fp.name));
                jx.fill(f64::NAN);
                break;
            }
        }
    }
    if !at_bound.is_empty() {
        termination.push_str(&format!("; on a bound (σ indicative only): {}", at_bound.join(", ")));
    }

    let sigma2 = if m > p { rf.norm_squared() / (m - p) as f64 } else { f64::NAN };
    let (cov, rank_note) = covariance(&jx, sigma2);
    if let Some(note) = rank_note {
        termination.push_str(&format!("; {note}"));
    }
    let mut std_dev: Vec<f64> = (0..p).map(|i| cov[(i, i)].max(0.0).sqrt()).collect();
    // A parameter the residual does not depend on at all (e.g. a key the switched-on effect bypasses): the LM may
    // have let it drift anywhere; put it back at its start (the residual is the same) with an unbounded σ.
    let mut xf = xf;
    let inert: Vec<usize> = (0..p).filter(|&c| jx.column(c).iter().all(|v| *v == 0.0)).collect();
    for &c in &inert {
        xf[c] = params[c].start;
        std_dev[c] = f64::INFINITY;
    }
    if !inert.is_empty() {
        let names: Vec<&str> = inert.iter().map(|&c| params[c].name.as_str()).collect();
        termination.push_str(&format!("; no effect on the residual, left at the start (not identifiable): {}", names.join(", ")));
    }
    let correlation =
        (0..p).map(|i| (0..p).map(|k| if i == k && std_dev[i] > 0.0 { 1.0 } else { cov[(i, k)] / (std_dev[i] * std_dev[k]) }).collect()).collect();

    Ok(FitResult {
        names: params.iter().map(|fp| fp.name.clone()).collect(),
        values: xf,
        std_dev,
        rms_before,
        rms_after,
        evaluations: problem.evals.get(),
        termination,
        converged,
        correlation,
    })
}

/// σ̂²(JᵀJ)⁻¹ through the SVD of J (pseudo-inverse below a relative singular-value threshold of 1e-12).
pub(crate) fn covariance(j: &DMatrix<f64>, sigma2: f64) -> (DMatrix<f64>, Option<String>) {
    let p = j.ncols();
    if j.iter().any(|v| !v.is_finite()) {
        return (DMatrix::from_element(p, p, f64::NAN), None);
    }
    // Column scaling keeps the SVD threshold meaningful when parameters differ by orders of magnitude.
    let scale: Vec<f64> = (0..p).map(|c| j.column(c).norm()).map(|s| if s > 0.0 { s } else { 1.0 }).collect();
    let mut js = j.clone();
    for (c, s) in scale.iter().enumerate() {
        js.column_mut(c).scale_mut(1.0 / s);
    }
    let svd = js.svd(false, true);
    let v_t = svd.v_t.expect("v_t requested");
    let smax = svd.singular_values.max();
    let mut inv = DMatrix::zeros(p, p);
    let mut rank = 0;
    for (k, s) in svd.singular_values.iter().enumerate() {
        if *s > 1e-12 * smax {
            rank += 1;
            let v = v_t.row(k).transpose();
            inv += (&v * v.transpose()) / (s * s);
        }
    }
    for a in 0..p {
        for b in 0..p {
            inv[(a, b)] *= sigma2 / (scale[a] * scale[b]);
        }
    }
    let note = (rank < p).then(|| format!("JᵀJ has rank {rank} < {p}: some parameters are not identifiable (pseudo-inverse)"));
    (inv, note)
}

/// ∂ŷ/∂θ at θ (ŷ(θ) = `y_at`) by forward differences of 1e-4 relative, backward where that would cross the
/// upper bound (a parameter a fit drove there).
pub fn forward_jacobian(model: &dyn Fn(&[f64]) -> Option<Vec<f64>>, theta: &[f64], free: &[FreeParam], y_at: &[f64]) -> Option<Vec<DVector<f64>>> {
    (0..theta.len())
        .map(|i| {
            let h = 1e-4 * theta[i].abs().max(1e-6);
            let h = if theta[i] + h > free[i].max { -h } else { h };
            let mut th = theta.to_vec();
            th[i] += h;
            let yi = model(&th)?;
            Some(DVector::from_iterator(y_at.len(), yi.iter().zip(y_at).map(|(a, b)| (a - b) / h)))
        })
        .collect()
}
