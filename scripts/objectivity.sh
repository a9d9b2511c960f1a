#!/usr/bin/env bash
# The mesh-objectivity study (issue 22; docs/verification.md, "Mesh objectivity"), one command:
#   scripts/objectivity.sh
# Sets up and builds, then for each failure rule of the study (${RULES:-shu2020 crack_band
# nonlocal_onset}: the paper's, the negative control; the crack band; the nonlocal onset) its
# failure runs alone, resumable (an interrupted study keeps every finished run), into
# ${OBJECTIVITY:-out/objectivity}/RULE:
#   rocksph converge --failure-only: schemes 1 and 4, seeds 1-3, the cohesion on 1 mm cells, on both
#   refinement paths: fixed h/dx = 1.2 over dx = ${DX:-2,1,0.5,0.25} mm and fixed h = ${FIXED_H:-2.4}
#   mm over dx = ${FIXED_H_DX:-2,1,0.5} mm (h/dx 1.2, 2.4, 4.8);
# each study copied to reference/objectivity/RULE.json; then rocksph objectivity on every rule's
# committed study (RULES=NAME re-runs one rule only) writes reference/objectivity/objectivity.json, the verdicts the report's section "Mesh
# objectivity" shows. Cost (docs/measurements.md): per rule about 6 core-minutes at fixed h/dx to
# 0.5 mm, about 60 more for the 0.25 mm level, and 30 at fixed h (the 0.5 mm level at h/dx 4.8, 16x
# the neighbours). The paper's rule's runs at fixed h/dx are those of scripts/converge.sh.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
objectivity=${OBJECTIVITY:-$root/out/objectivity}
"$root/scripts/setup.sh"
ROCKSPH_TARGETS=rocksph "$root/scripts/build.sh" "$root/build"
cd "$root"
mkdir -p reference/objectivity "$objectivity"
rules="shu2020 crack_band nonlocal_onset"  # the paper's first: the others are compared with it
for rule in ${RULES:-$rules}; do
  echo "{\"material\": {\"rule\": \"$rule\"}}" >"$objectivity/$rule.config.json"
  build/rocksph converge --failure-only --config "$objectivity/$rule.config.json" --dx "${DX:-2,1,0.5,0.25}" \
    --fixed-h "${FIXED_H:-2.4}" --fixed-h-spacings "${FIXED_H_DX:-2,1,0.5}" --out "$objectivity/$rule" --jobs "$(nproc)"
  cp "$objectivity/$rule/convergence.json" "reference/objectivity/$rule.json"
done
# The verdicts over every rule's committed study, re-run or not (RULES=nonlocal_onset re-runs one
# rule and keeps the others' committed studies).
studies=()
for rule in $rules; do
  [ -f "reference/objectivity/$rule.json" ] && studies+=(--study "reference/objectivity/$rule.json")
done
build/rocksph objectivity "${studies[@]}" --out "$objectivity"
cp "$objectivity/objectivity.json" reference/objectivity/objectivity.json
echo "objectivity: wrote reference/objectivity/objectivity.json from ${studies[*]}"
