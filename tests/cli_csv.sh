#!/usr/bin/env bash
# modes, eigvec, tf and hq --csv (issue 14 item 6): the header docs/json.md
# gives, RFC 4180 rows, the same numbers as the verb's JSON (tests/cli_csv.py).
# Usage: cli_csv.sh LOADHQ SOURCE_DIR
set -u
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$(dirname "$0")/cli_csv.py" "$1" "$2" "$tmp"
