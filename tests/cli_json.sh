#!/usr/bin/env bash
# JSON output (issue 9 items 1 and 6): every --json verb writes valid JSON for
# strings that are not valid UTF-8 (a Latin-1 file path, a name cut inside a
# character: U+FFFD, docs/json.md), escapes what JSON requires, and streams:
# sim's memory does not grow with the number of samples.
# Usage: cli_json.sh LOADHQ A7D
set -u
bin=$1; a7d=$2
fails=0; n=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { n=$((n+1)); if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); fi; }
# the JSON parses; then the python expression $1 holds on it (d)
pyjson() { python3 -c "import json,sys; d=json.load(sys.stdin); $1"; }

# a copy of the A-7D under a Latin-1 name: caf<E9>.yaml, not valid UTF-8
lat="$tmp/$(printf 'caf\xe9').yaml"
cp "$a7d" "$lat"
cp "$(dirname "$a7d")/a7d-flight-test.yaml" "$tmp/" # the flight test the package names
export LHQ_LATIN1_PATH="$lat"
check "trim: a Latin-1 path becomes U+FFFD" "\"$bin\" trim \"$lat\" --n 1,2 --json | pyjson \"import os; w=os.environb[b'LHQ_LATIN1_PATH'].decode('utf-8','replace'); assert d['file']==w and w.endswith('caf\\ufffd.yaml') and len(d['cases'])==2, d['file']\""
# ill-formed sequences of every kind (overlong, surrogate, beyond U+10FFFF, truncated,
# lone continuation, C0/C1/F5-FF leads): one U+FFFD per maximal subpart, as Python's
# decode('utf-8', 'replace') (Unicode 15, section 3.9)
bad="$tmp/$(printf 'x\xc0\xaf-\xe0\x80\xaf-\xed\xa0\x80-\xf4\x90\x80\x80-\xe2\x82-\xf0\x9f\x98-\x80\xbf-\xc3x-\xf5\xff-\xe2\x82\xac\xf0\x9f\x98\x80').yaml"
cp "$a7d" "$bad"
export LHQ_BAD_PATH="$bad"
check "trim: ill-formed UTF-8 in a path, maximal subparts" "\"$bin\" trim \"$bad\" --json | pyjson \"import os; w=os.environb[b'LHQ_BAD_PATH'].decode('utf-8','replace'); assert d['file']==w, (d['file'], w)\""
# every verb that names the file or carries strings parses (they all aborted before)
for args in "trim --json" "modes --n 1,2 --json" "gains --n 1 --fcs mechanical --json" \
            "eigvec --n 1 --json" "hqparams --n 1 --json" "linearize --n 2 --format json" \
            "nltrim --n 1 --json" "nllinearize --n 2 --format json" "flighttest --json" \
            "tf --n 2 --out alpha --in delta_e --json" "bode --n 1 --out alpha --in delta_e --w 0.1:1:5 --json" \
            "hq --n 1 --json" "sim --n 1 --input step --on delta_a --magnitude 1 --duration 1 --json" \
            "nlsim --n 1 --preset roll-half --duration 1 --json"; do
  set -- $args
  v=$1; shift
  check "$v on a Latin-1 path: valid JSON" "\"$bin\" $v \"$lat\" $* | pyjson 'pass'"
done

# names: one cut by the 128-byte name buffer inside a character, one with every
# character JSON must escape.  The name read back is valid UTF-8 and, where not
# cut, exactly the name in the file.
mkname() { # file yaml-double-quoted-name
  python3 -c "
import re,sys
s=open(sys.argv[1],encoding='utf-8').read()
open(sys.argv[2],'w',encoding='utf-8').write(re.sub(r'^name:.*\$', lambda m: 'name: '+sys.argv[3], s, count=1, flags=re.M))" "$a7d" "$1" "$2"
}
mkname "$tmp/cut.yaml" "\"$(printf 'A%.0s' $(seq 126))é tail\""
n=$((n+1))
"$bin" trim "$tmp/cut.yaml" --json >"$tmp/out" 2>"$tmp/err"; st=$?
if [ $st -eq 0 ]; then
  python3 -c "
import json,sys
d=json.load(open(sys.argv[1]))
a=d['aircraft']
assert a.startswith('A'*126) and (a=='A'*126+'\ufffd' or a=='A'*126+'é tail'), repr(a)" "$tmp/out" \
    || { echo "FAIL: a name cut inside a character"; fails=$((fails+1)); }
elif [ $st -ne 1 ] || [ -s "$tmp/out" ] || [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
  # refusing the long name (one line, exit 1) is the other correct answer
  echo "FAIL: a name cut inside a character: status $st"; fails=$((fails+1))
fi
mkname "$tmp/esc.yaml" '"q\" b\\ t\t n\n r\r c\x01 d\x7f ls\u2028 \u00e9 \U0001F600 /"'
check "trim: a name with quotes, backslash and control characters round-trips" "\"$bin\" trim \"$tmp/esc.yaml\" --json | pyjson \"assert d['aircraft']=='q\\\" b\\\\\\\\ t\\t n\\n r\\r c\\x01 d\\x7f ls\\u2028 \\u00e9 \\U0001F600 /', repr(d['aircraft'])\""
check "trim: control characters are \\u escapes" "\"$bin\" trim \"$tmp/esc.yaml\" --json | grep -F 'c\\u0001 d\\u007F ls\\u2028 é' >/dev/null"

# streaming (issue 9 item 6): the peak RSS of a run 10 times longer grows by less than
# 4 MB (a document tree or a stored history grows by ~500 MB from 4001 to 40001 samples of
# 23 columns), and the output has every sample: duration/dt + 1 rows, the last at t = 2000
maxrss() { # out-file command... -> peak RSS of the command in kB
  python3 -c "
import resource,subprocess,sys
with open(sys.argv[1],'w') as f: r=subprocess.run(sys.argv[2:],stdout=f)
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss if r.returncode==0 else -1)" "$@"
}
simargs="--n 2 --fcs full --preset pitch-doublet --dt 0.05"
for fmt in --json --csv; do
  r1=$(maxrss "$tmp/short" "$bin" sim "$a7d" $simargs --duration 200 $fmt)
  r2=$(maxrss "$tmp/long" "$bin" sim "$a7d" $simargs --duration 2000 $fmt)
  check "sim $fmt streams: peak RSS $r1 kB at 4001 samples, $r2 kB at 40001" "[ $r1 -gt 0 ] && [ $r2 -gt 0 ] && [ \$(($r2 - $r1)) -lt 4096 ]"
done
check "sim --json long run: 40001 rows of 23 columns, t = 2000 last" "\"$bin\" sim \"$a7d\" $simargs --duration 2000 --json | pyjson \"r=d['rows']; assert len(r)==40001 and all(len(x)==23 for x in r) and abs(r[-1][0]-2000)<1e-9 and len(d['columns'])==23\""
check "sim csv long run: 40001 rows" "[ \$(\"$bin\" sim \"$a7d\" $simargs --duration 2000 | wc -l) -eq 40002 ]"

# nlsim keeps no history either (it flies the run again for each use, docs/nonlinear-model.md):
# from 2001 to 20001 samples its peak RSS grows by less than 2 MB (a stored history: ~6 MB
# more, a tree ~185 MB), and every sample is written: duration/dt + 1 rows, the last at t = 200
nlargs="--n 1 --preset roll-half --dt 0.01"
for fmt in --json --csv; do
  r1=$(maxrss "$tmp/short" "$bin" nlsim "$a7d" $nlargs --duration 20 $fmt)
  r2=$(maxrss "$tmp/long" "$bin" nlsim "$a7d" $nlargs --duration 200 $fmt)
  check "nlsim $fmt streams: peak RSS $r1 kB at 2001 samples, $r2 kB at 20001" "[ $r1 -gt 0 ] && [ $r2 -gt 0 ] && [ \$(($r2 - $r1)) -lt 2048 ]"
done
check "nlsim csv long run: 20001 rows, t = 200 last" "[ \$(wc -l <\"$tmp/long\") -eq 20002 ] && tail -1 \"$tmp/long\" | grep -q '^200,'"
check "nlsim --json long run: 20001 rows of 18 columns, t = 200 last" "\"$bin\" nlsim \"$a7d\" $nlargs --duration 200 --json | pyjson \"r=d['rows']; assert len(r)==20001 and all(len(x)==18 for x in r) and abs(r[-1][0]-200)<1e-9 and abs(r[1][0]-0.01)<1e-15\""

echo "$((n-fails))/$n passed"
[ "$fails" -eq 0 ]
