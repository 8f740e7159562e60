//! The plausibility guard of a running simulation, the same for the native run and the FMU: a state that is not
//! finite, a wheel far into the road or far above it, a suspension travel or a wheel-centre force no car has, stops the run with the
//! time, the quantity and the likely cause.
//!
//! **Cause.** The guard keeps the state of its first and its last passed check. At a breach it linearises the
//! one-step map z → z' from each (z: the continuous states, the held tyre forces and the effects' memory, so a stiff
//! element updated per step counts as much as one integrated; central differences, inputs held: a car starts in
//! equilibrium, where the dampers' bump and rebound branches meet, and a one-sided difference there would see one
//! branch's damping only) and takes the
//! spectral radius ρ of its Jacobian. A mode the integrator amplifies has ρ well above 1; the physics of a car grows
//! nothing faster than e per [`PHYSICAL_GROWTH`]⁻¹ s, so a step is stable where ln ρ / h stays below it.
//! - stable at twice the step: the numbers are not the cause, the parameters or inputs are (a load the tyres
//!   cannot carry, a road that jumps);
//! - stable at the step but not at twice it: the step is within a factor 2 of its limit, which a stiffening the
//!   linearisation does not see (a contact, a bump stop, sticking friction) crosses; half the step is advised;
//! - unstable at the step, stable at h / 2^k: the step is too large; h / 2^(k+1) keeps a factor 2 to spare;
//! - stable at no step down to h / 2^10: the linearised vehicle itself grows (a negative stiffness).
//!
//! Of the two checks' causes the likelier is given: a step that is unstable (the smaller advised step first), then
//! a growth, then a step near its limit, then not the step.

use crate::model::corner::Corner;
use crate::sim::assembly::{layout, Inputs};
use crate::sim::simulation::{Checkpoint, Simulation};
use nalgebra::{Complex, ComplexField, DMatrix};

/// Tyre deflection, as a share of the unloaded radius, beyond which a wheel is "in the road".
pub const DEFLECTION_LIMIT: f64 = 0.6;
/// Height of the tyre above the road (m) beyond which a wheel is "far above" it: no road input of a durability
/// schedule throws a car that high.
pub const LIFT_LIMIT: f64 = 1.0;
/// Wheel travel from design (m) beyond which a suspension is "through its stops": no car has half a metre.
pub const TRAVEL_LIMIT: f64 = 0.5;
/// Wheel-centre force, in multiples of the whole car's weight, beyond which a load is no car's: a pothole at
/// speed gives a few times a corner's static load, a quarter of the car's weight.
pub const LOAD_LIMIT: f64 = 20.0;
/// Fastest growth (1/s) a physical mode of a car is taken to have at a stable step.
pub const PHYSICAL_GROWTH: f64 = 10.0;
/// Step halvings tried for a stable step.
const HALVINGS: i32 = 10;

/// What the guard found wrong.
#[derive(Debug, Clone, PartialEq)]
pub enum Breach {
    NotFinite { state: String },
    WheelInRoad { wheel: &'static str, deflection: f64, radius: f64 },
    WheelAboveRoad { wheel: &'static str, height: f64 },
    TravelBeyond { wheel: &'static str, travel: f64 },
    LoadBeyond { wheel: &'static str, force: f64, weight: f64 },
}

impl std::fmt::Display for Breach {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Breach::NotFinite { state } => write!(f, "the simulation diverged: {state} became NaN or infinite"),
            Breach::WheelInRoad { wheel, deflection, radius } => write!(
                f,
                "wheel {wheel} is {deflection:.3} m into the road (tyre deflection beyond {:.0} % of its {radius:.3} m radius)",
                DEFLECTION_LIMIT * 100.0
            ),
            Breach::WheelAboveRoad { wheel, height } => write!(f, "wheel {wheel}'s tyre is {height:.2} m above the road (beyond {LIFT_LIMIT} m)"),
            Breach::TravelBeyond { wheel, travel } => {
                write!(f, "wheel {wheel}'s suspension travel is {travel:.2} m from design (beyond {TRAVEL_LIMIT} m, + jounce)")
            }
            Breach::LoadBeyond { wheel, force, weight } => {
                write!(f, "wheel {wheel}'s wheel-centre force is {:.3e} N (beyond {LOAD_LIMIT} times the car's weight of {:.0} N)", force, weight)
            }
        }
    }
}

/// The likely cause, from the linearised step at the last plausible state.
#[derive(Debug, Clone, PartialEq)]
pub enum Cause {
    /// The step amplifies a mode by `growth` per step (None: it does not, but twice the step does);
    /// `stable_step` keeps every mode stable at twice itself.
    StepTooLarge { step: f64, growth: Option<f64>, stable_step: f64 },
    /// The step is stable there: the parameters or inputs carry the state where it cannot be.
    NotTheStep,
    /// A mode grows at `rate` (1/s) at every step tried.
    Unstable { rate: f64 },
    /// No plausible state to linearise at (the first check failed), or the linearisation itself failed.
    Unknown,
}

impl std::fmt::Display for Cause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Cause::StepTooLarge { step, growth: Some(growth), stable_step } => write!(
                f,
                "solver.step = {step} s is too large for the stiffest mode: the linearised step amplifies it {growth:.3}x per step; \
                 solver.step = {} s keeps every mode stable with a factor 2 to spare",
                round_down(*stable_step)
            ),
            Cause::StepTooLarge { step, growth: None, stable_step } => write!(
                f,
                "solver.step = {step} s is within a factor 2 of the stiffest mode's stability limit, and a stiffening the \
                 linearisation does not see (a contact, a bump stop, friction sticking) takes it beyond; solver.step = {} s keeps a \
                 factor 2 to spare",
                round_down(*stable_step)
            ),
            Cause::NotTheStep => write!(
                f,
                "the linearised step is stable there, so the step is not the cause: a parameter or input the vehicle cannot carry \
                 (mass, springs, friction, the tyre's load curve, a road height that jumps)"
            ),
            Cause::Unstable { rate } => write!(
                f,
                "the linearised vehicle grows at {rate:.1} 1/s at every step tried: an unphysical parameter (a negative stiffness, a \
                 falling load curve) or input"
            ),
            Cause::Unknown => write!(f, "no cause found (no plausible state before it)"),
        }
    }
}

impl Cause {
    /// Lower is likelier (see `Guard::explain`): the kind first, then the smaller advised step.
    fn rank(&self) -> (u8, f64) {
        match self {
            Cause::StepTooLarge { stable_step, growth: Some(_), .. } => (0, *stable_step),
            Cause::Unstable { .. } => (1, 0.0),
            Cause::StepTooLarge { stable_step, growth: None, .. } => (2, *stable_step),
            Cause::NotTheStep => (3, 0.0),
            Cause::Unknown => (4, 0.0),
        }
    }
}

/// A step with two significant digits, rounded down (a step that is safe to type in).
fn round_down(h: f64) -> String {
    let decimals = (1.0 - h.log10().floor()).max(0.0) as usize;
    let scale = 10f64.powi(decimals as i32);
    format!("{:.*}", decimals, (h * scale).floor() / scale)
}

/// The guard's verdict: what, when, why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{breach} at t = {t:.4} s; {cause}")]
pub struct Implausible {
    pub t: f64,
    pub breach: Breach,
    pub cause: Cause,
}

/// The guard of one simulation (see the module docs).
#[derive(Debug, Default)]
pub struct Guard {
    first_passed: Option<(Checkpoint, Inputs)>,
    last_passed: Option<(Checkpoint, Inputs)>,
}

impl Guard {
    /// After a step: the states are finite.
    pub fn after_step(&self, sim: &mut Simulation) -> Result<(), Implausible> {
        match first_non_finite(sim) {
            None => Ok(()),
            Some(breach) => Err(self.explain(sim, breach)),
        }
    }

    /// At a checked instant, just after `sim.refresh(inputs)`: states finite and every wheel near the road.
    /// A passed check is the state a later breach is explained from.
    pub fn check(&mut self, sim: &mut Simulation, inputs: &Inputs) -> Result<(), Implausible> {
        let breach = first_non_finite(sim).or_else(|| wheel_off_road(sim)).or_else(|| travel_beyond(sim)).or_else(|| load_beyond(sim));
        match breach {
            None => {
                if self.first_passed.is_none() {
                    self.first_passed = Some((sim.checkpoint(), *inputs));
                }
                // Kept at every sample: overwritten in place, not allocated anew.
                match &mut self.last_passed {
                    Some((cp, last)) => {
                        sim.checkpoint_into(cp);
                        *last = *inputs;
                    }
                    None => self.last_passed = Some((sim.checkpoint(), *inputs)),
                }
                Ok(())
            }
            Some(breach) => Err(self.explain(sim, breach)),
        }
    }

    /// The verdict for `breach`, with the cause from the passed checks (`sim` is left at the breach).
    fn explain(&self, sim: &mut Simulation, breach: Breach) -> Implausible {
        let (t, at_breach) = (sim.t, sim.checkpoint());
        // The first passed check is the design state, the last the nearest to the breach (module docs).
        let cause = [&self.first_passed, &self.last_passed]
            .into_iter()
            .flatten()
            .map(|(cp, inputs)| cause(sim, cp, inputs))
            .min_by(|a, b| a.rank().partial_cmp(&b.rank()).unwrap_or(std::cmp::Ordering::Equal))
            .unwrap_or(Cause::Unknown);
        sim.restore(&at_breach);
        Implausible { t, breach, cause }
    }
}

fn first_non_finite(sim: &Simulation) -> Option<Breach> {
    sim.x.iter().position(|v| !v.is_finite()).map(|i| Breach::NotFinite { state: layout::name(i) })
}

fn wheel_off_road(sim: &Simulation) -> Option<Breach> {
    let ev = sim.evaluation();
    Corner::ALL.into_iter().find_map(|c| {
        let deflection = ev.corners[c.index()].contact.deflection;
        let radius = sim.model.tire(c).unloaded_radius();
        if deflection > DEFLECTION_LIMIT * radius {
            Some(Breach::WheelInRoad { wheel: c.name(), deflection, radius })
        } else if -deflection > LIFT_LIMIT {
            Some(Breach::WheelAboveRoad { wheel: c.name(), height: -deflection })
        } else {
            None
        }
    })
}

fn travel_beyond(sim: &Simulation) -> Option<Breach> {
    Corner::ALL.into_iter().find_map(|c| {
        let travel = sim.x[layout::corner(c.index(), layout::TRAVEL)];
        (travel.abs() > TRAVEL_LIMIT).then_some(Breach::TravelBeyond { wheel: c.name(), travel })
    })
}

fn load_beyond(sim: &Simulation) -> Option<Breach> {
    let weight = sim.model.total_mass() * crate::sim::assembly::GRAVITY;
    let loads = sim.model.wheel_loads(&sim.x, sim.evaluation());
    Corner::ALL.into_iter().find_map(|c| {
        let force = loads[c.index()].0.norm();
        // Also a NaN force: `!(a <= b)`.
        (!(force <= LOAD_LIMIT * weight)).then_some(Breach::LoadBeyond { wheel: c.name(), force, weight })
    })
}

/// The cause of a breach after `cp` (see the module docs): the step is trusted when the map is stable at twice
/// the step, since a stiffening the linearisation does not see (a contact, a bump stop, friction sticking) can
/// take a step nearer its limit beyond it.
fn cause(sim: &mut Simulation, cp: &Checkpoint, inputs: &Inputs) -> Cause {
    let step = sim.step_size();
    let mut growth_at = |h: f64| multipliers(sim, cp, inputs, h).map(|mu| (growth_rate(&mu, h), spectral_radius(&mu)));
    let Some((rate, _)) = growth_at(2.0 * step) else { return Cause::Unknown };
    if rate <= PHYSICAL_GROWTH {
        return Cause::NotTheStep;
    }
    let Some((mut rate, radius)) = growth_at(step) else { return Cause::Unknown };
    let growth = (rate > PHYSICAL_GROWTH).then_some(radius);
    let mut h = step;
    for _ in 0..HALVINGS {
        if rate <= PHYSICAL_GROWTH {
            return Cause::StepTooLarge { step, growth, stable_step: h / 2.0 };
        }
        h /= 2.0;
        let Some((r, _)) = growth_at(h) else { return Cause::Unknown };
        rate = r;
    }
    Cause::Unstable { rate }
}

fn spectral_radius(multipliers: &[Complex<f64>]) -> f64 {
    multipliers.iter().map(|m| m.norm()).fold(0.0, f64::max)
}

/// ln ρ / h: the growth per second of the map's most amplified mode.
fn growth_rate(multipliers: &[Complex<f64>], h: f64) -> f64 {
    spectral_radius(multipliers).ln() / h
}

/// The eigenvalues of the one-step map's Jacobian from `cp` over `h` (None when the map or its eigenvalues cannot
/// be computed). `sim` is left at `cp`.
fn multipliers(sim: &mut Simulation, cp: &Checkpoint, inputs: &Inputs, h: f64) -> Option<Vec<Complex<f64>>> {
    let z0 = pack(cp);
    let image = |z: &[f64], sim: &mut Simulation| -> Option<Vec<f64>> {
        sim.restore(&unpack(cp, z)?);
        sim.step(inputs, h);
        Some(pack(&sim.checkpoint()))
    };
    let n = z0.len();
    let mut jac = DMatrix::zeros(n, n);
    for j in 0..n {
        let delta = 1e-7 * z0[j].abs().max(1e-2);
        let mut at = |by: f64| {
            let mut z = z0.clone();
            z[j] += by;
            image(&z, sim)
        };
        let (ahead, behind) = (at(delta)?, at(-delta)?);
        for i in 0..n {
            jac[(i, j)] = (ahead[i] - behind[i]) / (2.0 * delta);
        }
    }
    sim.restore(cp);
    if !jac.iter().all(|v| v.is_finite()) {
        return None;
    }
    Some(nalgebra::Schur::try_new(jac, 1e-12, 10_000)?.complex_eigenvalues().iter().copied().collect())
}

/// A checkpoint's steppable numbers: continuous states, held tyre forces, effect memory.
fn pack(cp: &Checkpoint) -> Vec<f64> {
    let mut z = cp.x.clone();
    z.extend(cp.disc.held.as_flattened());
    z.extend(cp.disc.effects.to_vec());
    z
}

/// The inverse of `pack` on `cp`'s time.
fn unpack(cp: &Checkpoint, z: &[f64]) -> Option<Checkpoint> {
    let (n, held_len) = (cp.x.len(), 12);
    let mut out = cp.clone();
    out.x.copy_from_slice(&z[..n]);
    for (k, v) in out.disc.held.as_flattened_mut().iter_mut().enumerate() {
        *v = z[n + k];
    }
    out.disc.effects = crate::model::effects::EffectState::from_slice(&z[n + held_len..])?;
    Some(out)
}
