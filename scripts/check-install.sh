#!/usr/bin/env bash
# CI: the installed tree is usable on its own.  Installs BUILD (default build/,
# configured and built first when absent) to a temporary prefix P, then:
#   - builds examples/steady_turn.c with `cc ... $(pkg-config --cflags --libs loadhq)`
#     (PKG_CONFIG_PATH=P/lib/pkgconfig) and with CMake's find_package(loadhq), and
#     checks what both print: CL = n W / (qbar S) from the installed data file's own
#     numbers, alpha against the seed's Table 2-2, a short period near Table 3-1's;
#   - runs the installed `loadhq report` from an unrelated folder, and with the data
#     folder missing (one line, exit 1);
#   - checks libloadhq.so exports only lhq_* symbols and does not need PLplot;
#   - checks the man page (P/share/man/man1/loadhq.1: formats without a warning,
#     names every verb) and the bash completion (P/share/bash-completion/
#     completions/loadhq: completes the installed CLI's verbs and options).
# Usage: scripts/check-install.sh [BUILD]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
mkdir -p "$build" && build=$(cd "$build" && pwd)
py=/usr/bin/python3; [ -x "$py" ] || py=python3
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" >/dev/null
fi
cmake --build "$build" -j"$(nproc)" >/dev/null
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
P=$work/prefix
fail() { echo "check-install: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$P" >/dev/null
data=$P/share/loadhq/data/a7d.yaml
[ -f "$data" ] || fail "no $data"

# The example, twice: pkg-config, then find_package.
export PKG_CONFIG_PATH=$P/lib/pkgconfig
# shellcheck disable=SC2046 # pkg-config's output is a list of words
cc -std=c17 -Wall -Wextra -Werror -o "$work/steady_turn_pc" "$root/examples/steady_turn.c" \
  $(pkg-config --cflags --libs loadhq) || fail "the example does not build with pkg-config"
cmake -S "$root/examples" -B "$work/example" -DCMAKE_PREFIX_PATH="$P" >/dev/null \
  || fail "find_package(loadhq) failed"
cmake --build "$work/example" >/dev/null || fail "the example does not build with find_package"
unset PKG_CONFIG_PATH

mkdir "$work/elsewhere"
cd "$work/elsewhere"
for exe in "$work/steady_turn_pc" "$work/example/steady_turn"; do
  grep -q "libloadhq.so.0 => $P/lib/" <<<"$(ldd "$exe")" || fail "$exe does not load $P/lib/libloadhq.so.0"
  out=$("$exe" "$data") || fail "$exe failed"
  # References: the file's weight, wing area, density and airspeed (CL_e =
  # n W / (qbar S), eq D19, qbar = rho V^2 / 2 as the programs); the seed's
  # Table 2-2 (alpha0 + delta alpha at 2 g, two decimals); Table 3-1's basic
  # short period at 2 g.
  "$py" - "$data" "$root/tests/reference/seed-tables.json" "$out" <<'EOF' || fail "$exe: wrong numbers"
import json, re, sys
text = open(sys.argv[1]).read()
def num(key):
    return float(re.search(r'^\s*%s:\s*([-0-9.eE+]+)' % key, text, re.M).group(1))
got = dict(l.split() for l in sys.argv[3].splitlines())
got = {k: float(v) for k, v in got.items()}
n = 2.0
cl = n * num('weight') / (0.5 * num('density') * num('true_airspeed') ** 2 * num('wing_area'))
seed = json.load(open(sys.argv[2]))
row = [r for r in seed['table_2_2']['rows'] if r[0] == n][0]
alpha = num('alpha_deg') + row[1]
sp = [r for r in seed['table_3_1']['modes']['short_period']['basic'] if r['n'] == n][0]
checks = [
    # printed with 6 decimals: the identity holds to the last one
    ('CL', got['CL'], cl, 1e-6),
    # half a unit of Table 2-2's last digit, plus the example's own rounding
    ('alpha_deg', got['alpha_deg'], alpha, 0.005 + 5e-5),
    # a smoke check, not the reproduction (test_modes): the default profile
    # is not the seed's programs, but a wrong library or file is far off
    ('short_period_omega_n', got['short_period_omega_n'], sp['wn']['value'], 0.02 * sp['wn']['value']),
    ('short_period_zeta', got['short_period_zeta'], sp['zeta']['value'], 0.02 * sp['zeta']['value']),
]
bad = [c for c in checks if not abs(c[1] - c[2]) <= c[3]]
for name, g, ref, tol in bad:
    print('check-install: %s = %.6g, expected %.6g +- %.2g' % (name, g, ref, tol), file=sys.stderr)
sys.exit(1 if bad else 0)
EOF
done

# The installed CLI finds its data from anywhere, and names no source path.
"$P/bin/loadhq" report --out r >/dev/null 2>"$work/report.log" || { cat "$work/report.log" >&2; fail "installed report failed"; }
[ -s r/index.html ] || fail "installed report wrote no r/index.html"
grep -qF "$P/share/loadhq/data/a7d.yaml" r/index.html || fail "the report does not name the installed data file"
! grep -qF "$root/" r/index.html || fail "the report names the source tree $root"
# Without its data folder: one line, exit 1.  LOADHQ_DATA_DIR overrides the search.
mkdir "$work/bare"; cp -a "$P/bin" "$P/lib" "$work/bare/"
rc=0; "$work/bare/bin/loadhq" report --out r2 2>"$work/err" || rc=$?
[ "$rc" = 1 ] && [ "$(wc -l <"$work/err")" = 1 ] && grep -q "set LOADHQ_DATA_DIR" "$work/err" \
  || fail "no data folder: exit $rc, $(cat "$work/err")"
LOADHQ_DATA_DIR=$P/share/loadhq/data "$work/bare/bin/loadhq" flighttest "$data" >/dev/null \
  || fail "LOADHQ_DATA_DIR is not used"

# Only the public API is exported; the core does not depend on PLplot.
for lib in libloadhq.so libloadhq_plot.so; do
  syms=$(nm -D --defined-only "$P/lib/$lib" | awk '{print $NF}')
  other=$(grep -v '^lhq_' <<<"$syms" || true)
  [ -z "$other" ] || fail "$lib exports non-lhq_ symbols: $(echo $other)"
  grep -q "SONAME.*\[${lib}.0\]" <<<"$(readelf -d "$P/lib/$lib")" || fail "$lib has no soname ${lib}.0"
  echo "check-install: $lib exports $(wc -l <<<"$syms") lhq_* symbols" >&2
done
! grep -q 'NEEDED.*plplot' <<<"$(readelf -d "$P/lib/libloadhq.so")" || fail "libloadhq.so needs PLplot"
# An empty RUNPATH entry would make the loader search the current folder.
for f in "$P/bin/loadhq" "$P/lib/libloadhq.so" "$P/lib/libloadhq_plot.so" "$build/loadhq"; do
  dyn=$(readelf -d "$f") || fail "$f: not readable"
  ! grep -Eq 'RUNPATH.*\[(:|.*::|.*:\])' <<<"$dyn" || fail "$f: empty RUNPATH entry"
done

# The manual page and the bash completion, where man(1) and bash-completion look.
man=$P/share/man/man1/loadhq.1
[ -f "$man" ] || fail "no $man"
if command -v groff >/dev/null; then
  warn=$(groff -man -Tutf8 -ww -z "$man" 2>&1) && [ -z "$warn" ] || fail "$man: groff warns: $warn"
fi
for v in $("$P/bin/loadhq" --list-verbs); do
  grep -qx "\.B $v" "$man" || fail "$man does not describe the verb $v"
done
comp=$P/share/bash-completion/completions/loadhq
[ -f "$comp" ] || fail "no $comp"
# shellcheck source=/dev/null
got=$(bash -c 'source "$1" && COMP_WORDS=(loadhq mo) COMP_CWORD=1 && _loadhq && echo "${COMPREPLY[*]}"
               COMP_WORDS=(loadhq hq x.yaml --roll) COMP_CWORD=3 && _loadhq && echo "${COMPREPLY[*]}"' _ "$comp") \
  || fail "$comp does not source"
[ "$got" = $'modes\n--roll-input --roll-model' ] || fail "$comp completes: $got"
for v in $("$P/bin/loadhq" --list-verbs); do
  want=$("$P/bin/loadhq" "$v" --list-options | cut -d' ' -f1 | tr '\n' ' ')
  have=$(bash -c 'source "$1" && echo "$(_loadhq_options "$2") "' _ "$comp" "$v")
  [ "$want" = "$have" ] || fail "$comp: the options of $v are not the installed CLI's"
done
echo "check-install: ok" >&2
