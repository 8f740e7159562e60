//! ISO/TS 18571 objective rating of a model curve C against a test (measured) curve T (docs/diagnosis.md §4; the 2014
//! formulas and defaults as implemented in PyPI `objective-rating-metrics` 1.3, VSI TU Graz).
//!
//! - Corridor Z: `T_norm = max|T|`, δ_i = a0·T_norm (a0 = 0.05), δ_o = b0·T_norm (b0 = 0.5); per sample
//!   `C_i = 1` if |C−T| < δ_i, 0 if > δ_o, else `((δ_o−|C−T|)/(δ_o−δ_i))^kz` (kz = 2); Z = mean C_i.
//! - Phase E_P: C is shifted by n samples (left shift tried first, strict improvements only, so the smallest shift
//!   wins ties) to maximise Pearson ρ over |n| < ε_p N (ε_p = 0.2); `E_P = ((ε_pN−|n|)/(ε_pN))^kp` (kp = 1).
//! - Magnitude E_M: on the shifted, truncated curves, DTW (squared-Euclidean local cost, steps (1,0),(0,1),(1,1),
//!   weight 1) in a Sakoe–Chiba band of 10 % of N, written banded in O(N·w); `ε = ‖Cw−Tw‖₁/‖Tw‖₁`,
//!   `E_M = ((0.5−ε)/0.5)^km` (km = 1), 0 if ε > 0.5.
//! - Slope E_S: central-difference derivatives of the shifted curves, 9-point moving average (1, 3, 5, 7 points at
//!   the ends); `ε = ‖C'−T'‖₁/‖T'‖₁`, `E_S = (2−ε)/2`, 0 if ε ≥ 2.
//! - `R = 0.4 Z + 0.2 E_P + 0.2 E_M + 0.2 E_S`; grades (2014, from memory in docs/diagnosis.md, unverified against the TS):
//!   excellent R > 0.94, good > 0.80, fair > 0.58, else poor.
//!
//! Limits: the TS targets crash pulses sampled at 10 kHz; here any uniformly sampled pair of equal length is rated.
//! Records longer than `max_samples` (2000) are reduced by block means of q = ceil(N/2000) samples first (a
//! low-pass; reported in `downsampled_by`). DTW absorbs part of an amplitude error on smooth curves (a point of C
//! can be matched to a T sample of equal value elsewhere on a flank), so E_M is only exactly 1 − ε/0.5 where
//! no such re-matching pays (e.g. piecewise-constant curves). The slope score is very noise-sensitive (§4): filter
//! both curves alike first. Callers rate signals minus their static level (see `metrics`).
use serde::Serialize;

/// Parameters of the rating (ISO/TS 18571:2014 defaults).
#[derive(Clone, Debug)]
pub struct IsoOptions {
    pub a0: f64,
    pub b0: f64,
    pub kz: f64,
    pub eps_p: f64,
    pub kp: f64,
    pub km: f64,
    /// Sakoe–Chiba band as a fraction of N.
    pub band: f64,
    /// Longer records are block-averaged down to at most this many samples.
    pub max_samples: usize,
}

impl Default for IsoOptions {
    fn default() -> Self {
        IsoOptions { a0: 0.05, b0: 0.5, kz: 2.0, eps_p: 0.2, kp: 1.0, km: 1.0, band: 0.1, max_samples: 2000 }
    }
}

/// Sub-scores, overall rating and grade.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct IsoRating {
    pub corridor: f64,
    pub phase: f64,
    pub magnitude: f64,
    pub slope: f64,
    pub rating: f64,
    pub grade: String,
    /// Shift of C (samples of the rated, possibly downsampled curve; + = C delayed relative to T).
    pub shift: i64,
    /// Block length of the downsampling (1 = none).
    pub downsampled_by: usize,
}

/// Grade of an overall rating.
pub fn grade(r: f64) -> &'static str {
    if r > 0.94 {
        "excellent"
    } else if r > 0.80 {
        "good"
    } else if r > 0.58 {
        "fair"
    } else {
        "poor"
    }
}

/// Rates model `c` against measurement `t` (same length, same uniform time base).
pub fn rate(c: &[f64], t: &[f64], o: &IsoOptions) -> IsoRating {
    assert_eq!(c.len(), t.len(), "iso18571::rate: curves differ in length");
    let q = c.len().div_ceil(o.max_samples.max(1)).max(1);
    let (c, t) = (block_mean(c, q), block_mean(t, q));
    let z = corridor(&c, &t, o);
    let (n, ep) = phase(&c, &t, o);
    let (cs, ts) = shifted(&c, &t, n);
    let em = magnitude(cs, ts, o);
    let es = slope(cs, ts);
    let r = 0.4 * z + 0.2 * ep + 0.2 * em + 0.2 * es;
    IsoRating { corridor: z, phase: ep, magnitude: em, slope: es, rating: r, grade: grade(r).into(), shift: n, downsampled_by: q }
}

fn block_mean(x: &[f64], q: usize) -> Vec<f64> {
    if q <= 1 {
        return x.to_vec();
    }
    x.chunks(q).map(|b| b.iter().sum::<f64>() / b.len() as f64).collect()
}

/// Corridor score Z.
pub fn corridor(c: &[f64], t: &[f64], o: &IsoOptions) -> f64 {
    let tn = t.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let (di, dout) = (o.a0 * tn, o.b0 * tn);
    let s: f64 = c
        .iter()
        .zip(t)
        .map(|(a, b)| {
            let d = (a - b).abs();
            if d < di || (tn == 0.0 && d == 0.0) {
                1.0
            } else if d > dout {
                0.0
            } else {
                ((dout - d) / (dout - di)).powf(o.kz)
            }
        })
        .sum();
    s / c.len().max(1) as f64
}

/// Pearson correlation (0 when either curve is constant).
pub fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    if n < 2 {
        return 0.0;
    }
    let ma = a[..n].iter().sum::<f64>() / n as f64;
    let mb = b[..n].iter().sum::<f64>() / n as f64;
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let (x, y) = (a[k] - ma, b[k] - mb);
        sab += x * y;
        saa += x * x;
        sbb += y * y;
    }
    if saa == 0.0 || sbb == 0.0 {
        return 0.0;
    }
    sab / (saa * sbb).sqrt()
}

/// The pair after shifting C by n samples: n > 0 means C lags T (C[n..] against T[..N−n]).
fn shifted<'a>(c: &'a [f64], t: &'a [f64], n: i64) -> (&'a [f64], &'a [f64]) {
    let m = c.len();
    let k = n.unsigned_abs() as usize;
    if n >= 0 {
        (&c[k..], &t[..m - k])
    } else {
        (&c[..m - k], &t[k..])
    }
}

/// Best shift and the phase score E_P.
pub fn phase(c: &[f64], t: &[f64], o: &IsoOptions) -> (i64, f64) {
    let lim = o.eps_p * c.len() as f64;
    let mut best = (0i64, pearson(c, t));
    let mut k = 1i64;
    while (k as f64) < lim && (k as usize) < c.len().saturating_sub(1) {
        for n in [k, -k] {
            let (a, b) = shifted(c, t, n);
            let rho = pearson(a, b);
            if rho > best.1 {
                best = (n, rho);
            }
        }
        k += 1;
    }
    let n = best.0;
    let ep = if n == 0 {
        1.0
    } else if (n.abs() as f64) >= lim {
        0.0
    } else {
        ((lim - n.abs() as f64) / lim).powf(o.kp)
    };
    (n, ep)
}

/// Warped pair (Cw, Tw) of a DTW in a Sakoe–Chiba band of half-width w samples, O(N·w) time and memory.
pub fn dtw_band(c: &[f64], t: &[f64], w: usize) -> (Vec<f64>, Vec<f64>) {
    let (n, m) = (c.len(), t.len());
    if n == 0 || m == 0 {
        return (Vec::new(), Vec::new());
    }
    let w = w.max(n.abs_diff(m));
    let width = 2 * w + 1;
    // cost[i][j] stored at i*width + (j + w - i); j in [i-w, i+w].
    let idx = |i: usize, j: usize| i * width + (j + w - i);
    let mut acc = vec![f64::INFINITY; n * width];
    for i in 0..n {
        let lo = i.saturating_sub(w);
        let hi = (i + w).min(m - 1);
        for j in lo..=hi {
            let d = (c[i] - t[j]).powi(2);
            let prev = if i == 0 && j == 0 {
                0.0
            } else {
                let mut p = f64::INFINITY;
                if i > 0 && j + w >= i && j + w - (i - 1) < width {
                    p = p.min(acc[idx(i - 1, j)]);
                }
                if j > 0 && j - 1 + w >= i {
                    p = p.min(acc[idx(i, j - 1)]);
                }
                if i > 0 && j > 0 {
                    p = p.min(acc[idx(i - 1, j - 1)]);
                }
                p
            };
            acc[idx(i, j)] = d + prev;
        }
    }
    let get = |i: usize, j: usize| if j + w >= i && j + w - i < width { acc[idx(i, j)] } else { f64::INFINITY };
    let (mut i, mut j) = (n - 1, m - 1);
    let (mut cw, mut tw) = (vec![c[i]], vec![t[j]]);
    while i > 0 || j > 0 {
        let cand = [
            (i > 0 && j > 0, if i > 0 && j > 0 { get(i - 1, j - 1) } else { f64::INFINITY }, 0),
            (i > 0, if i > 0 { get(i - 1, j) } else { f64::INFINITY }, 1),
            (j > 0, if j > 0 { get(i, j - 1) } else { f64::INFINITY }, 2),
        ];
        let mut best = (f64::INFINITY, 3);
        for (ok, v, k) in cand {
            if ok && v < best.0 {
                best = (v, k);
            }
        }
        match best.1 {
            0 => {
                i -= 1;
                j -= 1
            }
            1 => i -= 1,
            2 => j -= 1,
            _ => break,
        }
        cw.push(c[i]);
        tw.push(t[j]);
    }
    cw.reverse();
    tw.reverse();
    (cw, tw)
}

/// Magnitude score E_M (DTW in a band of `band`·N).
pub fn magnitude(c: &[f64], t: &[f64], o: &IsoOptions) -> f64 {
    let w = (o.band * c.len() as f64).ceil() as usize;
    let (cw, tw) = dtw_band(c, t, w);
    let num: f64 = cw.iter().zip(&tw).map(|(a, b)| (a - b).abs()).sum();
    let den: f64 = tw.iter().map(|v| v.abs()).sum();
    let eps = if den == 0.0 {
        if num == 0.0 {
            0.0
        } else {
            1.0
        }
    } else {
        num / den
    };
    if eps > 0.5 {
        0.0
    } else {
        ((0.5 - eps) / 0.5).powf(o.km)
    }
}

/// Central-difference derivative (one-sided at the ends), per sample.
fn derivative(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| match (k, n) {
            (_, 0 | 1) => 0.0,
            (0, _) => x[1] - x[0],
            (k, n) if k == n - 1 => x[k] - x[k - 1],
            (k, _) => 0.5 * (x[k + 1] - x[k - 1]),
        })
        .collect()
}

/// 9-point centred moving average, narrowing to 7, 5, 3, 1 points at the ends.
pub fn moving_average9(x: &[f64]) -> Vec<f64> {
    let n = x.len();
    (0..n)
        .map(|k| {
            let h = 4.min(k).min(n - 1 - k);
            x[k - h..=k + h].iter().sum::<f64>() / (2 * h + 1) as f64
        })
        .collect()
}

/// Slope score E_S.
pub fn slope(c: &[f64], t: &[f64]) -> f64 {
    let dc = moving_average9(&derivative(c));
    let dt = moving_average9(&derivative(t));
    let num: f64 = dc.iter().zip(&dt).map(|(a, b)| (a - b).abs()).sum();
    let den: f64 = dt.iter().map(|v| v.abs()).sum();
    let eps = if den == 0.0 {
        if num == 0.0 {
            0.0
        } else {
            2.0
        }
    } else {
        num / den
    };
    if eps >= 2.0 {
        0.0
    } else {
        (2.0 - eps) / 2.0
    }
}
