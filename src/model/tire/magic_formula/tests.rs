//! Unit checks of the equations against their own definitions: the stiffnesses are the slopes at the curve
//! centres, the peak is D + SV, combined slip reduces to pure slip, zero load gives zero, the vertical force
//! matches the stiffness at nominal load, and the mirrored tyre is a mirror image.

use super::*;

fn sedan() -> MagicFormula {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/tir/Sedan_Pac02Tire.tir");
    MagicFormula::from_tir_path(p).unwrap().0
}
fn default_tire() -> MagicFormula {
    let p = concat!(env!("CARGO_MANIFEST_DIR"), "/vehicles/default_tire.tir");
    MagicFormula::from_tir_path(p).unwrap().0
}
fn both() -> Vec<MagicFormula> {
    vec![sedan(), default_tire()]
}

#[test]
fn cornering_stiffness_is_the_slope_at_the_curve_centre() {
    for m in both() {
        for (fz, g) in [(2000.0, 0.0), (4000.0, 0.0), (6000.0, 0.03)] {
            let ky = m.cornering_stiffness(fz, g);
            let a0 = -m.lateral_shift(fz, g);
            let h = 1e-6;
            let d = (m.pure_fy(fz, a0 + h, g) - m.pure_fy(fz, a0 - h, g)) / (2.0 * h);
            assert!(((d - ky) / ky).abs() < 1e-5, "{} fz {fz}: numeric {d} vs Kya {ky}", m.source());
            // and close to the slope at alpha = 0
            let d0 = (m.pure_fy(fz, h, g) - m.pure_fy(fz, -h, g)) / (2.0 * h);
            assert!(((d0 - ky) / ky).abs() < 0.05, "slope at 0 {d0} vs {ky}");
            assert!(ky < 0.0);
        }
    }
}

#[test]
fn slip_stiffness_is_the_slope_at_the_curve_centre() {
    for m in both() {
        let fz = 4000.0;
        let kx = m.longitudinal_slip_stiffness(fz);
        let c = &m.c;
        let dfz = (fz - m.fz0p) / m.fz0p;
        let k0 = -(c.PHX1 + c.PHX2 * dfz) * c.LHX;
        let h = 1e-7;
        let d = (m.pure_fx(fz, k0 + h, 0.0) - m.pure_fx(fz, k0 - h, 0.0)) / (2.0 * h);
        assert!(((d - kx) / kx).abs() < 1e-5, "{d} vs {kx}");
    }
}

#[test]
fn peak_force_is_d_plus_sv() {
    // With C <= 2 the sine reaches 1 at C atan(...) = pi/2: the curve peak is D + SV exactly.
    for m in both() {
        let c = &m.c;
        let fz = 4000.0;
        let dfz = (fz - m.fz0p) / m.fz0p;
        // lateral
        let y = m.fy0(fz, dfz, 0.0, 0.0, 1.0);
        let dy = y.muy * fz;
        let peak = (0..20000).map(|i| m.pure_fy(fz, -0.5 + i as f64 * 5e-5, 0.0)).fold(f64::MIN, f64::max);
        assert!((peak - (dy + y.svy)).abs() < 1e-3 * dy, "Fy peak {peak} vs D+SV {}", dy + y.svy);
        // longitudinal
        let mux = (c.PDX1 + c.PDX2 * dfz) * m.mux_p;
        let svx = fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * c.LMUX;
        let peak = (0..20000).map(|i| m.pure_fx(fz, i as f64 * 5e-5, 0.0)).fold(f64::MIN, f64::max);
        assert!((peak - (mux * fz + svx)).abs() < 1e-3 * mux * fz, "Fx peak {peak} vs {}", mux * fz + svx);
    }
}

#[test]
fn combined_reduces_to_pure_at_zero_other_slip() {
    for m in both() {
        for fz in [2000.0, 4000.0, 6500.0] {
            for a in [-0.1, -0.02, 0.0, 0.05, 0.2] {
                let f = m.forces(&SlipState { fz, kappa: 0.0, alpha: a, gamma: 0.01, vx: 20.0 });
                let fy0 = m.pure_fy(fz, a, 0.01);
                assert!((f.fy - fy0).abs() < 1e-9 * fz, "Fy {} vs {fy0}", f.fy);
                // Mz = Mz0 + s Fx at kappa = 0
                let c = &m.c;
                let dfz = (fz - m.fz0p) / m.fz0p;
                let s = c.R0 * c.LS * (c.SSZ1 + c.SSZ2 * f.fy / m.fz0p + (c.SSZ3 + c.SSZ4 * dfz) * 0.01 * c.LGAZ);
                let mz0 = m.pure_mz(fz, a, 0.01);
                assert!((f.mz - (mz0 + s * f.fx)).abs() < 1e-9 * fz, "Mz {} vs {}", f.mz, mz0 + s * f.fx);
            }
            for k in [-0.2, -0.05, 0.0, 0.03, 0.3] {
                let f = m.forces(&SlipState { fz, kappa: k, alpha: 0.0, gamma: 0.0, vx: 20.0 });
                // at alpha = 0, Gxa = 1 exactly (alpha_s = SHxa)
                assert!((f.fx - m.pure_fx(fz, k, 0.0)).abs() < 1e-9 * fz);
            }
        }
    }
}

#[test]
fn zero_load_gives_zero() {
    let m = sedan();
    let s = SlipState { fz: 0.0, kappa: 0.1, alpha: 0.1, gamma: 0.0, vx: 10.0 };
    assert_eq!(m.forces(&s), ContactForces::default());
    let s = SlipState { fz: -10.0, ..s };
    assert_eq!(m.forces(&s), ContactForces::default());
    let s = SlipState { fz: 1e-9, ..s };
    let f = m.forces(&s);
    assert!(f.fx.abs() < 1e-6 && f.fy.abs() < 1e-6 && f.mz.abs() < 1e-6 && f.fx.is_finite());
    assert_eq!(m.vertical_force(-0.01, 1.0), 0.0);
}

#[test]
fn vertical_force_matches_stiffness_at_nominal_load() {
    for m in both() {
        let rho = m.static_deflection(m.nominal_load());
        assert!((m.vertical_force(rho, 0.0) - m.nominal_load()).abs() < 1e-6 * m.nominal_load());
        let h = 1e-7;
        let k = (m.vertical_force(rho + h, 0.0) - m.vertical_force(rho - h, 0.0)) / (2.0 * h);
        assert!(((k - m.vertical_stiffness()) / k).abs() < 1e-6, "{k} vs {}", m.vertical_stiffness());
        assert!((m.vertical_force(rho, 0.1) - m.nominal_load() - 0.1 * m.vertical_damping()).abs() < 1e-6);
    }
}

#[test]
fn mirrored_is_a_mirror_image() {
    for m in both() {
        let r = m.mirrored();
        assert_eq!(r.tyre_side(), m.tyre_side().other());
        for (k, a, g) in [(0.0, 0.05, 0.02), (0.1, -0.1, -0.03), (-0.2, 0.2, 0.0), (0.0, 0.0, 0.0)] {
            let fl = m.forces(&SlipState { fz: 4500.0, kappa: k, alpha: -a, gamma: -g, vx: 25.0 });
            let fr = r.forces(&SlipState { fz: 4500.0, kappa: k, alpha: a, gamma: g, vx: 25.0 });
            for (x, y) in [(fl.fx, fr.fx), (fl.fy, -fr.fy), (fl.mz, -fr.mz), (fl.mx, -fr.mx), (fl.my, fr.my)] {
                assert!((x - y).abs() < 1e-9 * 4500.0, "{x} vs {y} at {k} {a} {g}");
            }
        }
    }
}
