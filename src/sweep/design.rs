//! The design points of a sweep: each a value per factor, in the spec's factor order. Drawn from the design's
//! seed alone (ChaCha8, factor by factor), so the same spec gives the same points on any machine.

use super::factor::{Factor, Level};
use super::spec::Design;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

pub fn points(design: &Design, factors: &[Factor]) -> Vec<Vec<Level>> {
    match design {
        Design::FullFactorial => full_factorial(factors),
        Design::LatinHypercube { samples, seed } => from_probabilities(factors, &latin_hypercube(factors.len(), *samples, *seed)),
        Design::MonteCarlo { samples, seed } => from_probabilities(factors, &uniform(factors.len(), *samples, *seed)),
        Design::Saltelli { samples, seed } => from_probabilities(factors, &saltelli(factors.len(), *samples, *seed)),
    }
}

/// Per factor, `n` independent probabilities.
fn uniform(factors: usize, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..factors).map(|_| (0..n).map(|_| rng.random::<f64>()).collect()).collect()
}

/// Saltelli's points for `k` factors from `n` base samples: the rows of A, then of B, then of each A_B^(i) (A with
/// column i from B); `sobol::indices` reads them back in that order.
fn saltelli(k: usize, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let both = uniform(k, 2 * n, seed);
    let (a, b): (Vec<&[f64]>, Vec<&[f64]>) = both.iter().map(|col| col.split_at(n)).unzip();
    (0..k)
        .map(|j| {
            let mut col = Vec::with_capacity(n * (k + 2));
            col.extend_from_slice(a[j]);
            col.extend_from_slice(b[j]);
            for i in 0..k {
                col.extend_from_slice(if i == j { b[j] } else { a[j] });
            }
            col
        })
        .collect()
}

/// Every combination of the levels, the first factor varying slowest (no factor: one point, the spec as is).
fn full_factorial(factors: &[Factor]) -> Vec<Vec<Level>> {
    let levels: Vec<&[Level]> = factors.iter().map(|f| f.levels().expect("lists only, checked with the spec")).collect();
    let count: usize = levels.iter().map(|l| l.len()).product();
    (0..count)
        .map(|mut k| {
            let mut point = vec![Level::Number(0.0); levels.len()];
            for (j, l) in levels.iter().enumerate().rev() {
                point[j] = l[k % l.len()].clone();
                k /= l.len();
            }
            point
        })
        .collect()
}

/// Per factor, `n` probabilities: one in each of `n` strata of equal width, the strata in random order.
fn latin_hypercube(factors: usize, n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..factors)
        .map(|_| {
            let mut strata: Vec<usize> = (0..n).collect();
            // Fisher–Yates.
            for i in (1..n).rev() {
                strata.swap(i, rng.random_range(0..=i));
            }
            strata.iter().map(|&s| (s as f64 + rng.random::<f64>()) / n as f64).collect()
        })
        .collect()
}

/// The points of per-factor probabilities `u[factor][point]`.
fn from_probabilities(factors: &[Factor], u: &[Vec<f64>]) -> Vec<Vec<Level>> {
    let n = u.first().map_or(0, Vec::len);
    (0..n).map(|k| factors.iter().zip(u).map(|(f, col)| f.at(col[k])).collect()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::factor::{Kind, Target};

    fn uniform(key: &str) -> Factor {
        Factor { key: key.into(), target: Target::Vehicle, kind: Kind::Uniform { lo: 0.0, hi: 1.0 } }
    }

    #[test]
    fn a_latin_hypercube_has_one_point_in_every_stratum_of_every_factor() {
        let n = 50;
        let pts = points(&Design::LatinHypercube { samples: n, seed: 3 }, &[uniform("a"), uniform("b")]);
        for j in 0..2 {
            let mut strata: Vec<usize> = pts.iter().map(|p| if let Level::Number(x) = p[j] { (x * n as f64) as usize } else { unreachable!() }).collect();
            strata.sort();
            assert_eq!(strata, (0..n).collect::<Vec<_>>(), "factor {j}");
        }
    }

    #[test]
    fn a_full_factorial_enumerates_every_combination_once() {
        let f =
            |key: &str, n: usize| Factor { key: key.into(), target: Target::Vehicle, kind: Kind::Levels((0..n).map(|i| Level::Number(i as f64)).collect()) };
        let pts = points(&Design::FullFactorial, &[f("a", 3), f("b", 4)]);
        assert_eq!(pts.len(), 12);
        let mut seen: Vec<String> = pts.iter().map(|p| format!("{}-{}", p[0], p[1])).collect();
        seen.dedup();
        assert_eq!(seen.len(), 12);
        assert_eq!(pts[1], vec![Level::Number(0.0), Level::Number(1.0)], "the last factor varies fastest");
    }

    #[test]
    fn a_truncated_normal_stays_within_its_bounds_and_centres_on_its_mean() {
        let f = Factor { key: "m".into(), target: Target::Vehicle, kind: Kind::Normal { mean: 10.0, std: 2.0, min: 8.0, max: 11.0 } };
        let pts = points(&Design::MonteCarlo { samples: 4000, seed: 9 }, &[f]);
        let x: Vec<f64> = pts.iter().map(|p| if let Level::Number(x) = p[0] { x } else { unreachable!() }).collect();
        assert!(x.iter().all(|v| (8.0..=11.0).contains(v)));
        // The mean of N(10, 2) truncated to [8, 11]: μ + σ (φ(α) − φ(β)) / (Φ(β) − Φ(α)), α = −1, β = 0.5.
        let (phi, cdf) =
            (|z: f64| (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt(), |z: f64| 0.5 * (1.0 + statrs::function::erf::erf(z / 2f64.sqrt())));
        let expected = 10.0 + 2.0 * (phi(-1.0) - phi(0.5)) / (cdf(0.5) - cdf(-1.0));
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        assert!((mean - expected).abs() < 0.03, "{mean} against {expected}");
    }
}
