#!/usr/bin/env bash
# rocksph rules: the failure-rule reference, exactly docs/failure-rules.md's section; --names one per
# line with the paper's first; an argument is refused.
set -u
: "${ROCKSPH:?set ROCKSPH to the rocksph binary}"
: "${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source tree}"
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$ROCKSPH" rules); rc=$?
[ $rc -eq 0 ] || fail "exit $rc, expected 0"
head -1 <<<"$out" | grep -qx '### `shu2020` (the default)' || fail "the paper's rule is not first: $out"
[ "$(grep -c '^### `' <<<"$out")" -eq "$("$ROCKSPH" rules --names | wc -l)" ] || fail "headings and names differ in number"
[ "$("$ROCKSPH" rules --names | head -1)" = shu2020 ] || fail "--names does not start with shu2020"
grep -q '^| `material.phi1_deg` | 5 | degrees | (0, 90) |' <<<"$out" || fail "no phi1 row from the table: $out"

doc=$(sed -n '/^<!-- rule reference: begin/,/^<!-- rule reference: end/p' "$ROCKSPH_SOURCE_DIR/docs/failure-rules.md" | sed '1d;$d')
[ "$doc" = "$out" ] || fail "docs/failure-rules.md's rule reference differs from 'rocksph rules'"

"$ROCKSPH" rules extra >/dev/null 2>&1 && fail "an extra argument accepted"
echo "cli.rules: ok"
