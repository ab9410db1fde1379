#!/usr/bin/env bash
# Text outputs that read well (issue 14 item 5): headers with units, tf's
# factored forms, linearize --format m, modes' explanations, sim's summary
# and the one range syntax; each number checked against an independent
# reference (cli_text.py says which).  Usage: cli_text.sh LOADHQ TESTDIR A7D
set -u
bin=$1; dir=$2; a7d=$3
data=$(dirname "$a7d")
fails=0; n=0
out=$(mktemp); err=$(mktemp); tmp=$(mktemp -d)
trap 'rm -rf "$out" "$err" "$tmp"' EXIT
. "$dir/clilib.sh" # expect()
check() { n=$((n+1)); if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); fi; }
py() { python3 "$dir/cli_text.py" "$@"; }

# 1. headers: lower case, the unit in parentheses
"$bin" hqparams "$a7d" --n 1,3 --fcs mechanical >"$tmp/hqp.txt"
check "hqparams: n/alpha (g/rad), no N/A" "grep -qF 'n/alpha (g/rad)' $tmp/hqp.txt && ! grep -qF 'N/A' $tmp/hqp.txt"
check "hqparams: every header has its unit" "grep -qF '1/T_theta2 (1/s)' $tmp/hqp.txt && grep -qF 'CAP (1/(s^2 g))' $tmp/hqp.txt"
# the n/alpha column is the library's value (hqparams --json, 2 decimals printed)
check "hqparams: n/alpha under its header" "\"$bin\" hqparams \"$a7d\" --n 1,3 --fcs mechanical --json | python3 -c \"
import json,sys; d=json.load(sys.stdin); rows=[l.split() for l in open('$tmp/hqp.txt') if l.split() and l.split()[0] in ('1','3')]
assert [abs(float(r[3])-c['n_alpha_g_rad'])<=0.005 for r,c in zip(rows,d['cases'])]==[True,True], rows\""
"$bin" bode "$a7d" --out q --in delta_e --w 0.1:10:5 >"$tmp/bode.txt"
check "bode: omega (rad/s), mag (dB), phase (deg)" "grep -qF 'omega (rad/s)' $tmp/bode.txt && grep -qF 'mag (dB)' $tmp/bode.txt && grep -qF 'phase (deg)' $tmp/bode.txt && ! grep -q 'OMEGA\|(DB)' $tmp/bode.txt"
check "hq: lower-case headers" "\"$bin\" hq \"$a7d\" --n 2 | grep -q '^  criterion  *paragraph  *quantity  *value  *level  *decided by'"

# 2. tf: the factored forms evaluated against bode's Hessenberg response
for c in "--n 3 --fcs full --out alpha --in delta_ep:4" "--n 1 --out phi --in delta_a:4" "--n 2 --out n_z --in delta_e:0" "--n 1 --out beta --in delta_r:4" "--n 1 --out q --in delta_e:4"; do
  args=${c%:*}; nc=${c##*:}
  "$bin" tf "$a7d" $args >"$tmp/tf.txt"
  "$bin" bode "$a7d" $args --w 0.05:30:9 --json >"$tmp/tf-bode.json"
  check "tf $args: G(s) forms agree with bode" "py tf_vs_bode $tmp/tf.txt $tmp/tf-bode.json $nc"
done
"$bin" tf "$a7d" --n 3 --fcs full --out alpha --in delta_ep >"$tmp/tf.txt"
# q/delta_e has a zero at the origin (theta = q/s integrates it): s, after the gain of --json
"$bin" tf "$a7d" --n 1 --out q --in delta_e >"$tmp/tfq.txt"
check "tf: the gain first, then s for the zero at the origin" "\"$bin\" tf \"$a7d\" --n 1 --out q --in delta_e --json | python3 -c \"
import json,sys; d=json.load(sys.stdin); f=[l for l in open('$tmp/tfq.txt') if 'G(s) =' in l][0].split()
assert abs(float(f[2])-d['gain'])<=5e-6*abs(d['gain']) and f[3]=='s' and d['origin_order']==1, f[:4]\""
check "tf: the actuators' exact cancellations are gone from the second form" "[ \$(grep 'G(s) =' $tmp/tf.txt | tail -1 | grep -c '(s + 12.5)') -eq 0 ] && [ \$(grep 'G(s) =' $tmp/tf.txt | head -1 | grep -c '(s + 12.5)') -eq 1 ]"

# 3. linearize --format m: against --format json; Octave when it is installed
for c in "--n 2" "--n 3 --fcs full" "--n 2 --units si"; do
  "$bin" linearize "$a7d" $c --format m >"$tmp/lin.m"
  "$bin" linearize "$a7d" $c --format json >"$tmp/lin.json"
  check "linearize $c --format m: parses, agrees with json, zeros written 0" "py m_vs_json $tmp/lin.m $tmp/lin.json >$tmp/noise && [ \$(cat $tmp/noise) -ge 0 ]"
  check "linearize $c --format m: no e-1x..e-2x noise" "! grep -E '[0-9]e-(1[6-9]|[2-9][0-9])' $tmp/lin.m"
done
"$bin" linearize "$a7d" --n 2 --format m >"$tmp/lin.m"
"$bin" linearize "$a7d" --n 2 --format json >"$tmp/lin.json"
check "the A-7D at 2 g has noise entries that the .m writes as 0" "[ \$(py m_vs_json $tmp/lin.m $tmp/lin.json) -gt 0 ]"
# a unit that needs escaping: a quote (doubled) and a tab (spliced in as char(9))
sed 's/delta_ep: lb /delta_ep: "l'"'"'b\\tx" /' "$a7d" >"$tmp/quote.yaml"
"$bin" linearize "$tmp/quote.yaml" --n 2 --fcs full --format m >"$tmp/q.m"
check "linearize --format m: a quote doubled, a tab as char(9)" "grep -qF \"input_units = {['l''b' char(9) 'x'], 'lb', 'lb'};\" $tmp/q.m && py m_names $tmp/q.m \"input_units=l'b\tx|lb|lb\""
if command -v octave-cli >/dev/null 2>&1; then
  "$bin" linearize "$a7d" --n 3 --fcs full --format m >"$tmp/lin17.m"
  check "octave runs the .m: A..D sizes, names as cellstr" "octave-cli --no-gui --norc -q --eval \"run('$tmp/lin17.m'); assert(isequal(size(A),[17 17]) && isequal(size(B),[17 3]) && isequal(size(C),[17 17]) && isequal(size(D),[17 3])); assert(iscellstr(states) && iscellstr(inputs) && iscellstr(outputs) && numel(states)==17 && strcmp(inputs{1},'delta_ep') && strcmp(state_units{1},'ft/s'))\" >$tmp/oct.log 2>&1"
  if octave-cli --no-gui --norc -q --eval "pkg load control" >/dev/null 2>&1; then
    check "octave: ss with the names" "octave-cli --no-gui --norc -q --eval \"pkg load control; run('$tmp/lin17.m'); sys = ss(A,B,C,D,'StateName',states,'InputName',inputs,'OutputName',outputs); assert(isequal(sys.inname(:)', inputs))\" >$tmp/oct.log 2>&1"
  fi
fi

# 4. modes: a row not found is explained, and its roots are the JSON's unnamed ones
f104=$data/f104a.yaml
"$bin" modes "$f104" --condition fc9 --n 1,3 >"$tmp/modes.txt"
"$bin" modes "$f104" --condition fc9 --n 1,3 --json >"$tmp/modes.json"
check "modes: the phugoid not found is explained" "grep -q '^  not found: the phugoid is the complex pair' $tmp/modes.txt && grep -q '^  n = 1 g: unnamed roots .*: real roots, not an oscillation' $tmp/modes.txt"
check "modes: the listed roots are the JSON's other roots" "py modes_why $tmp/modes.txt $tmp/modes.json"
check "modes: spiral_fcs of the basic aircraft" "\"$bin\" modes \"$a7d\" --n 1 --fcs basic,full | grep -q 'spiral_fcs is a second real root.*; this model has none'"
check "modes: nothing to explain for the A-7D basic" "! \"$bin\" modes \"$a7d\" --n 1,2,3 | grep -q 'not found'"

# 5. sim --format text: the summary against the CSV of the same run
for c in "--n 2 --input step --on delta_e --magnitude -1:1" "--n 2 --input doublet --on delta_e --magnitude 1 --period 2:0" "--n 1 --ic dutch_roll:beta_deg=5 --duration 30:0" "--n 2 --fcs full --preset pitch-doublet --magnitude 5:0"; do
  args=${c%:*}; step=${c##*:}
  "$bin" sim "$a7d" $args --format text >"$tmp/sim.txt"
  "$bin" sim "$a7d" $args --csv >"$tmp/sim.csv"
  check "sim $args --format text: the summary of every output" "py sim_summary $tmp/sim.txt $tmp/sim.csv $step"
done
check "sim: the default output is still the CSV" "\"$bin\" sim \"$a7d\" --n 2 --input step --on delta_e --magnitude 1 --duration 1 | cmp -s - <(\"$bin\" sim \"$a7d\" --n 2 --input step --on delta_e --magnitude 1 --duration 1 --csv)"
expect 2 "--format: expected text, csv or json (got 'm')" sim "$a7d" --input step --on delta_e --magnitude 1 --format m
# two output formats that disagree: a usage error, not "the last wins"
expect 2 "--csv and --json choose different outputs (csv, json): give one" modes "$a7d" --csv --json
expect 2 "--format and --json choose different outputs (text, json): give one" sim "$a7d" --format text --json --input step --on delta_e --magnitude 1
check "the same format twice is one choice" "\"$bin\" modes \"$a7d\" --json --format json | python3 -c 'import json,sys; json.load(sys.stdin)'"
# finite in the model (rad/s), beyond double precision in the text's deg/s: one line naming it
expect 1 "sim --format text: q at t = 0.2 s" sim "$a7d" --n 2 --input step --on delta_e --magnitude 1e308 --duration 1 --format text

# 6. ranges: one syntax, the old spellings kept
ns() { "$bin" trim "$a7d" "$@" --json | python3 -c "import json,sys; print(' '.join('%g' % c['n'] for c in json.load(sys.stdin)['cases']))"; }
check "--n 1:3:0.5 = 1:3:step=0.5 = 1:3:count=5 = 1 1.5 2 2.5 3" "[ \"\$(ns --n 1:3:0.5)\" = '1 1.5 2 2.5 3' ] && [ \"\$(ns --n 1:3:step=0.5)\" = '1 1.5 2 2.5 3' ] && [ \"\$(ns --n 1:3:count=5)\" = '1 1.5 2 2.5 3' ]"
check "--n 1:2:step=0.3 stops below STOP; count=1 is START = STOP" "[ \"\$(ns --n 1:2:step=0.3)\" = '1 1.3 1.6 1.9' ] && [ \"\$(ns --n 2:2:count=1)\" = '2' ]"
check "--bank 0:60:count=3" "[ \"\$(\"$bin\" trim \"$a7d\" --bank 0:60:count=3 --json | python3 -c \"import json,sys; print(' '.join('%.4g' % c['phi_stab_deg'] for c in json.load(sys.stdin)['cases']))\")\" = '0 30 60' ]"
check "bode --w LO:HI:COUNT = LO:HI:count=N (log-spaced); step=DX evenly" "\"$bin\" bode \"$a7d\" --out q --in delta_e --w 0.1:10:3 --csv | cmp -s - <(\"$bin\" bode \"$a7d\" --out q --in delta_e --w 0.1:10:count=3 --csv) && [ \"\$(\"$bin\" bode \"$a7d\" --out q --in delta_e --w 0.1:1:step=0.3 --csv | cut -d, -f2 | tail -n +2 | tr '\n' ' ')\" = '0.1 0.4 0.7 1 ' ]"
check "sweep --n 1:3:5 = 1:3:count=5 = 1:3:step=0.5" "\"$bin\" sweep \"$a7d\" --n 1:3:5 --format csv >$tmp/s1.csv && \"$bin\" sweep \"$a7d\" --n 1:3:count=5 --format csv | cmp -s - $tmp/s1.csv && \"$bin\" sweep \"$a7d\" --n 1:3:step=0.5 --format csv | cmp -s - $tmp/s1.csv"
expect 2 "--n: '1:3:step=0': expected start:stop:step" trim "$a7d" --n 1:3:step=0
expect 2 "--n: '1:3:count=0': the count must be a positive integer" trim "$a7d" --n 1:3:count=0
expect 2 "--n: '1:3:count=2.5': the count must be a positive integer" trim "$a7d" --n 1:3:count=2.5
expect 2 "--n: '1:1:count=3': 3 values from 1 to 1" trim "$a7d" --n 1:1:count=3
expect 2 "--n: '2:3:count=1': count=1 gives lo alone" trim "$a7d" --n 2:3:count=1
expect 2 "--n: '3:1:count=3': expected lo <= hi" trim "$a7d" --n 3:1:count=3
expect 2 "--n: '1:3:count= 3': the count must be a positive integer" trim "$a7d" --n "1:3:count= 3"
expect 2 "--n: '1:3:count=+3': the count must be a positive integer" trim "$a7d" --n 1:3:count=+3
expect 2 "--n: '1:3': expected start:stop:step=DX or lo:hi:count=N" trim "$a7d" --n 1:3
expect 2 "--n: '1:3:1:2': expected start:stop:step=DX or lo:hi:count=N" trim "$a7d" --n 1:3:1:2
expect 2 "--n: 'x:3:count=2': the ends of a range must be finite numbers" trim "$a7d" --n x:3:count=2
expect 2 "--n: '0:1e300:1e-300': more than 1e9 steps" trim "$a7d" --n 0:1e300:1e-300
expect 2 "more than 256 cases exceed the limit (LHQ_CLI_MAX_CASES)" trim "$a7d" --n 1:3:count=300
expect 2 "--beta-deg: '1:3:count=x'" trim "$a7d" --manoeuvre sideslip --beta-deg 1:3:count=x
expect 2 "--w: '0.1:10:count=1': count=1 gives lo alone" bode "$a7d" --out q --in delta_e --w 0.1:10:count=1
expect 2 "--w: '0.1:10:step=-1'" bode "$a7d" --out q --in delta_e --w 0.1:10:step=-1
expect 2 "--w: expected LO:HI:COUNT" bode "$a7d" --out q --in delta_e --w 0.1:10:step=0.001
expect 2 "--n: '1:3:step=0': expected lo:hi:step=DX with a step DX > 0" sweep "$a7d" --n 1:3:step=0

echo "$((n-fails))/$n text-output checks passed"
[ "$fails" -eq 0 ]
