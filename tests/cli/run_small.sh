#!/usr/bin/env bash
# A short rocksph run: result.json with schema rocksph.result/1, curve.csv, ae.csv and VTK snapshots;
# its parameters block, fed back as --config, reproduces the fingerprint; 1 and 2 threads agree.
set -u
. "$(dirname "$0")/common.bash"
STEPS=${STEPS:-200}
fail=0
die() { echo "FAIL $*"; fail=1; }

# The summary's fingerprint line (result.json puts each summary key on its own line).
fingerprint() { sed -n 's/^ *"fingerprint": "\([0-9a-f]\{16\}\)",\{0,1\}$/\1/p' "$1"; }
# The parameters block: from '  "parameters": {' to the next line that is '  }' or '  },'.
parameters() { awk '/^  "parameters": \{$/ {on=1; print "{"; next} on && /^  \},?$/ {print "}"; exit} on {print}' "$1"; }

"$ROCKSPH" run --scheme 2 --steps "$STEPS" --threads 2 --vtk-every 100 --out a 2>a.stderr || die "run a: exit $?"
cat a.stderr
for f in result.json curve.csv ae.csv vtk/step_000100.vtk vtk/step_000200.vtk; do
  [ -s "a/$f" ] || die "a/$f missing"
done
[ -z "$(find a -name '*.tmp.*')" ] || die "temporary files left in a"
grep -q '^  "schema": "rocksph.result/1",$' a/result.json || die "schema line"
grep -q ' M particle-steps/s on 2 threads' a.stderr || die "no final throughput line"
[ "$(head -1 a/curve.csv)" = "step,strain,stress_MPa" ] || die "curve.csv header"
[ "$(head -1 a/ae.csv)" = "step_end,strain,events,cumulative,energy_J_per_m" ] || die "ae.csv header"
[ "$(wc -l <a/ae.csv)" -eq $((STEPS / 20 + 1)) ] || die "ae.csv rows"
grep -q '^POINTS 5000 double$' a/vtk/step_000100.vtk || die "vtk point count"
fa=$(fingerprint a/result.json)
[ -n "$fa" ] || die "no fingerprint in a/result.json"

parameters a/result.json >params.json
grep -q '"weibull_m": 3.0' params.json || die "parameters block lacks weibull_m = 3"
"$ROCKSPH" run --config params.json --threads 2 --quiet --out b 2>b.stderr || die "run b: exit $?"
[ ! -s b.stderr ] || die "--quiet printed: $(cat b.stderr)"
fb=$(fingerprint b/result.json)

"$ROCKSPH" run --config params.json --threads 1 --quiet --out c || die "run c: exit $?"
fc=$(fingerprint c/result.json)

echo "fingerprints: a=$fa (2 threads) b=$fb (config from a) c=$fc (1 thread)"
[ "$fa" = "$fb" ] || die "the parameters block does not reproduce the fingerprint"
[ "$fa" = "$fc" ] || die "1 and 2 threads disagree"
grep -q '"threads": 1' c/result.json || die "c does not record 1 thread"
# Same parameters, same science: everything but provenance and performance is identical.
strip() { awk '/^  "(provenance|performance)": \{$/ {skip=1; next} skip && /^  \},?$/ {skip=0; next} !skip' "$1"; }
cmp -s <(strip a/result.json) <(strip c/result.json) || die "a and c differ outside provenance/performance"
cmp -s a/curve.csv c/curve.csv || die "curve.csv differs"
exit $fail
