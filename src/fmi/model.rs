//! The contract between the generic FMI 2.0 co-simulation layer and a model: the FMI layer holds no physics,
//! the model knows nothing of FMI. A model has a table of scalar variables (value reference = index in the
//! table) and a fixed-step `do_step`. The state machine, argument checks, logging and the C ABI live in
//! `src/fmi/` and are written once for every model (full vehicle and subsystems).

/// FMI causality of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI variability of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// Value type of a variable. Booleans are exchanged as fmi2Boolean (0/1), integers as fmi2Integer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
}

/// One scalar variable of the model's table.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub causality: Causality,
    pub variability: Variability,
    pub var_type: VarType,
    /// SI unit ("" for none), e.g. "N", "rad", "m/s2".
    pub unit: String,
    pub description: String,
    /// Start value (parameters and inputs); outputs have none.
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Typical magnitude (> 0) for importers' scaling and tolerances; Real variables only.
    pub nominal: Option<f64>,
}

/// What a model refuses or fails at, as the model's own error type; the FMI layer logs it with its chain
/// (`crate::error::chain`) and returns the status the call's rules give.
pub type ModelError = Box<dyn std::error::Error + Send + Sync>;

/// What a model's `do_step` can report besides success.
#[derive(Debug)]
pub enum StepError {
    /// The state became invalid (NaN, a wheel far below the road...): the FMU returns fmi2Discard, reports
    /// fmi2Terminated = true and the last successful time.
    Discard(ModelError),
    /// Anything else: fmi2Error.
    Error(ModelError),
}

/// fmi2SetRealInputDerivatives on a model without the capability.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("value reference {vr}: canInterpolateInputs = false")]
pub struct CannotInterpolate {
    pub vr: usize,
}

/// A co-simulation model. Value references index `variables()`. All methods are called by the FMI layer
/// after it has checked the state machine and the argument ranges, inside `catch_unwind`.
pub trait CoSimModel: Send {
    fn variables(&self) -> &[Variable];
    /// Sets a variable (parameters only before initialisation ends; the FMI layer checks that). Errors name why
    /// (out of range, NaN).
    fn set_value(&mut self, vr: usize, value: f64) -> Result<(), ModelError>;
    /// Current value: outputs reflect the state at the current communication point.
    fn get_value(&mut self, vr: usize) -> Result<f64, ModelError>;
    /// Called at fmi2ExitInitializationMode: build the model from the parameters, set the initial state.
    fn initialize(&mut self, start_time: f64) -> Result<(), ModelError>;
    /// Advances from `t` by `h` (> 0) with the inputs held (or ramped by their derivatives, see
    /// `set_input_derivative`); internal fixed sub-steps.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError>;
    /// Whether the model follows input derivatives over a step (the `canInterpolateInputs` capability).
    fn can_interpolate_inputs(&self) -> bool {
        false
    }
    /// fmi2SetRealInputDerivatives for one continuous input (`vr`, first derivative, per second; the FMI layer
    /// has checked that `vr` is an input and the order is 1). Only called when `can_interpolate_inputs`.
    fn set_input_derivative(&mut self, vr: usize, _value: f64) -> Result<(), ModelError> {
        Err(Box::new(CannotInterpolate { vr }))
    }
    /// Back to the state right after instantiation (all start values).
    fn reset(&mut self) -> Result<(), ModelError>;
    /// Which inputs each output reads at the same instant (ModelStructure `dependencies`,
    /// [`crate::fmi::feedthrough`]), over the model's port names. None: not declared, every output depends on
    /// every input.
    fn feedthrough(&self) -> Option<crate::ports::Feedthrough> {
        None
    }
    /// Everything needed to continue later: self-contained, versioned bytes.
    fn save_state(&self) -> Vec<u8>;
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
    /// Model time (s).
    fn time(&self) -> f64;
}
