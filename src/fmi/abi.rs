//! The C ABI: all 34 FMI 2.0 common + co-simulation functions (FMI 2.0 §2.1 "Common API", §4.2 "Co-Simulation
//! API"), exported unprefixed from the cdylib, on the C types of `fmi_sys::fmi2`, each signature checked
//! at compile time against the header's `fmi2XxxTYPE`.
//!
//! The fmi2Component is a `Box<Instance>` raw pointer (no global state; instances are independent), an
//! fmi2FMUstate a `Box<Snapshot>`. Each function only checks pointers, builds slices and calls the
//! [`Instance`] method of the same name, inside `catch_unwind`:
//! - NULL component → fmi2Error (nothing can be logged); a non-NULL pointer that is not a live instance
//!   (freed, foreign) → fmi2Fatal. fmi2FreeInstance(NULL) and of a dead instance do nothing.
//! - NULL where the standard forbids it (vr/value arrays with nvr > 0, categories, state pointers, size
//!   pointers, status value pointers) → fmi2Error with a logged message.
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
//! Every function requires what FMI 2.0 requires of its arguments: pointers are NULL or valid for the
//! given counts, an fmi2Component/fmi2FMUstate comes from this FMU and is not used after being freed, and
//! one instance is not called from two threads at once.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::instance::{Instance, StatusKind};
use super::logging::Logger;
use super::model::CoSimModel;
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

/// Hands an instance to C (what fmi2Instantiate returns). Free it with fmi2FreeInstance.
pub fn into_component(instance: Box<Instance>) -> fmi2Component {
    Box::into_raw(instance) as fmi2Component
}

/// The live instance behind `c`, if any.
///
/// # Safety
/// `c` must be NULL or point to at least 8 readable bytes; if it is a live instance, no other reference to
/// it may exist while the result is used.
pub unsafe fn instance_mut<'a>(c: fmi2Component) -> Option<&'a mut Instance> {
    let p = c as *mut Instance;
    if unsafe { Instance::is_live(p) } {
        Some(unsafe { &mut *p })
    } else {
        None
    }
}

fn panic_text(p: &(dyn Any + Send)) -> String {
    p.downcast_ref::<&str>().map(|s| s.to_string()).or_else(|| p.downcast_ref::<String>().cloned()).unwrap_or_else(|| "unknown payload".into())
}

/// Runs `body` on the instance behind `c` (the common frame of every function but fmi2Instantiate and
/// fmi2FreeInstance).
fn call(c: fmi2Component, f: &'static str, body: impl FnOnce(&mut Instance) -> Status) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    let Some(inst) = (unsafe { instance_mut(c) }) else {
        return fmi2Status_fmi2Fatal;
    };
    match catch_unwind(AssertUnwindSafe(|| body(inst))) {
        Ok(s) => s.to_fmi2(),
        Err(p) => {
            let what = panic_text(&*p);
            let inst = unsafe { &mut *(c as *mut Instance) };
            catch_unwind(AssertUnwindSafe(|| inst.on_panic(f, &what))).unwrap_or(Status::Fatal).to_fmi2()
        }
    }
}

/// `p[..n]`, or None if `p` is NULL with n > 0 (or n is absurdly large). n = 0 gives an empty slice.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || n > isize::MAX as usize / size_of::<T>().max(1) {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

fn null_arg(inst: &mut Instance, f: &str, arg: &str) -> Status {
    inst.misuse(&format!("{f}: {arg} is NULL"))
}

/// The live snapshot behind an fmi2FMUstate.
unsafe fn snapshot_mut<'a>(p: fmi2FMUstate) -> Option<&'a mut Snapshot> {
    let p = p as *mut Snapshot;
    if unsafe { Snapshot::is_live(p) } {
        Some(unsafe { &mut *p })
    } else {
        None
    }
}

fn bad_state(inst: &mut Instance, f: &str, arg: &str) -> Status {
    inst.misuse(&format!("{f}: {arg} is not a live FMU state of this FMU (freed, or never created by it)"))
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
    fmi2Version.as_ptr() as *const c_char
}
const _: fmi2GetVersionTYPE = Some(fmi2GetVersion);

unsafe fn opt_str(p: fmi2String) -> Option<String> {
    (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// Builds the model of an FMU instance from its resource directory, after checking the GUID the importer passed.
pub type ModelFactory = fn(resources: &Path, guid: &str) -> Result<Box<dyn CoSimModel>, String>;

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
    let functions = unsafe { *functions }; // by value: the importer may free its struct
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = unsafe { opt_str(instanceName) };
        let mut logger = Logger::from_callbacks(name.as_deref().unwrap_or(""), functions, loggingOn != 0);
        let guid = unsafe { opt_str(fmuGUID) };
        let location = unsafe { opt_str(fmuResourceLocation) };
        let checked = (|| {
            let name = name.filter(|n| !n.trim().is_empty()).ok_or("instanceName is NULL or blank")?;
            if fmuType != fmi2Type_fmi2CoSimulation {
                return Err(format!("fmuType = {fmuType}: this FMU supports only fmi2CoSimulation (1)"));
            }
            let guid = guid.ok_or("fmuGUID is NULL")?;
            let location = location.ok_or("fmuResourceLocation is NULL")?;
            let path = uri::resource_path(&location)?;
            let model = factory(&path, &guid)?;
            Ok((name, model, location))
        })();
        match checked {
            Ok((name, model, location)) => {
                let mut inst = Box::new(Instance::new(&name, model, logger));
                inst.log_event(&format!("fmi2Instantiate: instantiated, resources at '{location}'"));
                into_component(inst)
            }
            Err(e) => {
                logger.error(&format!("fmi2Instantiate: {e}"));
                null_mut()
            }
        }
    }));
    result.unwrap_or_else(|p| {
        let name = unsafe { opt_str(instanceName) }.unwrap_or_default();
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
    let Some(inst) = (unsafe { instance_mut(c) }) else { return };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        inst.kill();
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    }));
}
const _: fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, loggingOn: fmi2Boolean, nCategories: usize, categories: *const fmi2String) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    call(c, F, |inst| {
        let Some(ptrs) = (unsafe { slice(categories, nCategories) }) else { return null_arg(inst, F, "categories") };
        let mut names = Vec::with_capacity(ptrs.len());
        for (i, &p) in ptrs.iter().enumerate() {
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
macro_rules! values_fn {
    ($name:ident, $ty:ident, get, $cty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *mut $cty) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
                let Some(value) = (unsafe { slice_mut(value, nvr) }) else { return null_arg(inst, F, "value") };
                inst.$method(vr, value)
            })
        }
        const _: $ty = Some($name);
    };
    ($name:ident, $ty:ident, set, $cty:ty, $method:ident) => {
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const $cty) -> fmi2Status {
            const F: &str = stringify!($name);
            call(c, F, |inst| {
                let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
                let Some(value) = (unsafe { slice(value, nvr) }) else { return null_arg(inst, F, "value") };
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
        let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
        if nvr > 0 && value.is_null() {
            return null_arg(inst, F, "value");
        }
        inst.get_string(vr)
    })
}
const _: fmi2GetStringTYPE = Some(fmi2GetString);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: *const fmi2String) -> fmi2Status {
    const F: &str = "fmi2SetString";
    call(c, F, |inst| {
        let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
        if nvr > 0 && value.is_null() {
            return null_arg(inst, F, "value");
        }
        inst.set_string(vr)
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
        if FMUstate.is_null() {
            return null_arg(inst, F, "FMUstate");
        }
        let existing = unsafe { *FMUstate };
        let reuse = if existing.is_null() {
            None
        } else {
            match unsafe { snapshot_mut(existing) } {
                Some(s) => Some(s),
                None => return bad_state(inst, F, "*FMUstate"),
            }
        };
        match inst.get_fmu_state() {
            Ok(snap) => {
                match reuse {
                    Some(old) => *old = snap,
                    None => unsafe { *FMUstate = Box::into_raw(Box::new(snap)) as fmi2FMUstate },
                }
                Status::Ok
            }
            Err(s) => s,
        }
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
        match unsafe { snapshot_mut(FMUstate) } {
            Some(s) => inst.set_fmu_state(s),
            None => bad_state(inst, F, "FMUstate"),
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
        let p = unsafe { *FMUstate };
        if p.is_null() {
            return Status::Ok; // nothing to free (FMI 2.0 §2.1.8)
        }
        let Some(s) = (unsafe { snapshot_mut(p) }) else { return bad_state(inst, F, "*FMUstate") };
        s.kill();
        drop(unsafe { Box::from_raw(p as *mut Snapshot) });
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
        let Some(s) = (unsafe { snapshot_mut(FMUstate) }) else { return bad_state(inst, F, "FMUstate") };
        match inst.serialized_fmu_state_size(s) {
            Ok(n) => {
                unsafe { *size = n };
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
        let Some(s) = (unsafe { snapshot_mut(FMUstate) }) else { return bad_state(inst, F, "FMUstate") };
        let Some(out) = (unsafe { slice_mut(serializedState as *mut u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        inst.serialize_fmu_state(s, out)
    })
}
const _: fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, serializedState: *const fmi2Byte, size: usize, FMUstate: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    call(c, F, |inst| {
        if FMUstate.is_null() {
            return null_arg(inst, F, "FMUstate");
        }
        let Some(bytes) = (unsafe { slice(serializedState as *const u8, size) }) else {
            return null_arg(inst, F, "serializedState");
        };
        let existing = unsafe { *FMUstate };
        let reuse = if existing.is_null() {
            None
        } else {
            match unsafe { snapshot_mut(existing) } {
                Some(s) => Some(s),
                None => return bad_state(inst, F, "*FMUstate"),
            }
        };
        match inst.deserialize_fmu_state(bytes) {
            Ok(snap) => {
                match reuse {
                    Some(old) => *old = snap,
                    None => unsafe { *FMUstate = Box::into_raw(Box::new(snap)) as fmi2FMUstate },
                }
                Status::Ok
            }
            Err(s) => s,
        }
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
        let Some(vr) = (unsafe { slice(vr, nvr) }) else { return null_arg(inst, F, "vr") };
        let Some(order) = (unsafe { slice(order, nvr) }) else { return null_arg(inst, F, "order") };
        let Some(value) = (unsafe { slice(value, nvr) }) else { return null_arg(inst, F, "value") };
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
                        unsafe { *value = $conv(v) };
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
        inst.get_string_status(StatusKind::from_fmi2(s))
    })
}
const _: fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);
