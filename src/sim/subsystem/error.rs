//! What can stop a split vehicle: a subsystem its vehicle cannot build, a member whose state diverged, a
//! system whose wiring leaves an input without a source, a saved memory of the wrong size (`crate::error`).

use crate::sim::error::SimError;

/// A subsystem that cannot be built or stepped.
#[derive(Debug, thiserror::Error)]
pub enum SubsystemError {
    #[error("effects.{effect}: not available in the split packaging (its states couple the subsystems); export the full vehicle")]
    NotSplit { effect: &'static str },
    #[error("the {kind} subsystem needs a corner (FL, FR, RL or RR)")]
    NeedsCorner { kind: &'static str },
    #[error(transparent)]
    Vehicle(#[from] SimError),
    #[error("the {kind} state became NaN or infinite at t = {t:.4} s")]
    Diverged { kind: &'static str, t: f64 },
    /// A saved effect memory (FMU state) whose length is not the catalogue's.
    #[error("{kind} memory: {found} numbers where the effects keep {expected}")]
    MemoryLength { kind: &'static str, expected: usize, found: usize },
}

/// An input that neither another member's output nor the system (`driver.*`, `road.*`) feeds.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{instance}: input {input} has no source in the system")]
pub struct Unwired {
    pub instance: String,
    pub input: String,
}

/// A member of a co-simulation that failed, its own error as the source.
#[derive(Debug, thiserror::Error)]
#[error("{member}")]
pub struct MemberFailed<E: std::error::Error + 'static> {
    pub member: String,
    #[source]
    pub source: E,
}
