//! Tyre property files: every `.tir` in the test data folder (`tests/data/tir`, read in place)
//! and wheelload's `vehicles/default_tire.tir` parse and give sensible forces (ISO signs, magnitudes
//! against the file's own friction, restoring aligning moment, near-zero forces at zero slip,
//! mirror symmetry); malformed files give errors that name the line; unit conversion, MF 6.1
//! pressure terms and the notes about unsupported content are exercised with inline files; a
//! timing loop prints the cost of one `forces` call (`cargo test --release --test tire_files
//! timing -- --nocapture`; no assertion on time).

use std::path::PathBuf;

use wheelload::model::tire::{MagicFormula, MfVersion, Side, SlipState, TirFile};

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn shared_files() -> Vec<PathBuf> {
    let dir = manifest().join("tests/data/tir");
    let mut v: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().map(|x| x.eq_ignore_ascii_case("tir")).unwrap_or(false))
        .collect();
    v.sort();
    assert!(!v.is_empty(), "no .tir files in {}", dir.display());
    v
}

fn all_files() -> Vec<PathBuf> {
    let mut v = shared_files();
    v.push(manifest().join("vehicles/default_tire.tir"));
    v
}

fn state(fz: f64, kappa: f64, alpha: f64, gamma: f64) -> SlipState {
    SlipState { fz, kappa, alpha, gamma, vx: 20.0 }
}

#[test]
fn every_file_parses_and_prints_its_notes() {
    for p in all_files() {
        let tir = TirFile::from_path(&p).unwrap_or_else(|e| panic!("{e}"));
        assert!(tir.has_section("VERTICAL"), "{}", p.display());
        let (mf, notes) = MagicFormula::from_tir(&tir).unwrap_or_else(|e| panic!("{e}"));
        eprintln!("{} ({:?}, {:?}):", p.file_name().unwrap().to_string_lossy(), mf.version(), mf.tyre_side());
        for n in &notes {
            eprintln!("  - {n}");
        }
        for w in tir.warnings() {
            eprintln!("  ! {w}");
        }
        assert!(mf.unloaded_radius() > 0.2 && mf.unloaded_radius() < 0.7);
        assert!(mf.nominal_load() > 1000.0);
    }
}

#[test]
fn lateral_force_has_iso_sign_and_plausible_magnitude() {
    for p in all_files() {
        let (mf, _) = MagicFormula::from_tir_path(&p).unwrap();
        let fz = mf.nominal_load();
        let (_, muy) = mf.friction_coefficients(fz);
        let fy = mf.forces(&state(fz, 0.0, 5f64.to_radians(), 0.0)).fy;
        assert!(fy < 0.0, "{}: Fy(alpha = +5 deg) = {fy} should be negative (ISO)", p.display());
        let r = fy.abs() / (muy * fz);
        assert!((0.5..=1.5).contains(&r), "{}: |Fy|/(mu_y Fz) = {r}", p.display());
        assert!(mf.forces(&state(fz, 0.0, -5f64.to_radians(), 0.0)).fy > 0.0);
        assert!(mf.cornering_stiffness(fz, 0.0) < 0.0);
    }
}

#[test]
fn peak_longitudinal_friction_is_plausible() {
    for p in all_files() {
        let (mf, _) = MagicFormula::from_tir_path(&p).unwrap();
        let fz = mf.nominal_load();
        let peak_drive = (0..=2000).map(|i| mf.pure_fx(fz, i as f64 * 5e-4, 0.0)).fold(f64::MIN, f64::max);
        let peak_brake = (0..=2000).map(|i| mf.pure_fx(fz, -(i as f64) * 5e-4, 0.0)).fold(f64::MAX, f64::min);
        for (what, r) in [("drive", peak_drive / fz), ("brake", -peak_brake / fz)] {
            assert!((0.6..=1.5).contains(&r), "{}: peak {what} Fx/Fz = {r}", p.display());
        }
        assert!(mf.longitudinal_slip_stiffness(fz) > 5.0 * fz);
    }
}

#[test]
fn aligning_moment_is_restoring_at_small_slip_angle() {
    for p in all_files() {
        let (mf, _) = MagicFormula::from_tir_path(&p).unwrap();
        for fz in [0.5 * mf.nominal_load(), mf.nominal_load()] {
            let a = 2f64.to_radians();
            let mp = mf.forces(&state(fz, 0.0, a, 0.0)).mz;
            let mm = mf.forces(&state(fz, 0.0, -a, 0.0)).mz;
            // alpha > 0: velocity to the left of the wheel heading; restoring = yaw towards it = +z.
            assert!(mp > 0.0 && mm < 0.0, "{}: Mz(+2 deg) = {mp}, Mz(-2 deg) = {mm}", p.display());
            assert!(mf.pure_mz(fz, a, 0.0) > 0.0);
        }
    }
}

#[test]
fn forces_are_small_at_zero_slip() {
    for p in all_files() {
        let (mf, _) = MagicFormula::from_tir_path(&p).unwrap();
        let fz = mf.nominal_load();
        let f = mf.forces(&state(fz, 0.0, 0.0, 0.0));
        // Only the file's shifts (ply steer, conicity, rolling-resistance offsets) remain.
        let shy = mf.lateral_shift(fz, 0.0);
        let fy_bound = mf.cornering_stiffness(fz, 0.0).abs() * shy.abs() + 0.06 * fz;
        let fx_bound = mf.longitudinal_slip_stiffness(fz) * mf.longitudinal_shift(fz).abs() + 0.01 * fz;
        assert!(f.fx.abs() < fx_bound.min(0.05 * fz), "{}: Fx(0) = {}", p.display(), f.fx);
        assert!(mf.pure_fx(fz, -mf.longitudinal_shift(fz), 0.0).abs() < 0.01 * fz);
        assert!(f.fy.abs() < fy_bound.min(0.1 * fz), "{}: Fy(0) = {}", p.display(), f.fy);
        assert!(f.mz.abs() < 0.02 * fz * mf.unloaded_radius(), "{}: Mz(0) = {}", p.display(), f.mz);
        // at the curve centre alpha = -SHy the pure lateral force is the vertical shift only: |SVy| small
        assert!(mf.pure_fy(fz, -shy, 0.0).abs() < 0.06 * fz);
    }
}

#[test]
fn mirrored_tyre_gives_mirror_image_forces() {
    for p in all_files() {
        let (mf, _) = MagicFormula::from_tir_path(&p).unwrap();
        let r = mf.mirrored();
        assert_eq!(r.tyre_side(), Side::Right);
        assert_eq!(mf.for_side(Side::Left).tyre_side(), Side::Left);
        let fz = mf.nominal_load();
        for a_deg in [-8.0, -2.0, 0.5, 3.0, 10.0_f64] {
            let a = a_deg.to_radians();
            let g = 0.02;
            assert!((r.pure_fy(fz, -a, -g) + mf.pure_fy(fz, a, g)).abs() < 1e-9 * fz);
            assert!((r.pure_mz(fz, -a, -g) + mf.pure_mz(fz, a, g)).abs() < 1e-9 * fz);
            for k in [-0.1, 0.05] {
                let fl = mf.forces(&state(fz, k, a, g));
                let fr = r.forces(&state(fz, k, -a, -g));
                assert!((fl.fx - fr.fx).abs() < 1e-9 * fz && (fl.fy + fr.fy).abs() < 1e-9 * fz && (fl.mz + fr.mz).abs() < 1e-9 * fz);
                assert!((fl.mx + fr.mx).abs() < 1e-9 * fz && (fl.my - fr.my).abs() < 1e-9 * fz);
            }
        }
        // an asymmetric tyre is not its own mirror image
        let f0 = mf.pure_fy(fz, 0.0, 0.0);
        let f0r = r.pure_fy(fz, 0.0, 0.0);
        assert!((f0 + f0r).abs() < 1e-9 * fz);
    }
}

#[test]
fn default_tire_meets_its_design_targets() {
    let (mf, notes) = MagicFormula::from_tir_path(manifest().join("vehicles/default_tire.tir")).unwrap();
    assert_eq!(mf.version(), MfVersion::Mf52);
    let fz = mf.nominal_load();
    assert_eq!(fz, 4000.0);
    assert!((mf.unloaded_radius() - 0.316).abs() < 1e-12);
    assert!((mf.vertical_stiffness() - 230_000.0).abs() < 1e-6);
    assert!((mf.vertical_damping() - 50.0).abs() < 1e-12);
    let ky = -mf.cornering_stiffness(fz, 0.0) / fz;
    assert!((16.0..=18.0).contains(&ky), "Kya/Fz = {ky}");
    let (mux, muy) = mf.friction_coefficients(fz);
    assert!((1.0..=1.1).contains(&mux) && (1.0..=1.1).contains(&muy), "mu {mux} {muy}");
    let (sk, sa) = mf.relaxation_lengths(fz, 0.0);
    assert!((0.15..=0.3).contains(&sk), "sigma_kappa {sk}");
    assert!((0.35..=0.5).contains(&sa), "sigma_alpha {sa}");
    let re = mf.effective_rolling_radius(fz, 20.0 / 0.3);
    assert!(re < mf.unloaded_radius() && re > 0.95 * mf.unloaded_radius(), "Re {re}");
    let rho = mf.static_deflection(fz);
    assert!((rho - fz / 230_000.0).abs() < 1e-3, "static deflection {rho}");
    // combined slip reduces both forces (friction ellipse-like behaviour)
    let pure_y = mf.pure_fy(fz, 0.1, 0.0).abs();
    let comb = mf.forces(&state(fz, -0.1, 0.1, 0.0));
    assert!(comb.fy.abs() < 0.9 * pure_y && comb.fx.abs() < 0.9 * mf.pure_fx(fz, -0.1, 0.0).abs());
    assert!(comb.fx.hypot(comb.fy) < 1.15 * mux.max(muy) * fz);
    // rolling resistance opposes forward rolling, vanishes at standstill
    let my = mf.forces(&state(fz, 0.0, 0.0, 0.0)).my;
    assert!(my < 0.0 && (my / (fz * mf.unloaded_radius()) + 0.0105).abs() < 0.002, "My {my}");
    assert_eq!(mf.forces(&SlipState { fz, vx: 0.0, ..Default::default() }).my, 0.0);
    assert!(mf.forces(&SlipState { fz, vx: -20.0, ..Default::default() }).my > 0.0);
    assert!(notes.iter().all(|n| !n.contains("combined-slip")), "{notes:?}");
}

#[test]
fn relaxation_lengths_follow_the_mf52_formulas() {
    let (mf, _) = MagicFormula::from_tir_path(manifest().join("tests/data/tir/Sedan_Pac02Tire.tir")).unwrap();
    // Sedan: PTX 2.3657/1.4112/0.56626, PTY 2.1439/1.9829, R0 0.344, FNOMIN 4850, LFZO 0.81
    let fz = 4850.0 * 0.81;
    let (sk, sa) = mf.relaxation_lengths(fz, 0.0);
    let sk_ref = fz * 2.3657 * 0.344 / 4850.0; // dfz = 0
    let sa_ref = 2.1439 * (2.0 * (1.0f64 / 1.9829).atan()).sin() * 0.344 * 0.81;
    assert!((sk - sk_ref).abs() < 1e-12 && (sa - sa_ref).abs() < 1e-12, "{sk} {sk_ref} {sa} {sa_ref}");
    let (sk2, _) = mf.relaxation_lengths(2.0 * fz, 0.0);
    let sk2_ref = 2.0 * fz * (2.3657 + 1.4112) * (-0.56626f64).exp() * 0.344 / 4850.0; // exp(-PTX3 dfz)
    assert!((sk2 - sk2_ref).abs() < 1e-12);
}

fn sedan_text() -> String {
    std::fs::read_to_string(manifest().join("tests/data/tir/Sedan_Pac02Tire.tir")).unwrap()
}

#[test]
fn unit_conversion_gives_the_same_tyre() {
    // The Sedan file rewritten in mm / kN / deg for the dimensional keys.
    let si = sedan_text();
    let mut t = si.replace("LENGTH                   ='meter'", "LENGTH = 'mm'").replace("FORCE                    ='newton'", "FORCE = 'kN'");
    t = t.replace("ANGLE                    ='radian'", "ANGLE = 'deg'");
    for (k, v) in [
        ("UNLOADED_RADIUS", "344.0"),
        ("WIDTH", "245"),
        ("RIM_RADIUS", "228.6"),
        ("RIM_WIDTH", "215.9"),
        ("VERTICAL_STIFFNESS", "0.2808352941"),
        ("VERTICAL_DAMPING", "0.002"),
        ("FNOMIN", "4.85"),
        ("FZMIN", "0.225"),
        ("FZMAX", "10.125"),
        ("LONGVL", "16600"),
        ("VXLOW", "1000"),
        ("ALPMIN", "-90.0002"),
        ("CAMMAX", "15.0006"),
    ] {
        let start = t.find(&format!("\n{k} ")).unwrap_or_else(|| panic!("{k}")) + 1;
        let end = start + t[start..].find('\n').unwrap();
        t.replace_range(start..end, &format!("{k} = {v}"));
    }
    let (a, _) = MagicFormula::from_tir_str(&si, "si").unwrap();
    let (b, _) = MagicFormula::from_tir_str(&t, "mm-kN").unwrap();
    assert!((b.unloaded_radius() - 0.344).abs() < 1e-12);
    assert!((b.nominal_load() - 4850.0).abs() < 1e-9);
    assert!((b.vertical_stiffness() - a.vertical_stiffness()).abs() < 1e-3);
    let tf = TirFile::parse(&t, "mm-kN").unwrap();
    assert!((tf.get("SLIP_ANGLE_RANGE", "ALPMIN").unwrap() - (-90.0002f64).to_radians()).abs() < 1e-12);
    assert!((tf.get("MODEL", "LONGVL").unwrap() - 16.6).abs() < 1e-12);
    for s in [state(3000.0, 0.05, 0.07, 0.01), state(6000.0, -0.2, -0.1, -0.02)] {
        let (fa, fb) = (a.forces(&s), b.forces(&s));
        for (x, y) in [(fa.fx, fb.fx), (fa.fy, fb.fy), (fa.mz, fb.mz), (fa.my, fb.my)] {
            assert!((x - y).abs() < 1e-6 * x.abs().max(1.0), "{x} vs {y}");
        }
    }
}

#[test]
fn mf61_file_with_pressure_terms() {
    // The Sedan set declared as MF 6.1 with pressure terms and structural stiffnesses.
    let t = sedan_text()
        .replace("PROPERTY_FILE_FORMAT     ='PAC2002'", "FITTYP = 61\nPROPERTY_FILE_FORMAT = 'USER'")
        .replace("[DIMENSION]", "[OPERATING_CONDITIONS]\nINFLPRES = 250000\nNOMPRES = 230000\n[DIMENSION]")
        .replace("PKY3                     = -0.024778", "PKY3 = -0.024778\nPKY4 = 2\nPKY6 = -0.9\nPPY1 = 0.5\nPPY3 = -0.1")
        .replace("[SCALING_COEFFICIENTS]", "[STRUCTURAL]\nLONGITUDINAL_STIFFNESS = 380000\nLATERAL_STIFFNESS = 160000\nPCFX1 = 0.1\n[SCALING_COEFFICIENTS]");
    let (m61, notes) = MagicFormula::from_tir_str(&t, "mf61").unwrap();
    assert_eq!(m61.version(), MfVersion::Mf61);
    assert_eq!(m61.pressures(), (250_000.0, 230_000.0));
    // MF 5.2-only keys are reported as unused
    assert!(notes.iter().any(|n| n.contains("PTX1") && n.contains("MF 6.1")), "{notes:?}");
    let (m52, _) = MagicFormula::from_tir_str(&sedan_text(), "mf52").unwrap();
    let fz = 4000.0;
    let dpi = 20_000.0 / 230_000.0;
    let k61 = m61.cornering_stiffness(fz, 0.0);
    let k52 = m52.cornering_stiffness(fz, 0.0);
    assert!(((k61 / k52) - (1.0 + 0.5 * dpi)).abs() < 1e-12, "{k61} {k52}");
    let nominal = m61.with_inflation_pressure(230_000.0);
    assert!((nominal.cornering_stiffness(fz, 0.0) - k52).abs() < 1e-9 * k52.abs());
    let (_, muy61) = m61.friction_coefficients(fz);
    let (_, muy52) = m52.friction_coefficients(fz);
    assert!((muy61 / muy52 - (1.0 - 0.1 * dpi)).abs() < 1e-12);
    // relaxation lengths from Kxk/Cx and Kya/Cy
    let (sk, sa) = m61.relaxation_lengths(fz, 0.0);
    let dfz = (fz - 4850.0 * 0.81) / (4850.0 * 0.81);
    assert!((sk - m61.longitudinal_slip_stiffness(fz) / (380_000.0 * (1.0 + 0.1 * dfz))).abs() < 1e-12);
    assert!((sa - k61.abs() / 160_000.0).abs() < 1e-12);
    // the MF 6.1 evaluation (tan alpha, sin gamma, camber stiffness) stays close to MF 5.2 at small slip
    let a = 0.02;
    let f61 = m61.with_inflation_pressure(230_000.0).pure_fy(fz, a, 0.0);
    let f52 = m52.pure_fy(fz, a, 0.0);
    assert!((f61 - f52).abs() < 0.01 * f52.abs(), "{f61} vs {f52}");
    let f = m61.forces(&state(fz, 0.05, 0.05, 0.02));
    assert!(f.fx.is_finite() && f.fy < 0.0 && f.mz.is_finite());
    // mirroring an MF 6.1 tyre
    let r = m61.mirrored();
    let (fl, fr) = (m61.forces(&state(fz, 0.05, 0.05, 0.02)), r.forces(&state(fz, 0.05, -0.05, -0.02)));
    assert!((fl.fy + fr.fy).abs() < 1e-9 * fz && (fl.mz + fr.mz).abs() < 1e-9 * fz);
}

#[test]
fn notes_name_unsupported_content() {
    let (_, sedan) = MagicFormula::from_tir_str(&sedan_text(), "sedan").unwrap();
    for what in ["[SHAPE]", "QTZ1", "combined-slip", "[ROLLING_COEFFICIENTS]", "[OVERTURNING_COEFFICIENTS]", "FZMAX"] {
        assert!(sedan.iter().any(|n| n.contains(what)), "no note about {what}: {sedan:?}");
    }
    let t = sedan_text().replace("USE_MODE                 = 4", "USE_MODE = 14")
        + "[BOTTOMING_CURVE]\n{pen fz}\n0.0 0\n0.02 50000\n[TURNSLIP_COEFFICIENTS]\nPDXP1 = 0.4\n[CONTACT_PATCH]\nQ_RA1 = 0.5\n[WEIRD]\nFOO = 1\n";
    let (_, n) = MagicFormula::from_tir_str(&t, "x").unwrap();
    for what in ["[BOTTOMING_CURVE] is not supported", "USE_MODE = 14", "turn slip", "[CONTACT_PATCH]", "[WEIRD]"] {
        assert!(n.iter().any(|s| s.contains(what)), "no note about {what}: {n:?}");
    }
    // a bare numeric block inside a known section is kept and reported, not fatal
    let t = sedan_text().replace("LFZO                     = 0.81", "LFZO = 0.81\n8 9\n1 2 3 4 5 6 7 8 9\n");
    let (_, n) = MagicFormula::from_tir_str(&t, "odd").unwrap();
    assert!(n.iter().any(|s| s.contains("[SCALING_COEFFICIENTS] contains a numeric block")), "{n:?}");
}

#[test]
fn deflection_load_curve_is_used() {
    let t = sedan_text() + "[DEFLECTION_LOAD_CURVE]\n{pen       fz}\n0.000 0\n0.010 2500\n0.020 5500\n0.030 9000\n";
    let (m, notes) = MagicFormula::from_tir_str(&t, "curve").unwrap();
    assert!(notes.iter().any(|n| n.contains("[DEFLECTION_LOAD_CURVE]")));
    assert!((m.vertical_force(0.015, 0.0) - 4000.0).abs() < 1e-9);
    assert!((m.vertical_force(0.04, 0.0) - 12500.0).abs() < 1e-9);
    assert!((m.static_deflection(5500.0) - 0.02).abs() < 1e-12);
}

#[test]
fn malformed_files_give_errors_with_the_line() {
    let good = "[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002'\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n[VERTICAL]\nFNOMIN = 4000\nVERTICAL_STIFFNESS = 200000\n[LATERAL_COEFFICIENTS]\nPCY1 = 1.3\nPDY1 = 1.0\nPKY1 = -20\n[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.0\nPKX1 = 20\n[ALIGNING_COEFFICIENTS]\nQBZ1 = 10\nQCZ1 = 1.1\nQDZ1 = 0.1\n";
    assert!(MagicFormula::from_tir_str(good, "good").is_ok());
    // Without a shape, peak or stiffness factor a force is zero: a file without one is refused.
    let e = MagicFormula::from_tir_str(&good.replace("PDY1 = 1.0\n", ""), "m.tir").unwrap_err().to_string();
    assert!(e.contains("required key PDY1 (section [LATERAL_COEFFICIENTS]) is missing"), "{e}");
    let cases: &[(&str, &str, &[&str])] = &[
        ("[MODEL]\nPROPERTY_FILE_FORMAT = 'PAC2002\n", "m.tir:2:", &["unterminated"]),
        ("[MODEL\nUSE_MODE = 4\n", "m.tir:1:", &["']'"]),
        ("UNLOADED_RADIUS = 0.3\n[MODEL]\n", "m.tir:1:", &["before the first"]),
        ("[VERTICAL]\nFNOMIN =   $ forgot\n", "m.tir:2:", &["FNOMIN", "missing value"]),
        ("[SHAPE]\n{radial width}\n1.0 0.0\n1.0 zero\n", "m.tir:4:", &["zero", "not a number"]),
        ("[SHAPE]\n{radial width}\n1.0 0.0 3.0\n", "m.tir:3:", &["3 values", "2 columns"]),
        ("[UNITS]\nLENGTH = 'cubit'\n", "m.tir:2:", &["cubit"]),
    ];
    for (text, at, words) in cases {
        let e = MagicFormula::from_tir_str(text, "m.tir").unwrap_err().to_string();
        assert!(e.starts_with(at), "expected {at}, got: {e}");
        for w in *words {
            assert!(e.contains(w), "'{w}' missing in: {e}");
        }
    }
    // semantic errors: text where a number is expected, missing required keys, unsupported versions
    let e = MagicFormula::from_tir_str(&good.replace("PCY1 = 1.3", "PCY1 = 1.3.0"), "m.tir").unwrap_err().to_string();
    assert!(e.starts_with("m.tir:9:") && e.contains("PCY1") && e.contains("1.3.0"), "{e}");
    let e = MagicFormula::from_tir_str(&good.replace("FNOMIN = 4000\n", ""), "m.tir").unwrap_err().to_string();
    assert!(e.contains("m.tir") && e.contains("FNOMIN") && e.contains("missing"), "{e}");
    let e = MagicFormula::from_tir_str(&good.replace("PROPERTY_FILE_FORMAT = 'PAC2002'", "FITTYP = 5"), "m.tir").unwrap_err().to_string();
    assert!(e.contains("FITTYP = 5") && e.contains("not supported"), "{e}");
    let e = MagicFormula::from_tir_str(&good.replace("FNOMIN = 4000", "FNOMIN = -1"), "m.tir").unwrap_err().to_string();
    assert!(e.starts_with("m.tir:6:") && e.contains("FNOMIN"), "{e}");
    let e = MagicFormula::from_tir_path("/nonexistent/x.tir").unwrap_err().to_string();
    assert!(e.contains("/nonexistent/x.tir"), "{e}");
}

#[test]
fn timing_forces() {
    let (mf, _) = MagicFormula::from_tir_path(manifest().join("vehicles/default_tire.tir")).unwrap();
    let n = 2_000_000;
    let mut acc = 0.0;
    let t0 = std::time::Instant::now();
    for i in 0..n {
        let x = (i % 1000) as f64 * 1e-3;
        let s = SlipState { fz: 3000.0 + 2000.0 * x, kappa: 0.2 * x - 0.1, alpha: 0.15 * x - 0.05, gamma: 0.01, vx: 25.0 };
        let f = mf.forces(std::hint::black_box(&s));
        acc += f.fx + f.fy + f.mz + f.mx + f.my;
    }
    let dt = t0.elapsed().as_secs_f64() / n as f64;
    std::hint::black_box(acc);
    eprintln!("MagicFormula::forces: {:.0} ns per call ({} build, {n} calls)", dt * 1e9, if cfg!(debug_assertions) { "debug" } else { "release" });
}
