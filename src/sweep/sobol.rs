//! Variance-based (Sobol) sensitivity indices from a Saltelli design (`Design::Saltelli`): with f evaluated on
//! the base sets A and B of N points and on each A_B^(i) (A with factor i's column from B), the estimators of
//! Saltelli et al. (2010, Computer Physics Communications 181, 259–270, table 2): the first-order index
//! S_i = (1/N) Σ (f(B) − f̄)(f(A_B^(i)) − f(A)) / V (f̄ the mean over A and B), and Jansen's total index S_Ti = (1/2N) Σ (f(A) − f(A_B^(i)))² / V,
//! V the variance of f over A and B together. S_i is the share of the variance factor i explains alone, S_Ti the
//! share it takes part in, interactions included.

/// First-order and total indices of each factor.
#[derive(Debug, Clone, PartialEq)]
pub struct Indices {
    pub first: Vec<f64>,
    pub total: Vec<f64>,
}

/// The indices of `k` factors from the values `y` of a Saltelli design's points in its order (A, B, then each
/// A_B^(i)); None when `y` is not N (k + 2) values or has no variance.
pub fn indices(k: usize, y: &[f64]) -> Option<Indices> {
    if k == 0 || y.is_empty() || !y.len().is_multiple_of(k + 2) {
        return None;
    }
    let n = y.len() / (k + 2);
    let (a, b) = (&y[..n], &y[n..2 * n]);
    let both = &y[..2 * n];
    let mean = both.iter().sum::<f64>() / both.len() as f64;
    let v = both.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / both.len() as f64;
    if !(v > 0.0) {
        return None;
    }
    let (mut first, mut total) = (Vec::with_capacity(k), Vec::with_capacity(k));
    for i in 0..k {
        let ab = &y[(2 + i) * n..(3 + i) * n];
        // f(B) about the mean: the estimator's mean term vanishes only on average, and a load of 4 kN varying by
        // a few newtons would drown its index in it.
        first.push(b.iter().zip(ab).zip(a).map(|((fb, fab), fa)| (fb - mean) * (fab - fa)).sum::<f64>() / n as f64 / v);
        total.push(a.iter().zip(ab).map(|(fa, fab)| (fa - fab).powi(2)).sum::<f64>() / (2 * n) as f64 / v);
    }
    Some(Indices { first, total })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sweep::design::points;
    use crate::sweep::factor::{Factor, Kind, Level, Target};
    use crate::sweep::spec::Design;
    use std::f64::consts::PI;

    #[test]
    fn the_ishigami_functions_indices_are_its_closed_form_ones() {
        // f = sin x1 + a sin² x2 + b x3⁴ sin x1 on U(−π, π)³, a = 7, b = 0.1 (Ishigami and Homma 1990); closed
        // form: V = a²/8 + bπ⁴/5 + b²π⁸/18 + 1/2, V1 = (1 + bπ⁴/5)²/2, V2 = a²/8, V13 = b²π⁸ (1/18 − 1/50).
        let (a, b) = (7.0, 0.1);
        let v = a * a / 8.0 + b * PI.powi(4) / 5.0 + b * b * PI.powi(8) / 18.0 + 0.5;
        let (v1, v2, v13) = ((1.0 + b * PI.powi(4) / 5.0).powi(2) / 2.0, a * a / 8.0, b * b * PI.powi(8) * (1.0 / 18.0 - 1.0 / 50.0));
        let expected_first = [v1 / v, v2 / v, 0.0];
        let expected_total = [(v1 + v13) / v, v2 / v, v13 / v];
        let x = |key: &str| Factor { key: key.into(), target: Target::Vehicle, kind: Kind::Uniform { lo: -PI, hi: PI } };
        let pts = points(&Design::Saltelli { samples: 20_000, seed: 5 }, &[x("x1"), x("x2"), x("x3")]);
        let num = |l: &Level| if let Level::Number(v) = l { *v } else { unreachable!() };
        // Shifted by 1e4: the indices do not depend on the mean.
        let y: Vec<f64> = pts.iter().map(|p| 1e4 + num(&p[0]).sin() + a * num(&p[1]).sin().powi(2) + b * num(&p[2]).powi(4) * num(&p[0]).sin()).collect();
        let s = indices(3, &y).unwrap();
        for i in 0..3 {
            assert!((s.first[i] - expected_first[i]).abs() < 0.03, "S{} = {} against {}", i + 1, s.first[i], expected_first[i]);
            assert!((s.total[i] - expected_total[i]).abs() < 0.03, "ST{} = {} against {}", i + 1, s.total[i], expected_total[i]);
        }
    }
}
