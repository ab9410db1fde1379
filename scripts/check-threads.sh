#!/usr/bin/env bash
# test_threads under ThreadSanitizer (docs/threads.md): the library and that
# test built with -fsanitize=thread in build-tsan/, then run; any report fails.
# OpenBLAS is held to one thread: its pool hands work over by spinning on
# flags that an uninstrumented library cannot show TSan, so with the pool on
# TSan reports its reads of the caller's stack (a false race, not ours).
# Usage: scripts/check-threads.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir="$root/build-tsan"
cmake -S "$root" -B "$dir" -DLOADHQ_WERROR=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build "$dir" -j"$(nproc)" --target test_threads >/dev/null
OPENBLAS_NUM_THREADS=1 \
  TSAN_OPTIONS="halt_on_error=1 exitcode=66 suppressions=$root/tests/tsan.supp" CMOCKA_MESSAGE_OUTPUT=stdout \
  "$dir/tests/test_threads"
