#!/usr/bin/env bash
# modes, eigvec, tf and hq --csv (issue 14 item 6): the header docs/json.md
# gives, RFC 4180 rows, the same numbers as the verb's JSON (tests/cli_csv.py);
# and the formats they do not write are usage errors (one line, exit 2,
# nothing on stdout), as --condition all with CSV.
# Usage: cli_csv.sh LOADHQ SOURCE_DIR
set -u
bin=$1; root=$2
a7d=$root/data/a7d.yaml
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0; n=0
out=$tmp/out; err=$tmp/err
. "$(dirname "$0")/clilib.sh"
for v in modes eigvec hq; do
  expect 2 "--format: expected text, json or csv (got 'm')" $v "$a7d" --format m
done
expect 2 "--format: expected text, json or csv (got 'm')" tf "$a7d" --out alpha --in delta_e --format m
expect 2 "--condition all: --format csv writes one" modes "$root/tests/data/conditions-twin.yaml" --condition all --csv
expect 2 "--condition all: --format csv writes one" hq "$a7d" --condition all --csv
python3 "$(dirname "$0")/cli_csv.py" "$bin" "$root" "$tmp" || fails=$((fails+1))
echo "$n usage errors checked, $fails failure(s)"
[ "$fails" -eq 0 ]
