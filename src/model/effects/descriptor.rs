//! What is known about an effect besides its equations: its documentation, where it acts, which records reveal
//! it and how the diagnosis screens it. Each effect's file holds one [`Descriptor`]; the catalogue
//! (`effects::catalogue`) lists them, and the parameter tables' group lines, `wheelload effects`, the diagnosis's
//! candidate lists and what each subsystem FMU exposes are derived from them.

use crate::rig::Rig;

/// A part of the vehicle an effect acts in: the subsystem FMU of that part carries the effect's parameters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// A corner's suspension (strut, damper path, spring path, guiding links).
    Corner,
    /// The steering (rack, column, kingpins, assist).
    Steering,
    /// The tyre.
    Tire,
}

/// How the diagnosis probes an effect's sensitivity: a one-sided difference of the response over `Linear`'s
/// step in the amplitude, or the secant over the effect's typical amplitude (its default) for an effect whose
/// response is far from linear in its amplitude (a lash), where a small step points the wrong way.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Probe {
    Linear(f64),
    Secant,
}

/// What the sign of an amplitude that may take either sign means, for the diagnosis's flags.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignMeaning {
    pub positive: &'static str,
    pub negative: &'static str,
}

/// Another effect whose residual looks like this one's, with the excitation that tells them apart; `other`
/// None: any other effect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LookAlike {
    pub other: Option<&'static str>,
    pub separate_by: &'static str,
}

/// The values a shape parameter is scanned over before the effect is scored (`analysis::shape_scan`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Grid {
    /// Multiples of the vehicle file's value, kept within the parameter's bounds; the refit frees the parameter
    /// within the grid's span.
    Factors(&'static [f64]),
    /// Alternative formulations by a switch's values (0/1): each is tried and the best kept; not refitted.
    Choices(&'static [f64]),
}

/// A shape parameter the diagnosis does not take from the vehicle file: its value is scanned before the effect
/// is scored (the catalogue's default may be far from the truth, and a bump stop touching at 32 mm shows nothing
/// at the default 60 mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShapeScan {
    /// Key under `effects.<name>.`.
    pub key: &'static str,
    pub grid: Grid,
}

/// How the diagnosis treats an effect (`analysis::diagnose`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Screening {
    /// The experiments whose records can reveal the effect: it is a candidate of their diagnosis.
    pub revealed_by: &'static [Rig],
    pub probe: Probe,
    /// Some when the amplitude may take either sign (its bounds in the parameter table span zero).
    pub sign: Option<SignMeaning>,
    /// Dry friction sticks and slips, a lash opens and closes: the error is not smooth in the base parameters
    /// and a refit starts from a scan as well (`analysis::add_effect`).
    pub stick_slip: bool,
    /// Keys (under `effects.<name>.`) of the parameters that shape the effect beyond its amplitude, which a
    /// refit may free (`fit --add NAME --free effects.NAME.KEY`).
    pub shape: &'static [&'static str],
    /// The shape parameters scanned before scoring, in scan order (each at the best value of those before it).
    pub scan: &'static [ShapeScan],
    pub look_alikes: &'static [LookAlike],
    /// Its force is a function of the damper's velocity alone, as a damper table of other values is: the
    /// diagnosis names it only when it fits better than the table freed point by point (`analysis::free_curve`).
    pub velocity_curve: bool,
    /// Shape keys held at the vehicle's values because they trade with a compared channel's delay: when the
    /// effect is named, the delay is reported as estimated with them so held.
    pub trades_with_delay: &'static [&'static str],
}

impl Screening {
    /// A candidate of the diagnosis of records of `rigs`, probed by a linear step in its amplitude; the rest at
    /// their plain values (a positive amplitude, a smooth response, no shape parameters or scans, no look-alikes, not a
    /// velocity curve), to be
    /// changed with struct update syntax.
    pub const fn linear(rigs: &'static [Rig], step: f64) -> Self {
        Screening {
            revealed_by: rigs,
            probe: Probe::Linear(step),
            sign: None,
            stick_slip: false,
            shape: &[],
            scan: &[],
            look_alikes: &[],
            velocity_curve: false,
            trades_with_delay: &[],
        }
    }
}

/// Everything about an effect but its parameters and equations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Descriptor {
    pub name: &'static str,
    /// The line that heads the effect's group in vehicle files (`wheelload params`).
    pub group_doc: &'static str,
    pub models: &'static str,
    pub thesis: &'static str,
    /// What the residual looks like when the effect is missing.
    pub signature: &'static str,
    /// The rig (and program) that isolates it, in words.
    pub isolated_by: &'static str,
    pub acts_in: &'static [Component],
    /// Whether the split packaging (subsystem FMUs) has it; the rest needs the full vehicle.
    pub split: bool,
    /// The effect it modifies, without which it does nothing (the carcass's hysteresis needs the carcass).
    pub acts_with: Option<&'static str>,
    /// None: the diagnosis never proposes it.
    pub screening: Option<Screening>,
}

impl Descriptor {
    /// The parameter-key prefix of the effect's group, `effects.<name>.`.
    pub fn prefix(&self) -> String {
        format!("effects.{}.", self.name)
    }

    /// The key of the effect's amplitude.
    pub fn amplitude_key(&self) -> String {
        format!("effects.{}.amplitude", self.name)
    }

    /// Whether a record of this experiment can reveal the effect.
    pub fn revealed_by(&self, rig: Rig) -> bool {
        self.screening.is_some_and(|s| s.revealed_by.contains(&rig))
    }
}
