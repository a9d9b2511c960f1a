#!/usr/bin/env bash
# The test-per-unit rule: every source unit of solver/ and verification/ (the commands of cli/ aside,
# covered by tests/cli/*.sh) has a namesake tests/NAME_test.cpp or a line in
# tests/covered_elsewhere.txt naming the tests that cover it, and that file names no unit that has a
# namesake now or no longer exists.
set -u
: "${ROCKSPH_SOURCE_DIR:?}"
cd "$ROCKSPH_SOURCE_DIR" || exit 1
fail=0
listed=$(grep -v '^#' tests/covered_elsewhere.txt | awk 'NF {print $1}')
for unit in solver/*.cpp verification/*/*.cpp; do
  case $unit in verification/cli/*) continue ;; esac
  name=$(basename "$unit" .cpp)
  if [ -f "tests/${name}_test.cpp" ]; then
    grep -qx "$unit" <<<"$listed" && { echo "FAIL $unit has tests/${name}_test.cpp: remove its line"; fail=1; }
  else
    grep -qx "$unit" <<<"$listed" || { echo "FAIL $unit has no tests/${name}_test.cpp and no line in tests/covered_elsewhere.txt"; fail=1; }
  fi
done
for unit in $listed; do
  [ -f "$unit" ] || { echo "FAIL tests/covered_elsewhere.txt names $unit, which does not exist"; fail=1; }
  for t in $(grep "^$unit " tests/covered_elsewhere.txt | grep -o 'tests/[A-Za-z0-9_/.]*\.\(cpp\|sh\)'); do
    [ -f "$t" ] || { echo "FAIL tests/covered_elsewhere.txt: $unit is covered by $t, which does not exist"; fail=1; }
  done
done
[ $fail -eq 0 ] && echo "ok   every unit has a namesake test or a line in tests/covered_elsewhere.txt"
exit $fail
