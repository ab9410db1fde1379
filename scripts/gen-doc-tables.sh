#!/bin/sh
# Regenerate the blocks of docs/*.md and README.md that quote loadhq's output, between
#   <!-- BEGIN generated: NAME (scripts/gen-doc-tables.sh) --> ... <!-- END generated: NAME -->
# from the CLI's --json output (scripts/gen_doc_tables.py: Debian's python3, json module only).
#
#   scripts/gen-doc-tables.sh [--check] [--cli build/loadhq]
#
# --check changes nothing and exits 1 listing the stale blocks (the ctest check_doc_tables).
# Run from anywhere; the CLI is run from the repository root on data/a7d.yaml.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
py=/usr/bin/python3
[ -x "$py" ] || py=python3
exec "$py" "$here/gen_doc_tables.py" --root "$here/.." "$@"
