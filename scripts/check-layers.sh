#!/usr/bin/env bash
# Fails on an upward #include: every file of src/LAYER/, every public header
# and every file of cli/ may include only its own layer and the layers below
# it (scripts/layers.txt).  A public header missing from layers.txt, or a
# folder of src/ that is not a layer, is an error too.
# Usage: scripts/check-layers.sh [SOURCE_DIR]
set -u
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
map=$root/scripts/layers.txt
declare -A rank hdr
i=0
while read -r layer rest; do
  case "$layer" in ''|'#'*) continue ;; esac
  rank[$layer]=$i; i=$((i+1))
  for h in $rest; do hdr[loadhq/$h]=$layer; done
done <"$map"
fails=0
fail() { echo "check-layers: $*"; fails=$((fails+1)); }
# the layer of an included name: a public header, or an internal src/LAYER/x.h
layer_of() {
  local inc=$1
  if [ -n "${hdr[$inc]:-}" ]; then echo "${hdr[$inc]}"
  elif [ -n "${rank[${inc%%/*}]:-}" ] && [ -f "$root/src/$inc" ]; then echo "${inc%%/*}"
  fi
}
for h in "$root"/include/loadhq/*.h; do
  [ -n "${hdr[loadhq/$(basename "$h")]:-}" ] || fail "include/loadhq/$(basename "$h") has no layer in scripts/layers.txt"
done
# every public header exports its declarations (and is C++-safe): libloadhq
# is built with hidden visibility, so a header without LHQ_BEGIN_DECLS
# declares functions a program cannot link (include/loadhq/export.h)
for h in "$root"/include/loadhq/*.h; do
  case $(basename "$h") in limits.h|loadhq.h|export.h) continue ;; esac
  grep -q '^LHQ_BEGIN_DECLS' "$h" && grep -q '^LHQ_END_DECLS' "$h" ||
    fail "include/loadhq/$(basename "$h") lacks LHQ_BEGIN_DECLS ... LHQ_END_DECLS (export.h)"
done
# loadhq.h includes every public header (it is "the whole API" of the README)
for h in "$root"/include/loadhq/*.h; do
  case $(basename "$h") in loadhq.h|export.h) continue ;; esac
  grep -q "^#include \"loadhq/$(basename "$h")\"" "$root/include/loadhq/loadhq.h" ||
    fail "include/loadhq/loadhq.h does not include loadhq/$(basename "$h")"
done
for d in "$root"/src/*/; do
  l=$(basename "$d")
  [ -n "${rank[$l]:-}" ] || fail "src/$l/ is not a layer of scripts/layers.txt"
done
check_file() { # FILE LAYER
  local f=$1 own=$2 n=0 line inc il
  while IFS= read -r line; do
    n=$((n+1))
    [[ $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*\"([^\"]+)\" ]] || continue
    inc=${BASH_REMATCH[1]}
    il=$(layer_of "$inc")
    if [ -z "$il" ]; then
      # a file of the same folder (cli/cli.h), never a path into src/ from outside it
      [ -f "$(dirname "$f")/$inc" ] && [[ $inc != */* ]] && continue
      fail "${f#$root/}:$n: includes \"$inc\", which is no header of a layer"
      continue
    fi
    [ "${rank[$il]}" -le "${rank[$own]}" ] ||
      fail "${f#$root/}:$n: the $own layer includes \"$inc\" of the $il layer above it"
  done <"$f"
}
for h in "$root"/include/loadhq/*.h; do
  l=${hdr[loadhq/$(basename "$h")]:-}
  [ -n "$l" ] && check_file "$h" "$l"
done
while IFS= read -r f; do
  rel=${f#$root/src/}; l=${rel%%/*}
  [ -n "${rank[$l]:-}" ] && check_file "$f" "$l"
done < <(find "$root/src" -mindepth 2 -name '*.[ch]' | sort)
while IFS= read -r f; do check_file "$f" cli; done < <(find "$root/cli" -name '*.[ch]' | sort)
if [ "$fails" -gt 0 ]; then echo "check-layers: $fails problem(s)"; exit 1; fi
echo "check-layers: every include of src/, include/loadhq/ and cli/ points down or sideways"
