#!/usr/bin/env bash
# rocksph drop: single mode, JSON Lines batch (good and bad lines, round-trip of numbers, streaming in
# bounded memory), and input errors.
set -euo pipefail
. "$(dirname "$0")/common.bash"
fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok   $*"; }
# jq -e exits non-zero unless the filter yields true.
check() { local what=$1 filter=$2 file=$3; jq -e "$filter" "$file" >/dev/null || { cat "$file"; fail "$what"; }; }

# --- single mode: SPEC.md §5 worked case, c = 30 MPa, uniaxial sigma1 just past 3.464c ---------------
"$ROCKSPH" drop --sx 0 --sy -103.9230484541327 --txy 0 --c 30 > single.json
check "single: keys" 'keys_unsorted == ["state","event","sx","sy","txy","k","r0","r1","capped"]' single.json
check "single: shear event" '.state == "shear" and .event == "shear" and .capped == false' single.json
check "single: k = sin5/sin30" '(.k - 0.17431148549531633 | fabs) < 1e-12' single.json
check "single: sigma1 after = 2.034c" '(-.sy / 30 - 2.034 | fabs) < 2.034e-3' single.json
check "single: sigma3 after = 1.430c" '(-.sx / 30 - 1.430 | fabs) < 1.430e-3' single.json
check "single: centre kept" '(-(.sx + .sy) / 2 - 51.96152422706632 | fabs) < 1e-9' single.json
ok "single mode worked case"
"$ROCKSPH" drop --sx -10 --sy -20 --txy 1 --c 30 > inside.json
check "single: inside untouched" '.event == null and .state == "intact" and .k == 1 and .sx == -10 and .sy == -20' inside.json
ok "single mode untouched (event null)"

# --- round trip: print -> parse gives the same double ---------------------------------------------
# The worked case's output fed back as an intact state (inside the intact radius: untouched, so the
# map is the identity) must come back as the same numbers.
sx=$(jq '.sx' single.json); sy=$(jq '.sy' single.json)
echo "{\"sx\": $sx, \"sy\": $sy, \"txy\": 0, \"c\": 30}" | "$ROCKSPH" drop --batch > back.json
jq -n -e --argjson a "$sx" --argjson b "$(jq '.sx' back.json)" '$a == $b' >/dev/null || fail "round trip of sx $sx"
jq -n -e --argjson a "$sy" --argjson b "$(jq '.sy' back.json)" '$a == $b' >/dev/null || fail "round trip of sy $sy"
# And 17-digit inputs that are not short decimals (thirds, sevenths, 0.1+0.2) survive bit-exactly.
awk 'BEGIN { for (i = 1; i <= 200; i++) printf "{\"sx\": %.17g, \"sy\": %.17g, \"txy\": %.17g, \"c\": 30}\n", -10 - i/3, -20 - i/7, 0.1 + 0.2 + i/1e5 }' > rt.jsonl
"$ROCKSPH" drop --batch < rt.jsonl > rt.out
jq -s -e --slurpfile o rt.out '[., $o] | transpose | all(.[0].sx == .[1].sx and .[0].sy == .[1].sy and .[0].txy == .[1].txy and .[1].event == null)' rt.jsonl >/dev/null \
  || fail "17-digit numbers did not round-trip"
ok "numbers round-trip ($sx, $sy and 200 x 3 seventeen-digit values)"

# --- batch: 3 good + 2 bad lines (and a blank line, skipped) ---------------------------------------
cat > mixed.jsonl <<'JSONL'
{"sx": 0, "sy": -110, "txy": 0, "c": 30}
{"sx": 0, "sy": -110, "txy": 0, "c": -1}
{"sx": -0.1, "sy": 0.6, "txy": 0, "c": 0.57735, "state": "intact", "phi0": 30, "phi1": 5}

{"sx": 1, "sy": "two", "txy": 0, "c": 30}
{"sx": 40, "sy": 40, "txy": 0, "c": 30, "state": "shear", "k1": 0.5, "k2": 1}
JSONL
set +e
"$ROCKSPH" drop --batch < mixed.jsonl > mixed.out 2> mixed.err
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "batch with bad lines: exit $rc, expected 1"
[ "$(wc -l < mixed.out)" -eq 5 ] || { cat mixed.out; fail "batch: expected 5 output lines"; }
sed -n 1p mixed.out > l1.json; sed -n 2p mixed.out > l2.json; sed -n 3p mixed.out > l3.json
sed -n 4p mixed.out > l4.json; sed -n 5p mixed.out > l5.json
check "batch line 1" '.event == "shear" and .state == "shear"' l1.json
check "batch line 2 names c" '.field == "c" and .line == 2 and (.error | startswith("c:"))' l2.json
check "batch line 3" '.event == "tensile" and .state == "tensile"' l3.json
check "batch line 5 (physical) names sy" '.field == "sy" and .line == 5 and (.error | test("sy"))' l4.json
check "batch line 6" '.state == "shear" and .capped == true and .event == null' l5.json
ok "batch: 3 good + 2 bad lines -> 5 answers in order, errors name field and line, exit 1"

printf 'not json\n{"sx": 1}\n[1, 2]\n{"sx": 0, "sy": 0, "txy": 0, "c": 30, "state": "broken"}\n{"sx": 0, "sy": 0, "txy": 0, "c": 30, "phi_0": 30}\n' > bad.jsonl
set +e
"$ROCKSPH" drop --batch < bad.jsonl > bad.out
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "all-bad batch: exit $rc"
jq -s -e 'map(.line) == [1, 2, 3, 4, 5] and (map(.field) == [null, "sy", null, "state", "phi_0"])' bad.out >/dev/null \
  || { cat bad.out; fail "all-bad batch: fields/lines"; }
ok "batch errors: malformed JSON, missing key, not an object, unknown state, unknown key"

# --- streaming: 100,000 lines in bounded memory ---------------------------------------------------
# Under AddressSanitizer freed memory sits in its quarantine, so resident memory grows with the input
# whatever the program does: the bound is asserted in the plain build only, and the sanitized build
# streams 20,000 lines (each line under ASan at -O0 costs about 30x; what it checks there, every
# line answered and none in error, does not need more).
sanitized=0
grep -q "ROCKSPH_SANITIZE:BOOL=ON" "${ROCKSPH_BUILD_DIR:-/nonexistent}/CMakeCache.txt" 2>/dev/null && sanitized=1
n=$( ((sanitized)) && echo 20000 || echo 100000)
gen() { awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) printf "{\"sx\": %d, \"sy\": %d, \"txy\": %g, \"c\": 30, \"state\": \"%s\"}\n", -(i % 97), -(i % 251), (i % 13) / 2, (i % 3 == 0 ? "intact" : (i % 3 == 1 ? "tensile" : "shear")) }'; }
gen 1000 > small.jsonl
gen "$n" > big.jsonl
if /usr/bin/time -v true >/dev/null 2>&1; then
  /usr/bin/time -v "$ROCKSPH" drop --batch < small.jsonl > small.out 2> small.time
  start=$(date +%s.%N)
  /usr/bin/time -v "$ROCKSPH" drop --batch < big.jsonl > big.out 2> big.time
  end=$(date +%s.%N)
  rss_small=$(awk -F: '/Maximum resident set size/ { print $2 + 0 }' small.time)
  rss_big=$(awk -F: '/Maximum resident set size/ { print $2 + 0 }' big.time)
  echo "max RSS: 1,000 lines ${rss_small} kB, $n lines ${rss_big} kB; $n lines in $(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.2f", b - a }') s"
  # Streaming: 100x the input may not cost more than 2 MB over the small run (no accumulation).
  if ((sanitized)); then
    echo "sanitized build: memory bound not asserted (ASan quarantine)"
  else
    [ "$rss_big" -le $((rss_small + 2048)) ] || fail "100,000 lines took ${rss_big} kB vs ${rss_small} kB for 1,000"
  fi
else
  "$ROCKSPH" drop --batch < big.jsonl > big.out
fi
[ "$(wc -l < big.out)" -eq "$n" ] || fail "$n lines in, $(wc -l < big.out) out"
! grep -q '"error"' big.out || fail "errors in the $n-line batch"
ok "$n-line batch streamed"

# --- single-mode input errors: exit non-zero, one stderr line naming the field ----------------------
expect_error() {
  local field=$1; shift
  set +e
  "$ROCKSPH" drop "$@" > err.out 2> err.err
  local rc=$?
  set -e
  [ "$rc" -ne 0 ] || fail "drop $* exited 0"
  [ "$(wc -l < err.err)" -eq 1 ] || { cat err.err; fail "drop $*: not one stderr line"; }
  grep -q -- "$field" err.err || { cat err.err; fail "drop $*: stderr does not name $field"; }
  [ ! -s err.out ] || fail "drop $*: wrote to stdout"
  ok "drop $* -> exit $rc: $(cat err.err)"
}
expect_error "c" --sx 0 --sy -10 --txy 0 --c -1
expect_error "state" --sx 0 --sy -10 --txy 0 --c 30 --state broken
expect_error "phi1" --sx 0 --sy -10 --txy 0 --c 30 --phi1 40
expect_error "k2" --sx 0 --sy -10 --txy 0 --c 30 --k2 0
expect_error "txy" --sx 0 --sy -10 --c 30
expect_error "sx" --sx nan --sy -10 --txy 0 --c 30
expect_error "batch" --batch --sx 0 < /dev/null
expect_error "rule" --sx 0 --sy -10 --txy 0 --c 30 --rule mohr
# A 50,000-digit number is refused in one line (it overflowed the stack of the regex check, exit 139).
set +e
"$ROCKSPH" drop --sx "$(head -c 50000 /dev/zero | tr '\0' 1)" --sy -10 --txy 0 --c 30 > err.out 2> err.err
rc=$?
set -e
[ "$rc" -eq 2 ] && [ "$(wc -l < err.err)" -eq 1 ] && grep -q "sx" err.err && [ ! -s err.out ] ||
  { head -c 300 err.err; fail "a 50,000-digit --sx: exit $rc"; }
ok "a 50,000-digit --sx -> exit 2: $(cut -c1-80 err.err)"

# --- rules: --rule and a line's "rule" pick the failure rule (docs/failure-rules.md) -------------
# Uniaxial shear failure (the worked case): hold_sigma3 keeps sigma3 = 0 and drops sigma1 to
# 2 Rt sin(5)/(1 - sin(5)) = 9.9223 MPa; cohesionless keeps the centre 51.96 with radius C sin(5).
"$ROCKSPH" drop --sx 0 --sy -103.9230484541327 --txy 0 --c 30 --rule hold_sigma3 > sigma3.json
check "hold_sigma3: sigma3 held at 0" '.sx == 0 and .event == "shear"' sigma3.json
check "hold_sigma3: sigma1 on the residual line" '(-.sy - 9.92227360216 | fabs) < 1e-9' sigma3.json
printf '%s\n' '{"sx": 0, "sy": -103.9230484541327, "txy": 0, "c": 30, "rule": "cohesionless"}' \
  '{"sx": 0, "sy": -103.9230484541327, "txy": 0, "c": 30, "rule": "hold_sigma3"}' \
  '{"sx": 0, "sy": -103.9230484541327, "txy": 0, "c": 30, "rule": "mohr"}' > rules.jsonl
set +e; "$ROCKSPH" drop --batch < rules.jsonl > rules.out; rc=$?; set -e
[ "$rc" -eq 1 ] || fail "a batch with an unknown rule exited $rc, expected 1"
sed -n 1p rules.out > r1.json; sed -n 2p rules.out > r2.json; sed -n 3p rules.out > r3.json
check "cohesionless: centre held, radius C sin5" '(-(.sx + .sy) / 2 - 51.96152422706632 | fabs) < 1e-9 and (.r1 - 51.96152422706632 * 0.08715574274765817 | fabs) < 1e-9' r1.json
jq -e --slurpfile s sigma3.json '. == $s[0]' r2.json >/dev/null || fail "the batch's rule hold_sigma3 differs from --rule hold_sigma3"
check "unknown rule named" '.field == "rule" and (.error | test("shu2020, hold_sigma3, cohesionless"))' r3.json
ok "--rule and per-line rule (hold_sigma3, cohesionless; an unknown one refused on its line)"

# --- a nonlocal onset's average (--onset-sx/-sy/-txy; a line's onset_sx/_sy/_txy) ----------------
# nonlocal_onset: a stress beyond the intact surface (uniaxial 200 MPa, c = 30) with an average inside
# it (60 MPa) stays intact and untouched; without an average the map is local and it fails.
"$ROCKSPH" drop --rule nonlocal_onset --sx -10 --sy -200 --txy 0 --c 30 --onset-sx -5 --onset-sy -60 --onset-txy 0 > held.json
check "nonlocal_onset: an average inside the surface holds the particle" '.state == "intact" and .event == null and .sy == -200' held.json
"$ROCKSPH" drop --rule nonlocal_onset --sx -10 --sy -200 --txy 0 --c 30 > alone.json
check "nonlocal_onset without an average: the local map" '.state == "shear" and .event == "shear"' alone.json
echo '{"sx": -10, "sy": -200, "txy": 0, "c": 30, "rule": "nonlocal_onset", "onset_sx": -5, "onset_sy": -60, "onset_txy": 0}' |
  "$ROCKSPH" drop --batch > held_batch.json
jq -e --slurpfile s held.json '. == $s[0]' held_batch.json >/dev/null || fail "the batch's onset average differs from --onset-*"
expect_error "onset_sx" --sx 0 --sy -10 --txy 0 --c 30 --onset-sx 0 --onset-sy -10 --onset-txy 0
expect_error "onset_txy" --rule nonlocal_onset --sx 0 --sy -10 --txy 0 --c 30 --onset-sx 0 --onset-sy -10
expect_error "onset-sy" --rule nonlocal_onset --sx 0 --sy -10 --txy 0 --c 30 --onset-sx 0 --onset-sy nan --onset-txy 0
expect_error "batch" --batch --onset-sx 0 < /dev/null
ok "--onset-*: the average reaches nonlocal_onset's drop; refused for a rule without one and in part"
echo "drop.sh: all passed"
