#!/usr/bin/env bash
# The README's test command: set up, build, and run the whole default test suite twice, once in
# the Release build and once under AddressSanitizer + UndefinedBehaviorSanitizer. Long studies
# (CTest label 'long') are left out; run them with: ctest --test-dir build -L long. The golden
# gate (label 'golden': the four schemes in full against reference/golden) runs in the Release
# pass only: under the sanitizers the same bit-identical runs would only be slower. A third pass
# builds the command-line tool alone with clang 14 (libomp; no MPI, no tests, no bench) and runs the
# golden gate with it: the four schemes' fingerprints under clang must equal the goldens (blessed
# with g++), bit for bit. A fourth builds the libFuzzer targets with clang (every library under
# ASan + UBSan and fuzzer coverage, tests/fuzz) and runs each 15 s on its seed corpus (label 'fuzz';
# longer runs: scripts/fuzz.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
"$root/scripts/build.sh" "$root/build"
ctest --test-dir "$root/build" -LE long --output-on-failure -j2
"$root/scripts/build.sh" "$root/build-sanitize" -DROCKSPH_SANITIZE=ON -DROCKSPH_BENCH=OFF
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-sanitize" -LE "long|golden" --output-on-failure -j2
CC=clang-14 CXX=clang++-14 ROCKSPH_TARGETS=rocksph \
  "$root/scripts/build.sh" "$root/build-clang" -DROCKSPH_MPI=OFF -DROCKSPH_BENCH=OFF
ctest --test-dir "$root/build-clang" -L golden --output-on-failure
CC=clang-14 CXX=clang++-14 ROCKSPH_TARGETS="fuzz_drop_batch fuzz_config fuzz_result fuzz_tolerances" \
  "$root/scripts/build.sh" "$root/build-fuzz" -DROCKSPH_MPI=OFF -DROCKSPH_BENCH=OFF -DROCKSPH_TESTS=OFF -DROCKSPH_FUZZ=ON
ctest --test-dir "$root/build-fuzz" -L fuzz --output-on-failure -j2
