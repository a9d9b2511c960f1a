#!/usr/bin/env bash
# The gate's calibration at a reduced size on the committed golden ensemble (label long: 416 runs of
# the paper's specimen, 25-35 min on 2 cores): one null gate per harmless family on seeds 1-8, the
# scan on seed 1, one realisation of every change of the dose ladder on seeds 1-8. It asserts the
# headline claims of reference/gate_calibration.json at this size: no null gate fails (changed or
# beyond its margin), and phi1 = 6 deg is detected and fails. The full calibration:
# scripts/calibrate_gate.sh.
set -u
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL $*"; fail=1; }
"$ROCKSPH" gate-calibrate --pool "$work/pool" --gates-per-family 1 --realisations 1 --null-seeds 8 --change-seeds 8 \
  --scan-seeds 1 --seeds-per-look 4 --jobs "$(nproc)" --out "$work/cal.json" 2>"$work/log" ||
  die "gate-calibrate: exit $?: $(tail -3 "$work/log")"
jq -c '{null: .null.per_size."8" | {changed: .changed.count, beyond: .beyond_margin.count, of: .changed.of},
        phi1_6: (.power.changes[] | select(.name == "phi1_6") | .realisations[0].verdict)}' "$work/cal.json"
jq -e '.null.per_size."8" | .changed.count + .beyond_margin.count == 0 and .changed.of == 4' "$work/cal.json" >/dev/null ||
  die "a null gate failed"
jq -e '.power.changes[] | select(.name == "phi1_6") | .realisations[0].verdict | . == "changed" or . == "beyond_margin"' \
  "$work/cal.json" >/dev/null || die "phi1 = 6 deg not detected as failing"
[ $fail -eq 0 ] && echo "PASS gate_calibration"
exit $fail
