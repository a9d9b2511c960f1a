#!/usr/bin/env bash
# rocksph compare: identical -> 0 and "bitwise identical"; a moved metric -> 1 naming it;
# missing file, malformed JSON, wrong schema -> 2 with one line naming the file and field.
set -u
: "${ROCKSPH:?set ROCKSPH to the rocksph binary}"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

params='{"geometry":{"width":0.01,"height":0.02,"dx":0.001},"material":{"phi0_deg":30.0,"phi1_deg":5.0,"k2":0.5},
 "heterogeneity":{"weibull_m":5.0,"seed":2020},"loading":{"platen_velocity":0.2},"numerics":{"dt":1.5e-7,"steps":100}}'
summary='{"peak_stress_MPa":41.25,"peak_strain":0.00018,"peak_step":60,"ae_before_peak":3,"ae_total":7,
 "ae_rate_max":4,"ae_rate_max_strain":0.00024,"failed_shear":6,"failed_tensile":1,"mode_changes":0,
 "capped_events":0,"capped_particles":0,"final_strain":0.0003,"fingerprint":"0123456789abcdef"}'
curve='{"step":[20,40,60,80,100],"strain":[6e-05,0.00012,0.00018,0.00024,0.0003],"stress_MPa":[10.5,25.0,41.25,30.0,20.0]}'
ae='{"bin_steps":20,"step_end":[20,40,60,80,100],"strain":[6e-05,0.00012,0.00018,0.00024,0.0003],"events":[0,1,2,4,0],"cumulative":[0,1,3,7,7]}'
prov='{"version":"0.1.0","compiler":"GNU 12","cxx_flags":"-O2","build_type":"Release"}'
cat >"$tmp/result.json" <<JSON
{"schema":"rocksph.result/1","parameters":$params,"provenance":$prov,"summary":$summary,"curve":$curve,"ae":$ae,
 "performance":{"wall_seconds":0.5,"particle_steps_per_second":1e6,"threads":1},"events":[],
 "lattice":{"nx":1,"ny":1,"dx_mm":1},"cohesion_MPa":[30],
 "final_state":{"x_mm":[0],"y_mm":[0],"ux_mm":[0],"uy_mm":[0],"state":[0],"fail_step":[-1],"sxx_MPa":[0],"syy_MPa":[0],"sxy_MPa":[0]}}
JSON
cat >"$tmp/golden.json" <<JSON
{"schema":"rocksph.golden/1","scheme":4,"weibull_m":5.0,"parameters":$params,"summary":$summary,"curve":$curve,
 "ae":$ae,"fingerprint":"0123456789abcdef","provenance":{"version":"0.1.0","compiler":"GNU 12","cxx_flags":"-O2",
 "build_type":"Release","blessed_utc":"2024-01-01T00:00:00Z","reason":"cli test"}}
JSON

# Identical: exit 0, bitwise identical, PASS.
out=$("$ROCKSPH" compare "$tmp/result.json" "$tmp/golden.json"); rc=$?
[ $rc -eq 0 ] || fail "identical: exit $rc, expected 0: $out"
grep -q "bitwise identical" <<<"$out" || fail "identical: no 'bitwise identical': $out"
grep -q "verdict: PASS" <<<"$out" || fail "identical: no PASS verdict: $out"

# Explicit tolerance file gives the same.
"$ROCKSPH" compare "$tmp/result.json" "$tmp/golden.json" --tolerances "${ROCKSPH_SOURCE_DIR}/reference/tolerances.json" >/dev/null \
  || fail "--tolerances: not 0"

# Peak stress edited: exit 1, the metric named in the verdict.
sed 's/"peak_stress_MPa":41.25/"peak_stress_MPa":41.5/' "$tmp/result.json" >"$tmp/edited.json"
out=$("$ROCKSPH" compare "$tmp/edited.json" "$tmp/golden.json"); rc=$?
[ $rc -eq 1 ] || fail "edited: exit $rc, expected 1: $out"
grep -q "verdict: FAIL: moved beyond tolerance: summary.peak_stress_MPa" <<<"$out" || fail "edited: verdict: $out"

# A parameter change fails as a parameter difference.
sed 's/"phi1_deg":5.0/"phi1_deg":6.0/' "$tmp/result.json" >"$tmp/phi1.json"
out=$("$ROCKSPH" compare "$tmp/phi1.json" "$tmp/golden.json"); rc=$?
[ $rc -eq 1 ] || fail "phi1: exit $rc, expected 1"
grep -q "material.phi1_deg" <<<"$out" || fail "phi1: key not named: $out"

# Bad input: exit 2, exactly one line on stderr naming the file (and field), nothing on stdout.
check_bad() {  # what, expected-substring, args...
  local what=$1 expect=$2; shift 2
  local err out rc
  out=$("$ROCKSPH" compare "$@" 2>"$tmp/err"); rc=$?
  err=$(cat "$tmp/err")
  [ $rc -eq 2 ] || fail "$what: exit $rc, expected 2 ($err)"
  [ -z "$out" ] || fail "$what: stdout not empty: $out"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$what: stderr not one line: $err"
  grep -q -- "$expect" <<<"$err" || fail "$what: '$expect' not in: $err"
}
check_bad "missing result" "$tmp/nope.json" "$tmp/nope.json" "$tmp/golden.json"
check_bad "missing golden" "$tmp/nope.json" "$tmp/result.json" "$tmp/nope.json"
check_bad "missing tolerances" "$tmp/nope.json" "$tmp/result.json" "$tmp/golden.json" --tolerances "$tmp/nope.json"
echo '{"schema": "rocksph.result/1", ' >"$tmp/broken.json"
check_bad "malformed" "broken.json: malformed JSON" "$tmp/broken.json" "$tmp/golden.json"
check_bad "wrong schema" "golden.json: schema" "$tmp/golden.json" "$tmp/golden.json"
sed 's/"stress_MPa":\[10.5,25.0,41.25,30.0,20.0\]/"stress_MPa":[10.5,25.0]/' "$tmp/result.json" >"$tmp/short.json"
check_bad "length mismatch" "short.json: curve.stress_MPa" "$tmp/short.json" "$tmp/golden.json"
echo "cli.compare: ok"
