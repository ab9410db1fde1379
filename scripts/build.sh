#!/usr/bin/env bash
# Install dependencies, configure and build loadhq (warnings are errors).
# Usage: scripts/build.sh [--sanitize]   -> build/ or build-asan/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/deps.sh"
dir="$root/build"
opts=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DLOADHQ_WERROR=ON)
if [ "${1:-}" = "--sanitize" ]; then
  dir="$root/build-asan"
  opts=(-DCMAKE_BUILD_TYPE=Debug -DLOADHQ_WERROR=ON -DLOADHQ_SANITIZE=ON)
fi
cmake -S "$root" -B "$dir" "${opts[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)"
