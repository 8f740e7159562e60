//! ISO 8608:2016 random road profile, two wheel tracks, synthesised by harmonic superposition.
//!
//! Displacement PSD (one-sided, spatial frequency n in cycle/m):
//!   G_d(n) = G_d(n0) · (n/n0)^(−w),  n0 = 0.1 cycle/m, waviness w = 2 (ISO), m³ = m²/(cycle/m).
//! Class geometric means G_d(n0) (1e-6 m³): A 16, B 64, C 256, D 1024, E 4096, F 16384, G 65536,
//! H 262144; class bounds are mean/2 … 2·mean. (In angular frequency Ω, Ω0 = 1 rad/m, the same
//! classes read 1, 4, 16, … 16384 e-6 m³, the numbers Chrono's `RandomSurfaceTerrain` uses.)
//!
//! Profile of one track over one generated length L (m):
//!   z(s) = Σ_k A_k cos(2π n_k s + φ_k),  n_k = k·Δn,  Δn = 1/L,  A_k = sqrt(2 G_d(n_k) Δn),
//! for all k with n_min ≤ n_k ≤ n_max (defaults 1/20 … 1/0.3 cycle/m; n_max up to 1/0.05 is fine),
//! φ_k ~ U[0, 2π) drawn from `ChaCha8Rng::seed_from_u64(seed)`: first all left-track phases in
//! order of k, then one draw per k for the right track. The mean square of a realisation over L
//! is exactly Σ A_k²/2 ≈ ∫ G_d dn over [n_min, n_max] = G_d(n0) n0^w (n_max^(1−w) − n_min^(1−w))/(1 − w)
//! (w ≠ 1), see [`rms_closed_form`].
//!
//! Implementation: at build time the sum is evaluated exactly on a uniform grid of N = 2^m points
//! (the smallest power of two with L/N ≤ `dx`, so the real step is ≤ `dx`) by one complex-to-real
//! inverse FFT per track (`realfft`): z_j = Σ_{k=0}^{N−1} X_k e^{+2πijk/N}, unscaled, from the half
//! spectrum X_k = (A_k/2) e^{iφ_k} (X_{N−k} its conjugate), which is Σ_k A_k cos(2πkj/N + φ_k), the
//! profile at s = jL/N (n_max·dx ≤ 0.25 keeps every k ≤ N/4, below the Nyquist bin). At run time
//! `height` interpolates linearly between grid points, O(1) (two loads, no search). Linear
//! interpolation attenuates a harmonic by ≈ 1 − (π n dx)²/6 at most, 0.1 % at
//! n = 3.3 cycle/m, dx = 0.01 m.
//!
//! Tracks (ISO 8855: left is y > 0): y ≥ +y_blend → left profile, y ≤ −y_blend → right profile,
//! linear blend in between (y_blend = 0: hard split at y = 0, y = 0 itself is the right track).
//! Coupling of the tracks:
//! - `independent`: independent phases (coherence 0; Chrono's `*_NOCORR` surfaces).
//! - `identical`: φ_R = φ_L (coherence 1, pure heave/pitch input).
//! - `coherent`: φ_R,k = φ_L,k + δ_k, δ_k ~ U[−Δ_k, Δ_k] with sin(Δ_k)/Δ_k = sqrt(γ²(n_k)), so each
//!   track keeps the exact ISO PSD and the ensemble magnitude-squared coherence between tracks is
//!   γ²(n) = (1 + (Ω·B^a/Ω_p)^w)^(−p), Ω = 2πn (rad/m), B = track width (m). That coherence
//!   function and the class parameters (Ω_p rad/m, p, a) for A: 8.5, 3.5, 1; B: 5.3, 2.2, 1;
//!   C: 3.0, 1.3, 1; D: 1.6, 0.8, 1; E: 0.8, 0.5, 1 are those of Chrono's `RandomSurfaceTerrain`
//!   (after Löhe & Zehelein 2005); Chrono blends phases linearly, we instead draw the phase
//!   difference so that the coherence is the stated one (our interpretation of its γ as |γ|²).
//!   F…H have no parameters (measured coherence vanishes on rough roads): give them explicitly.
//!
//! Beyond the generated segment [x_start, x_start + L): `outside = "repeat"` (default) continues
//! periodically with period L, seamless because every n_k is a multiple of 1/L; `outside = "zero"`
//! gives a flat road (z = 0) outside and fades the profile in and out with raised-cosine tapers of
//! length `taper` (m) at both ends (the tapers slightly lower the RMS of the segment).
//! Limits: stationary Gaussian-like profile only; no time-domain (white-noise filter) variant; no
//! lateral variation within a track; memory 16·N bytes (L = 1000 m, dx = 0.01 m: 2 MB).

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Deserialize;

use realfft::num_complex::Complex;
use realfft::RealFftPlanner;

use super::{Road, RoadError};

/// ISO 8608 reference spatial frequency n0 (cycle/m).
pub const N0: f64 = 0.1;

/// Largest grid (points per track) we agree to build: 2^23 (128 MB for both tracks).
const MAX_GRID: usize = 1 << 23;

/// ISO 8608 road class.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Iso8608Class {
    A,
    B,
    C,
    D,
    E,
    F,
    G,
    H,
}

impl Iso8608Class {
    /// All classes, A first.
    pub const ALL: [Iso8608Class; 8] = [Self::A, Self::B, Self::C, Self::D, Self::E, Self::F, Self::G, Self::H];

    /// Geometric mean of the class, G_d(n0) in m³ (16e-6 · 4^i for A = 0 … H = 7).
    pub fn gd_n0(self) -> f64 {
        16e-6 * 4f64.powi(self as i32)
    }

    /// Class bounds (lower, upper) of G_d(n0) in m³: mean/2 and 2·mean.
    pub fn bounds(self) -> (f64, f64) {
        (self.gd_n0() / 2.0, self.gd_n0() * 2.0)
    }

    /// Coherence-model parameters for this class (A…E, after Chrono / Löhe & Zehelein), if any.
    pub fn coherence_params(self) -> Option<CoherenceParams> {
        let (omega_p, p) = match self {
            Self::A => (8.5, 3.5),
            Self::B => (5.3, 2.2),
            Self::C => (3.0, 1.3),
            Self::D => (1.6, 0.8),
            Self::E => (0.8, 0.5),
            _ => return None,
        };
        Some(CoherenceParams { omega_p, p, a: 1.0 })
    }
}

impl FromStr for Iso8608Class {
    type Err = RoadError;
    fn from_str(s: &str) -> Result<Self, RoadError> {
        Ok(match s.trim().to_ascii_uppercase().as_str() {
            "A" => Self::A,
            "B" => Self::B,
            "C" => Self::C,
            "D" => Self::D,
            "E" => Self::E,
            "F" => Self::F,
            "G" => Self::G,
            "H" => Self::H,
            _ => return Err(RoadError::UnknownClass(s.to_string())),
        })
    }
}

impl fmt::Display for Iso8608Class {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{self:?}")
    }
}

impl<'de> Deserialize<'de> for Iso8608Class {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(serde::de::Error::custom)
    }
}

/// Geometric mean G_d(n0) (m³) of an ISO 8608 class.
pub fn psd_class_value(class: Iso8608Class) -> f64 {
    class.gd_n0()
}

/// Class bounds (lower, upper) of G_d(n0) (m³).
pub fn psd_class_bounds(class: Iso8608Class) -> (f64, f64) {
    class.bounds()
}

/// G_d(n) = G_d(n0)(n/n0)^(−w) (m³) at spatial frequency `n` (cycle/m).
pub fn psd(n: f64, gd_n0: f64, waviness: f64) -> f64 {
    gd_n0 * (n / N0).powf(-waviness)
}

/// RMS height (m) of the continuous PSD over [n_min, n_max] (cycle/m): sqrt(∫ G_d dn).
pub fn rms_closed_form(gd_n0: f64, waviness: f64, n_min: f64, n_max: f64) -> f64 {
    let w = waviness;
    let var =
        if (w - 1.0).abs() < 1e-12 { gd_n0 * N0 * (n_max / n_min).ln() } else { gd_n0 * N0.powf(w) * (n_max.powf(1.0 - w) - n_min.powf(1.0 - w)) / (1.0 - w) };
    var.sqrt()
}

/// Parameters of the track coherence γ²(n) = (1 + (Ω·B^a/Ω_p)^w)^(−p), Ω = 2πn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoherenceParams {
    /// Ω_p (rad/m).
    pub omega_p: f64,
    /// Exponent p (-).
    pub p: f64,
    /// Track-width exponent a (-).
    pub a: f64,
}

/// Magnitude-squared coherence γ² (-) between the tracks at `n` (cycle/m) for track width
/// `track_width` (m) and waviness `w`.
pub fn coherence(n: f64, track_width: f64, waviness: f64, c: &CoherenceParams) -> f64 {
    let omega = 2.0 * PI * n;
    (1.0 + (omega * track_width.powf(c.a) / c.omega_p).powf(waviness)).powf(-c.p)
}

/// Half-width Δ ∈ [0, π] of the uniform phase-difference interval with E[cos δ] = sin Δ/Δ = `c`.
fn phase_spread(c: f64) -> f64 {
    if c >= 1.0 {
        return 0.0;
    }
    if c <= 0.0 {
        return PI;
    }
    let (mut lo, mut hi) = (0.0_f64, PI);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if mid.sin() / mid > c {
            lo = mid
        } else {
            hi = mid
        }
    }
    0.5 * (lo + hi)
}

/// How the right track's phases relate to the left's.
#[derive(Deserialize, Debug, Clone, Copy, Default, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Coupling {
    /// Independent phases, coherence 0.
    #[default]
    Independent,
    /// Same profile on both tracks, coherence 1.
    Identical,
    /// Coherence γ²(n) of the module doc.
    Coherent,
}

/// What the road does outside the generated segment.
#[derive(Deserialize, Debug, Clone, Copy, Default, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum Outside {
    /// Periodic continuation with period `length` (seamless).
    #[default]
    Repeat,
    /// Flat (z = 0) outside, raised-cosine tapers of length `taper` inside both ends.
    Zero,
}

/// Parameters of an ISO 8608 road (`kind = "iso8608"` in a `[road]` table). Give `class` or
/// `gd_n0` (or both: `gd_n0` wins for the amplitude, `class` still supplies coherence defaults).
#[derive(Deserialize, Debug, Clone, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct Iso8608Spec {
    /// ISO class "A" … "H" (selects G_d(n0) = class geometric mean).
    pub class: Option<Iso8608Class>,
    /// Override of G_d(n0) (m³ = m²/(cycle/m)), at n0 = 0.1 cycle/m.
    pub gd_n0: Option<f64>,
    /// Waviness w (-), ISO: 2.
    pub waviness: f64,
    /// Lowest spatial frequency (cycle/m), default 1/20; must be ≥ 1/length.
    pub n_min: f64,
    /// Highest spatial frequency (cycle/m), default 1/0.3.
    pub n_max: f64,
    /// Generated length L (m); frequency step Δn = 1/L; default 1000.
    pub length: f64,
    /// Largest grid step (m) of the precomputed profile, default 0.01.
    pub dx: f64,
    /// Seed of `ChaCha8Rng::seed_from_u64`.
    pub seed: u64,
    /// Start of the generated segment (m).
    pub x_start: f64,
    /// Continuation outside [x_start, x_start + length): "repeat" | "zero".
    pub outside: Outside,
    /// Taper length (m) at both ends, only with `outside = "zero"`; default 1.
    pub taper: f64,
    /// Track coupling: "independent" | "identical" | "coherent".
    pub coupling: Coupling,
    /// Track width B (m) of the coherence model; default 1.6.
    pub track_width: f64,
    /// Coherence Ω_p (rad/m); default from the class (A…E).
    pub coherence_omega_p: Option<f64>,
    /// Coherence exponent p (-); default from the class (A…E).
    pub coherence_p: Option<f64>,
    /// Coherence track-width exponent a (-); default from the class (A…E).
    pub coherence_a: Option<f64>,
    /// Half-width (m) of the linear left/right blend around y = 0; default 0.1.
    pub y_blend: f64,
}

impl Default for Iso8608Spec {
    fn default() -> Self {
        Self {
            class: None,
            gd_n0: None,
            waviness: 2.0,
            n_min: 1.0 / 20.0,
            n_max: 1.0 / 0.3,
            length: 1000.0,
            dx: 0.01,
            seed: 0,
            x_start: 0.0,
            outside: Outside::Repeat,
            taper: 1.0,
            coupling: Coupling::Independent,
            track_width: 1.6,
            coherence_omega_p: None,
            coherence_p: None,
            coherence_a: None,
            y_blend: 0.1,
        }
    }
}

impl Iso8608Spec {
    /// Spec of class `class` with all other fields at their defaults.
    pub fn class(class: Iso8608Class) -> Self {
        Self { class: Some(class), ..Self::default() }
    }

    /// G_d(n0) (m³) this spec resolves to.
    pub fn resolved_gd_n0(&self) -> Result<f64, RoadError> {
        match (self.gd_n0, self.class) {
            (Some(g), _) => Ok(g),
            (None, Some(c)) => Ok(c.gd_n0()),
            (None, None) => Err(RoadError::invalid(K, "class", "give `class` (A..H) or `gd_n0` (m^3)".into())),
        }
    }

    fn coherence_params(&self) -> Result<CoherenceParams, RoadError> {
        let base = self.class.and_then(Iso8608Class::coherence_params);
        let pick = |field: &'static str, v: Option<f64>, d: Option<f64>| {
            v.or(d).ok_or_else(|| RoadError::invalid(K, field, format!("needed for coupling = \"coherent\" (class {:?} has no default)", self.class)))
        };
        Ok(CoherenceParams {
            omega_p: pick("coherence_omega_p", self.coherence_omega_p, base.map(|b| b.omega_p))?,
            p: pick("coherence_p", self.coherence_p, base.map(|b| b.p))?,
            a: pick("coherence_a", self.coherence_a, base.map(|b| b.a))?,
        })
    }
}

const K: &str = "iso8608";

fn positive(field: &'static str, v: f64) -> Result<f64, RoadError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(RoadError::invalid(K, field, format!("must be finite and > 0, got {v}")))
    }
}

/// A generated two-track ISO 8608 road, see the module doc.
#[derive(Debug, Clone)]
pub struct Iso8608Road {
    x_start: f64,
    length: f64,
    dx: f64,
    inv_dx: f64,
    /// N + 1 samples per track, the last equal to the first (periodic closure).
    left: Vec<f64>,
    right: Vec<f64>,
    outside: Outside,
    y_blend: f64,
    gd_n0: f64,
    discrete_rms: f64,
    n_harmonics: usize,
}

impl Iso8608Road {
    /// Generate the road of `spec`.
    pub fn new(spec: &Iso8608Spec) -> Result<Self, RoadError> {
        let gd = positive("gd_n0", spec.resolved_gd_n0()?)?;
        let w = positive("waviness", spec.waviness)?;
        let n_min = positive("n_min", spec.n_min)?;
        let n_max = positive("n_max", spec.n_max)?;
        let length = positive("length", spec.length)?;
        let dx_max = positive("dx", spec.dx)?;
        if !spec.x_start.is_finite() {
            return Err(RoadError::invalid(K, "x_start", format!("must be finite, got {}", spec.x_start)));
        }
        if !(spec.y_blend.is_finite() && spec.y_blend >= 0.0) {
            return Err(RoadError::invalid(K, "y_blend", format!("must be >= 0 m, got {}", spec.y_blend)));
        }
        if n_max <= n_min {
            return Err(RoadError::invalid(K, "n_max", format!("must exceed n_min = {n_min}, got {n_max}")));
        }
        if n_max * dx_max > 0.25 {
            return Err(RoadError::invalid(K, "dx", format!("{dx_max} m is too coarse for n_max = {n_max} cycle/m (need n_max*dx <= 0.25)")));
        }
        let dn = 1.0 / length;
        let k_lo = ((n_min * length) - 1e-9).ceil().max(1.0) as usize;
        let k_hi = ((n_max * length) + 1e-9).floor() as usize;
        if (n_min * length) < 1.0 - 1e-9 {
            return Err(RoadError::invalid(K, "n_min", format!("{n_min} cycle/m is below 1/length = {dn} cycle/m; lengthen the road")));
        }
        if k_hi < k_lo {
            return Err(RoadError::invalid(K, "length", format!("no harmonic k/length falls in [{n_min}, {n_max}]")));
        }
        let n_grid = ((length / dx_max).ceil() as usize).next_power_of_two().max(4);
        if n_grid > MAX_GRID {
            return Err(RoadError::invalid(K, "length", format!("length/dx = {} grid points exceeds the limit {MAX_GRID}", n_grid)));
        }
        if spec.outside == Outside::Zero && !(spec.taper.is_finite() && spec.taper >= 0.0 && 2.0 * spec.taper <= length) {
            return Err(RoadError::invalid(K, "taper", format!("must be in [0, length/2] m, got {}", spec.taper)));
        }
        let coh = if spec.coupling == Coupling::Coherent {
            let c = spec.coherence_params()?;
            positive("coherence_omega_p", c.omega_p)?;
            positive("coherence_p", c.p)?;
            positive("track_width", spec.track_width)?;
            if !c.a.is_finite() {
                return Err(RoadError::invalid(K, "coherence_a", format!("must be finite, got {}", c.a)));
            }
            Some(c)
        } else {
            None
        };

        let n_h = k_hi - k_lo + 1;
        let amp: Vec<f64> = (k_lo..=k_hi).map(|k| (2.0 * psd(k as f64 * dn, gd, w) * dn).sqrt()).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
        let phi_l: Vec<f64> = (0..n_h).map(|_| 2.0 * PI * rng.random::<f64>()).collect();
        let phi_r: Vec<f64> = (0..n_h)
            .map(|i| {
                let u: f64 = rng.random();
                match spec.coupling {
                    Coupling::Independent => 2.0 * PI * u,
                    Coupling::Identical => phi_l[i],
                    Coupling::Coherent => {
                        let n = (k_lo + i) as f64 * dn;
                        let g2 = coherence(n, spec.track_width, w, coh.as_ref().expect("checked"));
                        phi_l[i] + (2.0 * u - 1.0) * phase_spread(g2.sqrt())
                    }
                }
            })
            .collect();

        let inverse = RealFftPlanner::<f64>::new().plan_fft_inverse(n_grid);
        let synth = |phi: &[f64]| -> Vec<f64> {
            let mut half = inverse.make_input_vec();
            for (i, (&a, &p)) in amp.iter().zip(phi).enumerate() {
                half[k_lo + i] = Complex::from_polar(0.5 * a, p);
            }
            let mut z = inverse.make_output_vec();
            inverse.process(&mut half, &mut z).expect("buffers from the plan, no Nyquist term");
            z.push(z[0]);
            z
        };
        let mut left = synth(&phi_l);
        let mut right = synth(&phi_r);
        let dx = length / n_grid as f64;
        if spec.outside == Outside::Zero && spec.taper > 0.0 {
            for (j, (l, r)) in left.iter_mut().zip(right.iter_mut()).enumerate() {
                let s = j as f64 * dx;
                let d = s.min(length - s);
                if d < spec.taper {
                    let f = 0.5 * (1.0 - (PI * d / spec.taper).cos());
                    *l *= f;
                    *r *= f;
                }
            }
        }
        let discrete_rms = (amp.iter().map(|a| a * a / 2.0).sum::<f64>()).sqrt();
        Ok(Self {
            x_start: spec.x_start,
            length,
            dx,
            inv_dx: 1.0 / dx,
            left,
            right,
            outside: spec.outside,
            y_blend: spec.y_blend,
            gd_n0: gd,
            discrete_rms,
            n_harmonics: n_h,
        })
    }

    /// Real grid step (m), ≤ the requested `dx`.
    pub fn grid_step(&self) -> f64 {
        self.dx
    }

    /// Generated length L (m), the period with `outside = "repeat"`.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// G_d(n0) (m³) used.
    pub fn gd_n0(&self) -> f64 {
        self.gd_n0
    }

    /// Number of harmonics superposed per track.
    pub fn harmonics(&self) -> usize {
        self.n_harmonics
    }

    /// RMS (m) of each track over one period, sqrt(Σ A_k²/2) (before any taper).
    pub fn discrete_rms(&self) -> f64 {
        self.discrete_rms
    }

    #[inline]
    fn sample(grid: &[f64], idx: usize, frac: f64) -> f64 {
        grid[idx] + frac * (grid[idx + 1] - grid[idx])
    }

    /// Heights (left, right) (m) at longitudinal position `x` (m).
    #[inline]
    pub fn track_heights(&self, x: f64) -> (f64, f64) {
        match self.locate(x) {
            Some((i, f)) => (Self::sample(&self.left, i, f), Self::sample(&self.right, i, f)),
            None => (0.0, 0.0),
        }
    }

    /// Grid cell index and fraction for `x`, `None` outside with `Outside::Zero`.
    #[inline]
    fn locate(&self, x: f64) -> Option<(usize, f64)> {
        let mut s = x - self.x_start;
        match self.outside {
            Outside::Repeat => s = s.rem_euclid(self.length),
            Outside::Zero => {
                if !(0.0..self.length).contains(&s) {
                    return None;
                }
            }
        }
        let t = s * self.inv_dx;
        if !t.is_finite() {
            return None;
        }
        let n = self.left.len() - 1;
        let i = (t as usize).min(n - 1);
        Some((i, (t - i as f64).min(1.0)))
    }
}

impl Road for Iso8608Road {
    #[inline]
    fn height(&self, x: f64, y: f64) -> f64 {
        let Some((i, f)) = self.locate(x) else { return 0.0 };
        let b = self.y_blend;
        if y >= b && (b > 0.0 || y > 0.0) {
            Self::sample(&self.left, i, f)
        } else if y <= -b {
            Self::sample(&self.right, i, f)
        } else {
            let t = (y + b) / (2.0 * b);
            let (l, r) = (Self::sample(&self.left, i, f), Self::sample(&self.right, i, f));
            r + t * (l - r)
        }
    }

    /// A left wheel's track is y > 0, a right wheel's y < 0 (the centre of the blend).
    fn on_own_track(&self, _x: f64, y: f64, left: bool) -> bool {
        if left {
            y > 0.0
        } else {
            y < 0.0
        }
    }

    fn repeats_after(&self) -> Option<f64> {
        (self.outside == Outside::Repeat).then_some(self.length)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The grid is the harmonic sum of the module doc, evaluated directly with the same amplitudes and phases.
    #[test]
    fn grid_is_the_direct_harmonic_sum() {
        let spec = Iso8608Spec { length: 40.0, dx: 0.05, seed: 11, ..Iso8608Spec::class(Iso8608Class::D) };
        let road = Iso8608Road::new(&spec).unwrap();
        let n = road.left.len() - 1;
        assert_eq!(n, 1024);
        let (dn, gd) = (1.0 / spec.length, spec.resolved_gd_n0().unwrap());
        let ks: Vec<usize> = (2..=133).collect(); // n_min = 1/20, n_max = 1/0.3 cycle/m at L = 40 m
        assert_eq!(ks.len(), road.harmonics());
        let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
        let phi_l: Vec<f64> = ks.iter().map(|_| 2.0 * PI * rng.random::<f64>()).collect();
        let phi_r: Vec<f64> = ks.iter().map(|_| 2.0 * PI * rng.random::<f64>()).collect();
        for (grid, phi) in [(&road.left, &phi_l), (&road.right, &phi_r)] {
            for (j, g) in grid.iter().enumerate() {
                let s = j as f64 * spec.length / n as f64;
                let z: f64 = ks.iter().zip(phi).map(|(&k, p)| (2.0 * psd(k as f64 * dn, gd, 2.0) * dn).sqrt() * (2.0 * PI * k as f64 * dn * s + p).cos()).sum();
                assert!((g - z).abs() < 1e-12 * road.discrete_rms(), "j = {j}: {g} vs {z}");
            }
        }
    }
}
