#!/usr/bin/env bash
# rocksph gate on the committed golden ensemble, both ways, on scheme 2 (m = 3, the paper's
# specimen; 24 runs, about 1.5 min on 2 cores): Young's modulus times 1 + 9.34e-6 (physically
# nothing, yet it ends all 16 of these runs in another final state and another final AE) passes as
# equivalent on 16 seeds, its elastic layer within 1e-4 of the peak; phi1 = 6 deg is changed on 8
# seeds, the peak stress named (+2.0% [+1.4, +2.7]: scheme 2 shows phi1's effect on the peak most
# clearly; on scheme 4 it is +1.0% on average, inside the 1.5% margin).
# The outcome is deterministic (bitwise runs); the gate's error rates are measured in
# reference/gate_calibration.json, not here.
set -u
. "$(dirname "$0")/common.bash"
fail=0
die() { echo "FAIL $*"; fail=1; }
echo '{"material": {"youngs": 25000233422.17234}}' >harmless.json
echo '{"material": {"phi1_deg": 6}}' >phi1_6.json

"$ROCKSPH" gate --schemes 2 --seeds 16 --jobs 2 --config harmless.json --out harmless >harmless.out 2>harmless.err
rc=$?
cat harmless.out
[ $rc -eq 0 ] || die "harmless perturbation: exit $rc, expected 0"
v=$(jq -r .verdict harmless/gate.json)
[ "$v" = equivalent ] || [ "$v" = identical ] || die "harmless perturbation: verdict $v"
jq -e '.elastic[0].max_difference_of_peak < 1e-4 and .elastic[0].verdict == "equivalent"' harmless/gate.json >/dev/null ||
  die "harmless perturbation: elastic layer $(jq -c '.elastic[0]' harmless/gate.json)"
jq -e '.fingerprints_identical == false' harmless/gate.json >/dev/null || die "the perturbation changed no fingerprint"

"$ROCKSPH" gate --schemes 2 --seeds 8 --jobs 2 --config phi1_6.json --expect changed --out phi >phi.out 2>phi.err
rc=$?
cat phi.out
[ $rc -eq 0 ] || die "phi1 = 6: exit $rc, expected 0 (changed, as expected)"
jq -e '.cells[] | select(.metric == "peak_stress_MPa") | .verdict == "changed" and .ci[0] > 0' phi/gate.json >/dev/null ||
  die "phi1 = 6: the peak stress is not changed upwards"
grep -q '^2 *peak_stress_MPa *changed' phi.out || die "phi1 = 6: the table does not name the peak stress"
[ $fail -eq 0 ] && echo "PASS gate_golden"
exit $fail
