"""The sweep's Parquet table read by pyarrow (a reader not written here) holds what its CSV table holds: the same
columns in the same order, integers as INT64, text as strings, every number equal to the CSV's decimal, and
nulls where a failed run has no metrics."""

import csv
import os
import subprocess

import pyarrow.parquet as pq

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.path.join(ROOT, "target", "release", "wheelload")

SPEC = """maneuvers = ["ride_bump", "iso7401_step"]
[design]
kind = "full_factorial"
[factors."effects.strut_friction.enabled"]
values = [1]
[factors."effects.strut_friction.lugre.coulomb"]
values = [100.0, 1000.0]
[factors."maneuver.initial_speed"]
values = [12.0, 20.0]
"""


def test_the_parquet_table_is_the_csv_table_with_types(tmp_path):
    spec = tmp_path / "spec.toml"
    spec.write_text(SPEC)
    out = tmp_path / "out"
    done = subprocess.run([BIN, "sweep", str(spec), "--out", str(out), "--quiet"], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(out / "runs.csv", newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = list(reader)
    table = pq.read_table(out / "runs.parquet")
    assert table.column_names == header
    assert str(table.schema.field("run").type) == "int64" and str(table.schema.field("maneuver").type) == "string"
    assert str(table.schema.field("wheel.FL.Fz.peak").type) == "double"
    data = table.to_pylist()
    assert len(data) == len(rows) == 8
    for got, want in zip(data, rows):
        for name, text in zip(header, want):
            value = got[name]
            if value is None:
                assert text == "", (name, text)
            elif isinstance(value, float):
                assert value == float(text), (name, value, text)
            else:
                assert str(value) == text, (name, value, text)
    failed = [r for r in data if r["status"] == "failed"]
    assert len(failed) == 4 and all(r["wheel.FL.Fz.peak"] is None and "coulomb" in r["error"] for r in failed)
    # A column only one manoeuvre's metrics have is null on the other's rows.
    step_only = next(c for c in header if c.startswith("iso7401_step."))
    assert all((r[step_only] is None) == (r["maneuver"] != "iso7401_step" or r["status"] == "failed") for r in data)
