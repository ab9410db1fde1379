#!/usr/bin/env bash
# loadhq report --single-file FILE (docs/report.md, "One file"): one
# self-contained page.  Part a7d: the default report of the A-7D is at most
# 5 MB, links no .svg file, and every figure is a data: URI that decodes to a
# complete SVG that an XML parser (/usr/bin/python3's xml.etree) accepts, its
# geometry numbers with at most 2 decimals; a regular file at FILE is
# replaced.  Part other: a link, a folder, a FIFO at FILE and a missing folder
# are refused with one line (exit 1) and left as they were, bad usage exits 2;
# the figures decoded from the page are the folder form's files (the same
# package, the folder written independently), but for the two documented
# rewrites; two runs at once leave one whole page; a full disk fails the run
# with one line and leaves the old page.
# Part race: a run that fails late (a folder made at FILE) leaves nothing.
# Usage: cli_report_single.sh LOADHQ A7D OTHER_PACKAGE a7d|other|race
set -u
bin=$1; a7d=$2; small=$3; part=$4
fails=0; n=0
w=$(mktemp -d)
trap 'umount "$w/small" 2>/dev/null; rm -rf "$w"' EXIT
out=$w/stdout; err=$w/stderr
py=/usr/bin/python3

fail() { echo "FAIL: $*"; fails=$((fails+1)); }

. "$(dirname "$0")/clilib.sh" # expect()

no_leftovers() { # what: no private folder, no temporary page
  local left; left=$(ls -A "$w" | grep -E '^\..*(\.tmp-|\.html\.)' || true)
  [ -z "$left" ] || fail "$1: left $left behind"
}

# Every figure of the page a data: URI decoding to a whole, well-formed SVG;
# no src/href naming a .svg; every number in d, points, x, y, width, height,
# viewBox, transform with at most 2 decimals.  Prints the number of figures.
check_page() { # file
  "$py" - "$@" <<'EOF'
import sys, re, html, urllib.parse, xml.etree.ElementTree as E
page = open(sys.argv[1], encoding='utf-8').read()
assert page.rstrip().endswith('</body></html>'), 'the page is not complete'
geo = ('d', 'points', 'x', 'y', 'width', 'height', 'viewBox', 'transform')
n = 0
for m in re.finditer(r'\b(src|href)="([^"]*)"', page):
    v = html.unescape(m.group(2))
    if not v.startswith('data:'):
        assert not v.lower().endswith('.svg'), 'a figure is linked, not inline: ' + v
        continue
    assert v.startswith('data:image/svg+xml,'), v[:40]
    svg = urllib.parse.unquote(v[len('data:image/svg+xml,'):])
    assert svg.rstrip().endswith('</svg>'), 'a figure does not end with </svg>'
    root = E.fromstring(svg.encode('utf-8'))
    assert root.tag.endswith('svg')
    for el in root.iter():
        for a, val in el.attrib.items():
            assert not (a in geo and re.search(r'\d\.\d{3}', val)), (a, val[:80])
    n += 1
print(n)
EOF
}

if [ "$part" = a7d ]; then
  echo old >"$w/page.html"
  "$bin" report "$a7d" --single-file "$w/page.html" >"$out" 2>"$err" ||
    fail "report --single-file: status $? $(tail -1 "$err")"
  [ "$(cat "$out")" = "$w/page.html" ] || fail "report printed '$(cat "$out")'"
  [ -f "$w/page.html" ] && [ ! -L "$w/page.html" ] || fail "no page written"
  size=$(stat -c %s "$w/page.html")
  # issue 14 item 3: at most 5 MB (5,000,000 bytes) for the A-7D
  [ "$size" -le 5000000 ] || fail "the A-7D's page is $size bytes (more than 5 MB)"
  figs=$(check_page "$w/page.html") || fail "the page's figures: $figs"
  # the A-7D's report draws over 80 figures (docs/report.md)
  [ "${figs:-0}" -ge 80 ] 2>/dev/null || fail "only ${figs:-0} figures inline"
  no_leftovers "a whole run"
  echo "a7d page: $size bytes, $figs figures"
  # issue 14 item 3: the non-linear roll figures (1.35 MB each before the
  # thinning and the compaction) at most 200 KB each
  "$bin" report "$a7d" --out "$w/a7d-folder" >"$out" 2>"$err" ||
    fail "report --out: status $? $(tail -1 "$err")"
  nroll=0
  for f in "$w"/a7d-folder/nl_roll_*.svg; do
    [ -f "$f" ] || continue
    nroll=$((nroll + 1))
    [ "$(stat -c %s "$f")" -le 200000 ] || fail "$(basename "$f") is $(stat -c %s "$f") bytes (more than 200 KB)"
  done
  [ "$nroll" -ge 1 ] || fail "the A-7D's report drew no non-linear roll figure"
  rm -rf "$w/a7d-folder"
fi

if [ "$part" = other ]; then
  mkdir "$w/adir"; echo keep >"$w/keep.html"
  ln -s "$w/keep.html" "$w/link.html"
  mkfifo "$w/fifo.html"
  expect 1 "--single-file: '$w/link.html' is a symbolic link; not replaced" \
    report "$small" --single-file "$w/link.html"
  expect 1 "is a folder; not replaced" report "$small" --single-file "$w/adir"
  expect 1 "is a folder; not replaced" report "$small" --single-file "$w/adir" --force
  expect 1 "is not a regular file; not replaced" report "$small" --single-file "$w/fifo.html"
  expect 1 "cannot use the folder '$w/nosuch'" report "$small" --single-file "$w/nosuch/p.html"
  expect 2 "--single-file and --out: give one of them" \
    report "$small" --single-file "$w/p.html" --out "$w/r"
  expect 2 "names no file" report "$small" --single-file "$w/p.html/"
  expect 2 "names no file" report "$small" --single-file /
  expect 2 "needs a file name" report "$small" --single-file
  long=$(printf 'p%.0s' $(seq 1 240)).html
  expect 2 "the file name is longer than the limit of 239 bytes" report "$small" --single-file "$w/$long"
  [ "$(cat "$w/keep.html")" = keep ] && [ "$(readlink "$w/link.html")" = "$w/keep.html" ] &&
    [ -d "$w/adir" ] && [ -z "$(ls -A "$w/adir")" ] && [ -p "$w/fifo.html" ] ||
    fail "a refused target was touched"
  [ -e "$w/p.html" ] && fail "a refused run wrote its page"
  no_leftovers "refused runs"

  # The figures inline are the folder form's, but for the documented rewrites
  # (no XML declaration, href for xlink:href): decoded here, compared whole.
  # a killed run's temporary page is removed by the next run, and said; a
  # user's file of a like name is not
  echo junk >"$w/.p.html.loadhq-AbCdEf"; echo keep >"$w/.p.html.backup"
  "$bin" report "$small" --single-file "$w/p.html" >"$out" 2>"$err" ||
    fail "report --single-file: status $? $(tail -1 "$err")"
  grep -qF "loadhq report: removed '$w/.p.html.loadhq-AbCdEf', left by an interrupted run" "$err" &&
    [ ! -e "$w/.p.html.loadhq-AbCdEf" ] || fail "a killed run's page was not swept"
  [ "$(cat "$w/.p.html.backup")" = keep ] || fail "a user's file was touched"
  rm "$w/.p.html.backup"
  "$bin" report "$small" --out "$w/folder" >"$out" 2>"$err" ||
    fail "report --out: status $? $(tail -1 "$err")"
  "$py" - "$w/p.html" "$w/folder" <<'EOF' || fail "the inline figures are not the folder's"
import sys, re, html, urllib.parse
page = open(sys.argv[1], encoding='utf-8').read()
index = open(sys.argv[2] + '/index.html', encoding='utf-8').read()
names = re.findall(r'<img src="([^"]*\.svg)"', index)
uris = [html.unescape(u) for u in re.findall(r'<img src="(data:[^"]*)"', page)]
assert names and len(names) == len(uris), (len(names), len(uris))
for name, u in zip(names, uris):
    svg = urllib.parse.unquote(u[len('data:image/svg+xml,'):])
    f = open(sys.argv[2] + '/' + name, encoding='utf-8').read()
    f = re.sub(r'^<\?xml[^>]*\?>', '', f).replace(' xlink:href=', ' href=')
    f = re.sub(r'[\n\r\t]', ' ', f)
    # an SVG that has no ' takes it for " (docs/report.md)
    if "'" not in f:
        f = f.replace('"', "'")
    assert svg == f, name
EOF
  figs=$(check_page "$w/p.html") || fail "the page's figures: $figs"

  # A full disk while the page is written: a tmpfs (if root may mount one) with
  # room for the private folder (about the page's size) but not for the page
  # beside it.  Exit 1, one line naming the page and the reason, the old page
  # as it was, nothing else left.
  mkdir "$w/small"
  kb=$(( $(stat -c %s "$w/p.html") * 3 / 2 / 1024 + 8 ))
  if [ "$(id -u)" -eq 0 ] && mount -t tmpfs -o size=${kb}k tmpfs "$w/small" 2>/dev/null; then
    echo old >"$w/small/p.html"
    n=$((n+1))
    "$bin" report "$small" --single-file "$w/small/p.html" >"$out" 2>"$err"; rc=$?
    [ "$rc" -eq 1 ] && [ "$(tail -1 "$err")" = "loadhq report: --single-file: cannot write '$w/small/p.html' (No space left on device)" ] ||
      fail "a full disk: status $rc, $(tail -1 "$err")"
    [ "$(cat "$w/small/p.html")" = old ] && [ "$(ls -A "$w/small")" = p.html ] ||
      fail "a full disk: the old page was touched or something was left: $(ls -A "$w/small")"
    umount "$w/small"
  fi

  # Two runs at once: both finish, the page is one whole page.
  "$bin" report "$small" --single-file "$w/two.html" >"$w/o1" 2>"$w/e1" & p1=$!
  "$bin" report "$small" --single-file "$w/two.html" >"$w/o2" 2>"$w/e2" & p2=$!
  wait $p1 || fail "the first of two runs: $(tail -1 "$w/e1")"
  wait $p2 || fail "the second of two runs: $(tail -1 "$w/e2")"
  check_page "$w/two.html" >/dev/null || fail "two runs at once: not one whole page"
  no_leftovers "two runs at once"
fi

if [ "$part" = race ]; then
  # A folder made at FILE while the run draws: refused at the rename, exit 1,
  # the folder as it was, the private folder and the temporary page removed.
  "$bin" report "$a7d" --single-file "$w/race.html" >"$out" 2>"$err" & pr=$!
  sleep 1
  mkdir "$w/race.html"
  wait $pr; rc=$?
  [ "$rc" -eq 1 ] && grep -q "is a folder" "$err" ||
    fail "a folder made at FILE during the run: status $rc, $(tail -1 "$err")"
  [ -d "$w/race.html" ] && [ -z "$(ls -A "$w/race.html")" ] || fail "the folder at FILE was touched"
  no_leftovers "a run that failed late"
fi

echo "$n probes, $fails failed"
[ "$fails" -eq 0 ]
