#!/usr/bin/env bash
# One-time machine set-up for wheelload: system packages for the build (libclang for fmi-sys bindgen,
# a C compiler), headless Chromium for the report's browser test, the FMU libraries' cross toolchains (the
# Windows Rust target, MinGW-w64; zig and cargo-zigbuild from PyPI for the glibc 2.17 Linux library) with wine
# to run the Windows one, and a Python venv with fmpy and pytest for the FMU tests, Dask for the cluster sweeps and
# pyarrow to read the sweep's Parquet table back. Idempotent: safe to run again.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
need_apt=()
command -v cc >/dev/null 2>&1 || need_apt+=(build-essential)
compgen -G '/usr/lib/llvm-*/lib/libclang.so' >/dev/null || compgen -G '/usr/lib/*/libclang-[0-9]*.so.*' >/dev/null || need_apt+=(libclang-dev)
python3 -c 'import venv, ensurepip' >/dev/null 2>&1 || need_apt+=(python3-venv)
command -v chromium >/dev/null 2>&1 || need_apt+=(chromium)
command -v x86_64-w64-mingw32-gcc >/dev/null 2>&1 || need_apt+=(gcc-mingw-w64-x86-64)
command -v wine >/dev/null 2>&1 || need_apt+=(wine wine64)
command -v objdump >/dev/null 2>&1 || need_apt+=(binutils)
if [ ${#need_apt[@]} -gt 0 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${need_apt[@]}"
fi
rustup target list --installed | grep -qx x86_64-pc-windows-gnu || rustup target add x86_64-pc-windows-gnu
venv="$here/.venv"
if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
fi
"$venv/bin/python" -m pip install -q --disable-pip-version-check -r "$here/scripts/requirements.txt"
echo "setup: ok (venv at $venv)"
