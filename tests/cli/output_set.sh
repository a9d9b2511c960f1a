#!/usr/bin/env bash
# A run's files are one set: a second run into the same --out is refused at once (naming the folder
# and the first run's pid) while the first finishes; a run killed at any point (SIGKILL before each
# rename it makes, and at random times) leaves the complete old set or the complete new one.
set -u
. "$(dirname "$0")/common.bash"
failures=0
bad() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

cat >tiny.json <<'JSON'
{"geometry": {"width": 0.005, "height": 0.01, "dx": 0.001}}
JSON
cat >slow.json <<'JSON'
{"geometry": {"width": 0.03, "height": 0.06, "dx": 0.001}}
JSON

# One set: result.json's curve and AE bins are curve.csv and ae.csv, its step count gives vtk/.
# Prints the set's step count; fails when the files disagree.
check_set() {
  local d=$1 every=$2 steps n rows
  steps=$(jq -e '.parameters.numerics.steps' "$d/result.json") || { echo "unreadable result.json"; return 1; }
  n=$(jq '.curve.step | length' "$d/result.json")
  rows=$(($(wc -l <"$d/curve.csv") - 1))
  [ "$n" -eq "$rows" ] || { echo "curve.csv has $rows rows, result.json $n ($steps steps)"; return 1; }
  [ "$(jq '.curve.step[-1]' "$d/result.json")" = "$(tail -n 1 "$d/curve.csv" | cut -d, -f1)" ] ||
    { echo "curve.csv's last step is not result.json's"; return 1; }
  n=$(jq '.ae.step_end | length' "$d/result.json")
  rows=$(($(wc -l <"$d/ae.csv") - 1))
  [ "$n" -eq "$rows" ] || { echo "ae.csv has $rows rows, result.json $n"; return 1; }
  n=$(find "$d/vtk" -name 'step_*.vtk' 2>/dev/null | wc -l)
  [ "$n" -eq $((steps / every)) ] || { echo "vtk/ has $n snapshots, $steps steps every $every want $((steps / every))"; return 1; }
  echo "$steps"
}

# --- A second writer is refused while the first runs and finishes. -----------------------------
"$ROCKSPH" run --scheme 1 --config slow.json --steps 4000 --threads 1 --quiet --out shared >first.out 2>first.err &
first=$!
for _ in $(seq 100); do
  [ -s shared/.rocksph.lock ] && break
  sleep 0.1
done
start=$(date +%s%N)
"$ROCKSPH" run --scheme 1 --config tiny.json --steps 10 --threads 1 --quiet --out shared >second.out 2>second.err
rc=$?
ms=$((($(date +%s%N) - start) / 1000000))
kill -0 "$first" 2>/dev/null || bad "concurrent: the first run finished before the second started (make it longer)"
if [ "$rc" -eq 2 ] && [ "$(wc -l <second.err)" -eq 1 ] &&
  grep -qF -- "--out" second.err && grep -qF "shared is being written by another rocksph process (pid $first)" second.err; then
  ok "concurrent second writer refused in $ms ms: $(cat second.err)"
else
  bad "concurrent second writer: exit $rc: $(head -c 300 second.err)"
fi
[ "$ms" -lt 5000 ] || bad "concurrent: the refusal took $ms ms"
wait "$first"
rc=$?
[ "$rc" -eq 0 ] || bad "concurrent: the first run: exit $rc: $(head -c 300 first.err)"
[ "$(jq '.parameters.numerics.steps' shared/result.json 2>/dev/null)" = 4000 ] || bad "concurrent: the first run's set is not in shared/"
[ -z "$(find . -maxdepth 1 -name '.shared.rocksph-*')" ] || bad "concurrent: staging left beside shared/"

# --- SIGKILL before each rename of a run: the old set or the new, never a mix. -----------------
old_set() { rm -rf k && "$ROCKSPH" run --scheme 1 --config tiny.json --steps 60 --vtk-every 2 --threads 1 --quiet --out k; }
# Under the sanitizers (ASAN_OPTIONS set by scripts/test.sh) ptrace and LeakSanitizer do not mix.
if command -v strace >/dev/null 2>&1 && [ -z "${ASAN_OPTIONS:-}" ]; then
  seen_old=0 seen_new=0 completed=0
  for n in $(seq 1 80); do
    old_set || { bad "kill: the old run failed"; break; }
    echo "mine" >k/notes.txt
    # (through sh, whose stderr takes the "Killed" notice, not this script's)
    sh -c 'strace "$@"; exit $?' sh -f -qq -o /dev/null -e trace=rename,renameat,renameat2 \
      -e inject=rename,renameat,renameat2:signal=SIGKILL:when=$n \
      "$ROCKSPH" run --scheme 1 --config tiny.json --steps 40 --vtk-every 2 --threads 1 --quiet --out k >/dev/null 2>&1
    rc=$?
    if ! got=$(check_set k 2); then bad "kill before rename $n: mixed set: $got"; continue; fi
    [ "$(cat k/notes.txt 2>/dev/null)" = mine ] || bad "kill before rename $n: notes.txt lost"
    case $got in 60) seen_old=$((seen_old + 1)) ;; 40) seen_new=$((seen_new + 1)) ;; *) bad "kill before rename $n: $got steps" ;; esac
    if [ "$rc" -eq 0 ]; then completed=$n; break; fi
  done
  if [ "$completed" -gt 0 ] && [ "$seen_old" -gt 0 ]; then
    ok "kill before each of $((completed - 1)) renames: the old set $seen_old times, the new $seen_new times"
  else
    bad "kill loop: completed at $completed, old $seen_old, new $seen_new"
  fi
else
  skip_part "the rename-by-rename kill (no strace)"
fi

# --- SIGKILL at random times. --------------------------------------------------------------------
for i in 1 2 3 4 5 6; do
  old_set || { bad "random kill: the old run failed"; break; }
  "$ROCKSPH" run --scheme 1 --config tiny.json --steps 40 --vtk-every 2 --threads 1 --quiet --out k >/dev/null 2>&1 &
  pid=$!
  sleep "0.0$((RANDOM % 10))"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  got=$(check_set k 2) || bad "random kill $i: mixed set: $got"
done
ok "random kills: each left a complete set"

# The next run removes what a killed one left beside the folder.
"$ROCKSPH" run --scheme 1 --config tiny.json --steps 40 --threads 1 --quiet --out k || bad "run after the kills failed"
[ -z "$(find . -maxdepth 1 -name '.k.rocksph-*')" ] || bad "staging folders of killed runs left beside k/"
[ -z "$(find k -name '.vtk.tmp.*')" ] || bad "a .vtk.tmp folder left in k/"

echo "$failures failed"
finish "$failures"
