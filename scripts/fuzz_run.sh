#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time: scripts/fuzz_run.sh BINARY NAME SECONDS WORKDIR
# Seeds: tests/fuzz/corpus/NAME (read only); new inputs go to WORKDIR/corpus/NAME (emptied first
# unless FUZZ_KEEP=1), findings to WORKDIR/artifacts/NAME/, the log to WORKDIR/logs/NAME.log.
# Prints one line: CPU time, executions, exec/s, coverage (cov, ft), the work corpus before and
# after, the verdict. Exit 0 when libFuzzer found nothing (no crash, sanitizer report, leak, timeout, OOM).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin=$1 name=$2 seconds=$3 work=$4
seeds=$root/tests/fuzz/corpus/$name
corpus=$work/corpus/$name
artifacts=$work/artifacts/$name
log=$work/logs/$name.log
[ "${FUZZ_KEEP:-0}" = 1 ] || rm -rf "$corpus" "$artifacts"
mkdir -p "$corpus" "$artifacts" "$work/logs"
dict=()
[ -f "$root/tests/fuzz/$name.dict" ] && dict=(-dict="$root/tests/fuzz/$name.dict")
before=$(find "$corpus" -type f | wc -l)
nseeds=$(find "$seeds" -type f | wc -l)
# -timeout: one input over FUZZ_TIMEOUT seconds (default 10; the inputs take well under 1 s) is a
# hang. libFuzzer measures it in wall time: on a machine loaded many times over, a fuzzer at nice 19
# can wait longer than that for the CPU, so raise it there. -rss_limit_mb: over 2 GiB is a finding.
"$bin" "$corpus" "$seeds" "${dict[@]}" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" >"$log" 2>&1
rc=$?
# CPU seconds of the fuzzer (this shell's children, user + system): on a shared machine the wall time
# says little about how much fuzzing was done. `times` runs in this shell: in a pipe it would run in
# a fork, which has no children.
times >"$work/logs/$name.times"
cpu=$(tail -1 "$work/logs/$name.times" | awk '{ t = 0; for (i = 1; i <= 2; ++i) { split($i, a, "m"); t += a[1] * 60 + a[2] } printf "%.0f", t }')
after=$(find "$corpus" -type f | wc -l)
stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -1; }
cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$log" | tail -1)
findings=$(find "$artifacts" -type f | wc -l)
verdict=ok
if [ "$rc" != 0 ] || [ "$findings" != 0 ]; then verdict="FINDING (exit $rc, $findings artifacts in $artifacts, log $log)"; fi
printf 'fuzz %-10s %s s (CPU %s s): %s runs, %s exec/s, %s, corpus %s seeds + %s -> %s, peak rss %s MB: %s\n' \
  "$name" "$seconds" "$cpu" "$(stat number_of_executed_units)" "$(stat average_exec_per_sec)" "${cov:-cov: ? ft: ?}" \
  "$nseeds" "$before" "$after" "$(stat peak_rss_mb)" "$verdict"
if [ "$verdict" != ok ]; then
  grep -m1 -A30 -E '^==[0-9]+==|runtime error|deadly signal|Timeout|out-of-memory|LeakSanitizer' "$log" || tail -30 "$log"
  exit 1
fi
