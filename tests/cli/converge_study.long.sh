#!/usr/bin/env bash
# The full solution-verification study (label long: about 70 min on an idle 2-core machine, more on
# a loaded one; both refinement paths): rocksph converge with its defaults into a scratch folder. The runs are deterministic,
# so every measured value and statement must equal the committed reference/convergence/convergence.json
# exactly; only timings and provenance may differ.
set -u
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
: "${ROCKSPH_SOURCE_DIR:?}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$ROCKSPH" converge --out "$work/study" --jobs 2 >"$work/out" 2>"$work/err" || { tail -5 "$work/err"; exit 1; }
strip='del(.provenance, .cost) | walk(if type == "object" then del(.seconds, .seconds_per_run,
  .particle_steps_per_second_per_thread) else . end)'
jq -S "$strip" "$ROCKSPH_SOURCE_DIR/reference/convergence/convergence.json" >"$work/committed.json"
jq -S "$strip" "$work/study/convergence.json" >"$work/rerun.json"
if ! cmp -s "$work/committed.json" "$work/rerun.json"; then
  echo "FAIL: the re-run study differs from the committed one:"
  diff "$work/committed.json" "$work/rerun.json" | head -20
  exit 1
fi
grep -q '6 of 6 bitwise identical' "$work/err" || { echo "FAIL: the 1 mm runs are not the golden ensemble's"; exit 1; }
echo "the study re-ran to the committed values"
