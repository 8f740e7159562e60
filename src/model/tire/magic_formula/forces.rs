//! The force and moment equations: pure-slip Fx0, Fy0 and Mz0, the combined-slip weighting, and the
//! aligning, overturning and rolling resistance moments (the versions' differences are listed in the
//! `magic_formula` module doc), with the Magic Formula shape functions and guards they share.

use std::f64::consts::FRAC_2_PI;

use super::coefficients::{MagicFormula, MfVersion};

const EPS: f64 = 1e-6;

/// Slip state of one tyre (see the module doc for signs and units).
#[derive(Clone, Copy, Debug, Default)]
pub struct SlipState {
    /// Normal load (N).
    pub fz: f64,
    /// Longitudinal slip -Vsx/|Vx| (-).
    pub kappa: f64,
    /// Slip angle atan(Vsy/|Vx|) (rad).
    pub alpha: f64,
    /// Inclination angle (rad).
    pub gamma: f64,
    /// Forward speed of the wheel centre (m/s), for My and the trail sign.
    pub vx: f64,
}

/// Forces (N) and moments (N m) at the contact point, ISO axes.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactForces {
    pub fx: f64,
    pub fy: f64,
    pub mx: f64,
    pub my: f64,
    pub mz: f64,
}

/// Intermediate results of the pure lateral force.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Fy0 {
    pub(super) fy0: f64,
    pub(super) kya: f64,
    pub(super) shy: f64,
    pub(super) svy: f64,
    pub(super) by: f64,
    pub(super) muy: f64,
}

#[inline(always)]
fn sgn(x: f64) -> f64 {
    if x >= 0.0 {
        1.0
    } else {
        -1.0
    }
}

/// Guarded denominator: x + eps sgn(x).
#[inline(always)]
fn guard(x: f64) -> f64 {
    x + EPS * sgn(x)
}

/// D sin(C atan(Bx - E(Bx - atan Bx))) without D.
#[inline(always)]
fn mf_sin(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    (c * (bx - e * (bx - bx.atan())).atan()).sin()
}

/// cos(C atan(Bx - E(Bx - atan Bx))) (combined-slip weighting).
#[inline(always)]
fn mf_cos(b: f64, c: f64, e: f64, x: f64) -> f64 {
    // Exactly 1 at x = 0 (the usual zero shift of the combined-slip weights): skip two atan and a cos.
    if x == 0.0 {
        return 1.0;
    }
    let bx = b * x;
    (c * (bx - e * (bx - bx.atan())).atan()).cos()
}

/// sin(2 atan(x)) = 2x/(1 + x^2).
#[inline(always)]
pub(super) fn sin_2atan(x: f64) -> f64 {
    2.0 * x / (1.0 + x * x)
}

/// cos(atan(x)) = 1/sqrt(1 + x^2).
#[inline(always)]
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

impl MagicFormula {
    /// Load actually used in the coefficient formulas (frozen above FZMAX) and the scale factor.
    #[inline(always)]
    pub(super) fn load(&self, fz: f64) -> (f64, f64) {
        if fz > self.c.FZMAX {
            (self.c.FZMAX, fz / self.c.FZMAX)
        } else {
            (fz, 1.0)
        }
    }

    /// Camber per channel (x, y, z) and the slip angle as used by the formulas.
    #[inline(always)]
    pub(super) fn inputs(&self, alpha: f64, gamma: f64) -> (f64, f64, f64, f64) {
        match self.version {
            MfVersion::Mf52 => (gamma * self.c.LGAX, gamma * self.c.LGAY, gamma * self.c.LGAZ, alpha),
            MfVersion::Mf61 => {
                let g = gamma.sin();
                (g, g, g, alpha.tan())
            }
        }
    }

    /// Pure longitudinal force; returns (Fx0, Kxk, mu_x). `shifts` scales SHx and SVx (the low-speed fade,
    /// [`MagicFormula::low_speed_shift_scale`]; 1 in rolling).
    #[inline(always)]
    pub(super) fn fx0(&self, fz: f64, dfz: f64, kappa: f64, gx: f64, shifts: f64) -> (f64, f64, f64) {
        let c = &self.c;
        let shx = (c.PHX1 + c.PHX2 * dfz) * c.LHX * shifts;
        let kx = kappa + shx;
        let mux = (c.PDX1 + c.PDX2 * dfz) * (1.0 - c.PDX3 * gx * gx) * self.mux_p;
        let dx = mux * fz;
        let ex = ((c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1.0 - c.PEX4 * sgn(kx)) * c.LEX).min(1.0);
        let kxk = fz * (c.PKX1 + c.PKX2 * dfz) * (c.PKX3 * dfz).exp() * self.kx_p;
        let bx = kxk / guard(self.cx * dx);
        let svx = fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * c.LMUX * shifts;
        (dx * mf_sin(bx, self.cx, ex, kx) + svx, kxk, mux)
    }

    /// Cornering stiffness Kya (N/rad) at the formula camber gy.
    #[inline(always)]
    pub(super) fn kya(&self, fz: f64, gy: f64) -> f64 {
        let c = &self.c;
        let d = (c.PKY2 + c.PKY5 * gy * gy) * self.ky2_p;
        let den = d + 1e-12 * sgn(d);
        let x = fz * self.inv_fz0p / den;
        // sin(2·atan x) = 2x/(1 + x²) exactly: the MF 5.2 form (PKY4 = 2) without two transcendentals.
        let shape = if c.PKY4 == 2.0 { 2.0 * x / (1.0 + x * x) } else { (c.PKY4 * x.atan()).sin() };
        self.ky_p * (1.0 - c.PKY3 * gy.abs()) * shape
    }

    /// Pure lateral force and its intermediates; `shifts` scales SHy and SVy as in [`MagicFormula::fx0`].
    #[inline(always)]
    pub(super) fn fy0(&self, fz: f64, dfz: f64, a: f64, gy: f64, shifts: f64) -> Fy0 {
        let c = &self.c;
        let kya = self.kya(fz, gy);
        let (shy, svyg) = match self.version {
            MfVersion::Mf52 => ((c.PHY1 + c.PHY2 * dfz) * c.LHY + c.PHY3 * gy * c.LKYC, fz * (c.PVY3 + c.PVY4 * dfz) * gy * c.LKYC * c.LMUY),
            MfVersion::Mf61 => {
                let svyg = fz * (c.PVY3 + c.PVY4 * dfz) * gy * c.LKYC * c.LMUY;
                let kyg0 = fz * (c.PKY6 + c.PKY7 * dfz) * self.kyg_p;
                ((c.PHY1 + c.PHY2 * dfz) * c.LHY + (kyg0 * gy - svyg) / guard(kya), svyg)
            }
        };
        let (shy, svy) = (shy * shifts, (fz * (c.PVY1 + c.PVY2 * dfz) * c.LVY * c.LMUY + svyg) * shifts);
        let ay = a + shy;
        let muy = (c.PDY1 + c.PDY2 * dfz) * (1.0 - c.PDY3 * gy * gy) * self.muy_p;
        let dy = muy * fz;
        let ey = ((c.PEY1 + c.PEY2 * dfz) * (1.0 + c.PEY5 * gy * gy - (c.PEY3 + c.PEY4 * gy) * sgn(ay)) * c.LEY).min(1.0);
        let by = kya / guard(self.cy * dy);
        Fy0 { fy0: dy * mf_sin(by, self.cy, ey, ay) + svy, kya, shy, svy, by, muy }
    }

    /// Trail and residual-torque factors (Bt, Dt, Et, alpha_t, Br, Dr); Dt and Dr carry sgn(vx), not cos(alpha).
    #[inline(always)]
    fn mz_factors(&self, fz: f64, dfz: f64, a: f64, gz: f64, y: &Fy0, vsign: f64) -> (f64, f64, f64, f64, f64, f64) {
        let c = &self.c;
        let sht = c.QHZ1 + c.QHZ2 * dfz + (c.QHZ3 + c.QHZ4 * dfz) * gz;
        let at = a + sht;
        let bt = (c.QBZ1 + c.QBZ2 * dfz + c.QBZ3 * dfz * dfz) * (1.0 + c.QBZ4 * gz + c.QBZ5 * gz.abs()) * self.lky_lmuy;
        let ct = c.QCZ1;
        let qdz3 = match self.version {
            MfVersion::Mf52 => c.QDZ3 * gz,
            MfVersion::Mf61 => c.QDZ3 * gz.abs(),
        };
        let dt = fz * (c.QDZ1 + c.QDZ2 * dfz) * (1.0 + qdz3 + c.QDZ4 * gz * gz) * self.dt_p * vsign;
        let et = ((c.QEZ1 + c.QEZ2 * dfz + c.QEZ3 * dfz * dfz) * (1.0 + (c.QEZ4 + c.QEZ5 * gz) * FRAC_2_PI * (bt * ct * at).atan())).min(1.0);
        let br = c.QBZ9 * self.lky_lmuy + c.QBZ10 * y.by * self.cy;
        let dr = fz
            * ((c.QDZ6 + c.QDZ7 * dfz) * c.LRES + ((c.QDZ8 + c.QDZ9 * dfz) * self.dr_cam_p + (c.QDZ10 + c.QDZ11 * dfz) * gz.abs() * c.LKZC) * gz)
            * self.dr_p
            * vsign;
        (bt, dt, et, at, br, dr)
    }

    /// Combined-slip forces and moments at the contact point (N, N m). Fz <= 0 gives all zero.
    pub fn forces(&self, s: &SlipState) -> ContactForces {
        if !(s.fz > 0.0) {
            return ContactForces::default();
        }
        let c = &self.c;
        let (fz, scale) = self.load(s.fz);
        let dfz = (fz - self.fz0p) * self.inv_fz0p;
        let (gx, gy, gz, a) = self.inputs(s.alpha, s.gamma);
        let kappa = s.kappa;
        let cos_a = s.alpha.cos();
        let vsign = self.low_speed_sign(s.vx);
        let shifts = self.low_speed_shift_scale(s.vx);

        // pure slip
        let (fx0, kxk, _mux) = self.fx0(fz, dfz, kappa, gx, shifts);
        let y = self.fy0(fz, dfz, a, gy, shifts);

        // combined Fx (4.E50-57)
        let fx = if self.combined_x {
            let bxa = (c.RBX1 + c.RBX3 * gx * gx) * cos_atan(c.RBX2 * kappa) * c.LXAL;
            let exa = (c.REX1 + c.REX2 * dfz).min(1.0);
            let g = mf_cos(bxa, c.RCX1, exa, a + c.RHX1) / mf_cos(bxa, c.RCX1, exa, c.RHX1);
            g * fx0
        } else {
            fx0
        };
        // combined Fy (4.E58-67)
        let dvyk = y.muy * fz * (c.RVY1 + c.RVY2 * dfz + c.RVY3 * gy) * cos_atan(c.RVY4 * a);
        // sin(RVY5 atan(RVY6 κ)) is exactly 0 when RVY6 κ = 0 (many files have RVY6 = 0).
        let svyk = if dvyk != 0.0 && c.RVY6 * kappa != 0.0 { dvyk * (c.RVY5 * (c.RVY6 * kappa).atan()).sin() * c.LVYKA * shifts } else { 0.0 };
        let gyk = if self.combined_y {
            let shyk = c.RHY1 + c.RHY2 * dfz;
            let byk = (c.RBY1 + c.RBY4 * gy * gy) * cos_atan(c.RBY2 * (a - c.RBY3)) * c.LYKA;
            let eyk = (c.REY1 + c.REY2 * dfz).min(1.0);
            mf_cos(byk, c.RCY1, eyk, kappa + shyk) / mf_cos(byk, c.RCY1, eyk, shyk)
        } else {
            1.0
        };
        let fy = gyk * y.fy0 + svyk;

        // aligning moment (4.E71-78)
        let (bt, dt, et, at, br, dr) = self.mz_factors(fz, dfz, a, gz, &y, vsign);
        let kyap = guard(y.kya);
        let ar = a + y.shy + y.svy / kyap;
        let r2 = (kxk / kyap) * (kxk / kyap) * kappa * kappa;
        let (ateq, areq) = match self.version {
            MfVersion::Mf52 => {
                if kappa == 0.0 {
                    (at, ar)
                } else {
                    let ta = at.tan();
                    let tr = ar.tan();
                    ((ta * ta + r2).sqrt().atan() * sgn(at), (tr * tr + r2).sqrt().atan() * sgn(ar))
                }
            }
            MfVersion::Mf61 => ((at * at + r2).sqrt() * sgn(at), (ar * ar + r2).sqrt() * sgn(ar)),
        };
        let t = dt * mf_cos(bt, c.QCZ1, et, ateq) * cos_a;
        let mzr = dr * cos_atan(br * areq) * cos_a;
        let fy_prime = match self.version {
            MfVersion::Mf52 => fy - svyk,
            MfVersion::Mf61 => {
                if gy == 0.0 {
                    gyk * y.fy0
                } else {
                    // Unfaded, as MFeval evaluates it: the trail carries sgn(vx) and vanishes at standstill anyway.
                    gyk * self.fy0(fz, dfz, a, 0.0, 1.0).fy0
                }
            }
        };
        let ssz = self.s_p * (c.SSZ1 + c.SSZ2 * fy * self.inv_fz0p + (c.SSZ3 + c.SSZ4 * dfz) * gz);
        let mz = -t * fy_prime + mzr + ssz * fx;

        let mx = self.mx(fz, fy, s.gamma);
        let my = self.my(fz, fx, s.gamma, s.vx);
        ContactForces { fx: fx * scale, fy: fy * scale, mx: mx * scale, my: my * scale, mz: mz * scale }
    }

    /// True when the file gives an overturning couple (some QSX not zero): without one Mx is 0 whatever the
    /// contact, which is part of the tyre's structure (its direct feedthrough).
    pub fn has_overturning_couple(&self) -> bool {
        self.c.QSX.iter().any(|x| *x != 0.0)
    }

    /// True when the rolling-resistance moment follows the longitudinal force (QSY2 not zero).
    pub fn rolling_resistance_follows_fx(&self) -> bool {
        self.c.QSY[2] != 0.0
    }

    /// Overturning moment (TNO manual form, reduces to MF 5.2).
    #[inline(always)]
    fn mx(&self, fz: f64, fy: f64, gamma: f64) -> f64 {
        if !self.has_overturning_couple() {
            return 0.0;
        }
        let q = &self.c.QSX;
        let c = &self.c;
        let fzn = fz * self.inv_fz0;
        let fyn = fy * self.inv_fz0;
        let mut b = q[1] * c.LVMX - q[2] * gamma * (1.0 + c.PPMX1 * self.dpi) + q[3] * fyn;
        if q[4] != 0.0 {
            b += q[4] * (q[5] * (q[6] * fzn).powi(2).atan()).cos() * (q[7] * gamma + q[8] * (q[9] * fyn).atan()).sin();
        }
        if q[10] != 0.0 {
            b += q[10] * (q[11] * fzn).atan() * gamma;
        }
        c.R0 * fz * c.LMX * b + c.R0 * c.LMX * (fy * (q[13] + q[14] * gamma.abs()) - fz * q[12] * gamma * gamma.abs())
    }

    /// sgn(Vx) blended smoothly through standstill: s = x(3 − x²)/2 for |x| < 1, x = Vx/VXLOW. Used for the
    /// rolling resistance and for the sign of the trail and the residual aligning moment, so neither flips with
    /// the millimetre-per-second creep of a vehicle held at standstill.
    #[inline(always)]
    fn low_speed_sign(&self, vx: f64) -> f64 {
        let x = vx / self.c.VXLOW;
        if x >= 1.0 {
            1.0
        } else if x <= -1.0 {
            -1.0
        } else {
            0.5 * x * (3.0 - x * x)
        }
    }

    /// The factor on the Magic Formula's horizontal and vertical shifts (SHx, SVx, SHy, SVy, SVyk): 1 from VXLOW
    /// up, fading as ½(1 − cos(π Vx/VXLOW)) to 0 at standstill (MF 6.1's low-speed treatment, as MFeval and the
    /// TNO model apply it). The shifts are rolling effects (ply-steer, conicity, the camber thrust of a rolling
    /// tyre); left at full value they would push a parked car, 114 N per wheel from PHX1 on the default tyre.
    #[inline(always)]
    fn low_speed_shift_scale(&self, vx: f64) -> f64 {
        let x = vx.abs() / self.c.VXLOW;
        if x >= 1.0 {
            1.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * x).cos())
        }
    }

    /// Rolling resistance moment (negative for forward rolling).
    #[inline(always)]
    fn my(&self, fz: f64, fx: f64, gamma: f64, vx: f64) -> f64 {
        let c = &self.c;
        let q = &c.QSY;
        let sv = self.low_speed_sign(vx);
        if sv == 0.0 {
            return 0.0;
        }
        let vn = vx / c.LONGVL;
        let vn2 = vn * vn;
        let base = q[1] + q[2] * fx * self.inv_fz0 + q[3] * vn.abs() + q[4] * vn2 * vn2 + (q[5] + q[6] * fz * self.inv_fz0) * gamma * gamma;
        match self.version {
            MfVersion::Mf52 => -sv * c.R0 * fz * c.LMY * base,
            MfVersion::Mf61 => -sv * c.R0 * c.FNOMIN * c.LMY * base * (fz * self.inv_fz0).powf(q[7]) * self.my_p,
        }
    }

    /// Pure longitudinal force Fx0 (N) at side slip 0.
    pub fn pure_fx(&self, fz: f64, kappa: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (gx, _, _, _) = self.inputs(0.0, gamma);
        self.fx0(f, dfz, kappa, gx, 1.0).0 * scale
    }

    /// Pure lateral force Fy0 (N) at longitudinal slip 0.
    pub fn pure_fy(&self, fz: f64, alpha: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (_, gy, _, a) = self.inputs(alpha, gamma);
        self.fy0(f, dfz, a, gy, 1.0).fy0 * scale
    }

    /// Pure aligning moment Mz0 (N m) at longitudinal slip 0, forward rolling (4.E31-47).
    pub fn pure_mz(&self, fz: f64, alpha: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (_, gy, gz, a) = self.inputs(alpha, gamma);
        let y = self.fy0(f, dfz, a, gy, 1.0);
        let (bt, dt, et, at, br, dr) = self.mz_factors(f, dfz, a, gz, &y, 1.0);
        let cos_a = alpha.cos();
        let t0 = dt * mf_cos(bt, self.c.QCZ1, et, at) * cos_a;
        let ar = a + y.shy + y.svy / guard(y.kya);
        let mzr0 = dr * cos_atan(br * ar) * cos_a;
        let fy_t = match self.version {
            MfVersion::Mf52 => y.fy0,
            MfVersion::Mf61 => {
                if gy == 0.0 {
                    y.fy0
                } else {
                    self.fy0(f, dfz, a, 0.0, 1.0).fy0
                }
            }
        };
        (-t0 * fy_t + mzr0) * scale
    }
}
