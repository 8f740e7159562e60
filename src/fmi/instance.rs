//! One FMI 2.0 co-simulation instance: the state machine, the argument checks and the dispatch to the
//! [`CoSimModel`], free of C types so that it is unit-tested with a toy model. `abi.rs` only converts
//! pointers to slices and calls these methods.
//!
//! Follows FMI 2.0 §4.2.4 "State Machine of Calling Sequence from Master to Slave" (Fig. 9) with the states
//! Instantiated → InitializationMode → Stepping (slaveInitialized) → Terminated, plus StepFailed (after
//! fmi2Discard), Error and Fatal. Rules:
//! - fmi2SetupExperiment only in Instantiated (again after fmi2Reset); without it start time 0, no stop time.
//! - fmi2SetReal/Integer/Boolean: in Instantiated, InitializationMode and Stepping. Parameters (fixed) only
//!   before fmi2ExitInitializationMode, tunable parameters also while stepping; inputs always there;
//!   outputs never. Getters: InitializationMode, Stepping, StepFailed, Terminated, Error (diagnostics).
//! - Every value reference must exist and have the getter's/setter's type; set values must be finite.
//!   An input outside its `min`/`max` of modelDescription.xml is refused here, for every model alike; the
//!   parameters' ranges are the model's (`set_value`). All references and values are checked before any is set.
//! - fmi2DoStep only while Stepping, with finite h > 0, currentCommunicationPoint equal to the FMU time
//!   within 1e-9·max(1,|t|) + 1e-12, and not past the stop time (same tolerance) when it is defined.
//!   `StepError::Discard` → fmi2Discard, state StepFailed, fmi2Terminated = true, fmi2LastSuccessfulTime
//!   stays at the start of the failed step. `StepError::Error` → fmi2Error, state Error.
//! - fmi2Reset (any state but Fatal) → `model.reset()`, state Instantiated, logger settings kept.
//! - A misuse (wrong state, bad argument) returns fmi2Error and leaves the state unchanged, as the
//!   Reference FMUs do; a model failure (initialize, do_step, reset, restore_state) enters Error, from which
//!   fmi2Reset, fmi2SetFMUstate, getters and fmi2FreeInstance lead on. A panic enters Error (fmi2Error), or
//!   Fatal (fmi2Fatal) if it happened in fmi2Reset or fmi2SetFMUstate; in Fatal every call fails.
//! - FMU states ([`Snapshot`]) hold the machine state, times, experiment and model bytes; they are refused
//!   by an instance of a different model (fingerprint of the variable table).
//! - Strings: the models have no String variables; fmi2GetString/SetString accept only nvr = 0.

use super::logging::{Category, Logger};
use super::model::{Causality, CoSimModel, ModelError, StepError, VarType, Variability, Variable};
use super::registry;
use super::snapshot::{fingerprint, InstancePart, Snapshot};
use super::status::Status;

#[cfg(test)]
mod tests;

/// The states of FMI 2.0 CS Fig. 9 (`Stepping` = slaveInitialized, `StepFailed` after fmi2Discard).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    Stepping,
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl MachineState {
    const ALL: [MachineState; 7] = [
        MachineState::Instantiated,
        MachineState::InitializationMode,
        MachineState::Stepping,
        MachineState::StepFailed,
        MachineState::Terminated,
        MachineState::Error,
        MachineState::Fatal,
    ];

    pub fn to_u8(self) -> u8 {
        self as u8
    }

    pub fn from_u8(b: u8) -> Option<MachineState> {
        MachineState::ALL.get(b as usize).copied()
    }
}

/// The `fmi2StatusKind` of the status getters; `Other` is any value the header does not define.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusKind {
    DoStepStatus,
    PendingStatus,
    LastSuccessfulTime,
    Terminated,
    Other(u32),
}

impl StatusKind {
    pub fn from_fmi2(k: u32) -> StatusKind {
        match k {
            0 => StatusKind::DoStepStatus,
            1 => StatusKind::PendingStatus,
            2 => StatusKind::LastSuccessfulTime,
            3 => StatusKind::Terminated,
            k => StatusKind::Other(k),
        }
    }
}

/// fmi2SetupExperiment's arguments.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Experiment {
    set: bool,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
}

const NO_EXPERIMENT: Experiment = Experiment { set: false, start_time: 0.0, stop_time: None, tolerance: None };

/// Why a call failed: the status to return, the message to log, the state to enter (None = unchanged).
struct Failure {
    status: Status,
    msg: String,
    enter: Option<MachineState>,
}

impl Failure {
    /// A misuse: fmi2Error, state unchanged.
    fn misuse(msg: impl std::fmt::Display) -> Failure {
        Failure { status: Status::Error, msg: msg.to_string(), enter: None }
    }

    /// A model failure: fmi2Error, state Error.
    fn model(msg: impl std::fmt::Display) -> Failure {
        Failure { status: Status::Error, msg: msg.to_string(), enter: Some(MachineState::Error) }
    }
}

/// A model's error with its sources, as the log shows it.
fn chained(e: &ModelError) -> String {
    crate::error::chain(e.as_ref())
}

type Res<T> = Result<T, Failure>;

use MachineState as S;

/// One FMU instance (what an fmi2Component points to, as a `Box<Instance>` recorded in
/// [`registry::INSTANCES`]).
pub struct Instance {
    name: String,
    model: Box<dyn CoSimModel>,
    fingerprint: u64,
    state: MachineState,
    logger: Logger,
    experiment: Experiment,
    time: f64,
    last_successful_time: f64,
    terminated: bool,
}

fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * 1f64.max(a.abs()) + 1e-12
}

fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
    }
}

impl Instance {
    /// A new instance in state Instantiated.
    pub fn new(name: &str, model: Box<dyn CoSimModel>, logger: Logger) -> Instance {
        let fingerprint = fingerprint(model.variables());
        Instance {
            name: name.to_string(),
            model,
            fingerprint,
            state: S::Instantiated,
            logger,
            experiment: NO_EXPERIMENT,
            time: 0.0,
            last_successful_time: 0.0,
            terminated: false,
        }
    }

    /// Whether `p` is a live instance: one that abi.rs handed to C (fmi2Instantiate) and did not free. Only
    /// looks the address up in [`registry::INSTANCES`]; `p` is never read, so it may be anything (NULL, freed,
    /// foreign).
    pub fn is_live(p: *const Instance) -> bool {
        registry::INSTANCES.is_live(p)
    }

    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn state(&self) -> MachineState {
        self.state
    }
    /// FMU time: the start time, then the end of the last successful step.
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
    pub fn terminated(&self) -> bool {
        self.terminated
    }
    pub fn logger(&self) -> &Logger {
        &self.logger
    }
    pub fn model(&self) -> &dyn CoSimModel {
        &*self.model
    }

    // ----- logging helpers -----

    /// Logs `msg` as an error (used by abi.rs for NULL arguments) and returns fmi2Error.
    pub fn misuse(&mut self, msg: &str) -> Status {
        self.logger.error(msg);
        Status::Error
    }

    /// Logs a life-cycle message (category logEvents, only with debug logging on).
    pub fn log_event(&mut self, msg: &str) {
        self.logger.log(Status::Ok, Category::Events, msg);
    }

    fn trace(&mut self, msg: impl FnOnce() -> String) {
        if self.logger.enabled(Category::All) {
            self.logger.log(Status::Ok, Category::All, &msg());
        }
    }

    /// Logs a failure, enters its state and returns its status.
    fn fail(&mut self, f: &str, e: Failure) -> Status {
        if let Some(s) = e.enter {
            self.state = s;
        }
        self.logger.log(e.status, Category::for_status(e.status), &format!("{f}: {}", e.msg));
        e.status
    }

    fn finish<T>(&mut self, f: &str, r: Res<T>) -> Result<T, Status> {
        r.map_err(|e| self.fail(f, e))
    }

    fn status_of(&mut self, f: &str, r: Res<()>) -> Status {
        match self.finish(f, r) {
            Ok(()) => Status::Ok,
            Err(s) => s,
        }
    }

    /// A panic caught by abi.rs in function `f`: enters Error (or Fatal if the recovery calls fmi2Reset or
    /// fmi2SetFMUstate panicked) and returns the status to report.
    pub fn on_panic(&mut self, f: &str, what: &str) -> Status {
        let (state, status) = if matches!(f, "fmi2Reset" | "fmi2SetFMUstate") { (S::Fatal, Status::Fatal) } else { (S::Error, Status::Error) };
        self.state = state;
        self.logger.error(&format!("{f}: internal error (panic: {what}); instance state is now {state:?}"));
        status
    }

    fn require(&self, allowed: &[MachineState]) -> Res<()> {
        if allowed.contains(&self.state) {
            Ok(())
        } else if self.state == S::Fatal {
            Err(Failure { status: Status::Fatal, msg: "the instance is in state Fatal (only fmi2FreeInstance is allowed)".into(), enter: None })
        } else {
            let names: Vec<String> = allowed.iter().map(|s| format!("{s:?}")).collect();
            Err(Failure::misuse(format!("illegal call sequence: not allowed in state {:?} (allowed in: {})", self.state, names.join(", "))))
        }
    }

    // ----- common functions -----

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Status {
        let r = self.require(&[S::Instantiated, S::InitializationMode, S::Stepping, S::StepFailed, S::Terminated, S::Error]);
        let r = r.and_then(|_| self.logger.set_debug_logging(on, categories).map_err(Failure::misuse));
        self.status_of("fmi2SetDebugLogging", r)
    }

    /// fmi2SetupExperiment (`None` = not defined).
    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64, stop_time: Option<f64>) -> Status {
        let r = self.setup_experiment_impl(tolerance, start_time, stop_time);
        self.status_of("fmi2SetupExperiment", r)
    }

    fn setup_experiment_impl(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> Res<()> {
        self.require(&[S::Instantiated])?;
        if !start.is_finite() {
            return Err(Failure::misuse(format!("startTime = {start} is not finite")));
        }
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start {
                return Err(Failure::misuse(format!("stopTime = {stop} must be finite and >= startTime = {start}")));
            }
        }
        self.experiment = Experiment { set: true, start_time: start, stop_time: stop, tolerance };
        self.time = start;
        self.last_successful_time = start;
        let show = |x: Option<f64>| x.map_or("undefined".to_string(), |x| x.to_string());
        self.log_event(&format!("fmi2SetupExperiment: startTime = {start}, stopTime = {}, tolerance = {}", show(stop), show(tolerance)));
        Ok(())
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Status {
        let r = self.require(&[S::Instantiated]).map(|_| {
            if !self.experiment.set {
                self.log_event("fmi2EnterInitializationMode: fmi2SetupExperiment was not called: startTime = 0, no stopTime");
            }
            self.time = self.experiment.start_time;
            self.state = S::InitializationMode;
            self.log_event("fmi2EnterInitializationMode");
        });
        self.status_of("fmi2EnterInitializationMode", r)
    }

    /// fmi2ExitInitializationMode: `model.initialize(startTime)`.
    pub fn exit_initialization_mode(&mut self) -> Status {
        let r = self.require(&[S::InitializationMode]).and_then(|_| {
            let t0 = self.experiment.start_time;
            self.model.initialize(t0).map_err(|e| Failure::model(format!("model initialisation failed: {}", chained(&e))))?;
            self.time = t0;
            self.last_successful_time = t0;
            self.terminated = false;
            self.state = S::Stepping;
            self.log_event(&format!("fmi2ExitInitializationMode: initialised at t = {t0}"));
            Ok(())
        });
        self.status_of("fmi2ExitInitializationMode", r)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Status {
        let r = self.require(&[S::Stepping, S::StepFailed]).map(|_| {
            self.state = S::Terminated;
            self.log_event(&format!("fmi2Terminate at t = {}", self.time));
        });
        self.status_of("fmi2Terminate", r)
    }

    /// fmi2Reset: back to Instantiated with all start values.
    pub fn reset(&mut self) -> Status {
        let r = self.require(&[S::Instantiated, S::InitializationMode, S::Stepping, S::StepFailed, S::Terminated, S::Error]).and_then(|_| {
            self.model.reset().map_err(|e| Failure::model(format!("model reset failed: {}", chained(&e))))?;
            self.state = S::Instantiated;
            self.experiment = NO_EXPERIMENT;
            self.time = 0.0;
            self.last_successful_time = 0.0;
            self.terminated = false;
            self.log_event("fmi2Reset");
            Ok(())
        });
        self.status_of("fmi2Reset", r)
    }

    // ----- variables -----

    fn variable(&self, vr: u32, ty: VarType, f: &str) -> Res<&Variable> {
        let vars = self.model.variables();
        let var = vars.get(vr as usize).ok_or_else(|| Failure::misuse(format!("unknown value reference {vr} (the model has {} variables)", vars.len())))?;
        if var.var_type != ty {
            return Err(Failure::misuse(format!(
                "value reference {vr} ('{}') is {}, not {} (use fmi2{f}{})",
                var.name,
                type_name(var.var_type),
                type_name(ty),
                type_name(var.var_type)
            )));
        }
        Ok(var)
    }

    fn check_settable(&self, vr: u32, var: &Variable) -> Res<()> {
        let why = match (var.causality, var.variability, self.state) {
            (Causality::Output, ..) => "it is an output",
            (Causality::Parameter, Variability::Tunable, _) => return Ok(()),
            (Causality::Parameter, _, S::Stepping) => "it is a fixed parameter (settable only before fmi2ExitInitializationMode)",
            _ => return Ok(()),
        };
        Err(Failure::misuse(format!("value reference {vr} ('{}') cannot be set: {why}", var.name)))
    }

    fn set_impl(&mut self, ty: VarType, vrs: &[u32], values: &[f64]) -> Res<()> {
        self.require(&[S::Instantiated, S::InitializationMode, S::Stepping])?;
        if vrs.len() != values.len() {
            return Err(Failure::misuse(format!("{} value references but {} values", vrs.len(), values.len())));
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            let var = self.variable(vr, ty, "Set")?;
            self.check_settable(vr, var)?;
            if !v.is_finite() {
                return Err(Failure::misuse(format!("value reference {vr} ('{}'): value {v} is not finite", var.name)));
            }
            if var.causality == Causality::Input {
                check_input_range(vr, var, v)?;
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_value(vr as usize, v).map_err(|e| {
                Failure::misuse(format!("value reference {vr} ('{}') = {v} rejected: {}", self.model.variables()[vr as usize].name, chained(&e)))
            })?;
        }
        self.trace(|| format!("set {vrs:?} = {values:?}"));
        Ok(())
    }

    fn get_impl(&mut self, ty: VarType, vrs: &[u32], out: &mut [f64]) -> Res<()> {
        self.require(&[S::InitializationMode, S::Stepping, S::StepFailed, S::Terminated, S::Error])?;
        if vrs.len() != out.len() {
            return Err(Failure::misuse(format!("{} value references but {} values", vrs.len(), out.len())));
        }
        for &vr in vrs {
            self.variable(vr, ty, "Get")?;
        }
        for (&vr, o) in vrs.iter().zip(out.iter_mut()) {
            *o = self
                .model
                .get_value(vr as usize)
                .map_err(|e| Failure::misuse(format!("value reference {vr} ('{}'): {}", self.model.variables()[vr as usize].name, chained(&e))))?;
        }
        Ok(())
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Status {
        let r = self.set_impl(VarType::Real, vrs, values);
        self.status_of("fmi2SetReal", r)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let v: Vec<f64> = values.iter().map(|&x| x as f64).collect();
        let r = self.set_impl(VarType::Integer, vrs, &v);
        self.status_of("fmi2SetInteger", r)
    }

    /// fmi2SetBoolean (any nonzero fmi2Boolean is true).
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[i32]) -> Status {
        let v: Vec<f64> = values.iter().map(|&x| if x != 0 { 1.0 } else { 0.0 }).collect();
        let r = self.set_impl(VarType::Boolean, vrs, &v);
        self.status_of("fmi2SetBoolean", r)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let r = self.get_impl(VarType::Real, vrs, out);
        self.status_of("fmi2GetReal", r)
    }

    /// fmi2GetInteger (the model's value rounded; a non-finite or out-of-range value is an error).
    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        let mut v = vec![0.0; out.len()];
        let r = self.get_impl(VarType::Integer, vrs, &mut v).and_then(|_| {
            for ((o, x), vr) in out.iter_mut().zip(&v).zip(vrs) {
                let r = x.round();
                if !(r >= i32::MIN as f64 && r <= i32::MAX as f64) {
                    return Err(Failure::misuse(format!("value reference {vr}: model value {x} is not an fmi2Integer")));
                }
                *o = r as i32;
            }
            Ok(())
        });
        self.status_of("fmi2GetInteger", r)
    }

    /// fmi2GetBoolean (model value != 0 → fmi2True).
    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        let mut v = vec![0.0; out.len()];
        let r = self.get_impl(VarType::Boolean, vrs, &mut v).map(|_| {
            for (o, x) in out.iter_mut().zip(&v) {
                *o = (*x != 0.0) as i32;
            }
        });
        self.status_of("fmi2GetBoolean", r)
    }

    fn strings(&mut self, f: &str, vrs: &[u32], allowed: &[MachineState]) -> Status {
        let r = self.require(allowed).and_then(|_| match vrs.first() {
            None => Ok(()),
            Some(vr) => Err(Failure::misuse(format!("value reference {vr}: this FMU has no String variables"))),
        });
        self.status_of(f, r)
    }

    /// fmi2GetString: only nvr = 0 succeeds (no String variables).
    pub fn get_string(&mut self, vrs: &[u32]) -> Status {
        self.strings("fmi2GetString", vrs, &[S::InitializationMode, S::Stepping, S::StepFailed, S::Terminated, S::Error])
    }

    /// fmi2SetString: only nvr = 0 succeeds (no String variables).
    pub fn set_string(&mut self, vrs: &[u32]) -> Status {
        self.strings("fmi2SetString", vrs, &[S::Instantiated, S::InitializationMode, S::Stepping])
    }

    /// A function this FMU does not provide (capability flag false): logs and returns fmi2Error.
    pub fn unsupported(&mut self, f: &str, why: &str) -> Status {
        let r = if self.state == S::Fatal { self.require(&[]) } else { Err(Failure::misuse(format!("not supported: {why}"))) };
        self.status_of(f, r)
    }

    // ----- co-simulation -----

    /// fmi2SetRealInputDerivatives: first derivatives of continuous real inputs (order 1 only), followed from the
    /// current communication point on (capability `canInterpolateInputs` of the model).
    pub fn set_real_input_derivatives(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Status {
        const F: &str = "fmi2SetRealInputDerivatives";
        if !self.model.can_interpolate_inputs() {
            return self.unsupported(F, "canInterpolateInputs = false");
        }
        let r = self.set_derivatives_impl(vrs, orders, values);
        self.status_of(F, r)
    }

    fn set_derivatives_impl(&mut self, vrs: &[u32], orders: &[i32], values: &[f64]) -> Res<()> {
        self.require(&[S::InitializationMode, S::Stepping])?;
        for (&vr, (&order, &v)) in vrs.iter().zip(orders.iter().zip(values)) {
            let var = self.variable(vr, VarType::Real, "SetRealInputDerivatives")?;
            if var.causality != Causality::Input {
                return Err(Failure::misuse(format!("value reference {vr} ('{}') is not an input", var.name)));
            }
            if order != 1 {
                return Err(Failure::misuse(format!("value reference {vr} ('{}'): derivative order {order}, only 1 is supported", var.name)));
            }
            if !v.is_finite() {
                return Err(Failure::misuse(format!("value reference {vr} ('{}'): derivative {v} is not finite", var.name)));
            }
        }
        for (&vr, &v) in vrs.iter().zip(values) {
            self.model.set_input_derivative(vr as usize, v).map_err(|e| Failure::misuse(chained(&e)))?;
        }
        self.trace(|| format!("input derivatives {vrs:?} = {values:?}"));
        Ok(())
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64, _no_set_fmu_state_prior: bool) -> Status {
        let r = self.do_step_impl(t, h);
        self.status_of("fmi2DoStep", r)
    }

    fn do_step_impl(&mut self, t: f64, h: f64) -> Res<()> {
        match self.state {
            S::Stepping => {}
            S::Instantiated | S::InitializationMode => {
                return Err(Failure::misuse("called before fmi2ExitInitializationMode"));
            }
            S::StepFailed => {
                return Err(Failure::misuse(format!("the simulation was ended by fmi2Discard at t = {} (fmi2Terminated = true)", self.last_successful_time)));
            }
            _ => self.require(&[S::Stepping])?,
        }
        if !t.is_finite() || !h.is_finite() {
            return Err(Failure::misuse(format!("currentCommunicationPoint = {t}, communicationStepSize = {h} must be finite")));
        }
        if h <= 0.0 {
            return Err(Failure::misuse(format!("communicationStepSize = {h} must be > 0")));
        }
        if !same_time(t, self.time) {
            return Err(Failure::misuse(format!("currentCommunicationPoint = {t} but the FMU is at t = {} (difference {:e})", self.time, t - self.time)));
        }
        if let Some(stop) = self.experiment.stop_time {
            if t + h > stop && !same_time(t + h, stop) {
                return Err(Failure::misuse(format!("step to t = {} goes past stopTime = {stop}", t + h)));
            }
        }
        self.trace(|| format!("fmi2DoStep(t = {t}, h = {h})"));
        match self.model.do_step(t, h) {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
                Ok(())
            }
            Err(StepError::Discard(m)) => {
                self.terminated = true;
                self.time = t;
                Err(Failure {
                    status: Status::Discard,
                    msg: format!("step from t = {t} with h = {h} discarded, simulation ended: {}", chained(&m)),
                    enter: Some(S::StepFailed),
                })
            }
            Err(StepError::Error(m)) => Err(Failure::model(format!("step from t = {t} with h = {h} failed: {}", chained(&m)))),
        }
    }

    /// fmi2CancelStep: fmi2DoStep never runs asynchronously, so there is nothing to cancel.
    pub fn cancel_step(&mut self) -> Status {
        self.unsupported("fmi2CancelStep", "fmi2DoStep never returns fmi2Pending (canRunAsynchronuously = false)")
    }

    fn status_impl(&self, kind: StatusKind, wanted: Option<StatusKind>, ty: &str) -> Res<()> {
        self.require(&[S::Stepping, S::StepFailed, S::Terminated])?;
        match kind {
            k if Some(k) == wanted => Ok(()),
            StatusKind::DoStepStatus | StatusKind::PendingStatus => {
                Err(Failure::misuse(format!("{kind:?} is not available: fmi2DoStep never returns fmi2Pending (canRunAsynchronuously = false)")))
            }
            StatusKind::Other(k) => Err(Failure::misuse(format!("unknown fmi2StatusKind {k}"))),
            k => Err(Failure::misuse(format!("fmi2{k:?} is not a{ty} status"))),
        }
    }

    /// fmi2GetStatus: no fmi2Status-valued kind applies (fmi2DoStepStatus needs asynchronous steps).
    pub fn get_status(&mut self, kind: StatusKind) -> Result<Status, Status> {
        let r = self.status_impl(kind, None, "n fmi2Status");
        self.finish("fmi2GetStatus", r).map(|_| Status::Ok)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn get_real_status(&mut self, kind: StatusKind) -> Result<f64, Status> {
        let r = self.status_impl(kind, Some(StatusKind::LastSuccessfulTime), " Real");
        self.finish("fmi2GetRealStatus", r).map(|_| self.last_successful_time)
    }

    /// fmi2GetIntegerStatus: FMI 2.0 defines no Integer status.
    pub fn get_integer_status(&mut self, kind: StatusKind) -> Result<i32, Status> {
        let r = self.status_impl(kind, None, "n Integer");
        self.finish("fmi2GetIntegerStatus", r).map(|_| 0)
    }

    /// fmi2GetBooleanStatus(fmi2Terminated).
    pub fn get_boolean_status(&mut self, kind: StatusKind) -> Result<bool, Status> {
        let r = self.status_impl(kind, Some(StatusKind::Terminated), " Boolean");
        self.finish("fmi2GetBooleanStatus", r).map(|_| self.terminated)
    }

    /// fmi2GetStringStatus: only fmi2PendingStatus is a String status, and steps never pend.
    pub fn get_string_status(&mut self, kind: StatusKind) -> Status {
        let r = self.status_impl(kind, None, " String");
        self.status_of("fmi2GetStringStatus", r)
    }

    // ----- FMU state -----

    const STATE_STATES: [MachineState; 6] = [S::Instantiated, S::InitializationMode, S::Stepping, S::StepFailed, S::Terminated, S::Error];

    /// fmi2GetFMUstate: a snapshot of everything (abi.rs stores it in a new or the reused allocation).
    pub fn get_fmu_state(&mut self) -> Result<Snapshot, Status> {
        let r = self.require(&Self::STATE_STATES).map(|_| {
            let part = InstancePart {
                fingerprint: self.fingerprint,
                machine: self.state,
                terminated: self.terminated,
                experiment_set: self.experiment.set,
                time: self.time,
                start_time: self.experiment.start_time,
                stop_time: self.experiment.stop_time,
                tolerance: self.experiment.tolerance,
                last_successful_time: self.last_successful_time,
            };
            Snapshot::new(part, self.model.save_state())
        });
        let r = self.finish("fmi2GetFMUstate", r);
        if r.is_ok() {
            self.trace(|| "fmi2GetFMUstate".into());
        }
        r
    }

    fn check_fits(&self, s: &Snapshot) -> Res<()> {
        if s.instance.fingerprint != self.fingerprint {
            return Err(Failure::misuse("the FMU state belongs to a different model (variable table fingerprint mismatch)"));
        }
        Ok(())
    }

    /// fmi2SetFMUstate: restores model, times, experiment and machine state.
    pub fn set_fmu_state(&mut self, s: &Snapshot) -> Status {
        let r = self.require(&Self::STATE_STATES).and_then(|_| self.check_fits(s)).and_then(|_| {
            self.model.restore_state(&s.model).map_err(|e| Failure::model(format!("the model rejected the FMU state: {}", chained(&e))))?;
            let p = &s.instance;
            self.state = p.machine;
            self.terminated = p.terminated;
            self.experiment = Experiment { set: p.experiment_set, start_time: p.start_time, stop_time: p.stop_time, tolerance: p.tolerance };
            self.time = p.time;
            self.last_successful_time = p.last_successful_time;
            self.log_event(&format!("fmi2SetFMUstate: restored t = {} in state {:?}", p.time, p.machine));
            Ok(())
        });
        self.status_of("fmi2SetFMUstate", r)
    }

    /// fmi2SerializedFMUstateSize.
    pub fn serialized_fmu_state_size(&mut self, s: &Snapshot) -> Result<usize, Status> {
        let r = self.require(&Self::STATE_STATES).map(|_| s.serialized_len());
        self.finish("fmi2SerializedFMUstateSize", r)
    }

    /// fmi2SerializeFMUstate: the bytes, for a buffer of `size` bytes, which must be exactly
    /// fmi2SerializedFMUstateSize (abi.rs copies them into the importer's buffer).
    pub fn serialize_fmu_state(&mut self, s: &Snapshot, size: usize) -> Result<Vec<u8>, Status> {
        let r = self.require(&Self::STATE_STATES).and_then(|_| s.serialize(size).map_err(Failure::misuse));
        self.finish("fmi2SerializeFMUstate", r)
    }

    /// fmi2DeSerializeFMUstate: parses and checks that the state fits this instance's model.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<Snapshot, Status> {
        let r = self.require(&Self::STATE_STATES).and_then(|_| {
            let s = Snapshot::deserialize(bytes).map_err(Failure::misuse)?;
            self.check_fits(&s)?;
            Ok(s)
        });
        self.finish("fmi2DeSerializeFMUstate", r)
    }
}

/// An input's value against the bounds modelDescription.xml gives it.
fn check_input_range(vr: u32, var: &Variable, v: f64) -> Res<()> {
    let (min, max) = (var.min.unwrap_or(f64::NEG_INFINITY), var.max.unwrap_or(f64::INFINITY));
    if (min..=max).contains(&v) {
        return Ok(());
    }
    let unit = if var.unit.is_empty() { String::new() } else { format!(" {}", var.unit) };
    Err(Failure::misuse(format!("value reference {vr} ('{}'): {v}{unit} is outside its range [{min}, {max}]{unit} (modelDescription.xml)", var.name)))
}
