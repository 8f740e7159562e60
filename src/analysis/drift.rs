//! Slow sensor drift as a nuisance of the diagnosis: an offset that wanders slowly over the record (thermal
//! drift of a load cell or a transducer's zero, unrelated to the vehicle) colours the residual and would fail
//! the whiteness test of a record the model explains. The diagnosis therefore removes from each compared
//! channel's residual its projection on slow shapes over the record (Legendre polynomials of degree 0..=`DRIFT_DEGREE`:
//! offset, trend and two slower shapes; a record may choose cubic B-splines on more knot intervals), less the shapes the base parameters make themselves (an offset of toe is a static
//! toe: left to that parameter, which would otherwise have no effect on the fit and wander), and orthogonalises
//! the candidates' sensitivities against the same basis. The nuisance is estimated jointly with the base
//! parameters (variable projection: minimising ‖P⊥(y − ŷ(θ))‖ is minimising ‖y − ŷ(θ) − B c‖ over θ and the
//! drift coefficients c), so a drift does not bias the re-tune either.
//! Limits: drift faster than the shapes the record may choose (bench: knots about 4 s apart) is not removed (it stays in the residual and the
//! verdict says the residual is not white); a physical effect whose whole signature is a slow offset (the mean
//! force of a damper asymmetry) loses that part of its signature, not its shape within each cycle.

use crate::analysis::fit::{forward_jacobian, FreeParam};
use nalgebra::{DMatrix, DVector};

/// Least degree of the drift polynomials per channel (offset, trend and two slower shapes); a record may
/// choose more (`nuisance`), up to its problem's limit.
pub const DRIFT_DEGREE: usize = 3;

/// Orthonormal basis of the drift nuisance over a stacked record of `segments` equal channel segments.
pub struct DriftBasis {
    q: DMatrix<f64>,
}

impl DriftBasis {
    /// The drift shapes of `degree` on each segment (zero outside it, [`segment_shapes`]), orthonormalised.
    pub fn new(n: usize, segments: usize, degree: usize) -> Self {
        let segments = segments.max(1);
        let cols: Vec<DVector<f64>> = (0..segments).flat_map(|s| segment_shapes(n, segments, s, degree)).collect();
        Self { q: orthonormal(&cols, n) }
    }

    /// As `new`, for the measured record `y`, but only on the channels whose own signal the drift shapes do not
    /// mimic: where the polynomials of degree 1.. explain more than `SEPARABLE` (3/4) of a channel's variance (a step
    /// steer's yaw rate is itself a slow step), a drift there cannot be told from the response, and removing it
    /// would take the model error with it; such channels keep their drift (the whiteness test then says so).
    pub fn for_record(y: &[f64], segments: usize, degree: usize) -> Self {
        Self::for_record_with(y, segments, degree, degree)
    }

    /// As `for_record`, the separability judged with the shapes up to `judged` and the basis up to `degree`.
    pub fn for_record_with(y: &[f64], segments: usize, judged: usize, degree: usize) -> Self {
        let n = y.len();
        let segments = segments.max(1);
        let cols: Vec<DVector<f64>> = (0..segments)
            .filter(|&s| {
                let slow = orthonormal(&segment_polynomials(n, segments, s, judged)[1..], n);
                let len = n / segments;
                let seg = &y[s * len..(s + 1) * len];
                let mean = seg.iter().sum::<f64>() / len.max(1) as f64;
                let centred = DVector::from_fn(n, |k, _| if k >= s * len && k < (s + 1) * len { y[k] - mean } else { 0.0 });
                let explained = (slow.transpose() * &centred).norm_squared();
                explained <= SEPARABLE * centred.norm_squared()
            })
            .flat_map(|s| segment_shapes(n, segments, s, degree))
            .collect();
        Self { q: orthonormal(&cols, n) }
    }

    /// The basis less the drift shapes the orthonormal columns of `q` (the base parameters' sensitivities) make
    /// themselves: a direction of the basis whose angle to span(q) has a cosine above `COLLINEAR` (an offset of
    /// toe is a static toe) is left to the parameters, so the fit stays identifiable; every other direction stays whole.
    /// (Removing each column's whole projection on span(q) instead leaves the part of a real drift that merely
    /// resembles a sensitivity to that parameter: a drift of one cycle over a bench record moved the spring rate
    /// by up to 1.4 % that way, for a 0.1 % scatter without drift.)
    pub fn orthogonal_to(&self, q: &DMatrix<f64>) -> Self {
        if q.ncols() == 0 || self.q.ncols() == 0 {
            return Self { q: self.q.clone() };
        }
        // Principal angles between span(basis) and span(q): with M = basisᵀq, the eigenvalues of MMᵀ are their
        // squared cosines and its eigenvectors a full orthonormal set of principal directions within the basis.
        let m = self.q.transpose() * q;
        let eig = (&m * m.transpose()).symmetric_eigen();
        let kept: Vec<DVector<f64>> =
            eig.eigenvalues.iter().enumerate().filter(|(_, c2)| **c2 <= COLLINEAR * COLLINEAR).map(|(i, _)| &self.q * eig.eigenvectors.column(i)).collect();
        Self { q: if kept.is_empty() { DMatrix::zeros(self.q.nrows(), 0) } else { DMatrix::from_columns(&kept) } }
    }

    /// The basis vectors (orthonormal).
    pub fn columns(&self) -> impl Iterator<Item = DVector<f64>> + '_ {
        self.q.column_iter().map(|c| c.into_owned())
    }

    /// `r` less its projection on the drift basis.
    pub fn remove(&self, r: &[f64]) -> Vec<f64> {
        let v = DVector::from_column_slice(r);
        let c = self.q.transpose() * &v;
        (v - &self.q * c).iter().copied().collect()
    }
}

/// The drift nuisance of a stacked `measured` record of `segments` channels for a model ŷ(θ) with parameters
/// `free`: the drift basis of its separable channels (`for_record`) less what the parameters' sensitivities span
/// at their start values. None when the model fails.
/// The degree of the Legendre polynomials runs from [`DRIFT_DEGREE`] up to `max_degree`, chosen by the record
/// (a BIC with the sensor noise known): on the residual at the start values less what a linearised re-tune of
/// the parameters and the `candidates` (the model's responses at the start with each candidate effect on)
/// absorb, a degree is worth its columns k when ‖P⊥ r‖²/σ̂² + k ln N is lowest, σ̂² the noise
/// variance from the residual's first differences. A drift of 1.3 cycles over a bench record takes degree 7–9,
/// one of 3.5 cycles 14–16; noise alone keeps the least degree.
pub fn nuisance(
    measured: &[f64],
    model: &dyn Fn(&[f64]) -> Option<Vec<f64>>,
    free: &[FreeParam],
    segments: usize,
    max_degree: usize,
    candidates: &[Vec<f64>],
) -> Option<Drift> {
    let start: Vec<f64> = free.iter().map(|p| p.start).collect();
    let y = model(&start)?;
    let j = forward_jacobian(model, &start, free, &y)?;
    let q = orthonormal(&j, y.len());
    // The degree is chosen on the residual less the shapes of the parameters and of the candidate effects: a
    // missing effect's slow part must not pass for drift and raise the degree.
    let mut kept_out = j.clone();
    kept_out.extend(candidates.iter().map(|c| DVector::from_iterator(y.len(), c.iter().zip(&y).map(|(a, b)| a - b))));
    let q_choice = orthonormal(&kept_out, y.len());
    let basis = |d: usize| DriftBasis::for_record_with(measured, segments, DRIFT_DEGREE, d).orthogonal_to(&q);
    if max_degree <= DRIFT_DEGREE {
        return Some(Drift { basis: basis(DRIFT_DEGREE), degree: DRIFT_DEGREE });
    }
    let r = DVector::from_iterator(y.len(), measured.iter().zip(&y).map(|(a, b)| a - b));
    let r = &r - &q_choice * (q_choice.transpose() * &r);
    let n = r.len().max(2) as f64;
    let noise = crate::analysis::metrics::noise_variance(r.as_slice());
    if !(noise > 0.0) {
        return Some(Drift { basis: basis(DRIFT_DEGREE), degree: DRIFT_DEGREE });
    }
    // What a basis leaves of the residual, in units of the noise variance; the criterion adds ln N per column.
    let left = |b: &DriftBasis| b.remove(r.as_slice()).iter().map(|v| v * v).sum::<f64>() / noise;
    let criterion = |b: &DriftBasis| left(b) + b.q.ncols() as f64 * n.ln();
    // A degree is allowed only while every parameter's sensitivity stays told from the drift: its share in the
    // drift's span below cos² = 0.9 (variance inflation 10), or the drift would take the parameter's own shape.
    let told_apart = |b: &DriftBasis| j.iter().all(|c| (b.q.transpose() * c).norm_squared() <= COLLINEAR * COLLINEAR * c.norm_squared());
    let least = basis(DRIFT_DEGREE);
    let least_left = left(&least);
    let mut best: Option<(f64, Drift)> = None;
    let mut best_score = criterion(&least);
    for d in higher_degrees(max_degree) {
        let b = basis(d);
        if !told_apart(&b) {
            break;
        }
        let score = criterion(&b);
        if score < best_score {
            best_score = score;
            best = Some((left(&b), Drift { basis: b, degree: d }));
        }
    }
    // Worth the collinearity only when it matters: the higher degree must take at least 5 % of the noise's
    // energy more than the least degree does (a slow shape the least degree nearly captures already is left to
    // it: on a slow-triangle bench record, degree 7 took 1–2 % more and moved the spring rate by 1.4 %).
    Some(match best {
        Some((chosen_left, chosen)) if least_left - chosen_left >= WORTH * n => chosen,
        _ => Drift { basis: least, degree: DRIFT_DEGREE },
    })
}

/// The degrees above the least one the record may choose, up to `max`: every one to 8, then about 20 % apart
/// (each is a QR of the whole record; neighbours that close choose alike).
fn higher_degrees(max: usize) -> impl Iterator<Item = usize> {
    std::iter::successors(Some(DRIFT_DEGREE + 1), |&d| Some(if d < 8 { d + 1 } else { d + d.div_ceil(5) })).take_while(move |&d| d <= max)
}

/// What the drift shapes of `degree` are, in words (`segment_shapes`).
pub fn describe(degree: usize) -> String {
    if degree <= DRIFT_DEGREE {
        format!("Legendre polynomials of degree 0..={degree} per channel")
    } else {
        format!("cubic B-splines on {} equal knot intervals per channel", degree - 2)
    }
}

/// Share of the noise energy a higher drift degree must take beyond the least degree's to be chosen.
pub(crate) const WORTH: f64 = 0.05;

/// The drift nuisance of a record: its basis and the degree the record chose.
pub struct Drift {
    pub basis: DriftBasis,
    pub degree: usize,
}

impl std::ops::Deref for Drift {
    type Target = DriftBasis;
    fn deref(&self) -> &DriftBasis {
        &self.basis
    }
}

/// An orthonormal basis (thin QR) of the columns, n rows.
pub fn orthonormal(cols: &[DVector<f64>], n: usize) -> DMatrix<f64> {
    if cols.is_empty() {
        DMatrix::zeros(n, 0)
    } else {
        DMatrix::from_columns(cols).qr().q()
    }
}

/// Cosine of the principal angle above which a drift direction counts as made by the base parameters: estimating
/// both would inflate the parameters' variance by 1/(1 − cos²) > 10, the usual limit of collinearity (18°).
/// Measured: a tyre rig's vertical stiffness against the load cell's offset 0.97–0.995 (left to the stiffness),
/// the bench spring against the drift shapes 0.62, the K&C gradients 0.75 (both kept as drift).
pub const COLLINEAR: f64 = 0.9487;

/// Largest share of a channel's variance the drift shapes (degree ≥ 1) may explain for its drift to be removed.
/// Measured on the generated records: bench force 0.31–0.34 (the triangle), steering rig ≤ 0.22, K&C ≤ 0.12,
/// flat-track lateral force 0.6–0.7, its load steps 0.94, every channel of a 10 s step steer 0.83–0.87.
pub const SEPARABLE: f64 = 0.75;

/// The `degree` + 1 drift shapes of a segment: up to degree 3 the Legendre polynomials P_0..=P_degree; above, the
/// cubic B-splines on `degree` − 2 equal knot intervals (`degree` + 1 functions as well, the cubics among them):
/// a drift of any slow shape, a random walk too, is followed locally, where high-degree polynomials would ring.
fn segment_shapes(n: usize, segments: usize, s: usize, degree: usize) -> Vec<DVector<f64>> {
    if degree <= DRIFT_DEGREE {
        segment_polynomials(n, segments, s, degree)
    } else {
        segment_splines(n, segments, s, degree - 2)
    }
}

/// The uniform cubic B-splines with `intervals` equal knot intervals over segment `s` of `segments` equal
/// segments of n samples (0 outside): `intervals` + 3 functions spanning every cubic spline with those knots, the
/// cubic polynomials among them (one interval is the cubics' span).
fn segment_splines(n: usize, segments: usize, s: usize, intervals: usize) -> Vec<DVector<f64>> {
    let len = n / segments;
    let k = intervals.max(1);
    (0..k + 3)
        .map(|j| {
            DVector::from_fn(n, |i, _| {
                if len < 2 || i < s * len || i >= (s + 1) * len {
                    return 0.0;
                }
                let x = k as f64 * (i - s * len) as f64 / (len - 1) as f64;
                cardinal_cubic(x - j as f64 + 3.0)
            })
        })
        .collect()
}

/// The cardinal cubic B-spline on the knots 0, 1, 2, 3, 4 (de Boor): t³/6, (−3t³ + 12t² − 12t + 4)/6, (3t³ − 24t²
/// + 60t − 44)/6, (4 − t)³/6 on its four intervals, 0 outside.
fn cardinal_cubic(t: f64) -> f64 {
    if !(0.0..4.0).contains(&t) {
        0.0
    } else if t < 1.0 {
        t * t * t / 6.0
    } else if t < 2.0 {
        (-3.0 * t * t * t + 12.0 * t * t - 12.0 * t + 4.0) / 6.0
    } else if t < 3.0 {
        (3.0 * t * t * t - 24.0 * t * t + 60.0 * t - 44.0) / 6.0
    } else {
        (4.0 - t).powi(3) / 6.0
    }
}

/// Legendre polynomials P_0..=P_degree over segment `s` of `segments` equal segments of n samples (0 outside).
fn segment_polynomials(n: usize, segments: usize, s: usize, degree: usize) -> Vec<DVector<f64>> {
    let len = n / segments;
    (0..=degree)
        .map(|d| {
            DVector::from_fn(n, |k, _| {
                if len < 2 || k < s * len || k >= (s + 1) * len {
                    return 0.0;
                }
                legendre(d, 2.0 * (k - s * len) as f64 / (len - 1) as f64 - 1.0)
            })
        })
        .collect()
}

/// Legendre polynomial P_d(x) by Bonnet's recursion.
fn legendre(d: usize, x: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, x);
    if d == 0 {
        return p0;
    }
    for k in 1..d {
        let p2 = ((2 * k + 1) as f64 * x * p1 - k as f64 * p0) / (k + 1) as f64;
        p0 = p1;
        p1 = p2;
    }
    p1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cubic_drift_is_removed_and_white_noise_is_kept() {
        let n = 2000;
        let basis = DriftBasis::new(2 * n, 2, DRIFT_DEGREE);
        // Two channels: a cubic offset on each (different), plus an alternating "noise" orthogonal to low orders.
        let r: Vec<f64> = (0..2 * n)
            .map(|k| {
                let x = (k % n) as f64 / n as f64;
                let drift = if k < n { 0.3 + 2.0 * x - x * x * x } else { -1.0 + 0.5 * x * x };
                drift + if k % 2 == 0 { 0.01 } else { -0.01 }
            })
            .collect();
        let kept = basis.remove(&r);
        let rms = (kept.iter().map(|v| v * v).sum::<f64>() / kept.len() as f64).sqrt();
        assert!((rms - 0.01).abs() < 1e-4, "rms {rms}");
        // A channel that is itself slow (a ramp) keeps its drift; a fast one (a 20-cycle sine) gets the basis.
        let y: Vec<f64> = (0..2 * n).map(|k| if k < n { k as f64 / n as f64 } else { (0.0314 * (k - n) as f64 * 2.0).sin() }).collect();
        let only_fast = DriftBasis::for_record(&y, 2, DRIFT_DEGREE);
        assert_eq!(only_fast.columns().count(), DRIFT_DEGREE + 1);
        assert!(only_fast.columns().all(|c| c.rows(0, n).norm() < 1e-12));
        // P_3 by the recursion: (5x³ − 3x)/2.
        assert!((legendre(3, 0.7) - (5.0 * 0.343 - 2.1) / 2.0).abs() < 1e-12);
    }

    #[test]
    fn the_splines_sum_to_one_span_the_cubics_and_follow_a_wander_the_cubics_cannot() {
        let n = 3001;
        let splines = segment_splines(n, 1, 0, 10);
        assert_eq!(splines.len(), 13);
        assert!((0..n).all(|k| (splines.iter().map(|b| b[k]).sum::<f64>() - 1.0).abs() < 1e-12), "partition of unity");
        let x = |k: usize| k as f64 / (n - 1) as f64;
        let cubic: Vec<f64> = (0..n).map(|k| 2.0 - x(k) + 3.0 * x(k).powi(3)).collect();
        let basis = DriftBasis::new(n, 1, 12);
        assert!(basis.remove(&cubic).iter().all(|v| v.abs() < 1e-9), "the cubics are in the span");
        // 2.5 cycles over the record: the cubics leave most of it, ten knot intervals (four a cycle) 2 % of it.
        let wander: Vec<f64> = (0..n).map(|k| (2.0 * std::f64::consts::PI * 2.5 * x(k)).sin()).collect();
        let rms = |v: &[f64]| (v.iter().map(|a| a * a).sum::<f64>() / v.len() as f64).sqrt();
        let (by_cubics, by_splines) = (rms(&DriftBasis::new(n, 1, DRIFT_DEGREE).remove(&wander)), rms(&basis.remove(&wander)));
        assert!(by_cubics > 0.5 && by_splines < 0.02, "{by_cubics} {by_splines}");
        assert_eq!(higher_degrees(20).collect::<Vec<_>>(), vec![4, 5, 6, 7, 8, 10, 12, 15, 18]);
    }

    #[test]
    fn only_the_drift_shapes_a_parameter_makes_itself_are_left_to_it() {
        let n = 1000;
        let basis = DriftBasis::new(n, 1, DRIFT_DEGREE);
        // A static offset (the basis's own P0: cos 1) and a fast response with a slow trend in it (cos with the basis
        // 0.55): the offset's direction leaves the basis, the other shapes stay whole.
        let offset = DVector::from_element(n, 1.0);
        let mixed = DVector::from_fn(n, |k, _| (0.3 * k as f64).sin() + 0.01 * k as f64 / n as f64 * 80.0);
        let q = orthonormal(&[offset.clone(), mixed], n);
        let kept = basis.orthogonal_to(&q);
        assert_eq!(kept.columns().count(), DRIFT_DEGREE, "the offset alone is dropped");
        // A linear trend is still removed in full (projecting each column on span(q) would have left a part).
        let trend: Vec<f64> = (0..n).map(|k| k as f64 / n as f64).collect();
        let centred: Vec<f64> = trend.iter().map(|v| v - 0.4995).collect();
        let left = kept.remove(&centred);
        assert!(left.iter().map(|v| v * v).sum::<f64>().sqrt() < 1e-9 * n as f64, "trend left: {:e}", left.iter().map(|v| v * v).sum::<f64>().sqrt());
    }
}
