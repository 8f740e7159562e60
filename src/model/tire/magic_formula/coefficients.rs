//! The model's data: the coefficients of a `.tir` file (SI, defaults applied), the relaxation formula that
//! applies, and the load-independent products precomputed from them by `MagicFormula::build`; the
//! accessors of what was read.

/// Mounting side of a tyre (as measured: TYRESIDE).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Side {
    #[default]
    Left,
    Right,
}

impl Side {
    pub fn other(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
        }
    }
}

/// Equation set in use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MfVersion {
    /// MF-Tyre 5.2 / MSC PAC2002 (FITTYP 6 or 21).
    Mf52,
    /// MF-Tyre 6.1 (FITTYP 61; 62 evaluated with the 6.1 force equations).
    Mf61,
}

/// All coefficients (SI) as read, with defaults applied. Field names follow the file keys.
#[allow(non_snake_case)]
#[derive(Clone, Debug, Default)]
pub(super) struct Coefs {
    // general
    pub(super) FNOMIN: f64,
    pub(super) R0: f64,
    pub(super) WIDTH: f64,
    pub(super) LONGVL: f64,
    pub(super) VXLOW: f64,
    pub(super) FZMAX: f64,
    pub(super) p: f64,
    pub(super) p0: f64,
    // vertical
    pub(super) CZ: f64,
    pub(super) CDAMP: f64,
    pub(super) QFZ1: f64,
    pub(super) QFZ2: f64,
    pub(super) PFZ1: f64,
    pub(super) BREFF: f64,
    pub(super) DREFF: f64,
    pub(super) FREFF: f64,
    pub(super) Q_RE0: f64,
    pub(super) Q_V1: f64,
    pub(super) has_reff: bool,
    // structural
    pub(super) CX0: f64,
    pub(super) CY0: f64,
    pub(super) PCFX1: f64,
    pub(super) PCFX2: f64,
    pub(super) PCFX3: f64,
    pub(super) PCFY1: f64,
    pub(super) PCFY2: f64,
    pub(super) PCFY3: f64,
    // scaling
    pub(super) LFZO: f64,
    pub(super) LCX: f64,
    pub(super) LMUX: f64,
    pub(super) LEX: f64,
    pub(super) LKX: f64,
    pub(super) LHX: f64,
    pub(super) LVX: f64,
    pub(super) LGAX: f64,
    pub(super) LCY: f64,
    pub(super) LMUY: f64,
    pub(super) LEY: f64,
    pub(super) LKY: f64,
    pub(super) LHY: f64,
    pub(super) LVY: f64,
    pub(super) LGAY: f64,
    pub(super) LKYC: f64,
    pub(super) LTR: f64,
    pub(super) LRES: f64,
    pub(super) LGAZ: f64,
    pub(super) LKZC: f64,
    pub(super) LXAL: f64,
    pub(super) LYKA: f64,
    pub(super) LVYKA: f64,
    pub(super) LS: f64,
    pub(super) LSGKP: f64,
    pub(super) LSGAL: f64,
    pub(super) LMX: f64,
    pub(super) LVMX: f64,
    pub(super) LMY: f64,
    pub(super) LCZ: f64,
    // longitudinal
    pub(super) PCX1: f64,
    pub(super) PDX1: f64,
    pub(super) PDX2: f64,
    pub(super) PDX3: f64,
    pub(super) PEX1: f64,
    pub(super) PEX2: f64,
    pub(super) PEX3: f64,
    pub(super) PEX4: f64,
    pub(super) PKX1: f64,
    pub(super) PKX2: f64,
    pub(super) PKX3: f64,
    pub(super) PHX1: f64,
    pub(super) PHX2: f64,
    pub(super) PVX1: f64,
    pub(super) PVX2: f64,
    pub(super) PPX1: f64,
    pub(super) PPX2: f64,
    pub(super) PPX3: f64,
    pub(super) PPX4: f64,
    pub(super) RBX1: f64,
    pub(super) RBX2: f64,
    pub(super) RBX3: f64,
    pub(super) RCX1: f64,
    pub(super) REX1: f64,
    pub(super) REX2: f64,
    pub(super) RHX1: f64,
    pub(super) PTX1: f64,
    pub(super) PTX2: f64,
    pub(super) PTX3: f64,
    // overturning
    pub(super) QSX: [f64; 15], // index 1..=14
    pub(super) PPMX1: f64,
    // lateral
    pub(super) PCY1: f64,
    pub(super) PDY1: f64,
    pub(super) PDY2: f64,
    pub(super) PDY3: f64,
    pub(super) PEY1: f64,
    pub(super) PEY2: f64,
    pub(super) PEY3: f64,
    pub(super) PEY4: f64,
    pub(super) PEY5: f64,
    pub(super) PKY1: f64,
    pub(super) PKY2: f64,
    pub(super) PKY3: f64,
    pub(super) PKY4: f64,
    pub(super) PKY5: f64,
    pub(super) PKY6: f64,
    pub(super) PKY7: f64,
    pub(super) PHY1: f64,
    pub(super) PHY2: f64,
    pub(super) PHY3: f64,
    pub(super) PVY1: f64,
    pub(super) PVY2: f64,
    pub(super) PVY3: f64,
    pub(super) PVY4: f64,
    pub(super) PPY1: f64,
    pub(super) PPY2: f64,
    pub(super) PPY3: f64,
    pub(super) PPY4: f64,
    pub(super) PPY5: f64,
    pub(super) RBY1: f64,
    pub(super) RBY2: f64,
    pub(super) RBY3: f64,
    pub(super) RBY4: f64,
    pub(super) RCY1: f64,
    pub(super) REY1: f64,
    pub(super) REY2: f64,
    pub(super) RHY1: f64,
    pub(super) RHY2: f64,
    pub(super) RVY1: f64,
    pub(super) RVY2: f64,
    pub(super) RVY3: f64,
    pub(super) RVY4: f64,
    pub(super) RVY5: f64,
    pub(super) RVY6: f64,
    pub(super) PTY1: f64,
    pub(super) PTY2: f64,
    // rolling
    pub(super) QSY: [f64; 9], // index 1..=8
    // aligning
    pub(super) QBZ1: f64,
    pub(super) QBZ2: f64,
    pub(super) QBZ3: f64,
    pub(super) QBZ4: f64,
    pub(super) QBZ5: f64,
    pub(super) QBZ9: f64,
    pub(super) QBZ10: f64,
    pub(super) QCZ1: f64,
    pub(super) QDZ1: f64,
    pub(super) QDZ2: f64,
    pub(super) QDZ3: f64,
    pub(super) QDZ4: f64,
    pub(super) QDZ6: f64,
    pub(super) QDZ7: f64,
    pub(super) QDZ8: f64,
    pub(super) QDZ9: f64,
    pub(super) QDZ10: f64,
    pub(super) QDZ11: f64,
    pub(super) QEZ1: f64,
    pub(super) QEZ2: f64,
    pub(super) QEZ3: f64,
    pub(super) QEZ4: f64,
    pub(super) QEZ5: f64,
    pub(super) QHZ1: f64,
    pub(super) QHZ2: f64,
    pub(super) QHZ3: f64,
    pub(super) QHZ4: f64,
    pub(super) PPZ1: f64,
    pub(super) PPZ2: f64,
    pub(super) SSZ1: f64,
    pub(super) SSZ2: f64,
    pub(super) SSZ3: f64,
    pub(super) SSZ4: f64,
}

/// Which relaxation-length formula applies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Relax {
    /// MF 5.2 PTX/PTY formulas.
    Mf52,
    /// |K|/C with a carcass stiffness C0 (from `[STRUCTURAL]` or the Cz-ratio fallback).
    Stiffness(f64),
}

/// Steady-state Magic Formula tyre (see the module documentation).
#[derive(Clone, Debug)]
pub struct MagicFormula {
    pub(super) c: Coefs,
    pub(super) version: MfVersion,
    pub(super) side: Side,
    pub(super) source: String,
    pub(super) deflection_curve: Option<Vec<(f64, f64)>>,
    pub(super) relax_x: Relax,
    pub(super) relax_y: Relax,
    // ---- precomputed, load independent ----
    pub(super) fz0p: f64,
    pub(super) inv_fz0p: f64,
    pub(super) inv_fz0: f64,
    pub(super) dpi: f64,
    pub(super) cx: f64,
    pub(super) cy: f64,
    pub(super) mux_p: f64,
    pub(super) kx_p: f64,
    pub(super) muy_p: f64,
    pub(super) ky_p: f64,
    pub(super) ky2_p: f64,
    pub(super) kyg_p: f64,
    pub(super) lky_lmuy: f64,
    pub(super) dt_p: f64,
    pub(super) dr_cam_p: f64,
    pub(super) dr_p: f64,
    pub(super) s_p: f64,
    pub(super) combined_x: bool,
    pub(super) combined_y: bool,
    pub(super) my_p: f64,
    pub(super) cz_eff: f64,
    pub(super) qfz1: f64,
}

impl MagicFormula {
    /// Precompute everything that does not depend on the slip state.
    pub(super) fn build(
        c: Coefs,
        version: MfVersion,
        side: Side,
        source: String,
        deflection_curve: Option<Vec<(f64, f64)>>,
        relax_x: Relax,
        relax_y: Relax,
    ) -> MagicFormula {
        let fz0p = c.FNOMIN * c.LFZO;
        let dpi = if c.p0 > 0.0 { (c.p - c.p0) / c.p0 } else { 0.0 };
        let mf52 = version == MfVersion::Mf52;
        let my_p = if mf52 {
            1.0
        } else if c.p0 > 0.0 && c.p > 0.0 {
            (c.p / c.p0).powf(c.QSY[8])
        } else {
            1.0
        };
        let cz_eff = c.CZ * c.LCZ * (1.0 + c.PFZ1 * dpi);
        MagicFormula {
            fz0p,
            inv_fz0p: 1.0 / fz0p,
            inv_fz0: 1.0 / c.FNOMIN,
            dpi,
            cx: c.PCX1 * c.LCX,
            cy: c.PCY1 * c.LCY,
            mux_p: (1.0 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) * c.LMUX,
            kx_p: (1.0 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) * c.LKX,
            muy_p: (1.0 + c.PPY3 * dpi + c.PPY4 * dpi * dpi) * c.LMUY,
            ky_p: c.PKY1 * fz0p * (1.0 + c.PPY1 * dpi) * c.LKY,
            ky2_p: 1.0 + c.PPY2 * dpi,
            kyg_p: (1.0 + c.PPY5 * dpi) * c.LKYC,
            lky_lmuy: c.LKY / c.LMUY,
            dt_p: c.R0 / fz0p * (1.0 - c.PPZ1 * dpi) * c.LTR,
            dr_cam_p: (1.0 + c.PPZ2 * dpi) * c.LKZC,
            dr_p: c.R0 * c.LMUY,
            s_p: c.R0 * c.LS,
            combined_x: c.RBX1 != 0.0 || c.RBX3 != 0.0,
            combined_y: c.RBY1 != 0.0 || c.RBY4 != 0.0,
            my_p,
            cz_eff,
            qfz1: c.QFZ1,
            c,
            version,
            side,
            source,
            deflection_curve,
            relax_x,
            relax_y,
        }
    }

    /// Unloaded radius R0 (m).
    pub fn unloaded_radius(&self) -> f64 {
        self.c.R0
    }

    /// Nominal load FNOMIN (N) as in the file (the formulas normalise with FNOMIN x LFZO).
    pub fn nominal_load(&self) -> f64 {
        self.c.FNOMIN
    }

    /// Section width (m), WIDTH (0 if absent).
    pub fn width(&self) -> f64 {
        self.c.WIDTH
    }

    /// Inflation pressure and nominal pressure (Pa) used for dpi; (0, 0) if the file gives none.
    pub fn pressures(&self) -> (f64, f64) {
        (self.c.p, self.c.p0)
    }

    /// Side the tyre was measured on (TYRESIDE; LEFT if absent). Flipped by [`MagicFormula::mirrored`].
    pub fn tyre_side(&self) -> Side {
        self.side
    }

    /// Equation set in use.
    pub fn version(&self) -> MfVersion {
        self.version
    }

    /// Name of the file the tyre was read from.
    pub fn source(&self) -> &str {
        &self.source
    }
}
