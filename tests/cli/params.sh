#!/usr/bin/env bash
# rocksph params: the Markdown parameter reference, exactly docs/parameters.md's section, exit 0;
# an argument is refused.
set -u
: "${ROCKSPH:?set ROCKSPH to the rocksph binary}"
: "${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source tree}"
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$ROCKSPH" params); rc=$?
[ $rc -eq 0 ] || fail "exit $rc, expected 0"
head -1 <<<"$out" | grep -q '^| parameter | kind | default | unit | range | description |$' || fail "no header: $out"
grep -q '^| `geometry.dx` | number | 0.001 | m | > 0 |' <<<"$out" || fail "no geometry.dx row: $out"
grep -q '^| `loading.platen` | frictionless \\| bonded | frictionless |' <<<"$out" || fail "no loading.platen row: $out"
rows=$(grep -c '^| `' <<<"$out")
[ "$rows" -eq 38 ] || fail "$rows rows, expected 38"

# docs/parameters.md's section is the same text.
readme=$(sed -n '/^<!-- parameter reference: begin/,/^<!-- parameter reference: end/p' "$ROCKSPH_SOURCE_DIR/docs/parameters.md" | sed '1d;$d')
[ "$readme" = "$out" ] || fail "docs/parameters.md's parameter reference differs from 'rocksph params'"

"$ROCKSPH" params extra >/dev/null 2>&1 && fail "an extra argument accepted"
echo "cli.params: ok"
