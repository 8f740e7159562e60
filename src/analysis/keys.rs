//! Free parameters by vehicle key: a parameter of the vehicle file as a parameter of a fit, with its start and
//! its physical bounds from the parameter table.

use crate::analysis::error::AnalysisError;
use crate::analysis::fit::FreeParam;
use crate::model::vehicle::Vehicle;
use crate::params;

/// Start value and bounds of a parameter by key (its table's physical bounds); the start is moved strictly
/// inside the bounds, as the transformed LM needs.
pub fn free_by_key(v: &Vehicle, key: &str) -> Result<FreeParam, AnalysisError> {
    let f = params::find_flat(&v.params, key).ok_or_else(|| format!("--free {key}: no such parameter (see `wheelload params`)"))?;
    let p = FreeParam::new(key, f.value, f.meta.min, f.meta.max);
    Ok(FreeParam { start: p.inside(f.value), ..p })
}
