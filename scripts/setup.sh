#!/usr/bin/env bash
# One-time machine set-up for wheelload: system packages for the build (libclang for fmi-sys bindgen,
# a C compiler), headless Chromium for the report's browser test, and a Python venv with fmpy and pytest for
# the FMU tests. Idempotent: safe to run again.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
need_apt=()
command -v cc >/dev/null 2>&1 || need_apt+=(build-essential)
compgen -G '/usr/lib/llvm-*/lib/libclang.so' >/dev/null || compgen -G '/usr/lib/*/libclang-[0-9]*.so.*' >/dev/null || need_apt+=(libclang-dev)
python3 -c 'import venv, ensurepip' >/dev/null 2>&1 || need_apt+=(python3-venv)
command -v chromium >/dev/null 2>&1 || need_apt+=(chromium)
if [ ${#need_apt[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${need_apt[@]}"
fi
venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$here/scripts/requirements.txt"
echo "setup: ok (venv at $venv)"
