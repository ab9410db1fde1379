#!/usr/bin/env bash
# Output the CLI cannot write is an error, and data strings cannot inject
# into exported files (issue 9 items 2, 3, 10):
#  - every verb that prints, with stdout on a full device (/dev/full), exits 1
#    with one line on stderr giving the system's reason;
#  - --plot: a missing or unwritable directory exits 1 with the reason; a
#    symlink at the target is replaced, the file it points to untouched; on a
#    full filesystem (a 64 KiB tmpfs, when this runs as root and may mount)
#    the previous figure stays and nothing else is left;
#  - a hostile aircraft name and units (newline, system(...), quotes, commas,
#    PLplot's '#') cannot start a line of code in linearize --format m, CSV
#    parses into the right columns, and figures are complete;
#  - exit codes: usage errors (wrong whatever the data) are 2.
# Usage: cli_output_errors.sh LOADHQ A7D FLIGHTTEST
set -u
bin=$1; a7d=$2; ftdata=$3
fails=0; n=0
tmp=$(mktemp -d)
mnt=""
cleanup() {
  [ -n "$mnt" ] && umount "$mnt" 2>/dev/null
  chmod -R u+w "$tmp" 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
out=$tmp/out; err=$tmp/err

fail() { echo "FAIL: $*"; fails=$((fails+1)); }

. "$(dirname "$0")/clilib.sh" # expect()

full() { # args...: stdout on /dev/full -> 1, one line naming stdout and the reason
  n=$((n+1))
  "$bin" "$@" >/dev/full 2>"$err"; local got=$?
  local lines; lines=$(wc -l <"$err")
  if [ "$got" -ne 1 ] || [ "$lines" -ne 1 ] ||
     ! grep -qF "loadhq: <standard output>: write error: No space left on device" "$err"; then
    fail "loadhq $* >/dev/full -> status $got, $lines stderr line(s): $(head -c 300 "$err")"
  fi
}

check() { n=$((n+1)); if ! eval "$2"; then fail "$1"; fi; }

# --- stdout on a full device, every verb that prints ---------------------
full --help
full --version
full trim --help
full trim "$a7d" --n 1,2
full trim "$a7d" --n 1,2 --csv
full trim "$a7d" --n 1,2 --json
for f in text json csv m; do full linearize "$a7d" --n 2 --format $f; done
full linearize "$a7d" --n 2 --fcs full --format m
full modes "$a7d" --n 1,2
full modes "$a7d" --n 1,2 --json
full trim "$(dirname "$a7d")/f104a.yaml" --condition all --json  # the held-back runs (verb.c)
full modes "$(dirname "$a7d")/f104a.yaml" --condition all --n 2
full eigvec "$a7d"
full eigvec "$a7d" --json
full tf "$a7d" --out q --in delta_e
full tf "$a7d" --out q --in delta_e --json
full bode "$a7d" --out q --in delta_e
full bode "$a7d" --out q --in delta_e --csv
full bode "$a7d" --out q --in delta_e --json
full hqparams "$a7d"
full hqparams "$a7d" --json
full hq "$a7d"
full hq "$a7d" --json
full flighttest "$a7d" --data "$ftdata"
full flighttest "$a7d" --data "$ftdata" --json
full gains "$a7d" --fcs full
full gains "$a7d" --fcs full --json
full sim "$a7d" --preset pitch-doublet --csv
full sim "$a7d" --preset pitch-doublet --json
full nltrim "$a7d" --n 1,2
full nltrim "$a7d" --n 1,2 --csv
full nltrim "$a7d" --json
full nllinearize "$a7d" --format m
full nlsim "$a7d" --preset roll-quarter --duration 2
full nlsim "$a7d" --preset roll-quarter --duration 2 --csv

# --- figures --------------------------------------------------------------
svgok() { python3 -c "import sys,xml.etree.ElementTree as E; r=E.parse(sys.argv[1]).getroot(); assert r.tag.endswith('svg')" "$1"; }
expect 1 "plot: cannot write '$tmp/nodir/f.svg': No such file or directory" \
  modes "$a7d" --plot "$tmp/nodir/f.svg"
: >"$tmp/afile"
expect 1 "plot: cannot write '$tmp/afile/f.svg': Not a directory" \
  bode "$a7d" --out q --in delta_e --plot "$tmp/afile/f.svg"
if [ "$(id -u)" -ne 0 ]; then # root writes anywhere
  mkdir "$tmp/ro" && chmod 555 "$tmp/ro"
  expect 1 "plot: cannot write '$tmp/ro/f.svg': Permission denied" \
    sim "$a7d" --preset pitch-doublet --plot "$tmp/ro/f.svg"
fi
# a symlink at the target is replaced by the figure; its target is untouched
mkdir "$tmp/links"
echo keep >"$tmp/links/other.txt"
ln -s other.txt "$tmp/links/f.svg"
check "--plot over a symlink leaves the linked file" \
  "\"$bin\" modes \"$a7d\" --n 1,2 --plot $tmp/links/f.svg 2>/dev/null && [ \"\$(cat $tmp/links/other.txt)\" = keep ] && [ ! -L $tmp/links/f.svg ] && svgok $tmp/links/f.svg"
check "--plot leaves no temporary" "[ \$(ls -A $tmp/links | wc -l) -eq 2 ]"
for ext in png pdf; do
  check "--plot .$ext is complete" "\"$bin\" modes \"$a7d\" --plot $tmp/links/m.$ext 2>/dev/null && [ -s $tmp/links/m.$ext ]"
done
# a full filesystem: mount a 16 KiB tmpfs if allowed (root in a sandbox); the figure
# below is 36 KB since its SVG is compacted (docs/figures.md, Size), 213 KB before
mkdir "$tmp/small"
if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=16k tmpfs "$tmp/small" 2>/dev/null; then
  mnt=$tmp/small
  echo old >"$mnt/b.svg"
  expect 1 "plot: cannot write '$mnt/b.svg': No space left on device" \
    bode "$a7d" --out q --in delta_e --w 0.01:100:2000 --plot "$mnt/b.svg"
  check "a failed figure keeps the previous file and leaves no temporary" \
    "[ \"\$(cat $mnt/b.svg)\" = old ] && [ \$(ls -A $mnt | wc -l) -eq 1 ]"
  n=$((n+1))
  "$bin" sim "$a7d" --preset pitch-doublet --duration 200 --csv >"$mnt/s.csv" 2>"$err"
  got=$?
  if [ "$got" -ne 1 ] || ! grep -qF "write error: No space left on device" "$err"; then
    fail "sim CSV on a full filesystem -> status $got: $(head -c 200 "$err")"
  fi
else
  echo "note: cannot mount a tmpfs (not root or not allowed): full-filesystem figure case skipped"
fi

# --- hostile data strings --------------------------------------------------
# name: newline + Octave code, quotes, commas, PLplot escapes; units likewise;
# a block renamed to start with '-' (a spreadsheet formula in CSV)
hostile=$tmp/hostile.yaml
sed -e "s|^name: .*|name: \"A-7D\\\\nsystem('touch PWNED') % \\\\\"q\\\\\", 'x', #( #[ ##\\\\r\\\\nB = 0\"|" \
    -e "s|unit: in,|unit: \"in]\\\\nsystem('id')\\\\n%\",|" \
    -e "s|delta_ep: lb |delta_ep: \"lb\\\\r\\\\nA=1;\" |" \
    -e "s|delta_r8|-r8|g" "$a7d" >"$hostile"
check "the hostile package loads" "\"$bin\" modes \"$hostile\" --fcs full >/dev/null"
mok() { # FILE: every line a comment, the matrices, or a cell array of string literals
  python3 - "$1" <<'EOF'
import re, sys
lines = open(sys.argv[1], encoding='utf-8').read().split('\n')
assert lines[-1] == '', 'no final newline'
num = r'-?(\d+\.?\d*|\.\d+)(e[-+]?\d+)?'
# issue 14 item 5: C, D and the names as cell arrays; a name is only ever inside a
# single-quoted literal ('' a quote, a control character spliced in as char(N))
lit = r"'(?:[^'\n]|'')*'"
strx = r"(?:%s|\[%s(?: char\(\d+\) %s)*\])" % (lit, lit, lit)
cell = r"(states|state_units|inputs|input_units) = \{%s(, %s)*\};" % (strx, strx)
ok = re.compile(r'^(%.*|[AB] = \[|\];|( ' + num + r')+;|C = eye\(\d+\);|D = zeros\(\d+, \d+\);|'
                + cell + r'|outputs = states;|output_units = state_units;)$')
bad = [l for l in lines[:-1] if not ok.match(l)]
assert not bad, bad
assert sum(l.startswith('%') for l in lines) == 6, 'six comment lines'
assert 'system' in lines[0] and '\\n' in lines[0], lines[0]
EOF
}
for v in linearize nllinearize; do
  check "$v --format m: a data string never starts a line" \
    "\"$bin\" $v \"$hostile\" --n 2 --fcs full --format m >$tmp/$v.m && mok $tmp/$v.m"
done
if command -v octave >/dev/null 2>&1; then
  check "octave runs the exported script without executing the name" \
    "(cd $tmp && octave --no-gui --quiet --eval \"run('$tmp/linearize.m'); assert(size(A,1)==17)\" >/dev/null 2>&1) && [ ! -e $tmp/PWNED ] && [ ! -e $tmp/PWNED2 ]"
fi
csvok() { # FILE: rows of 2+17 then 2+3 columns, the formula-like name neutralised
  python3 - "$1" <<'EOF'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline='')))
assert len(rows) == 2 * (1 + 17), len(rows)
for r in rows[:18]:
    assert len(r) == 2 + 17, r
for r in rows[18:]:
    assert len(r) == 2 + 3, r
assert rows[0][-1] == "'-r8" and rows[17][1] == "'-r8", (rows[0][-1], rows[17][1])
EOF
}
check "linearize --format csv parses into columns" \
  "\"$bin\" linearize \"$hostile\" --n 2 --fcs full --format csv >$tmp/lin.csv && csvok $tmp/lin.csv"
check "sim --csv header parses, '-r8' neutralised" \
  "\"$bin\" sim \"$hostile\" --fcs full --preset pitch-doublet --duration 1 >$tmp/sim.csv && python3 -c \"import csv,sys; r=list(csv.reader(open('$tmp/sim.csv'))); assert all(len(x)==len(r[0]) for x in r) and \\\"'-r8\\\" in r[0] and len(r[0])==1+17+5, r[0]\""
# PLplot reads '#(' as the start of a character number: before the fix the
# figure came out as 0 bytes with exit 0
check "a name with PLplot escapes gives a complete figure" \
  "\"$bin\" sim \"$hostile\" --preset pitch-doublet --plot $tmp/h.svg 2>$err && [ ! -s $err ] && svgok $tmp/h.svg"
check "a unit with a newline in a strip chart" \
  "\"$bin\" sim \"$hostile\" --fcs full --preset pitch-doublet --plot $tmp/h2.svg 2>$err && [ ! -s $err ] && svgok $tmp/h2.svg"
check "hostile name in a pole map, CAP chart and Argand diagram" \
  "\"$bin\" modes \"$hostile\" --n 1,2 --plot $tmp/h3.svg && \"$bin\" hq \"$hostile\" --n 1,2 --plot $tmp/h4.svg && \"$bin\" eigvec \"$hostile\" --mode short_period --plot $tmp/h5.svg && svgok $tmp/h3.svg && svgok $tmp/h4.svg && svgok $tmp/h5.svg"

# --- exit codes: 2 for an option wrong whatever the data --------------------
expect 2 "--dt and --duration: the duration must hold 1 to 1e6 steps" nlsim "$a7d" --preset roll-quarter --dt 100
expect 2 "--dt and --duration: the duration must hold 1 to 1e6 steps" sim "$a7d" --input step --on delta_e --magnitude 1 --dt 100
expect 2 "--dt and --duration: the duration must hold 1 to 1e6 steps" sim "$a7d" --preset pitch-doublet --duration 1e9
expect 2 "--dt: expected a positive time in s (got '0')" sim "$a7d" --preset pitch-doublet --dt 0
expect 2 "--duration: expected a positive time in s (got '-1')" nlsim "$a7d" --preset roll-quarter --duration -1
expect 2 "--period: expected a positive time in s (got '-1')" sim "$a7d" --input pulse --on delta_e --magnitude 1 --period -1
expect 2 "--plot: 'f.bmp': the file name must end in .svg, .png or .pdf" modes "$a7d" --plot f.bmp
expect 2 "--plot: 'f.txt': the file name must end in .svg, .png or .pdf" sim "$a7d" --preset pitch-doublet --plot f.txt
expect 2 "--mode chooses the mode of --plot" eigvec "$a7d" --mode nosuch
expect 1 "cannot open the file: No such file or directory" flighttest "$a7d" --data "$tmp/nosuch.yaml"
expect 1 "cannot open the file: No such file or directory" modes "$tmp/nosuch.yaml"
expect 1 "not a regular file (a directory)" trim "$tmp"

echo "$n checks, $fails failed"
[ "$fails" -eq 0 ]
