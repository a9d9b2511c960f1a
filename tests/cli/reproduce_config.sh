#!/usr/bin/env bash
# rocksph reproduce --config: the paper's report for another configuration (here the failure rule
# hold_sigma3 on a small specimen): every run of the report and of its ensemble carries the rule,
# the golden comparison shows what moved and the exit status says so (1); a bad config is refused
# before anything runs (2).
set -u
. "$(dirname "$0")/common.bash"
fail=0
die() { echo "FAIL $*"; fail=1; }

echo '{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0},
      "material": {"rule": "hold_sigma3"}}' >rule.json
"$ROCKSPH" reproduce --config rule.json --ensemble-seeds 2 --jobs 2 --quiet --out rep >out.txt 2>err.txt; rc=$?
[ $rc -eq 1 ] || die "exit $rc, expected 1 (the goldens are the paper's rule at the paper's size): $(tail -3 err.txt)"
[ -s rep/report.md ] || die "no report.md"
for n in 1 2 3 4; do
  jq -e '.parameters.material.rule == "hold_sigma3"' "rep/runs/scheme$n/result.json" >/dev/null || die "scheme $n: not the rule"
done
n=$(find rep/ensemble -name result.json | wc -l)
[ "$n" -eq 8 ] || die "ensemble: $n runs, expected 8"
for f in $(find rep/ensemble -name result.json); do
  jq -e '.parameters.material.rule == "hold_sigma3"' "$f" >/dev/null || die "$f: not the rule"
done
grep -q 'golden scheme 1: ' out.txt || die "the golden comparison does not say what moved: $(cat out.txt)"
[ $fail -eq 0 ] && echo "ok   reproduce --config: the report, its runs and its ensemble under hold_sigma3; exit 1"

echo '{"material": {"rule": "mohr"}}' >bad.json
"$ROCKSPH" reproduce --config bad.json --out bad >bad.out 2>bad.err; rc=$?
[ $rc -eq 2 ] && grep -q 'material.rule' bad.err && [ ! -e bad/runs ] || die "a bad config: exit $rc: $(cat bad.err)"
exit $fail
