#!/usr/bin/env bash
# loadhq bode: the phase branch (--phase-branch conventional|seed, the default
# by profile) and the Nichols chart (--nichols FILE), issue 14 item 4.
# Usage: cli_bode.sh LOADHQ A7D
set -u
bin=$1; a7d=$2
fails=0; n=0
tmp=$(mktemp -d); out=$tmp/out; err=$tmp/err
trap 'rm -rf "$tmp"' EXIT
. "$(dirname "$0")/clilib.sh" # expect()
py=/usr/bin/python3

check() { # NAME COMMAND: the command succeeds
  n=$((n+1))
  if ! bash -c "$2" >"$tmp/check.out" 2>&1; then
    echo "FAIL: $1: $(head -c 400 "$tmp/check.out")"
    fails=$((fails+1))
  fi
}

case3=(bode "$a7d" --n 1,3 --fcs mechanical,full --out phi --in delta_rp --w 0.01:100:200)

# usage errors: one line, exit 2
expect 2 "--phase-branch: expected conventional or seed (got 'up')" "${case3[@]}" --phase-branch up
expect 2 "--nichols: '$tmp/n.txt': the file name must end in .svg, .png or .pdf" \
  "${case3[@]}" --nichols "$tmp/n.txt"
# a Nichols chart that cannot be written: exit 1, the path and the reason
expect 1 "cannot write '$tmp/no/n.svg'" "${case3[@]}" --nichols "$tmp/no/n.svg"

# the conventional branch (the default without the riemer1984 profile): each
# case's phase at its lowest frequency in (-180, 180]; the seed's branch
# differs from it by whole turns at every point (the same response)
"$bin" "${case3[@]}" --csv >"$tmp/conv.csv" 2>"$err"
"$bin" "${case3[@]}" --csv --phase-branch seed >"$tmp/seed.csv" 2>>"$err"
check "conventional first phases in (-180, 180], seed a whole number of turns away" \
  "$py - '$tmp/conv.csv' '$tmp/seed.csv' <<'PY'
import csv, sys
conv = list(csv.DictReader(open(sys.argv[1])))
seed = list(csv.DictReader(open(sys.argv[2])))
assert len(conv) == len(seed) == 800, len(conv)
first = {}
for c, s in zip(conv, seed):
    assert c['case'] == s['case'] and c['omega_rad_s'] == s['omega_rad_s']
    assert c['magnitude_db'] == s['magnitude_db']
    pc, ps = float(c['phase_deg']), float(s['phase_deg'])
    first.setdefault(c['case'], pc)
    turns = (ps - pc) / 360.0
    assert abs(turns - round(turns)) < 1e-6, (c, s)
assert len(first) == 4 and all(-180 < p <= 180 for p in first.values()), first
# the seed's branch of these cases starts outside or steps by a turn: they differ
assert any(c['phase_deg'] != s['phase_deg'] for c, s in zip(conv, seed))
PY"
# JSON follows the same branch as CSV
check "JSON phases are the CSV's" "\"$bin\" ${case3[*]@Q} --json | $py -c \"
import json, sys, csv
d = json.load(sys.stdin)
rows = list(csv.DictReader(open('$tmp/conv.csv')))
got = [p for c in d['cases'] for p in c['phase_deg']]
assert all(abs(g - float(r['phase_deg'])) <= 1e-9 * max(1, abs(g)) for g, r in zip(got, rows))
\""
# the riemer1984 profile and --seed-figure keep the seed's branch (the thesis
# reproduction unchanged): the same output as --phase-branch seed
check "riemer1984 keeps the seed's branch" "cmp <(\"$bin\" ${case3[*]@Q} --compat riemer1984 --csv) <(\"$bin\" ${case3[*]@Q} --compat riemer1984 --csv --phase-branch seed)"
check "--seed-figure keeps the seed's branch" "cmp <(\"$bin\" bode --seed-figure F16 --csv) <(\"$bin\" bode --seed-figure F16 --csv --phase-branch seed)"
check "--phase-branch conventional overrides the profile" "\"$bin\" bode --seed-figure F16 --csv --phase-branch conventional | $py -c \"
import csv, sys
r = list(csv.DictReader(sys.stdin))
assert -180 < float(r[0]['phase_deg']) <= 180, r[0]
\""

# the Nichols chart: written (no text table then), well-formed SVG; with
# --plot both figures; a symlink at the target is replaced, not followed
check "--nichols writes an SVG and nothing on stdout" "[ -z \"\$(\"$bin\" ${case3[*]@Q} --nichols $tmp/n.svg)\" ] && $py -c \"import sys,xml.etree.ElementTree as E; r=E.parse('$tmp/n.svg').getroot(); assert r.tag.endswith('svg') and len(list(r.iter()))>100\""
check "--nichols with --plot writes both" "\"$bin\" ${case3[*]@Q} --plot $tmp/b.png --nichols $tmp/n.pdf && [ \"\$(head -c 4 $tmp/n.pdf)\" = '%PDF' ] && [ \"\$(head -c 4 $tmp/b.png | tail -c 3)\" = PNG ]"
echo keep >"$tmp/target"
ln -s "$tmp/target" "$tmp/link.svg"
check "--nichols replaces a symlink, never writes through it" "\"$bin\" ${case3[*]@Q} --nichols $tmp/link.svg && [ ! -L $tmp/link.svg ] && [ \"\$(cat $tmp/target)\" = keep ]"

# G(s) = 0 (the speed does not respond to the aileron at 1 g): one line saying so,
# not "not finite"; tf prints no factors of a zero numerator
expect 1 "bode: V does not respond to delta_a at n = 1 g, fcs basic: G(s) = 0" \
  bode "$a7d" --n 1 --out V --in delta_a
check "tf of G = 0 lists no zeros" "\"$bin\" tf \"$a7d\" --n 1 --out V --in delta_a | grep -q '^G(s) = 0' && ! \"$bin\" tf \"$a7d\" --n 1 --out V --in delta_a | grep -q '^numerator'"

echo "$((n-fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
