"""The full-vehicle FMU through fmpy (a real FMI importer): validation, exported symbols, equivalence with the
native `wheelload simulate` (inputs held; and ramped, with fmpy's input derivatives), state save/restore, reset,
two instances, and misuse."""
import csv
import os
import shutil
import subprocess
import threading

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu, extract
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "wheelload")
MANEUVER = os.path.join(ROOT, "tests", "fmu", "step_open_loop.toml")

FMI2_CS_FUNCTIONS = """fmi2GetTypesPlatform fmi2GetVersion fmi2SetDebugLogging fmi2Instantiate fmi2FreeInstance
fmi2SetupExperiment fmi2EnterInitializationMode fmi2ExitInitializationMode fmi2Terminate fmi2Reset fmi2GetReal
fmi2GetInteger fmi2GetBoolean fmi2GetString fmi2SetReal fmi2SetInteger fmi2SetBoolean fmi2SetString
fmi2GetFMUstate fmi2SetFMUstate fmi2FreeFMUstate fmi2SerializedFMUstateSize fmi2SerializeFMUstate
fmi2DeSerializeFMUstate fmi2GetDirectionalDerivative fmi2SetRealInputDerivatives fmi2GetRealOutputDerivatives
fmi2DoStep fmi2CancelStep fmi2GetStatus fmi2GetRealStatus fmi2GetIntegerStatus fmi2GetBooleanStatus
fmi2GetStringStatus""".split()


@pytest.fixture(scope="module")
def work(tmp_path_factory):
    d = tmp_path_factory.mktemp("fmu")
    fmu = str(d / "wheelload.fmu")
    subprocess.run([BIN, "export", "--out", fmu], check=True)
    native = str(d / "native.csv")
    subprocess.run([BIN, "simulate", "--maneuver", MANEUVER, "--quiet", "--out", native], check=True)
    with open(native) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    # Extracted once, under pytest's temporary directory (which pytest prunes): every slave loads from here, so no
    # run leaves extracted FMUs behind in the system temp directory.
    unzipped = extract(fmu, unzipdir=str(d / "unzipped"))
    return {"dir": str(d), "fmu": fmu, "unzipped": unzipped, "native": {n: data[:, i] for i, n in enumerate(names)}}


def test_validation_finds_no_problem(work):
    assert validate_fmu(work["fmu"]) == []


def test_every_fmi2_cs_function_is_exported(work):
    so = os.path.join(work["unzipped"], "binaries", "linux64", "wheelload.so")
    out = subprocess.run(["nm", "-D", "--defined-only", so], capture_output=True, text=True, check=True).stdout
    exported = {line.split()[-1] for line in out.splitlines() if line.strip()}
    missing = [f for f in FMI2_CS_FUNCTIONS if f not in exported]
    assert not missing, missing


def wheel_load_names(md):
    return [v.name for v in md.modelVariables if v.causality == "output" and v.name.startswith("wheel.")
            and v.name.split(".")[-1] in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")]


def test_simulate_fmu_reproduces_the_native_run(work):
    nat = work["native"]
    md = read_model_description(work["fmu"])
    t = nat["time"]
    inputs = np.array(list(zip(t, nat["driver.sw_angle"], nat["driver.drive_torque"])),
                      dtype=[("time", float), ("driver.sw_angle", float), ("driver.drive_torque", float)])
    outputs = wheel_load_names(md) + ["body.yaw_rate", "susp.FL.travel"]
    h = float(t[1] - t[0])  # the native record holds every internal step
    res = simulate_fmu(work["fmu"], start_time=0.0, stop_time=float(t[-1]), step_size=h, output_interval=h,
                       start_values={"fmu.initial_speed": 22.2222}, input=inputs, output=outputs)
    assert len(res) == len(t)
    worst = 0.0
    for name in outputs:
        a, b = res[name], nat[name]
        scale = max(np.max(np.abs(b)), 1e-9)
        worst = max(worst, np.max(np.abs(a - b)) / scale)
    print(f"worst relative difference fmpy vs native: {worst:.2e}")
    assert worst < 1e-9


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(rows[0])}


def test_input_derivatives_bring_the_fmu_closer_to_the_ramped_native_run(work):
    # The native run ramps its open-loop inputs within each step (the default). At 10 ms communication steps
    # (four internal steps) the FMU holds the steering-wheel angle over each step unless it is given the slope to
    # the next communication point by fmi2SetRealInputDerivatives (canInterpolateInputs = true), which it then
    # follows. (fmpy's simulate_fmu(set_input_derivatives=True) cannot be used here: fmpy 0.3.32 sizes its
    # derivative buffer for exactly 9 inputs; FMU2Slave.setRealInputDerivatives is called directly instead.)
    ramped = os.path.join(work["dir"], "ramped.toml")
    with open(MANEUVER) as f:
        text = f.read().replace('inputs_within_step = "hold"', "")
    with open(ramped, "w") as f:
        f.write(text)
    out = os.path.join(work["dir"], "ramped.csv")
    subprocess.run([BIN, "simulate", "--maneuver", ramped, "--quiet", "--out", out], check=True)
    nat = read_csv(out)
    t, sw = nat["time"], nat["driver.sw_angle"]
    md = read_model_description(work["fmu"])
    assert md.coSimulation.canInterpolateInputs
    names = wheel_load_names(md)
    H = 0.01
    t_comm = np.arange(0.0, t[-1] - 1e-9, H)
    errors = {}
    for derivatives in (False, True):
        s, vr, _ = slave(work, f"ramp{derivatives}")
        start(s, vr, inputs={"driver.sw_angle": sw[0], "driver.drive_torque": 160.0})
        rows = []
        for tc in t_comm:
            u = np.interp(tc, t, sw)
            s.setReal([vr["driver.sw_angle"], vr["driver.drive_torque"]], [u, 160.0])
            if derivatives:
                s.setRealInputDerivatives([vr["driver.sw_angle"]], [1], [(np.interp(tc + H, t, sw) - u) / H])
            rows.append(s.getReal([vr[n] for n in names]))
            s.doStep(currentCommunicationPoint=tc, communicationStepSize=H)
        s.terminate()
        s.freeInstance()
        res = np.array(rows)
        errors[derivatives] = max(np.sqrt(np.mean((res[:, j] - np.interp(t_comm, t, nat[n])) ** 2)) / np.ptp(nat[n])
                                  for j, n in enumerate(names))
    print(f"worst wheel-load RMS error against the ramped native run at 10 ms: held {errors[False]:.2e}, "
          f"with input derivatives {errors[True]:.2e}")
    assert errors[True] < 0.5 * errors[False]


def slave(work, name="inst"):
    unzipped = work["unzipped"]
    md = read_model_description(unzipped)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr, unzipped


def start(s, vr, speed=22.2222, inputs=None):
    """Instantiates and initialises; `inputs` (name: value) are set in Initialization Mode, so the FMU starts in
    equilibrium with them as the native run does with its first inputs."""
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["fmu.initial_speed"]], [speed])
    s.enterInitializationMode()
    for name, value in (inputs or {}).items():
        s.setReal([vr[name]], [value])
    s.exitInitializationMode()


def run(s, vr, t0, t1, h=0.001, steer=0.1):
    names = ["wheel.FL.Fz", "wheel.FR.Fy", "wheel.RL.Mz", "body.yaw_rate"]
    out = []
    t = t0
    while t < t1 - 1e-12:
        s.setReal([vr["driver.sw_angle"], vr["driver.drive_torque"]], [steer if t > 0.2 else 0.0, 150.0])
        s.doStep(t, h)
        t += h
        out.append(s.getReal([vr[n] for n in names]))
    return np.array(out)


def test_state_save_restore_and_serialize(work):
    s, vr, d = slave(work)
    start(s, vr)
    run(s, vr, 0.0, 2.0)
    state = s.getFMUstate()
    first = run(s, vr, 2.0, 4.0)
    s.setFMUstate(state)
    second = run(s, vr, 2.0, 4.0)
    assert np.array_equal(first, second)
    s.setFMUstate(state)
    blob = s.serializeFMUstate(state)
    s.freeFMUstate(state)
    s2, vr2, d2 = slave(work, "second")
    start(s2, vr2)
    st2 = s2.deSerializeFMUstate(blob)
    s2.setFMUstate(st2)
    third = run(s2, vr2, 2.0, 4.0)
    assert np.array_equal(first, third)
    for x in (s, s2):
        x.terminate()
        x.freeInstance()


def test_a_serialized_state_with_one_flipped_byte_is_refused(work):
    s, vr, d = slave(work)
    start(s, vr)
    run(s, vr, 0.0, 0.5)
    state = s.getFMUstate()
    blob = bytes(s.serializeFMUstate(state))
    s.freeFMUstate(state)
    for at in (0, 20, len(blob) // 2, len(blob) - 1):
        bad = bytearray(blob)
        bad[at] ^= 0x01
        with pytest.raises(Exception):
            s.deSerializeFMUstate(bytes(bad))
    # The instance is unharmed and the intact bytes still restore.
    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    run(s, vr, 0.5, 0.6)
    s.freeFMUstate(restored)
    s.terminate()
    s.freeInstance()


def test_reset_and_rerun_is_identical(work):
    s, vr, d = slave(work)
    start(s, vr)
    a = run(s, vr, 0.0, 1.0)
    s.reset()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["fmu.initial_speed"]], [22.2222])
    s.enterInitializationMode()
    s.exitInitializationMode()
    b = run(s, vr, 0.0, 1.0)
    assert np.array_equal(a, b)
    s.terminate()
    s.freeInstance()


def test_two_instances_on_two_threads_are_independent_and_identical(work):
    results = {}

    def worker(name, steer):
        s, vr, d = slave(work, name)
        start(s, vr)
        results[name] = run(s, vr, 0.0, 1.5, steer=steer)
        s.terminate()
        s.freeInstance()

    threads = [threading.Thread(target=worker, args=(n, st)) for n, st in (("a", 0.1), ("b", 0.1), ("c", -0.2))]
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    assert np.array_equal(results["a"], results["b"])
    assert not np.array_equal(results["a"], results["c"])


def test_misuse_gives_error_statuses_not_crashes(work):
    from fmpy.fmi1 import FMICallException
    unzipped = work["unzipped"]
    md = read_model_description(unzipped)
    bad = FMU2Slave(guid="{00000000-0000-0000-0000-000000000000}", unzipDirectory=unzipped,
                    modelIdentifier="wheelload", instanceName="bad")
    with pytest.raises(Exception):
        bad.instantiate()  # wrong GUID: fmi2Instantiate returns NULL
    s, vr, d = slave(work)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    with pytest.raises(FMICallException):
        s.doStep(0.0, 0.001)  # before initialisation
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(FMICallException):
        s.getReal([10 ** 6])  # unknown value reference
    with pytest.raises(FMICallException):
        s.setReal([vr["driver.sw_angle"]], [float("nan")])
    with pytest.raises(FMICallException):
        s.setReal([vr["axle.front.spring.rate"]], [30000.0])  # fixed parameter after initialisation
    with pytest.raises(FMICallException):
        s.doStep(5.0, 0.001)  # not the current time
    s.freeInstance()


def test_invalid_state_gives_discard_with_terminated_and_last_successful_time(work):
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2Terminated, fmi2LastSuccessfulTime, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, calloc, free
    from ctypes import byref
    logged = []
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, category, message: logged.append(message.decode()))
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    from fmpy.logging import addLoggerProxy  # formats the logger's variadic arguments before Python sees them
    addLoggerProxy(byref(callbacks))
    s, vr, d = slave(work)
    s.instantiate(callbacks=callbacks, loggingOn=True)
    s.setupExperiment(startTime=0.0)
    s.setBoolean([vr["fmu.external_road"]], [True])
    s.enterInitializationMode()
    s.exitInitializationMode()
    for k in range(10):
        s.doStep(k * 0.001, 0.001)
    # The road under the front-left wheel jumps up by half a metre: the wheel is far into the road.
    s.setReal([vr["road.FL.height"]], [0.5])
    with pytest.raises(FMICallException) as e:
        s.doStep(0.01, 0.001)
    assert e.value.status == 2  # fmi2Discard
    assert s.getBooleanStatus(fmi2Terminated)
    assert abs(s.getRealStatus(fmi2LastSuccessfulTime) - 0.01) < 1e-12
    # The plausibility guard of the native run, with its cause: the step is stable, the road input is not.
    text = " ".join(logged)
    assert "wheel FL is" in text and "into the road" in text and "the step is not the cause" in text, text
    s.freeInstance()


def test_an_opencrg_road_travels_inside_the_fmu(tmp_path):
    # The manoeuvre and its road file live in one directory, the FMU is simulated from another: the road must be
    # inside the FMU's resources. The hand-made straight CRG road has bumps of 1-3 cm: the wheel feels them.
    src = tmp_path / "maneuver"
    src.mkdir()
    shutil.copy(os.path.join(ROOT, "tests", "data", "crg", "handmade_straight.crg"), src / "straight.crg")
    (src / "crg.toml").write_text('name = "crg"\nduration = 1.0\ninitial_speed = 10.0\n'
                                  '[road]\nkind = "crg"\nfile = "straight.crg"\n')
    fmu = str(tmp_path / "crg.fmu")
    subprocess.run([BIN, "export", "--road-from", str(src / "crg.toml"), "--out", fmu], check=True)
    flat = str(tmp_path / "flat.fmu")
    subprocess.run([BIN, "export", "--out", flat], check=True)
    shutil.rmtree(src)
    out = dict(stop_time=0.5, output_interval=0.01, start_values={"fmu.initial_speed": 10.0}, output=["wheel.FL.Fz"])
    on_crg = simulate_fmu(fmu, **out)["wheel.FL.Fz"]
    on_flat = simulate_fmu(flat, **out)["wheel.FL.Fz"]
    assert np.all(np.isfinite(on_crg)) and np.max(np.abs(on_crg - on_flat)) > 50.0
