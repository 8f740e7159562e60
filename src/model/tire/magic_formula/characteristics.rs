//! Characteristics derived from the force equations: cornering and longitudinal slip stiffness, the
//! horizontal shifts of the pure-slip curves, the relaxation lengths and the peak friction coefficients.

use super::coefficients::{MagicFormula, Relax};
use super::forces::sin_2atan;

/// Smallest relaxation length returned (m): lengths go to 0 with Fz.
const SIGMA_MIN: f64 = 1e-3;

impl MagicFormula {
    /// Cornering stiffness Kya (N/rad): the MF slope B C D of the pure Fy curve at its centre
    /// alpha = -SHy (equal to dFy/dalpha at alpha = 0 up to the small shift SHy). Negative in ISO axes
    /// when PKY1 < 0.
    pub fn cornering_stiffness(&self, fz: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let (_, gy, _, _) = self.inputs(0.0, gamma);
        self.kya(f, gy) * scale
    }

    /// Longitudinal slip stiffness Kxk (N per unit slip): slope of the pure Fx curve at kappa = -SHx.
    pub fn longitudinal_slip_stiffness(&self, fz: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        self.fx0(f, dfz, 0.0, 0.0, 1.0).1 * scale
    }

    /// Horizontal shift SHx (-) of the pure Fx curve (the curve centre is at kappa = -SHx).
    pub fn longitudinal_shift(&self, fz: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, _) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        (self.c.PHX1 + self.c.PHX2 * dfz) * self.c.LHX
    }

    /// Horizontal shift SHy (rad) of the pure Fy curve (the curve centre is at alpha = -SHy).
    pub fn lateral_shift(&self, fz: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, _) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (_, gy, _, _) = self.inputs(0.0, gamma);
        self.fy0(f, dfz, 0.0, gy, 1.0).shy
    }

    /// Relaxation lengths (sigma_kappa, sigma_alpha) in m, docs/physics.md §2.3:
    /// MF 5.2 `sigma_k = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) (R0/Fz0) LSGKP`,
    /// `sigma_a = PTY1 sin(2 atan(Fz/(PTY2 Fz0'))) (1 - PKY3|gamma_y|) R0 LFZO LSGAL`;
    /// MF 6.1 `|Kxk|/Cx`, `|Kya|/Cy` with `Cx = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)
    /// (1 + PCFX3 dpi)` (Cy likewise). Fallback when a file has neither: the same `|K|/C` with
    /// Cx = 1.82 Cz and Cy = 0.75 Cz (TNO 205/60R15 ratios, Cz = effective vertical stiffness); a
    /// note says so. Both are at least 1 mm (they vanish with Fz).
    pub fn relaxation_lengths(&self, fz: f64, gamma: f64) -> (f64, f64) {
        let c = &self.c;
        let f = fz.clamp(0.0, c.FZMAX);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (_, gy, _, _) = self.inputs(0.0, gamma);
        let sk = match self.relax_x {
            Relax::Mf52 => f * (c.PTX1 + c.PTX2 * dfz) * (-c.PTX3 * dfz).exp() * c.R0 * self.inv_fz0 * c.LSGKP,
            Relax::Stiffness(c0) => {
                let cx = c0 * (1.0 + c.PCFX1 * dfz + c.PCFX2 * dfz * dfz) * (1.0 + c.PCFX3 * self.dpi);
                if f > 0.0 {
                    (self.fx0(f, dfz, 0.0, 0.0, 1.0).1 / cx).abs()
                } else {
                    0.0
                }
            }
        };
        let sa = match self.relax_y {
            Relax::Mf52 => c.PTY1 * sin_2atan(f / (c.PTY2 * self.fz0p)) * (1.0 - c.PKY3 * gy.abs()) * c.R0 * c.LFZO * c.LSGAL,
            Relax::Stiffness(c0) => {
                let cy = c0 * (1.0 + c.PCFY1 * dfz + c.PCFY2 * dfz * dfz) * (1.0 + c.PCFY3 * self.dpi);
                (self.kya(f, gy) / cy).abs()
            }
        };
        (sk.max(SIGMA_MIN), sa.max(SIGMA_MIN))
    }

    /// Peak friction coefficients (mu_x, mu_y) at load fz and zero camber (positive).
    pub fn friction_coefficients(&self, fz: f64) -> (f64, f64) {
        let c = &self.c;
        let (f, _) = self.load(fz.max(0.0));
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        (((c.PDX1 + c.PDX2 * dfz) * self.mux_p).abs(), ((c.PDY1 + c.PDY2 * dfz) * self.muy_p).abs())
    }
}
