#!/usr/bin/env bash
# The whole test suite on a fresh machine: set-up (system packages, Python venv with fmpy), then the Rust tests
# (release build: the vehicle tests simulate tens of seconds of driving) and the Python FMU tests.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
cd "$here"
bash scripts/setup.sh
# Build first: `cargo test` leaves the FMU binary (the cdylib) only under target/release/deps.
cargo build --release
# The FMU libraries every export ships (linux64 for glibc 2.17, win64), which the platform tests check.
bash scripts/build-fmu-binaries.sh
cargo test --release --all-targets
if compgen -G "tests/*.py" >/dev/null || compgen -G "scripts/test_*.py" >/dev/null; then
  .venv/bin/python -m pytest -q tests scripts
fi
