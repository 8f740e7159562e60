#!/bin/sh
# Linker of the FMU libraries (scripts/build-fmu-binaries.sh): the export list Rust writes for the cdylib (a
# version script on ELF, a .def file for MinGW) names every `#[no_mangle]` function of every crate linked in,
# fmi-sys' `callback_log` (its importer-side logger) among them. An FMU exports the fmi2 functions only, so the
# list is cut to those before the real linker ($WHEELLOAD_LINKER, a command with its arguments) runs. Only the
# wheelload library is touched: a proc-macro's list is left as it is.
set -eu
out=""
prev=""
for a in "$@"; do
  [ "$prev" = "-o" ] && out="$a"
  prev="$a"
done
case "$(basename "$out")" in
  libwheelload*.so | wheelload*.dll)
    for a in "$@"; do
      case "$a" in
        -Wl,--version-script=*) list="${a#-Wl,--version-script=}" ;;
        *.def) list="${a#-Wl,}" ;;
        *) continue ;;
      esac
      # A line that is one symbol name (`name;` in a version script, `"name"` in a .def file) and not an fmi2
      # function goes.
      sed -i -E '/^[[:space:]]*"?fmi2[A-Za-z0-9_]*"?;?[[:space:]]*$/b; /^[[:space:]]*"?[A-Za-z_][A-Za-z0-9_]*"?;?[[:space:]]*$/{/^[[:space:]]*(EXPORTS|LIBRARY)[[:space:]]*$/b; d}' "$list"
    done
    ;;
esac
# shellcheck disable=SC2086
exec ${WHEELLOAD_LINKER:?WHEELLOAD_LINKER names the real linker} "$@"
