#!/usr/bin/env bash
# rocksph bless refuses under CI and without a reason, and then writes nothing.
set -u
: "${ROCKSPH:?set ROCKSPH to the rocksph binary}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$(CI=true "$ROCKSPH" bless --reason x --out-dir "$tmp/golden" 2>&1); rc=$?
[ $rc -ne 0 ] || fail "CI=true: bless ran (exit 0)"
[ $rc -eq 2 ] || fail "CI=true: exit $rc, expected 2: $out"
grep -qi "CI" <<<"$out" || fail "CI=true: message does not say why: $out"

# Any CI other than unset, empty, false or 0 is CI (--schemes 7: a wrongly accepted CI fails fast).
for ci in 1 TRUE True yes on; do
  out=$(CI=$ci "$ROCKSPH" bless --reason x --schemes 7 --out-dir "$tmp/golden" 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q "under CI" <<<"$out" || fail "CI=$ci: not refused as CI (exit $rc): $out"
done
out=$(CI=false "$ROCKSPH" bless --reason x --schemes 7 --out-dir "$tmp/golden" 2>&1); rc=$?
! grep -q "under CI" <<<"$out" || fail "CI=false refused as CI: $out"

out=$(env -u CI "$ROCKSPH" bless --reason "" --out-dir "$tmp/golden" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "empty reason: exit $rc, expected 2: $out"
grep -q -- "--reason" <<<"$out" || fail "empty reason: message does not name --reason: $out"

out=$(env -u CI "$ROCKSPH" bless --reason "   " --out-dir "$tmp/golden" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "blank reason: exit $rc, expected 2: $out"

# The ensemble's options without --ensemble were ignored (bless --config FILE blessed the default schemes).
for opt in "--config $tmp/none.json" "--seeds 3" "--jobs 1" "--work $tmp/w"; do
  out=$(env -u CI "$ROCKSPH" bless --reason x $opt --out-dir "$tmp/golden" 2>&1); rc=$?
  [ $rc -eq 2 ] && grep -q -- "--ensemble" <<<"$out" || fail "bless $opt without --ensemble: exit $rc: $out"
done

out=$(env -u CI "$ROCKSPH" bless --out-dir "$tmp/golden" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "no --reason: exit $rc, expected 2: $out"

out=$(env -u CI "$ROCKSPH" bless --reason x --schemes 7 --out-dir "$tmp/golden" 2>&1); rc=$?
[ $rc -eq 2 ] || fail "scheme 7: exit $rc, expected 2: $out"

[ ! -e "$tmp/golden" ] || fail "a refused bless wrote $tmp/golden"
echo "cli.bless: ok"
