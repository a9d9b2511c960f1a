#!/usr/bin/env bash
# Hostile input: every case must end in a one-line error naming the field (or, in a
# --batch stream, one error answer for the bad line while the stream goes on), never in a crash, a
# silent wrap, an unbounded allocation or an exit 0 on a failed write.
set -u
. "$(dirname "$0")/common.bash"
failures=0
sanitized=0
grep -q "ROCKSPH_SANITIZE:BOOL=ON" "${ROCKSPH_BUILD_DIR:-/nonexistent}/CMakeCache.txt" 2>/dev/null && sanitized=1
bad() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# expect NAME RC FIELD CMD...: exit status RC, exactly one stderr line, containing FIELD (FIELD
# empty: nothing on stderr).
# Runs under a 20 s timeout and, in the plain build, a 4 GiB address-space limit (so that an
# unbounded allocation fails fast instead of eating the machine).
expect() {
  local name=$1 want=$2 field=$3
  shift 3
  (
    [ "$sanitized" -eq 1 ] || ulimit -v 4194304
    exec timeout 20 "$@"
  ) >"$name.out" 2>"$name.err" <"${STDIN:-/dev/null}"
  local rc=$? lines
  lines=$(wc -l <"$name.err")
  if [ "$rc" -ne "$want" ]; then bad "$name: exit $rc, expected $want: $(head -c 300 "$name.err")"; return; fi
  if [ -z "$field" ]; then
    if [ "$lines" -ne 0 ]; then bad "$name: stderr: $(head -c 300 "$name.err")"; else ok "$name"; fi
    return
  fi
  if [ "$lines" -ne 1 ]; then bad "$name: $lines stderr lines: $(head -c 300 "$name.err")"; return; fi
  if ! grep -qF -- "$field" "$name.err"; then bad "$name: stderr does not name '$field': $(cat "$name.err")"; return; fi
  ok "$name ($(head -c 200 "$name.err"))"
}

# A small, fast run for the cases that need a real result.json.
cat >small.json <<'JSON'
{"geometry": {"width": 0.005, "height": 0.01, "dx": 0.001}, "numerics": {"steps": 20}}
JSON
"$ROCKSPH" run --scheme 1 --config small.json --out run1 --quiet --threads 1 >/dev/null 2>&1 || bad "small run failed"

# --- 1. deep nesting: 100,000 levels of [ in every path that echoes a bad value --------------------
deep=$(python3 -c "print('[' * 100000 + ']' * 100000)")
echo "{\"sx\": $deep, \"sy\": 0, \"txy\": 0, \"c\": 30}" >deep_line.jsonl
echo '{"sx": 0, "sy": -10, "txy": 0, "c": 30}' >>deep_line.jsonl
STDIN=deep_line.jsonl expect deep_batch 1 "" "$ROCKSPH" drop --batch
if [ -s deep_batch.out ] && jq -s -e 'length == 2 and .[0].line == 1 and .[0].field == "sx" and (.[0].error | test("deeper")) and .[1].state == "intact"' deep_batch.out >/dev/null; then
  ok "deep_batch answers: $(head -c 160 deep_batch.out)"
else
  bad "deep_batch answers: $(head -c 300 deep_batch.out)"
fi
echo "{\"schema\": $deep}" >deep_schema.json
expect deep_compare 2 "deeper than 64" "$ROCKSPH" compare deep_schema.json deep_schema.json
expect deep_trends 2 "deeper than 64" "$ROCKSPH" verify --trends deep_schema.json deep_schema.json deep_schema.json deep_schema.json
echo "{\"geometry\": {\"width\": $deep}}" >deep_config.json
expect deep_config 2 "geometry.width" "$ROCKSPH" run --scheme 1 --config deep_config.json --out o_deep
# The ensemble's resume reads every planted result.json: a deep one is redone, not a crash.
mkdir -p ens/scheme1/seed1 && cp deep_schema.json ens/scheme1/seed1/result.json
expect deep_resume 0 "" "$ROCKSPH" ensemble --seeds 1 --schemes 1 --steps 2 --config small.json --out ens --quiet --jobs 1
# an echoed value is truncated, not written out whole
python3 -c "print('{\"schema\": \"' + 'x' * 100000 + '\"}')" >long_schema.json
expect long_echo 2 "schema" "$ROCKSPH" compare long_schema.json long_schema.json
[ "$(wc -c <long_echo.err)" -lt 1000 ] || bad "long_echo: $(wc -c <long_echo.err) bytes of error"
echo '{"numerics": {"steps": 3, "steps": 4}}' >dup.json
expect duplicate_key 2 "numerics.steps" "$ROCKSPH" run --scheme 1 --config dup.json --out o_dup

# --- 2. one bad line never ends a --batch stream ----------------------------------------------------
good='{"sx": 0, "sy": -10, "txy": 0, "c": 30}'
{
  echo "$good"
  printf '{"sx": 0, "sy": -10, "txy": 0, "c": 30, "state": "\xff\xfe"}\n'
  echo '{"sx": 1e400, "sy": -10, "txy": 0, "c": 30}'
  echo "$good"
  printf '{"sx": 0, "sy": -10, "txy": 0, "c": 30}\0{"junk": 1}\n'
  python3 -c "print('{\"sx\": 0, \"sy\": -10, \"txy\": 0, \"c\": 30, \"state\": \"' + 'x' * 2000000 + '\"}')"
  python3 -c "print('{\"sx\": 0, \"sy\": -10, \"txy\": 0, \"c\": 30, \"state\": \"' + 'x' * 500000 + '\"}')"
  echo "$good"
} >stream.jsonl
STDIN=stream.jsonl expect stream 1 "" "$ROCKSPH" drop --batch
if jq -s -e 'length == 8 and (map(.line) | .[1:3] == [2, 3] and .[4:7] == [5, 6, 7])
    and (map(has("error")) == [false, true, true, false, true, true, true, false])
    and .[2].field == "sx" and .[6].field == "state" and .[7].state == "intact"' stream.out >/dev/null 2>&1; then
  ok "stream: 8 answers, the 5 bad lines each with its line number, the stream went on"
else
  bad "stream answers: $(head -c 600 stream.out)"
fi
[ "$(wc -c <stream.out)" -lt 10000 ] || bad "stream: $(wc -c <stream.out) bytes out (the 2 MB line echoed?)"
STDIN=stream.jsonl expect bad_default 2 "--phi0" "$ROCKSPH" drop --batch --phi0 95
[ ! -s bad_default.out ] || bad "bad_default: answered lines despite a bad default"
expect hex_single 2 "--sx" "$ROCKSPH" drop --sx 0x10 --sy 0 --txy 0 --c 30

# --- 3. the specimen's memory is bounded before anything is allocated ---------------------------------
echo '{"geometry": {"width": 1.1, "height": 1.0, "dx": 1e-4}, "numerics": {"dt": 1e-8}}' >huge.json
expect huge_specimen 2 "geometry" "$ROCKSPH" run --scheme 1 --config huge.json --steps 1 --out o_huge
expect max_memory 2 "--max-memory limit" "$ROCKSPH" run --scheme 1 --steps 1 --max-memory 1M --out o_mem

# --- 4. no silent integer wrap ------------------------------------------------------------------------
echo '{"geometry": {"width": 4294967.296, "height": 0.003, "dx": 0.001}}' >wrap.json
expect wrap_width 2 "geometry.width" "$ROCKSPH" run --scheme 1 --config wrap.json --steps 1 --out o_wrap
expect threads_huge 2 "--threads" "$ROCKSPH" run --scheme 1 --steps 1 --threads 2147483647 --out o_thr
if [ -f run1/result.json ]; then
  jq '.lattice.nx = 4611686018427387904' run1/result.json >nx.json
  expect lattice_nx 2 "lattice.nx" "$ROCKSPH" verify --trends nx.json nx.json nx.json nx.json
fi

# --- 5. a Weibull shape whose cohesions under- or overflow -------------------------------------------
expect weibull_tiny 2 "--m" "$ROCKSPH" run --m 0.003 --steps 1 --config small.json --out o_m
echo '{"heterogeneity": {"weibull_m": 0.004, "mean_matched": true}}' >mm.json
expect weibull_mean 2 "heterogeneity.weibull_m" "$ROCKSPH" run --config mm.json --steps 1 --out o_mm

# --- 8. failed writes and failed reads are errors ----------------------------------------------------
if [ -w /dev/full ]; then
  ( "$ROCKSPH" drop --batch <stream.jsonl >/dev/full 2>full.err ); rc=$?
  if [ "$rc" -ne 0 ] && grep -q stdout full.err; then ok "batch > /dev/full: exit $rc ($(head -c 200 full.err))"; else bad "batch > /dev/full: exit $rc"; fi
  ( "$ROCKSPH" drop --sx 0 --sy 0 --txy 0 --c 30 >/dev/full 2>full1.err ); rc=$?
  if [ "$rc" -ne 0 ] && grep -q stdout full1.err; then ok "drop > /dev/full: exit $rc"; else bad "drop > /dev/full: exit $rc"; fi
fi
mkdir -p a_directory
STDIN=a_directory expect stdin_directory 2 "stdin" "$ROCKSPH" drop --batch

# --- 9. an empty option value is an error, not "unset" or 0 ------------------------------------------
expect empty_sx 2 "--sx" "$ROCKSPH" drop --sx '' --sy 0 --txy 0 --c 30
expect empty_steps 2 "--steps" "$ROCKSPH" run --scheme 1 --steps '' --out o_e1
expect empty_out 2 "--out" "$ROCKSPH" run --scheme 1 --steps 1 --out ''
expect empty_schemes 2 "--schemes" "$ROCKSPH" ensemble --seeds 1 --schemes '' --out o_e2

# --- 10. the output folder is checked before a long run starts -------------------------------------
touch a_file
expect out_unwritable 2 "--out" "$ROCKSPH" run --scheme 1 --steps 300 --threads 1 --out a_file/run --quiet
[ ! -e a_file/run ] || bad "out_unwritable: made a_file/run"
expect out_not_utf8 2 "--out" "$ROCKSPH" run --scheme 1 --config small.json --threads 1 --out $'run\xff' --quiet
[ ! -e $'run\xff' ] || bad "out_not_utf8: made the folder"
# ensemble --out too: refused before the first run (300 steps of the paper's specimen would take
# minutes under the 20 s limit), with nothing made
expect ens_out_unwritable 2 "--out" "$ROCKSPH" ensemble --seeds 1 --schemes 1 --steps 300 --jobs 1 --out a_file/ens --quiet
expect ens_out_not_utf8 2 "--out" "$ROCKSPH" ensemble --seeds 1 --schemes 1 --steps 300 --jobs 1 --out $'ens\xff' --quiet
[ ! -e $'ens\xff' ] || bad "ens_out_not_utf8: made the folder"

# --- minor: a file read is bounded -------------------------------------------------------------------
expect dev_zero 2 "config" "$ROCKSPH" run --scheme 1 --config /dev/zero --out o_zero
expect config_dir 2 "cannot read" "$ROCKSPH" run --scheme 1 --config a_directory --out o_dir

[ "$failures" -eq 0 ] && echo "input_hardening.sh: all passed" || echo "input_hardening.sh: $failures failed"
[ "$failures" -eq 0 ]
