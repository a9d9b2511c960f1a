#!/usr/bin/env bash
# The README's main job: set up, build, re-run the paper's four schemes and write the report.
# scripts/reproduce.sh [OUT_DIR]   (default out/report)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
# The command-line tool alone: the tests and the benchmark are built by scripts/test.sh.
ROCKSPH_TARGETS=rocksph "$root/scripts/build.sh" "$root/build"
exec "$root/build/rocksph" reproduce --out "${1:-$root/out/report}"
