# Sourced first by the command-line tests (not a test itself: CTest runs tests/cli/*.sh): the binary
# under test, and a scratch folder as the working directory, removed on exit whatever the outcome.
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
# A part of a test that a missing tool or build feature leaves out is said (skip_part) and ends the
# test as skipped (exit 77, the SKIP_RETURN_CODE of tests/CMakeLists.txt) when nothing failed, so a
# pass never hides it. finish N: exit 1 when N failures, else 77 when a part was skipped, else 0.
rocksph_skipped=0
skip_part() { echo "SKIP: $*"; rocksph_skipped=1; }
finish() {
  [ "${1:-0}" -ne 0 ] && exit 1
  [ "$rocksph_skipped" -ne 0 ] && exit 77
  exit 0
}
