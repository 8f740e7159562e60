//! Vertical properties: stiffness and damping, the vertical force from the deflection (Q_FZ1/Q_FZ2 or the
//! `[DEFLECTION_LOAD_CURVE]` table), its inverse the static deflection, and the effective rolling radius.

use super::coefficients::MagicFormula;

impl MagicFormula {
    /// Effective vertical stiffness at nominal load (N/m): VERTICAL_STIFFNESS (or the one implied by
    /// Q_FZ1 / the deflection curve) x LCZ x (1 + PFZ1 dpi).
    pub fn vertical_stiffness(&self) -> f64 {
        self.cz_eff
    }

    /// Vertical damping coefficient (N s/m), VERTICAL_DAMPING.
    pub fn vertical_damping(&self) -> f64 {
        self.c.CDAMP
    }

    /// Elastic vertical force (N) at deflection rho (m), without damping.
    fn elastic_force(&self, rho: f64) -> f64 {
        if !(rho > 0.0) {
            return 0.0;
        }
        let c = &self.c;
        let p_fac = (1.0 + c.PFZ1 * self.dpi) * c.LCZ;
        match &self.deflection_curve {
            Some(pts) => curve_force(pts, rho) * p_fac,
            None => {
                let x = rho / c.R0;
                (self.qfz1 * x + c.QFZ2 * x * x) * c.FNOMIN * p_fac
            }
        }
    }

    /// Vertical force (N) from the deflection rho = R0 - loaded radius (m) and its rate (m/s, > 0 when
    /// compressing): `Fz = (Q_FZ1 rho/R0 + Q_FZ2 (rho/R0)^2)(1 + PFZ1 dpi) FNOMIN LCZ + c rho'`, with
    /// `Q_FZ1 = sqrt((Cz R0/FNOMIN)^2 - 4 Q_FZ2)` when only VERTICAL_STIFFNESS is given (or the
    /// `[DEFLECTION_LOAD_CURVE]` table); 0 without contact, never negative.
    pub fn vertical_force(&self, deflection: f64, deflection_rate: f64) -> f64 {
        if !(deflection > 0.0) {
            return 0.0;
        }
        (self.elastic_force(deflection) + self.c.CDAMP * deflection_rate).max(0.0)
    }

    /// Static deflection (m) at load fz (N): the inverse of the elastic vertical force.
    pub fn static_deflection(&self, fz: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let c = &self.c;
        let p_fac = (1.0 + c.PFZ1 * self.dpi) * c.LCZ;
        match &self.deflection_curve {
            Some(pts) => curve_deflection(pts, fz / p_fac),
            None => {
                let y = fz / (c.FNOMIN * p_fac);
                let x = if c.QFZ2.abs() < 1e-12 {
                    y / self.qfz1
                } else {
                    (-self.qfz1 + (self.qfz1 * self.qfz1 + 4.0 * c.QFZ2 * y).max(0.0).sqrt()) / (2.0 * c.QFZ2)
                };
                x * c.R0
            }
        }
    }

    /// True when the rolling radius grows with the spin (Q_V1 not zero).
    pub fn radius_follows_spin(&self) -> bool {
        self.c.Q_V1 != 0.0
    }

    /// Effective rolling radius (m) at load fz (N) and wheel spin omega (rad/s). With BREFF/DREFF/FREFF
    /// in the file (MF 6.1, 4.E / docs/physics.md §2.1): `Re = R_omega - (FNOMIN/Cz)(DREFF atan(BREFF Fz/FNOMIN)
    /// + FREFF Fz/FNOMIN)`, `R_omega = R0 (Q_RE0 + Q_V1 (R0 omega/LONGVL)^2)`, Cz = effective vertical
    /// stiffness. Without them, Chrono's Rill estimate `(2 R0 + R_loaded)/3`, `R_loaded = R0 - rho(Fz)`.
    pub fn effective_rolling_radius(&self, fz: f64, omega: f64) -> f64 {
        let c = &self.c;
        let w = c.R0 * omega / c.LONGVL;
        let r_omega = c.R0 * (c.Q_RE0 + c.Q_V1 * w * w);
        let f = fz.max(0.0);
        if c.has_reff {
            let fn_ = f * self.inv_fz0;
            r_omega - c.FNOMIN / self.cz_eff * (c.DREFF * (c.BREFF * fn_).atan() + c.FREFF * fn_)
        } else {
            (2.0 * r_omega + (r_omega - self.static_deflection(f))) / 3.0
        }
    }
}

/// Piecewise-linear force of a deflection/force table (starting at (0, 0)), last slope extrapolated.
fn curve_force(pts: &[(f64, f64)], rho: f64) -> f64 {
    let n = pts.len();
    let i = match pts.iter().position(|p| p.0 >= rho) {
        Some(0) => 1,
        Some(i) => i,
        None => n - 1,
    };
    let (x0, y0) = pts[i - 1];
    let (x1, y1) = pts[i];
    y0 + (y1 - y0) * (rho - x0) / (x1 - x0)
}

/// Inverse of [`curve_force`] (forces assumed increasing).
fn curve_deflection(pts: &[(f64, f64)], fz: f64) -> f64 {
    let n = pts.len();
    let i = match pts.iter().position(|p| p.1 >= fz) {
        Some(0) => 1,
        Some(i) => i,
        None => n - 1,
    };
    let (x0, y0) = pts[i - 1];
    let (x1, y1) = pts[i];
    if (y1 - y0).abs() < 1e-12 {
        return x1;
    }
    x0 + (x1 - x0) * (fz - y0) / (y1 - y0)
}

/// Slope (N/m) of the table at the given force.
pub(super) fn curve_slope_at_force(pts: &[(f64, f64)], fz: f64) -> f64 {
    let x = curve_deflection(pts, fz);
    let h = 1e-6 * pts.last().map(|p| p.0).unwrap_or(1.0).max(1e-3);
    (curve_force(pts, x + h) - curve_force(pts, (x - h).max(0.0))) / (x + h - (x - h).max(0.0))
}
