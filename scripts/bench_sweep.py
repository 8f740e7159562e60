"""Sweep throughput: runs per second on 1 and 2 local workers and through a dask.distributed LocalCluster of 2
worker processes, and the distribution layer's overhead per run as a share of the run.

    .venv/bin/python scripts/bench_sweep.py [--runs 24] [--duration 10]

The sweep: ISO 8608 class C roads of `--duration` s at 80 km/h, one seed per run. On the cluster, a sweep of two
runs of 10 ms of driving gives the fixed cost (starting the driver, importing Dask, connecting); the overhead per
run is what a run costs beyond the same run on one local worker, the fixed cost taken off:
((wall time - fixed) x workers) / runs - one local run. It is split into what the cluster's own processes
(scheduler, nannies, workers, driver) cost a run by sharing the machine's cores (the local two-worker sweep run
again while the idle cluster is up) and the rest: scheduling, process starts, shipping rows. The cluster is
measured with Dask's worker profiler on (its default) and off."""

import argparse
import os
import subprocess
import sys
import tempfile
import time

import dask
from dask.distributed import LocalCluster

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "wheelload")


def timed(args):
    t = time.perf_counter()
    subprocess.run(args, check=True, capture_output=True)
    return time.perf_counter() - t


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--runs", type=int, default=24)
    p.add_argument("--duration", type=float, default=10.0)
    a = p.parse_args()
    with tempfile.TemporaryDirectory() as d:
        spec = os.path.join(d, "spec.toml")
        seeds = ", ".join(str(s) for s in range(1, a.runs + 1))
        with open(spec, "w") as f:
            f.write(f'maneuvers = ["iso8608_road"]\n[design]\nkind = "full_factorial"\n'
                    f'[factors."maneuver.duration"]\nvalues = [{a.duration}]\n[factors."maneuver.road.seed"]\nvalues = [{seeds}]\n')
        tiny = os.path.join(d, "tiny.toml")
        with open(tiny, "w") as f:
            f.write('maneuvers = ["iso8608_road"]\n[design]\nkind = "full_factorial"\n'
                    '[factors."maneuver.duration"]\nvalues = [0.01]\n[factors."maneuver.road.seed"]\nvalues = [1, 2]\n')
        sweep = lambda out, *extra, spec=spec: [BIN, "sweep", spec, "--out", os.path.join(d, out), "--quiet", *extra]
        one = timed(sweep("one", "--workers", "1"))
        two = timed(sweep("two", "--workers", "2"))
        measured = {}
        for profiler in (True, False):
            # Dask's statistical profiler samples each worker thread every 10 ms; the tasks here wait on a
            # subprocess, so it has nothing to find and only takes the cores' time.
            with dask.config.set({"distributed.worker.profile.enabled": profiler}):
                with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
                    on = ("--dask", c.scheduler_address, "--python", sys.executable)
                    tag = "profiled" if profiler else "unprofiled"
                    timed(sweep(f"warm-{tag}", *on, spec=tiny))  # ships the binary once
                    fixed = timed(sweep(f"fixed-{tag}", *on, spec=tiny))
                    cluster = timed(sweep(f"dask-{tag}", *on))
                    beside = timed(sweep(f"beside-{tag}", "--workers", "2"))
            measured[profiler] = (fixed, cluster, beside)
    per_run = one / a.runs
    print(f"{a.runs} runs of a {a.duration:g} s ISO 8608 road, {per_run:.3f} s each on one worker")
    print(f"local, 1 worker:        {a.runs / one:6.2f} runs/s")
    print(f"local, 2 workers:       {a.runs / two:6.2f} runs/s ({one / two:.2f}x one)")
    for profiler, (fixed, cluster, beside) in measured.items():
        overhead = (cluster - fixed) * 2 / a.runs - per_run
        shared = beside * 2 / a.runs - per_run
        print(f"LocalCluster, 2 worker processes, worker profiler {'on (Dask default)' if profiler else 'off'}:")
        print(f"  {a.runs / cluster:6.2f} runs/s ({one / cluster:.2f}x one)")
        print(f"  fixed cost {fixed:.2f} s per sweep (driver start, Dask import, connection)")
        print(f"  overhead per run {overhead * 1e3:.1f} ms ({100 * overhead / per_run:.1f} % of a run), of which")
        print(f"    the cluster's processes sharing the cores {shared * 1e3:.1f} ms (two local workers beside the idle cluster)")
        print(f"    the distribution itself {(overhead - shared) * 1e3:.1f} ms ({100 * (overhead - shared) / per_run:.1f} % of a run)")

if __name__ == "__main__":
    main()
