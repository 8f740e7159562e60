//! Reader for MF-Tyre / ADAMS tyre property files (`.tir`, TeimOrbit format), docs/physics.md §2.2.
//!
//! What it models: the file only, not the tyre. A `.tir` file is a list of `[SECTION]` blocks holding
//! `KEY = value $comment` lines (numbers, or strings in single quotes) and, in a few sections
//! (`[SHAPE]`, `[DEFLECTION_LOAD_CURVE]`, `[BOTTOMING_CURVE]`), a `{col1 col2 ...}` header followed
//! by rows of numbers. Lines whose first non-blank character is `!` or `$` are comments; a `$` (or
//! `!`) after a value starts a trailing comment. Keys and section names are case-insensitive
//! (stored upper case); tabs, CRLF line ends and a missing blank before `=` are accepted.
//!
//! Units: [`TirFile::get`] returns SI values (m, N, rad, kg, s, Pa and their products) by converting
//! with the file's `[UNITS]` section (`LENGTH` meter/mm/cm/km/inch/foot/mile, `FORCE` newton/kN/
//! lbf/kgf/dyne, `ANGLE` radian/deg, `MASS` kg/gram/tonne/lbm/slug, `TIME` second/ms/minute/hour,
//! `PRESSURE` pascal/kPa/MPa/bar/psi/ksi). Only the keys that carry a dimension are converted (see
//! [`dimension_of`]: radii and widths, FNOMIN and force limits, stiffnesses, dampings, speeds
//! LONGVL/VXLOW, pressures, masses, inertias, angle limits, table columns of the deflection and
//! bottoming curves). Magic Formula coefficients (PCX1, QSY1, ...) are dimensionless by
//! definition (slip angles in rad) and are returned unchanged, as MF-Tyre and ADAMS do.
//! [`TirFile::get_raw`] gives the value as written.
//!
//! Robustness: odd content never panics. Bare numeric blocks without a `{...}` header (seen in some
//! hand-edited files, e.g. an "8 9" size line followed by a matrix) are kept as anonymous tables and
//! listed in [`TirFile::warnings`] with their line numbers. Real errors ([`TireError::Parse`]) name the
//! source, the 1-based line and what is wrong: an unterminated `[SECTION` or quote, `KEY =` without
//! a value, an entry before the first section, a line that is neither `KEY = value`, a table header nor
//! a row of numbers, a non-numeric token in a table row, a table row whose column count differs from
//! its `{...}` header, an unknown unit name, a section or a key in one section given twice (which one
//! the file means cannot be known).
//! Limits: nested/multi-line values are not part of the format and are not supported.

use std::collections::BTreeMap;
use std::path::Path;

/// Errors of the tyre component (file reading and model set-up). Every variant names its source.
#[derive(Debug, thiserror::Error)]
pub enum TireError {
    /// A syntax error at a given line of a `.tir` text.
    #[error("{source_name}:{line}: {msg}")]
    Parse { source_name: String, line: usize, msg: String },
    /// A value that is present but unusable (wrong type, out of range); `line` is 0 if unknown.
    #[error("{source_name}:{line}: [{section}] {key}: {msg}")]
    Value { source_name: String, line: usize, section: String, key: String, msg: String },
    /// A required key is absent.
    #[error("{source_name}: required key {key} (section [{section}]) is missing")]
    Missing { source_name: String, section: String, key: String },
    /// The file asks for a model wheelload does not implement.
    #[error("{source_name}: {msg}")]
    Unsupported { source_name: String, msg: String },
    /// The file could not be read.
    #[error("{path}: cannot read tyre property file: {err}")]
    Io { path: String, err: std::io::Error },
}

/// A value as written in the file.
#[derive(Clone, Debug, PartialEq)]
pub enum TirValue {
    Number(f64),
    /// A quoted string (quotes removed) or an unquoted word that is not a number.
    Text(String),
}

/// One `KEY = value` line.
#[derive(Clone, Debug, PartialEq)]
pub struct TirEntry {
    pub value: TirValue,
    /// 1-based line number in the source.
    pub line: usize,
}

/// A numeric table: the `{...}` column names (empty for an anonymous block) and its rows, as written.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TirTable {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// Line of the header (or of the first row of an anonymous block).
    pub line: usize,
}

/// One `[NAME]` block.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TirSection {
    pub name: String,
    pub line: usize,
    pub entries: BTreeMap<String, TirEntry>,
    pub tables: Vec<TirTable>,
}

/// Physical dimension of a `.tir` key, used for the `[UNITS]` conversion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dimension {
    None,
    Length,
    Force,
    Angle,
    Mass,
    Time,
    Pressure,
    /// force / length (N/m)
    Stiffness,
    /// force * time / length (N s/m)
    Damping,
    /// length / time (m/s)
    Speed,
    /// mass * length^2 (kg m^2)
    Inertia,
    /// force * length / angle (N m/rad)
    RotStiffness,
    /// 1 / time (Hz)
    Frequency,
}

/// The dimension carried by `key` (upper case). Everything not listed is dimensionless.
pub fn dimension_of(key: &str) -> Dimension {
    use Dimension::*;
    match key {
        "UNLOADED_RADIUS" | "WIDTH" | "RIM_RADIUS" | "RIM_WIDTH" | "BOTTOMING_RADIUS" | "BOTTOM_OFFST" | "ELLIPS_MAX_STEP" | "ROAD_INCREMENT" => Length,
        "FNOMIN" | "FZMIN" | "FZMAX" => Force,
        "VERTICAL_STIFFNESS" | "BOTTOM_STIFF" | "LONGITUDINAL_STIFFNESS" | "LATERAL_STIFFNESS" | "DYNAMIC_STIFFNESS" => Stiffness,
        "VERTICAL_DAMPING" | "DYNAMIC_DAMPING" => Damping,
        "YAW_STIFFNESS" => RotStiffness,
        "LONGVL" | "VXLOW" => Speed,
        "INFLPRES" | "NOMPRES" | "IP" | "IP_NOM" | "PRESMIN" | "PRESMAX" => Pressure,
        "MBELT" | "BELT_MASS" => Mass,
        "IXX" | "IYY" | "BELT_IXX" | "BELT_IYY" => Inertia,
        "ALPMIN" | "ALPMAX" | "CAMMIN" | "CAMMAX" => Angle,
        "FREQ_LONG" | "FREQ_LAT" | "FREQ_YAW" | "FREQ_WINDUP" => Frequency,
        _ => None,
    }
}

/// SI factors of the file's `[UNITS]` (value_SI = value_file * factor). Defaults: SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Units {
    pub length: f64,
    pub force: f64,
    pub angle: f64,
    pub mass: f64,
    pub time: f64,
    pub pressure: f64,
}

impl Default for Units {
    fn default() -> Self {
        Units { length: 1.0, force: 1.0, angle: 1.0, mass: 1.0, time: 1.0, pressure: 1.0 }
    }
}

impl Units {
    /// SI factor of a dimension.
    pub fn factor(&self, d: Dimension) -> f64 {
        use Dimension::*;
        match d {
            None => 1.0,
            Length => self.length,
            Force => self.force,
            Angle => self.angle,
            Mass => self.mass,
            Time => self.time,
            Pressure => self.pressure,
            Stiffness => self.force / self.length,
            Damping => self.force * self.time / self.length,
            Speed => self.length / self.time,
            Inertia => self.mass * self.length * self.length,
            RotStiffness => self.force * self.length / self.angle,
            Frequency => 1.0 / self.time,
        }
    }
}

/// SI factor of a unit name of a `[UNITS]` key, or None if the name is unknown.
fn unit_factor(key: &str, name: &str) -> Option<f64> {
    let n = name.trim().to_ascii_lowercase().replace([' ', '-'], "_");
    let f = match key {
        "LENGTH" => match n.as_str() {
            "meter" | "meters" | "metre" | "metres" | "m" => 1.0,
            "mm" | "millimeter" | "millimeters" | "millimetre" => 1e-3,
            "cm" | "centimeter" | "centimeters" | "centimetre" => 1e-2,
            "km" | "kilometer" | "kilometre" => 1e3,
            "inch" | "inches" | "in" => 0.0254,
            "foot" | "feet" | "ft" => 0.3048,
            "mile" | "miles" => 1609.344,
            _ => return None,
        },
        "FORCE" => match n.as_str() {
            "newton" | "newtons" | "n" => 1.0,
            "kn" | "knewton" | "kilonewton" | "kilonewtons" => 1e3,
            "lbf" | "pound_force" | "pounds_force" => 4.448_221_615_260_5,
            "klbf" | "kpound_force" => 4_448.221_615_260_5,
            "kgf" | "kg_force" | "kilogram_force" => 9.806_65,
            "dyne" | "dynes" => 1e-5,
            "ounce_force" | "ozf" => 0.278_013_850_953_781_2,
            _ => return None,
        },
        "ANGLE" => match n.as_str() {
            "radian" | "radians" | "rad" => 1.0,
            "deg" | "degree" | "degrees" => std::f64::consts::PI / 180.0,
            _ => return None,
        },
        "MASS" => match n.as_str() {
            "kg" | "kilogram" | "kilograms" => 1.0,
            "gram" | "grams" | "g" => 1e-3,
            "tonne" | "tonnes" | "t" | "megagram" => 1e3,
            "pound_mass" | "lbm" | "lb" => 0.453_592_37,
            "kpound_mass" => 453.592_37,
            "slug" | "slugs" => 14.593_902_937,
            "ounce_mass" | "oz" => 0.028_349_523_125,
            _ => return None,
        },
        "TIME" => match n.as_str() {
            "second" | "seconds" | "sec" | "s" => 1.0,
            "millisecond" | "milliseconds" | "milli" | "ms" => 1e-3,
            "minute" | "minutes" | "min" => 60.0,
            "hour" | "hours" | "h" => 3600.0,
            _ => return None,
        },
        "PRESSURE" => match n.as_str() {
            "pascal" | "pascals" | "pa" => 1.0,
            "kpa" | "kpascal" | "kilopascal" => 1e3,
            "mpa" | "mpascal" | "megapascal" => 1e6,
            "bar" => 1e5,
            "mbar" | "millibar" => 1e2,
            "psi" => 6_894.757_293_168,
            "ksi" => 6_894_757.293_168,
            "atm" => 101_325.0,
            _ => return None,
        },
        _ => 1.0,
    };
    Some(f)
}

/// A parsed `.tir` file: sections with their key/value maps and tables, the unit factors, and
/// warnings about content that was kept but not understood.
#[derive(Clone, Debug, Default)]
pub struct TirFile {
    source: String,
    sections: Vec<TirSection>,
    units: Units,
    warnings: Vec<String>,
}

/// Parse a number as written in tyre files: Rust float syntax plus Fortran `D` exponents.
fn parse_number(tok: &str) -> Option<f64> {
    let t = tok.trim();
    if t.is_empty() {
        return None;
    }
    if let Ok(v) = t.parse::<f64>() {
        return if v.is_finite() { Some(v) } else { None };
    }
    if t.contains(['d', 'D']) {
        let r = t.replace(['d', 'D'], "e");
        if let Ok(v) = r.parse::<f64>() {
            return if v.is_finite() { Some(v) } else { None };
        }
    }
    None
}

/// Cut a trailing `$`/`!` comment from an unquoted fragment.
fn strip_comment(s: &str) -> &str {
    match s.find(['$', '!']) {
        Some(i) => &s[..i],
        None => s,
    }
}

impl TirFile {
    /// Parse the text of a `.tir` file. `source` names it in errors and warnings (a path or a label).
    pub fn parse(text: &str, source: &str) -> Result<TirFile, TireError> {
        let err = |line: usize, msg: String| TireError::Parse { source_name: source.to_string(), line, msg };
        let mut file = TirFile { source: source.to_string(), ..Default::default() };
        // Raw unit names with their line, resolved after parsing so [UNITS] may be anywhere.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        for (idx, raw_line) in text.lines().enumerate() {
            let ln = idx + 1;
            let line = raw_line.trim_matches(|c: char| c.is_whitespace() || c == '\u{1a}');
            if line.is_empty() || line.starts_with('!') || line.starts_with('$') {
                continue;
            }
            if let Some(rest) = line.strip_prefix('[') {
                let close = rest.find(']').ok_or_else(|| err(ln, format!("section header without ']': {line}")))?;
                let name = rest[..close].trim().to_ascii_uppercase();
                if name.is_empty() {
                    return Err(err(ln, "empty section name '[]'".into()));
                }
                let after = strip_comment(&rest[close + 1..]).trim();
                if !after.is_empty() {
                    return Err(err(ln, format!("unexpected text after section header [{name}]: {after}")));
                }
                if let Some(first) = file.sections.iter().find(|s| s.name == name) {
                    return Err(err(ln, format!("section [{name}] appears twice (first at line {}): which one holds the tyre's data?", first.line)));
                }
                file.sections.push(TirSection { name, line: ln, ..Default::default() });
                continue;
            }
            let Some(section) = file.sections.last_mut() else {
                return Err(err(ln, format!("content before the first [SECTION]: {line}")));
            };
            if let Some(rest) = line.strip_prefix('{') {
                let close = rest.find('}').ok_or_else(|| err(ln, format!("table header without '}}': {line}")))?;
                let columns: Vec<String> =
                    rest[..close].split(|c: char| c.is_whitespace() || c == ',').filter(|s| !s.is_empty()).map(|s| s.to_string()).collect();
                if columns.is_empty() {
                    return Err(err(ln, "table header '{}' names no columns".into()));
                }
                section.tables.push(TirTable { columns, rows: Vec::new(), line: ln });
                continue;
            }
            if let Some(eq) = line.find('=') {
                let key = line[..eq].trim().to_ascii_uppercase();
                if key.is_empty() {
                    return Err(err(ln, format!("'=' without a key: {line}")));
                }
                if key.contains(char::is_whitespace) {
                    return Err(err(ln, format!("key '{key}' contains blanks")));
                }
                let rhs = line[eq + 1..].trim_start();
                let value = if let Some(q) = rhs.strip_prefix('\'').map(|r| ('\'', r)).or_else(|| rhs.strip_prefix('"').map(|r| ('"', r))) {
                    let (quote, body) = q;
                    let end = body.find(quote).ok_or_else(|| err(ln, format!("{key}: unterminated quoted string")))?;
                    let after = strip_comment(&body[end + 1..]).trim();
                    if !after.is_empty() {
                        return Err(err(ln, format!("{key}: unexpected text after the quoted value: {after}")));
                    }
                    TirValue::Text(body[..end].trim().to_string())
                } else {
                    let v = strip_comment(rhs).trim();
                    if v.is_empty() {
                        return Err(err(ln, format!("{key}: missing value after '='")));
                    }
                    match parse_number(v) {
                        Some(x) => TirValue::Number(x),
                        None => TirValue::Text(v.to_string()),
                    }
                };
                if let Some(old) = section.entries.get(&key) {
                    return Err(err(ln, format!("[{}] {key} appears twice (first at line {}): which value is meant?", section.name, old.line)));
                }
                section.entries.insert(key, TirEntry { value, line: ln });
                continue;
            }
            // A table row, or a bare numeric block, or garbage.
            let body = strip_comment(line).trim();
            if body.is_empty() {
                continue;
            }
            let toks: Vec<&str> = body.split(|c: char| c.is_whitespace() || c == ',').filter(|s| !s.is_empty()).collect();
            let nums: Option<Vec<f64>> = toks.iter().map(|t| parse_number(t)).collect();
            let open_table = section.tables.last_mut().filter(|t| !t.columns.is_empty());
            match (nums, open_table) {
                (Some(row), Some(table)) => {
                    if row.len() != table.columns.len() {
                        return Err(err(
                            ln,
                            format!(
                                "[{}] table row has {} values, its header {{{}}} (line {}) has {} columns",
                                section.name,
                                row.len(),
                                table.columns.join(" "),
                                table.line,
                                table.columns.len()
                            ),
                        ));
                    }
                    table.rows.push(row);
                }
                (None, Some(table)) => {
                    let bad = toks.iter().find(|t| parse_number(t).is_none()).unwrap_or(&"");
                    return Err(err(ln, format!("[{}] table {{{}}}: '{bad}' is not a number", section.name, table.columns.join(" "))));
                }
                (Some(row), None) => {
                    // Bare numeric block without a {...} header: keep it as an anonymous table.
                    let start_new = !matches!(section.tables.last(), Some(t) if t.columns.is_empty());
                    if start_new {
                        file.warnings.push(format!("{source}:{ln}: [{}] numeric rows without a {{...}} header (kept as an anonymous table)", section.name));
                        section.tables.push(TirTable { columns: Vec::new(), rows: Vec::new(), line: ln });
                    }
                    section.tables.last_mut().expect("just pushed").rows.push(row);
                }
                (None, None) => {
                    return Err(err(ln, format!("[{}] not KEY = value nor a row of numbers: {body}", section.name)));
                }
            }
        }
        // Resolve [UNITS].
        let mut units = Units::default();
        let mut unit_warnings = Vec::new();
        if let Some(us) = file.section("UNITS") {
            for (key, e) in &us.entries {
                let name = match &e.value {
                    TirValue::Text(s) => s.clone(),
                    TirValue::Number(x) => x.to_string(),
                };
                let f = unit_factor(key, &name).ok_or_else(|| err(e.line, format!("[UNITS] {key}: unknown unit '{name}'")))?;
                match key.as_str() {
                    "LENGTH" => units.length = f,
                    "FORCE" => units.force = f,
                    "ANGLE" => units.angle = f,
                    "MASS" => units.mass = f,
                    "TIME" => units.time = f,
                    "PRESSURE" => units.pressure = f,
                    other => unit_warnings.push(format!("{source}:{}: [UNITS] {other} is not a known unit key", e.line)),
                }
            }
        }
        file.warnings.extend(unit_warnings);
        file.units = units;
        Ok(file)
    }

    /// Read and parse a `.tir` file from disk.
    pub fn from_path(path: impl AsRef<Path>) -> Result<TirFile, TireError> {
        let p = path.as_ref();
        let text = crate::input::read(p).map_err(|e| TireError::Io { path: p.display().to_string(), err: e })?;
        // Tyre files are ASCII; tolerate Latin-1 comments.
        let text = String::from_utf8_lossy(&text);
        TirFile::parse(&text, &p.display().to_string())
    }

    /// The name given at parse time (path or label).
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The unit factors of `[UNITS]`.
    pub fn units(&self) -> &Units {
        &self.units
    }

    /// Content that was kept but not understood (with line numbers).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// All sections in file order.
    pub fn sections(&self) -> &[TirSection] {
        &self.sections
    }

    /// A section by name (case-insensitive).
    pub fn section(&self, name: &str) -> Option<&TirSection> {
        let n = name.trim_matches(['[', ']']).to_ascii_uppercase();
        self.sections.iter().find(|s| s.name == n)
    }

    /// True if the file has the section.
    pub fn has_section(&self, name: &str) -> bool {
        self.section(name).is_some()
    }

    /// The entry of `key` in `section` (both case-insensitive); a repeated section is searched in order.
    pub fn entry(&self, section: &str, key: &str) -> Option<&TirEntry> {
        let n = section.trim_matches(['[', ']']).to_ascii_uppercase();
        let k = key.to_ascii_uppercase();
        self.sections.iter().filter(|s| s.name == n).find_map(|s| s.entries.get(&k))
    }

    /// The value as written.
    pub fn get_raw(&self, section: &str, key: &str) -> Option<&TirValue> {
        self.entry(section, key).map(|e| &e.value)
    }

    /// A numeric value converted to SI with `[UNITS]` (see [`dimension_of`]). None if absent or text.
    pub fn get(&self, section: &str, key: &str) -> Option<f64> {
        match self.get_raw(section, key)? {
            TirValue::Number(x) => Some(x * self.units.factor(dimension_of(&key.to_ascii_uppercase()))),
            TirValue::Text(_) => None,
        }
    }

    /// A string value (quotes removed); numbers are not returned.
    pub fn get_str(&self, section: &str, key: &str) -> Option<&str> {
        match self.get_raw(section, key)? {
            TirValue::Text(s) => Some(s.as_str()),
            TirValue::Number(_) => None,
        }
    }

    /// The first section (file order) that holds `key`, with the entry. For keys whose section varies
    /// between file generations (e.g. NOMPRES in `[VERTICAL]` or `[OPERATING_CONDITIONS]`).
    pub fn find(&self, key: &str) -> Option<(&str, &TirEntry)> {
        let k = key.to_ascii_uppercase();
        self.sections.iter().find_map(|s| s.entries.get(&k).map(|e| (s.name.as_str(), e)))
    }

    /// Like [`TirFile::get`] but in any section; `Err` if the key holds text instead of a number.
    pub fn number_anywhere(&self, key: &str) -> Result<Option<f64>, TireError> {
        match self.find(key) {
            None => Ok(None),
            Some((sec, e)) => match &e.value {
                TirValue::Number(x) => Ok(Some(x * self.units.factor(dimension_of(&key.to_ascii_uppercase())))),
                TirValue::Text(t) => Err(TireError::Value {
                    source_name: self.source.clone(),
                    line: e.line,
                    section: sec.to_string(),
                    key: key.to_ascii_uppercase(),
                    msg: format!("expected a number, found '{t}'"),
                }),
            },
        }
    }

    /// The first table with a `{...}` header in `section`, converted to SI: for
    /// `[DEFLECTION_LOAD_CURVE]` and `[BOTTOMING_CURVE]` column 1 is a length and column 2 a force;
    /// other tables are returned as written.
    pub fn table(&self, section: &str) -> Option<TirTable> {
        let s = self.section(section)?;
        let t = s.tables.iter().find(|t| !t.columns.is_empty())?;
        let mut t = t.clone();
        if matches!(s.name.as_str(), "DEFLECTION_LOAD_CURVE" | "BOTTOMING_CURVE") {
            for r in &mut t.rows {
                if let Some(x) = r.get_mut(0) {
                    *x *= self.units.length;
                }
                if let Some(y) = r.get_mut(1) {
                    *y *= self.units.force;
                }
            }
        }
        Some(t)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINI: &str = "[MDI_HEADER]\r\nFILE_TYPE ='tir'\r\n$ comment\r\n[UNITS]\nLENGTH = 'mm'\nFORCE='kN'\nPRESSURE = 'bar' $ note\n\
[DIMENSION]\nUNLOADED_RADIUS = 316.0 $ radius\nASPECT_RATIO = 0.55\n[VERTICAL]\nFNOMIN = 4.0\nVERTICAL_STIFFNESS= 0.23 $kN/mm\n\
[SHAPE]\n{radial width}\n 1.0 0.0\n 0.9 1.0\n[DEFLECTION_LOAD_CURVE]\n{pen fz}\n0 0\n10 2.3\n[TIRE_CONDITIONS]\nIP = 2.3\nIP_NOM=2.2\n";

    #[test]
    fn parses_units_tables_and_comments() {
        let f = TirFile::parse(MINI, "mini").unwrap();
        assert_eq!(f.get_str("MDI_HEADER", "FILE_TYPE"), Some("tir"));
        assert!((f.get("DIMENSION", "UNLOADED_RADIUS").unwrap() - 0.316).abs() < 1e-12);
        assert_eq!(f.get("dimension", "aspect_ratio"), Some(0.55));
        assert!((f.get("VERTICAL", "FNOMIN").unwrap() - 4000.0).abs() < 1e-9);
        assert!((f.get("VERTICAL", "VERTICAL_STIFFNESS").unwrap() - 230_000.0).abs() < 1e-6);
        assert!((f.get("TIRE_CONDITIONS", "IP").unwrap() - 230_000.0).abs() < 1e-6);
        let shape = f.table("SHAPE").unwrap();
        assert_eq!(shape.columns, vec!["radial", "width"]);
        assert_eq!(shape.rows.len(), 2);
        let d = f.table("DEFLECTION_LOAD_CURVE").unwrap();
        assert!((d.rows[1][0] - 0.01).abs() < 1e-15 && (d.rows[1][1] - 2300.0).abs() < 1e-9);
        assert!(f.warnings().is_empty(), "{:?}", f.warnings());
    }

    #[test]
    fn bare_numeric_block_is_kept_with_a_warning() {
        let t = "[SCALING_COEFFICIENTS]\nLFZO = 1\n8 9\n1 2 3\n4 5 6\nLCX = 1\n";
        let f = TirFile::parse(t, "odd").unwrap();
        let s = f.section("SCALING_COEFFICIENTS").unwrap();
        assert_eq!(s.tables.len(), 1);
        assert_eq!(s.tables[0].rows.len(), 3);
        assert_eq!(f.get("SCALING_COEFFICIENTS", "LCX"), Some(1.0));
        assert_eq!(f.warnings().len(), 1);
    }

    #[test]
    fn errors_name_source_and_line() {
        for (text, line, what) in [
            ("[MODEL\nA = 1\n", 1, "']'"),
            ("[MODEL]\nUSE_MODE =\n", 2, "missing value"),
            ("[MODEL]\nTYRESIDE = 'LEFT\n", 2, "unterminated"),
            ("PCX1 = 1\n", 1, "before the first"),
            ("[SHAPE]\n{a b}\n1 2\n1 x\n", 4, "not a number"),
            ("[SHAPE]\n{a b}\n1 2 3\n", 3, "3 values"),
            ("[UNITS]\nLENGTH = 'furlong'\n", 2, "unknown unit"),
        ] {
            let e = TirFile::parse(text, "bad.tir").unwrap_err().to_string();
            assert!(e.starts_with(&format!("bad.tir:{line}:")), "{e}");
            assert!(e.contains(what), "{e}");
        }
    }
}
