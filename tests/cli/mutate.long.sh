#!/usr/bin/env bash
# Mutation testing (scripts/mutate.sh): every non-equivalent mutant of its fixed list must be killed
# by the default unit and quick command-line tests. Label 'long' (not yet timed in full):
# ctest --test-dir build -L long -R mutate. Works in its own scratch copy and build folder.
set -u
: "${ROCKSPH_SOURCE_DIR:?}" "${ROCKSPH_BUILD_DIR:?}"
exec "$ROCKSPH_SOURCE_DIR/scripts/mutate.sh" "$ROCKSPH_BUILD_DIR/mutate"
