#!/usr/bin/env bash
# ensemble, gate and bless --ensemble take their folder's lock, as run and reproduce do: while
# another process holds DIR/.rocksph.lock (here this script, through flock(1), with a pid written into
# the file) each is refused at once with one line naming the option, the folder and that pid, exit 2,
# and runs nothing. (bless, converge, gate-calibrate and reproduce lock each ensemble folder they run
# into in the same place, run_local_ensemble.)
set -u
. "$(dirname "$0")/common.bash"
failures=0
bad() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

cat >small.json <<'JSON'
{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0}}
JSON

# Holds DIR's lock on fd 9 of this shell; the pid in the file is the one the refusal names.
hold() {
  mkdir -p "$1"
  exec 9>>"$1/.rocksph.lock"
  flock -n 9 || { bad "$1: could not take the lock"; return 1; }
  echo 4242 >"$1/.rocksph.lock"
}
release() { exec 9>&-; }

check_refused() {  # what, option, dir, lines of stderr (bless first says its reference folder), command...
  local what=$1 option=$2 dir=$3 lines=$4 rc start ms
  shift 4
  hold "$dir" || return
  start=$(date +%s%N)
  "$@" >"$what.out" 2>"$what.err"
  rc=$?
  ms=$((($(date +%s%N) - start) / 1000000))
  release
  if [ "$rc" -eq 2 ] && [ "$(wc -l <"$what.err")" -eq "$lines" ] && [ ! -s "$what.out" ] &&
    [ "$(tail -n 1 "$what.err")" = "rocksph: error: $option: $dir is being written by another rocksph process (pid 4242)" ]; then
    ok "$what: refused in $ms ms: $(cat "$what.err")"
  else
    bad "$what: exit $rc: $(head -c 300 "$what.err")"
  fi
  [ -z "$(find "$dir" -name result.json)" ] || bad "$what: a run was made while the lock was held"
  [ ! -e "$dir/ensemble.json" ] && [ ! -e "$dir/gate.json" ] && [ ! -e held_bless_golden/ensemble.json ] ||
    bad "$what: a document was written"
}

check_refused ensemble --out held_ensemble 1 "$ROCKSPH" ensemble --config small.json --schemes 1,4 --seeds 2 --jobs 1 --out held_ensemble
check_refused gate --out held_gate 1 "$ROCKSPH" gate --seeds 8 --jobs 1 --out held_gate
# bless refuses to run under CI before it looks at any folder; unset CI so the lock is what is tested.
check_refused bless_ensemble --work held_bless 2 env -u CI "$ROCKSPH" bless --ensemble --reason lock --config small.json --seeds 1 --jobs 1 \
  --work held_bless --out-dir held_bless_golden

# Released, the same ensemble runs.
"$ROCKSPH" ensemble --config small.json --schemes 1 --seeds 1 --jobs 1 --quiet --out held_ensemble 2>free.err ||
  bad "released: exit $?: $(head -c 300 free.err)"
[ -s held_ensemble/ensemble.json ] && ok "released: the ensemble ran" || bad "released: no ensemble.json"

[ "$failures" -eq 0 ] || { echo "cli.output_lock: $failures failed"; exit 1; }
echo "cli.output_lock: ok"
