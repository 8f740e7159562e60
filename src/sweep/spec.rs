//! The sweep spec (TOML, `deny_unknown_fields`): the manoeuvres, the vehicle, the factors by key and the design.
//! Read and checked as a whole before the first run: every manoeuvre and the vehicle load, and every factor's
//! key takes every value it can be given (a list's levels, a distribution's bounds, or its mean ± 3σ when it
//! has none) within its bounds, on every manoeuvre it applies to.

use super::error::SweepError;
use super::factor::{Factor, Level, Target};
use crate::model::vehicle::Vehicle;
use crate::sim::maneuver::{self, Maneuver};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The file as written.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SpecFile {
    #[serde(default)]
    description: String,
    /// Vehicle file, relative to the spec; the embedded default when absent.
    vehicle: Option<String>,
    /// Built-in manoeuvre names or manoeuvre files relative to the spec.
    maneuvers: Vec<String>,
    design: Design,
    #[serde(default)]
    metrics: MetricsOptions,
    #[serde(default)]
    factors: BTreeMap<String, FactorSpec>,
}

/// How the design points are drawn from the factors.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Design {
    /// Every combination of the factors' levels (lists only).
    FullFactorial,
    /// `samples` points, each factor's range cut into `samples` strata of equal probability, one point in each,
    /// the strata paired at random (McKay, Beckman and Conover 1979).
    LatinHypercube { samples: usize, seed: u64 },
    /// `samples` independent draws.
    MonteCarlo { samples: usize, seed: u64 },
    /// Saltelli's sampling for Sobol indices: two independent sets A and B of `samples` draws, and for each of the
    /// k factors the set A with that factor's column from B; samples × (k + 2) points (Saltelli et al. 2010).
    Saltelli { samples: usize, seed: u64 },
}

impl std::fmt::Display for Design {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Design::FullFactorial => f.write_str("full factorial"),
            Design::LatinHypercube { samples, seed } => write!(f, "Latin hypercube of {samples} samples, seed {seed}"),
            Design::MonteCarlo { samples, seed } => write!(f, "Monte Carlo of {samples} samples, seed {seed}"),
            Design::Saltelli { samples, seed } => write!(f, "Saltelli sampling of {samples} base samples, seed {seed}"),
        }
    }
}

/// What is computed per run.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct MetricsOptions {
    /// Basquin exponent k of the rainflow pseudo-damage Σ n R^k.
    #[serde(default = "d_basquin")]
    pub basquin: f64,
    /// Also write each run's full time history (`DIR/histories/run-N.csv`).
    #[serde(default)]
    pub histories: bool,
}

fn d_basquin() -> f64 {
    5.0
}

impl Default for MetricsOptions {
    fn default() -> Self {
        MetricsOptions { basquin: d_basquin(), histories: false }
    }
}

/// A factor as written: exactly one of a list of levels or a distribution.
#[derive(Debug, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum FactorSpec {
    Values(Vec<Level>),
    Uniform([f64; 2]),
    Normal { mean: f64, std: f64 },
    TruncatedNormal { mean: f64, std: f64, min: f64, max: f64 },
}

/// The largest number of runs a spec may ask for: beyond it a campaign is several sweeps.
pub const MAX_RUNS: usize = 1_000_000;

/// A checked spec.
pub struct Spec {
    pub file: PathBuf,
    pub description: String,
    pub vehicle: Vehicle,
    /// The manoeuvres in the spec's order.
    pub maneuvers: Vec<SpecManeuver>,
    pub design: Design,
    pub metrics: MetricsOptions,
    pub factors: Vec<Factor>,
    /// The spec's text, kept with the results so that a resumed sweep is the same sweep.
    pub text: String,
}

/// A manoeuvre of the spec: its name as written, as loaded, its file's TOML table (which `maneuver.` factors
/// change), and the directory its own files are read from.
pub struct SpecManeuver {
    pub name: String,
    pub maneuver: Maneuver,
    pub table: toml::Table,
    pub base: PathBuf,
}

impl Spec {
    pub fn load(file: &Path) -> Result<Spec, SweepError> {
        let text = crate::input::read_to_string(file).map_err(|e| SweepError::spec(file, format!("cannot read: {e}")))?;
        Spec::parse(&text, file)
    }

    /// Parses and checks `text`, read from `file` (paths in it are relative to its directory).
    pub fn parse(text: &str, file: &Path) -> Result<Spec, SweepError> {
        let bad = |msg: String| SweepError::spec(file, msg);
        let raw: SpecFile = toml::from_str(text).map_err(|e| bad(e.to_string()))?;
        let dir = file.parent().map(Path::to_path_buf).unwrap_or_default();
        let vehicle = match &raw.vehicle {
            Some(v) => Vehicle::load(&dir.join(v)).map_err(|e| bad(format!("vehicle: {e}")))?,
            None => Vehicle::default_car(),
        };
        if raw.maneuvers.is_empty() {
            return Err(bad("maneuvers: name at least one (a built-in, `wheelload maneuvers` lists them, or a file)".into()));
        }
        let mut maneuvers = Vec::new();
        for name in &raw.maneuvers {
            maneuvers.push(load_maneuver(name, &dir).map_err(|e| bad(format!("maneuvers: {e}")))?);
        }
        if !(raw.metrics.basquin.is_finite() && raw.metrics.basquin > 0.0) {
            return Err(bad(format!("metrics.basquin: {} must be a positive exponent", raw.metrics.basquin)));
        }
        let mut factors = Vec::new();
        for (key, f) in raw.factors {
            let factor = factor(&key, f).map_err(|msg| bad(format!("factors.\"{key}\": {msg}")))?;
            for value in factor.checked_values() {
                check_value(&factor, &value, &vehicle, &maneuvers).map_err(|msg| bad(format!("factors.\"{key}\": {msg}")))?;
            }
            factors.push(factor);
        }
        let runs = match &raw.design {
            Design::FullFactorial => {
                if let Some(f) = factors.iter().find(|f| f.levels().is_none()) {
                    return Err(bad(format!(
                        "factors.\"{}\": a full factorial design takes lists of values; draw a distribution with latin_hypercube or monte_carlo",
                        f.key
                    )));
                }
                factors.iter().try_fold(1usize, |n, f| n.checked_mul(f.levels().map_or(1, <[Level]>::len))).unwrap_or(usize::MAX)
            }
            Design::LatinHypercube { samples, .. } | Design::MonteCarlo { samples, .. } | Design::Saltelli { samples, .. } => {
                if *samples == 0 {
                    return Err(bad("design.samples: must be at least 1".into()));
                }
                if matches!(raw.design, Design::Saltelli { .. }) && factors.is_empty() {
                    return Err(bad("design: Saltelli sampling needs at least one factor".into()));
                }
                let per_sample = if matches!(raw.design, Design::Saltelli { .. }) { factors.len() + 2 } else { 1 };
                samples.saturating_mul(per_sample)
            }
        };
        if runs.saturating_mul(maneuvers.len()) > MAX_RUNS {
            return Err(bad(format!("the design asks for {runs} points x {} manoeuvres, more than {MAX_RUNS} runs: split the campaign", maneuvers.len())));
        }
        Ok(Spec {
            file: file.to_path_buf(),
            description: raw.description,
            vehicle,
            maneuvers,
            design: raw.design,
            metrics: raw.metrics,
            factors,
            text: text.to_string(),
        })
    }
}

fn load_maneuver(name: &str, dir: &Path) -> Result<SpecManeuver, String> {
    // A built-in is read from its embedded text; a file once, its text kept for the `maneuver.` factors.
    let (m, base, text, shown) = match maneuver::builtin().into_iter().find(|(n, _)| *n == name) {
        Some((_, text)) => {
            let (m, base) = maneuver::load(name).map_err(|e| e.to_string())?;
            (m, base, text.to_string(), name.to_string())
        }
        None => {
            let path = dir.join(name);
            let shown = path.display().to_string();
            let text = crate::input::read_to_string(&path).map_err(|e| format!("{shown}: {e}"))?;
            let m = Maneuver::from_toml(&text, &shown).map_err(|e| e.to_string())?;
            (m, path.parent().map(Path::to_path_buf).unwrap_or_default(), text, shown)
        }
    };
    let table: toml::Table = toml::from_str(&text).map_err(|e| format!("{shown}: {e}"))?;
    Ok(SpecManeuver { name: name.to_string(), maneuver: m, table, base })
}

fn factor(key: &str, f: FactorSpec) -> Result<Factor, String> {
    let target = match key.strip_prefix("maneuver.") {
        Some(path) if !path.is_empty() => Target::Maneuver(path.split('.').map(str::to_string).collect()),
        Some(_) => return Err("name the manoeuvre's key after `maneuver.` (maneuver.initial_speed, maneuver.road.seed)".into()),
        None => Target::Vehicle,
    };
    let finite = |what: &str, x: f64| if x.is_finite() { Ok(()) } else { Err(format!("{what} {x} is not a finite number")) };
    let kind = match f {
        FactorSpec::Values(levels) => {
            if levels.is_empty() {
                return Err("values: give at least one".into());
            }
            for l in &levels {
                if let Level::Number(x) = l {
                    finite("value", *x)?;
                }
            }
            super::factor::Kind::Levels(levels)
        }
        FactorSpec::Uniform([lo, hi]) => {
            finite("uniform bound", lo)?;
            finite("uniform bound", hi)?;
            if !(lo < hi) {
                return Err(format!("uniform = [{lo}, {hi}]: the lower bound must be below the upper"));
            }
            super::factor::Kind::Uniform { lo, hi }
        }
        FactorSpec::Normal { mean, std } => {
            finite("mean", mean)?;
            if !(std.is_finite() && std > 0.0) {
                return Err(format!("normal: std {std} must be positive"));
            }
            super::factor::Kind::Normal { mean, std, min: f64::NEG_INFINITY, max: f64::INFINITY }
        }
        FactorSpec::TruncatedNormal { mean, std, min, max } => {
            finite("mean", mean)?;
            finite("min", min)?;
            finite("max", max)?;
            if !(std.is_finite() && std > 0.0) {
                return Err(format!("truncated_normal: std {std} must be positive"));
            }
            if !(min < max && min <= mean && mean <= max) {
                return Err(format!("truncated_normal: needs min < max with the mean between them (min {min}, mean {mean}, max {max})"));
            }
            super::factor::Kind::Normal { mean, std, min, max }
        }
    };
    Ok(Factor { key: key.to_string(), target, kind })
}

/// Whether `factor` may take `value`: set on a copy of the vehicle, or of every manoeuvre, and checked as a run
/// would be.
fn check_value(factor: &Factor, value: &Level, vehicle: &Vehicle, maneuvers: &[SpecManeuver]) -> Result<(), String> {
    match &factor.target {
        // Each value within its key's bounds; the relations between parameters (a friction's Coulomb level
        // below its stiction level) hold or not per combination, and a run that breaks one is a failed row.
        Target::Vehicle => {
            let mut v = vehicle.clone();
            match value {
                Level::Number(x) => crate::params::assign_flat(&mut v.params, &factor.key, *x).map(|_| ()).map_err(|e| format!("{value}: {e}")),
                Level::Text(_) => v.set_all(&[format!("{}={value}", factor.key)]).map_err(|e| format!("{value}: {e}")),
            }
        }
        Target::Maneuver(path) => {
            for m in maneuvers {
                super::factor::apply_to_maneuver(&m.table, &m.name, &[(path.as_slice(), value)]).map_err(|e| format!("{value} on {}: {e}", m.name))?;
            }
            Ok(())
        }
    }
}
