"""`wheelload sweep --dask` on a dask.distributed LocalCluster the test starts (two worker processes): the table
equals the local engine's row for row; with a worker killed mid-sweep every run is in the table exactly once and
the table is still the local one; the progress shows in the log while the runs go on."""

import re

import csv
import os
import signal
import subprocess
import sys
import time

import pytest
from dask.distributed import Client, LocalCluster

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "wheelload")

# Sixteen ISO 8608 roads of 20 s (about 0.4 s per run): long enough to kill a worker while they run.
SPEC = """maneuvers = ["iso8608_road"]
[design]
kind = "full_factorial"
[factors."maneuver.duration"]
values = [20.0]
[factors."maneuver.road.seed"]
values = [1, 2, 3, 4, 5, 6, 7, 8]
[factors."maneuver.road.class"]
values = ["B", "D"]
"""
RUNS = 16


@pytest.fixture(scope="module")
def cluster():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
        yield c


def sweep(spec, out, *extra, wait=True, quiet=True):
    args = [BIN, "sweep", str(spec), "--out", str(out), *(["--quiet"] if quiet else []), *extra]
    if not wait:
        return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    done = subprocess.run(args, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done


def local_table(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    sweep(spec, tmp_path / "local", "--workers", "2")
    return spec, (tmp_path / "local" / "runs.csv").read_text()


def test_the_cluster_gives_the_local_table_row_for_row(cluster, tmp_path):
    spec, local = local_table(tmp_path)
    done = sweep(spec, tmp_path / "dask", "--dask", cluster.scheduler_address, "--python", sys.executable)
    assert "on the Dask cluster" in done.stdout
    assert (tmp_path / "dask" / "runs.csv").read_text() == local


def test_a_worker_killed_mid_sweep_loses_no_run_and_counts_none_twice(cluster, tmp_path):
    spec, local = local_table(tmp_path)
    out = tmp_path / "killed"
    proc = sweep(spec, out, "--dask", cluster.scheduler_address, "--python", sys.executable, wait=False)
    runs = out / "runs"
    deadline = time.time() + 60
    while time.time() < deadline and (not runs.is_dir() or len(list(runs.glob("*.json"))) < 3):
        time.sleep(0.02)
    finished_before = len(list(runs.glob("*.json")))
    assert finished_before < RUNS, "the sweep ended before a worker could be killed"
    with Client(cluster.scheduler_address) as client:
        pids = client.run(os.getpid)
    victim = sorted(pids.values())[0]
    os.kill(victim, signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stderr
    print(f"killed worker {victim} after {finished_before} of {RUNS} runs: {stdout.strip()}")
    with open(out / "runs.csv", newline="") as f:
        ids = [int(r["run"]) for r in csv.DictReader(f)]
    assert sorted(ids) == list(range(RUNS)), ids
    assert (out / "runs.csv").read_text() == local


def test_the_progress_shows_in_the_log_while_the_cluster_runs(cluster, tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    out = tmp_path / "progress"
    proc = sweep(spec, out, "--dask", cluster.scheduler_address, "--python", sys.executable, wait=False, quiet=False)
    counts, running = [], []
    for line in proc.stderr:  # a pipe, as a CI log is: lines, not a bar
        m = re.match(r"(\d+)/(\d+) runs done, (\d+) failed", line)
        if m:
            assert int(m.group(2)) == RUNS, line
            counts.append(int(m.group(1)))
            running.append(proc.poll() is None and not (out / "runs.csv").exists())
    proc.wait(timeout=300)
    assert proc.returncode == 0
    assert counts == sorted(counts) and counts[-1] == RUNS, counts
    assert len(counts) >= 3 and running[0], f"progress lines {counts}, the sweep still running at the first: {running[:1]}"
