#!/usr/bin/env bash
# The FMU libraries an export ships: linux64 linked against glibc 2.17 (cargo-zigbuild, zig from the venv), so it
# loads on RHEL 7/8/9, SLES 12/15 and every newer Linux, and win64 (Debian's MinGW-w64). Both stripped (profile
# `fmu`) and exporting the fmi2 functions only (scripts/fmu-link.sh). `wheelload export` finds them at
#   target/x86_64-unknown-linux-gnu/fmu/libwheelload.so
#   target/x86_64-pc-windows-gnu/fmu/wheelload.dll
# Needs what scripts/setup.sh installs (the Windows Rust target, MinGW-w64, ziglang and cargo-zigbuild).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
venv="$here/.venv"
export PATH="$venv/bin:$PATH"
link="$here/scripts/fmu-link.sh"
# zig names its library directory relative to the working directory when that lies above it (the venv is in the
# repository), and bindgen, run from another directory, then misses zig's libc headers: build from elsewhere.
cd "$(mktemp -d)"
WHEELLOAD_LINKER="cargo-zigbuild zig cc -- -g -fno-sanitize=all -target x86_64-linux-gnu.2.17" \
  CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_LINKER="$link" \
  cargo zigbuild --manifest-path "$here/Cargo.toml" --profile fmu --lib --target x86_64-unknown-linux-gnu.2.17
# bindgen's libclang finds MinGW's headers but not the compiler's own (mm_malloc.h): take GCC's.
WHEELLOAD_LINKER=x86_64-w64-mingw32-gcc CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER="$link" \
  BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu="-isystem $(x86_64-w64-mingw32-gcc -print-file-name=include)" \
  cargo build --manifest-path "$here/Cargo.toml" --profile fmu --lib --target x86_64-pc-windows-gnu
echo "FMU binaries: linux64 (glibc 2.17) and win64 under $here/target"
