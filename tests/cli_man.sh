#!/usr/bin/env bash
# The manual page (issue 14 item 7): docs/loadhq.1 formats with groff's man
# macros without one warning (-ww), holds every verb of the CLI in its VERBS
# section and nothing else there, names every option that three or more verbs
# take (`loadhq VERB --list-options`, the parsers' tables), has the sections
# man-pages(7) asks for, and its EXAMPLES run (from a scratch folder with a
# link `data` to the shipped packages), so that it cannot go stale.
# Usage: cli_man.sh LOADHQ SOURCE_DIR
set -u
bin=$1; root=$2
page=$root/docs/loadhq.1
fails=0; n=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; fails=$((fails+1)); }

n=$((n+1))
if ! command -v groff >/dev/null; then
  fail "groff is not installed (scripts/deps.sh: groff-base)"
else
  groff -man -Tutf8 -ww -z "$page" 2>"$tmp/warn" || fail "groff -man: exit $?"
  [ -s "$tmp/warn" ] && fail "groff -man -ww warns: $(head -c 400 "$tmp/warn")"
fi

for s in NAME SYNOPSIS DESCRIPTION VERBS OPTIONS '"EXIT STATUS"' FILES EXAMPLES '"SEE ALSO"'; do
  n=$((n+1)); grep -qx "\.SH $s" "$page" || fail "no .SH $s section"
done

# the verbs: .TP/.B VERB entries of the VERBS section against the dispatch table
"$bin" --list-verbs | sort >"$tmp/verbs"
sed -n '/^\.SH VERBS$/,/^\.SH /p' "$page" | awk 'prev==".TP" && $1==".B" {print $2} {prev=$0}' \
  | sort >"$tmp/man-verbs"
n=$((n+1))
diff "$tmp/verbs" "$tmp/man-verbs" >"$tmp/d" \
  || fail "VERBS section and loadhq --list-verbs differ (< CLI, > man page): $(tr '\n' ' ' <"$tmp/d")"

# every option three or more verbs take is described (as roff writes it: \-\-name)
for v in $(cat "$tmp/verbs"); do "$bin" "$v" --list-options | cut -d' ' -f1; done \
  | sort | uniq -c | awk '$1 >= 3 {print $2}' >"$tmp/shared"
while read -r opt; do
  n=$((n+1))
  roff=$(sed 's/-/\\\\-/g' <<<"$opt")
  grep -q -- "$roff" "$page" || fail "option $opt (taken by 3 or more verbs) is not in the man page"
done <"$tmp/shared"

# the examples, as printed (roff's \- is a hyphen)
mkdir "$tmp/bin" "$tmp/run"
ln -s "$bin" "$tmp/bin/loadhq"
ln -s "$root/data" "$tmp/run/data"
while IFS= read -r line; do
  n=$((n+1))
  (cd "$tmp/run" && PATH="$tmp/bin:$PATH" timeout 60 bash -c "$line") >/dev/null 2>"$tmp/err" \
    || fail "man page example: $line -> exit $? ($(head -c 300 "$tmp/err"))"
done < <(sed -n '/^\.SH EXAMPLES$/,/^\.SH /p' "$page" | grep '^loadhq ' | sed 's/\\-/-/g')
n=$((n+1))
[ "$(sed -n '/^\.SH EXAMPLES$/,/^\.SH /p' "$page" | grep -c '^loadhq ')" -ge 3 ] \
  || fail "the EXAMPLES section has fewer than 3 command lines"

echo "$((n-fails))/$n passed"
[ "$fails" -eq 0 ]
