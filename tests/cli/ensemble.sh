#!/usr/bin/env bash
# rocksph ensemble on a small specimen (12 x 24 particles, 2 schemes x 3 seeds): ensemble.json is the
# same bytes for --jobs 1 and --jobs 2, after a SIGKILL halfway and a restart, and after a corrupt
# result.json is redone; each run is repeatable alone with `rocksph run --config` of its parameters;
# bad input gives one line on stderr and a non-zero exit.
set -u
. "$(dirname "$0")/common.bash"
bg=
# A killed run in the background is ended too (common.bash's trap removes the scratch folder).
trap '[ -n "$bg" ] && kill -9 "$bg" 2>/dev/null; rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL $*"; fail=1; }

# The platen moves ten times faster than the paper's, so that particles fail within 300 steps.
cat >small.json <<'EOF'
{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0}}
EOF
args=(--config small.json --schemes 1,4 --seeds 3)

"$ROCKSPH" ensemble "${args[@]}" --jobs 1 --out j1 2>j1.stderr || die "jobs 1: exit $?"
cat j1.stderr
"$ROCKSPH" ensemble "${args[@]}" --jobs 2 --out j2 --quiet 2>j2.stderr || die "jobs 2: exit $?"
[ ! -s j2.stderr ] || die "--quiet printed: $(cat j2.stderr)"

n=$(find j1 -name result.json | wc -l)
[ "$n" -eq 6 ] || die "$n result.json files in j1, expected 6"
for f in ensemble.json provenance.json scheme1/seed1/result.json scheme4/seed3/curve.csv scheme4/seed3/ae.csv; do
  [ -s "j1/$f" ] || die "j1/$f missing"
done
[ -z "$(find j1 j2 -name '*.tmp.*')" ] || die "temporary files left behind"
grep -q '^ensemble: run 6 of 6 done: ' j1.stderr || die "no progress line for the last run"
grep -q '^  ae_total_falls: ' j1.stderr || die "no verdict lines"
grep -q '"schema": "rocksph.ensemble/1"' j1/ensemble.json || die "schema"
for key in peak_stress_MPa peak_strain ae_before_peak ae_total ae_rate_max ae_rate_max_strain failed_shear \
           failed_tensile stress_MPa_mean stress_MPa_sd peak_stress_rises ae_rate_max_after_peak sign_test_p ci95; do
  grep -q "\"$key\"" j1/ensemble.json || die "ensemble.json lacks $key"
done
grep -q '"verdict": *"\(robust\|on average only\|not reproduced\)"' j1/ensemble.json || die "no verdict in ensemble.json"
if grep -qE '"(date_utc|wall_seconds|hostname|host)"' j1/ensemble.json; then die "timings or hosts in ensemble.json"; fi
grep -q '"date_utc"' j1/provenance.json || die "provenance.json lacks date_utc"
cmp -s j1/ensemble.json j2/ensemble.json && echo "ok   --jobs 1 and --jobs 2 give the same ensemble.json" ||
  die "--jobs 1 and --jobs 2 differ: $(diff j1/ensemble.json j2/ensemble.json | head -5)"

# The report (needs gnuplot): a finished ensemble re-run with --report only re-reads its runs.
if command -v "${ROCKSPH_GNUPLOT:-gnuplot}" >/dev/null 2>&1; then
  "$ROCKSPH" ensemble "${args[@]}" --jobs 2 --out j1 --report 2>report.stderr || die "--report: exit $?"
  grep -q '6 complete, 0 to do' report.stderr || die "--report re-ran runs: $(head -1 report.stderr)"
  for f in report.md report.html figures/extra1_ensemble_stress_strain.png figures/extra1_ensemble_distributions.png \
           ensemble/ensemble_stress_strain.gp ensemble/ensemble_points.dat; do
    [ -s "j1/report/$f" ] || die "j1/report/$f missing"
  done
  for h in '## Weibull-seed ensemble' '### Trend verdicts' '### The paper'"'"'s single field beside the ensemble' \
           '| AE before peak | 1 | 318 |' '| final AE | 4 | 491 |'; do
    grep -qF "$h" j1/report/report.md || die "report.md lacks '$h'"
  done
  cmp -s j1/ensemble.json j2/ensemble.json || die "--report changed ensemble.json"
  echo "ok   --report wrote report.md with the ensemble section and its figures"
else
  skip_part "--report: no gnuplot"
fi

# One run alone, from its parameters block, gives the same fingerprint.
fingerprint() { sed -n 's/^ *"fingerprint": "\([0-9a-f]\{16\}\)",\{0,1\}$/\1/p' "$1"; }
parameters() { awk '/^  "parameters": \{$/ {on=1; print "{"; next} on && /^  \},?$/ {print "}"; exit} on {print}' "$1"; }
parameters j1/scheme4/seed2/result.json >params.json
"$ROCKSPH" run --config params.json --threads 1 --quiet --out alone || die "run --config: exit $?"
fa=$(fingerprint alone/result.json)
fe=$(fingerprint j1/scheme4/seed2/result.json)
[ -n "$fa" ] && [ "$fa" = "$fe" ] && echo "ok   scheme4/seed2 re-made alone: fingerprint $fa" ||
  die "scheme4/seed2 alone: fingerprint '$fa', ensemble '$fe'"

# A corrupt result.json and one of other parameters are redone; the rest are kept.
head -c 1000 j2/scheme1/seed2/result.json >cut && mv cut j2/scheme1/seed2/result.json
sed -i 's/"seed": 3,/"seed": 33,/' j2/scheme4/seed3/result.json
"$ROCKSPH" ensemble "${args[@]}" --jobs 2 --out j2 2>redo.stderr || die "redo: exit $?"
grep -q '4 complete, 2 to do' redo.stderr || die "redo did not keep 4 runs: $(head -1 redo.stderr)"
grep -q 'redo scheme1/seed2: unreadable' redo.stderr || die "no redo line for the truncated run"
grep -q 'redo scheme4/seed3: parameters differ: heterogeneity.seed is 33, planned 3' redo.stderr ||
  die "no redo line for the run of other parameters: $(cat redo.stderr)"
cmp -s j1/ensemble.json j2/ensemble.json && echo "ok   corrupt and mismatched runs redone, ensemble.json unchanged" ||
  die "ensemble.json differs after redoing two runs"

# Killed halfway (SIGKILL after the first result.json), then restarted: nothing finished is lost,
# and ensemble.json is the uninterrupted one. Longer runs, so that there is a middle to kill in.
cat >slow.json <<'EOF'
{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 1500}, "loading": {"platen_velocity": 2.0}}
EOF
slow=(--config slow.json --schemes 1,4 --seeds 3)
"$ROCKSPH" ensemble "${slow[@]}" --jobs 2 --out ref --quiet || die "slow reference: exit $?"
"$ROCKSPH" ensemble "${slow[@]}" --jobs 1 --out killed --quiet &
bg=$!
for _ in $(seq 1 3000); do
  [ -n "$(find killed -name result.json 2>/dev/null | head -1)" ] && break
  sleep 0.01
done
exec 3>&2 2>/dev/null  # no "Killed" notice from the shell
kill -9 "$bg"
wait "$bg"
exec 2>&3 3>&-
bg=
done_before=$(find killed -name result.json | wc -l)
if [ "$done_before" -ge 1 ] && [ "$done_before" -lt 6 ] && [ ! -e killed/ensemble.json ]; then
  echo "ok   killed with $done_before of 6 runs complete"
else
  die "kill: $done_before result.json files, ensemble.json $( [ -e killed/ensemble.json ] && echo present || echo absent)"
fi
"$ROCKSPH" ensemble "${slow[@]}" --jobs 2 --out killed 2>resume.stderr || die "resume: exit $?"
grep -q "$done_before complete, $((6 - done_before)) to do" resume.stderr ||
  die "resume did not keep the $done_before finished runs: $(head -1 resume.stderr)"
cmp -s ref/ensemble.json killed/ensemble.json && echo "ok   killed and resumed: ensemble.json identical" ||
  die "resumed ensemble.json differs: $(diff ref/ensemble.json killed/ensemble.json | head -5)"
[ -z "$(find killed -name '*.tmp.*')" ] || die "temporary files left after the resume"

# Re-planned with a fourth seed and killed after its first run: the old plan's ensemble.json is gone
# (it no longer describes the folder); the resumed re-plan writes the new one.
"$ROCKSPH" ensemble --config slow.json --schemes 1,4 --seeds 4 --jobs 1 --out killed --quiet &
bg=$!
for _ in $(seq 1 3000); do
  [ -e killed/scheme1/seed4/result.json ] && break
  sleep 0.01
done
exec 3>&2 2>/dev/null
kill -9 "$bg"
wait "$bg"
exec 2>&3 3>&-
bg=
[ -e killed/scheme1/seed4/result.json ] && [ ! -e killed/ensemble.json ] &&
  echo "ok   an interrupted re-plan leaves no ensemble.json of the old plan" ||
  die "re-plan killed: ensemble.json $( [ -e killed/ensemble.json ] && echo "of the old plan kept" || echo absent)"
"$ROCKSPH" ensemble --config slow.json --schemes 1,4 --seeds 4 --jobs 2 --out killed --quiet ||
  die "re-plan resumed: exit $?"
[ "$(jq '.seeds | length' killed/ensemble.json)" = 4 ] || die "the resumed re-plan's ensemble.json has not 4 seeds"

# Bad input: non-zero exit, one line on stderr naming the problem, no ensemble.json.
expect() {
  local name=$1 what=$2
  shift 2
  "$ROCKSPH" ensemble "$@" --out "bad-$name" >"$name.stdout" 2>"$name.stderr"
  local rc=$? bad=0
  [ "$rc" -ne 0 ] || { echo "FAIL $name: exit 0"; bad=1; }
  [ "$(wc -l <"$name.stderr")" -eq 1 ] || { echo "FAIL $name: not one line:"; cat "$name.stderr"; bad=1; }
  grep -qF -- "$what" "$name.stderr" || { echo "FAIL $name: no '$what':"; cat "$name.stderr"; bad=1; }
  [ ! -e "bad-$name/ensemble.json" ] || { echo "FAIL $name: ensemble.json written"; bad=1; }
  if [ "$bad" -eq 0 ]; then echo "ok   $name ($(cat "$name.stderr"))"; else fail=1; fi
}
expect seeds_zero      --seeds      --config small.json --seeds 0
expect scheme_nine     --schemes    --config small.json --seeds 2 --schemes 9
expect unknown_option  --frobnicate --config small.json --seeds 2 --frobnicate
expect no_seeds        --seeds      --config small.json
expect both_seeds      excludes     --config small.json --seeds 2 --seed-list 1,2
expect seed_list_bad   --seed-list  --config small.json --seed-list 1,x
expect repeated_seed   --seed-list  --config small.json --seed-list 3,3
expect shapes_bad      --shapes     --config small.json --seeds 2 --shapes 2.5,0
expect jobs_zero       --jobs       --config small.json --seeds 2 --jobs 0
expect steps_negative  --steps      --config small.json --seeds 2 --steps -1
expect missing_config  config       --config absent.json --seeds 2
finish $fail
