# Sourced first by the command-line tests (not a test itself: CTest runs tests/cli/*.sh): the binary
# under test, and a scratch folder as the working directory, removed on exit whatever the outcome.
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
