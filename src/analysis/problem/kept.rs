//! The last few responses of a problem, by parameter set: the Jacobian perturbs each base parameter once from the
//! same point, and a sensor delay is a shift of a response already computed, so a delay's perturbation must find
//! the unperturbed response still kept after the perturbations of the parameters before it.

use crate::analysis::problem::EffectAt;
use std::cell::RefCell;

/// Responses kept.
const KEPT: usize = 4;

#[derive(Clone, Default)]
pub struct Kept(RefCell<Vec<(Vec<u64>, Vec<f64>)>>);

impl Kept {
    /// The response for (θ, effect, extra), from those kept or else from `run` (kept when it runs).
    pub fn get_or(&self, theta: &[f64], effect: EffectAt, extra: &[(String, f64)], run: impl FnOnce() -> Option<Vec<f64>>) -> Option<Vec<f64>> {
        let mut key: Vec<u64> = theta.iter().chain(extra.iter().map(|(_, x)| x)).map(|x| x.to_bits()).collect();
        key.extend(extra.iter().flat_map(|(k, _)| k.bytes().map(u64::from)));
        if let Some((name, a)) = effect {
            key.extend(name.bytes().map(u64::from));
            key.push(a.to_bits());
        }
        if let Some(y) = self.0.borrow().iter().find(|(k, _)| *k == key).map(|(_, y)| y.clone()) {
            return Some(y);
        }
        let y = run()?;
        let mut kept = self.0.borrow_mut();
        if kept.len() == KEPT {
            kept.remove(0);
        }
        kept.push((key, y.clone()));
        Some(y)
    }
}
