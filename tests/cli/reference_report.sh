#!/usr/bin/env bash
# The committed report of the reference run (reports/reference) belongs to the committed goldens:
# each scheme's golden fingerprint is the one the report shows as bitwise identical. Re-blessing
# without regenerating the report (scripts/reproduce.sh, then copy out/report) fails here.
set -u
: "${ROCKSPH_SOURCE_DIR:?}"
report="$ROCKSPH_SOURCE_DIR/reports/reference/report.md"
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -f "$report" ] || fail "no committed report at $report"
for n in 1 2 3 4; do
  golden="$ROCKSPH_SOURCE_DIR/reference/golden/scheme$n.json"
  fp=$(grep -o '"fingerprint": *"[0-9a-f]\{16\}"' "$golden" | head -1 | grep -o '[0-9a-f]\{16\}')
  [ -n "$fp" ] || fail "no fingerprint in $golden"
  grep -q "| $n | .*\`$fp\`.*bitwise identical" "$report" || fail "scheme $n: the report does not show golden fingerprint $fp as bitwise identical"
  echo "scheme $n: $fp in the committed report"
done
for f in report.html provenance.json figures/fig2_cohesion.png figures/fig3_stress_strain.png \
         figures/fig4_failure_sequence.png figures/fig5_failure_maps.png figures/fig6_acoustic_emission.png; do
  [ -s "$ROCKSPH_SOURCE_DIR/reports/reference/$f" ] || fail "reports/reference/$f missing or empty"
done
# The AE catalogue's figures (issue 21): the Gutenberg-Richter counts and b by stress stage.
for f in ae_gutenberg_richter ae_b_stages; do
  compgen -G "$ROCKSPH_SOURCE_DIR/reports/reference/figures/extra*_$f.png" >/dev/null || fail "reports/reference/figures: no $f figure"
done
grep -q '^## AE as physical events: energy, magnitudes and the b-value$' "$report" || fail "the report has no AE catalogue section"
# The mesh-objectivity verdicts (issue 22), once the study is committed: the section and a figure
# per scheme of the study.
if [ -f "$ROCKSPH_SOURCE_DIR/reference/objectivity/objectivity.json" ]; then
  grep -q '^## Mesh objectivity: does a failure rule.s result belong to the rock?$' "$report" || fail "the report has no objectivity section"
  for n in $(jq -r '[.rules[].paths[].schemes[].scheme] | unique | .[]' "$ROCKSPH_SOURCE_DIR/reference/objectivity/objectivity.json"); do
    compgen -G "$ROCKSPH_SOURCE_DIR/reports/reference/figures/extra*_objectivity_scheme$n.png" >/dev/null ||
      fail "reports/reference/figures: no objectivity figure of scheme $n"
  done
fi
# scripts/compare_report.sh, which judges a regenerated report against this one (the long test
# cli.report_regenerated), masks what belongs to the invocation and nothing of the results: another
# commit, date, machine, path and timing pass; one changed digit of a result fails.
compare="$ROCKSPH_SOURCE_DIR/scripts/compare_report.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed -E -e 's/[0-9a-f]{40}/0123456789abcdef0123456789abcdef01234567/' -e 's/^- made: .*/- made: 2030-01-01T00:00:00Z on another CPU/'   -e 's#/[a-z]+/[a-z]+/(out|reference|build)#/elsewhere/clone/\1#g'   -e 's/^(\| [0-9]+ \| [0-9]+ \| [0-9]+ \| )[0-9]+ \| [0-9.]+ \| [0-9.]+ M \|$/\12 | 99.9 | 1.23 M |/' "$report" >"$tmp/invocation.md"
cmp -s "$report" "$tmp/invocation.md" && fail "the invocation-only edit changed nothing (the test's own sed)"
"$compare" "$tmp/invocation.md" "$report" >/dev/null || fail "compare_report.sh: another commit, date, path or timing is not masked"
line=$(grep -n '^| 1 | 2.5 | ' "$report" | head -1 | cut -d: -f1)
[ -n "$line" ] || fail "no Table 1 row of scheme 1 in the committed report"
sed -E "${line}s/^(\| 1 \| 2\.5 \| [0-9]+\.[0-9])/\19/" "$report" >"$tmp/result.md"  # sigma_c 28.23 -> 28.293
cmp -s "$report" "$tmp/result.md" && fail "the result edit changed nothing (the test's own sed)"
"$compare" "$tmp/result.md" "$report" >/dev/null 2>&1 && fail "compare_report.sh passed a report whose Table 1 differs"
"$compare" "$tmp/missing.md" "$report" >/dev/null 2>&1; [ $? -eq 2 ] || fail "compare_report.sh: a missing report is not exit 2"
echo "reference report: PASS"
