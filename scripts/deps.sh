#!/usr/bin/env bash
# Install the Debian packages loadhq builds and tests with (idempotent:
# only what is missing is installed; needs root or sudo when something is).
# OpenMPI: `mpirun -n K loadhq sweep` (issue 13); a build without it runs one rank.
# groff-base: the man page is checked by formatting it (tests/cli_man.sh).
set -euo pipefail
pkgs=(gcc make cmake pkg-config liblapacke-dev libopenblas-dev libgsl-dev libfyaml-dev
      libcmocka-dev libplplot-dev plplot-driver-cairo python3 openmpi-bin libopenmpi-dev
      groff-base)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "loadhq: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
