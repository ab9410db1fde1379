#!/usr/bin/env bash
# Set up, build, and run the main job on the embedded A-7D data: the whole
# analysis as report/index.html (trim, matrices, Table 3-1, eigenvectors,
# Bode figures F1-F46, time histories, MIL-F-8785C levels, flight test, and
# the differences from the thesis), then the modal characteristics of the
# basic, mechanical and fully augmented aircraft at 1, 2 and 3 g on the terminal.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh" >/dev/null
"$root/build/loadhq" report "$root/data/a7d.yaml" --out "$root/report"
"$root/build/loadhq" modes "$root/data/a7d.yaml" --n 1,2,3 --fcs basic,mechanical,full
