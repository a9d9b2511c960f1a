#!/usr/bin/env bash
# The README's test command: set up, then four passes, each a build and its tests. Long studies
# (CTest label 'long') are left out; run them with: ctest --test-dir build -L long.
#   1. Release (build/): every test but 'long', the golden gate (label 'golden': the four schemes in
#      full against reference/golden) included.
#   2. AddressSanitizer + UndefinedBehaviorSanitizer (build-sanitize/): every test but 'long' and
#      'golden' (under the sanitizers the same bit-identical runs would only be slower).
#   3. clang 14 (build-clang/, the command-line tool alone; libomp, no MPI): the golden gate's first
#      part (cli.golden_gate, GOLDEN_GATE_PART=fingerprints), so the four schemes' fingerprints under
#      clang equal the goldens blessed with g++, bit for bit.
#   4. the libFuzzer targets (build-fuzz/, clang, every library under ASan + UBSan and fuzzer
#      coverage, tests/fuzz): each runs 15 s on its seed corpus (label 'fuzz'; longer: scripts/fuzz.sh).
# Each pass builds only the targets its tests run (the benchmark is built by `cmake --build build
# --target bench`), and a pass's tests run while the next pass compiles: the two together keep both
# cores busy where either alone leaves one idle (links, the last long tests). A pass's test output is
# printed when it ends; the command fails when any pass failed, after all of them ran.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
# OpenMP threads that wait at a barrier sleep instead of spinning: the passes run two tests at a
# time beside a build, so a spinning thread takes a core from another process's work. Measured on
# five command-line tests at -j2 (Release): 158 s of CPU spinning, 116 s sleeping, the results
# the same bits (the solver's sums do not depend on the scheduling).
export OMP_WAIT_POLICY=passive
logs=$(mktemp -d)
running=""  # the pass whose tests run in the background, and its pid
# A build that fails ends the command; the tests still running in the background end with it.
trap '[ -z "$running" ] || kill "${running##* }" 2>/dev/null; rm -rf "$logs"' EXIT
failed=()

stamp() { printf 'test.sh: %d:%02d %s\n' $((SECONDS / 60)) $((SECONDS % 60)) "$*"; }

# test_pass NAME CTEST-ARGS...: the pass's tests in the background, output to its log.
test_pass() {
  local name=$1
  shift
  wait_pass
  stamp "$name: tests started"
  (exec env "${pass_env[@]}" ctest "$@" --output-on-failure >"$logs/$name.log" 2>&1) &
  running="$name $!"
}
# The running pass's tests awaited, their output printed.
wait_pass() {
  [ -n "$running" ] || return 0
  local name=${running%% *} pid=${running##* } rc=0
  wait "$pid" || rc=$?
  cat "$logs/$name.log"
  stamp "$name: tests $([ $rc -eq 0 ] && echo passed || echo "FAILED (exit $rc)")"
  [ $rc -eq 0 ] || failed+=("$name")
  running=""
}

pass_env=()
ROCKSPH_TARGETS="rocksph rocksph_tests" "$root/scripts/build.sh" "$root/build"
test_pass release --test-dir "$root/build" -LE long -j2

ROCKSPH_TARGETS="rocksph rocksph_tests" "$root/scripts/build.sh" "$root/build-sanitize" -DROCKSPH_SANITIZE=ON -DROCKSPH_BENCH=OFF
pass_env=(ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1)
test_pass sanitize --test-dir "$root/build-sanitize" -LE "long|golden" -j2

pass_env=(GOLDEN_GATE_PART=fingerprints)
CC=clang-14 CXX=clang++-14 ROCKSPH_TARGETS=rocksph \
  "$root/scripts/build.sh" "$root/build-clang" -DROCKSPH_MPI=OFF -DROCKSPH_BENCH=OFF
test_pass clang --test-dir "$root/build-clang" -R '^cli\.golden_gate$'

pass_env=()
CC=clang-14 CXX=clang++-14 ROCKSPH_TARGETS="fuzz_drop_batch fuzz_config fuzz_result fuzz_tolerances fuzz_gate_documents" \
  "$root/scripts/build.sh" "$root/build-fuzz" -DROCKSPH_MPI=OFF -DROCKSPH_BENCH=OFF -DROCKSPH_TESTS=OFF -DROCKSPH_FUZZ=ON
test_pass fuzz --test-dir "$root/build-fuzz" -L fuzz -j2
wait_pass

if [ ${#failed[@]} -gt 0 ]; then
  stamp "FAILED passes: ${failed[*]}"
  exit 1
fi
stamp "all four passes passed"
