//! The C ABI: all 34 FMI 2.0 common + co-simulation functions (FMI 2.0 §2.1 "Common API", §4.2 "Co-Simulation
//! API"), exported unprefixed from the cdylib, on the C types of `fmi_sys::fmi2`, each signature checked
//! at compile time against the header's `fmi2XxxTYPE`.
//!
//! The fmi2Component is a `Box<Instance>` raw pointer, an fmi2FMUstate a `Box<Snapshot>`. Instances are
//! independent: no model state is shared between them. The only process-wide data is the bookkeeping of which
//! pointers are live ([`registry`](super::registry): the addresses of the instances and FMU states handed to C and not yet freed).
//! Each function only checks pointers, builds slices and calls the [`Instance`] method of the same name, inside
//! `catch_unwind`:
//! - NULL component → fmi2Error (nothing can be logged); a non-NULL pointer that is not a live instance
//!   (freed, foreign, an FMU state) → fmi2Fatal. fmi2FreeInstance(NULL) and of a dead instance do nothing.
//!   Liveness is a look-up of the address in the registry: an unknown pointer is never read through.
//! - NULL where the standard forbids it (vr/value arrays with nvr > 0, categories, state pointers, size
//!   pointers, status value pointers) → fmi2Error with a logged message. An fmi2FMUstate that is not a live FMU
//!   state of this FMU (freed, never created by it, an instance) → fmi2Error; a second fmi2FreeFMUstate of the
//!   same state too (the importer's variable was set to NULL by the first).
//! - Output arrays (getters, status values, serialized state) are only written, never read, so they may be
//!   uninitialised; they are written when the call succeeds.
//! - A panic → fmi2Error and state Error (fmi2Fatal and state Fatal in fmi2Reset/fmi2SetFMUstate).
//! - fmi2SetRealInputDerivatives: first derivatives of inputs, for models that follow them
//!   (`CoSimModel::can_interpolate_inputs`, written as `canInterpolateInputs`); else fmi2Error.
//! - Not provided (capability flags false): fmi2GetDirectionalDerivative, fmi2GetRealOutputDerivatives,
//!   fmi2CancelStep → fmi2Error with a message. The status getters provide
//!   fmi2LastSuccessfulTime (Real) and fmi2Terminated (Boolean) only.
//! - fmi2Instantiate returns NULL (after logging the reason through the callbacks, if any) when
//!   `functions`, `instanceName` (or blank), `fmuGUID` or `fmuResourceLocation` is NULL, fmuType is not
//!   fmi2CoSimulation, the URI is not a local `file:` URI, or the model factory fails. The layer holds no
//!   model: the crate that packages models exports `fmi2Instantiate` on its [`ModelFactory`] with
//!   [`export_fmi2_instantiate!`](crate::export_fmi2_instantiate) (wheelload's in `fmu::factory`).
//!   The callbacks are copied by value; a NULL `logger` is accepted (logs nowhere); allocateMemory and
//!   freeMemory are not used (canNotUseMemoryManagementFunctions = true).
//!
//! # Safety
//! The 34 exported functions share this contract, which is what FMI 2.0 requires of the importer:
//! - Pointer arguments other than fmi2Component and fmi2FMUstate are NULL or valid for the given counts
//!   (strings NUL-terminated; `functions` a whole fmi2CallbackFunctions; arrays of nvr, nCategories or size
//!   elements; `FMUstate`/`size`/`value` pointers to one variable), and stay so during the call. Input arrays
//!   hold initialised values; output arrays need not.
//! - One instance is not called from two threads at once; an instance is not freed while another call on it runs.
//! - An FMU state is not freed, or overwritten (as the reused `*FMUstate` of fmi2GetFMUstate or
//!   fmi2DeSerializeFMUstate), while another call uses it. (Two instances may read one state at the same time.)
//!
//! What this layer checks itself, so that breaking it is not undefined behaviour: an fmi2Component or fmi2FMUstate
//! may be any pointer value (NULL, freed, foreign, misaligned); it is used only if the registry lists it as live.
//! A freed address that the allocator hands to a new instance or FMU state is live again and means the new one:
//! a call through a stale pointer then reaches it — memory safe, but the importer's mistake.
#![allow(
    non_snake_case,
    // The exported functions' `# Safety` is the module doc's (one contract for all 34, FMI 2.0's preconditions).
    clippy::missing_safety_doc
)]

use super::instance::{Instance, StatusKind};
use super::logging::Logger;
use super::model::{CoSimModel, ModelError};
use super::registry::{FMU_STATES, INSTANCES};
use super::snapshot::Snapshot;
use super::status::Status;
use super::uri;
use fmi_sys::fmi2::*;
use std::any::Any;
use std::ffi::{c_char, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::Path;
use std::ptr::null_mut;

/// The C types of the FMI 2.0 headers (for `export_fmi2_instantiate!`).
pub use fmi_sys::fmi2 as ffi;

/// The `<CoSimulation>` capability attributes this layer implements, for the modelDescription.xml writer
/// (add `modelIdentifier`; `canInterpolateInputs` is the model's, `CoSimModel::can_interpolate_inputs`).
pub const COSIMULATION_CAPABILITIES: &[(&str, &str)] = &[
    ("needsExecutionTool", "false"),
    ("canHandleVariableCommunicationStepSize", "true"),
    ("canInterpolateInputs", "false"),
    ("maxOutputDerivativeOrder", "0"),
    ("canRunAsynchronuously", "false"),
    ("canBeInstantiatedOnlyOncePerProcess", "false"),
    ("canNotUseMemoryManagementFunctions", "true"),
    ("canGetAndSetFMUstate", "true"),
    ("canSerializeFMUstate", "true"),
    ("providesDirectionalDerivative", "false"),
];

/// Hands an instance to C (what fmi2Instantiate returns): it is live from now until fmi2FreeInstance.
pub fn into_component(instance: Box<Instance>) -> fmi2Component {
    INSTANCES.into_raw(instance) as fmi2Component
}

/// The live instance behind `c`, if any (None for NULL, freed or foreign pointers, which are not read).
///
/// # Safety
/// While the result is used (`'a`), `c` must not be freed (fmi2FreeInstance) and no other reference to the
/// instance may be used: no other call on `c` may run meanwhile.
pub unsafe fn instance_mut<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    // SAFETY: the registry hands out the reference only if c is live; exclusivity and staying live for 'a are
    // this function's contract.
    unsafe { INSTANCES.get_mut(c as *mut Instance) }
}

fn panic_text(p: &(dyn Any + Send)) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_else(|| "unknown payload".into())
}

/// Runs `body` on the instance behind `c` (the common frame of every function but fmi2Instantiate and
/// fmi2FreeInstance). Only the exported functions call it, on the `c` their importer passed.
fn call(c: fmi2Component, f: &'static str, body: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    // SAFETY: instance_mut returns the instance only if c is live. The reference is used only until this call
    // returns, and during it no other call on c runs and c is not freed: the importer's FMI 2.0 duty, the
    // contract (module doc, # Safety) of the exported function that called this one.
    let Some(inst) = (unsafe { instance_mut(c) }) else {
        return fmi2Status_fmi2Fatal;
    };
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(s) => s.to_fmi2(),
        Err(p) => {
            let what = panic_text(&*p);
            catch_unwind(AssertUnwindSafe(|| inst.on_panic(f, &what))).unwrap_or(Status::Fatal).to_fmi2()
        }
    }
}

/// `p[..n]`, or None if `p` is NULL with n > 0 (or n is absurdly large). n = 0 gives an empty slice.
///
/// # Safety
/// If n > 0 and `p` is not NULL, `p` must point to n initialised, aligned `T` that are not written during `'a`.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        None
    } else {
        // SAFETY: p is not NULL and n·size_of::<T>() fits in isize (both checked); that p points to n
        // initialised T that stay unchanged during 'a is this function's contract.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// Whether an output array of n elements is given (n = 0 needs none).
fn out_given<T>(p: *mut T, n: usize) -> bool {
    n == 0 || !p.is_null()
}

/// Copies `v` into the importer's array `out[..v.len()]`, which is only written, never read (it may be
/// uninitialised memory). Nothing happens for an empty `v`.
///
/// # Safety
/// If `v` is not empty, `out` must be non-NULL, aligned and valid for writes of `v.len()` `T`, and must not
/// overlap `v`.
unsafe fn write_out<T: Copy>(out: *mut T, v: &[T]) {
    if !v.is_empty() {
        // SAFETY: this function's contract: out is valid for writes of v.len() T and does not overlap v.
        unsafe { std::ptr::copy_nonoverlapping(v.as_ptr(), out, v.len()) }
    }
}

fn null_arg(inst: &mut Instance, f: &str, arg: &str) -> Status {
    inst.misuse(&format!("{f}: {arg} is NULL"))
}

fn bad_state(inst: &mut Instance, f: &str, arg: &str) -> Status {
    inst.misuse(&format!("{f}: {arg} is not a live FMU state of this FMU (freed, or never created by it)"))
}

/// The live FMU state behind `p` for reading (fmi2SetFMUstate, fmi2SerializedFMUstateSize,
/// fmi2SerializeFMUstate), or fmi2Error with a logged message.
///
/// # Safety
/// While the result is used (`'a`), the state must not be freed or overwritten by another call.
unsafe fn state_arg<'a>(inst: &mut Instance, f: &str, p: fmi2FMUstate) -> Result<&'a Snapshot, Status> {
    // SAFETY: the registry hands out the reference only if p is a live FMU state; that no other call frees or
    // overwrites it during 'a is this function's contract.
    unsafe { FMU_STATES.get(p as *const Snapshot) }.ok_or_else(|| bad_state(inst, f, "FMUstate"))
}

/// fmi2GetFMUstate and fmi2DeSerializeFMUstate: `make` builds the state, which then goes into the live state
/// `*slot` names (that allocation is reused) or, if `*slot` is NULL, into a new one whose pointer is stored in
/// `*slot`. A `*slot` that is neither NULL nor a live FMU state is refused before `make` runs.
///
/// # Safety
/// `slot` is NULL or valid for reading and writing one fmi2FMUstate; a live `*slot` is not used by another call
/// meanwhile.
unsafe fn store_state(inst: &mut Instance, f: &str, slot: *mut fmi2FMUstate, make: impl FnOnce(&mut Instance) -> Result<Snapshot, Status>) -> Status {
    if slot.is_null() {
        return null_arg(inst, f, "FMUstate");
    }
    // SAFETY: slot is not NULL (checked) and valid for reads (this function's contract).
    let existing = unsafe { *slot } as *mut Snapshot;
    let reuse = if existing.is_null() {
        None
    } else {
        // SAFETY: get_mut returns the state only if it is live; no other call uses it meanwhile (contract).
        match unsafe { FMU_STATES.get_mut(existing) } {
            Some(s) => Some(s),
            None => return bad_state(inst, f, "*FMUstate"),
        }
    };
    match make(inst) {
        Ok(snap) => {
            match reuse {
                Some(old) => *old = snap,
                // SAFETY: slot is not NULL and valid for writes (this function's contract).
                None => unsafe { *slot = FMU_STATES.into_raw(Box::new(snap)) as fmi2FMUstate },
            }
            Status::Ok
        }
        Err(s) => s,
    }
}

// ---------------------------------------------------------------------------------------------------
// Common functions: inquiry, instantiation, life cycle
// ---------------------------------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    fmi2TypesPlatform.as_ptr() as *const c_char
}
const _: fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetVersion() -> *const c_char {
    // Read here so the linker keeps the library's source identity (`fmi::source_id`).
    std::hint::black_box(crate::fmi::source_id::MARK);
    fmi2Version.as_ptr() as *const c_char
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

/// The C string `p` (lossily as UTF-8), or None for NULL.
///
/// # Safety
/// `p` is NULL or points to a NUL-terminated string that is not written during the call.
unsafe fn opt_str(p: fmi2String) -> Option<String> {
    // SAFETY: p is not NULL (checked) and NUL-terminated (this function's contract).
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Builds the model of an FMU instance from its resource directory, after checking the GUID the importer passed.
pub type ModelFactory = fn(resources: &Path, guid: &str) -> Result<Box<dyn CoSimModel>, ModelError>;

/// Why fmi2Instantiate returns NULL (logged with its chain).
#[derive(Debug, thiserror::Error)]
enum InstantiateError {
    #[error("{0}")]
    Null(&'static str),
    #[error("fmuType = {fmu_type}: this FMU supports only fmi2CoSimulation (1)")]
    NotCoSimulation { fmu_type: fmi2Type },
    #[error(transparent)]
    Uri(#[from] uri::UriError),
    /// The model factory's error (the resources, the GUID, the model's build), with its chain.
    #[error("{}", crate::error::chain(.0.as_ref()))]
    Model(ModelError),
}

/// fmi2Instantiate on a model factory: the body of the exported function `export_fmi2_instantiate!` defines.
///
/// # Safety
/// The arguments are fmi2Instantiate's, as FMI 2.0 requires them (strings NULL or NUL-terminated,
/// `functions` NULL or valid for reading).
#[allow(clippy::too_many_arguments)] // fmi2Instantiate's seven and the factory
pub unsafe fn instantiate(
    factory: ModelFactory,
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return null_mut(); // no logger to say why
    }
    // SAFETY: functions is not NULL (checked) and points to an fmi2CallbackFunctions (this function's contract).
    // Copied by value: the importer may free its struct after fmi2Instantiate.
    let functions = unsafe { *functions };
    // SAFETY: each of the three strings is NULL or NUL-terminated (this function's contract).
    let (name, guid, location) = unsafe { (opt_str(instanceName), opt_str(fmuGUID), opt_str(fmuResourceLocation)) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        let mut logger = Logger::from_callbacks(name.as_deref().unwrap_or(""), functions, loggingOn != 0);
        let checked = (|| {
            let name = name.clone().filter(|n| !n.trim().is_empty()).ok_or(InstantiateError::Null("instanceName is NULL or blank"))?;
            if fmuType != fmi2Type_fmi2CoSimulation {
                return Err(InstantiateError::NotCoSimulation { fmu_type: fmuType });
            }
            let guid = guid.ok_or(InstantiateError::Null("fmuGUID is NULL"))?;
            let location = location.ok_or(InstantiateError::Null("fmuResourceLocation is NULL"))?;
            let path = uri::resource_path(&location)?;
            let model = factory(&path, &guid).map_err(InstantiateError::Model)?;
            Ok((name, model, location))
        })();
        match checked {
            Ok((name, model, location)) => {
                let mut inst = Box::new(Instance::new(&name, model, logger));
                inst.log_event(&format!("fmi2Instantiate: instantiated, resources at '{location}'"));
                into_component(inst)
            }
            Err(e) => {
                logger.error(&format!("fmi2Instantiate: {}", crate::error::chain(&e)));
                null_mut()
            }
        }
    }));
    result.unwrap_or_else(|p| {
        let name = name.unwrap_or_default();
        Logger::from_callbacks(&name, functions, true).error(&format!("fmi2Instantiate: internal error (panic: {})", panic_text(&*p)));
        null_mut()
    })
}

/// Exports `fmi2Instantiate` on a [`ModelFactory`] (the other 33 functions of this module need no model).
#[macro_export]
macro_rules! export_fmi2_instantiate {
    ($factory:path) => {
        /// fmi2Instantiate (FMI 2.0 §2.1.5) on this crate's model factory, see `fmi::abi::instantiate`.
        ///
        /// # Safety
        /// As `fmi::abi::instantiate`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::fmi::abi::ffi::fmi2String,
            fmu_type: $crate::fmi::abi::ffi::fmi2Type,
            fmu_guid: $crate::fmi::abi::ffi::fmi2String,
            fmu_resource_location: $crate::fmi::abi::ffi::fmi2String,
            functions: *const $crate::fmi::abi::ffi::fmi2CallbackFunctions,
            visible: $crate::fmi::abi::ffi::fmi2Boolean,
            logging_on: $crate::fmi::abi::ffi::fmi2Boolean,
        ) -> $crate::fmi::abi::ffi::fmi2Component {
            // SAFETY: the importer's arguments, passed on unchanged under the same contract.
            unsafe { $crate::fmi::abi::instantiate($factory, instance_name, fmu_type, fmu_guid, fmu_resource_location, functions, visible, logging_on) }
        }
        const _: $crate::fmi::abi::ffi::fmi2InstantiateTYPE = Some(fmi2Instantiate);
    };
}

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    // SAFETY: take frees only a live instance (NULL, foreign and already freed pointers are only looked up),
    // and no other call on c runs meanwhile (module doc, # Safety), so no reference to the instance is in use.
    let Some(mut inst) = (unsafe { INSTANCES.take(c as *mut Instance) }) else { return };
    let _ = catch_unwind(AssertUnwindSafe(move || {
        inst.log_event("fmi2FreeInstance: freed");
        drop(inst);
    }));
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    call(c, F, |inst| {
        // SAFETY: categories is NULL or points to nCategories strings (FMI 2.0 §2.1.5; module doc, # Safety).
        let Some(ptrs) = (unsafe { slice(categories, nCategories) }) else { return null_arg(inst, F, "categories") };
        let mut names = Vec::with_capacity(ptrs.len());
        for (i, &p) in ptrs.iter().enumerate() {
            // SAFETY: each category name is NULL or NUL-terminated (FMI 2.0; module doc, # Safety).
            match unsafe { opt_str(p) } {
                Some(n) => names.push(n),
                None => return null_arg(inst, F, &format!("categories[{i}]")),
            }
        }
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        inst.set_debug_logging(loggingOn != 0, &names)
    })
}
const _: fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    call(c, "fmi2SetupExperiment", |inst| {
        inst.setup_experiment((toleranceDefined != 0).then_some(tolerance), startTime, (stopTimeDefined != 0).then_some(stopTime))
    })
}
const _: fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2EnterInitializationMode", |inst| inst.enter_initialization_mode())
}
const _: fmi2EnterInitializationModeTYPE = Some(fmi2EnterInitializationMode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2ExitInitializationMode", |inst| inst.exit_initialization_mode())
}
const _: fmi2ExitInitializationModeTYPE = Some(fmi2ExitInitializationMode);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Terminate", |inst| inst.terminate())
}
const _: fmi2TerminateTYPE = Some(fmi2Terminate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2Reset", |inst| inst.reset())
}
const _: fmi2ResetTYPE = Some(fmi2Reset);

// ---------------------------------------------------------------------------------------------------
// Common functions: getters and setters
// ---------------------------------------------------------------------------------------------------

/// Defines a getter (`$out` = *mut T) or setter (`*const T`) that checks both arrays and calls `$method`.
/// A getter computes into a buffer of its own and copies it to `value` on success (`value` is never read).
macro_rules! values_fn {
    ($name:ident, $ty:ident, get, $cty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut $cty) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                // SAFETY: vr is NULL or points to nvr value references (FMI 2.0 §2.1.7; module doc, # Safety).
                let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
                if !out_given(value, nvr) {
                    return null_arg(inst, F, "value");
                }
                let mut buf: Vec<$cty> = vec![Default::default(); nvr];
                let status = inst.$method(vr, &mut buf);
                if status == Status::Ok {
                    // SAFETY: buf has nvr elements; if nvr > 0, value is not NULL (checked) and valid for writes of nvr
                    // values (FMI 2.0 §2.1.7; module doc, # Safety); buf is this function's own, so no overlap.
                    unsafe { write_out(value, &buf) };
                }
                status
            })
        }
        const _: $ty = Some($name);
    };
    ($name:ident, $ty:ident, set, $cty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const $cty) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                // SAFETY: vr and value are NULL or point to nvr initialised elements (FMI 2.0 §2.1.7; module doc,
                // # Safety).
                let (vr, value) = unsafe { (slice(vr, nvr), slice(value, nvr)) };
                let Some(vr) = vr else { return null_arg(inst, F, "vr") };
                let Some(value) = value else { return null_arg(inst, F, "value") };
                inst.$method(vr, value)
            })
        }
        const _: $ty = Some($name);
    };
}

values_fn!(fmi2GetReal, fmi2GetRealTYPE, get, fmi2Real, get_real);
values_fn!(fmi2GetInteger, fmi2GetIntegerTYPE, get, fmi2Integer, get_integer);
values_fn!(fmi2GetBoolean, fmi2GetBooleanTYPE, get, fmi2Boolean, get_boolean);
values_fn!(fmi2SetReal, fmi2SetRealTYPE, set, fmi2Real, set_real);
values_fn!(fmi2SetInteger, fmi2SetIntegerTYPE, set, fmi2Integer, set_integer);
values_fn!(fmi2SetBoolean, fmi2SetBooleanTYPE, set, fmi2Boolean, set_boolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut fmi2String) -> fmi2Status {
    const F: &str = "fmi2GetString";
    call(c, F, |inst| {
        // SAFETY: vr is NULL or points to nvr value references (FMI 2.0 §2.1.7; module doc, # Safety).
        let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
        if !out_given(value, nvr) {
            return null_arg(inst, F, "value");
        }
        inst.get_string(vr) // succeeds only for nvr = 0: value is never written
    })
}
const _: fmi2GetStringTYPE = Some(fmi2GetString);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
    const F: &str = "fmi2SetString";
    call(c, F, |inst| {
        // SAFETY: vr is NULL or points to nvr value references (FMI 2.0 §2.1.7; module doc, # Safety).
        let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
        if nvr > 0 && value.is_null() {
            return null_arg(inst, F, "value");
        }
        inst.set_string(vr) // succeeds only for nvr = 0: value is never read
    })
}
const _: fmi2SetStringTYPE = Some(fmi2SetString);

// ---------------------------------------------------------------------------------------------------
// Common functions: FMU state
// ---------------------------------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    call(c, F, |inst| {
        // SAFETY: FMUstate is NULL or points to the importer's fmi2FMUstate variable, and a live *FMUstate is
        // not used by another call meanwhile (FMI 2.0 §2.1.8; module doc, # Safety).
        unsafe { store_state(inst, F, FMUstate, |inst| inst.get_fmu_state()) }
    })
}
const _: fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    call(c, F, |inst| {
        if FMUstate.is_null() {
            return null_arg(inst, F, "FMUstate");
        }
        // SAFETY: the state is not freed or overwritten by another call meanwhile (module doc, # Safety).
        match unsafe { state_arg(inst, F, FMUstate) } {
            Ok(s) => inst.set_fmu_state(s),
            Err(st) => st,
        }
    })
}
const _: fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    call(c, F, |inst| {
        if FMUstate.is_null() {
            return null_arg(inst, F, "FMUstate");
        }
        // SAFETY: FMUstate is not NULL (checked) and points to the importer's fmi2FMUstate variable (FMI 2.0
        // §2.1.8; module doc, # Safety).
        let p = unsafe { *FMUstate } as *mut Snapshot;
        if p.is_null() {
            return Status::Ok; // nothing to free (FMI 2.0 §2.1.8)
        }
        // SAFETY: take frees only a live state (others are only looked up); no other call uses it meanwhile
        // (module doc, # Safety), so no reference to it is in use.
        let Some(s) = (unsafe { FMU_STATES.take(p) }) else { return bad_state(inst, F, "*FMUstate") };
        drop(s);
        // SAFETY: as the read above: the importer's variable, valid for writes.
        unsafe { *FMUstate = null_mut() };
        Status::Ok
    })
}
const _: fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, FMUstate: fmi2FMUstate, size: *mut usize) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    call(c, F, |inst| {
        if size.is_null() {
            return null_arg(inst, F, "size");
        }
        // SAFETY: the state is not freed or overwritten by another call meanwhile (module doc, # Safety).
        let s = match unsafe { state_arg(inst, F, FMUstate) } {
            Ok(s) => s,
            Err(st) => return st,
        };
        match inst.serialized_fmu_state_size(s) {
            Ok(n) => {
                // SAFETY: size is not NULL (checked) and points to the importer's size_t (FMI 2.0 §2.1.8; module
                // doc, # Safety).
                unsafe { write_out(size, &[n]) };
                Status::Ok
            }
            Err(st) => st,
        }
    })
}
const _: fmi2SerializedFMUstateSizeTYPE = Some(fmi2SerializedFMUstateSize);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate, serializedState: *mut fmi2Byte, size: usize) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    call(c, F, |inst| {
        // SAFETY: the state is not freed or overwritten by another call meanwhile (module doc, # Safety).
        let s = match unsafe { state_arg(inst, F, FMUstate) } {
            Ok(s) => s,
            Err(st) => return st,
        };
        let out = serializedState as *mut u8;
        if !out_given(out, size) {
            return null_arg(inst, F, "serializedState");
        }
        match inst.serialize_fmu_state(s, size) {
            Ok(bytes) => {
                debug_assert_eq!(bytes.len(), size);
                // SAFETY: bytes.len() = size (serialize_fmu_state checked it); out is not NULL if size > 0 (checked)
                // and valid for writes of size bytes (FMI 2.0 §2.1.8; module doc, # Safety); bytes is ours.
                unsafe { write_out(out, &bytes[..size]) };
                Status::Ok
            }
            Err(st) => st,
        }
    })
}
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    call(c, F, |inst| {
        // SAFETY: serializedState is NULL or points to size initialised bytes (FMI 2.0 §2.1.8; module doc,
        // # Safety).
        let Some(bytes) = (unsafe { slice(serializedState as *const u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        // SAFETY: FMUstate is NULL or points to the importer's fmi2FMUstate variable, and a live *FMUstate is
        // not used by another call meanwhile (FMI 2.0 §2.1.8; module doc, # Safety).
        unsafe { store_state(inst, F, FMUstate, |inst| inst.deserialize_fmu_state(bytes)) }
    })
}
const _: fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    call(c, F, |inst| inst.unsupported(F, "providesDirectionalDerivative = false"))
}
const _: fmi2GetDirectionalDerivativeTYPE = Some(fmi2GetDirectionalDerivative);

// ---------------------------------------------------------------------------------------------------
// Co-simulation functions
// ---------------------------------------------------------------------------------------------------

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    call(c, F, |inst| {
        // SAFETY: vr, order and value are NULL or point to nvr initialised elements (FMI 2.0 §4.2.1; module doc,
        // # Safety).
        let (vr, order, value) = unsafe { (slice(vr, nvr), slice(order, nvr), slice(value, nvr)) };
        let Some(vr) = vr else { return null_arg(inst, F, "vr") };
        let Some(order) = order else { return null_arg(inst, F, "order") };
        let Some(value) = value else { return null_arg(inst, F, "value") };
        inst.set_real_input_derivatives(vr, order, value)
    })
}
const _: fmi2SetRealInputDerivativesTYPE = Some(fmi2SetRealInputDerivatives);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    call(c, F, |inst| inst.unsupported(F, "maxOutputDerivativeOrder = 0"))
}
const _: fmi2GetRealOutputDerivativesTYPE = Some(fmi2GetRealOutputDerivatives);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    call(c, "fmi2DoStep", |inst| inst.do_step(currentCommunicationPoint, communicationStepSize, noSetFMUStatePriorToCurrentPoint != 0))
}
const _: fmi2DoStepTYPE = Some(fmi2DoStep);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    call(c, "fmi2CancelStep", |inst| inst.cancel_step())
}
const _: fmi2CancelStepTYPE = Some(fmi2CancelStep);

/// Defines a status getter: checks `value`, calls `$method`, converts the value with `$conv`.
macro_rules! status_fn {
    ($name:ident, $ty:ident, $cty:ty, $method:ident, $conv:expr) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, s: fmi2StatusKind, value: *mut $cty) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                if value.is_null() {
                    return null_arg(inst, F, "value");
                }
                match inst.$method(StatusKind::from_fmi2(s)) {
                    Ok(v) => {
                        // SAFETY: value is not NULL (checked) and points to the importer's variable (FMI 2.0
                        // §4.2.3; module doc, # Safety).
                        unsafe { write_out(value, &[$conv(v)]) };
                        Status::Ok
                    }
                    Err(st) => st,
                }
            })
        }
        const _: $ty = Some($name);
    };
}

status_fn!(fmi2GetStatus, fmi2GetStatusTYPE, fmi2Status, get_status, |v: Status| v.to_fmi2());
status_fn!(fmi2GetRealStatus, fmi2GetRealStatusTYPE, fmi2Real, get_real_status, |v: f64| v);
status_fn!(fmi2GetIntegerStatus, fmi2GetIntegerStatusTYPE, fmi2Integer, get_integer_status, |v: i32| v);
status_fn!(fmi2GetBooleanStatus, fmi2GetBooleanStatusTYPE, fmi2Boolean, get_boolean_status, |v: bool| v as fmi2Boolean);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, s: fmi2StatusKind, value: *mut fmi2String) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    call(c, F, |inst| {
        if value.is_null() {
            return null_arg(inst, F, "value");
        }
        inst.get_string_status(StatusKind::from_fmi2(s)) // never succeeds: value is never written
    })
}
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
