#!/usr/bin/env bash
# The library keeps no mutable static state (docs/threads.md): no object of
# libloadhq (the archive's members or the shared library) lies in .data,
# .bss, .tdata, .tbss or a common block.  Constant tables are in .rodata or
# .data.rel.ro.  The one exception is the plot layer's lock around PLplot's
# process-wide state; the others allowed are those the toolchain adds to a
# shared library (crtstuff).
# Usage: scripts/check-static-state.sh LIBRARY...
set -euo pipefail
allowed='^(plplot_lock|completed\.[0-9]+|__dso_handle|__TMC_END__|__odr_asan\..*)$' # __odr_asan.*: AddressSanitizer's one-definition markers of exported globals
bad=0
for lib in "$@"; do
  while read -r name; do
    if ! [[ $name =~ $allowed ]]; then
      echo "$lib: mutable static state: $name" >&2
      bad=1
    fi
  done < <(objdump -t "$lib" | awk '$0 ~ / O / && ($0 ~ /[ \t]\.(data|bss|tdata|tbss)[ \t]/ || $0 ~ /\*COM\*/) {print $NF}')
done
exit $bad
