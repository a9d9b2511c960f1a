#!/usr/bin/env bash
# The gate's calibration at a reduced size on the committed golden ensemble (label long: 192 runs of
# the paper's specimen, 15-25 min on 2 cores): one harmless realisation on seeds 1-8, the five real
# changes on seeds 1-8, 200 trials of 8 seeds. It asserts the headline claims of
# reference/gate_calibration.json at this size: no more than 5% false alarms, phi1 = 6 deg detected
# in at least 95% of the trials. The full calibration: scripts/calibrate_gate.sh.
set -u
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL $*"; fail=1; }
"$ROCKSPH" gate-calibrate --pool "$work/pool" --perturbations 1 --null-seeds 8 --change-seeds 8 --sizes 8 \
  --trials 200 --jobs "$(nproc)" --out "$work/cal.json" 2>"$work/log" || die "gate-calibrate: exit $?: $(tail -3 "$work/log")"
jq -c '{null: .null.per_size."8".changed, phi1_6: (.power.changes[] | select(.name == "phi1_6") | .per_size."8".changed)}' \
  "$work/cal.json"
jq -e '.null.per_size."8".changed.rate <= 0.05' "$work/cal.json" >/dev/null || die "false alarms above 5%"
jq -e '.power.changes[] | select(.name == "phi1_6") | .per_size."8".changed.rate >= 0.95' "$work/cal.json" >/dev/null ||
  die "phi1 = 6 deg detected in fewer than 95% of the trials"
[ $fail -eq 0 ] && echo "PASS gate_calibration"
exit $fail
