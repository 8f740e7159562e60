//! Road profile tests against references independent of the implementation: ISO 8608:2016
//! (PSD G_d(n) = G_d(n0)(n/n0)^-w, class means, RMS = sqrt(∫G_d dn)), estimated here with our own
//! Welch periodogram (Hann window, 50 % overlap, own radix-2 FFT) from `Road::height` samples;
//! closed-form geometry of the trapezoid bump (GB/T 5902 triangle 60 mm × 400 mm) and of the
//! circle-segment cleat; TOML spec parsing and error messages. Units: m, cycle/m, m³.

use std::f64::consts::PI;
use std::path::Path;

use wheelload::model::road::iso8608::{coherence, Coupling, Outside};
use wheelload::model::road::{psd, psd_class_bounds, psd_class_value, rms_closed_form, Iso8608Class, Iso8608Road, Iso8608Spec, Road, RoadSpec};

// ---------------------------------------------------------------- spectral estimation helpers

/// Recursive radix-2 forward DFT X[j] = Σ x[k] e^{-2πi jk/N} (test's own, not the crate's).
fn dft(re: &[f64], im: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let n = re.len();
    if n == 1 {
        return (re.to_vec(), im.to_vec());
    }
    let even = |v: &[f64], o: usize| v.iter().skip(o).step_by(2).copied().collect::<Vec<_>>();
    let (er, ei) = dft(&even(re, 0), &even(im, 0));
    let (or, oi) = dft(&even(re, 1), &even(im, 1));
    let (mut xr, mut xi) = (vec![0.0; n], vec![0.0; n]);
    for k in 0..n / 2 {
        let a = -2.0 * PI * k as f64 / n as f64;
        let (s, c) = a.sin_cos();
        let (tr, ti) = (or[k] * c - oi[k] * s, or[k] * s + oi[k] * c);
        xr[k] = er[k] + tr;
        xi[k] = ei[k] + ti;
        xr[k + n / 2] = er[k] - tr;
        xi[k + n / 2] = ei[k] - ti;
    }
    (xr, xi)
}

/// Welch estimate of one-sided auto spectra S_aa, S_bb and cross spectrum S_ab (m³) of two
/// equally sampled signals (step `ds` m), Hann segments of `nseg` samples, 50 % overlap, mean removed.
/// Returns (frequencies cycle/m, S_aa, S_bb, Re S_ab, Im S_ab).
#[allow(clippy::type_complexity)]
fn welch(a: &[f64], b: &[f64], ds: f64, nseg: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>) {
    let win: Vec<f64> = (0..nseg).map(|i| 0.5 * (1.0 - (2.0 * PI * i as f64 / nseg as f64).cos())).collect();
    let u: f64 = win.iter().map(|w| w * w).sum();
    let nb = nseg / 2;
    let (mut saa, mut sbb, mut sr, mut si) = (vec![0.0; nb], vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]);
    let mut count = 0usize;
    let mut start = 0;
    while start + nseg <= a.len() {
        let seg = |x: &[f64]| {
            let s = &x[start..start + nseg];
            let m = s.iter().sum::<f64>() / nseg as f64;
            let r: Vec<f64> = s.iter().zip(&win).map(|(v, w)| (v - m) * w).collect();
            dft(&r, &vec![0.0; nseg])
        };
        let (ar, ai) = seg(a);
        let (br, bi) = seg(b);
        for j in 1..nb {
            saa[j] += ar[j] * ar[j] + ai[j] * ai[j];
            sbb[j] += br[j] * br[j] + bi[j] * bi[j];
            // conj(A)·B
            sr[j] += ar[j] * br[j] + ai[j] * bi[j];
            si[j] += ar[j] * bi[j] - ai[j] * br[j];
        }
        count += 1;
        start += nseg / 2;
    }
    // One-sided PSD: 2 |X|² ds / U.
    let scale = 2.0 * ds / (u * count as f64);
    for v in [&mut saa, &mut sbb, &mut sr, &mut si] {
        v.iter_mut().for_each(|x| *x *= scale);
    }
    let n: Vec<f64> = (0..nb).map(|j| j as f64 / (nseg as f64 * ds)).collect();
    (n, saa, sbb, sr, si)
}

/// Octave band centres (cycle/m) of ISO 8608 fully inside the default [1/20, 1/0.3] band.
const OCTAVES: [f64; 5] = [0.125, 0.25, 0.5, 1.0, 2.0];

/// Mean of `s` over the bins of the octave around `c`: [c/√2, c·√2).
fn band_mean(n: &[f64], s: &[f64], c: f64) -> f64 {
    let (lo, hi) = (c / 2f64.sqrt(), c * 2f64.sqrt());
    let v: Vec<f64> = n.iter().zip(s).filter(|(f, _)| **f >= lo && **f < hi).map(|(_, x)| *x).collect();
    v.iter().sum::<f64>() / v.len() as f64
}

fn sample_tracks(road: &dyn Road, length: f64, ds: f64) -> (Vec<f64>, Vec<f64>) {
    let m = (length / ds).round() as usize;
    let l = (0..m).map(|i| road.height(i as f64 * ds, 0.8)).collect();
    let r = (0..m).map(|i| road.height(i as f64 * ds, -0.8)).collect();
    (l, r)
}

fn class_c(seed: u64, length: f64) -> Iso8608Road {
    Iso8608Road::new(&Iso8608Spec { length, seed, ..Iso8608Spec::class(Iso8608Class::C) }).unwrap()
}

fn corr(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len() as f64;
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
    let va: f64 = a.iter().map(|x| (x - ma).powi(2)).sum();
    let vb: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    cov / (va * vb).sqrt()
}

// ---------------------------------------------------------------- ISO 8608

#[test]
fn iso8608_class_values() {
    // ISO 8608:2016 Table: geometric means of G_d(n0), n0 = 0.1 cycle/m, in 1e-6 m³.
    let means = [16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0];
    for (c, m) in Iso8608Class::ALL.iter().zip(means) {
        assert!((psd_class_value(*c) - m * 1e-6).abs() < 1e-15, "{c}");
        let (lo, hi) = psd_class_bounds(*c);
        assert!((lo - m * 0.5e-6).abs() < 1e-15 && (hi - m * 2e-6).abs() < 1e-15);
    }
    assert!((psd(0.2, 256e-6, 2.0) - 64e-6).abs() < 1e-15);
    assert_eq!("c".parse::<Iso8608Class>().unwrap(), Iso8608Class::C);
    let e = "Q".parse::<Iso8608Class>().unwrap_err().to_string();
    assert!(e.contains("unknown class `Q`"), "{e}");
}

#[test]
fn iso8608_welch_psd_matches_class_c_in_octave_bands() {
    let (len, ds, nseg) = (2000.0, 0.05, 4096);
    let seeds = [1u64, 2, 3, 4];
    let mut bands = vec![0.0; OCTAVES.len()];
    for &seed in &seeds {
        let road = class_c(seed, len);
        let (l, r) = sample_tracks(&road, len, ds);
        let (n, sl, sr, _, _) = welch(&l, &r, ds, nseg);
        for (b, &c) in bands.iter_mut().zip(&OCTAVES) {
            *b += 0.5 * (band_mean(&n, &sl, c) + band_mean(&n, &sr, c)) / seeds.len() as f64;
        }
    }
    // For w = 2 the octave-band mean of G_d equals G_d at the geometric band centre exactly.
    let mut rel_sum = 0.0;
    for (b, &c) in bands.iter().zip(&OCTAVES) {
        let target = psd(c, 256e-6, 2.0);
        let rel = b / target - 1.0;
        eprintln!("octave {c:5.3} cycle/m: Welch {b:.4e}  ISO {target:.4e}  ({:+.1} %)", 100.0 * rel);
        assert!(rel.abs() < 0.20, "band {c}: {rel}");
        rel_sum += rel.abs();
    }
    assert!(rel_sum / (OCTAVES.len() as f64) < 0.10, "mean band error {}", rel_sum / 5.0);
    // Least-squares slope of log G vs log n: −w.
    let xs: Vec<f64> = OCTAVES.iter().map(|c| c.ln()).collect();
    let ys: Vec<f64> = bands.iter().map(|b| b.ln()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / 5.0, ys.iter().sum::<f64>() / 5.0);
    let slope = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum::<f64>() / xs.iter().map(|x| (x - mx).powi(2)).sum::<f64>();
    eprintln!("fitted waviness {:.3}", -slope);
    assert!((slope + 2.0).abs() < 0.1, "slope {slope}");
    // Fitted G_d(n0) within the class C bounds.
    let gd_n0 = (my - slope * (mx - 0.1f64.ln())).exp();
    let (lo, hi) = psd_class_bounds(Iso8608Class::C);
    assert!(gd_n0 > lo && gd_n0 < hi, "fitted G_d(n0) {gd_n0}");
}

#[test]
fn iso8608_rms_matches_closed_form() {
    // sqrt(∫_{1/20}^{1/0.3} 256e-6 (n/0.1)^-2 dn) = sqrt(256e-6 · 0.01 · (20 − 0.3)) ≈ 7.10 mm.
    let target = rms_closed_form(256e-6, 2.0, 0.05, 1.0 / 0.3);
    assert!((target - (256e-6 * 0.01 * 19.7f64).sqrt()).abs() < 1e-12);
    for seed in [7u64, 8] {
        let road = class_c(seed, 2000.0);
        let (l, r) = sample_tracks(&road, 2000.0, 0.01);
        for z in [&l, &r] {
            let rms = (z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64).sqrt();
            assert!((rms / target - 1.0).abs() < 0.02, "seed {seed}: rms {rms} vs {target}");
        }
    }
    // Non-ISO waviness and bounds (override G_d and w): closed form for w = 2.5 over [0.1, 10].
    let spec = Iso8608Spec { gd_n0: Some(1e-4), waviness: 2.5, n_min: 0.1, n_max: 10.0, length: 500.0, dx: 0.01, ..Default::default() };
    let road = Iso8608Road::new(&spec).unwrap();
    let target = (1e-4 * 0.1f64.powf(2.5) * (10f64.powf(-1.5) - 0.1f64.powf(-1.5)) / -1.5).sqrt();
    let (l, _) = sample_tracks(&road, 500.0, 0.005);
    let rms = (l.iter().map(|v| v * v).sum::<f64>() / l.len() as f64).sqrt();
    assert!((rms / target - 1.0).abs() < 0.03, "rms {rms} vs {target}");
}

#[test]
fn iso8608_seeding_is_reproducible() {
    let a = class_c(42, 300.0);
    let b = class_c(42, 300.0);
    let c = class_c(43, 300.0);
    let mut max_diff: f64 = 0.0;
    for i in 0..3000 {
        let x = i as f64 * 0.1 + 0.0037;
        for y in [-0.8, 0.8] {
            assert_eq!(a.height(x, y).to_bits(), b.height(x, y).to_bits());
            max_diff = max_diff.max((a.height(x, y) - c.height(x, y)).abs());
        }
    }
    assert!(max_diff > 5e-3, "different seeds too similar: {max_diff}");
}

#[test]
fn iso8608_track_coupling() {
    let len = 2000.0;
    for seed in [1u64, 2, 3] {
        let road = class_c(seed, len);
        let (l, r) = sample_tracks(&road, len, 0.05);
        let rho = corr(&l, &r);
        // ~300 effectively independent harmonics carry the variance: σ(ρ) ≈ 0.04.
        assert!(rho.abs() < 0.15, "independent tracks, seed {seed}: corr {rho}");
    }
    let same = Iso8608Road::new(&Iso8608Spec { coupling: Coupling::Identical, length: 500.0, ..Iso8608Spec::class(Iso8608Class::C) }).unwrap();
    let (l, r) = sample_tracks(&same, 500.0, 0.05);
    assert!(corr(&l, &r) > 0.999_999);

    // Coherent: Welch magnitude-squared coherence in octave bands vs the model γ²(n).
    let (ds, nseg) = (0.05, 2048);
    let mut saa = [0.0; 3];
    let mut sbb = [0.0; 3];
    let (mut cre, mut cim) = ([0.0; 3], [0.0; 3]);
    let bands = [0.125, 0.25, 0.5];
    for seed in 1..=6u64 {
        let spec = Iso8608Spec { coupling: Coupling::Coherent, length: len, seed, ..Iso8608Spec::class(Iso8608Class::C) };
        let road = Iso8608Road::new(&spec).unwrap();
        let (l, r) = sample_tracks(&road, len, ds);
        let (n, sa, sb, sr, si) = welch(&l, &r, ds, nseg);
        for (k, &c) in bands.iter().enumerate() {
            saa[k] += band_mean(&n, &sa, c);
            sbb[k] += band_mean(&n, &sb, c);
            cre[k] += band_mean(&n, &sr, c);
            cim[k] += band_mean(&n, &si, c);
        }
    }
    let params = Iso8608Class::C.coherence_params().unwrap();
    for (k, &c) in bands.iter().enumerate() {
        let est = (cre[k] * cre[k] + cim[k] * cim[k]) / (saa[k] * sbb[k]);
        // Model averaged over the octave (γ² varies across it).
        let model = (0..50).map(|i| coherence(c / 2f64.sqrt() * 2f64.powf((i as f64 + 0.5) / 50.0), 1.6, 2.0, &params)).sum::<f64>() / 50.0;
        eprintln!("coherence octave {c}: estimated {est:.3}, model {model:.3}");
        assert!((est - model).abs() < 0.1, "band {c}: {est} vs {model}");
    }
}

#[test]
fn iso8608_outside_modes() {
    let spec = Iso8608Spec { length: 200.0, x_start: 50.0, ..Iso8608Spec::class(Iso8608Class::D) };
    let rep = Iso8608Road::new(&spec).unwrap();
    for x in [50.0, 61.234, 130.0] {
        assert!((rep.height(x, 0.8) - rep.height(x + 200.0, 0.8)).abs() < 1e-12);
        assert!((rep.height(x, 0.8) - rep.height(x - 400.0, 0.8)).abs() < 1e-12);
    }
    // Seamless wrap: the step across x_start + L is like any other 1 mm step.
    let jump = (rep.height(250.0 - 1e-4, 0.8) - rep.height(250.0 + 1e-4, 0.8)).abs();
    assert!(jump < 1e-4, "wrap jump {jump}");
    let zero = Iso8608Road::new(&Iso8608Spec { outside: Outside::Zero, taper: 2.0, ..spec.clone() }).unwrap();
    assert_eq!(zero.height(49.99, 0.8), 0.0);
    assert_eq!(zero.height(250.0, -0.8), 0.0);
    assert!(zero.height(50.001, 0.8).abs() < 1e-4);
    assert!((zero.height(120.0, 0.8) - rep.height(120.0, 0.8)).abs() < 1e-12);
}

#[test]
fn iso8608_errors() {
    let e = Iso8608Road::new(&Iso8608Spec::default()).unwrap_err().to_string();
    assert!(e.contains("class"), "{e}");
    let e = Iso8608Road::new(&Iso8608Spec { length: 10.0, ..Iso8608Spec::class(Iso8608Class::A) }).unwrap_err().to_string();
    assert!(e.contains("n_min"), "{e}");
    let e = Iso8608Road::new(&Iso8608Spec { dx: 0.2, ..Iso8608Spec::class(Iso8608Class::A) }).unwrap_err().to_string();
    assert!(e.contains("dx"), "{e}");
    let e = Iso8608Road::new(&Iso8608Spec { coupling: Coupling::Coherent, ..Iso8608Spec::class(Iso8608Class::G) }).unwrap_err().to_string();
    assert!(e.contains("coherence_omega_p"), "{e}");
}

// ---------------------------------------------------------------- obstacles

fn build(toml_text: &str) -> Result<Box<dyn Road>, String> {
    #[derive(serde::Deserialize)]
    struct File {
        road: RoadSpec,
    }
    let f: File = toml::from_str(toml_text).map_err(|e| e.to_string())?;
    f.road.build(Path::new(".")).map_err(|e| e.to_string())
}

#[test]
fn trapezoid_and_gbt5902_triangle_geometry() {
    // GB/T 5902 triangular bump: 60 mm high, 400 mm base.
    let r = build("[road]\nkind = \"trapezoid_bump\"\nx_start = 20.0\nheight = 0.06\n").unwrap();
    assert_eq!(r.height(19.999, 0.7), 0.0);
    assert!((r.height(20.1, 0.7) - 0.03).abs() < 1e-12);
    assert!((r.height(20.2, -0.7) - 0.06).abs() < 1e-12);
    assert!((r.height(20.35, 0.0) - 0.015).abs() < 1e-12);
    assert!(r.height(20.4, 0.7).abs() < 1e-12);
    assert_eq!(r.height(20.41, 0.7), 0.0);
    // Trapezoid, left track only, with a 0.5 m top and 0.1 m ramps.
    let r = build("[road]\nkind = \"trapezoid_bump\"\nx_start = 5.0\nheight = 0.1\nlength = 0.5\nramp = 0.1\ntracks = \"left\"\n").unwrap();
    assert!((r.height(5.05, 0.8) - 0.05).abs() < 1e-12);
    assert!((r.height(5.1, 0.8) - 0.1).abs() < 1e-12);
    assert!((r.height(5.6, 0.8) - 0.1).abs() < 1e-12);
    assert!((r.height(5.65, 0.8) - 0.05).abs() < 1e-12);
    assert_eq!(r.height(5.3, -0.8), 0.0);
    // Band: only 0.5 ≤ y ≤ 1.0.
    let r = build("[road]\nkind = \"trapezoid_bump\"\nx_start = 0.0\nheight = 0.1\nlength = 1.0\nramp = 0.0\ny_left = 1.0\ny_right = 0.5\n").unwrap();
    assert_eq!(r.height(0.5, 0.75), 0.1);
    assert_eq!(r.height(0.5, 0.4), 0.0);
    assert_eq!(r.height(0.5, 1.1), 0.0);
}

#[test]
fn half_round_cleat_is_an_exact_circle() {
    let r0 = 0.0508; // 2 in, as Chrono's halfround_2in.crg
    let r = build("[road]\nkind = \"half_round_cleat\"\nx_start = 10.0\nradius = 0.0508\n").unwrap();
    assert_eq!(r.height(9.9999, 0.0), 0.0);
    assert!((r.height(10.0 + r0, 0.3) - r0).abs() < 1e-15);
    for d in [-0.05, -0.03, -0.01, 0.0, 0.02, 0.04, 0.0507] {
        let z = r.height(10.0 + r0 + d, -0.3);
        let exact = (r0 * r0 - d * d).sqrt();
        assert!((z - exact).abs() < 1e-12, "d {d}: {z} vs {exact}");
        // The point lies on the circle of centre (x_c, 0).
        assert!(((d * d + z * z).sqrt() - r0).abs() < 1e-12);
    }
    assert_eq!(r.height(10.0 + 2.0 * r0 + 1e-9, 0.0), 0.0);
    // Lower segment: R = 0.1, h = 0.02 → half chord sqrt(h(2R − h)) = 0.06, centre 0.08 below the road.
    let r = build("[road]\nkind = \"half_round_cleat\"\nx_start = 0.0\nradius = 0.1\nheight = 0.02\ntracks = \"right\"\n").unwrap();
    assert!((r.height(0.06, -0.5) - 0.02).abs() < 1e-15);
    assert!((r.height(0.06 + 0.03, -0.5) - ((0.01f64 - 0.0009).sqrt() - 0.08)).abs() < 1e-15);
    assert!(r.height(0.0, -0.5).abs() < 1e-12 && r.height(0.12, -0.5).abs() < 1e-12);
    assert_eq!(r.height(0.06, 0.5), 0.0);
}

#[test]
fn spec_parsing_and_errors() {
    assert_eq!(build("[road]\nkind = \"flat\"\n").unwrap().height(3.0, 1.0), 0.0);
    let r = build("[road]\nkind = \"iso8608\"\nclass = \"B\"\nlength = 100.0\nseed = 3\n").unwrap();
    assert!(r.height(10.0, 0.8).abs() < 0.05);
    let cases = [
        ("[road]\nkind = \"trapezoid_bump\"\nx_start = 1.0\nheight = -0.05\n", "height"),
        ("[road]\nkind = \"trapezoid_bump\"\nx_start = 1.0\nheight = 0.05\nwidth = 1.0\n", "width"),
        ("[road]\nkind = \"half_round_cleat\"\nx_start = 1.0\nradius = 0.05\nheight = 0.06\n", "height"),
        ("[road]\nkind = \"iso8608\"\nclass = \"Z\"\n", "unknown class `Z`"),
        ("[road]\nkind = \"potholes\"\n", "potholes"),
        ("[road]\nkind = \"crg\"\nfile = \"no/such/file.crg\"\n", "no/such/file.crg"),
        ("[road]\nkind = \"trapezoid_bump\"\nx_start = 1.0\nheight = 0.05\ntracks = \"left\"\ny_left = -1.0\n", "empty"),
    ];
    for (text, needle) in cases {
        let e = build(text).err().unwrap_or_else(|| panic!("accepted: {text}"));
        assert!(e.contains(needle), "error for {text:?} lacks {needle:?}: {e}");
    }
}
