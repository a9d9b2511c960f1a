#!/usr/bin/env bash
# No raw library exception reaches the user (issue 24): rocksph's own documents, read back by the
# commands that read them and tampered field by field (a string, null or an array in place of the
# value, or the key deleted), give a one-line error naming the file or field (exit 2), a verdict, or
# a result; never "[json.exception...]", an internal error (exit 1 with "rocksph: error:") or a crash.
# Per document up to $TAMPER_PATHS of its paths (default 30, 8 under the sanitizers; array indices
# folded to 0, evenly spaced), four tamperings each:
#   objectivity --study      the committed studies of the objectivity study (reference/objectivity;
#                            a third of the paths)
#   gate-calibrate --no-run  the golden ensemble and the margins (read before the pool is)
#   compare                  a run's result.json, as the result and as the golden
#   reproduce                the reference folder's calibration, convergence and objectivity
#                            documents, their middle path as a string and deleted (a try that
#                            reads runs the small specimen's 4 schemes; one that is refused, nothing)
set -u
. "$(dirname "$0")/common.bash"
src=${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source folder}
# Under the sanitizers every command is several times slower and what they look for (memory errors
# in the readers) the fuzzers cover: fewer paths there.
sanitized=0
grep -q "ROCKSPH_SANITIZE:BOOL=ON" "${ROCKSPH_BUILD_DIR:-/nonexistent}/CMakeCache.txt" 2>/dev/null && sanitized=1
max=${TAMPER_PATHS:-$( ((sanitized)) && echo 8 || echo 30)}
report_values='"x" DEL'
((sanitized)) && report_values='"x"'

fail=0 tries=0
die() { echo "FAIL $*"; fail=1; }

tamper() {  # DOC TARGET PATHS VALUES CMD...: DOC's tampered copies written to TARGET, CMD run on each
  local doc=$1 target=$2 n=$3 values=$4 step i v out rc
  local -
  set -f  # the values are words, not patterns ([] among them)
  shift 4
  mapfile -t paths < <(jq -c '[paths | map(if type == "number" then 0 else . end)] | unique | .[]' "$doc")
  step=$(((${#paths[@]} + n - 1) / n))
  for ((i = step / 2; i < ${#paths[@]}; i += step)); do
    for v in $values; do
      if [ "$v" = DEL ]; then jq "delpaths([${paths[$i]}])" "$doc" >"$target"; else jq "setpath(${paths[$i]}; $v)" "$doc" >"$target"; fi
      out=$("$@" 2>&1 >/dev/null)
      rc=$?
      tries=$((tries + 1))
      if grep -q 'json\.exception' <<<"$out" || [ "$rc" -ge 3 ] || { [ "$rc" -eq 1 ] && grep -q '^rocksph: error:' <<<"$out"; }; then
        die "$(basename "$doc") ${paths[$i]} = $v: $1 ${2:-}: exit $rc: $(tail -1 <<<"$out" | cut -c1-200)"
      elif [ "$rc" -eq 2 ] && ! tail -1 <<<"$out" | grep -q '^rocksph: error: '; then
        die "$(basename "$doc") ${paths[$i]} = $v: exit 2 without an error line: $(tail -1 <<<"$out" | cut -c1-200)"
      fi
    done
  done
  cp "$doc" "$target"
}

# objectivity --study: the paper's rule's and the crack band's committed studies.
cp "$src/reference/objectivity/shu2020.json" paper.json
cp "$src/reference/objectivity/crack_band.json" band.json
all='"x" null [] DEL'
# (A study that still reads writes the verdicts' figures: each try costs a gnuplot run, so a third
# of the paths.)
tamper "$src/reference/objectivity/crack_band.json" band.json $((max / 3 + 1)) "$all" "$ROCKSPH" objectivity --study paper.json --study band.json --out obj

# gate-calibrate --no-run on an empty pool: the golden ensemble and the margins are read first.
mkdir -p pool
cp "$src/reference/golden/ensemble.json" golden.json
cp "$src/reference/gate.json" margins.json
cal=("$ROCKSPH" gate-calibrate --no-run --pool pool --golden golden.json --margins margins.json)
tamper "$src/reference/golden/ensemble.json" golden.json "$max" "$all" "${cal[@]}"
tamper "$src/reference/gate.json" margins.json "$max" "$all" "${cal[@]}"

# compare: a run of the small specimen against itself, tampered on either side.
cat >small.json <<'JSON'
{"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0}}
JSON
"$ROCKSPH" run --scheme 1 --config small.json --quiet --out run || die "run: exit $?"
cp run/result.json a.json
cp run/result.json b.json
tamper run/result.json a.json "$max" "$all" "$ROCKSPH" compare a.json b.json
tamper run/result.json b.json "$max" "$all" "$ROCKSPH" compare a.json b.json

# reproduce: the committed documents its report reads from the reference folder.
cp -r "$src/reference" ref
for d in gate_calibration.json convergence/convergence.json objectivity/objectivity.json; do
  tamper "$src/reference/$d" "ref/$d" 1 "$report_values" "$ROCKSPH" reproduce --reference ref --config small.json --ensemble-seeds 0 --quiet --out rep
done

# A committed document reproduce cannot read is refused before anything runs: no runs folder.
jq '.schema = "x"' "$src/reference/convergence/convergence.json" >ref/convergence/convergence.json
out=$("$ROCKSPH" reproduce --reference ref --config small.json --ensemble-seeds 0 --quiet --out early 2>&1 >/dev/null)
rc=$?
[ $rc -eq 2 ] || die "reproduce with a bad committed study: exit $rc: $(tail -1 <<<"$out")"
[ ! -e early/runs ] || die "reproduce ran the schemes before it refused the committed study"
cp "$src/reference/convergence/convergence.json" ref/convergence/convergence.json

echo "$tries tampered documents read"
[ $fail -eq 0 ] && echo "PASS tampered documents"
exit $fail
