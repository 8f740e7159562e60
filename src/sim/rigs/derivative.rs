//! Rates of sampled histories by Savitzky–Golay filters (Savitzky & Golay, Anal. Chem. 36 (1964)): a local
//! least-squares polynomial of degree 4 over 2m + 1 samples, evaluated and differentiated at each sample; within
//! m samples of either end the polynomial of the first (last) 2m + 1 samples is evaluated at the sample's own
//! position. With m = 2 the five points are interpolated: the value is the sample itself and the rate the
//! five-point difference, exact for quartics (a central difference is exact for quadratics only: at 8 Hz and
//! 2 ms it is 0.17 % slow). Wider windows smooth a measured history (`analysis::differentiate` picks m).

use nalgebra::DMatrix;

/// Degree of the local polynomial.
const DEGREE: usize = 4;

/// Savitzky–Golay rows for a window of `2m + 1` samples: for each evaluation offset e in −m..=m (from the window
/// centre), the weights giving the value and the derivative (per sample) there.
pub fn rows(m: usize) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let deg = DEGREE.min(2 * m);
    let w = 2 * m + 1;
    let scale = m.max(1) as f64;
    let a = DMatrix::from_fn(w, deg + 1, |i, j| ((i as f64 - m as f64) / scale).powi(j as i32));
    let pinv = (a.transpose() * &a).try_inverse().expect("Vandermonde of distinct points") * a.transpose();
    let (mut value, mut rate) = (Vec::with_capacity(w), Vec::with_capacity(w));
    for e in 0..w {
        let u = (e as f64 - m as f64) / scale;
        value.push((0..w).map(|i| (0..=deg).map(|j| u.powi(j as i32) * pinv[(j, i)]).sum()).collect());
        rate.push((0..w).map(|i| (1..=deg).map(|j| j as f64 * u.powi(j as i32 - 1) * pinv[(j, i)]).sum::<f64>() / scale).collect());
    }
    (value, rate)
}

/// Applies the window of half-width m (value and rate per second).
pub fn apply(x: &[f64], dt: f64, m: usize) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    if n < 2 * m + 1 {
        return (x.to_vec(), central(x, dt));
    }
    let (value, rate) = rows(m);
    let mut v = Vec::with_capacity(n);
    let mut r = Vec::with_capacity(n);
    for k in 0..n {
        // window start and the evaluation position within it
        let (start, e) = if k < m {
            (0, k)
        } else if k + m >= n {
            (n - 2 * m - 1, k + 2 * m + 1 - n)
        } else {
            (k - m, m)
        };
        let win = &x[start..start + 2 * m + 1];
        v.push(value[e].iter().zip(win).map(|(c, x)| c * x).sum());
        r.push(rate[e].iter().zip(win).map(|(c, x)| c * x).sum::<f64>() / dt);
    }
    (v, r)
}

/// Central differences (one-sided at the ends), for histories shorter than a window.
fn central(x: &[f64], dt: f64) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            if n < 2 {
                0.0
            } else if k == 0 {
                (x[1] - x[0]) / dt
            } else if k == n - 1 {
                (x[k] - x[k - 1]) / dt
            } else {
                (x[k + 1] - x[k - 1]) / (2.0 * dt)
            }
        })
        .collect()
}
