#!/usr/bin/env bash
# docs/json.md matches the output (issue 14 item 6): every verb's JSON parses
# strictly, carries schema_version, file and compat, and has exactly the fields
# of its ```fields block (tests/cli_json_schema.py).
# Usage: cli_json_schema.sh LOADHQ SOURCE_DIR
set -u
exec python3 "$(dirname "$0")/cli_json_schema.py" "$1" "$2"
