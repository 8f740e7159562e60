//! Steady-state Magic Formula tyre: contact-patch forces and moments from slip, docs/physics.md §2.1
//! (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. 2012, ch. 4 "4.E" equations = MF-Tyre 6.1) with
//! the MF 5.2 / PAC2002 deltas, relaxation lengths of §2.3, vertical force and radii of §2.1.
//!
//! Axes and inputs (ISO 8855 / TYDEX-W contact frame C: x forward in the wheel plane, y left, z up):
//! `kappa = -Vsx/|Vx|` (-), `alpha = atan(Vsy/|Vx|)` (rad; with PKY1 < 0, alpha > 0 gives Fy < 0),
//! `gamma` = inclination angle (rad, positive = rotation about +x, i.e. wheel top towards -y),
//! `fz` = normal load (N, >= 0), `vx` = forward speed of the wheel centre (m/s). Outputs in N and
//! N m at the contact point, same axes. Reverse driving needs no flip: the slip definitions above
//! already make the forces oppose the slip velocity; My, the pneumatic trail and the residual torque take
//! a smoothed sgn(vx) that is linear-cubic below VXLOW (`s = x(3 - x^2)/2`, `x = vx/VXLOW`), so My = 0
//! at standstill and Mz does not flip sign with the creep of a vehicle held there (below VXLOW the
//! formula is outside its validity anyway; the contact's low-speed slip damping governs).
//!
//! Versions, chosen from the file (`FITTYP` 6/21 or `PROPERTY_FILE_FORMAT` 'PAC2002'/'MF_05' = MF 5.2,
//! `FITTYP` 61/62 = MF 6.1; neither = MF 5.2 with a note):
//! - MF 5.2: slip angle used as is (`alpha`), camber scaled per channel `gamma_x = gamma*LGAX`,
//!   `gamma_y = gamma*LGAY`, `gamma_z = gamma*LGAZ`; `SHy = (PHY1 + PHY2 dfz)LHY + PHY3 gamma_y`;
//!   `Dt` with `QDZ3 gamma_z` (signed); equivalent slips `atan(sqrt(tan^2 a + (Kx/Ky)^2 k^2)) sgn a`;
//!   `Mz = -t (Fy - SVyk) + Mzr + s Fx`; `My = -R0 Fz LMY (QSY1 + QSY2 Fx/Fz0 + QSY3|Vx/V0| + QSY4 (Vx/V0)^4)`;
//!   relaxation lengths from PTX1..3, PTY1..2.
//! - MF 6.1: `alpha* = tan(alpha)`, `gamma* = sin(gamma)`; camber stiffness PKY6/PKY7 in SHy (4.E27);
//!   `Dt` with `QDZ3 |gamma*|` (4.E43); equivalent slips `sqrt(a^2 + (Kx/Ky)^2 k^2) sgn a` (4.E77);
//!   `Mz' = -t Gyk Fy0(gamma = 0)` and `Mz0' = -t0 Fy0(gamma = 0)` (as MFeval, which matches TNO);
//!   `My = -R0 Fz0 LMY (... + (QSY5 + QSY6 Fz/Fz0) gamma^2)(Fz/Fz0)^QSY7 (p/p0)^QSY8` (MFeval / paper
//!   A48: the book's 4.E70 has Fz in place of Fz0); inflation pressure terms with
//!   `dpi = (p - p0)/p0` (p = INFLPRES or IP, p0 = NOMPRES or IP_NOM; dpi = 0 if either is absent);
//!   relaxation lengths `|Kxk|/Cx`, `|Kya|/Cy` with the `[STRUCTURAL]` stiffnesses and PCFX/PCFY.
//! - Both: Chrono's deviations are *not* copied: Kya is scaled by LKY (not LMUY), mu_y uses
//!   `(1 - PDY3 gamma^2)`, sigma_kappa uses `exp(-PTX3 dfz)`. Pressure terms (PPX*, PPY*, PPZ1/QPZ1,
//!   PPZ2/QPZ2, PPMX1/QPX1, PFZ1/QPFZ1) and the MF 6.1 generalisations (PKY4 default 2, PKY5, PEY5,
//!   RBX3, RBY4, QDZ10/11, QSX4..14) are honoured in both versions when a file has them.
//! - Mx (both): TNO manual form `R0 Fz LMX [QSX1 LVMX - QSX2 gamma (1 + PPMX1 dpi) + QSX3 Fy/Fz0
//!   + QSX4 cos(QSX5 atan((QSX6 Fz/Fz0)^2)) sin(QSX7 gamma + QSX8 atan(QSX9 Fy/Fz0))
//!   + QSX10 atan(QSX11 Fz/Fz0) gamma] + R0 LMX (Fy (QSX13 + QSX14|gamma|) - Fz QSX12 gamma|gamma|)`,
//!   which reduces to the MF 5.2 `R0 Fz (QSX1 LVMX - QSX2 gamma + QSX3 Fy/Fz0) LMX`.
//!
//! Defaults: a missing coefficient is 0, a missing scaling factor is 1, except the structural
//! constants PKY4 = 2 (the "2" of the MF 5.2 Kya formula), Q_RE0 = 1, QSY7 = 1 (MF 6.1, My ~ Fz),
//! LONGVL = 16.7 m/s, VXLOW = 1 m/s. FNOMIN and UNLOADED_RADIUS are required.
//!
//! Limits (wheelload choices, each reported by [`MagicFormula::from_tir`] as a note):
//! - Above FZMAX (`[VERTICAL_FORCE_RANGE]`) the coefficients are frozen at FZMAX and all forces and
//!   moments are scaled by Fz/FZMAX (MF load polynomials extrapolate badly: mu can reach 0).
//! - No turn slip (all zeta = 1), no gyroscopic couple (QTZ1, MBELT), no low-speed damping (PTX4,
//!   PTY3), no speed-dependent friction (LMUV), no MF-Swift / MF 6.2 structure, contact patch or
//!   enveloping, no rim bottoming; other slip/camber validity ranges are not enforced.
//! - `forces` is steady state: relaxation (transient slip) is built on top by the contact model
//!   using [`MagicFormula::relaxation_lengths`].
//! - Guards: B = K/(C D + eps sgn(C D)), Ky' = Ky + eps sgn(Ky) with eps = 1e-6 (N), PKY2 + 1e-12;
//!   Fz <= 0 gives zero.
//!
//! Cost: everything that does not depend on the slip state is precomputed in `from_tir`; `forces`
//! allocates nothing and evaluates each transcendental once (measured time per call in
//! `tests/tire_files.rs`, `timing_forces`).

// `!(x > 0.0)` is used on purpose: it also catches NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use std::f64::consts::FRAC_2_PI;
use std::path::Path;

use super::tir::{TirFile, TirValue, TireError};

const EPS: f64 = 1e-6;
/// Ratios of the total longitudinal/lateral tyre stiffness to the vertical stiffness used for the
/// relaxation-length fallback (TNO car 205/60R15: 3.82e5/2.097e5 and 1.58e5/2.097e5, docs/physics.md §2.4).
const CX_OVER_CZ: f64 = 1.82;
const CY_OVER_CZ: f64 = 0.75;
/// Smallest relaxation length returned (m): lengths go to 0 with Fz.
const SIGMA_MIN: f64 = 1e-3;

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

/// All coefficients (SI) as read, with defaults applied. Field names follow the file keys.
#[allow(non_snake_case)]
#[derive(Clone, Debug, Default)]
struct Coefs {
    // general
    FNOMIN: f64,
    R0: f64,
    WIDTH: f64,
    LONGVL: f64,
    VXLOW: f64,
    FZMAX: f64,
    p: f64,
    p0: f64,
    // vertical
    CZ: f64,
    CDAMP: f64,
    QFZ1: f64,
    QFZ2: f64,
    PFZ1: f64,
    BREFF: f64,
    DREFF: f64,
    FREFF: f64,
    Q_RE0: f64,
    Q_V1: f64,
    has_reff: bool,
    // structural
    CX0: f64,
    CY0: f64,
    PCFX1: f64,
    PCFX2: f64,
    PCFX3: f64,
    PCFY1: f64,
    PCFY2: f64,
    PCFY3: f64,
    // scaling
    LFZO: f64,
    LCX: f64,
    LMUX: f64,
    LEX: f64,
    LKX: f64,
    LHX: f64,
    LVX: f64,
    LGAX: f64,
    LCY: f64,
    LMUY: f64,
    LEY: f64,
    LKY: f64,
    LHY: f64,
    LVY: f64,
    LGAY: f64,
    LKYC: f64,
    LTR: f64,
    LRES: f64,
    LGAZ: f64,
    LKZC: f64,
    LXAL: f64,
    LYKA: f64,
    LVYKA: f64,
    LS: f64,
    LSGKP: f64,
    LSGAL: f64,
    LMX: f64,
    LVMX: f64,
    LMY: f64,
    LCZ: f64,
    // longitudinal
    PCX1: f64,
    PDX1: f64,
    PDX2: f64,
    PDX3: f64,
    PEX1: f64,
    PEX2: f64,
    PEX3: f64,
    PEX4: f64,
    PKX1: f64,
    PKX2: f64,
    PKX3: f64,
    PHX1: f64,
    PHX2: f64,
    PVX1: f64,
    PVX2: f64,
    PPX1: f64,
    PPX2: f64,
    PPX3: f64,
    PPX4: f64,
    RBX1: f64,
    RBX2: f64,
    RBX3: f64,
    RCX1: f64,
    REX1: f64,
    REX2: f64,
    RHX1: f64,
    PTX1: f64,
    PTX2: f64,
    PTX3: f64,
    // overturning
    QSX: [f64; 15], // index 1..=14
    PPMX1: f64,
    // lateral
    PCY1: f64,
    PDY1: f64,
    PDY2: f64,
    PDY3: f64,
    PEY1: f64,
    PEY2: f64,
    PEY3: f64,
    PEY4: f64,
    PEY5: f64,
    PKY1: f64,
    PKY2: f64,
    PKY3: f64,
    PKY4: f64,
    PKY5: f64,
    PKY6: f64,
    PKY7: f64,
    PHY1: f64,
    PHY2: f64,
    PHY3: f64,
    PVY1: f64,
    PVY2: f64,
    PVY3: f64,
    PVY4: f64,
    PPY1: f64,
    PPY2: f64,
    PPY3: f64,
    PPY4: f64,
    PPY5: f64,
    RBY1: f64,
    RBY2: f64,
    RBY3: f64,
    RBY4: f64,
    RCY1: f64,
    REY1: f64,
    REY2: f64,
    RHY1: f64,
    RHY2: f64,
    RVY1: f64,
    RVY2: f64,
    RVY3: f64,
    RVY4: f64,
    RVY5: f64,
    RVY6: f64,
    PTY1: f64,
    PTY2: f64,
    // rolling
    QSY: [f64; 9], // index 1..=8
    // aligning
    QBZ1: f64,
    QBZ2: f64,
    QBZ3: f64,
    QBZ4: f64,
    QBZ5: f64,
    QBZ9: f64,
    QBZ10: f64,
    QCZ1: f64,
    QDZ1: f64,
    QDZ2: f64,
    QDZ3: f64,
    QDZ4: f64,
    QDZ6: f64,
    QDZ7: f64,
    QDZ8: f64,
    QDZ9: f64,
    QDZ10: f64,
    QDZ11: f64,
    QEZ1: f64,
    QEZ2: f64,
    QEZ3: f64,
    QEZ4: f64,
    QEZ5: f64,
    QHZ1: f64,
    QHZ2: f64,
    QHZ3: f64,
    QHZ4: f64,
    PPZ1: f64,
    PPZ2: f64,
    SSZ1: f64,
    SSZ2: f64,
    SSZ3: f64,
    SSZ4: f64,
}

/// Which relaxation-length formula applies.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Relax {
    /// MF 5.2 PTX/PTY formulas.
    Mf52,
    /// |K|/C with a carcass stiffness C0 (from `[STRUCTURAL]` or the Cz-ratio fallback).
    Stiffness(f64),
}

/// Steady-state Magic Formula tyre (see the module documentation).
#[derive(Clone, Debug)]
pub struct MagicFormula {
    c: Coefs,
    version: MfVersion,
    side: Side,
    source: String,
    deflection_curve: Option<Vec<(f64, f64)>>,
    relax_x: Relax,
    relax_y: Relax,
    // ---- precomputed, load independent ----
    fz0p: f64,
    inv_fz0p: f64,
    inv_fz0: f64,
    dpi: f64,
    cx: f64,
    cy: f64,
    mux_p: f64,
    kx_p: f64,
    muy_p: f64,
    ky_p: f64,
    ky2_p: f64,
    kyg_p: f64,
    lky_lmuy: f64,
    dt_p: f64,
    dr_cam_p: f64,
    dr_p: f64,
    s_p: f64,
    combined_x: bool,
    combined_y: bool,
    my_p: f64,
    cz_eff: f64,
    qfz1: f64,
}

/// Intermediate results of the pure lateral force.
#[derive(Clone, Copy, Debug, Default)]
struct Fy0 {
    fy0: f64,
    kya: f64,
    shy: f64,
    svy: f64,
    by: f64,
    muy: f64,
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
fn sin_2atan(x: f64) -> f64 {
    2.0 * x / (1.0 + x * x)
}

/// cos(atan(x)) = 1/sqrt(1 + x^2).
#[inline(always)]
fn cos_atan(x: f64) -> f64 {
    1.0 / (1.0 + x * x).sqrt()
}

// --------------------------------------------------------------------------------------------------
// Reading
// --------------------------------------------------------------------------------------------------

/// Reads coefficients from a TirFile, remembering which keys were used.
struct Loader<'a> {
    f: &'a TirFile,
    used: std::collections::HashSet<String>,
}

impl<'a> Loader<'a> {
    fn num(&mut self, key: &str) -> Result<Option<f64>, TireError> {
        self.used.insert(key.to_string());
        self.f.number_anywhere(key)
    }
    fn or(&mut self, key: &str, d: f64) -> Result<f64, TireError> {
        Ok(self.num(key)?.unwrap_or(d))
    }
    fn z(&mut self, key: &str) -> Result<f64, TireError> {
        self.or(key, 0.0)
    }
    fn one(&mut self, key: &str) -> Result<f64, TireError> {
        self.or(key, 1.0)
    }
    /// The first of several spellings that is present.
    fn alias(&mut self, keys: &[&str], d: f64) -> Result<f64, TireError> {
        let mut v = None;
        for k in keys {
            let x = self.num(k)?;
            if v.is_none() {
                v = x;
            }
        }
        Ok(v.unwrap_or(d))
    }
    fn has(&self, key: &str) -> bool {
        self.f.find(key).is_some()
    }
    fn text(&mut self, key: &str) -> Option<String> {
        self.used.insert(key.to_string());
        self.f.find(key).map(|(_, e)| match &e.value {
            TirValue::Text(s) => s.trim().to_string(),
            TirValue::Number(x) => format!("{x}"),
        })
    }
}

/// Human description of a USE_MODE value (ADAMS / TNO convention, docs/physics.md §2.2).
fn describe_use_mode(m: i64) -> String {
    let a = m.abs();
    let base = match a % 10 {
        0 => "Fz only",
        1 => "Fx/My only",
        2 => "Fy/Mx/Mz only",
        3 => "uncombined slip",
        4 => "combined slip",
        5 => "combined slip + turn slip",
        _ => "unknown force mode",
    };
    let mut s = base.to_string();
    match (a / 10) % 10 {
        0 => {}
        1 => s.push_str(", linear relaxation"),
        2 => s.push_str(", nonlinear relaxation"),
        3 => s.push_str(", rigid ring"),
        _ => s.push_str(", unknown dynamics digit"),
    }
    match (a / 100) % 10 {
        0 => {}
        1 => s.push_str(", smooth road contact"),
        4 => s.push_str(", 2-D road contact"),
        5 => s.push_str(", 3-D enveloping contact"),
        _ => s.push_str(", road contact option"),
    }
    if m < 0 {
        s.push_str(", mirrored characteristics");
    }
    s
}

/// Reason a key is not used, for the notes (None = generic).
fn unused_reason(key: &str) -> Option<&'static str> {
    let k = key;
    if ["QTZ1", "MBELT", "LGYR"].contains(&k) {
        return Some("the gyroscopic couple is not modelled");
    }
    if ["PTX4", "PTY3", "DAMP_VLOW"].contains(&k) {
        return Some("MF low-speed damping is not modelled (wheelload's contact model has its own)");
    }
    if k == "LMUV" {
        return Some("speed-dependent friction (LMUV) is not modelled");
    }
    if ["LIP", "LMP"].contains(&k) {
        return Some("pressure/parking scaling factors are not modelled");
    }
    if [
        "Q_V2",
        "Q_FCX",
        "Q_FCY",
        "QFZ3",
        "Q_FZ3",
        "Q_FCY2",
        "Q_CAM",
        "Q_CAM1",
        "Q_CAM2",
        "Q_CAM3",
        "Q_FYS1",
        "Q_FYS2",
        "Q_FYS3",
        "DYNAMIC_STIFFNESS",
        "DYNAMIC_DAMPING",
        "MC_CONTOUR_A",
        "MC_CONTOUR_B",
    ]
    .contains(&k)
    {
        return Some("speed, Fx/Fy, camber and dynamic effects on the vertical stiffness are not modelled");
    }
    if ["BOTTOM_OFFST", "BOTTOM_STIFF", "BOTTOMING_RADIUS"].contains(&k) {
        return Some("rim bottoming is not modelled");
    }
    if ["Q_A1", "Q_A2"].contains(&k) {
        return Some("the contact patch length is not modelled");
    }
    if k == "QBZ6" {
        return Some("QBZ6 (book form of Bt) is not used: wheelload uses the QBZ4/QBZ5 form");
    }
    None
}

impl MagicFormula {
    /// Build from a parsed file. Returns the model and user-facing notes naming every section, mode
    /// or non-zero coefficient of the file that wheelload does not use, and every fallback taken.
    pub fn from_tir(f: &TirFile) -> Result<(MagicFormula, Vec<String>), TireError> {
        let src = f.source().to_string();
        let mut notes: Vec<String> = Vec::new();
        let mut ld = Loader { f, used: Default::default() };

        // ---- version ----
        let fittyp = ld.num("FITTYP")?;
        let pff = ld.text("PROPERTY_FILE_FORMAT").map(|s| s.to_ascii_uppercase());
        let version = match fittyp.map(|x| x.round() as i64) {
            Some(6) | Some(21) => MfVersion::Mf52,
            Some(61) => MfVersion::Mf61,
            Some(62) => {
                notes.push("FITTYP = 62 (MF 6.2): evaluated with the MF 6.1 force and moment equations; the MF 6.2 loaded-radius model, [STRUCTURAL] dynamics and the MF-Swift rigid ring are not supported".into());
                MfVersion::Mf61
            }
            Some(n) => {
                return Err(TireError::Unsupported {
                    source_name: src,
                    msg: format!("FITTYP = {n} is not supported (wheelload evaluates FITTYP 6/21 = MF 5.2 and 61/62 = MF 6.1)"),
                })
            }
            None => match pff.as_deref() {
                Some("PAC2002") | Some("MF_05") | Some("MF_52") | Some("MF52") => MfVersion::Mf52,
                Some("MF_61") | Some("MF61") | Some("MF_6.1") => MfVersion::Mf61,
                Some(other) => {
                    return Err(TireError::Unsupported {
                        source_name: src,
                        msg: format!(
                            "PROPERTY_FILE_FORMAT = '{other}' without FITTYP is not supported (wheelload reads 'PAC2002', 'MF_05', or FITTYP 6/21/61/62)"
                        ),
                    })
                }
                None => {
                    notes.push("neither FITTYP nor PROPERTY_FILE_FORMAT given: the file is read as MF 5.2 / PAC2002".into());
                    MfVersion::Mf52
                }
            },
        };
        let mf52 = version == MfVersion::Mf52;

        // ---- model ----
        let side = match ld.text("TYRESIDE").map(|s| s.to_ascii_uppercase()) {
            Some(s) if s.starts_with("RIGHT") => Side::Right,
            Some(s) if s.starts_with("LEFT") || s == "UNKNOWN" || s.is_empty() => Side::Left,
            Some(s) => {
                notes.push(format!("TYRESIDE = '{s}' is not LEFT/RIGHT: taken as LEFT"));
                Side::Left
            }
            None => Side::Left,
        };
        if let Some(m) = ld.num("USE_MODE")? {
            let m = m.round() as i64;
            if m != 4 {
                notes.push(format!(
                    "USE_MODE = {m} ({}): wheelload always evaluates combined slip (mode 4) steady state, with its own relaxation/contact model; {}",
                    describe_use_mode(m),
                    if m < 0 { "the sign (mirroring) is ignored: use MagicFormula::mirrored() per wheel side" } else { "the other options are not used" }
                ));
            }
        }
        let mut c = Coefs { LONGVL: ld.or("LONGVL", 16.7)?, VXLOW: ld.or("VXLOW", 1.0)?, ..Default::default() };
        if c.LONGVL <= 0.0 {
            return Err(value_err(f, "LONGVL", "must be > 0"));
        }
        if c.VXLOW <= 0.0 {
            notes.push(format!("VXLOW = {} <= 0: 1 m/s used for the My sign smoothing", c.VXLOW));
            c.VXLOW = 1.0;
        }

        // ---- dimensions ----
        c.R0 = ld.num("UNLOADED_RADIUS")?.ok_or_else(|| TireError::Missing {
            source_name: src.clone(),
            section: "DIMENSION".into(),
            key: "UNLOADED_RADIUS".into(),
        })?;
        if c.R0 <= 0.0 {
            return Err(value_err(f, "UNLOADED_RADIUS", "must be > 0"));
        }
        c.WIDTH = ld.z("WIDTH")?;
        for k in ["ASPECT_RATIO", "RIM_RADIUS", "RIM_WIDTH"] {
            ld.num(k)?;
        }

        // ---- vertical ----
        c.FNOMIN = ld.num("FNOMIN")?.ok_or_else(|| TireError::Missing { source_name: src.clone(), section: "VERTICAL".into(), key: "FNOMIN".into() })?;
        if c.FNOMIN <= 0.0 {
            return Err(value_err(f, "FNOMIN", "must be > 0"));
        }
        c.FZMAX = ld.num("FZMAX")?.filter(|x| *x > 0.0).unwrap_or(f64::INFINITY);
        for k in ["FZMIN", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "PRESMIN", "PRESMAX"] {
            ld.num(k)?;
        }
        c.p = ld.alias(&["INFLPRES", "IP"], f64::NAN)?;
        c.p0 = ld.alias(&["NOMPRES", "IP_NOM"], f64::NAN)?;
        let have_p = c.p.is_finite() && c.p0.is_finite() && c.p0 > 0.0;
        if !have_p {
            c.p = 0.0;
            c.p0 = 0.0;
        }
        c.LCZ = ld.one("LCZ")?;
        c.PFZ1 = ld.alias(&["PFZ1", "QPFZ1"], 0.0)?;
        c.QFZ2 = ld.alias(&["Q_FZ2", "QFZ2"], 0.0)?;
        let qfz1_file = {
            let a = ld.num("Q_FZ1")?;
            let b = ld.num("QFZ1")?;
            a.or(b)
        };
        let cz_file = ld.num("VERTICAL_STIFFNESS")?;
        c.CDAMP = match ld.num("VERTICAL_DAMPING")? {
            Some(d) => d,
            None => {
                notes.push("VERTICAL_DAMPING is missing: the tyre has no vertical damping (0 N s/m)".into());
                0.0
            }
        };
        c.BREFF = ld.z("BREFF")?;
        c.DREFF = ld.z("DREFF")?;
        c.FREFF = ld.z("FREFF")?;
        c.has_reff = ld.has("BREFF") || ld.has("DREFF") || ld.has("FREFF");
        c.Q_RE0 = ld.one("Q_RE0")?;
        c.Q_V1 = ld.z("Q_V1")?;
        // Deflection-load table (overrides QFZ1/QFZ2/VERTICAL_STIFFNESS).
        let deflection_curve = match f.table("DEFLECTION_LOAD_CURVE") {
            Some(t) if t.rows.len() >= 2 && t.columns.len() >= 2 => {
                let mut pts: Vec<(f64, f64)> = t.rows.iter().map(|r| (r[0], r[1])).collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                if pts[0].0 > 0.0 {
                    pts.insert(0, (0.0, 0.0));
                }
                if pts.windows(2).any(|w| w[1].0 <= w[0].0) {
                    return Err(TireError::Parse { source_name: src, line: t.line, msg: "[DEFLECTION_LOAD_CURVE]: deflections must be distinct".into() });
                }
                notes.push(format!(
                    "[DEFLECTION_LOAD_CURVE] ({} points) is used for the static vertical force (piecewise linear, last slope extrapolated); QFZ1/QFZ2/VERTICAL_STIFFNESS only set the nominal stiffness",
                    pts.len()
                ));
                Some(pts)
            }
            Some(_) => {
                notes.push("[DEFLECTION_LOAD_CURVE] has fewer than 2 rows: ignored".into());
                None
            }
            None => None,
        };
        // QFZ1 from the stiffness at nominal load: dFz/drho(Fz0) = Fz0/R0 sqrt(QFZ1^2 + 4 QFZ2).
        let (qfz1, cz) = match (qfz1_file, cz_file) {
            (Some(q1), cz) => {
                let czq = c.FNOMIN / c.R0 * (q1 * q1 + 4.0 * c.QFZ2).max(0.0).sqrt();
                if let Some(cz) = cz {
                    if ((cz - czq) / czq).abs() > 0.02 {
                        notes.push(format!("Q_FZ1 = {q1} implies {czq:.0} N/m at FNOMIN, VERTICAL_STIFFNESS = {cz:.0} N/m: Q_FZ1 is used for Fz(deflection)"));
                    }
                }
                (q1, czq)
            }
            (None, Some(cz)) => {
                let r = (cz * c.R0 / c.FNOMIN).powi(2) - 4.0 * c.QFZ2;
                if r <= 0.0 {
                    return Err(value_err(f, "VERTICAL_STIFFNESS", "too small for the given Q_FZ2 (QFZ1^2 = (Cz R0/Fz0)^2 - 4 Q_FZ2 <= 0)"));
                }
                (r.sqrt(), cz)
            }
            (None, None) => match &deflection_curve {
                Some(pts) => {
                    let cz = curve_slope_at_force(pts, c.FNOMIN);
                    (cz * c.R0 / c.FNOMIN, cz)
                }
                None => {
                    return Err(TireError::Missing {
                        source_name: src,
                        section: "VERTICAL".into(),
                        key: "VERTICAL_STIFFNESS (or Q_FZ1, or [DEFLECTION_LOAD_CURVE])".into(),
                    })
                }
            },
        };
        if cz <= 0.0 {
            return Err(value_err(f, "VERTICAL_STIFFNESS", "must be > 0"));
        }
        c.QFZ1 = qfz1;
        c.CZ = cz;

        // ---- structural (MF 6.1 relaxation) ----
        c.CX0 = ld.z("LONGITUDINAL_STIFFNESS")?;
        c.CY0 = ld.z("LATERAL_STIFFNESS")?;
        c.PCFX1 = ld.z("PCFX1")?;
        c.PCFX2 = ld.z("PCFX2")?;
        c.PCFX3 = ld.z("PCFX3")?;
        c.PCFY1 = ld.z("PCFY1")?;
        c.PCFY2 = ld.z("PCFY2")?;
        c.PCFY3 = ld.z("PCFY3")?;

        // ---- scaling ----
        c.LFZO = ld.one("LFZO")?;
        c.LCX = ld.one("LCX")?;
        c.LMUX = ld.one("LMUX")?;
        c.LEX = ld.one("LEX")?;
        c.LKX = ld.one("LKX")?;
        c.LHX = ld.one("LHX")?;
        c.LVX = ld.one("LVX")?;
        c.LCY = ld.one("LCY")?;
        c.LMUY = ld.one("LMUY")?;
        c.LEY = ld.one("LEY")?;
        c.LKY = ld.one("LKY")?;
        c.LHY = ld.one("LHY")?;
        c.LVY = ld.one("LVY")?;
        c.LTR = ld.one("LTR")?;
        c.LRES = ld.one("LRES")?;
        c.LXAL = ld.one("LXAL")?;
        c.LYKA = ld.one("LYKA")?;
        c.LVYKA = ld.one("LVYKA")?;
        c.LS = ld.one("LS")?;
        c.LMX = ld.one("LMX")?;
        c.LVMX = ld.one("LVMX")?;
        c.LMY = ld.one("LMY")?;
        if mf52 {
            c.LGAX = ld.one("LGAX")?;
            c.LGAY = ld.one("LGAY")?;
            c.LGAZ = ld.one("LGAZ")?;
            c.LSGKP = ld.one("LSGKP")?;
            c.LSGAL = ld.one("LSGAL")?;
            c.LKYC = ld.alias(&["LKYC", "LKYG", "LKG"], 1.0)?;
            c.LKZC = ld.one("LKZC")?;
        } else {
            c.LGAX = 1.0;
            c.LGAY = 1.0;
            c.LGAZ = 1.0;
            c.LSGKP = 1.0;
            c.LSGAL = 1.0;
            c.LKYC = ld.one("LKYC")?;
            c.LKZC = ld.one("LKZC")?;
        }
        if c.LFZO <= 0.0 {
            return Err(value_err(f, "LFZO", "must be > 0"));
        }
        if c.LMUY == 0.0 {
            return Err(value_err(f, "LMUY", "must not be 0 (it divides Bt and Br)"));
        }

        // ---- longitudinal ----
        c.PCX1 = ld.z("PCX1")?;
        c.PDX1 = ld.z("PDX1")?;
        c.PDX2 = ld.z("PDX2")?;
        c.PDX3 = ld.z("PDX3")?;
        c.PEX1 = ld.z("PEX1")?;
        c.PEX2 = ld.z("PEX2")?;
        c.PEX3 = ld.z("PEX3")?;
        c.PEX4 = ld.z("PEX4")?;
        c.PKX1 = ld.z("PKX1")?;
        c.PKX2 = ld.z("PKX2")?;
        c.PKX3 = ld.z("PKX3")?;
        c.PHX1 = ld.z("PHX1")?;
        c.PHX2 = ld.z("PHX2")?;
        c.PVX1 = ld.z("PVX1")?;
        c.PVX2 = ld.z("PVX2")?;
        c.PPX1 = ld.z("PPX1")?;
        c.PPX2 = ld.z("PPX2")?;
        c.PPX3 = ld.z("PPX3")?;
        c.PPX4 = ld.z("PPX4")?;
        c.RBX1 = ld.z("RBX1")?;
        c.RBX2 = ld.z("RBX2")?;
        c.RBX3 = ld.z("RBX3")?;
        c.RCX1 = ld.z("RCX1")?;
        c.REX1 = ld.z("REX1")?;
        c.REX2 = ld.z("REX2")?;
        c.RHX1 = ld.z("RHX1")?;
        if mf52 {
            c.PTX1 = ld.z("PTX1")?;
            c.PTX2 = ld.z("PTX2")?;
            c.PTX3 = ld.z("PTX3")?;
        }
        // ---- overturning ----
        for i in 1..=14 {
            c.QSX[i] = ld.z(&format!("QSX{i}"))?;
        }
        c.PPMX1 = ld.alias(&["PPMX1", "QPX1"], 0.0)?;
        // ---- lateral ----
        c.PCY1 = ld.z("PCY1")?;
        c.PDY1 = ld.z("PDY1")?;
        c.PDY2 = ld.z("PDY2")?;
        c.PDY3 = ld.z("PDY3")?;
        c.PEY1 = ld.z("PEY1")?;
        c.PEY2 = ld.z("PEY2")?;
        c.PEY3 = ld.z("PEY3")?;
        c.PEY4 = ld.z("PEY4")?;
        c.PEY5 = ld.z("PEY5")?;
        c.PKY1 = ld.z("PKY1")?;
        c.PKY2 = ld.z("PKY2")?;
        c.PKY3 = ld.z("PKY3")?;
        c.PKY4 = ld.or("PKY4", 2.0)?;
        c.PKY5 = ld.z("PKY5")?;
        if mf52 {
            c.PHY3 = ld.z("PHY3")?;
            c.PTY1 = ld.z("PTY1")?;
            c.PTY2 = ld.z("PTY2")?;
        } else {
            c.PKY6 = ld.z("PKY6")?;
            c.PKY7 = ld.z("PKY7")?;
            c.PPY5 = ld.z("PPY5")?;
        }
        c.PHY1 = ld.z("PHY1")?;
        c.PHY2 = ld.z("PHY2")?;
        c.PVY1 = ld.z("PVY1")?;
        c.PVY2 = ld.z("PVY2")?;
        c.PVY3 = ld.z("PVY3")?;
        c.PVY4 = ld.z("PVY4")?;
        c.PPY1 = ld.z("PPY1")?;
        c.PPY2 = ld.z("PPY2")?;
        c.PPY3 = ld.z("PPY3")?;
        c.PPY4 = ld.z("PPY4")?;
        c.RBY1 = ld.z("RBY1")?;
        c.RBY2 = ld.z("RBY2")?;
        c.RBY3 = ld.z("RBY3")?;
        c.RBY4 = ld.z("RBY4")?;
        c.RCY1 = ld.z("RCY1")?;
        c.REY1 = ld.z("REY1")?;
        c.REY2 = ld.z("REY2")?;
        c.RHY1 = ld.z("RHY1")?;
        c.RHY2 = ld.z("RHY2")?;
        c.RVY1 = ld.z("RVY1")?;
        c.RVY2 = ld.z("RVY2")?;
        c.RVY3 = ld.z("RVY3")?;
        c.RVY4 = ld.z("RVY4")?;
        c.RVY5 = ld.z("RVY5")?;
        c.RVY6 = ld.z("RVY6")?;
        // ---- rolling ----
        for i in 1..=8 {
            c.QSY[i] = ld.z(&format!("QSY{i}"))?;
        }
        if !mf52 && !ld.has("QSY7") {
            c.QSY[7] = 1.0;
            if ld.has("QSY1") {
                notes.push("QSY7 is missing: 1 used (My proportional to Fz, as in MF 5.2)".into());
            }
        }
        // ---- aligning ----
        c.QBZ1 = ld.z("QBZ1")?;
        c.QBZ2 = ld.z("QBZ2")?;
        c.QBZ3 = ld.z("QBZ3")?;
        c.QBZ4 = ld.z("QBZ4")?;
        c.QBZ5 = ld.z("QBZ5")?;
        c.QBZ9 = ld.z("QBZ9")?;
        c.QBZ10 = ld.z("QBZ10")?;
        c.QCZ1 = ld.z("QCZ1")?;
        c.QDZ1 = ld.z("QDZ1")?;
        c.QDZ2 = ld.z("QDZ2")?;
        c.QDZ3 = ld.z("QDZ3")?;
        c.QDZ4 = ld.z("QDZ4")?;
        c.QDZ6 = ld.z("QDZ6")?;
        c.QDZ7 = ld.z("QDZ7")?;
        c.QDZ8 = ld.z("QDZ8")?;
        c.QDZ9 = ld.z("QDZ9")?;
        c.QDZ10 = ld.z("QDZ10")?;
        c.QDZ11 = ld.z("QDZ11")?;
        c.QEZ1 = ld.z("QEZ1")?;
        c.QEZ2 = ld.z("QEZ2")?;
        c.QEZ3 = ld.z("QEZ3")?;
        c.QEZ4 = ld.z("QEZ4")?;
        c.QEZ5 = ld.z("QEZ5")?;
        c.QHZ1 = ld.z("QHZ1")?;
        c.QHZ2 = ld.z("QHZ2")?;
        c.QHZ3 = ld.z("QHZ3")?;
        c.QHZ4 = ld.z("QHZ4")?;
        c.PPZ1 = ld.alias(&["PPZ1", "QPZ1"], 0.0)?;
        c.PPZ2 = ld.alias(&["PPZ2", "QPZ2"], 0.0)?;
        c.SSZ1 = ld.z("SSZ1")?;
        c.SSZ2 = ld.z("SSZ2")?;
        c.SSZ3 = ld.z("SSZ3")?;
        c.SSZ4 = ld.z("SSZ4")?;

        // ---- relaxation formula ----
        let cz_eff = c.CZ * c.LCZ;
        let (relax_x, relax_y);
        if mf52 && c.PTX1 != 0.0 {
            relax_x = Relax::Mf52;
        } else if c.CX0 > 0.0 {
            relax_x = Relax::Stiffness(c.CX0);
        } else {
            relax_x = Relax::Stiffness(CX_OVER_CZ * cz_eff);
            notes.push(format!(
                "no longitudinal relaxation data ({}): sigma_kappa = Kxk/Cx with Cx = {CX_OVER_CZ} x vertical stiffness = {:.0} N/m (TNO 205/60R15 ratio)",
                if mf52 { "PTX1" } else { "LONGITUDINAL_STIFFNESS" },
                CX_OVER_CZ * cz_eff
            ));
        }
        if mf52 && c.PTY1 != 0.0 && c.PTY2 != 0.0 {
            relax_y = Relax::Mf52;
        } else if c.CY0 > 0.0 {
            relax_y = Relax::Stiffness(c.CY0);
        } else {
            relax_y = Relax::Stiffness(CY_OVER_CZ * cz_eff);
            notes.push(format!(
                "no lateral relaxation data ({}): sigma_alpha = |Kya|/Cy with Cy = {CY_OVER_CZ} x vertical stiffness = {:.0} N/m (TNO 205/60R15 ratio)",
                if mf52 { "PTY1/PTY2" } else { "LATERAL_STIFFNESS" },
                CY_OVER_CZ * cz_eff
            ));
        }

        // ---- notes on missing groups ----
        if c.RBX1 == 0.0 && c.RBX3 == 0.0 && c.RBY1 == 0.0 && c.RBY4 == 0.0 {
            notes.push(
                "no combined-slip coefficients (RBX*, RBY*): Gxa = Gyk = 1, combined Fx and Fy are the pure-slip forces (they can exceed the friction ellipse)"
                    .into(),
            );
        } else if c.RBX1 == 0.0 && c.RBX3 == 0.0 {
            notes.push("no RBX1: Gxa = 1 (Fx is not reduced by side slip)".into());
        } else if c.RBY1 == 0.0 && c.RBY4 == 0.0 {
            notes.push("no RBY1: Gyk = 1 (Fy is not reduced by longitudinal slip)".into());
        }
        if !f.has_section("ROLLING_COEFFICIENTS") && c.QSY.iter().all(|x| *x == 0.0 || *x == 1.0) {
            notes.push("no [ROLLING_COEFFICIENTS]: rolling resistance moment My = 0".into());
        }
        if !f.has_section("OVERTURNING_COEFFICIENTS") && c.QSX.iter().all(|x| *x == 0.0) {
            notes.push("no [OVERTURNING_COEFFICIENTS]: contact-patch overturning moment Mx = 0".into());
        }
        if c.FZMAX.is_finite() {
            notes.push(format!(
                "loads above FZMAX = {:.0} N: coefficients frozen at FZMAX, forces and moments scaled by Fz/FZMAX (wheelload extrapolation)",
                c.FZMAX
            ));
        }
        let ranges: Vec<&str> =
            ["LONG_SLIP_RANGE", "SLIP_ANGLE_RANGE", "INCLINATION_ANGLE_RANGE", "PRESSURE_RANGE"].into_iter().filter(|s| f.has_section(s)).collect();
        if !ranges.is_empty() {
            notes.push(format!(
                "{}: validity ranges are not enforced, the formulas are evaluated outside them",
                ranges.iter().map(|s| format!("[{s}]")).collect::<Vec<_>>().join(", ")
            ));
        }
        let pressure_terms =
            [c.PPX1, c.PPX2, c.PPX3, c.PPX4, c.PPY1, c.PPY2, c.PPY3, c.PPY4, c.PPY5, c.PPZ1, c.PPZ2, c.PPMX1, c.PFZ1, c.PCFX3, c.PCFY3, c.QSY[8]];
        if !have_p && pressure_terms.iter().any(|x| *x != 0.0) {
            notes.push(
                "pressure coefficients are given but no inflation/nominal pressure (INFLPRES/NOMPRES or IP/IP_NOM): evaluated at nominal pressure (dpi = 0)"
                    .into(),
            );
        }

        // ---- notes on sections and keys not used ----
        notes.extend(unused_notes(f, &ld.used, version));

        let mf = MagicFormula::build(c, version, side, src, deflection_curve, relax_x, relax_y);
        Ok((mf, notes))
    }

    /// Parse `text` (named `source` in errors) and build.
    pub fn from_tir_str(text: &str, source: &str) -> Result<(MagicFormula, Vec<String>), TireError> {
        MagicFormula::from_tir(&TirFile::parse(text, source)?)
    }

    /// Read a `.tir` file and build.
    pub fn from_tir_path(path: impl AsRef<Path>) -> Result<(MagicFormula, Vec<String>), TireError> {
        MagicFormula::from_tir(&TirFile::from_path(path)?)
    }

    /// Precompute everything that does not depend on the slip state.
    fn build(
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

    // ----------------------------------------------------------------------------------------------
    // Evaluation
    // ----------------------------------------------------------------------------------------------

    /// Load actually used in the coefficient formulas (frozen above FZMAX) and the scale factor.
    #[inline(always)]
    fn load(&self, fz: f64) -> (f64, f64) {
        if fz > self.c.FZMAX {
            (self.c.FZMAX, fz / self.c.FZMAX)
        } else {
            (fz, 1.0)
        }
    }

    /// Camber per channel (x, y, z) and the slip angle as used by the formulas.
    #[inline(always)]
    fn inputs(&self, alpha: f64, gamma: f64) -> (f64, f64, f64, f64) {
        match self.version {
            MfVersion::Mf52 => (gamma * self.c.LGAX, gamma * self.c.LGAY, gamma * self.c.LGAZ, alpha),
            MfVersion::Mf61 => {
                let g = gamma.sin();
                (g, g, g, alpha.tan())
            }
        }
    }

    /// Pure longitudinal force; returns (Fx0, Kxk, mu_x).
    #[inline(always)]
    fn fx0(&self, fz: f64, dfz: f64, kappa: f64, gx: f64) -> (f64, f64, f64) {
        let c = &self.c;
        let shx = (c.PHX1 + c.PHX2 * dfz) * c.LHX;
        let kx = kappa + shx;
        let mux = (c.PDX1 + c.PDX2 * dfz) * (1.0 - c.PDX3 * gx * gx) * self.mux_p;
        let dx = mux * fz;
        let ex = ((c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1.0 - c.PEX4 * sgn(kx)) * c.LEX).min(1.0);
        let kxk = fz * (c.PKX1 + c.PKX2 * dfz) * (c.PKX3 * dfz).exp() * self.kx_p;
        let bx = kxk / guard(self.cx * dx);
        let svx = fz * (c.PVX1 + c.PVX2 * dfz) * c.LVX * c.LMUX;
        (dx * mf_sin(bx, self.cx, ex, kx) + svx, kxk, mux)
    }

    /// Cornering stiffness Kya (N/rad) at the formula camber gy.
    #[inline(always)]
    fn kya(&self, fz: f64, gy: f64) -> f64 {
        let c = &self.c;
        let d = (c.PKY2 + c.PKY5 * gy * gy) * self.ky2_p;
        let den = d + 1e-12 * sgn(d);
        let x = fz * self.inv_fz0p / den;
        // sin(2·atan x) = 2x/(1 + x²) exactly: the MF 5.2 form (PKY4 = 2) without two transcendentals.
        let shape = if c.PKY4 == 2.0 { 2.0 * x / (1.0 + x * x) } else { (c.PKY4 * x.atan()).sin() };
        self.ky_p * (1.0 - c.PKY3 * gy.abs()) * shape
    }

    /// Pure lateral force and its intermediates.
    #[inline(always)]
    fn fy0(&self, fz: f64, dfz: f64, a: f64, gy: f64) -> Fy0 {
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
        let svy = fz * (c.PVY1 + c.PVY2 * dfz) * c.LVY * c.LMUY + svyg;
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

        // pure slip
        let (fx0, kxk, _mux) = self.fx0(fz, dfz, kappa, gx);
        let y = self.fy0(fz, dfz, a, gy);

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
        let svyk = if dvyk != 0.0 && c.RVY6 * kappa != 0.0 { dvyk * (c.RVY5 * (c.RVY6 * kappa).atan()).sin() * c.LVYKA } else { 0.0 };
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
                    gyk * self.fy0(fz, dfz, a, 0.0).fy0
                }
            }
        };
        let ssz = self.s_p * (c.SSZ1 + c.SSZ2 * fy * self.inv_fz0p + (c.SSZ3 + c.SSZ4 * dfz) * gz);
        let mz = -t * fy_prime + mzr + ssz * fx;

        let mx = self.mx(fz, fy, s.gamma);
        let my = self.my(fz, fx, s.gamma, s.vx);
        ContactForces { fx: fx * scale, fy: fy * scale, mx: mx * scale, my: my * scale, mz: mz * scale }
    }

    /// Overturning moment (TNO manual form, reduces to MF 5.2).
    #[inline(always)]
    fn mx(&self, fz: f64, fy: f64, gamma: f64) -> f64 {
        let q = &self.c.QSX;
        if q.iter().all(|x| *x == 0.0) {
            return 0.0;
        }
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
        self.fx0(f, dfz, kappa, gx).0 * scale
    }

    /// Pure lateral force Fy0 (N) at longitudinal slip 0.
    pub fn pure_fy(&self, fz: f64, alpha: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (_, gy, _, a) = self.inputs(alpha, gamma);
        self.fy0(f, dfz, a, gy).fy0 * scale
    }

    /// Pure aligning moment Mz0 (N m) at longitudinal slip 0, forward rolling (4.E31-47).
    pub fn pure_mz(&self, fz: f64, alpha: f64, gamma: f64) -> f64 {
        if !(fz > 0.0) {
            return 0.0;
        }
        let (f, scale) = self.load(fz);
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        let (_, gy, gz, a) = self.inputs(alpha, gamma);
        let y = self.fy0(f, dfz, a, gy);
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
                    self.fy0(f, dfz, a, 0.0).fy0
                }
            }
        };
        (-t0 * fy_t + mzr0) * scale
    }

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
        self.fx0(f, dfz, 0.0, 0.0).1 * scale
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
        self.fy0(f, dfz, 0.0, gy).shy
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
                    (self.fx0(f, dfz, 0.0, 0.0).1 / cx).abs()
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

    /// Effective vertical stiffness at nominal load (N/m): VERTICAL_STIFFNESS (or the one implied by
    /// Q_FZ1 / the deflection curve) x LCZ x (1 + PFZ1 dpi).
    pub fn vertical_stiffness(&self) -> f64 {
        self.cz_eff
    }

    /// Vertical damping coefficient (N s/m), VERTICAL_DAMPING.
    pub fn vertical_damping(&self) -> f64 {
        self.c.CDAMP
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

    /// The same tyre with its vertical stiffness scaled by `scale` (on LCZ, the file's own scaling factor of
    /// the vertical stiffness: the elastic force, the static deflection and the stiffness all follow).
    pub fn with_vertical_stiffness_scaled(&self, scale: f64) -> MagicFormula {
        let mut c = self.c.clone();
        c.LCZ *= scale;
        MagicFormula::build(c, self.version, self.side, self.source.clone(), self.deflection_curve.clone(), self.relax_x, self.relax_y)
    }

    /// The same tyre at another inflation pressure (Pa); the pressure terms need a nominal pressure in
    /// the file (otherwise it is set to `p` and dpi stays 0).
    pub fn with_inflation_pressure(&self, p: f64) -> MagicFormula {
        let mut c = self.c.clone();
        c.p = p;
        if !(c.p0 > 0.0) {
            c.p0 = p;
        }
        MagicFormula::build(c, self.version, self.side, self.source.clone(), self.deflection_curve.clone(), self.relax_x, self.relax_y)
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

    /// Peak friction coefficients (mu_x, mu_y) at load fz and zero camber (positive).
    pub fn friction_coefficients(&self, fz: f64) -> (f64, f64) {
        let c = &self.c;
        let (f, _) = self.load(fz.max(0.0));
        let dfz = (f - self.fz0p) * self.inv_fz0p;
        (((c.PDX1 + c.PDX2 * dfz) * self.mux_p).abs(), ((c.PDY1 + c.PDY2 * dfz) * self.muy_p).abs())
    }

    /// The same tyre mounted on the other side of the vehicle. With the slip state taken in the ISO
    /// axes of that wheel, `m.forces(k, a, g)` is the mirror image of `self.forces(k, -a, -g)`:
    /// Fx, My equal; Fy, Mx, Mz opposite. Flips the sign of the coefficients that make the tyre
    /// asymmetric (the 18 of Chrono's ChPac02Tire): PHY1, PHY2, PVY1, PVY2, PEY3, RHX1, RBY3, RVY1,
    /// RVY2, QBZ4, QDZ3 (MF 5.2 only: MF 6.1 uses |gamma|), QDZ6, QDZ7, QEZ4, QHZ1, QHZ2, SSZ1, QSX1.
    /// Terms multiplying an odd power of alpha or gamma mirror by themselves.
    pub fn mirrored(&self) -> MagicFormula {
        let mut c = self.c.clone();
        for v in [
            &mut c.PHY1,
            &mut c.PHY2,
            &mut c.PVY1,
            &mut c.PVY2,
            &mut c.PEY3,
            &mut c.RHX1,
            &mut c.RBY3,
            &mut c.RVY1,
            &mut c.RVY2,
            &mut c.QBZ4,
            &mut c.QDZ6,
            &mut c.QDZ7,
            &mut c.QEZ4,
            &mut c.QHZ1,
            &mut c.QHZ2,
            &mut c.SSZ1,
        ] {
            *v = -*v;
        }
        c.QSX[1] = -c.QSX[1];
        if self.version == MfVersion::Mf52 {
            c.QDZ3 = -c.QDZ3;
        }
        MagicFormula::build(c, self.version, self.side.other(), self.source.clone(), self.deflection_curve.clone(), self.relax_x, self.relax_y)
    }

    /// Side the tyre was measured on (TYRESIDE; LEFT if absent). Flipped by [`MagicFormula::mirrored`].
    pub fn tyre_side(&self) -> Side {
        self.side
    }

    /// The tyre for a wheel on `side`: `self` if it matches TYRESIDE, else [`MagicFormula::mirrored`].
    pub fn for_side(&self, side: Side) -> MagicFormula {
        if side == self.side {
            self.clone()
        } else {
            self.mirrored()
        }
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

fn value_err(f: &TirFile, key: &str, msg: &str) -> TireError {
    let (section, line) = f.find(key).map(|(s, e)| (s.to_string(), e.line)).unwrap_or_default();
    TireError::Value { source_name: f.source().to_string(), line, section, key: key.to_string(), msg: msg.to_string() }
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
fn curve_slope_at_force(pts: &[(f64, f64)], fz: f64) -> f64 {
    let x = curve_deflection(pts, fz);
    let h = 1e-6 * pts.last().map(|p| p.0).unwrap_or(1.0).max(1e-3);
    (curve_force(pts, x + h) - curve_force(pts, (x - h).max(0.0))) / (x + h - (x - h).max(0.0))
}

/// Notes about sections and keys of the file that the model does not use.
fn unused_notes(f: &TirFile, used: &std::collections::HashSet<String>, version: MfVersion) -> Vec<String> {
    use std::collections::BTreeMap;
    let vname = match version {
        MfVersion::Mf52 => "MF 5.2",
        MfVersion::Mf61 => "MF 6.1",
    };
    let mut notes = Vec::new();
    let whole_section = |name: &str| -> Option<String> {
        Some(match name {
            "SHAPE" => "[SHAPE] is not used: the contact is a single point, the cross-section shape of 3D enveloping contact is not modelled".into(),
            "BOTTOMING_CURVE" => "[BOTTOMING_CURVE] is not supported: rim bottoming is not modelled".into(),
            "INERTIA" => "[INERTIA] is not used by the tyre force model: wheel/tyre mass and inertia belong to the vehicle's wheel".into(),
            "CONTACT_PATCH" => "[CONTACT_PATCH] is not supported: contact patch size, enveloping (effective road) and MF-Swift are not modelled".into(),
            "TURNSLIP_COEFFICIENTS" => "[TURNSLIP_COEFFICIENTS] is not supported: turn slip is not modelled (all zeta = 1)".into(),
            _ => return None,
        })
    };
    let harmless_section = |name: &str| {
        matches!(
            name,
            "MDI_HEADER"
                | "UNITS"
                | "VERTICAL_FORCE_RANGE"
                | "LONG_SLIP_RANGE"
                | "SLIP_ANGLE_RANGE"
                | "INCLINATION_ANGLE_RANGE"
                | "PRESSURE_RANGE"
                | "DEFLECTION_LOAD_CURVE"
        )
    };
    let known_sections = [
        "MODEL",
        "DIMENSION",
        "OPERATING_CONDITIONS",
        "TIRE_CONDITIONS",
        "VERTICAL",
        "STRUCTURAL",
        "SCALING_COEFFICIENTS",
        "LONGITUDINAL_COEFFICIENTS",
        "OVERTURNING_COEFFICIENTS",
        "LATERAL_COEFFICIENTS",
        "ROLLING_COEFFICIENTS",
        "ALIGNING_COEFFICIENTS",
    ];
    let harmless_keys = [
        "MESSAGES",
        "FUNCTION_NAME",
        "N_TIRE_STATES",
        "USER_SUB_ID",
        "HMAX_LOCAL",
        "SWITCH_INTEG",
        "TIME_SWITCH_INTEG",
        "ROAD_INCREMENT",
        "ROAD_DIRECTION",
        "FILE_TYPE",
        "FILE_VERSION",
        "FILE_FORMAT",
        "TIRE_VERSION",
    ];
    let mut seen = std::collections::HashSet::new();
    // (reason) -> list of "KEY = v" per section
    let mut groups: BTreeMap<String, Vec<String>> = BTreeMap::new();
    for s in f.sections() {
        if !seen.insert(s.name.clone()) {
            continue;
        }
        if let Some(n) = whole_section(&s.name) {
            let nonzero = s.entries.values().any(|e| !matches!(e.value, TirValue::Number(x) if x == 0.0)) || !s.tables.is_empty();
            if nonzero || s.name == "SHAPE" || s.name == "BOTTOMING_CURVE" {
                notes.push(n);
            }
            continue;
        }
        if harmless_section(&s.name) {
            continue;
        }
        if !known_sections.contains(&s.name.as_str()) {
            if !s.entries.is_empty() || !s.tables.is_empty() {
                notes.push(format!("[{}] (line {}) is not a section wheelload uses: ignored", s.name, s.line));
            }
            continue;
        }
        for t in &s.tables {
            notes.push(format!("[{}] contains a numeric block at line {} ({} rows): ignored", s.name, t.line, t.rows.len()));
        }
        for (k, e) in &s.entries {
            if used.contains(k) || harmless_keys.contains(&k.as_str()) {
                continue;
            }
            let (neutral, shown) = match &e.value {
                TirValue::Number(x) => {
                    let neutral = if s.name == "SCALING_COEFFICIENTS" && k != "LMUV" { *x == 1.0 } else { *x == 0.0 };
                    (neutral, format!("{k} = {x}"))
                }
                TirValue::Text(t) => {
                    let u = t.to_ascii_uppercase();
                    let neutral = match k.as_str() {
                        "CONTACT_MODEL" => matches!(u.as_str(), "DEFAULT" | "POINT_FOLLOWER" | "SINGLE_POINT" | ""),
                        "BELT_DYNAMICS" => matches!(u.as_str(), "NO" | "OFF" | ""),
                        _ => false,
                    };
                    (neutral, format!("{k} = '{t}'"))
                }
            };
            if neutral {
                continue;
            }
            let reason = match k.as_str() {
                "CONTACT_MODEL" => "wheelload uses a single-point contact".to_string(),
                "BELT_DYNAMICS" => "belt (rigid ring) dynamics are not modelled".to_string(),
                "FE_METHOD" => "Chrono's friction-ellipse switch: wheelload always uses the MF combined-slip functions".to_string(),
                _ => match unused_reason(k) {
                    Some(r) => r.to_string(),
                    None if s.name == "STRUCTURAL" => "MF-Swift / rigid-ring structural dynamics are not modelled".to_string(),
                    None => format!("not part of the {vname} equations evaluated by wheelload"),
                },
            };
            groups.entry(reason).or_default().push(format!("[{}] {shown}", s.name));
        }
    }
    for (reason, keys) in groups {
        notes.push(format!("{}: {reason}", keys.join(", ")));
    }
    notes
}

#[cfg(test)]
mod tests {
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
            let y = m.fy0(fz, dfz, 0.0, 0.0);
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
                    let c = &m.c;
                    // at alpha = 0, Gxa = 1 exactly (alpha_s = SHxa)
                    let _ = c;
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
}
