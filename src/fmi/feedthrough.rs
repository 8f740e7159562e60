//! Which outputs depend directly on which inputs (direct feedthrough: a change of the input changes the output at
//! the same instant, before any step), for ModelStructure's `dependencies`. Found by probing the model through
//! its [`CoSimModel`] interface at the operating points it names (`feedthrough_probes`): after a reset, the probe's
//! values set, initialised and stepped away from the start (so that no velocity sits at a kink of the model), each
//! input is moved alone (by a hundredth of its magnitude) and the outputs that change by more than rounding are its
//! dependants: an output that does not depend on an input can still move in its last bits when the moved input
//! passes through a rotation into another component, or a cancellation amplifies rounding (a contact point taken
//! relative to a wheel centre metres from the origin): such changes reach a few 1e-12 of the output's magnitude.
//! A change counts from 1e-10 of the output's magnitude or nominal value on: above that rounding, and low enough
//! that a real coupling that is weak at a probe (a camber-like angle through a small steer angle) is kept. The
//! union over the probes covers inputs that only some modes or regimes use.

use super::model::{Causality, CoSimModel, ModelError};

/// Time stepped from the start before probing (s): long enough for every velocity to leave zero.
const WARM_UP: f64 = 0.2;
const WARM_UP_STEP: f64 = 0.01;
/// Perturbation of an input: this share of its magnitude, or of its nominal value when that is larger.
const RELATIVE_PROBE: f64 = 1e-2;
/// Smallest change of an output that counts, as a share of its magnitude or nominal value (module doc).
pub const DECLARED_CHANGE: f64 = 1e-10;

/// For each output (in variable order), the indices of the inputs it depends on directly; None when the model
/// names no probes.
pub fn dependencies(model: &mut dyn CoSimModel) -> Result<Option<Vec<Vec<usize>>>, ModelError> {
    let probes = model.feedthrough_probes();
    if probes.is_empty() {
        return Ok(None);
    }
    let vars = model.variables();
    let of = |c: Causality| vars.iter().enumerate().filter(|(_, v)| v.causality == c).map(|(i, _)| i).collect::<Vec<_>>();
    let (inputs, outputs) = (of(Causality::Input), of(Causality::Output));
    let nominal: Vec<f64> = outputs.iter().map(|&o| vars[o].nominal.unwrap_or(1.0)).collect();
    let mut depends = vec![vec![false; inputs.len()]; outputs.len()];
    for probe in &probes {
        model.reset()?;
        for &(vr, value) in probe {
            model.set_value(vr, value)?;
        }
        model.initialize(0.0)?;
        let mut t = 0.0;
        while t < WARM_UP - 1e-9 {
            model.do_step(t, WARM_UP_STEP).map_err(|e| format!("probing direct feedthrough: the warm-up step from t = {t} s failed: {e:?}"))?;
            t += WARM_UP_STEP;
        }
        let read = |m: &mut dyn CoSimModel| outputs.iter().map(|&o| m.get_value(o)).collect::<Result<Vec<f64>, _>>();
        let base = read(model)?;
        for (k, &i) in inputs.iter().enumerate() {
            let u = model.get_value(i)?;
            let var = &model.variables()[i];
            let step = RELATIVE_PROBE * u.abs().max(var.nominal.unwrap_or(1.0));
            // Towards the inside of the input's range.
            let moved = if var.max.is_some_and(|max| u + step > max) { u - step } else { u + step };
            model.set_value(i, moved)?;
            let changed = read(model)?;
            model.set_value(i, u)?;
            for (j, (a, b)) in base.iter().zip(&changed).enumerate() {
                let scale = a.abs().max(b.abs()).max(nominal[j]);
                depends[j][k] |= !((a - b).abs() <= DECLARED_CHANGE * scale);
            }
        }
    }
    model.reset()?;
    Ok(Some(depends.iter().map(|row| inputs.iter().zip(row).filter(|(_, &d)| d).map(|(&i, _)| i).collect()).collect()))
}
