#!/usr/bin/env bash
# Measures the statistical gate's error rates and writes reference/gate_calibration.json:
#   scripts/calibrate_gate.sh [extra rocksph gate-calibrate options]
# Sets up and builds, runs the pool into ${POOL:-out/calibration} (resumable: an interrupted
# calibration keeps every complete run; more gates or realisations later keep the ones run): 32
# independent null gates (8 per harmless family: density, Poisson's ratio, the viscosity's alpha,
# the platen speed; none of Young's modulus, which set the margins) on the golden's seeds 1-16, a
# bifurcation scan (each family at 1/100 and 1/10 of its size, seeds 1-4), and the dose ladder
# (phi1 5.25/5.5/6 deg, k2 0.55/0.7, x0 +0.5/+1/+2 %) in 2 independent realisations each on seeds
# 1-16; every scheme: 3,200 runs of the paper's specimen, about 3 h on this 2-core machine when it
# is idle (docs/measurements.md). Each part, once whole, is summarised into the committed archive
# reference/gate_pool/<part>.json (about 140 kB a part): a part the archive holds is not run again,
# so the pool carries across machines and sessions (commit the archive as it grows). Then it judges every realisation as the gate does (seconds) and
# times a 16-seed gate of a held-out harmless change.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
pool=${POOL:-$root/out/calibration}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
"$root/build/rocksph" gate-calibrate --pool "$pool" --archive "$root/reference/gate_pool" --jobs "$(nproc)" --out "$pool/gate_calibration.json" "$@"
# The cost of a default gate (16 seeds x 4 schemes, fresh runs of a harmless change of a held-out
# family: the density x (1 - 2.6e-5)), measured.
echo '{"material": {"density": 2699.9298}}' >"$pool/harmless.json"
rm -rf "$pool/timed_gate"
start=$(date +%s.%N)
"$root/build/rocksph" gate --seeds 16 --jobs "$(nproc)" --config "$pool/harmless.json" --out "$pool/timed_gate" --quiet
wall=$(echo "$(date +%s.%N) - $start" | bc)
jq --argjson w "$wall" --argjson j "$(nproc)" '.cost.measured_gate_16_seeds = {wall_seconds: $w, jobs: $j,
  verdict: "see timed_gate/gate.json"}' "$pool/gate_calibration.json" >"$pool/gate_calibration.json.new"
mv "$pool/gate_calibration.json.new" "$pool/gate_calibration.json"
cp "$pool/gate_calibration.json" "$root/reference/gate_calibration.json"
echo "calibrate_gate: wrote $root/reference/gate_calibration.json"
