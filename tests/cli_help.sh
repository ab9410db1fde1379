#!/usr/bin/env bash
# The CLI's help (issue 14 item 7): every verb of `loadhq --help` is a verb
# (`loadhq --list-verbs`, the dispatch table) and the reverse; every verb's
# --help ends with examples, and each example line of every --help, general
# included, runs with exit 0 as printed: from a scratch folder holding a link
# `data` to the shipped packages and `loadhq` on PATH, so that the files the
# examples write land there.  Every option of `loadhq VERB --list-options`
# (the completion's source) is one the verb's parser takes: by construction
# for the verbs of the scaffold (the list is the parser's table, verb.c),
# checked here for report and sweep, which parse by hand.
# Usage: cli_help.sh LOADHQ DATA_DIR
set -u
bin=$1; data=$2
fails=0; n=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/bin" "$tmp/run"
ln -s "$bin" "$tmp/bin/loadhq"
ln -s "$data" "$tmp/run/data"
fail() { echo "FAIL: $*"; fails=$((fails+1)); }

verbs=$("$bin" --list-verbs) || fail "--list-verbs"
helped=$("$bin" --help | sed -n '/^verbs:/,/^$/p' | sed -n 's/^  \([a-z][a-z]*\) .*/\1/p')
n=$((n+1))
[ "$(sort <<<"$verbs")" = "$(sort <<<"$helped")" ] \
  || fail "loadhq --help lists [$(echo $helped)], the dispatch has [$(echo $verbs)]"

examples() { # the lines of the Examples: paragraph of a help text on stdin
  sed -n '/^Examples:$/,/^$/p' | sed -n 's/^  \(loadhq .*\)/\1/p'
}
run_examples() { # WHO, then the help text on stdin
  local who=$1 line
  while IFS= read -r line; do
    n=$((n+1))
    (cd "$tmp/run" && PATH="$tmp/bin:$PATH" timeout 60 bash -c "$line") >"$tmp/out" 2>"$tmp/err" \
      || fail "$who example: $line -> exit $? ($(head -c 300 "$tmp/err"))"
  done < <(examples)
}
"$bin" --help >"$tmp/help"
n=$((n+1)); [ "$(examples <"$tmp/help" | wc -l)" -ge 1 ] || fail "loadhq --help has no example"
run_examples "loadhq --help" <"$tmp/help"
for v in $verbs; do
  "$bin" "$v" --help >"$tmp/help" 2>&1 || fail "$v --help: exit $?"
  n=$((n+1))
  examples <"$tmp/help" | grep -q "^loadhq $v " || fail "$v --help: no example of loadhq $v"
  run_examples "$v --help" <"$tmp/help"
  case $v in report|sweep) ;; *) continue ;; esac
  # every listed option is the parser's: given before --help, it is not "unknown"
  while read -r opt value; do
    n=$((n+1))
    set -- "$opt"; [ -n "$value" ] && set -- "$opt" x
    "$bin" "$v" "$@" --help >/dev/null 2>"$tmp/err"
    if grep -q "unknown option" "$tmp/err"; then fail "$v --list-options: $opt is not taken"; fi
  done < <("$bin" "$v" --list-options)
done
echo "$((n-fails))/$n passed"
[ "$fails" -eq 0 ]
