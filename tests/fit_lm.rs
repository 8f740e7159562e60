//! The generic bounded LM fitter (`analysis::fit`) against closed-form problems:
//! - exponential decay y = a·exp(−b t) + ε, ε ~ N(0, σ²) (seeded): the estimates lie within 3σ̂ of the truth,
//!   and the reported σ̂ agree with the spread of the estimates over 20 noise seeds within a factor 1.5
//!   (the asymptotic covariance σ²(JᵀJ)⁻¹ is exact for a linear model and close for this one at this noise);
//! - an optimum outside the box converges to the bound (logistic and log transforms);
//! - an undefined residual at trial points (a "diverged simulation") does not stop the fit; at the start it is
//!   an error; bad parameter lists give errors naming the parameter.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr_free::normal;
use wheelload::analysis::fit::{fit, FitError, FreeParam};

/// Standard normal samples by Box–Muller (rand 0.9 without rand_distr).
mod rand_distr_free {
    use rand::Rng;
    pub fn normal(rng: &mut impl Rng) -> f64 {
        let u1: f64 = rng.random::<f64>().max(1e-300);
        let u2: f64 = rng.random();
        (-2.0 * u1.ln()).sqrt() * (2.0 * std::f64::consts::PI * u2).cos()
    }
}

const A: f64 = 2.0;
const B: f64 = 0.7;
const SIGMA: f64 = 0.02;

fn data(seed: u64) -> (Vec<f64>, Vec<f64>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let t: Vec<f64> = (0..60).map(|k| k as f64 * 0.1).collect();
    let y = t.iter().map(|t| A * (-B * t).exp() + SIGMA * normal(&mut rng)).collect();
    (t, y)
}

fn decay_residual<'a>(t: &'a [f64], y: &'a [f64]) -> impl FnMut(&[f64]) -> Option<Vec<f64>> + 'a {
    move |p: &[f64]| Some(t.iter().zip(y).map(|(t, y)| p[0] * (-p[1] * t).exp() - y).collect())
}

fn std(v: &[f64]) -> f64 {
    let m = v.iter().sum::<f64>() / v.len() as f64;
    (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt()
}

#[test]
fn exponential_decay_recovered_within_3_sigma_and_sigma_matches_the_spread() {
    let params = [FreeParam::positive("a", 1.0), FreeParam::new("b", 0.2, 0.0, 5.0)];
    let (mut ea, mut eb, mut sa, mut sb) = (vec![], vec![], vec![], vec![]);
    for seed in 0..20 {
        let (t, y) = data(seed);
        let r = fit(&params, &mut decay_residual(&t, &y)).unwrap();
        assert!(r.converged, "seed {seed}: {}", r.termination);
        let (a, b) = (r.values[0], r.values[1]);
        assert!((a - A).abs() < 3.0 * r.std_dev[0], "seed {seed}: a = {a} ± {}", r.std_dev[0]);
        assert!((b - B).abs() < 3.0 * r.std_dev[1], "seed {seed}: b = {b} ± {}", r.std_dev[1]);
        assert!((r.rms_after / SIGMA - 1.0).abs() < 0.3, "rms {} vs noise {SIGMA}", r.rms_after);
        assert!(r.rms_before > 10.0 * r.rms_after);
        assert!(r.correlation[0][1] > 0.0 && r.correlation[0][1] < 1.0, "a and b correlate positively");
        ea.push(a);
        eb.push(b);
        sa.push(r.std_dev[0]);
        sb.push(r.std_dev[1]);
    }
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let (spread_a, spread_b) = (std(&ea), std(&eb));
    let (sig_a, sig_b) = (mean(&sa), mean(&sb));
    println!("a: spread {spread_a:.3e}, mean σ̂ {sig_a:.3e}; b: spread {spread_b:.3e}, mean σ̂ {sig_b:.3e}");
    for (spread, sig, n) in [(spread_a, sig_a, "a"), (spread_b, sig_b, "b")] {
        let ratio = spread / sig;
        assert!((1.0 / 1.5..1.5).contains(&ratio), "{n}: spread/σ̂ = {ratio}");
    }
}

#[test]
fn optimum_outside_the_box_converges_to_the_bound() {
    let (t, y) = data(1);
    // b is capped below its true value 0.7: the fit ends on the cap, a compensates.
    let params = [FreeParam::positive("a", 1.0), FreeParam::new("b", 0.2, 0.0, 0.5)];
    let r = fit(&params, &mut decay_residual(&t, &y)).unwrap();
    println!("{r}");
    assert!(r.values[1] <= 0.5 && r.values[1] > 0.5 - 1e-4, "b = {}", r.values[1]);
    assert!(r.termination.contains("on a bound") && r.termination.contains('b'), "{}", r.termination);
    // a is the least-squares a for b = 0.5 (closed form: Σ y e / Σ e²).
    let e: Vec<f64> = t.iter().map(|t| (-0.5 * t).exp()).collect();
    let a_ls = e.iter().zip(&y).map(|(e, y)| e * y).sum::<f64>() / e.iter().map(|e| e * e).sum::<f64>();
    assert!((r.values[0] - a_ls).abs() < 1e-3 * a_ls, "a = {} vs {a_ls}", r.values[0]);

    // Log transform: a positive constant fitted to data of mean −1 goes to 0.
    let mut res = |p: &[f64]| Some((0..10).map(|k| p[0] - (-1.0 + 0.01 * k as f64)).collect());
    let r = fit(&[FreeParam::positive("c", 2.0)], &mut res).unwrap();
    assert!(r.values[0] > 0.0 && r.values[0] < 1e-4, "c = {}", r.values[0]);
}

#[test]
fn undefined_residuals_at_trial_points_are_refused_steps() {
    let (t, y) = data(2);
    // A "simulation" that diverges for b > 0.75 or a > 2.5, just beyond the optimum: the first steps from a
    // far start overshoot into it.
    let mut undefined = 0;
    let mut res = |p: &[f64]| {
        if p[1] > 0.75 || p[0] > 2.5 {
            undefined += 1;
            return None;
        }
        decay_residual(&t, &y)(p)
    };
    let params = [FreeParam::positive("a", 0.3), FreeParam::new("b", 0.05, 0.0, 5.0)];
    let r = fit(&params, &mut res).unwrap();
    println!("{r}\nundefined evaluations: {undefined}");
    assert!(undefined > 0, "the test must hit the undefined region");
    assert!(r.converged, "{}", r.termination);
    let reference = fit(&params, &mut decay_residual(&t, &y)).unwrap();
    for k in 0..2 {
        assert!((r.values[k] - reference.values[k]).abs() < 1e-3 * reference.std_dev[k], "{k}: {} vs {}", r.values[k], reference.values[k]);
    }
    // Undefined at the start: an error, not a result.
    let mut never = |_: &[f64]| None;
    let e = fit(&params, &mut never).unwrap_err();
    assert_eq!(e, FitError::UndefinedStart);
}

#[test]
fn bad_parameter_lists_are_errors_naming_the_parameter() {
    let mut res = |p: &[f64]| Some(vec![p[0] - 1.0]);
    assert_eq!(fit(&[], &mut res).unwrap_err(), FitError::NoParameters);
    let e = fit(&[FreeParam::new("spring", 5.0, 0.0, 2.0)], &mut res).unwrap_err();
    assert!(matches!(&e, FitError::Parameter { name, problem } if name == "spring" && problem.contains("outside")), "{e}");
    let e = fit(&[FreeParam::positive("fc", 0.0)], &mut res).unwrap_err();
    assert!(matches!(&e, FitError::Parameter { name, problem } if name == "fc" && problem.contains("bound")), "{e}");
    let mut two = |p: &[f64]| Some(vec![p[0] - 1.0]);
    let e = fit(&[FreeParam::free("u", 0.0), FreeParam::free("v", 0.0)], &mut two).unwrap_err();
    assert_eq!(e, FitError::TooFewResiduals { residuals: 1, parameters: 2 });
    assert!(e.to_string().contains("1 residuals for 2 free parameters"), "{e}");
}
