#!/usr/bin/env bash
# Measures the statistical gate's error rates and writes reference/gate_calibration.json:
#   scripts/calibrate_gate.sh [extra rocksph gate-calibrate options]
# Sets up and builds, runs the pool into ${POOL:-out/calibration} (resumable: an interrupted
# calibration keeps every complete run): 2 harmless perturbations of Young's modulus on the golden's
# first 16 seeds and five real changes (phi1 = 6 and 5.5 deg, k2 = 0.6 and 0.55, x0 = 33.3 MPa) on 16
# seeds, every scheme: 448 runs of the paper's specimen, about 1 h on this 2-core machine when it is
# idle; then 400 resampled gate trials per case (about a minute). Then it times a 16-seed gate.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
pool=${POOL:-$root/out/calibration}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
"$root/build/rocksph" gate-calibrate --pool "$pool" --jobs "$(nproc)" --change-seeds 16 --out "$pool/gate_calibration.json" "$@"
# The cost of a default gate (16 seeds x 4 schemes, fresh runs of a harmless change), measured.
echo '{"material": {"youngs": 24999855088.728802}}' >"$pool/harmless.json"
rm -rf "$pool/timed_gate"
start=$(date +%s.%N)
"$root/build/rocksph" gate --seeds 16 --jobs "$(nproc)" --config "$pool/harmless.json" --out "$pool/timed_gate" --quiet
wall=$(echo "$(date +%s.%N) - $start" | bc)
jq --argjson w "$wall" --argjson j "$(nproc)" '.cost.measured_gate_16_seeds = {wall_seconds: $w, jobs: $j,
  verdict: "see timed_gate/gate.json"}' "$pool/gate_calibration.json" >"$pool/gate_calibration.json.new"
mv "$pool/gate_calibration.json.new" "$pool/gate_calibration.json"
cp "$pool/gate_calibration.json" "$root/reference/gate_calibration.json"
echo "calibrate_gate: wrote $root/reference/gate_calibration.json"
