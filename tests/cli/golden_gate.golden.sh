#!/usr/bin/env bash
# The CI gate on constitutive changes, both ways: the four schemes, run as the paper does, match
# their goldens (reference/golden) under the reviewed tolerances, bit for bit; and a changed
# constitutive parameter (phi1 = 6 deg, then k2 = 0.6, through --config) fails the comparison
# and the report names the metrics that moved. GOLDEN_GATE_PART=fingerprints stops after the four
# schemes' comparisons: the pass of another compiler (scripts/test.sh, clang) asks only whether its
# runs equal the goldens bit for bit; how compare judges a change is the same code on either compiler.
set -u
: "${ROCKSPH:?set ROCKSPH to the rocksph binary}"
: "${ROCKSPH_SOURCE_DIR:?}"
golden="$ROCKSPH_SOURCE_DIR/reference/golden"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
[ -f "$golden/scheme1.json" ] || fail "no goldens in $golden (rocksph bless --reason ...)"

# Two schemes at a time, one thread each: both cores.
run() { "$ROCKSPH" run --scheme "$1" --threads 1 --quiet "${@:2}"; }
run 1 --out "$tmp/s1" & p1=$!; run 2 --out "$tmp/s2" & p2=$!
wait $p1 || fail "scheme 1 run"; wait $p2 || fail "scheme 2 run"
run 3 --out "$tmp/s3" & p3=$!; run 4 --out "$tmp/s4" & p4=$!
wait $p3 || fail "scheme 3 run"; wait $p4 || fail "scheme 4 run"

for n in 1 2 3 4; do
  out=$("$ROCKSPH" compare "$tmp/s$n/result.json" "$golden/scheme$n.json"); rc=$?
  echo "$out" | tail -3
  [ $rc -eq 0 ] || { echo "$out"; fail "scheme $n moved against its golden (exit $rc)"; }
  grep -q "bitwise identical" <<<"$out" || fail "scheme $n: fingerprint differs from the golden"
done

if [ "${GOLDEN_GATE_PART:-all}" = fingerprints ]; then
  echo "golden gate, the four fingerprints: PASS"
  exit 0
fi

# A constitutive change must fail the gate and name what moved. Scheme 4 (the fastest to fail).
for change in '{"material":{"phi1_deg":6.0}}' '{"material":{"k2":0.6}}'; do
  echo "$change" >"$tmp/change.json"
  run 4 --config "$tmp/change.json" --out "$tmp/changed" || fail "changed run"
  out=$("$ROCKSPH" compare "$tmp/changed/result.json" "$golden/scheme4.json"); rc=$?
  [ $rc -eq 1 ] || { echo "$out"; fail "$change passed the gate (exit $rc)"; }
  grep -q "summary.ae_total" <<<"$out" || { echo "$out"; fail "$change: summary.ae_total not named"; }
  key=$(sed 's/.*"\([a-z0-9_]*\)":[0-9.]*}}/\1/' <<<"$change")
  grep -q "material.$key" <<<"$out" || { echo "$out"; fail "$change: the parameter row does not name material.$key"; }
  echo "$change -> moved: $(grep -i "moved" <<<"$out" | tail -1)"
done
echo "golden gate: PASS"
