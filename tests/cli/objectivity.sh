#!/usr/bin/env bash
# rocksph objectivity end to end on a small specimen (20 x 40 mm, 1500 steps, scheme 1, two seeds):
# a study per rule (the paper's and the crack band) on both paths (fixed h/dx over dx = 2, 1, 0.5 mm;
# fixed h = 2 mm over the same dx), then the verdicts: objectivity.json with a verdict per rule,
# path, scheme and named quantity, the negative control and the power, objectivity.md with its
# figure. Refusals: two studies of one rule, a document that is not a study, no --study; exit 2.
set -u
. "$(dirname "$0")/common.bash"
fail=0
die() { echo "FAIL $*"; fail=1; }

small='"geometry": {"width": 0.02, "height": 0.04}, "numerics": {"steps": 1500}'
echo "{$small}" >paper.json
echo "{$small, \"material\": {\"rule\": \"crack_band\"}}" >band.json
for rule in paper band; do
  "$ROCKSPH" converge --failure-only --config $rule.json --dx 2,1,0.5 --fixed-h 2 --fixed-h-spacings 2,1,0.5 --schemes 1 \
    --seeds 2 --jobs 2 --out study_$rule >/dev/null 2>err_$rule.txt || die "converge $rule: $(tail -2 err_$rule.txt)"
done
"$ROCKSPH" objectivity --study study_paper/convergence.json --study study_band/convergence.json --out obj >out.txt 2>err.txt ||
  die "objectivity: exit $? $(cat err.txt)"
[ -s obj/objectivity.md ] && [ -s obj/figures/objectivity_scheme1.png ] || die "no objectivity.md or figure"
jq -e '.schema == "rocksph.objectivity/1" and (.rules | map(.rule)) == ["shu2020", "crack_band"]
  and ([.rules[].paths[].path] == ["fixed h/dx", "fixed h", "fixed h/dx", "fixed h"])
  and ([.rules[].paths[].schemes[].quantities | length] | unique) == [10]
  and ([.rules[].paths[].schemes[].quantities[] | (.objective | type) == "boolean" and (.why | length) > 0] | all)
  and (.negative_control.passed | type) == "boolean" and (.power | length) > 0' obj/objectivity.json >/dev/null ||
  die "document: $(jq -c '{rules: [.rules[].rule], control: .negative_control.passed}' obj/objectivity.json)"
# The crack band at dx = 1 mm, h/dx 1.2, is the paper's rule: the same run, bit for bit.
[ "$(jq -r .summary.fingerprint study_paper/failure/dx1/scheme1/seed1/result.json)" = \
  "$(jq -r .summary.fingerprint study_band/failure/dx1/scheme1/seed1/result.json)" ] || die "crack band at band_h differs"
[ "$(jq -r .summary.fingerprint study_paper/failure/dx2/scheme1/seed1/result.json)" != \
  "$(jq -r .summary.fingerprint study_band/failure/dx2/scheme1/seed1/result.json)" ] || die "crack band at 2 mm is the paper's"
grep -q '^negative control: ' out.txt || die "no control line on stdout"
grep -q '| 1 | ae_total_per_cm2 |' obj/objectivity.md || die "no verdict row"

"$ROCKSPH" objectivity --study study_paper/convergence.json --study study_paper/convergence.json --out bad >/dev/null 2>e1.txt
[ $? -eq 2 ] && grep -q -- '--study: .*a second study of the rule shu2020' e1.txt || die "the same rule twice: $(cat e1.txt)"
echo '{"schema": "rocksph.result/1"}' >notastudy.json
"$ROCKSPH" objectivity --study notastudy.json --out bad >/dev/null 2>e2.txt
[ $? -eq 2 ] && grep -q -- '--study: notastudy.json: not a convergence study' e2.txt || die "not a study: $(cat e2.txt)"
"$ROCKSPH" objectivity --out bad >/dev/null 2>e3.txt
[ $? -eq 2 ] || die "no --study: accepted"
touch afile
"$ROCKSPH" objectivity --study study_paper/convergence.json --study study_band/convergence.json --out afile/obj \
  >/dev/null 2>e4.txt
[ $? -eq 2 ] && [ "$(wc -l <e4.txt)" -eq 1 ] && grep -q -- '--out: cannot write afile/obj/objectivity.json' e4.txt ||
  die "an --out under a file: $(cat e4.txt)"
[ ! -e bad/objectivity.json ] || die "a refused call wrote objectivity.json"
exit $fail
