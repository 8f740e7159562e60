#!/usr/bin/env bash
# The main job on the embedded default vehicle: set-up, release build, then `wheelload demo`: the default FMU
# exported to out/wheelload.fmu (linux64 for glibc 2.17 and win64), and the whole measurement loop on an embedded bench record with a hidden
# effect (compare, diagnose, refit with the named effect, out/report.html, out/fitted_vehicle.toml, figures
# in out/demo.json). Then the ISO 7401 step steer simulated natively (out/iso7401_step.csv and .json) and the
# exported FMU driven through fmpy with the same inputs.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
bash scripts/setup.sh >/dev/null
cargo build --release --quiet
bash scripts/build-fmu-binaries.sh >/dev/null 2>&1 || echo "note: the portable FMU libraries did not build; out/wheelload.fmu carries this machine's linux64 library only" >&2
mkdir -p out
./target/release/wheelload demo --out out --json out/demo.json
./target/release/wheelload simulate --maneuver iso7401_step --sample-rate 1000 --quiet --out out/iso7401_step.csv --json out/iso7401_step.json
.venv/bin/python scripts/fmu_demo.py out/wheelload.fmu out/iso7401_step.csv
