#!/usr/bin/env bash
# The alternatives study (scripts/study_alternatives.sh) on 3 seeds: every variant runs to the end,
# the table has a row per variant, and the paper's headline result (σ_c rises with m at every step)
# holds under every reading; the tensile failures are located per scheme. Label 'long' (about 5 minutes here): ctest --test-dir build -L long.
set -u
: "${ROCKSPH_SOURCE_DIR:?}" "${ROCKSPH_BUILD_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL $*"; fail=1; }
"$ROCKSPH_SOURCE_DIR/scripts/study_alternatives.sh" "$ROCKSPH_BUILD_DIR" "$work" 3 || die "study: exit $?"
# The rows of the main table: from its header to the first blank line.
rows=$(awk '/^\| variant \| what it tests/ {on = 1; next} on && /^$/ {exit} on && /^\| [a-z]/ {n++} END {print n + 0}' "$work/study.md")
[ "$rows" -eq 7 ] || die "study.md has $rows variant rows, not 7"
# The tensile locations: 2 located variants x 4 schemes, 3 runs each.
loc=$(grep -c '^| [a-z_]* | [1-4] | 3 | ' "$work/study.md")
[ "$loc" -eq 8 ] || die "study.md has $loc tensile-location rows, not 8"
for e in "$work"/*/ensemble.json; do
  v=$(basename "$(dirname "$e")")
  for k in 0 1 2; do
    d=$(jq -r ".trends[] | select(.name == \"peak_stress_rises\") | .comparisons[$k].mean_difference" "$e")
    awk -v d="$d" 'BEGIN { exit !(d > 0) }' || die "$v: sigma_c does not rise at comparison $k (mean difference $d MPa)"
  done
  echo "ok   $v"
done
exit $fail
