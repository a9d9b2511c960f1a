#!/usr/bin/env bash
# The solution-verification study, written to reference/convergence/convergence.json:
#   scripts/converge.sh [extra rocksph converge options]
# Sets up and builds, then runs `rocksph converge` into ${STUDY:-out/convergence} (resumable: an
# interrupted study keeps every finished level and run): elastic series at h/dx 1.2 over dx = 2, 1,
# 0.5, 0.25 mm and at h/dx 1.5 and 2 over 2, 1, 0.5 mm, each with and without the gradient
# correction; failure runs of schemes 1 and 4 on seeds 1-3 at dx = 2, 1, 0.5, 0.25 mm with the
# cohesion drawn on the paper's 1 mm cells. The cost is measured and written into the document
# (docs/measurements.md; the study itself: docs/verification.md, Solution verification).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
study=${STUDY:-$root/out/convergence}
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
"$root/build/rocksph" converge --out "$study" --jobs "$(nproc)" "$@"
mkdir -p "$root/reference/convergence"
cp "$study/convergence.json" "$root/reference/convergence/convergence.json"
echo "converge: wrote $root/reference/convergence/convergence.json"
