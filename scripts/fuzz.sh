#!/usr/bin/env bash
# Builds the libFuzzer targets (clang 14, ASan + UBSan, build-fuzz/) if needed and runs each for
# SECONDS (default 60): scripts/fuzz.sh [SECONDS] [TARGET...]  (targets: drop_batch config result
# tolerances gate_documents; default all). Each grows its work corpus build-fuzz/corpus/TARGET (kept between runs;
# seeded from tests/fuzz/corpus/TARGET, which is never written); findings land in
# build-fuzz/artifacts/TARGET/. FUZZ_JOBS=2 runs two targets at a time; FUZZ_TIMEOUT=S makes an
# input over S seconds of wall time a hang (default 10; raise it on a heavily loaded machine). Exit 1
# on any finding.
# Replay a finding: build-fuzz/fuzz/fuzz_TARGET build-fuzz/artifacts/TARGET/crash-...
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
((${#targets[@]})) || targets=(drop_batch config result tolerances gate_documents)
dir=${ROCKSPH_FUZZ_BUILD:-$root/build-fuzz}
bins=()
for t in "${targets[@]}"; do bins+=("fuzz_$t"); done
mkdir -p "$dir"
CC=clang-14 CXX=clang++-14 ROCKSPH_TARGETS="${bins[*]}" "$root/scripts/build.sh" "$dir" \
  -DROCKSPH_MPI=OFF -DROCKSPH_BENCH=OFF -DROCKSPH_TESTS=OFF -DROCKSPH_FUZZ=ON >"$dir/fuzz_build.log" 2>&1 ||
  { tail -40 "$dir/fuzz_build.log"; exit 1; }
echo "fuzz: $(clang++-14 --version | head -1); ${#targets[@]} target(s), $seconds s each, ${FUZZ_JOBS:-1} at a time"
jobs=${FUZZ_JOBS:-1}
fail=0
running=0
for t in "${targets[@]}"; do
  FUZZ_KEEP=1 "$root/scripts/fuzz_run.sh" "$dir/fuzz/fuzz_$t" "$t" "$seconds" "$dir" >"$dir/fuzz_$t.summary" 2>&1 &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || fail=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || fail=1
  running=$((running - 1))
done
for t in "${targets[@]}"; do cat "$dir/fuzz_$t.summary"; done
exit $fail
