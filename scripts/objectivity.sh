#!/usr/bin/env bash
# The mesh-objectivity study (issue 22; docs/verification.md, "Mesh objectivity"), one command:
#   scripts/objectivity.sh
# Sets up and builds, then, resumable (an interrupted study keeps every finished run):
#   1. the paper's rule: the solution-verification study, both refinement paths (rocksph converge
#      with its defaults into ${STUDY:-out/convergence}: fixed h/dx = 1.2 over dx = 2, 1, 0.5,
#      0.25 mm and fixed h = 2.4 mm over dx = 2, 1, 0.5 mm; schemes 1 and 4, seeds 1-3, the cohesion
#      on 1 mm cells), copied to reference/convergence/convergence.json;
#   2. the crack band (material.rule crack_band), the failure runs alone, fixed h/dx over
#      ${CRACK_BAND_DX:-2,1,0.5} mm and fixed h = ${CRACK_BAND_FIXED_H:-0} mm (0: not run), into
#      ${OBJECTIVITY:-out/objectivity}/crack_band, copied to reference/objectivity/crack_band.json.
#      Left out by default, for cost: its 0.25 mm level (6 runs of about 11 core-minutes each; the
#      verdicts compare the rules on the levels both studies have) and its fixed-h path (6 runs at h/dx
#      4.8 of about 5 core-minutes each; there sqrt(band_h / h) is one constant, so the rule is the
#      paper's on a material 1/sqrt(2) as strong). CRACK_BAND_DX=2,1,0.5,0.25 CRACK_BAND_FIXED_H=2.4
#      runs both;
#   3. rocksph objectivity on the two committed documents: reference/objectivity/objectivity.json,
#      the verdicts the report's section "Mesh objectivity" shows.
# The cost of each study is written into its document ("cost"); docs/measurements.md dates them.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
study=${STUDY:-$root/out/convergence}
objectivity=${OBJECTIVITY:-$root/out/objectivity}
"$root/scripts/setup.sh"
ROCKSPH_TARGETS=rocksph "$root/scripts/build.sh" "$root/build"
cd "$root"
build/rocksph converge --out "$study" --jobs "$(nproc)"
mkdir -p reference/convergence reference/objectivity "$objectivity"
cp "$study/convergence.json" reference/convergence/convergence.json
echo '{"material": {"rule": "crack_band"}}' >"$objectivity/crack_band.config.json"
build/rocksph converge --failure-only --config "$objectivity/crack_band.config.json" --dx "${CRACK_BAND_DX:-2,1,0.5}" \
  --fixed-h "${CRACK_BAND_FIXED_H:-0}" \
  --out "$objectivity/crack_band" --jobs "$(nproc)"
cp "$objectivity/crack_band/convergence.json" reference/objectivity/crack_band.json
build/rocksph objectivity --study reference/convergence/convergence.json --study reference/objectivity/crack_band.json \
  --out "$objectivity"
cp "$objectivity/objectivity.json" reference/objectivity/objectivity.json
echo "objectivity: wrote reference/convergence/convergence.json, reference/objectivity/crack_band.json and objectivity.json"
