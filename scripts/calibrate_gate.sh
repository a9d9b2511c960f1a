#!/usr/bin/env bash
# Measures the statistical gate's error rates and writes reference/gate_calibration.json:
#   scripts/calibrate_gate.sh [extra rocksph gate-calibrate options]
# Sets up and builds, runs the pool into ${POOL:-out/calibration} (resumable: an interrupted
# calibration keeps every complete run): K harmless perturbations of Young's modulus on the golden's
# first 16 seeds, phi1 = 6 deg on 16 seeds, k2 = 0.6, phi1 = 5.5 deg, k2 = 0.55 and x0 = 33.3 MPa
# on 8, every scheme; then 400 resampled gate trials per case. The README gives the
# pool's size and time on the 2-core machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
pool=${POOL:-$root/out/calibration}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
"$root/build/rocksph" gate-calibrate --pool "$pool" --jobs "$(nproc)" --out "$pool/gate_calibration.json" "$@"
cp "$pool/gate_calibration.json" "$root/reference/gate_calibration.json"
echo "calibrate_gate: wrote $root/reference/gate_calibration.json"
