#!/usr/bin/env bash
# rocksph ensemble under mpirun -np 2: the same ensemble.json bytes (and the same run results) as a
# local run; resume under MPI; bad input and a failing rank end every rank with a non-zero exit
# instead of hanging. Skipped (exit 77) when the binary has no MPI or mpirun is missing.
set -u
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
if ! "$ROCKSPH" ensemble --help 2>/dev/null | grep -q '^MPI: built in'; then
  echo "SKIP: $ROCKSPH was built without MPI (configure with -DROCKSPH_MPI=ON, e.g. scripts/build.sh)"
  exit 77
fi
if ! command -v mpirun >/dev/null 2>&1; then
  echo "SKIP: mpirun not found (install openmpi-bin)"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail=0
die() { echo "FAIL $*"; fail=1; }
# OpenMPI itself leaks at exit (allocations in its dlopen-ed plugins, reported by LeakSanitizer as
# <unknown module>); the ensemble's own code paths are leak-checked by the local tests, so leak
# detection is off for the ranks only, and passed to them explicitly (-x).
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
mpi() { timeout 300 mpirun --allow-run-as-root --oversubscribe -x ASAN_OPTIONS -np 2 "$@"; }

cat >small.json <<'EOF'
{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0}}
EOF
args=(--config small.json --schemes 1,4 --seeds 3)

# The MPI build without mpirun runs locally.
env -u OMPI_COMM_WORLD_SIZE -u PMI_SIZE "$ROCKSPH" ensemble "${args[@]}" --jobs 2 --out local --quiet ||
  die "local run of the MPI build: exit $?"
grep -q '"mode": "local"' local/provenance.json || die "local run not recorded as local"

mpi "$ROCKSPH" ensemble "${args[@]}" --out mpi 2>mpi.stderr || die "mpirun: exit $?"
cat mpi.stderr
grep -q 'on 2 MPI ranks' mpi.stderr || die "not run on 2 MPI ranks"
grep -q '(rank 1, ' mpi.stderr || die "rank 1 did no run"
grep -q '"mode": "mpi"' mpi/provenance.json || die "provenance.json does not record MPI"
[ "$(find mpi -name result.json | wc -l)" -eq 6 ] || die "not 6 result.json files"
cmp -s local/ensemble.json mpi/ensemble.json && echo "ok   MPI and local ensemble.json identical" ||
  die "MPI and local ensemble.json differ: $(diff local/ensemble.json mpi/ensemble.json | head -5)"
strip() { awk '/^  "(provenance|performance)": \{$/ {skip=1; next} skip && /^  \},?$/ {skip=0; next} !skip' "$1"; }
for f in $(cd local && find . -name result.json | sort); do
  cmp -s <(strip "local/$f") <(strip "mpi/$f") || die "$f differs between MPI and local outside provenance/performance"
  cmp -s "local/${f%result.json}curve.csv" "mpi/${f%result.json}curve.csv" || die "${f%result.json}curve.csv differs"
done

# Resume under MPI: two runs gone, one truncated; rank 0 keeps the other three.
rm mpi/scheme1/seed1/result.json mpi/scheme4/seed2/result.json
head -c 500 mpi/scheme4/seed3/result.json >cut && mv cut mpi/scheme4/seed3/result.json
rm mpi/ensemble.json
mpi "$ROCKSPH" ensemble "${args[@]}" --out mpi 2>resume.stderr || die "MPI resume: exit $?"
grep -q '3 complete, 3 to do' resume.stderr || die "MPI resume did not keep 3 runs: $(head -1 resume.stderr)"
cmp -s local/ensemble.json mpi/ensemble.json && echo "ok   MPI resume: ensemble.json identical" ||
  die "MPI resume: ensemble.json differs"

# Bad input under MPI: every rank stops, non-zero exit, the message names the option.
mpi "$ROCKSPH" ensemble --config small.json --seeds 0 --out bad >bad.stdout 2>bad.stderr
rc=$?
{ [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q 'rocksph: error: --seeds' bad.stderr && [ ! -e bad/ensemble.json ]; } &&
  echo "ok   bad input under MPI: exit $rc" || { die "bad input under MPI: exit $rc"; cat bad.stderr; }

# A rank that fails mid-ensemble ends the job (MPI_Abort) instead of leaving rank 0 waiting.
ROCKSPH_ENSEMBLE_FAIL_RANK=1 mpi -x ROCKSPH_ENSEMBLE_FAIL_RANK "$ROCKSPH" ensemble "${args[@]}" --out failing \
  >fail.stdout 2>fail.stderr
rc=$?
{ [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ] && grep -q 'rocksph: error: rank 1: injected failure' fail.stderr &&
  [ ! -e failing/ensemble.json ]; } && echo "ok   failing rank 1 ends the job: exit $rc" ||
  { die "failing rank: exit $rc (124: hung)"; cat fail.stderr; }
exit $fail
