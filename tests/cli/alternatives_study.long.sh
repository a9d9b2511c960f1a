#!/usr/bin/env bash
# The alternatives study (scripts/study_alternatives.sh) on 3 seeds: every variant runs to the end,
# the table has a row per variant, and the paper's headline result (σ_c rises with m at every step)
# holds under every reading. Label 'long' (about 4 minutes here): ctest --test-dir build -L long.
set -u
: "${ROCKSPH_SOURCE_DIR:?}" "${ROCKSPH_BUILD_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL $*"; fail=1; }
"$ROCKSPH_SOURCE_DIR/scripts/study_alternatives.sh" "$ROCKSPH_BUILD_DIR" "$work" 3 || die "study: exit $?"
rows=$(grep '^| [a-z_0-9.]* | ' "$work/study.md" 2>/dev/null | grep -vc '^| variant |')
[ "$rows" -eq 6 ] || die "study.md has $rows variant rows, not 6"
for e in "$work"/*/ensemble.json; do
  v=$(basename "$(dirname "$e")")
  for k in 0 1 2; do
    d=$(jq -r ".trends[] | select(.name == \"peak_stress_rises\") | .comparisons[$k].mean_difference" "$e")
    awk -v d="$d" 'BEGIN { exit !(d > 0) }' || die "$v: sigma_c does not rise at comparison $k (mean difference $d MPa)"
  done
  echo "ok   $v"
done
exit $fail
