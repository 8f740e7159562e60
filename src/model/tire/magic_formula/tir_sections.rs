//! Reading a `.tir` file into the coefficients: [`MagicFormula::from_tir`] (and its file and text
//! variants) calls one routine per section, each reading its keys with their defaults, checking them and
//! noting the fallbacks it takes; then the choice of the relaxation formulas and the notes on missing
//! coefficient groups and on unused content.

use std::path::Path;

use super::coefficients::{Coefs, MagicFormula, MfVersion, Relax, Side};
use super::unused_keys::unused_notes;
use super::vertical::curve_slope_at_force;
use crate::model::tire::tir::{TirFile, TirValue, TireError};

/// Ratios of the total longitudinal/lateral tyre stiffness to the vertical stiffness used for the
/// relaxation-length fallback (TNO car 205/60R15: 3.82e5/2.097e5 and 1.58e5/2.097e5, docs/physics.md §2.4).
const CX_OVER_CZ: f64 = 1.82;
const CY_OVER_CZ: f64 = 0.75;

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

impl MagicFormula {
    /// Build from a parsed file. Returns the model and user-facing notes naming every section, mode
    /// or non-zero coefficient of the file that wheelload does not use, and every fallback taken.
    /// The sections are read in this order; it decides which error a file with several faults reports.
    pub fn from_tir(f: &TirFile) -> Result<(MagicFormula, Vec<String>), TireError> {
        let mut notes: Vec<String> = Vec::new();
        require_force_coefficients(f)?;
        let mut ld = Loader { f, used: Default::default() };
        let mut c = Coefs::default();

        let version = read_model_version(&mut ld, &mut notes)?;
        let mf52 = version == MfVersion::Mf52;
        let side = read_model(&mut ld, &mut c, &mut notes)?;
        read_dimension(&mut ld, &mut c)?;
        read_ranges(&mut ld, &mut c)?;
        let have_p = read_operating_conditions(&mut ld, &mut c)?;
        let deflection_curve = read_vertical(&mut ld, &mut c, &mut notes)?;
        read_structural(&mut ld, &mut c)?;
        read_scaling(&mut ld, &mut c, mf52)?;
        read_longitudinal(&mut ld, &mut c, mf52)?;
        read_overturning(&mut ld, &mut c)?;
        read_lateral(&mut ld, &mut c, mf52)?;
        read_rolling(&mut ld, &mut c, mf52, &mut notes)?;
        read_aligning(&mut ld, &mut c)?;

        let (relax_x, relax_y) = relaxation_formulas(&c, mf52, &mut notes);
        notes_on_missing_groups(f, &c, have_p, &mut notes);
        notes.extend(unused_notes(f, &ld.used, version));

        let mf = MagicFormula::build(c, version, side, f.source().to_string(), deflection_curve, relax_x, relax_y);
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
}

/// `[MODEL]`, the equation set: FITTYP, else PROPERTY_FILE_FORMAT, else MF 5.2 with a note.
fn read_model_version(ld: &mut Loader, notes: &mut Vec<String>) -> Result<MfVersion, TireError> {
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
                source_name: ld.f.source().to_string(),
                msg: format!("FITTYP = {n} is not supported (wheelload evaluates FITTYP 6/21 = MF 5.2 and 61/62 = MF 6.1)"),
            })
        }
        None => match pff.as_deref() {
            Some("PAC2002") | Some("MF_05") | Some("MF_52") | Some("MF52") => MfVersion::Mf52,
            Some("MF_61") | Some("MF61") | Some("MF_6.1") => MfVersion::Mf61,
            Some(other) => {
                return Err(TireError::Unsupported {
                    source_name: ld.f.source().to_string(),
                    msg: format!("PROPERTY_FILE_FORMAT = '{other}' without FITTYP is not supported (wheelload reads 'PAC2002', 'MF_05', or FITTYP 6/21/61/62)"),
                })
            }
            None => {
                notes.push("neither FITTYP nor PROPERTY_FILE_FORMAT given: the file is read as MF 5.2 / PAC2002".into());
                MfVersion::Mf52
            }
        },
    };
    Ok(version)
}

/// `[MODEL]`: TYRESIDE, USE_MODE (a note unless 4), LONGVL and VXLOW.
fn read_model(ld: &mut Loader, c: &mut Coefs, notes: &mut Vec<String>) -> Result<Side, TireError> {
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
    c.LONGVL = ld.or("LONGVL", 16.7)?;
    c.VXLOW = ld.or("VXLOW", 1.0)?;
    if c.LONGVL <= 0.0 {
        return Err(value_err(ld.f, "LONGVL", "must be > 0"));
    }
    if c.VXLOW <= 0.0 {
        notes.push(format!("VXLOW = {} <= 0: 1 m/s used for the My sign smoothing", c.VXLOW));
        c.VXLOW = 1.0;
    }
    Ok(side)
}

/// `[DIMENSION]`: UNLOADED_RADIUS (required) and WIDTH; the rim and aspect ratio are read but not used.
fn read_dimension(ld: &mut Loader, c: &mut Coefs) -> Result<(), TireError> {
    c.R0 = ld.num("UNLOADED_RADIUS")?.ok_or_else(|| TireError::Missing {
        source_name: ld.f.source().to_string(),
        section: "DIMENSION".into(),
        key: "UNLOADED_RADIUS".into(),
    })?;
    if c.R0 <= 0.0 {
        return Err(value_err(ld.f, "UNLOADED_RADIUS", "must be > 0"));
    }
    c.WIDTH = ld.z("WIDTH")?;
    for k in ["ASPECT_RATIO", "RIM_RADIUS", "RIM_WIDTH"] {
        ld.num(k)?;
    }
    Ok(())
}

/// `[VERTICAL_FORCE_RANGE]`, `[LONG_SLIP_RANGE]`, `[SLIP_ANGLE_RANGE]`, `[INCLINATION_ANGLE_RANGE]`,
/// `[PRESSURE_RANGE]`: FZMAX (infinite if absent or <= 0); the other limits are read but not enforced.
fn read_ranges(ld: &mut Loader, c: &mut Coefs) -> Result<(), TireError> {
    c.FZMAX = ld.num("FZMAX")?.filter(|x| *x > 0.0).unwrap_or(f64::INFINITY);
    for k in ["FZMIN", "KPUMIN", "KPUMAX", "ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX", "PRESMIN", "PRESMAX"] {
        ld.num(k)?;
    }
    Ok(())
}

/// `[OPERATING_CONDITIONS]` (MF 6.1) or `[TIRE_CONDITIONS]`: inflation and nominal pressure, both 0 unless
/// both are given (returns whether they are).
fn read_operating_conditions(ld: &mut Loader, c: &mut Coefs) -> Result<bool, TireError> {
    c.p = ld.alias(&["INFLPRES", "IP"], f64::NAN)?;
    c.p0 = ld.alias(&["NOMPRES", "IP_NOM"], f64::NAN)?;
    let have_p = c.p.is_finite() && c.p0.is_finite() && c.p0 > 0.0;
    if !have_p {
        c.p = 0.0;
        c.p0 = 0.0;
    }
    Ok(have_p)
}

/// `[VERTICAL]` with its `[DEFLECTION_LOAD_CURVE]`: FNOMIN (required), the vertical stiffness (Q_FZ1/Q_FZ2,
/// VERTICAL_STIFFNESS or the table), damping and the effective rolling radius coefficients. Returns the table.
fn read_vertical(ld: &mut Loader, c: &mut Coefs, notes: &mut Vec<String>) -> Result<Option<Vec<(f64, f64)>>, TireError> {
    c.FNOMIN =
        ld.num("FNOMIN")?.ok_or_else(|| TireError::Missing { source_name: ld.f.source().to_string(), section: "VERTICAL".into(), key: "FNOMIN".into() })?;
    if c.FNOMIN <= 0.0 {
        return Err(value_err(ld.f, "FNOMIN", "must be > 0"));
    }
    c.PFZ1 = ld.alias(&["PFZ1", "QPFZ1"], 0.0)?;
    c.QFZ2 = ld.alias(&["Q_FZ2", "QFZ2"], 0.0)?;
    let qfz1_file = {
        let a = ld.num("Q_FZ1")?;
        let b = ld.num("QFZ1")?;
        a.or(b)
    };
    let cz_file = ld.num("VERTICAL_STIFFNESS")?;
    c.CDAMP = match ld.num("VERTICAL_DAMPING")? {
        Some(d) if !(d >= 0.0) => return Err(value_err(ld.f, "VERTICAL_DAMPING", &format!("{d} N s/m: a damping must not be negative"))),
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
    let deflection_curve = read_deflection_load_curve(ld.f, notes)?;
    (c.QFZ1, c.CZ) = qfz1_and_stiffness(ld.f, c, qfz1_file, cz_file, deflection_curve.as_deref(), notes)?;
    Ok(deflection_curve)
}

/// `[DEFLECTION_LOAD_CURVE]`: the deflection-load table (overrides QFZ1/QFZ2/VERTICAL_STIFFNESS), sorted
/// and starting at (0, 0).
fn read_deflection_load_curve(f: &TirFile, notes: &mut Vec<String>) -> Result<Option<Vec<(f64, f64)>>, TireError> {
    let deflection_curve = match f.table("DEFLECTION_LOAD_CURVE") {
        Some(t) if t.rows.len() >= 2 && t.columns.len() >= 2 => {
            let mut pts: Vec<(f64, f64)> = t.rows.iter().map(|r| (r[0], r[1])).collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            if pts[0].0 > 0.0 {
                pts.insert(0, (0.0, 0.0));
            }
            if pts.windows(2).any(|w| w[1].0 <= w[0].0) {
                return Err(TireError::Parse {
                    source_name: f.source().to_string(),
                    line: t.line,
                    msg: "[DEFLECTION_LOAD_CURVE]: deflections must be distinct".into(),
                });
            }
            // A load that falls with deflection is a tyre that collapses: the car sinks through the road.
            if let Some(w) = pts.windows(2).find(|w| w[1].1 <= w[0].1) {
                return Err(TireError::Parse {
                    source_name: f.source().to_string(),
                    line: t.line,
                    msg: format!(
                        "[DEFLECTION_LOAD_CURVE]: the load must rise with the deflection, but falls from {} N at {} m to {} N at {} m",
                        w[0].1, w[0].0, w[1].1, w[1].0
                    ),
                });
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
    Ok(deflection_curve)
}

/// (QFZ1, vertical stiffness at nominal load) from Q_FZ1, else VERTICAL_STIFFNESS, else the slope of the
/// deflection-load table; an error without any of them.
fn qfz1_and_stiffness(
    f: &TirFile,
    c: &Coefs,
    qfz1_file: Option<f64>,
    cz_file: Option<f64>,
    deflection_curve: Option<&[(f64, f64)]>,
    notes: &mut Vec<String>,
) -> Result<(f64, f64), TireError> {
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
        (None, None) => match deflection_curve {
            Some(pts) => {
                let cz = curve_slope_at_force(pts, c.FNOMIN);
                (cz * c.R0 / c.FNOMIN, cz)
            }
            None => {
                return Err(TireError::Missing {
                    source_name: f.source().to_string(),
                    section: "VERTICAL".into(),
                    key: "VERTICAL_STIFFNESS (or Q_FZ1, or [DEFLECTION_LOAD_CURVE])".into(),
                })
            }
        },
    };
    if cz <= 0.0 {
        return Err(value_err(f, "VERTICAL_STIFFNESS", "must be > 0"));
    }
    Ok((qfz1, cz))
}

/// `[STRUCTURAL]` (MF 6.1 relaxation): the longitudinal and lateral carcass stiffness and their load and
/// pressure factors.
fn read_structural(ld: &mut Loader, c: &mut Coefs) -> Result<(), TireError> {
    c.CX0 = ld.z("LONGITUDINAL_STIFFNESS")?;
    c.CY0 = ld.z("LATERAL_STIFFNESS")?;
    c.PCFX1 = ld.z("PCFX1")?;
    c.PCFX2 = ld.z("PCFX2")?;
    c.PCFX3 = ld.z("PCFX3")?;
    c.PCFY1 = ld.z("PCFY1")?;
    c.PCFY2 = ld.z("PCFY2")?;
    c.PCFY3 = ld.z("PCFY3")?;
    Ok(())
}

/// `[SCALING_COEFFICIENTS]`: 1 where absent; the camber and relaxation-length scalings of MF 5.2 are 1 in
/// MF 6.1.
fn read_scaling(ld: &mut Loader, c: &mut Coefs, mf52: bool) -> Result<(), TireError> {
    c.LCZ = ld.one("LCZ")?;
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
        return Err(value_err(ld.f, "LFZO", "must be > 0"));
    }
    if c.LMUY == 0.0 {
        return Err(value_err(ld.f, "LMUY", "must not be 0 (it divides Bt and Br)"));
    }
    Ok(())
}

/// `[LONGITUDINAL_COEFFICIENTS]`, with the MF 5.2 relaxation coefficients PTX1..3.
fn read_longitudinal(ld: &mut Loader, c: &mut Coefs, mf52: bool) -> Result<(), TireError> {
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
    Ok(())
}

/// `[OVERTURNING_COEFFICIENTS]`: QSX1..14 and the pressure term.
fn read_overturning(ld: &mut Loader, c: &mut Coefs) -> Result<(), TireError> {
    for i in 1..=14 {
        c.QSX[i] = ld.z(&format!("QSX{i}"))?;
    }
    c.PPMX1 = ld.alias(&["PPMX1", "QPX1"], 0.0)?;
    Ok(())
}

/// `[LATERAL_COEFFICIENTS]`, with the MF 5.2 relaxation coefficients PTY1..2 and the MF 6.1 camber
/// stiffness.
fn read_lateral(ld: &mut Loader, c: &mut Coefs, mf52: bool) -> Result<(), TireError> {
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
    Ok(())
}

/// `[ROLLING_COEFFICIENTS]`: QSY1..8 (MF 6.1 without QSY7: 1, with a note if QSY1 is given).
fn read_rolling(ld: &mut Loader, c: &mut Coefs, mf52: bool, notes: &mut Vec<String>) -> Result<(), TireError> {
    for i in 1..=8 {
        c.QSY[i] = ld.z(&format!("QSY{i}"))?;
    }
    if !mf52 && !ld.has("QSY7") {
        c.QSY[7] = 1.0;
        if ld.has("QSY1") {
            notes.push("QSY7 is missing: 1 used (My proportional to Fz, as in MF 5.2)".into());
        }
    }
    Ok(())
}

/// `[ALIGNING_COEFFICIENTS]`.
fn read_aligning(ld: &mut Loader, c: &mut Coefs) -> Result<(), TireError> {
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
    Ok(())
}

/// Relaxation (transient slip): the MF 5.2 PTX/PTY formulas, else |K|/C with the `[STRUCTURAL]` stiffness,
/// else the Cz-ratio fallback with a note; (longitudinal, lateral).
fn relaxation_formulas(c: &Coefs, mf52: bool, notes: &mut Vec<String>) -> (Relax, Relax) {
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
    (relax_x, relax_y)
}

/// The coefficients without which a force or moment is zero (its shape, peak and stiffness factors, C·D·B = 0),
/// by section: a file cut short, or a key misspelt, would otherwise give a tyre without grip.
const REQUIRED: [(&str, &[&str]); 3] = [
    ("LONGITUDINAL_COEFFICIENTS", &["PCX1", "PDX1", "PKX1"]),
    ("LATERAL_COEFFICIENTS", &["PCY1", "PDY1", "PKY1"]),
    ("ALIGNING_COEFFICIENTS", &["QBZ1", "QCZ1", "QDZ1"]),
];

fn require_force_coefficients(f: &TirFile) -> Result<(), TireError> {
    for (section, keys) in REQUIRED {
        if let Some(key) = keys.iter().find(|k| f.find(k).is_none()) {
            return Err(TireError::Missing { source_name: f.source().to_string(), section: section.into(), key: key.to_string() });
        }
    }
    Ok(())
}

/// Notes on missing coefficient groups, on FZMAX, on validity ranges and on pressure terms without pressures.
fn notes_on_missing_groups(f: &TirFile, c: &Coefs, have_p: bool, notes: &mut Vec<String>) {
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
    let pressure_terms = [c.PPX1, c.PPX2, c.PPX3, c.PPX4, c.PPY1, c.PPY2, c.PPY3, c.PPY4, c.PPY5, c.PPZ1, c.PPZ2, c.PPMX1, c.PFZ1, c.PCFX3, c.PCFY3, c.QSY[8]];
    if !have_p && pressure_terms.iter().any(|x| *x != 0.0) {
        notes.push(
            "pressure coefficients are given but no inflation/nominal pressure (INFLPRES/NOMPRES or IP/IP_NOM): evaluated at nominal pressure (dpi = 0)".into(),
        );
    }
}

/// A value error at the key's section and line.
fn value_err(f: &TirFile, key: &str, msg: &str) -> TireError {
    let (section, line) = f.find(key).map(|(s, e)| (s.to_string(), e.line)).unwrap_or_default();
    TireError::Value { source_name: f.source().to_string(), line, section, key: key.to_string(), msg: msg.to_string() }
}
