"""The split vehicle through fmpy: every subsystem FMU validates; fmpy's own SSP master (`simulate_ssp`, plain
Jacobi, every connection starting at 0) runs the .ssp with its .ssv parameter set, settles to the full
vehicle's static loads and reaches its bump peaks; and every subsystem FMU, run alone on the inputs recorded from that run (open-loop replay),
reproduces its recorded outputs."""
import csv
import glob
import os
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd, read_ssv
from fmpy.validation import validate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "wheelload")
SPEED = 8.3333  # the ride bump's 30 km/h
H = 0.001
STOP = 3.0
LOADS = [f"wheel.{c}.{q}" for c in ("FL", "FR", "RL", "RR") for q in ("Fx", "Fy", "Fz", "Mx", "My", "Mz")]


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    data = np.array([[float(x) for x in r] for r in rows[1:]])
    return {n: data[:, i] for i, n in enumerate(rows[0])}


@pytest.fixture(scope="module")
def split(tmp_path_factory):
    d = tmp_path_factory.mktemp("split")
    subprocess.run([BIN, "export", "--split", "--road-from", "ride_bump", "--out", str(d)], check=True)
    native = str(d / "native.csv")
    # The full vehicle starts in static equilibrium, as the split vehicle's subsystems do (their start offsets).
    subprocess.run([BIN, "simulate", "--maneuver", "ride_bump", "--set", "solver.step=0.001", "--quiet", "--out", native], check=True)
    ssp = str(d / "wheelload_split.ssp")
    params = read_ssv(ssp, resource="resources/parameters.ssv")
    for p in params.parameters:
        if p.name.endswith(".fmu.initial_speed"):
            p.value = str(SPEED)
    nat = read_csv(native)
    drive = lambda t: float(np.interp(t, nat["time"], nat["driver.drive_torque"]))
    res = simulate_ssp(ssp, stop_time=STOP, step_size=H, parameter_set=params, input={"driver.drive_torque": drive})
    return {"dir": str(d), "ssp": ssp, "res": res, "native": nat, "params": params}



def assert_settles_to_the_full_vehicle(res, nat):
    """The split system's wheel loads against the full vehicle's over t = 1.0 ... 3.0 s: static loads before the
    bump within 0.5 %, bump peaks within 5 %, every load's RMS error under a tenth of its range."""
    t = res["time"] + H  # fmpy records the connectors after the step
    worst = 0.0
    for n in LOADS:
        ref = np.interp(t, nat["time"], nat[n])
        window = t >= 1.0
        rng = np.ptp(ref[window])
        err = np.sqrt(np.mean((res[n][window] - ref[window]) ** 2)) / rng
        worst = max(worst, err)
        if n.endswith("Fz"):
            # static load before the bump within 0.5 %
            before = (t > 1.0) & (t < 2.0)
            assert abs(np.mean(res[n][before]) / np.mean(ref[before]) - 1) < 5e-3, n
    # fmpy's Jacobi master exchanges once per step, so each link of the chain body -> corner -> tyre -> corner
    # adds a step of delay (the Rust master of tests/split_fmu.rs iterates the exchange and stays within 1 %):
    # here the peak loads of the bump are compared, not the time histories; the delays raise them by 4 to 5 %.
    for c in ("FL", "RL"):
        n = f"wheel.{c}.Fz"
        peak, ref_peak = np.max(res[n]), np.max(nat[n][nat["time"] <= STOP])
        print(f"{n}: bump peak {peak:.0f} N split (fmpy) vs {ref_peak:.0f} N full vehicle")
        assert abs(peak / ref_peak - 1) < 0.05, n
    print(f"fmpy simulate_ssp vs full vehicle, t >= 1 s: worst wheel-load RMS error {worst:.2e} of range")
    assert worst < 0.1


def run_with_tyres(ssp_in, tyres, ssp_out, nat):
    """The system of `ssp_in` with its tyre FMUs replaced by `tyres` (corner -> FMU file), run as the split
    fixture runs it; the .ssv's tyre parameters that a replacement does not have (a protected one's) are left
    out, fixed inside it."""
    with zipfile.ZipFile(ssp_in) as zin, zipfile.ZipFile(ssp_out, "w") as zout:
        for item in zin.infolist():
            corner = item.filename[len("resources/tire_"):-len(".fmu")] if item.filename.startswith("resources/tire_") else None
            data = open(tyres[corner], "rb").read() if corner in tyres else zin.read(item.filename)
            zout.writestr(item, data)
    params = read_ssv(ssp_out, resource="resources/parameters.ssv")
    for p in params.parameters:
        if p.name.endswith(".fmu.initial_speed"):
            p.value = str(SPEED)
    names = {c: {v.name for v in read_model_description(f).modelVariables} for c, f in tyres.items()}
    params.parameters = [p for p in params.parameters if not p.name.startswith("tire_") or p.name.split(".", 1)[1] in names[p.name[5:7]]]
    drive = lambda t: float(np.interp(t, nat["time"], nat["driver.drive_torque"]))
    return simulate_ssp(ssp_out, stop_time=STOP, step_size=H, parameter_set=params, input={"driver.drive_torque": drive})


def test_every_subsystem_fmu_validates(split):
    fmus = sorted(glob.glob(os.path.join(split["dir"], "*.fmu")))
    assert len(fmus) == 10
    for f in fmus:
        assert validate_fmu(f) == [], f


def test_every_subsystem_fmu_has_its_own_model_identifier_and_libraries(split):
    """A tool holding the whole split system at once (fmpy's SSP master above does, in this one process) keys
    loaded libraries on the modelIdentifier, and Windows keys a loaded DLL on its name: each FMU has its own, and
    its libraries carry it for both platforms."""
    ids = []
    for f in sorted(glob.glob(os.path.join(split["dir"], "*.fmu"))):
        md = read_model_description(f)
        ids.append(md.coSimulation.modelIdentifier)
        with zipfile.ZipFile(f) as z:
            names = set(z.namelist())
        for lib in (f"binaries/linux64/{ids[-1]}.so", f"binaries/win64/{ids[-1]}.dll"):
            assert lib in names, (f, sorted(n for n in names if n.startswith("binaries/")))
    assert len(set(ids)) == 10 and "wheelload_tire_FL" in ids and "wheelload_chassis" in ids, ids


def test_fmpy_runs_the_ssp_and_settles_to_the_full_vehicle(split):
    res, nat = split["res"], split["native"]
    assert len(res) >= round(STOP / H)  # fmpy steps while time < stop_time (float sums: one more)
    for n in LOADS:
        assert np.all(np.isfinite(res[n])), n
    # fmpy starts every connection at 0, so the first step runs on zero inputs (the FMUs then use their design
    # state); after that transient, over the drive onto and off the front-wheel bump (t = 1.0 ... 3.0 s):
    assert_settles_to_the_full_vehicle(res, nat)


def component_connectors(ssp):
    system = read_ssd(ssp).system
    return {c.name: (c.source, [k.name for k in c.connectors if k.kind == "input"], [k.name for k in c.connectors if k.kind == "output"])
            for c in system.elements}


def test_every_subsystem_alone_reproduces_its_recorded_outputs(split):
    res = split["res"]
    n_steps = 1500  # through the approach (the bump is at t = 2.4 s)
    for name, (source, inputs, outputs) in component_connectors(split["ssp"]).items():
        unzipped = extract(os.path.join(split["dir"], os.path.basename(source)))
        md = read_model_description(unzipped)
        vr = {v.name: v.valueReference for v in md.modelVariables}
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        for p in split["params"].parameters:
            if p.name.startswith(name + "."):
                s.setReal([vr[p.name[len(name) + 1:]]], [float(p.value)])
        s.enterInitializationMode()
        s.exitInitializationMode()
        in_vrs = [vr[n] for n in inputs]
        out_vrs = [vr[n] for n in outputs]
        worst = 0.0
        for k in range(n_steps):
            # The inputs fmpy gave this component in step k: the connector values after step k-1 (0 at first).
            u = [0.0] * len(inputs) if k == 0 else [float(res[f"{name}.{n}"][k - 1]) for n in inputs]
            s.setReal(in_vrs, u)
            s.doStep(k * H, H)
            y = np.array(s.getReal(out_vrs))
            ref = np.array([res[f"{name}.{n}"][k] for n in outputs])
            worst = max(worst, float(np.max(np.abs(y - ref) / np.maximum(np.abs(ref), 1.0))))
        s.terminate()
        s.freeInstance()
        shutil.rmtree(unzipped, ignore_errors=True)
        print(f"{name}: {n_steps} steps replayed alone, worst relative difference {worst:.1e}")
        assert worst < 1e-6, name


def initialisation_exchange(split, speed, drive_torque):
    """The split system in Initialization Mode at `speed`, connected values exchanged until they settle (as SSP
    tools do): the system outputs then."""
    system = read_ssd(split["ssp"]).system
    slaves, vrs = {}, {}
    for c in system.elements:
        unzipped = extract(os.path.join(split["dir"], os.path.basename(c.source)))
        md = read_model_description(unzipped)
        vrs[c.name] = {v.name: v.valueReference for v in md.modelVariables}
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=c.name)
        s.instantiate()
        s.setupExperiment(startTime=0.0)
        for p in split["params"].parameters:
            if p.name.startswith(c.name + "."):
                value = speed if p.name.endswith(".fmu.initial_speed") else float(p.value)
                s.setReal([vrs[c.name][p.name[len(c.name) + 1:]]], [value])
        s.enterInitializationMode()
        if "driver.drive_torque" in vrs[c.name]:
            s.setReal([vrs[c.name]["driver.drive_torque"]], [drive_torque])
        slaves[c.name] = s
    get = lambda e, n: slaves[e].getReal([vrs[e][n]])[0]
    links = [(k.startElement, k.startConnector, k.endElement, k.endConnector) for k in system.connections if k.startElement and k.endElement]
    sweeps, change = 0, 1.0
    while change > 1e-12 and sweeps < 200:
        change, sweeps = 0.0, sweeps + 1
        for a, ca, b, cb in links:
            v, old = get(a, ca), get(b, cb)
            slaves[b].setReal([vrs[b][cb]], [v])
            change = max(change, abs(v - old) / max(1.0, abs(v)))
    assert change <= 1e-12, f"the exchange did not settle in {sweeps} sweeps (last change {change:.2e})"
    outputs = {k.endConnector: get(k.startElement, k.startConnector) for k in system.connections if not k.endElement and k.endConnector in LOADS}
    for s in slaves.values():
        s.exitInitializationMode()
        s.terminate()
        s.freeInstance()
    return outputs, sweeps


def full_vehicle_at_start(fmu, speed):
    """The full-vehicle FMU's wheel loads in Initialization Mode (its static equilibrium) at `speed`."""
    unzipped = extract(fmu)
    md = read_model_description(unzipped)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="full")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.setReal([vr["fmu.initial_speed"]], [speed])
    s.enterInitializationMode()
    loads = {n: s.getReal([vr[n]])[0] for n in LOADS}
    s.exitInitializationMode()
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)
    return loads


def test_an_initialisation_exchange_starts_the_parked_split_vehicle_in_the_full_vehicles_equilibrium(split, tmp_path):
    """FMI 2.0 §4.2.4: the subsystem FMUs compute their outputs in Initialization Mode from the inputs set so far,
    from the start the export put in their `fmu.start_offset` parameters (the whole car's static equilibrium at
    rest). A master that exchanges the connected values there until they settle starts the parked split vehicle
    at the full vehicle's wheel loads."""
    full = str(tmp_path / "full.fmu")
    subprocess.run([BIN, "export", "--out", full], check=True, capture_output=True)
    outputs, sweeps = initialisation_exchange(split, 0.0, 0.0)
    ref = full_vehicle_at_start(full, 0.0)
    fz = [n for n in LOADS if n.endswith("Fz")]
    print(f"settled in {sweeps} sweeps: " + ", ".join(f"{n} {outputs[n]:.2f} N (full vehicle {ref[n]:.2f})" for n in fz))
    for n in fz:
        assert abs(outputs[n] - ref[n]) < 0.5, (n, outputs[n], ref[n])


def test_protected_tyres_validate_and_replace_the_originals_with_the_same_loads(split, tmp_path):
    """Protected tyre FMUs (data packed unreadable, only the calibration scales exposed) in the .ssp in place of
    the originals: fmpy validates them, and the system gives the same wheel loads, bit for bit."""
    protected = {}
    for c in ("FL", "FR", "RL", "RR"):
        f = str(tmp_path / f"tire_{c}.fmu")
        subprocess.run([BIN, "export", "--subsystem", "tire", "--corner", c, "--road-from", "ride_bump", "--protect", "--out", f], check=True)
        assert validate_fmu(f) == [], f
        names = {v.name for v in read_model_description(f).modelVariables}
        assert "tire.low_speed" not in names and "tire.vertical_stiffness_scale" in names
        protected[c] = f
    res = run_with_tyres(split["ssp"], protected, str(tmp_path / "protected.ssp"), split["native"])
    for name in LOADS:
        assert np.array_equal(res[name], split["res"][name]), name


def test_a_suppliers_tyre_from_its_file_alone_drops_into_the_ssp(tmp_path):
    """The supplier path: the car maker's split of a car on a third-party tyre (Chrono's Sedan tyre), with the four
    tyre FMUs replaced by protected ones the supplier made from the .tir alone (no vehicle file): the system
    settles to the full vehicle on that tyre as the car maker's own split does."""
    tir = os.path.join(ROOT, "tests", "data", "tir", "Sedan_Pac02Tire.tir")
    vehicle = tmp_path / "car.toml"
    vehicle.write_text(f'[tire]\nfile = "{tir}"\n')
    split_dir = tmp_path / "split"
    subprocess.run([BIN, "export", "--split", "--vehicle", str(vehicle), "--road-from", "ride_bump", "--out", str(split_dir)], check=True)
    native = str(tmp_path / "native.csv")
    subprocess.run([BIN, "simulate", "--vehicle", str(vehicle), "--maneuver", "ride_bump", "--set", "solver.step=0.001", "--quiet", "--out", native], check=True)
    supplier = {}
    for c in ("FL", "FR", "RL", "RR"):
        f = str(tmp_path / f"supplier_{c}.fmu")
        subprocess.run([BIN, "export", "--subsystem", "tire", "--corner", c, "--tire", tir, "--road-from", "ride_bump", "--protect", "--out", f], check=True)
        assert validate_fmu(f) == [], f
        supplier[c] = f
    nat = read_csv(native)
    res = run_with_tyres(str(split_dir / "wheelload_split.ssp"), supplier, str(tmp_path / "supplier.ssp"), nat)
    assert_settles_to_the_full_vehicle(res, nat)
