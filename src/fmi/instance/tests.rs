//! Unit tests of the instance state machine with the toy oscillator (`crate::fmi::toy`).

use super::*;
use crate::fmi::toy::Oscillator;

const K: u32 = 0;
const C: u32 = 1;
const X_MAX: u32 = 2;
const FAIL: u32 = 3;
const F: u32 = 4;
const BRAKE: u32 = 5;
const X: u32 = 6;
const V: u32 = 7;
const SUBSTEPS: u32 = 8;

fn new() -> Instance {
    Instance::new("toy", Box::new(Oscillator::new()), Logger::capture("toy", false))
}

/// Instantiated → SetupExperiment(0, stop) → init → stepping.
fn running(stop: Option<f64>) -> Instance {
    let mut i = new();
    assert_eq!(i.setup_experiment(None, 0.0, stop), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.state(), S::Stepping);
    i
}

fn last_msg(i: &Instance) -> String {
    i.logger().records().last().map(|r| r.message.clone()).unwrap_or_default()
}

fn outputs(i: &mut Instance) -> [u64; 2] {
    let mut o = [0.0; 2];
    assert_eq!(i.get_real(&[X, V], &mut o), Status::Ok);
    [o[0].to_bits(), o[1].to_bits()]
}

/// Steps of h from the instance time, with the input F = sin(t); returns the output bits.
fn run(i: &mut Instance, n: usize, h: f64) -> Vec<[u64; 2]> {
    (0..n)
        .map(|_| {
            let t = i.time();
            assert_eq!(i.set_real(&[F], &[t.sin()]), Status::Ok);
            assert_eq!(i.do_step(t, h, true), Status::Ok, "{}", last_msg(i));
            outputs(i)
        })
        .collect()
}

#[test]
fn normal_life_cycle() {
    let mut i = new();
    assert_eq!(i.state(), S::Instantiated);
    assert_eq!(i.set_real(&[K], &[400.0]), Status::Ok);
    assert_eq!(i.setup_experiment(Some(1e-6), 0.5, Some(2.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[F], &[1.0]), Status::Ok);
    assert_eq!(i.set_boolean(&[BRAKE], &[1]), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.time(), 0.5);
    assert_eq!(i.do_step(0.5, 0.01, true), Status::Ok);
    let mut n = [0];
    assert_eq!(i.get_integer(&[SUBSTEPS], &mut n), Status::Ok);
    assert_eq!(n, [10]);
    let mut b = [7];
    assert_eq!(i.get_boolean(&[BRAKE], &mut b), Status::Ok);
    assert_eq!(b, [1]);
    let mut k = [0.0];
    assert_eq!(i.get_real(&[K], &mut k), Status::Ok);
    assert_eq!(k, [400.0]);
    assert!((i.time() - 0.51).abs() < 1e-15);
    assert_eq!(i.terminate(), Status::Ok);
    assert_eq!(i.state(), S::Terminated);
    assert_eq!(i.do_step(0.51, 0.01, true), Status::Error);
    assert_eq!(i.set_real(&[F], &[0.0]), Status::Error);
    assert_eq!(i.get_real(&[X], &mut k), Status::Ok, "getters allowed after terminate");
}

#[test]
fn setup_experiment_only_when_instantiated() {
    let mut i = new();
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.setup_experiment(None, 1.0, None), Status::Ok, "repeatable before init");
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Error);
    assert!(last_msg(&i).contains("fmi2SetupExperiment: illegal call sequence"), "{}", last_msg(&i));
    assert_eq!(i.state(), S::InitializationMode, "misuse leaves the state");
    assert_eq!(i.enter_initialization_mode(), Status::Error);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.time(), 1.0);
    assert_eq!(i.exit_initialization_mode(), Status::Error);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.state(), S::Instantiated);
    assert_eq!(i.setup_experiment(None, 0.0, Some(1.0)), Status::Ok, "allowed again after reset");
    let mut j = new();
    assert_eq!(j.setup_experiment(None, 1.0, Some(0.5)), Status::Error);
    assert_eq!(j.setup_experiment(None, f64::NAN, None), Status::Error);
    assert_eq!(j.setup_experiment(None, 0.0, Some(f64::INFINITY)), Status::Error);
}

#[test]
fn enter_initialization_without_setup_experiment_starts_at_zero() {
    let mut i = new();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1, true), Status::Ok);
    assert_eq!(i.do_step(0.1, 20.0, true), Status::Ok, "no stop time: any step");
}

#[test]
fn parameter_and_input_rules() {
    let mut i = new();
    // Instantiated: parameters and inputs
    assert_eq!(i.set_real(&[K, C, F], &[50.0, 1.0, 0.5]), Status::Ok);
    assert_eq!(i.set_integer(&[FAIL], &[0]), Status::Ok);
    assert_eq!(i.set_real(&[X], &[1.0]), Status::Error);
    assert!(last_msg(&i).contains("value reference 6 ('x') cannot be set: it is an output"), "{}", last_msg(&i));
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[K, C, F], &[60.0, 1.0, 0.5]), Status::Ok, "init mode: all but outputs");
    assert_eq!(i.set_real(&[V], &[1.0]), Status::Error);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    // stepping: fixed parameters are frozen, tunable ones and inputs are not
    assert_eq!(i.set_real(&[K], &[70.0]), Status::Error);
    assert!(last_msg(&i).contains("'k') cannot be set: it is a fixed parameter"), "{}", last_msg(&i));
    assert_eq!(i.set_integer(&[FAIL], &[1]), Status::Error);
    assert_eq!(i.set_real(&[C], &[3.0]), Status::Ok);
    assert_eq!(i.set_real(&[F], &[2.0]), Status::Ok);
    assert_eq!(i.set_boolean(&[BRAKE], &[1]), Status::Ok);
    let mut v = [0.0; 3];
    assert_eq!(i.get_real(&[K, C, F], &mut v), Status::Ok);
    assert_eq!(v, [60.0, 3.0, 2.0]);
    assert_eq!(i.state(), S::Stepping);
}

#[test]
fn checks_all_before_setting_any() {
    let mut i = running(None);
    assert_eq!(i.set_real(&[F, C, 99], &[5.0, 7.0, 1.0]), Status::Error);
    assert!(last_msg(&i).contains("unknown value reference 99 (the model has 9 variables)"), "{}", last_msg(&i));
    let mut v = [0.0; 2];
    assert_eq!(i.get_real(&[F, C], &mut v), Status::Ok);
    assert_eq!(v, [0.0, 2.0], "nothing set");
}

#[test]
fn unknown_references_and_non_finite_values() {
    let mut i = running(None);
    let mut v = [0.0];
    assert_eq!(i.get_real(&[1000], &mut v), Status::Error);
    assert!(last_msg(&i).contains("fmi2GetReal: unknown value reference 1000"), "{}", last_msg(&i));
    assert_eq!(i.set_integer(&[u32::MAX], &[1]), Status::Error);
    assert!(last_msg(&i).contains(&u32::MAX.to_string()));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(i.set_real(&[F], &[bad]), Status::Error);
        assert!(last_msg(&i).contains("not finite"), "{}", last_msg(&i));
    }
    assert_eq!(i.set_real(&[C], &[-1.0]), Status::Error, "model range check");
    assert!(last_msg(&i).contains("c = -1 must be >= 0"), "{}", last_msg(&i));
    assert_eq!(i.set_real(&[F], &[1.0, 2.0]), Status::Error, "length mismatch");
    // An input outside its min/max is refused, and nothing of the call is set.
    assert_eq!(i.set_real(&[C, F], &[4.0, 2e12]), Status::Error);
    assert!(last_msg(&i).contains("value reference 4 ('F'): 2000000000000 is outside its range [-1000000000000, 1000000000000]"), "{}", last_msg(&i));
    assert_eq!(i.set_real(&[F], &[-1e12]), Status::Ok, "the bounds themselves are allowed");
    let mut c = [0.0];
    assert_eq!(i.get_real(&[C], &mut c), Status::Ok);
    assert_ne!(c[0], 4.0);
    assert_eq!(i.state(), S::Stepping);
}

#[test]
fn type_dispatch() {
    let mut i = running(None);
    let (mut r, mut n) = ([0.0], [0]);
    assert_eq!(i.get_real(&[SUBSTEPS], &mut r), Status::Error);
    assert!(last_msg(&i).contains("('substeps') is Integer, not Real (use fmi2GetInteger)"), "{}", last_msg(&i));
    assert_eq!(i.get_integer(&[X], &mut n), Status::Error);
    assert!(last_msg(&i).contains("is Real, not Integer"));
    assert_eq!(i.get_boolean(&[SUBSTEPS], &mut n), Status::Error);
    assert_eq!(i.get_integer(&[BRAKE], &mut n), Status::Error);
    assert_eq!(i.set_real(&[BRAKE], &[1.0]), Status::Error);
    assert_eq!(i.set_boolean(&[F], &[1]), Status::Error);
    assert_eq!(i.set_boolean(&[BRAKE], &[-5]), Status::Ok, "nonzero is true");
    assert_eq!(i.get_boolean(&[BRAKE], &mut n), Status::Ok);
    assert_eq!(n, [1]);
    assert_eq!(i.get_integer(&[SUBSTEPS], &mut n), Status::Ok);
    assert_eq!(n, [0]);
}

#[test]
fn strings_only_with_nvr_zero() {
    let mut i = new();
    assert_eq!(i.set_string(&[]), Status::Ok);
    assert_eq!(i.get_string(&[]), Status::Error, "getters not before init mode");
    let mut i = running(None);
    assert_eq!(i.get_string(&[]), Status::Ok);
    assert_eq!(i.set_string(&[]), Status::Ok);
    assert_eq!(i.get_string(&[F]), Status::Error);
    assert!(last_msg(&i).contains("no String variables"));
    assert_eq!(i.set_string(&[0]), Status::Error);
}

#[test]
fn getters_not_allowed_when_instantiated() {
    let mut i = new();
    let mut v = [0.0];
    assert_eq!(i.get_real(&[K], &mut v), Status::Error);
    assert!(last_msg(&i).contains("not allowed in state Instantiated"));
}

#[test]
fn do_step_rules() {
    let mut i = new();
    assert_eq!(i.do_step(0.0, 0.1, true), Status::Error);
    assert!(last_msg(&i).contains("before fmi2ExitInitializationMode"));
    assert_eq!(i.setup_experiment(None, 0.0, Some(0.05)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.01, true), Status::Error);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    for h in [0.0, -0.01, f64::NAN, f64::INFINITY] {
        assert_eq!(i.do_step(0.0, h, true), Status::Error, "h = {h}");
    }
    assert_eq!(i.do_step(f64::NAN, 0.01, true), Status::Error);
    assert_eq!(i.do_step(0.001, 0.01, true), Status::Error);
    assert!(last_msg(&i).contains("currentCommunicationPoint = 0.001 but the FMU is at t = 0"), "{}", last_msg(&i));
    // fmpy's jittered grid: t_k = k * 0.01, h = t_{k+1} - t_k
    let mut t = 0.0;
    for k in 1..=5 {
        let next = k as f64 * 0.01;
        assert_eq!(i.do_step(t, next - t, true), Status::Ok, "k = {k}: {}", last_msg(&i));
        t = next;
    }
    assert_eq!(i.do_step(t, 1e-3, true), Status::Error, "past stopTime");
    assert!(last_msg(&i).contains("past stopTime = 0.05"), "{}", last_msg(&i));
    assert_eq!(i.state(), S::Stepping);
}

#[test]
fn communication_point_tolerance_is_relative() {
    let mut i = new();
    assert_eq!(i.setup_experiment(None, 1e6, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(1e6 + 1e-4, 0.01, true), Status::Ok, "within 1e-9 relative");
    assert_eq!(i.do_step(1e6 + 0.01 + 1e-2, 0.01, true), Status::Error);
}

#[test]
fn discard_terminates_with_last_successful_time() {
    let mut i = new();
    assert_eq!(i.set_real(&[X_MAX], &[0.5]), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.get_boolean_status(StatusKind::Terminated), Ok(false));
    assert_eq!(i.do_step(0.0, 0.1, true), Status::Ok);
    assert_eq!(i.set_real(&[F], &[1000.0]), Status::Ok);
    assert_eq!(i.do_step(0.1, 0.1, true), Status::Discard);
    assert!(last_msg(&i).contains("exceeds x_max"), "{}", last_msg(&i));
    assert_eq!(i.logger().records().last().unwrap().status, Status::Discard);
    assert_eq!(i.state(), S::StepFailed);
    assert_eq!(i.get_boolean_status(StatusKind::Terminated), Ok(true));
    assert_eq!(i.get_real_status(StatusKind::LastSuccessfulTime), Ok(0.1));
    assert_eq!(i.do_step(0.1, 0.1, true), Status::Error);
    assert!(last_msg(&i).contains("ended by fmi2Discard at t = 0.1"), "{}", last_msg(&i));
    let mut x = [0.0];
    assert_eq!(i.get_real(&[X], &mut x), Status::Ok);
    assert_eq!(i.terminate(), Status::Ok);
    assert_eq!(i.get_boolean_status(StatusKind::Terminated), Ok(true));
    assert_eq!(i.reset(), Status::Ok);
    assert!(!i.terminated());
}

#[test]
fn status_getters() {
    let mut i = new();
    assert_eq!(i.get_real_status(StatusKind::LastSuccessfulTime), Err(Status::Error), "not before stepping");
    let mut i = running(None);
    assert_eq!(i.do_step(0.0, 0.25, true), Status::Ok);
    assert_eq!(i.get_real_status(StatusKind::LastSuccessfulTime), Ok(0.25));
    assert_eq!(i.get_real_status(StatusKind::Terminated), Err(Status::Error));
    assert!(last_msg(&i).contains("fmi2Terminated is not a Real status"), "{}", last_msg(&i));
    assert_eq!(i.get_boolean_status(StatusKind::LastSuccessfulTime), Err(Status::Error));
    assert_eq!(i.get_status(StatusKind::DoStepStatus), Err(Status::Error));
    assert!(last_msg(&i).contains("never returns fmi2Pending"));
    assert_eq!(i.get_integer_status(StatusKind::Terminated), Err(Status::Error));
    assert_eq!(i.get_string_status(StatusKind::PendingStatus), Status::Error);
    assert_eq!(i.get_real_status(StatusKind::Other(17)), Err(Status::Error));
    assert!(last_msg(&i).contains("unknown fmi2StatusKind 17"));
    assert_eq!(i.cancel_step(), Status::Error);
    assert_eq!(i.unsupported("fmi2GetDirectionalDerivative", "no"), Status::Error);
    assert_eq!(i.state(), S::Stepping);
}

#[test]
fn model_errors_enter_error_and_reset_recovers() {
    let mut i = new();
    assert_eq!(i.set_integer(&[FAIL], &[1]), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1, true), Status::Error);
    assert_eq!(i.state(), S::Error);
    assert!(last_msg(&i).contains("failed: fail_mode = 1"));
    let mut x = [0.0];
    assert_eq!(i.get_real(&[X], &mut x), Status::Ok, "getters for diagnostics");
    assert_eq!(i.set_real(&[F], &[1.0]), Status::Error);
    assert_eq!(i.terminate(), Status::Error);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.state(), S::Instantiated);
    let mut f = [9];
    let _ = i.enter_initialization_mode();
    assert_eq!(i.get_integer(&[FAIL], &mut f), Status::Ok);
    assert_eq!(f, [0], "start values after reset");
}

#[test]
fn panics_enter_error_or_fatal() {
    let mut i = running(None);
    assert_eq!(i.on_panic("fmi2DoStep", "boom"), Status::Error);
    assert_eq!(i.state(), S::Error);
    assert!(last_msg(&i).contains("fmi2DoStep: internal error (panic: boom)"));
    assert_eq!(i.on_panic("fmi2Reset", "boom"), Status::Fatal);
    assert_eq!(i.state(), S::Fatal);
    assert_eq!(i.reset(), Status::Fatal);
    let mut x = [0.0];
    assert_eq!(i.get_real(&[X], &mut x), Status::Fatal);
    assert_eq!(i.get_fmu_state().err(), Some(Status::Fatal));
    assert_eq!(i.unsupported("fmi2CancelStep", "x"), Status::Fatal);
}

#[test]
fn reset_then_rerun_is_identical() {
    let mut i = running(Some(10.0));
    assert_eq!(i.set_real(&[C], &[0.5]), Status::Ok);
    let first = run(&mut i, 50, 0.0123);
    assert_eq!(i.terminate(), Status::Ok);
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, Some(10.0)), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.set_real(&[C], &[0.5]), Status::Ok);
    assert_eq!(run(&mut i, 50, 0.0123), first);
    // and a fresh instance agrees
    let mut j = running(Some(10.0));
    assert_eq!(j.set_real(&[C], &[0.5]), Status::Ok);
    assert_eq!(run(&mut j, 50, 0.0123), first);
}

#[test]
fn get_set_state_identity() {
    let mut i = running(None);
    run(&mut i, 10, 0.01);
    let snap = i.get_fmu_state().unwrap();
    let t1 = i.time();
    let ahead = run(&mut i, 20, 0.01);
    assert_eq!(i.set_fmu_state(&snap), Status::Ok);
    assert_eq!(i.time(), t1);
    assert_eq!(run(&mut i, 20, 0.01), ahead, "bit-identical after rollback");
    // a state taken in Instantiated restores Instantiated (SetupExperiment allowed again)
    let mut j = new();
    let s0 = j.get_fmu_state().unwrap();
    assert_eq!(j.set_fmu_state(&snap), Status::Ok);
    assert_eq!(j.state(), S::Stepping);
    assert_eq!(j.set_fmu_state(&s0), Status::Ok);
    assert_eq!(j.state(), S::Instantiated);
    assert_eq!(j.setup_experiment(None, 0.0, None), Status::Ok);
}

#[test]
fn set_state_rescues_a_discarded_step() {
    let mut i = running(None);
    run(&mut i, 5, 0.01);
    let snap = i.get_fmu_state().unwrap();
    assert_eq!(i.set_real(&[F], &[1e9]), Status::Ok);
    assert_eq!(i.do_step(i.time(), 0.01, true), Status::Discard);
    assert_eq!(i.set_fmu_state(&snap), Status::Ok);
    assert_eq!(i.state(), S::Stepping);
    assert!(!i.terminated());
    assert_eq!(i.do_step(i.time(), 0.01, true), Status::Ok);
}

#[test]
fn serialize_into_a_new_instance_continues_bit_identically() {
    let mut a = running(Some(5.0));
    assert_eq!(a.set_boolean(&[BRAKE], &[1]), Status::Ok);
    run(&mut a, 17, 0.007);
    let snap = a.get_fmu_state().unwrap();
    let n = a.serialized_fmu_state_size(&snap).unwrap();
    let bytes = a.serialize_fmu_state(&snap, n).unwrap();
    assert_eq!(bytes.len(), n);
    assert_eq!(&bytes[..5], b"WLFMU");
    let expected = run(&mut a, 30, 0.007);

    let mut b = new(); // fresh, still Instantiated
    let restored = b.deserialize_fmu_state(&bytes).unwrap();
    assert_eq!(restored, snap);
    assert_eq!(b.set_fmu_state(&restored), Status::Ok);
    assert_eq!(b.state(), S::Stepping);
    assert_eq!(run(&mut b, 30, 0.007), expected);
    assert_eq!(b.do_step(b.time(), 10.0, true), Status::Error, "stopTime travelled with the state");
}

#[test]
fn serialization_rejections() {
    let mut a = running(None);
    let snap = a.get_fmu_state().unwrap();
    let n = a.serialized_fmu_state_size(&snap).unwrap();
    assert_eq!(a.serialize_fmu_state(&snap, n - 1).err(), Some(Status::Error));
    assert!(last_msg(&a).contains(&format!("size = {} but the serialized FMU state is {n} bytes", n - 1)), "{}", last_msg(&a));
    let bytes = a.serialize_fmu_state(&snap, n).unwrap();
    let mut bad = bytes.clone();
    bad[1] = b'X';
    assert_eq!(a.deserialize_fmu_state(&bad).err(), Some(Status::Error));
    assert!(last_msg(&a).contains("wrong magic"));
    let mut bad = bytes.clone();
    bad[5..9].copy_from_slice(&7u32.to_le_bytes());
    assert_eq!(a.deserialize_fmu_state(&bad).err(), Some(Status::Error));
    assert!(last_msg(&a).contains("format version 7"));
    assert_eq!(a.deserialize_fmu_state(&bytes[..n - 3]).err(), Some(Status::Error));
    assert_eq!(a.deserialize_fmu_state(&[]).err(), Some(Status::Error));
    // a state of another model
    let mut other = Instance::new("o", Box::new(Oscillator::with_extra_variable()), Logger::capture("o", false));
    assert_eq!(other.deserialize_fmu_state(&bytes).err(), Some(Status::Error));
    assert!(last_msg(&other).contains("different model"));
    assert_eq!(other.set_fmu_state(&snap), Status::Error);
    assert_eq!(other.state(), S::Instantiated);
    // a model that rejects its bytes → Error state
    let mut corrupt = snap.clone();
    corrupt.model.pop();
    assert_eq!(a.set_fmu_state(&corrupt), Status::Error);
    assert_eq!(a.state(), S::Error);
    assert_eq!(a.set_fmu_state(&snap), Status::Ok, "a good state recovers");
    assert_eq!(a.state(), S::Stepping);
}

#[test]
fn debug_logging_categories_and_events() {
    let mut i = new();
    assert_eq!(i.set_debug_logging(true, &["logEvents"]), Status::Ok);
    assert_eq!(i.setup_experiment(None, 0.0, None), Status::Ok);
    assert!(last_msg(&i).contains("fmi2SetupExperiment: startTime = 0"));
    let before = i.logger().records().len();
    assert_eq!(i.set_real(&[F], &[1.0]), Status::Ok);
    assert_eq!(i.logger().records().len(), before, "no set trace without logAll");
    assert_eq!(i.set_debug_logging(true, &["logAll"]), Status::Ok);
    assert_eq!(i.set_real(&[F], &[1.0]), Status::Ok);
    assert!(last_msg(&i).contains("set [4] = [1.0]"), "{}", last_msg(&i));
    assert_eq!(i.set_debug_logging(true, &["nope"]), Status::Error);
    assert!(last_msg(&i).contains("fmi2SetDebugLogging: unknown log category 'nope'"));
    assert_eq!(i.set_debug_logging(false, &[]), Status::Ok);
    let before = i.logger().records().len();
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.logger().records().len(), before);
    assert_eq!(i.set_real(&[X], &[1.0]), Status::Error);
    assert_eq!(i.logger().records().len(), before + 1, "errors always reported");
    assert_eq!(i.logger().records()[before].category, Category::StatusError);
}

#[test]
fn machine_state_bytes_round_trip() {
    for s in MachineState::ALL {
        assert_eq!(MachineState::from_u8(s.to_u8()), Some(s));
    }
    assert_eq!(MachineState::from_u8(7), None);
    assert_eq!(StatusKind::from_fmi2(2), StatusKind::LastSuccessfulTime);
    assert_eq!(StatusKind::from_fmi2(3), StatusKind::Terminated);
    assert!(same_time(0.1 + 0.2, 0.3));
    assert!(!same_time(1.0, 1.0 + 1e-8));
}
