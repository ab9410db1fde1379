#!/usr/bin/env bash
# Set up, build, and run the main job on the embedded A-7D data: the modal
# analysis at 1, 2 and 3 g of the basic aircraft and of the mechanical and
# fully augmented flight control configurations (seed Table 3-1), first with
# loadhq's default (correct) physics, then as the thesis computed it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/build.sh" >/dev/null
"$root/build/loadhq" modes "$root/data/a7d.yaml" --n 1,2,3 --fcs basic,mechanical,full
echo
"$root/build/loadhq" modes "$root/data/a7d.yaml" --n 1,2,3 --fcs basic,mechanical,full \
    --compat riemer1984
