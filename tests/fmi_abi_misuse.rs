//! Calls the exported `extern "C"` fmi2 functions directly (they are ordinary functions of the rlib):
//! NULL and foreign pointers, fmi2Instantiate rejections, and a whole life cycle of a toy-model instance
//! (built from Rust with `abi::into_component`, since the real factory is not needed for the ABI).
//!
//! The logger used is fmi-sys's C-variadic trampoline `callback_logger_handler` (vsnprintf of the format
//! and varargs): if a message were passed as the format string, the '%s%n' in the names and URIs below
//! would make it read garbage or crash. Message contents are checked with the capture logger.

use fmi_sys::fmi2::*;
use std::ffi::{c_char, CStr};
use std::ptr::{null, null_mut};
use wheelload::fmi::abi::{self, *};
use wheelload::fmi::instance::{Instance, MachineState};
use wheelload::fmi::logging::Logger;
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

fn inst<'a>(c: fmi2Component) -> &'a mut Instance {
    unsafe { abi::instance_mut(c) }.expect("live instance")
}

fn last_msg(c: fmi2Component) -> String {
    inst(c).logger().records().last().map(|r| r.message.clone()).unwrap_or_default()
}

unsafe fn start(c: fmi2Component, stop: Option<f64>) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, stop.is_some() as i32, stop.unwrap_or(0.0)), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
    }
}

unsafe fn outputs(c: fmi2Component) -> [u64; 2] {
    let mut o = [0.0; 2];
    assert_eq!(unsafe { fmi2GetReal(c, [X, V].as_ptr(), 2, o.as_mut_ptr()) }, OK);
    o.map(f64::to_bits)
}

unsafe fn steps(c: fmi2Component, t0: f64, n: usize, h: f64) -> Vec<[u64; 2]> {
    (0..n)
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
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), FATAL);
        assert_eq!(fmi2Reset(c), FATAL);
        fmi2FreeInstance(c); // ignored
    }
    assert!(junk.iter().all(|&w| w == 0));
}

#[test]
fn null_arrays_and_state_pointers() {
    let c = toy(Logger::capture("toy", false));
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
    let c = toy_c();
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
    let c = toy(Logger::capture("toy", false));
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
    let a = toy_c();
    let b = toy_c();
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
