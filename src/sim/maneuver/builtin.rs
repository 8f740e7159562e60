//! Built-in manoeuvres (the files in `maneuvers/`, embedded in the binary), loading by name or path, and reading
//! of files a manoeuvre names (path and table CSVs).
//!
//! A built-in has no directory; its base directory is the marker [`BUILTIN_DIR`], under which file names are looked
//! up among the embedded assets (e.g. `csv_inputs.csv`). A copied built-in is an ordinary file: its file names are
//! relative to the directory of the copy. The built-in lane change generates the ISO 3888-1 centre line itself
//! rather than reading `tests/data/paths/ISO_double_lane_change.txt` (that Chrono file is the 4 m offset,
//! ISO 3888-2-like variant, and a built-in must not depend on the current directory); use `file = ...` for it.
use std::path::{Path, PathBuf};

use super::error::ManeuverError;
use super::spec::Maneuver;

/// Base-directory marker of built-in manoeuvres.
pub const BUILTIN_DIR: &str = "<builtin>";

macro_rules! embed {
    ($($name:literal),* $(,)?) => {
        &[$(($name, include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/maneuvers/", $name, ".toml")))),*]
    };
}

const BUILTINS: &[(&str, &str)] = embed!(
    "iso7401_step",
    "iso7401_pulse",
    "iso4138_circle",
    "iso3888_lane_change",
    "gbt6323_slalom",
    "braking",
    "ride_bump",
    "iso8608_road",
    "csv_inputs",
    "study_cleat",
    "study_slow_rough",
    "study_large_bump",
    "study_weave",
);

const ASSETS: &[(&str, &str)] = &[("csv_inputs.csv", include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/maneuvers/csv_inputs.csv")))];

/// (name, TOML text) of every built-in manoeuvre.
pub fn builtin() -> Vec<(&'static str, &'static str)> {
    BUILTINS.to_vec()
}

/// (file name, text) of the data files the built-ins refer to.
pub fn builtin_assets() -> Vec<(&'static str, &'static str)> {
    ASSETS.to_vec()
}

/// A built-in by name, else a manoeuvre file; returns the manoeuvre and its base directory.
pub fn load(name_or_path: &str) -> Result<(Maneuver, PathBuf), ManeuverError> {
    if let Some((name, text)) = BUILTINS.iter().find(|(n, _)| *n == name_or_path) {
        let m = Maneuver::from_toml(text, &format!("builtin:{name}"))?;
        return Ok((m, PathBuf::from(BUILTIN_DIR)));
    }
    let path = Path::new(name_or_path);
    if !path.is_file() {
        let list = BUILTINS.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ");
        return Err(ManeuverError::NotFound { name: name_or_path.to_string(), list });
    }
    let text = crate::input::read_to_string(path).map_err(|cause| ManeuverError::Io { file: path.display().to_string(), cause })?;
    let m = Maneuver::from_toml(&text, &path.display().to_string())?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    Ok((m, base))
}

/// Text of `file` relative to `base_dir` (absolute paths as is), and the name to show in errors.
pub fn read_input(base_dir: &Path, file: &str) -> Result<(String, String), ManeuverError> {
    if base_dir == Path::new(BUILTIN_DIR) {
        if let Some((_, text)) = ASSETS.iter().find(|(n, _)| *n == file) {
            return Ok((text.to_string(), format!("builtin:{file}")));
        }
    }
    let p = if base_dir == Path::new(BUILTIN_DIR) { PathBuf::from(file) } else { base_dir.join(file) };
    let shown = p.display().to_string();
    let text = crate::input::read_to_string(&p).map_err(|cause| ManeuverError::Io { file: shown.clone(), cause })?;
    Ok((text, shown))
}
