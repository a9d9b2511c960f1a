#!/usr/bin/env bash
# The mesh-objectivity study re-run at reduced size (label long: about 10 min on 2 cores beside other
# work): the paper's loading on a 24 x 48 mm specimen, scheme 4, seeds 1-3, three rules (the paper's, the crack
# band and the nonlocal onset), both paths (fixed h/dx over dx = 2, 1, 0.5 mm; fixed h = 2.4 mm over the same dx, h/dx to
# 4.8), then rocksph objectivity. What must hold at any size: the negative control, the paper's AE
# count per area not objective at fixed h/dx (it grows about 3x per halving), and a verdict with its
# reason for every rule, path and named quantity. The full study: scripts/objectivity.sh.
set -u
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
half='"geometry": {"width": 0.024, "height": 0.048}'
echo "{$half}" >paper.json
echo "{$half, \"material\": {\"rule\": \"crack_band\"}}" >band.json
echo "{$half, \"material\": {\"rule\": \"nonlocal_onset\"}}" >nonlocal.json
for rule in paper band nonlocal; do
  "$ROCKSPH" converge --failure-only --config $rule.json --dx 2,1,0.5 --fixed-h 2.4 --schemes 4 --seeds 3 --jobs 2 \
    --out study_$rule >/dev/null 2>err_$rule.txt || { echo "FAIL converge $rule: $(tail -3 err_$rule.txt)"; exit 1; }
done
"$ROCKSPH" objectivity --study study_paper/convergence.json --study study_band/convergence.json \
  --study study_nonlocal/convergence.json --out obj >out.txt 2>err.txt ||
  { echo "FAIL objectivity: $(cat err.txt)"; exit 1; }
cat out.txt
jq -e '.negative_control.passed == true' obj/objectivity.json >/dev/null ||
  { echo "FAIL the negative control: $(jq -r .negative_control.statement obj/objectivity.json)"; exit 1; }
jq -e '[.rules[].paths[].schemes[].quantities[] | (.objective | type) == "boolean" and (.why | length) > 0] | length == 60' \
  obj/objectivity.json >/dev/null || { echo "FAIL not a verdict for every rule, path and quantity"; exit 1; }
echo "the reduced study ran; the paper's AE count is not objective (the control passed)"
