//! Calls the exported `extern "C"` fmi2 functions directly (they are ordinary functions of the rlib):
//! NULL and foreign pointers, fmi2Instantiate rejections, and a whole life cycle of a toy-model instance
//! (built from Rust with `abi::into_component`, since the real factory is not needed for the ABI).
//!
//! The logger used is fmi-sys's C-variadic trampoline `callback_logger_handler` (vsnprintf of the format
//! and varargs): if a message were passed as the format string, the '%s%n' in the names and URIs below
//! would make it read garbage or crash. Message contents are checked with the capture logger.
//!
//! Freed and foreign pointers are passed on purpose: the layer recognises them by looking their address up in its
//! registry of live pointers (`fmi::registry`), never by reading through them, so these calls are well defined.
//! A freed address can become live again when the allocator hands it to a new instance or FMU state; the tests
//! that create instances therefore run one at a time ([`serial`]), so that no other test's new instance takes an
//! address a test probes after freeing it.
#![deny(clippy::undocumented_unsafe_blocks)]

use fmi_sys::fmi2::*;
use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};
use std::sync::{Mutex, MutexGuard, PoisonError};
use wheelload::fmi::abi::{self, *};
use wheelload::fmi::instance::{Instance, MachineState};
use wheelload::fmi::logging::Logger;
use wheelload::fmi::registry::{FMU_STATES, INSTANCES};
use wheelload::fmi::snapshot::Snapshot;
use wheelload::fmi::toy::Oscillator;
use wheelload::fmu::factory::fmi2Instantiate;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERR: fmi2Status = fmi2Status_fmi2Error;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const FATAL: fmi2Status = fmi2Status_fmi2Fatal;

const K: u32 = 0;
const X_MAX: u32 = 2;
const FAIL: u32 = 3;
const F: u32 = 4;
const BRAKE: u32 = 5;
const X: u32 = 6;
const V: u32 = 7;
const SUBSTEPS: u32 = 8;

/// Held by every test that creates instances or FMU states (see the module doc).
fn serial() -> MutexGuard<'static, ()> {
    static SERIAL: Mutex<()> = Mutex::new(());
    SERIAL.lock().unwrap_or_else(PoisonError::into_inner)
}

fn callbacks(logger: fmi2CallbackLogger) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions { logger, allocateMemory: None, freeMemory: None, stepFinished: None, componentEnvironment: 0x1234 as *mut _ }
}

fn c_logger() -> fmi2CallbackLogger {
    Some(fmi_sys::fmi2::logger::callback_logger_handler)
}

fn toy(logger: Logger) -> fmi2Component {
    into_component(Box::new(Instance::new("toy%s%n", Box::new(Oscillator::new()), logger)))
}

fn toy_c() -> fmi2Component {
    toy(Logger::from_callbacks("toy%s%n", callbacks(c_logger()), true))
}

/// The instance behind `c`, for a look at its state; the reference must be dropped before the next call on `c`.
fn inst<'a>(c: fmi2Component) -> &'a mut Instance {
    // SAFETY: the tests use each instance on one thread and keep this reference only within one expression,
    // with no fmi2 call on `c` meanwhile.
    unsafe { abi::instance_mut(c) }.expect("live instance")
}

fn last_msg(c: fmi2Component) -> String {
    inst(c).logger().records().last().map(|r| r.message.clone()).unwrap_or_default()
}

/// SetupExperiment, EnterInitializationMode, ExitInitializationMode.
///
/// # Safety
/// No other thread calls `c` meanwhile (as every helper below).
unsafe fn start(c: fmi2Component, stop: Option<f64>) {
    // SAFETY: scalar arguments only; c is a live instance or not (both are checked by the layer).
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
}

/// The outputs x, v (bits).
///
/// # Safety
/// As [`start`].
unsafe fn outputs(c: fmi2Component) -> [u64; 2] {
    let mut o = [0.0; 2];
    // SAFETY: both arrays have the 2 elements nvr says.
    assert_eq!(unsafe { fmi2GetReal(c, [X, V].as_ptr(), 2, o.as_mut_ptr()) }, OK);
    o.map(f64::to_bits)
}

/// n steps of h from t0 with the input F = cos(t); the outputs after each.
///
/// # Safety
/// As [`start`].
unsafe fn steps(c: fmi2Component, t0: f64, n: usize, h: f64) -> Vec<[u64; 2]> {
    (0..n)
        // SAFETY: one-element arrays with nvr = 1; outputs' arrays are right.
        .map(|k| unsafe {
            let t = t0 + k as f64 * h;
            assert_eq!(fmi2SetReal(c, &F, 1, &t.cos()), OK);
            assert_eq!(fmi2DoStep(c, t, h, 1), OK);
            outputs(c)
        })
        .collect()
}

#[test]
fn version_and_platform() {
    // SAFETY: no arguments; the results are static NUL-terminated strings.
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2GetVersion()).to_str().unwrap(), "2.0");
        assert_eq!(CStr::from_ptr(fmi2GetTypesPlatform()).to_str().unwrap(), "default");
    }
    assert!(COSIMULATION_CAPABILITIES.contains(&("canSerializeFMUstate", "true")));
}

#[test]
fn instantiate_rejections_return_null() {
    let f = callbacks(c_logger());
    let quiet = callbacks(None);
    let good_uri = c"file:///tmp/wheelload%25s%25n/resources";
    let cases: [(*const c_char, fmi2Type, *const c_char, *const c_char, *const fmi2CallbackFunctions); 9] = [
        (c"wl".as_ptr(), fmi2Type_fmi2CoSimulation, c"{guid}".as_ptr(), good_uri.as_ptr(), null()),
        (null(), fmi2Type_fmi2CoSimulation, c"{guid}".as_ptr(), good_uri.as_ptr(), &f),
        (c"  ".as_ptr(), fmi2Type_fmi2CoSimulation, c"{guid}".as_ptr(), good_uri.as_ptr(), &f),
        (c"wl".as_ptr(), fmi2Type_fmi2ModelExchange, c"{guid}".as_ptr(), good_uri.as_ptr(), &f),
        (c"wl".as_ptr(), fmi2Type_fmi2CoSimulation, null(), good_uri.as_ptr(), &f),
        (c"wl".as_ptr(), fmi2Type_fmi2CoSimulation, c"{guid}".as_ptr(), null(), &f),
        (c"wl%s".as_ptr(), fmi2Type_fmi2CoSimulation, c"{guid}".as_ptr(), c"http://x/%s%n".as_ptr(), &f),
        // the factory rejects a wrong GUID (and today, until it exists, everything)
        (c"wl%s%n".as_ptr(), fmi2Type_fmi2CoSimulation, c"not-the-guid%s".as_ptr(), good_uri.as_ptr(), &f),
        (c"wl".as_ptr(), fmi2Type_fmi2CoSimulation, c"not-the-guid".as_ptr(), good_uri.as_ptr(), &quiet),
    ];
    for (k, (name, ty, guid, uri, cb)) in cases.into_iter().enumerate() {
        // SAFETY: every pointer is NULL or a NUL-terminated string / a whole fmi2CallbackFunctions.
        let c = unsafe { fmi2Instantiate(name, ty, guid, uri, cb, 0, 1) };
        assert!(c.is_null(), "case {k}");
    }
}

#[test]
fn null_component_is_an_error_everywhere() {
    let n: fmi2Component = null_mut();
    let mut r = 0.0;
    let mut i = 0;
    let mut s: fmi2FMUstate = null_mut();
    let mut st = OK;
    let mut size = 0usize;
    let mut str_: fmi2String = null();
    // SAFETY: every array argument is NULL with count 0 or a variable of the right type with count 1; the NULL
    // component is checked first.
    unsafe {
        fmi2FreeInstance(n);
        let results = [
            fmi2SetDebugLogging(n, 1, 0, null()),
            fmi2SetupExperiment(n, 0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(n),
            fmi2ExitInitializationMode(n),
            fmi2Terminate(n),
            fmi2Reset(n),
            fmi2GetReal(n, &0, 1, &mut r),
            fmi2GetInteger(n, &0, 1, &mut i),
            fmi2GetBoolean(n, &0, 1, &mut i),
            fmi2GetString(n, null(), 0, null_mut()),
            fmi2SetReal(n, &0, 1, &r),
            fmi2SetInteger(n, &0, 1, &i),
            fmi2SetBoolean(n, &0, 1, &i),
            fmi2SetString(n, null(), 0, null()),
            fmi2GetFMUstate(n, &mut s),
            fmi2SetFMUstate(n, s),
            fmi2FreeFMUstate(n, &mut s),
            fmi2SerializedFMUstateSize(n, s, &mut size),
            fmi2SerializeFMUstate(n, s, null_mut(), 0),
            fmi2DeSerializeFMUstate(n, null(), 0, &mut s),
            fmi2GetDirectionalDerivative(n, null(), 0, null(), 0, null(), null_mut()),
            fmi2SetRealInputDerivatives(n, null(), 0, null(), null()),
            fmi2GetRealOutputDerivatives(n, null(), 0, null(), null_mut()),
            fmi2DoStep(n, 0.0, 0.1, 1),
            fmi2CancelStep(n),
            fmi2GetStatus(n, fmi2StatusKind_fmi2DoStepStatus, &mut st),
            fmi2GetRealStatus(n, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r),
            fmi2GetIntegerStatus(n, fmi2StatusKind_fmi2LastSuccessfulTime, &mut i),
            fmi2GetBooleanStatus(n, fmi2StatusKind_fmi2Terminated, &mut i),
            fmi2GetStringStatus(n, fmi2StatusKind_fmi2PendingStatus, &mut str_),
        ];
        assert!(results.iter().all(|&x| x == ERR), "{results:?}");
    }
}

#[test]
fn foreign_component_is_fatal() {
    let mut junk = Box::new([0u64; 32]);
    let c = junk.as_mut_ptr() as fmi2Component;
    // SAFETY: c is not a live instance, which the layer finds by an address look-up without reading *c.
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), FATAL);
        assert_eq!(fmi2Reset(c), FATAL);
        fmi2FreeInstance(c); // ignored
    }
    assert!(junk.iter().all(|&w| w == 0));
}

#[test]
fn null_arrays_and_state_pointers() {
    let _serial = serial();
    let c = toy(Logger::capture("toy", false));
    // SAFETY: every non-NULL array has the elements its count says; the NULL ones are what is tested, and so is
    // `foreign`, which is not a live FMU state (found by look-up, never read).
    unsafe {
        start(c, None);
        let mut v = [0.0];
        assert_eq!(fmi2GetReal(c, null(), 1, v.as_mut_ptr()), ERR);
        assert!(last_msg(c).contains("fmi2GetReal: vr is NULL"), "{}", last_msg(c));
        assert_eq!(fmi2GetReal(c, &X, 1, null_mut()), ERR);
        assert!(last_msg(c).contains("fmi2GetReal: value is NULL"));
        assert_eq!(fmi2SetReal(c, &F, 1, null()), ERR);
        assert_eq!(fmi2SetInteger(c, null(), 2, null()), ERR);
        assert_eq!(fmi2GetBoolean(c, &BRAKE, 1, null_mut()), ERR);
        assert_eq!(fmi2GetString(c, &0, 1, null_mut()), ERR);
        assert_eq!(fmi2GetReal(c, null(), 0, null_mut()), OK, "nvr = 0 with NULLs is fine");
        assert_eq!(fmi2SetBoolean(c, null(), 0, null()), OK);
        assert_eq!(fmi2GetString(c, null(), 0, null_mut()), OK);
        assert_eq!(fmi2SetString(c, null(), 0, null()), OK);
        assert_eq!(fmi2SetDebugLogging(c, 1, 2, null()), ERR);
        let cats = [c"logEvents".as_ptr(), null()];
        assert_eq!(fmi2SetDebugLogging(c, 1, 2, cats.as_ptr()), ERR);
        assert!(last_msg(c).contains("categories[1] is NULL"));
        let cats = [c"logEvents".as_ptr(), c"logStatusWarning".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, 1, 2, cats.as_ptr()), OK);
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, [c"bogus".as_ptr()].as_ptr()), ERR);

        assert_eq!(fmi2GetFMUstate(c, null_mut()), ERR);
        assert_eq!(fmi2SetFMUstate(c, null_mut()), ERR);
        assert_eq!(fmi2FreeFMUstate(c, null_mut()), ERR);
        let mut none: fmi2FMUstate = null_mut();
        assert_eq!(fmi2FreeFMUstate(c, &mut none), OK, "*FMUstate = NULL is ignored");
        let mut junk = Box::new([0u64; 16]);
        let mut foreign = junk.as_mut_ptr() as fmi2FMUstate;
        assert_eq!(fmi2SetFMUstate(c, foreign), ERR);
        assert!(last_msg(c).contains("not a live FMU state"));
        assert_eq!(fmi2GetFMUstate(c, &mut foreign), ERR, "non-NULL *FMUstate must be a state");
        assert_eq!(fmi2FreeFMUstate(c, &mut foreign), ERR);
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, null_mut(), &mut size), ERR);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(c, s, null_mut()), ERR);
        assert_eq!(fmi2SerializeFMUstate(c, s, null_mut(), 10), ERR);
        assert_eq!(fmi2DeSerializeFMUstate(c, null(), 10, &mut s), ERR);
        assert_eq!(fmi2DeSerializeFMUstate(c, [0i8; 4].as_ptr(), 4, null_mut()), ERR);
        let mut r = 0.0;
        assert_eq!(fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, null_mut()), ERR);
        assert_eq!(fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null());
        assert_eq!(inst(c).state(), MachineState::Stepping, "misuse leaves the state");
        fmi2FreeInstance(c);
    }
}

#[test]
fn life_cycle_discard_and_unsupported_through_the_c_logger() {
    let _serial = serial();
    let c = toy_c();
    // SAFETY: c is live until freed at the end; arrays are one-element variables or NULL with count 0.
    unsafe {
        assert_eq!(fmi2SetReal(c, &X_MAX, 1, &0.5), OK);
        start(c, Some(1.0));
        assert_eq!(fmi2SetReal(c, &K, 1, &1.0), ERR, "fixed parameter while stepping (logged via C)");
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), OK);
        assert_eq!(fmi2DoStep(c, 0.2, 0.1, 1), ERR, "wrong communication point");
        assert_eq!(fmi2DoStep(c, 0.1, 1.0, 1), ERR, "past stopTime");
        assert_eq!(fmi2SetReal(c, &F, 1, &1e4), OK);
        assert_eq!(fmi2DoStep(c, 0.1, 0.1, 1), DISCARD);
        let (mut term, mut last, mut st) = (0, 0.0, OK);
        assert_eq!(fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut term), OK);
        assert_eq!(term, fmi2True as i32);
        assert_eq!(fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last), OK);
        assert_eq!(last, 0.1);
        assert_eq!(fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut st), ERR);
        let mut s: fmi2String = null();
        assert_eq!(fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut s), ERR);
        let mut i = 0;
        assert_eq!(fmi2GetIntegerStatus(c, 99, &mut i), ERR);
        assert_eq!(fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()), ERR);
        assert_eq!(fmi2SetRealInputDerivatives(c, null(), 0, null(), null()), ERR);
        assert_eq!(fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()), ERR);
        assert_eq!(fmi2CancelStep(c), ERR);
        assert_eq!(fmi2Terminate(c), OK);
        assert_eq!(fmi2Reset(c), OK);
        start(c, None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), OK);
        assert_eq!(fmi2Terminate(c), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn panic_in_the_model_is_caught() {
    let _serial = serial();
    let c = toy(Logger::capture("toy", false));
    // SAFETY: c is live until freed at the end; one-element arrays.
    unsafe {
        let two = 2;
        assert_eq!(fmi2SetInteger(c, &FAIL, 1, &two), OK);
        start(c, None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), ERR);
        assert_eq!(inst(c).state(), MachineState::Error);
        assert!(last_msg(c).contains("fmi2DoStep: internal error (panic: toy model panics on purpose"), "{}", last_msg(c));
        assert_eq!(fmi2Reset(c), OK, "reset recovers");
        start(c, None);
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), OK);
        fmi2FreeInstance(c);
    }
}

#[test]
fn state_reuse_and_serialization_across_instances() {
    let _serial = serial();
    let a = toy_c();
    let b = toy_c();
    // SAFETY: a, b and the states are live until freed at the end; buffers have the sizes passed.
    unsafe {
        start(a, None);
        let one = 1;
        assert_eq!(fmi2SetBoolean(a, &BRAKE, 1, &one), OK);
        steps(a, 0.0, 12, 0.01);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(a, &mut s), OK);
        let first = s;
        steps(a, 0.12, 3, 0.01);
        assert_eq!(fmi2GetFMUstate(a, &mut s), OK, "reuse");
        assert_eq!(s, first, "the same allocation is overwritten");
        let t0 = 0.15;

        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(a, s, &mut size), OK);
        let mut buf = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(a, s, buf.as_mut_ptr(), size - 1), ERR, "wrong size");
        assert_eq!(fmi2SerializeFMUstate(a, s, buf.as_mut_ptr(), size), OK);
        let expected = steps(a, t0, 25, 0.01);

        // into a fresh instance (still Instantiated)
        let mut sb: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(b, buf.as_ptr(), size - 1, &mut sb), ERR);
        assert!(sb.is_null());
        assert_eq!(fmi2DeSerializeFMUstate(b, buf.as_ptr(), size, &mut sb), OK);
        assert!(!sb.is_null());
        let mut bad = buf.clone();
        bad[0] = b'X' as fmi2Byte;
        assert_eq!(fmi2DeSerializeFMUstate(b, bad.as_ptr(), size, &mut sb), ERR);
        assert_eq!(fmi2SetFMUstate(b, sb), OK);
        assert_eq!(steps(b, t0, 25, 0.01), expected, "bit-identical continuation");

        // deserialize into the existing allocation, then roll a back
        let keep = sb;
        assert_eq!(fmi2DeSerializeFMUstate(b, buf.as_ptr(), size, &mut sb), OK);
        assert_eq!(sb, keep);
        assert_eq!(fmi2SetFMUstate(a, sb), OK, "a state works in any instance of the model");
        assert_eq!(steps(a, t0, 25, 0.01), expected);

        assert_eq!(fmi2FreeFMUstate(a, &mut s), OK);
        assert_eq!(fmi2FreeFMUstate(b, &mut sb), OK);
        assert!(s.is_null() && sb.is_null());
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
}

/// Calls every function but fmi2Instantiate/fmi2FreeInstance on `c` with well-formed other arguments (valid
/// arrays and variables, `state` as the FMU state) and returns the statuses.
///
/// # Safety
/// `state` is NULL or not used by another thread meanwhile; `c` as [`start`].
unsafe fn call_everything(c: fmi2Component, state: fmi2FMUstate) -> Vec<fmi2Status> {
    let (mut r, mut i, mut st, mut size) = (0.0, 0, OK, 0usize);
    let mut s = state;
    let mut buf = [0 as fmi2Byte; 8];
    let mut str_: fmi2String = null();
    let cats = [c"logEvents".as_ptr()];
    // SAFETY: every array has the elements its count says, every out pointer is a variable of its type.
    unsafe {
        vec![
            fmi2SetDebugLogging(c, 1, 1, cats.as_ptr()),
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2EnterInitializationMode(c),
            fmi2ExitInitializationMode(c),
            fmi2Terminate(c),
            fmi2Reset(c),
            fmi2GetReal(c, &X, 1, &mut r),
            fmi2GetInteger(c, &SUBSTEPS, 1, &mut i),
            fmi2GetBoolean(c, &BRAKE, 1, &mut i),
            fmi2GetString(c, null(), 0, null_mut()),
            fmi2SetReal(c, &F, 1, &r),
            fmi2SetInteger(c, &FAIL, 1, &0),
            fmi2SetBoolean(c, &BRAKE, 1, &0),
            fmi2SetString(c, null(), 0, null()),
            fmi2GetFMUstate(c, &mut s),
            fmi2SetFMUstate(c, s),
            fmi2SerializedFMUstateSize(c, s, &mut size),
            fmi2SerializeFMUstate(c, s, buf.as_mut_ptr(), buf.len()),
            fmi2DeSerializeFMUstate(c, buf.as_ptr(), buf.len(), &mut s),
            fmi2FreeFMUstate(c, &mut s),
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            fmi2SetRealInputDerivatives(c, null(), 0, null(), null()),
            fmi2GetRealOutputDerivatives(c, null(), 0, null(), null_mut()),
            fmi2DoStep(c, 0.0, 0.1, 1),
            fmi2CancelStep(c),
            fmi2GetStatus(c, fmi2StatusKind_fmi2DoStepStatus, &mut st),
            fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut r),
            fmi2GetIntegerStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut i),
            fmi2GetBooleanStatus(c, fmi2StatusKind_fmi2Terminated, &mut i),
            fmi2GetStringStatus(c, fmi2StatusKind_fmi2PendingStatus, &mut str_),
        ]
    }
}

#[test]
fn use_after_free_of_an_instance_is_fatal_and_a_second_free_does_nothing() {
    let _serial = serial();
    let live_before = INSTANCES.len();
    let c = toy(Logger::capture("toy", false));
    let d = toy(Logger::capture("other", false));
    assert_eq!(INSTANCES.len(), live_before + 2);
    // SAFETY: c and d are used on this thread only; after its free, c is only passed as a pointer value, which
    // the layer looks up (no other test creates instances meanwhile, so its address is not live again).
    unsafe {
        start(c, None);
        steps(c, 0.0, 3, 0.01);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        fmi2FreeInstance(c);
        assert_eq!(INSTANCES.len(), live_before + 1);
        assert!(!Instance::is_live(c as *const Instance));
        let results = call_everything(c, s);
        assert!(results.iter().all(|&x| x == FATAL), "{results:?}");
        fmi2FreeInstance(c); // a second free does nothing
        fmi2FreeInstance(c);
        assert_eq!(INSTANCES.len(), live_before + 1);
        // The FMU state outlives the instance it was taken from and still works in another one.
        assert_eq!(fmi2SetFMUstate(d, s), OK);
        let mut last = 0.0;
        assert_eq!(fmi2GetRealStatus(d, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last), OK);
        assert!((last - 0.03).abs() < 1e-12, "{last}");
        assert_eq!(fmi2FreeFMUstate(d, &mut s), OK);
        fmi2FreeInstance(d);
    }
    assert_eq!(INSTANCES.len(), live_before);
}

#[test]
fn use_after_free_of_an_fmu_state_is_an_error() {
    let _serial = serial();
    let live_before = FMU_STATES.len();
    let c = toy(Logger::capture("toy", false));
    // SAFETY: c is used on this thread only; after its free, `stale` is only passed as a pointer value, which the
    // layer looks up (no FMU state is created between the free and the probes, and no other test creates any).
    unsafe {
        start(c, None);
        steps(c, 0.0, 2, 0.01);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        assert!(Snapshot::is_live(s as *const Snapshot));
        let mut size = 0;
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK);
        let mut bytes = vec![0 as fmi2Byte; size];
        assert_eq!(fmi2SerializeFMUstate(c, s, bytes.as_mut_ptr(), size), OK);
        let stale = s;
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        assert!(s.is_null());
        assert!(!Snapshot::is_live(stale as *const Snapshot));
        assert_eq!(FMU_STATES.len(), live_before);

        assert_eq!(fmi2SetFMUstate(c, stale), ERR);
        assert!(last_msg(c).contains("fmi2SetFMUstate: FMUstate is not a live FMU state"), "{}", last_msg(c));
        assert_eq!(fmi2SerializedFMUstateSize(c, stale, &mut size), ERR);
        assert_eq!(fmi2SerializeFMUstate(c, stale, bytes.as_mut_ptr(), size), ERR);
        let mut again = stale;
        assert_eq!(fmi2FreeFMUstate(c, &mut again), ERR, "a second free is refused");
        assert!(last_msg(c).contains("fmi2FreeFMUstate: *FMUstate is not a live FMU state"), "{}", last_msg(c));
        assert_eq!(again, stale, "and leaves the importer's variable alone");
        assert_eq!(fmi2GetFMUstate(c, &mut again), ERR, "a freed state is not reused");
        assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut again), ERR);
        assert_eq!(again, stale);
        assert_eq!(FMU_STATES.len(), live_before, "nothing was created by the refused calls");

        assert_eq!(inst(c).state(), MachineState::Stepping, "the misuse left the instance alone");
        steps(c, 0.02, 2, 0.01);
        let mut fresh: fmi2FMUstate = null_mut();
        assert_eq!(fmi2DeSerializeFMUstate(c, bytes.as_ptr(), size, &mut fresh), OK);
        assert_eq!(fmi2SetFMUstate(c, fresh), OK);
        assert_eq!(fmi2FreeFMUstate(c, &mut fresh), OK);
        fmi2FreeInstance(c);
    }
    assert_eq!(FMU_STATES.len(), live_before);
}

#[test]
fn foreign_pointers_are_fatal_as_components_and_errors_as_fmu_states() {
    let _serial = serial();
    let c = toy(Logger::capture("toy", false));
    let mut other_rust_object = Box::new(String::from("not an instance"));
    let mut on_stack = [0x5555_5555_5555_5555u64; 16];
    // SAFETY: c is live and used on this thread only; every other pointer is passed as a value that the layer
    // looks up in its registry without reading through it (the assertions check the memory is untouched).
    unsafe {
        start(c, None);
        let mut s: fmi2FMUstate = null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut s), OK);
        let foreign: [fmi2Component; 5] = [
            &mut *other_rust_object as *mut String as fmi2Component,
            on_stack.as_mut_ptr() as fmi2Component,
            (c as *mut u8).wrapping_add(1) as fmi2Component, // misaligned, inside a live instance
            (c as *mut u8).wrapping_add(8) as fmi2Component, // inside a live instance
            s,                                               // a live FMU state is not an instance
        ];
        for (k, &f) in foreign.iter().enumerate() {
            let results = call_everything(f, null_mut());
            assert!(results.iter().all(|&x| x == FATAL), "case {k}: {results:?}");
            fmi2FreeInstance(f); // ignored
        }
        assert_eq!(*other_rust_object, "not an instance");
        assert!(on_stack.iter().all(|&w| w == 0x5555_5555_5555_5555));

        let not_states: [fmi2FMUstate; 4] = [
            &mut *other_rust_object as *mut String as fmi2FMUstate,
            on_stack.as_mut_ptr() as fmi2FMUstate,
            c, // a live instance is not an FMU state
            (s as *mut u8).wrapping_add(1) as fmi2FMUstate,
        ];
        for (k, &p) in not_states.iter().enumerate() {
            let mut size = 0;
            let mut buf = [0 as fmi2Byte; 8];
            assert_eq!(fmi2SetFMUstate(c, p), ERR, "case {k}");
            assert!(last_msg(c).contains("not a live FMU state"), "case {k}: {}", last_msg(c));
            assert_eq!(fmi2SerializedFMUstateSize(c, p, &mut size), ERR, "case {k}");
            assert_eq!(fmi2SerializeFMUstate(c, p, buf.as_mut_ptr(), buf.len()), ERR, "case {k}");
            let mut v = p;
            assert_eq!(fmi2GetFMUstate(c, &mut v), ERR, "case {k}");
            assert_eq!(fmi2FreeFMUstate(c, &mut v), ERR, "case {k}");
            assert_eq!(v, p, "case {k}");
        }
        assert_eq!(*other_rust_object, "not an instance");
        assert!(on_stack.iter().all(|&w| w == 0x5555_5555_5555_5555));
        assert!(Instance::is_live(c as *const Instance), "c survived being passed as an FMU state");
        assert_eq!(inst(c).state(), MachineState::Stepping);
        steps(c, 0.0, 2, 0.01);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
        fmi2FreeInstance(c);
    }
}

/// A small deterministic generator for the orders below.
struct Lcg(u64);
impl Lcg {
    fn below(&mut self, n: usize) -> usize {
        self.0 = self.0.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((self.0 >> 33) % n as u64) as usize
    }
}

#[test]
fn instances_created_and_freed_in_any_order_on_several_threads() {
    const THREADS: usize = 4;
    const CREATED: usize = 12;
    const H: f64 = 0.01;
    let _serial = serial();
    let (instances_before, states_before) = (INSTANCES.len(), FMU_STATES.len());

    // Round 1: every thread creates instances while stepping the live ones and freeing some at random; it keeps
    // an FMU state of its first instance. Pointers cross threads as addresses (usize).
    type Kept = (Vec<(usize, usize)>, Vec<usize>, usize); // (instance, steps taken), freed, FMU state
    let round1: Vec<Kept> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                scope.spawn(move || {
                    let mut rng = Lcg(t as u64 + 1);
                    let (mut live, mut freed): (Vec<(usize, usize)>, Vec<usize>) = (Vec::new(), Vec::new());
                    let mut state: fmi2FMUstate = null_mut();
                    for k in 0..CREATED {
                        let c = toy(Logger::null("t"));
                        // SAFETY: every instance of this round is used by the thread that created it only.
                        unsafe {
                            start(c, None);
                            if k == 0 {
                                assert_eq!(fmi2GetFMUstate(c, &mut state), OK);
                            }
                        }
                        live.push((c as usize, 0));
                        for (a, n) in live.iter_mut() {
                            // SAFETY: as above.
                            unsafe { steps(*a as fmi2Component, *n as f64 * H, 1, H) };
                            *n += 1;
                        }
                        if k % 3 == 2 {
                            let (a, _) = live.swap_remove(rng.below(live.len()));
                            // SAFETY: as above; a is not used after this.
                            unsafe { fmi2FreeInstance(a as fmi2Component) };
                            freed.push(a);
                        }
                    }
                    (live, freed, state as usize)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("round 1 thread")).collect()
    });
    assert_eq!(INSTANCES.len(), instances_before + THREADS * (CREATED - CREATED / 3));
    assert_eq!(FMU_STATES.len(), states_before + THREADS);

    // Round 2: the surviving instances and the FMU states, shuffled, are checked, stepped and freed by other
    // threads than the ones that created them; each is freed twice (the second free does nothing). No instance
    // or state is created in this round, so no freed address becomes live again meanwhile.
    let mut work: Vec<(usize, usize)> = round1.iter().flat_map(|r| r.0.iter().copied()).collect();
    let mut states: Vec<usize> = round1.iter().map(|r| r.2).collect();
    let mut rng = Lcg(99);
    for i in (1..work.len()).rev() {
        work.swap(i, rng.below(i + 1));
    }
    states.rotate_left(1);
    let freed2: Vec<Vec<usize>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..THREADS)
            .map(|t| {
                let mine: Vec<(usize, usize)> = work.iter().copied().skip(t).step_by(THREADS).collect();
                let state = states[t];
                scope.spawn(move || {
                    let mut freed = Vec::new();
                    for (i, &(a, n)) in mine.iter().enumerate() {
                        let c = a as fmi2Component;
                        // SAFETY: in this round each instance and each state is used by one thread only.
                        unsafe {
                            let mut last = 0.0;
                            assert_eq!(fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last), OK);
                            assert!((last - n as f64 * H).abs() < 1e-9, "{last} after {n} steps");
                            steps(c, last, 1, H);
                            if i == 0 {
                                let mut s = state as fmi2FMUstate;
                                let mut size = 0;
                                assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut size), OK, "a state of another thread's instance");
                                assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
                                assert!(s.is_null());
                                let mut again = state as fmi2FMUstate;
                                assert_eq!(fmi2FreeFMUstate(c, &mut again), ERR);
                            }
                            fmi2FreeInstance(c);
                            fmi2FreeInstance(c);
                        }
                        freed.push(a);
                    }
                    freed
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("round 2 thread")).collect()
    });
    assert_eq!(INSTANCES.len(), instances_before);
    assert_eq!(FMU_STATES.len(), states_before);

    // Every instance ever freed is now a dead pointer: fmi2Fatal, and freeing it again does nothing.
    let all_freed: Vec<usize> = round1.iter().flat_map(|r| r.1.iter().copied()).chain(freed2.into_iter().flatten()).collect();
    assert_eq!(all_freed.len(), THREADS * CREATED);
    for a in all_freed {
        // SAFETY: a is not live (the registry holds none of this test's instances any more, and no other test
        // creates instances meanwhile); the layer only looks it up.
        unsafe {
            assert_eq!(fmi2DoStep(a as fmi2Component, 0.0, H, 1), FATAL);
            fmi2FreeInstance(a as fmi2Component);
        }
    }
    assert_eq!(INSTANCES.len(), instances_before);
}
