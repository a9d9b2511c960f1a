#!/usr/bin/env bash
# rocksph converge end to end on a small specimen (20 x 40 mm, dx = 2 and 1 mm, two seeds of scheme
# 1): convergence.json with the elastic series and the failure levels, the Markdown and its figures;
# a second invocation resumes (runs nothing); the fixed-grid cohesion at dx = 1 mm reproduces the
# ordinary run bit for bit; bad options give one line naming the option and exit 2.
set -u
. "$(dirname "$0")/common.bash"
fail=0
die() { echo "FAIL $*"; fail=1; }

echo '{"geometry": {"width": 0.02, "height": 0.04}, "numerics": {"steps": 3000}}' >small.json
"$ROCKSPH" converge --config small.json --dx 2,1 --h-over-dx 1.2 --other-h-spacings 2,1 --schemes 1 --seeds 2 --jobs 2 --threads 2 \
  --fixed-h 0 --out study >out.txt 2>err.txt || die "converge: exit $? $(tail -3 err.txt)"
for f in convergence.json convergence.md figures/convergence_elastic.png figures/convergence_failure.png \
  elastic/h1.2-plain/dx1.json elastic/h1.2-corrected/dx2.json failure/dx2/scheme1/seed2/result.json; do
  [ -s "study/$f" ] || die "study/$f missing"
done
jq -e '.schema == "rocksph.convergence/1" and (.elastic | length) == 2 and (.failure[0].quantities | length) == 14' \
  study/convergence.json >/dev/null || die "document layout"
# The plain series' P-wave speed tends to the lattice factor times the continuum (SPEC.md §4).
jq -e '.elastic[0].quantities[0] | .quantity == "p_wave_speed" and (.limit_factor - 0.9452 | fabs) < 1e-4
  and (.levels[1].error_vs_limit | fabs) < 0.01' study/convergence.json >/dev/null || die "p-wave limit"
grep -q 'failure runs at dx = 1 mm' err.txt || die "no progress line"
grep -q '^scheme 1, peak_stress: ' out.txt || die "no summary on stdout"

# Resumed: nothing re-run, the same elastic numbers.
jq -S .elastic study/convergence.json >e1.json
"$ROCKSPH" converge --config small.json --dx 2,1 --h-over-dx 1.2 --other-h-spacings 2,1 --schemes 1 --seeds 2 --jobs 2 --threads 2 \
  --fixed-h 0 --out study >out2.txt 2>err2.txt || die "resume: exit $?"
[ "$(grep -c '2 runs, 2 complete, 0 to do' err2.txt)" -eq 2 ] || die "resume re-ran: $(head -5 err2.txt)"
[ "$(jq -S .elastic study/convergence.json)" = "$(cat e1.json)" ] || die "elastic changed on resume"

# The elastic series alone, from the cache: a document without failure schemes (this crashed once).
"$ROCKSPH" converge --config small.json --dx 2,1 --h-over-dx 1.2 --other-h-spacings 2,1 --elastic-only --no-run --out study \
  >out3.txt 2>err3.txt || die "--elastic-only --no-run: exit $? $(tail -2 err3.txt)"
jq -e '(.elastic | length) == 2 and (.failure | length) == 0' study/convergence.json >/dev/null ||
  die "--elastic-only: $(jq -c '{e: (.elastic | length), f: (.failure | length)}' study/convergence.json)"

# A tampered cache is named by file and field, exit 2: not a raw [json.exception] (issue 24).
cp -r study tampered
jq '.p_wave_speed = "fast"' study/elastic/h1.2-plain/dx2.json >tampered/elastic/h1.2-plain/dx2.json
"$ROCKSPH" converge --config small.json --dx 2,1 --h-over-dx 1.2 --other-h-spacings 2,1 --elastic-only --no-run --out tampered \
  >out4.txt 2>err4.txt; rc=$?
[ $rc -eq 2 ] && grep -q 'dx2.json.p_wave_speed: must be a number' err4.txt && ! grep -q 'json.exception' err4.txt ||
  die "tampered cache: exit $rc: $(cat err4.txt)"
# The same for a pool or ensemble run's result.json: a tampered run is named, not a type_error.
jq '.performance.threads = "one"' study/failure/dx2/scheme1/seed2/result.json >tampered/failure/dx2/scheme1/seed2/result.json
"$ROCKSPH" converge --config small.json --dx 2,1 --h-over-dx 1.2 --other-h-spacings 2,1 --schemes 1 --seeds 2 --no-run \
  --fixed-h 0 --out tampered >out5.txt 2>err5.txt; rc=$?
! grep -q 'json.exception' err5.txt || die "tampered run result: a raw exception: $(cat err5.txt)"

# The fixed-h path (issue 22): h = 2 mm at dx = 2 and 1 mm, so h/dx 1 and 2; the time step from the
# Courant limit of h (1.5e-7 s x 2 / 1.2), the steps and samples scaled to the same final strain.
"$ROCKSPH" converge --config small.json --dx 2,1 --fixed-h 2 --fixed-h-spacings 2,1 --failure-only --schemes 1 --seeds 2 \
  --jobs 2 --out fixedh >out6.txt 2>err6.txt || die "--fixed-h: exit $? $(tail -3 err6.txt)"
for dx in 2 1; do
  r=fixedh/failure-h2/dx$dx/scheme1/seed1/result.json
  jq -e --argjson h "$((2 / dx))" '.parameters.geometry.h_over_dx == $h and (.parameters.numerics.dt - 2.5e-7 | fabs) < 1e-20
    and .parameters.numerics.steps == 1800 and .parameters.numerics.curve_every == 12' "$r" >/dev/null ||
    die "fixed-h run at dx $dx: $(jq -c '.parameters.geometry, .parameters.numerics' "$r")"
done
jq -e '.failure_fixed_h.h_mm == 2 and (.failure_fixed_h.schemes[0].quantities | length) == 14
  and ([.failure_fixed_h.schemes[0].quantities[] | has("objectivity")] | all)
  and ([.failure_fixed_h.schemes[0].quantities[] | has("paper_resolution_error")] | any | not)' fixedh/convergence.json >/dev/null ||
  die "fixed-h document: $(jq -c '.failure_fixed_h | {h_mm, n: (.schemes[0].quantities | length)}' fixedh/convergence.json)"
[ -s fixedh/figures/convergence_fixed_h.png ] && grep -q '### Failure at fixed h = 2 mm' fixedh/convergence.md ||
  die "no fixed-h section or figure"
jq -e 'has("failure_fixed_h") | not' study/convergence.json >/dev/null || die "a fixed-h part with --fixed-h 0"
"$ROCKSPH" converge --config small.json --dx 2,1 --fixed-h 1.3 --failure-only --out bad_h >/dev/null 2>err7.txt; rc=$?
[ $rc -eq 2 ] && grep -q -- '--fixed-h: 1.3 mm does not scale numerics.steps' err7.txt || die "--fixed-h 1.3: exit $rc $(cat err7.txt)"
"$ROCKSPH" converge --config small.json --dx 2,1 --fixed-h -1 --failure-only --out bad_h >/dev/null 2>err8.txt; rc=$?
[ $rc -eq 2 ] && grep -q -- '--fixed-h: must be one smoothing length' err8.txt || die "--fixed-h -1: exit $rc $(cat err8.txt)"

# The fixed 1 mm grid at dx = 1 mm is the ordinary field: the same fingerprint.
fp() { jq -r .summary.fingerprint "$1"; }
echo '{"geometry": {"width": 0.02, "height": 0.04}, "numerics": {"steps": 600}}' >a.json
echo '{"geometry": {"width": 0.02, "height": 0.04}, "numerics": {"steps": 600}, "heterogeneity": {"cell": 0.001}}' >b.json
"$ROCKSPH" run --scheme 2 --config a.json --quiet --out ra || die "run a"
"$ROCKSPH" run --scheme 2 --config b.json --quiet --out rb || die "run b"
[ "$(fp ra/result.json)" = "$(fp rb/result.json)" ] || die "cell = dx changed the run"
jq -e '.parameters.heterogeneity.cell == 0.001' rb/result.json >/dev/null || die "cell not recorded"
jq -e '.parameters.heterogeneity | has("cell") | not' ra/result.json >/dev/null || die "default cell written"

# Bad options.
bad() {
  local want=$1
  shift
  "$ROCKSPH" converge --out bad "$@" >/dev/null 2>bad.txt
  local rc=$?
  [ $rc -eq 2 ] || die "converge $*: exit $rc, want 2"
  [ "$(wc -l <bad.txt)" -eq 1 ] || die "converge $*: $(wc -l <bad.txt) lines"
  grep -q -- "$want" bad.txt || die "converge $*: $(cat bad.txt)"
}
bad --dx --dx 2,1,0.3
bad --dx --dx 2,x
bad --dx --dx 2,      # an empty last item (was read as 2)
bad --dx --dx 0x2     # not decimal (was read as 2)
bad --fixed-h --fixed-h 0x5 --no-run --failure-only   # not decimal (read as 0, the path silently off)
bad --dx --dx 3,1.5
bad --seeds --seeds 1
bad --cell --cell -1
bad --elastic-only --elastic-only --failure-only
bad --other-h-spacings --h-dx 2,1   # the old name
bad --other-h-spacings --other-h-spacings 2,1.5
exit $fail
