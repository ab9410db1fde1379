#!/usr/bin/env bash
# The bash completion (issue 14 item 7), generated at build time: sourced in
# bash, its option lists are the CLI's (`loadhq VERB --list-options`, every
# verb of `loadhq --list-verbs`: options and the ones taking a value), and
# _loadhq completes a verb, a verb's options, an option's words, FILE (the
# data packages) and --plot's file name.
# Usage: cli_completion.sh LOADHQ COMPLETION SOURCE_DIR
set -u
bin=$1; comp=$2; root=$3
fails=0; n=0
fail() { echo "FAIL: $*"; fails=$((fails+1)); }
# shellcheck source=/dev/null
source "$comp" || { echo "FAIL: cannot source $comp"; exit 1; }
complete -p loadhq | grep -q -- '-F _loadhq' || fail "complete -p loadhq: no -F _loadhq"

# complete WORD...: the command line so far (the last word is being completed);
# prints COMPREPLY sorted, one a line
complete_line() {
  COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1))
  COMPREPLY=()
  _loadhq
  printf '%s\n' "${COMPREPLY[@]}" | sort
}
has() { grep -qx -- "$2" <<<"$1"; }
expect_has() { # WHAT WORD COMMAND-LINE...
  local what=$1 word=$2; shift 2
  n=$((n+1))
  local got; got=$(complete_line "$@")
  has "$got" "$word" || fail "$what: '$*' does not offer '$word' (got: $(echo $got))"
}
expect_lacks() {
  local what=$1 word=$2; shift 2
  n=$((n+1))
  local got; got=$(complete_line "$@")
  has "$got" "$word" && fail "$what: '$*' offers '$word'"
  return 0
}

# the lists are the CLI's, verb by verb
n=$((n+1))
[ "$(tr ' ' '\n' <<<"$_loadhq_verbs" | sort)" = "$("$bin" --list-verbs | sort)" ] \
  || fail "the completion's verbs are not loadhq --list-verbs"
for v in $("$bin" --list-verbs); do
  n=$((n+1))
  [ "$(_loadhq_options "$v" | tr ' ' '\n' | sort)" = "$("$bin" "$v" --list-options | cut -d' ' -f1 | sort)" ] \
    || fail "$v: the completion's options are not loadhq $v --list-options"
  n=$((n+1))
  [ "$(_loadhq_valued "$v" | tr ' ' '\n' | sed '/^$/d' | sort)" = "$("$bin" "$v" --list-options | awk '$2 == "VALUE" {print $1}' | sort)" ] \
    || fail "$v: the completion's options with a value are not the CLI's"
done

cd "$root" || exit 1
expect_has "a verb" modes loadhq mo
expect_lacks "a verb" trim loadhq mo
expect_has "the verbs" nlsim loadhq ""
expect_has "an option" --compat loadhq modes data/a7d.yaml --co
expect_has "an option" --condition loadhq modes data/a7d.yaml --co
expect_has "an option" --csv loadhq modes --c
expect_lacks "another verb's option" --roll-input loadhq modes --r
expect_has "hq's own option" --roll-input loadhq hq data/a7d.yaml --r
expect_has "sweep's own parser" --resume loadhq sweep data/a7d.yaml --re
expect_has "report's --force" --force loadhq report --f
expect_has "report's --single-file" --single-file loadhq report data/a7d.yaml --si
expect_has "--single-file: a file" docs/loadhq.1 loadhq report --single-file docs/loadhq
expect_has "bode's phase branches" seed loadhq bode data/a7d.yaml --phase-branch ""
expect_has "--nichols: a file" docs/loadhq.1 loadhq bode data/a7d.yaml --nichols docs/loadhq
expect_has "a class" II-C loadhq hq data/a7d.yaml --class ""
expect_has "a unit system" si loadhq trim data/a7d.yaml --units s
expect_has "sweep's formats" jsonl loadhq sweep data/a7d.yaml --format j
expect_lacks "an option's value is not an option" --json loadhq modes --compat ""
expect_has "FILE: a data package" data/a7d.yaml loadhq modes data/a7
expect_lacks "FILE: only data packages" docs/json.md loadhq modes docs/js
expect_has "FILE: folders" data loadhq modes dat
expect_has "--plot: any file" docs/loadhq.1 loadhq modes data/a7d.yaml --plot docs/loadhq
n=$((n+1))
[ -z "$(complete_line loadhq tf data/a7d.yaml --out "")" ] || fail "tf --out (a signal name) completes file names"

echo "$((n-fails))/$n passed"
[ "$fails" -eq 0 ]
