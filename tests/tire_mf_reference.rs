//! Independent check of the Magic Formula implementation: `scripts/mf_reference.py` evaluates the
//! published PAC2002 / MF 5.2 combined-slip equations (written from the formulas, plain Python,
//! it reads the `.tir` itself) on a documented grid (Fz in {0.5, 1, 1.5} FNOMIN, kappa in
//! {-0.1, 0, 0.05, 0.2}, alpha in {-8, -2, 0, 3, 10} deg, gamma in {0, 2} deg, Vx = LONGVL), and
//! this test compares `MagicFormula::forces` with it at every point: Fx, Fy, Mz, Mx, My within
//! 1e-6 relative or 1e-3 N (N m) absolute. Files: Sedan_Pac02Tire.tir, mf_185_80R14.tir (shared
//! data) and the default tyre. Skipped, with a message, only if `python3` is not installed.

use std::path::{Path, PathBuf};
use std::process::Command;

use wheelload::model::tire::{MagicFormula, SlipState};

fn manifest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn python() -> Option<&'static str> {
    for exe in ["python3", "python"] {
        if let Ok(out) = Command::new(exe).arg("--version").output() {
            let v = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
            if out.status.success() && v.contains("Python 3") {
                return Some(exe);
            }
        }
    }
    None
}

fn compare(tir: &Path) {
    let Some(py) = python() else {
        eprintln!("SKIPPED tire_mf_reference: python3 not found on PATH (the reference evaluation needs it)");
        return;
    };
    let script = manifest().join("scripts/mf_reference.py");
    let out = Command::new(py).arg(&script).arg(tir).output().expect("run mf_reference.py");
    assert!(out.status.success(), "mf_reference.py failed on {}: {}", tir.display(), String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8(out.stdout).unwrap();
    let (mf, _notes) = MagicFormula::from_tir_path(tir).unwrap();
    let mut n = 0;
    let mut worst = 0.0_f64;
    for line in text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
        let v: Vec<f64> = line.split_whitespace().map(|t| t.parse().unwrap()).collect();
        assert_eq!(v.len(), 10, "bad line {line}");
        let s = SlipState { fz: v[0], kappa: v[1], alpha: v[2], gamma: v[3], vx: v[4] };
        let f = mf.forces(&s);
        for (name, got, want) in [("Fx", f.fx, v[5]), ("Fy", f.fy, v[6]), ("Mz", f.mz, v[7]), ("Mx", f.mx, v[8]), ("My", f.my, v[9])] {
            let err = (got - want).abs();
            let ok = err <= 1e-3 || err <= 1e-6 * want.abs();
            worst = worst.max(if want.abs() > 1.0 { err / want.abs() } else { err });
            assert!(
                ok,
                "{}: {name} at Fz {} kappa {} alpha {:.2} deg gamma {:.1} deg: wheelload {got} vs reference {want}",
                tir.display(),
                s.fz,
                s.kappa,
                s.alpha.to_degrees(),
                s.gamma.to_degrees()
            );
        }
        n += 1;
    }
    assert_eq!(n, 120, "expected 120 grid points from the reference script");
    eprintln!("{}: {n} points agree (worst relative/absolute deviation {worst:.2e})", tir.display());
}

#[test]
fn sedan_pac2002_matches_reference() {
    compare(&manifest().join("tests/data/tir/Sedan_Pac02Tire.tir"));
}

#[test]
fn mf_185_80r14_matches_reference() {
    compare(&manifest().join("tests/data/tir/mf_185_80R14.tir"));
}

#[test]
fn default_tire_matches_reference() {
    compare(&manifest().join("vehicles/default_tire.tir"));
}
