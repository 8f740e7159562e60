//! A factor of a sweep: a key (a vehicle parameter as `wheelload params` names it, an effect switch, or a
//! manoeuvre's key after `maneuver.`), and the values it takes: a list of levels or a distribution.

use crate::sim::maneuver::Maneuver;
use serde::Deserialize;
use std::fmt;

/// One value of a factor: a number, or a text for the keys that take one (`maneuver.road.class = "D"`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(untagged)]
pub enum Level {
    Number(f64),
    Text(String),
}

impl fmt::Display for Level {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Level::Number(x) => write!(f, "{x}"),
            Level::Text(s) => f.write_str(s),
        }
    }
}

/// What a factor's key sets.
#[derive(Debug, Clone, PartialEq)]
pub enum Target {
    /// A vehicle parameter or effect switch (`Vehicle::set_all`).
    Vehicle,
    /// A key of the manoeuvre file, as its path of table names (`["road", "seed"]`).
    Maneuver(Vec<String>),
}

#[derive(Debug, Clone, PartialEq)]
pub enum Kind {
    Levels(Vec<Level>),
    Uniform {
        lo: f64,
        hi: f64,
    },
    /// A normal distribution, truncated to [min, max] (infinite for a plain one).
    Normal {
        mean: f64,
        std: f64,
        min: f64,
        max: f64,
    },
}

#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    pub key: String,
    pub target: Target,
    pub kind: Kind,
}

impl Factor {
    /// The levels of a list factor.
    pub fn levels(&self) -> Option<&[Level]> {
        match &self.kind {
            Kind::Levels(l) => Some(l),
            _ => None,
        }
    }

    /// The values checked before any run: every level, a distribution's bounds, a plain normal's mean ± 3σ.
    pub fn checked_values(&self) -> Vec<Level> {
        match &self.kind {
            Kind::Levels(l) => l.clone(),
            Kind::Uniform { lo, hi } => vec![Level::Number(*lo), Level::Number(*hi)],
            Kind::Normal { mean, std, min, max } => {
                vec![Level::Number((mean - 3.0 * std).max(*min)), Level::Number(*mean), Level::Number((mean + 3.0 * std).min(*max))]
            }
        }
    }

    /// The value at the probability `u` in [0, 1): the level of that quantile, or the distribution's inverse CDF.
    pub fn at(&self, u: f64) -> Level {
        use statrs::distribution::{ContinuousCDF, Normal};
        let u = u.clamp(0.0, 1.0 - f64::EPSILON);
        match &self.kind {
            Kind::Levels(l) => l[((u * l.len() as f64) as usize).min(l.len() - 1)].clone(),
            Kind::Uniform { lo, hi } => Level::Number(lo + u * (hi - lo)),
            Kind::Normal { mean, std, min, max } => {
                let n = Normal::new(*mean, *std).expect("a positive std, checked with the spec");
                // Truncated: the quantile u of the probability between the bounds.
                let (p_lo, p_hi) = (n.cdf(*min), n.cdf(*max));
                Level::Number(n.inverse_cdf(p_lo + u * (p_hi - p_lo)).clamp(*min, *max))
            }
        }
    }
}

/// The manoeuvre of the TOML table `table` (named `name` in errors) with the keys at `path`s set, read and
/// checked as a manoeuvre file is.
pub fn apply_to_maneuver(table: &toml::Table, name: &str, assignments: &[(&[String], &Level)]) -> Result<Maneuver, String> {
    let mut t = table.clone();
    for (path, value) in assignments {
        let (leaf, parents) = path.split_last().ok_or("an empty key")?;
        let mut at = &mut t;
        for p in parents {
            at = match at.get_mut(p.as_str()) {
                Some(toml::Value::Table(inner)) => inner,
                Some(_) => return Err(format!("`{p}` of maneuver.{} is not a table", path.join("."))),
                None => return Err(format!("the manoeuvre has no table `{p}` (for maneuver.{})", path.join("."))),
            };
        }
        let v = match value {
            // Integral numbers as integers: a count or a seed takes no float, a real takes an integer.
            Level::Number(x) if x.fract() == 0.0 && x.abs() < 9e15 => toml::Value::Integer(*x as i64),
            Level::Number(x) => toml::Value::Float(*x),
            Level::Text(s) => toml::Value::String(s.clone()),
        };
        at.insert(leaf.clone(), v);
    }
    let text = toml::to_string(&t).map_err(|e| e.to_string())?;
    Maneuver::from_toml(&text, name).map_err(|e| e.to_string())
}
