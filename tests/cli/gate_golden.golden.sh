#!/usr/bin/env bash
# rocksph gate on the committed golden ensemble, both ways, on scheme 2 (m = 3, the paper's
# specimen; 24 runs, about 1.5 min on 2 cores): the density times 1 + 3e-5 (physically nothing, yet
# it ends these runs in another final state and another final AE) passes on 16 seeds (equivalent, or
# a detected shift inside every margin), its elastic layer within 1e-4 of the peak; phi1 = 6 deg is
# detected and fails on 8 seeds, the peak stress named (scheme 2 shows phi1's effect on the peak most
# clearly; on scheme 4 it is +1.0% on average, inside the 1.5% margin).
# The outcome is deterministic (bitwise runs); the gate's error rates are measured in
# reference/gate_calibration.json, not here.
set -u
. "$(dirname "$0")/common.bash"
fail=0
die() { echo "FAIL $*"; fail=1; }
# A harmless change of a family held out from the margins (density x (1 + 3e-5); the margins were set
# with Young's modulus realisations, one of which this test used before: issue 23).
echo '{"material": {"density": 2700.081}}' >harmless.json
echo '{"material": {"phi1_deg": 6}}' >phi1_6.json

"$ROCKSPH" gate --schemes 2 --seeds 16 --jobs 2 --config harmless.json --out harmless >harmless.out 2>harmless.err
rc=$?
cat harmless.out
[ $rc -eq 0 ] || die "harmless perturbation: exit $rc, expected 0"
v=$(jq -r .verdict harmless/gate.json)
[ "$v" = equivalent ] || [ "$v" = shifted_within_margin ] || die "harmless perturbation: verdict $v"
jq -e '.elastic[0].max_difference_of_peak < 1e-4 and .elastic[0].verdict == "equivalent"' harmless/gate.json >/dev/null ||
  die "harmless perturbation: elastic layer $(jq -c '.elastic[0]' harmless/gate.json)"
jq -e '.runs_identical == false' harmless/gate.json >/dev/null || die "the perturbation changed no run"

"$ROCKSPH" gate --schemes 2 --seeds 8 --jobs 2 --config phi1_6.json --expect changed --out phi >phi.out 2>phi.err
rc=$?
cat phi.out
[ $rc -eq 0 ] || die "phi1 = 6: exit $rc, expected 0 (changed, as expected)"
jq -e '.cells[] | select(.metric == "peak_stress_MPa") | (.verdict == "changed" or .verdict == "beyond_margin") and .ci[0] > 0' \
  phi/gate.json >/dev/null || die "phi1 = 6: the peak stress is not detected upwards"
grep -Eq '^2 +peak_stress_MPa +(changed|beyond_margin)' phi.out || die "phi1 = 6: the table does not name the peak stress"
[ $fail -eq 0 ] && echo "PASS gate_golden"
exit $fail
