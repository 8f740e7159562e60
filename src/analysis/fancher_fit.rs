//! Identification of a Fancher hysteresis loop (Fancher et al., SAE 800905, 1980; docs/physics.md §3.3; thesis
//! ch. 5, ref. 119: He, Guo, Guan, Peng 2013) from samples (x_i, y_i) along a measured path, two ways:
//!
//! **One-shot** (the thesis's method): all envelope coefficients and β at once by Levenberg–Marquardt on the
//! residual of the recursion run along the measured x-sequence,
//!   r_i(θ) = ŷ_i(θ) − y_i,  ŷ = `fancher::run`(Envelopes{mid, height}, β, x),
//!   y_mid(x) = Σ_{j≤m} a_j x^j,  h(x) = Σ_{j≤k} b_j x^j,  upper/lower = y_mid ± h/2,
//!   θ = (a_0..a_m, b_0..b_k, β), β > 0 (log transform), the coefficients unbounded (`analysis::fit`).
//! Every sample informs every parameter, the transitions after the reversals included, and the estimate is the
//! maximum-likelihood one for white Gaussian noise on y.
//!
//! **Step by step** (common engineering practice, for comparison): (1) envelopes from the branch data far from
//! reversals: a sample is "settled" when x has moved at least `settle` since the last reversal (or the start);
//! settled samples of rising x belong to the upper envelope, of falling x to the lower; one linear least-squares
//! fit y = y_mid(x) ± h(x)/2 over both sets gives (a, b). (2) β alone by a 1-D LM fit of the recursion with
//! those envelopes fixed. It discards the transition data in (1) and leaves a bias of about
//! exp(−settle/β)·(gap at the reversal) in the envelopes, which (2) then absorbs into β; its uncertainties
//! ignore the envelope–β correlation (block-diagonal, reported as such).
//!
//! Limits: polynomial envelopes in the raw x (monomials; keep degrees low or x near [−1, 1]·scale); the
//! recursion starts on the midline at the first sample, as `fancher::run` does; noise on x (spurious reversals)
//! is not modelled: filter x first.

use crate::analysis::error::AnalysisError;
use crate::analysis::fit::{covariance, fit, FitResult, FreeParam};
use crate::analysis::metrics::rms;
use crate::model::effects::fancher::{self, Envelopes};
use nalgebra::{DMatrix, DVector};

/// Fitted envelopes and β, with the detail of the fit (names `mid[j]`, `height[j]`, `beta`).
#[derive(Debug, Clone, PartialEq)]
pub struct FancherFit {
    pub envelopes: Envelopes,
    pub beta: f64,
    pub result: FitResult,
}

fn names(m: usize, k: usize) -> Vec<String> {
    let mut n: Vec<String> = (0..m).map(|j| format!("mid[{j}]")).collect();
    n.extend((0..k).map(|j| format!("height[{j}]")));
    n.push("beta".into());
    n
}

fn check_data(x: &[f64], y: &[f64]) -> Result<(), AnalysisError> {
    if x.len() != y.len() {
        return Err(format!("fancher fit: {} x samples but {} y samples", x.len(), y.len()).into());
    }
    if let Some(i) = x.iter().zip(y).position(|(a, b)| !a.is_finite() || !b.is_finite()) {
        return Err(format!("fancher fit: sample {i} is not finite").into());
    }
    Ok(())
}

fn residual_of(env: &Envelopes, beta: f64, x: &[f64], y: &[f64]) -> Vec<f64> {
    fancher::run(env, beta, x).iter().zip(y).map(|(m, d)| m - d).collect()
}

/// One-shot fit of all coefficients and β from `start` (degrees are the start's lengths − 1).
pub fn fit_one_shot(x: &[f64], y: &[f64], start: &Envelopes, beta_start: f64) -> Result<FancherFit, AnalysisError> {
    check_data(x, y)?;
    let (m, k) = (start.mid.len(), start.height.len());
    if m == 0 || k == 0 {
        return Err("fancher fit: the start needs at least one mid and one height coefficient".into());
    }
    let mut params: Vec<FreeParam> = Vec::new();
    for (n, v) in names(m, k).into_iter().zip(start.mid.iter().chain(&start.height)) {
        params.push(FreeParam::free(n, *v));
    }
    params.push(FreeParam::positive("beta", beta_start));
    let split = |p: &[f64]| (Envelopes { mid: p[..m].to_vec(), height: p[m..m + k].to_vec() }, p[m + k]);
    let mut residual = |p: &[f64]| {
        let (env, beta) = split(p);
        Some(residual_of(&env, beta, x, y))
    };
    let result = fit(&params, &mut residual).map_err(|e| format!("fancher one-shot {e}"))?;
    let (envelopes, beta) = split(&result.values);
    Ok(FancherFit { envelopes, beta, result })
}

/// Step-by-step fit: envelopes of degrees `mid_degree`, `height_degree` from the samples at least `settle`
/// (x units) past a reversal, then β by a 1-D fit started at settle/3.
pub fn fit_step_by_step(x: &[f64], y: &[f64], mid_degree: usize, height_degree: usize, settle: f64) -> Result<FancherFit, AnalysisError> {
    check_data(x, y)?;
    if settle.is_nan() || settle <= 0.0 {
        return Err(format!("fancher step-by-step: settle distance {settle} must be positive").into());
    }
    let (m, k) = (mid_degree + 1, height_degree + 1);
    // (1) classify the settled samples.
    let mut rows: Vec<(f64, f64, f64)> = Vec::new(); // (x, y, ±1/2)
    let (mut n_up, mut n_lo) = (0, 0);
    if let Some(&x0) = x.first() {
        let mut rev = x0;
        let mut rising = true;
        for i in 1..x.len() {
            let dx = x[i] - x[i - 1];
            if dx == 0.0 {
                continue;
            }
            if (dx > 0.0) != rising {
                rising = dx > 0.0;
                rev = x[i - 1];
            }
            if (x[i] - rev).abs() >= settle {
                rows.push((x[i], y[i], if rising { 0.5 } else { -0.5 }));
                if rising {
                    n_up += 1
                } else {
                    n_lo += 1
                }
            }
        }
    }
    if n_up < k.max(1) || n_lo < k.max(1) || rows.len() < m + k + 1 {
        return Err(format!(
            "fancher step-by-step: {n_up} rising and {n_lo} falling samples are {settle} past a reversal; too few for degrees {mid_degree}/{height_degree} (lower the settle distance)"
        ).into());
    }
    let a = DMatrix::from_fn(rows.len(), m + k, |r, c| {
        let (xi, _, s) = rows[r];
        if c < m {
            xi.powi(c as i32)
        } else {
            s * xi.powi((c - m) as i32)
        }
    });
    let b = DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
    // Column-scaled SVD solve (monomials of small x differ by orders of magnitude).
    let scale: Vec<f64> = (0..m + k).map(|c| a.column(c).norm()).map(|s| if s > 0.0 { s } else { 1.0 }).collect();
    let mut a_s = a.clone();
    for (c, s) in scale.iter().enumerate() {
        a_s.column_mut(c).scale_mut(1.0 / s);
    }
    let sol = a_s.svd(true, true).solve(&b, 1e-12).map_err(|e| format!("fancher step-by-step: {e}"))?;
    let coef: Vec<f64> = sol.iter().zip(&scale).map(|(v, s)| v / s).collect();
    let lin_res = &a * DVector::from_vec(coef.clone()) - &b;
    let dof = rows.len().saturating_sub(m + k).max(1);
    let (cov_env, _) = covariance(&a, lin_res.norm_squared() / dof as f64);
    let envelopes = Envelopes { mid: coef[..m].to_vec(), height: coef[m..].to_vec() };

    // (2) β alone.
    let beta0 = settle / 3.0;
    let mut residual = |p: &[f64]| Some(residual_of(&envelopes, p[0], x, y));
    let r_beta = fit(&[FreeParam::positive("beta", beta0)], &mut residual).map_err(|e| format!("fancher step-by-step β {e}"))?;
    let beta = r_beta.values[0];

    let n = m + k + 1;
    let mut values = coef;
    values.push(beta);
    let mut std_dev: Vec<f64> = (0..m + k).map(|i| cov_env[(i, i)].max(0.0).sqrt()).collect();
    std_dev.push(r_beta.std_dev[0]);
    let correlation = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| match (i < m + k, j < m + k) {
                    _ if i == j => 1.0,
                    (true, true) => cov_env[(i, j)] / (std_dev[i] * std_dev[j]),
                    _ => 0.0,
                })
                .collect()
        })
        .collect();
    let rms_before = rms(&residual_of(&envelopes, beta0, x, y));
    let result = FitResult {
        names: names(m, k),
        values,
        std_dev,
        rms_before,
        rms_after: r_beta.rms_after,
        evaluations: r_beta.evaluations,
        termination: format!(
            "step by step: envelopes by linear least squares from {n_up} rising and {n_lo} falling samples ≥ {settle} past a reversal; β by 1-D fit: {} (envelope–β correlation not estimated)",
            r_beta.termination
        ),
        converged: r_beta.converged,
        correlation,
    };
    Ok(FancherFit { envelopes, beta, result })
}
