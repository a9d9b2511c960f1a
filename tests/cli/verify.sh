#!/usr/bin/env bash
# rocksph verify: the analytic checks pass (exit 0), --json writes them all with pass = true, and an
# unwritable --json path fails with a non-zero exit and leaves nothing behind.
set -euo pipefail
. "$(dirname "$0")/common.bash"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$ROCKSPH" verify --analytic-only --json out/checks.json > table.txt || { cat table.txt; fail "verify --analytic-only exited non-zero"; }
head -1 table.txt | grep -q '^check  *expected  *measured  *tolerance  *unit  *verdict$' || { cat table.txt; fail "table header"; }
grep -q 'drop.uniaxial.k .*PASS$' table.txt || { cat table.txt; fail "table row for drop.uniaxial.k"; }
tail -1 table.txt | grep -q ' checks, 0 failed$' || { cat table.txt; fail "summary line"; }
! grep -q 'FAIL$' table.txt || fail "a FAIL row in the table"
jq -e '(.checks | length) >= 20 and all(.checks[]; .pass == true)' out/checks.json >/dev/null || { cat out/checks.json; fail "checks.json: not all pass"; }
jq -e 'all(.checks[]; has("name") and has("expected") and has("measured") and has("tolerance") and has("unit") and has("note"))' \
  out/checks.json >/dev/null || fail "checks.json: missing keys"
jq -e '[.checks[].name] | index("eq13.case3_left_negative.sign") != null' out/checks.json >/dev/null || fail "checks.json: Eq. 13 case 3 missing"
rows=$(($(wc -l < table.txt) - 2))
[ "$rows" -eq "$(jq '.checks | length' out/checks.json)" ] || fail "table has $rows rows, JSON $(jq '.checks | length' out/checks.json)"
[ -z "$(find out -name '*.tmp.*')" ] || fail "temporary file left in out/"
echo "ok   verify --analytic-only: $rows checks pass, JSON written"

# An unwritable path: a folder that would have to be created inside a regular file.
touch plain_file
set +e
"$ROCKSPH" verify --analytic-only --json plain_file/checks.json > /dev/null 2> err.txt
rc=$?
set -e
[ "$rc" -ne 0 ] || fail "verify with an unwritable --json path exited 0"
[ "$(wc -l < err.txt)" -eq 1 ] || { cat err.txt; fail "not one stderr line"; }
[ ! -e plain_file/checks.json ] || fail "file written"
echo "ok   unwritable --json path -> exit $rc: $(cat err.txt)"

set +e
"$ROCKSPH" verify --analytic-only --threads 0 > /dev/null 2> err.txt
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q threads err.txt || { cat err.txt; fail "--threads 0: exit $rc"; }
echo "ok   --threads 0 refused: $(cat err.txt)"
echo "verify.sh: all passed"
