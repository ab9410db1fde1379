#!/usr/bin/env bash
# Presets are data (issue 10 item 5): sim and nlsim --preset fly what the
# package's presets: section and flight_control.simulate_as say, checked
# against the same input given by hand; a package without presets is a
# usage error naming the file; a malformed preset names its field.
# Usage: cli_presets.sh LOADHQ TESTDIR A7D
set -u
bin=$1; dir=$2; a7d=$3
fails=0; n=0
out=$(mktemp); err=$(mktemp); tmp=$(mktemp -d)
trap 'rm -rf "$out" "$err" "$tmp"' EXIT

. "$(dirname "$0")/clilib.sh" # expect()
check() { n=$((n+1)); if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); fi; }

# the preset's size is the file's: 5 lb in data/a7d.yaml, 7 in an edited copy,
# each equal to the hand-given doublet of that size at the same period
sed 's/     magnitude: 5, surface_magnitude_deg: 5, period: short_period}/     magnitude: 7, surface_magnitude_deg: 5, period: short_period}/' \
    "$a7d" >"$tmp/seven.yaml"
"$bin" sim "$a7d" --n 2 --fcs full --preset pitch-doublet --period 2 >"$tmp/p5.csv"
"$bin" sim "$a7d" --n 2 --fcs full --input doublet --on delta_ep --magnitude 5 --period 2 >"$tmp/m5.csv"
"$bin" sim "$tmp/seven.yaml" --n 2 --fcs full --preset pitch-doublet --period 2 >"$tmp/p7.csv"
"$bin" sim "$a7d" --n 2 --fcs full --input doublet --on delta_ep --magnitude 7 --period 2 >"$tmp/m7.csv"
check "sim pitch-doublet = a 5 lb doublet on delta_ep" "cmp -s $tmp/p5.csv $tmp/m5.csv"
check "the edited file's pitch-doublet = a 7 lb doublet" "cmp -s $tmp/p7.csv $tmp/m7.csv"
check "the edit changed the response" "! cmp -s $tmp/p5.csv $tmp/p7.csv"

# simulate_as: full flies as cas-no-ay while the pedal doublet is in (2 x 10
# samples of 0.1 s at a 2 s period, rows 1-20 of the CSV after its header),
# full after it; without simulate_as, full throughout (the hand-given doublet)
"$bin" sim "$a7d" --n 2 --fcs full --preset rudder-doublet --period 2 >"$tmp/r.csv"
"$bin" sim "$a7d" --n 2 --fcs cas-no-ay --input doublet --on delta_rp --magnitude 20 --period 2 >"$tmp/rn.csv"
"$bin" sim "$a7d" --n 2 --fcs full --input doublet --on delta_rp --magnitude 20 --period 2 >"$tmp/rf.csv"
check "rudder-doublet under full: cas-no-ay while the pedal is in" \
  "cmp -s <(head -21 $tmp/r.csv) <(head -21 $tmp/rn.csv)"
check "... and not afterwards" "! cmp -s $tmp/r.csv $tmp/rn.csv"
grep -v '^  simulate_as:\|^    full: cas-no-ay' "$a7d" >"$tmp/nosa.yaml"
"$bin" sim "$tmp/nosa.yaml" --n 2 --fcs full --preset rudder-doublet --period 2 >"$tmp/r0.csv"
check "without simulate_as the preset flies full throughout" "cmp -s $tmp/r0.csv $tmp/rf.csv"

# nlsim's rudder doublet is on the pedal (the one input-selection rule, not the
# aileron stick whose interconnect gain to the rudder is larger)
check "nlsim rudder-doublet under full drives delta_rp" \
  "\"$bin\" nlsim \"$a7d\" --n 2 --fcs full --preset rudder-doublet --duration 1 | grep -q '^input: rudder-doublet on delta_rp, 20 lb'"

# no presets, an unknown name, a malformed preset
expect 2 "navion.yaml: presets: the file defines no sim presets" sim "$dir/data/navion.yaml" --preset step-aileron
expect 2 "--preset: 'pitch' is not roll-quarter, roll-half, roll-full, pitch-doublet or rudder-doublet" nlsim "$a7d" --preset pitch
sed 's/kind: doublet, surface: delta_e, input: delta_ep,/kind: wiggle, surface: delta_e, input: delta_ep,/' "$a7d" >"$tmp/bad1.yaml"
expect 1 "presets.pitch-doublet.kind: expected step, pulse, doublet or initial" sim "$tmp/bad1.yaml" --preset bank-20
sed 's/input: delta_ep,$/input: delta_xp,/' "$a7d" >"$tmp/bad2.yaml"
expect 1 "presets.pitch-doublet.input: 'delta_xp' is not a pilot input" sim "$tmp/bad2.yaml" --preset bank-20
sed 's/    full: cas-no-ay /    full: autopilot /' "$a7d" >"$tmp/bad3.yaml"
expect 1 "flight_control.simulate_as.full: 'autopilot' is not a configuration" sim "$tmp/bad3.yaml" --preset bank-20
# a preset name names figure files and is typed after --preset: a name that
# HTML, a URL or a path would read is refused where the package is read
for bad in 'p<script>' 'a/b' 'st&ep' 'x#y' 'pitch doublet'; do
  sed "s|name: pitch-doublet,|name: '${bad//&/\\&}',|" "$a7d" >"$tmp/bad4.yaml" # & is sed's match
  expect 1 "presets[0].name: '$bad' may hold only letters, digits, '_' and '-'" sim "$tmp/bad4.yaml" --preset bank-20
done

echo "$((n - fails))/$n preset checks passed"
[ "$fails" -eq 0 ]
