#!/usr/bin/env bash
# rocksph gate and gate-calibrate on a small specimen (12 x 24 particles, 300 steps, the platen ten
# times faster, so that particles fail): a golden ensemble of 8 seeds blessed; the unchanged build is
# identical; phi1 = 6 deg is detected and fails, the peak stress named (exit 0 with --expect changed,
# 1 without); gate.json parses (jq), gate.junit.xml is well-formed (xmllint), gate.md names the
# verdict and lists every detected shift; a sequential gate spends alpha over its looks by
# O'Brien-Fleming and reports every look; bad input is a one-line error naming the field, exit 2;
# under mpirun (when built with MPI) the verdicts equal the local ones; gate-calibrate writes its
# rates over independent null gates.
set -u
. "$(dirname "$0")/common.bash"
fail=0
die() { echo "FAIL $*"; fail=1; }

cat >small.json <<'JSON'
{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0}}
JSON
echo '{"material": {"phi1_deg": 6}}' >phi1_6.json
echo '{"material": {"youngs": 25000233422.17234}}' >harmless.json
env -u CI "$ROCKSPH" bless --ensemble --reason "test" --seeds 8 --config small.json --work bless --out-dir ref \
  >bless.out 2>&1 || die "bless --ensemble: exit $?: $(tail -3 bless.out)"
[ -s ref/ensemble.json ] || die "no ref/ensemble.json"
gate=("$ROCKSPH" gate --base small.json --golden ref/ensemble.json --seeds 8 --jobs 2)

# The unchanged build: identical, exit 0.
"${gate[@]}" --out same >same.out 2>same.err; rc=$?
[ $rc -eq 0 ] || die "unchanged: exit $rc: $(tail -3 same.out)"
[ "$(jq -r .verdict same/gate.json)" = identical ] || die "unchanged: verdict $(jq -r .verdict same/gate.json)"
grep -q '^gate: run 32 of 32 done' same.err || die "no progress lines"

# phi1 = 6 deg: detected and failing (changed or beyond its margin), the peak stress among those cells.
failing='.verdict == "changed" or .verdict == "beyond_margin"'
"${gate[@]}" --config phi1_6.json --expect changed --out phi >phi.out 2>/dev/null; rc=$?
[ $rc -eq 0 ] || die "phi1 = 6, --expect changed: exit $rc: $(tail -3 phi.out)"
jq -e "$failing" phi/gate.json >/dev/null || die "phi1 = 6: verdict $(jq -r .verdict phi/gate.json)"
jq -e "[.cells[] | select($failing) | .metric] | index(\"peak_stress_MPa\") != null" phi/gate.json >/dev/null ||
  die "phi1 = 6: peak_stress_MPa not among the failing cells"
jq -e '.ci_level == 0.9 and (.cells[0] | has("p_beyond"))' phi/gate.json >/dev/null || die "the deciding interval's level"
jq -e '.changed_parameters == ["material.phi1_deg: 5 -> 6"]' phi/gate.json >/dev/null || die "changed_parameters"
jq -e '.cells[0] | has("ci") and has("ci_percent") and has("p_difference_holm") and has("p_equivalence")' phi/gate.json \
  >/dev/null || die "a cell lacks its interval or p-values"
grep -Eq '^1 +peak_stress_MPa +(changed|beyond_margin)' phi.out || die "the table does not show scheme 1's peak as failing"
grep -q 'difference \[90% CI\]' phi.out || die "the table does not label the interval that decides"
xmllint --noout phi/gate.junit.xml || die "gate.junit.xml is not well-formed"
grep -q '<testcase classname="gate.scheme1" name="peak_stress_MPa">' phi/gate.junit.xml || die "no test case per cell"
grep -Eq 'rocksph gate: \*\*(changed|beyond_margin)\*\*' phi/gate.md || die "gate.md lacks the verdict"
grep -Eq '^\*\*(Beyond the margin|Changed, size unresolved)' phi/gate.md || die "gate.md lacks what was found"
grep -q '^\*\*Looks:\*\* 8 seeds at alpha 0.05' phi/gate.md || die "gate.md lacks its looks"
# The same change expected unchanged: exit 1, the runs kept (resumed, not redone).
"${gate[@]}" --config phi1_6.json --out phi >phi2.out 2>phi2.err; rc=$?
[ $rc -eq 1 ] || die "phi1 = 6 expected unchanged: exit $rc, expected 1"
grep -q '32 runs complete, 0 to do' phi2.err || die "the second gate redid its runs"
grep -Eq '<failure message="(changed|beyond_margin)' phi/gate.junit.xml || die "junit: no failure for a failing cell"

# A change of a key the golden's file leaves out at its default (unilateral platens) is named.
echo '{"loading": {"contact": "unilateral"}}' >unilateral.json
"$ROCKSPH" gate --base small.json --golden ref/ensemble.json --seeds 2 --schemes 4 --jobs 2 --config unilateral.json \
  --out uni >uni.out 2>uni.err; rc=$?
[ $rc -ne 2 ] || die "unilateral: exit 2: $(cat uni.err)"
jq -e '.changed_parameters == ["loading.contact: bilateral -> unilateral"]' uni/gate.json >/dev/null ||
  die "unilateral: changed_parameters $(jq -c .changed_parameters uni/gate.json)"

# Sequential: looks of 4 up to 8 seeds at O'Brien-Fleming's levels (0.0056 then 0.0444), every look reported.
"$ROCKSPH" gate --base small.json --golden ref/ensemble.json --max-seeds 8 --seeds-per-look 4 --jobs 2 --config harmless.json \
  --out seq >seq.out 2>/dev/null; rc=$?
[ $rc -le 3 ] && [ $rc -ne 2 ] || die "sequential: exit $rc"
jq -e '.looks_planned == 2 and (.looks | length) >= 1 and (.looks[0].alpha * 1e7 | round) == 55746 and
       ((.looks | length) == 1 or (.looks[1].alpha * 1e7 | round) == 444254) and .alpha_per_look == .looks[-1].alpha' \
  seq/gate.json >/dev/null || die "sequential: looks or alpha per look wrong: $(jq -c '{looks_planned, looks}' seq/gate.json)"

# Bad input: one line naming the field, exit 2.
bad() {  # expected-field, then the gate's arguments
  local field=$1; shift
  out=$("$ROCKSPH" "${BAD_CMD:-gate}" "$@" 2>&1 >/dev/null); rc=$?
  [ $rc -eq 2 ] || die "$*: exit $rc, expected 2 ($out)"
  [ "$(printf '%s\n' "$out" | grep -c .)" -eq 1 ] || die "$*: not one line: $out"
  grep -qF -- "$field" <<<"$out" || die "$*: message does not name $field: $out"
}
jq '.margins[0].metric = "peak_stres_MPa"' "${ROCKSPH_SOURCE_DIR:-.}/reference/gate.json" >unknown.json
jq '.margins[1].value = 0' "${ROCKSPH_SOURCE_DIR:-.}/reference/gate.json" >zero.json
jq '.runs.scheme4 |= .[0:7]' ref/ensemble.json >short.json
bad "margins[0].metric" --base small.json --golden ref/ensemble.json --margins unknown.json --out b1
bad "margins[1].value" --base small.json --golden ref/ensemble.json --margins zero.json --out b2
bad "golden.base_parameters" --golden ref/ensemble.json --out b3   # blessed with small.json, gated without
bad "--seeds" --base small.json --golden ref/ensemble.json --seeds 9 --out b4
bad "--max-seeds" --base small.json --golden ref/ensemble.json --max-seeds 12 --out b5
bad "golden.runs.scheme4" --base small.json --golden short.json --out b6
bad "--expect" --base small.json --golden ref/ensemble.json --expect maybe --out b7
bad "--golden" --base small.json --golden missing.json --out b8
bad "--seeds-per-look" --base small.json --golden ref/ensemble.json --batch 4 --max-seeds 8 --out b9  # the old name
bad "--seeds-per-look" --base small.json --golden ref/ensemble.json --seeds-per-look 1 --max-seeds 8 --out b10
bad "--seeds-per-look requires --max-seeds" --base small.json --golden ref/ensemble.json --seeds-per-look 4 --out b11
bad "--max-seeds: the golden ensemble has 8 seeds (1..8), not 12" --base small.json --golden ref/ensemble.json --max-seeds 12 --out b12
[ ! -e b1/gate.json ] && [ ! -e b3/runs ] || die "bad input wrote outputs"

# Under mpirun the verdicts and intervals are the local ones.
if "$ROCKSPH" gate --help | grep -q '^MPI: built in' && command -v mpirun >/dev/null 2>&1; then
  export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
  timeout 300 mpirun --allow-run-as-root --oversubscribe -x ASAN_OPTIONS -np 2 "$ROCKSPH" gate --base small.json \
    --golden ref/ensemble.json --seeds 8 --jobs 1 --config phi1_6.json --expect changed --out mpi >mpi.out 2>mpi.err ||
    die "mpirun gate: exit $?: $(tail -3 mpi.err)"
  [ "$(jq -c .cells phi/gate.json)" = "$(jq -c .cells mpi/gate.json)" ] || die "MPI cells differ from the local ones"
else
  skip_part "the MPI part (no MPI build or no mpirun)"
fi

# The calibration: independent null gates (one per family here), the scan, one realisation per change.
"$ROCKSPH" gate-calibrate --base small.json --golden ref/ensemble.json --pool pool --gates-per-family 1 --realisations 1 \
  --null-seeds 8 --change-seeds 4 --scan-seeds 1 --seeds-per-look 4 --jobs 2 --archive archive >cal.out 2>&1 ||
  die "gate-calibrate: exit $?: $(tail -3 cal.out)"
jq -e '.null.independent_gates == 4 and .null.per_size."8".independent_realisations == 4 and
       .null.per_size."4".independent_realisations == 8 and (.power.changes | length) == 8 and
       (.power.changes[0].realisations | length) == 1 and (.scan.points | length) == 8 and
       (.chaos_vs_heterogeneity.per_scheme.scheme4.peak_stress_MPa | has("chaos_sd") and has("golden_rank_z")) and
       (.operating_characteristic.per_size."8" | length) == 28' \
  pool/gate_calibration.json >/dev/null || die "gate_calibration.json lacks its rates"
grep -q "^gate-calibrate: pool read: 288 of 288 runs; 4 of 4 null gates, 8 of 8 scan points, 8 of 8 change realisations whole" \
  cal.out || die "the pool-read line does not say what was read: $(grep 'pool read' cal.out)"

# The archive alone (its 20 parts, one file each) is the pool: the same calibration, nothing run.
[ "$(ls archive | wc -l)" = 20 ] || die "the archive holds $(ls archive | wc -l) parts, not 20"
mkdir -p nopool
"$ROCKSPH" gate-calibrate --base small.json --golden ref/ensemble.json --pool nopool --gates-per-family 1 --realisations 1 \
  --null-seeds 8 --change-seeds 4 --scan-seeds 1 --seeds-per-look 4 --archive archive >arch.out 2>&1 ||
  die "gate-calibrate from the archive: exit $?: $(tail -3 arch.out)"
grep -q "^gate-calibrate: pool read: 288 of 288 runs" arch.out || die "the archive was not read whole: $(grep 'pool read' arch.out)"
! grep -q "runs done" arch.out || die "gate-calibrate ran parts the archive holds"
[ "$(ls nopool)" = gate_calibration.json ] || die "gate-calibrate from the archive wrote runs: $(ls nopool)"
strip='del(.wall_seconds, .commands)'
[ "$(jq -cS "$strip" pool/gate_calibration.json)" = "$(jq -cS "$strip" nopool/gate_calibration.json)" ] ||
  die "the calibration from the archive differs from the one from the runs"

# gate-calibrate's refusals come before anything runs or says what it read (issue 24).
mkdir -p emptypool
touch afile
cal=(--base small.json --golden ref/ensemble.json --gates-per-family 1 --realisations 1 --null-seeds 8 --change-seeds 4 --scan-seeds 1 --seeds-per-look 4)
BAD_CMD=gate-calibrate bad "--pool: missing is not a folder" "${cal[@]}" --no-run --pool missing
BAD_CMD=gate-calibrate bad "--pool: emptypool holds 0 of 288 planned runs complete and no whole null gate" "${cal[@]}" --no-run --pool emptypool
BAD_CMD=gate-calibrate bad "--out" "${cal[@]}" --pool newpool --out afile/cal.json
[ ! -e newpool ] || die "gate-calibrate with a bad --out ran its pool first"
BAD_CMD=gate-calibrate bad "--batch: renamed: give --seeds-per-look" --base small.json --golden ref/ensemble.json \
  --gates-per-family 1 --realisations 1 --null-seeds 8 --change-seeds 4 --scan-seeds 1 --batch 4 --pool oldname  # the old name
BAD_CMD=gate-calibrate bad "--seeds-per-look: must lie in 1..--null-seeds - 1" --base small.json --golden ref/ensemble.json \
  --gates-per-family 1 --realisations 1 --null-seeds 8 --change-seeds 4 --scan-seeds 1 --seeds-per-look 8 --pool oldname
[ ! -e oldname ] || die "gate-calibrate with a refused option ran its pool first"
[ $fail -eq 0 ] && echo "PASS gate"
finish $fail
