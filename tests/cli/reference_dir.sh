#!/usr/bin/env bash
# Where the reference data comes from: --reference, then $ROCKSPH_REFERENCE_DIR, then the installed
# <prefix>/share/rocksph/reference, then the source tree. `cmake --install` lays out a prefix whose
# binary works with no source tree (it opens nothing there and runs no git), and records the
# installed folder, how it was chosen and its digest in the provenance; bless writes only into the
# reference folder it resolved and says so.
set -u
ROCKSPH=${ROCKSPH:-${ROCKSPH_BUILD_DIR:-build}/rocksph}
: "${ROCKSPH_BUILD_DIR:?set ROCKSPH_BUILD_DIR to the build folder}"
: "${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source folder}"
src=$(cd "$ROCKSPH_SOURCE_DIR" && pwd -P)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
bad() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

cmake --install "$ROCKSPH_BUILD_DIR" --prefix "$work/prefix" >install.log 2>&1 || { cat install.log; exit 1; }
installed="$work/prefix/bin/rocksph"
refdir=$(cd "$work/prefix/share/rocksph/reference" && pwd -P)
[ -x "$installed" ] && [ -f "$refdir/tolerances.json" ] && [ -f "$refdir/golden/scheme1.json" ] ||
  { echo "FAIL install: $(ls -R prefix | head -20)"; exit 1; }
ok "cmake --install: bin/rocksph and share/rocksph/reference"
# The installed binary, away from the source tree, with nothing pointing at it.
mkdir elsewhere
inst_env() { (cd "$work/elsewhere" && env -u ROCKSPH_SOURCE_DIR -u ROCKSPH_REFERENCE_DIR "$@"); }
inst() { inst_env "$installed" "$@"; }

cat >tiny.json <<'JSON'
{"geometry": {"width": 0.005, "height": 0.01, "dx": 0.001}, "numerics": {"steps": 20}}
JSON
inst run --scheme 1 --config "$work/tiny.json" --threads 1 --quiet --out "$work/r_inst" || bad "installed run failed"
prov() { jq -r -c "$2" "$1/result.json"; }
[ "$(prov r_inst .provenance.reference.chosen_by)" = installed ] || bad "installed: chosen_by $(prov r_inst .provenance.reference)"
[ "$(prov r_inst .provenance.reference.path)" = "$refdir" ] || bad "installed: path $(prov r_inst .provenance.reference.path), want $refdir"
[ "$(prov r_inst .provenance.git_commit)" = "unknown (installed build)" ] || bad "installed: git_commit $(prov r_inst .provenance.git_commit)"
[ "$(prov r_inst .provenance.source_dir)" = "unknown (installed build)" ] || bad "installed: source_dir $(prov r_inst .provenance.source_dir)"
ok "installed run: reference $(prov r_inst .provenance.reference)"

# The build tree's binary: the source tree's reference/, the same files, the same digest.
(cd elsewhere && env -u ROCKSPH_REFERENCE_DIR "$ROCKSPH" run --scheme 1 --config "$work/tiny.json" --threads 1 --quiet --out "$work/r_build") ||
  bad "build-tree run failed"
[ "$(prov r_build .provenance.reference.chosen_by)" = "source tree" ] || bad "build tree: chosen_by $(prov r_build .provenance.reference.chosen_by)"
[ "$(prov r_build .provenance.reference.path)" = "$src/reference" ] || bad "build tree: path $(prov r_build .provenance.reference.path)"
[ "$(prov r_build .provenance.reference.sha256)" = "$(prov r_inst .provenance.reference.sha256)" ] || bad "the installed copy's digest differs"
[ "$(prov r_build .provenance.source_dir)" = "$ROCKSPH_SOURCE_DIR" ] || bad "build tree: source_dir $(prov r_build .provenance.source_dir)"
ok "build-tree run: the source tree's reference/, digest $(prov r_build .provenance.reference.sha256)"

# compare and verify from the prefix: nothing under the source tree opened, no git run.
params='{"geometry":{"width":0.01,"height":0.02,"dx":0.001},"material":{"phi0_deg":30.0,"phi1_deg":5.0,"k2":0.5},
 "heterogeneity":{"weibull_m":5.0,"seed":2020},"loading":{"platen_velocity":0.2},"numerics":{"dt":1.5e-7,"steps":100}}'
summary='{"peak_stress_MPa":41.25,"peak_strain":0.00018,"peak_step":60,"ae_before_peak":3,"ae_total":7,
 "ae_rate_max":4,"ae_rate_max_strain":0.00024,"failed_shear":6,"failed_tensile":1,"mode_changes":0,
 "capped_events":0,"capped_particles":0,"final_strain":0.0003,"fingerprint":"0123456789abcdef"}'
curve='{"step":[20,40,60,80,100],"strain":[6e-05,0.00012,0.00018,0.00024,0.0003],"stress_MPa":[10.5,25.0,41.25,30.0,20.0]}'
ae='{"bin_steps":20,"step_end":[20,40,60,80,100],"strain":[6e-05,0.00012,0.00018,0.00024,0.0003],"events":[0,1,2,4,0],"cumulative":[0,1,3,7,7]}'
cat >result.json <<JSON
{"schema":"rocksph.result/1","parameters":$params,"provenance":{"version":"0.1.0"},"summary":$summary,"curve":$curve,"ae":$ae,
 "performance":{"wall_seconds":0.5,"particle_steps_per_second":1e6,"threads":1},"events":[],
 "lattice":{"nx":1,"ny":1,"dx_mm":1},"cohesion_MPa":[30],
 "final_state":{"x_mm":[0],"y_mm":[0],"ux_mm":[0],"uy_mm":[0],"state":[0],"fail_step":[-1],"sxx_MPa":[0],"syy_MPa":[0],"sxy_MPa":[0]}}
JSON
cat >golden.json <<JSON
{"schema":"rocksph.golden/1","scheme":4,"weibull_m":5.0,"parameters":$params,"summary":$summary,"curve":$curve,
 "ae":$ae,"fingerprint":"0123456789abcdef","provenance":{"version":"0.1.0","blessed_utc":"2024-01-01T00:00:00Z","reason":"t"}}
JSON
traced() {  # NAME ARGS...: the installed binary under strace (when there), to see what it touched
  local name=$1
  shift
  if command -v strace >/dev/null 2>&1 && [ -z "${ASAN_OPTIONS:-}" ]; then  # LeakSanitizer cannot run under ptrace
    inst_env strace -f -qq -e trace=%file,execve -o "$work/$name.trace" "$installed" "$@"
  else
    inst_env "$installed" "$@"
  fi
}
traced compare compare "$work/result.json" "$work/golden.json" >compare.out 2>compare.err
rc=$?
[ "$rc" -eq 0 ] && grep -q "verdict: PASS" compare.out || bad "installed compare: exit $rc: $(head -c 300 compare.err compare.out)"
traced verify verify --analytic-only --json "$work/verify.json" >verify.out 2>verify.err
rc=$?
[ "$rc" -eq 0 ] || bad "installed verify: exit $rc: $(tail -c 300 verify.out verify.err)"
for t in compare verify; do
  [ -f "$t.trace" ] || continue
  if grep -F "\"$src" "$t.trace" | grep -v ENOENT | head -3 | grep -q .; then
    bad "installed $t opened the source tree: $(grep -F "\"$src" "$t.trace" | head -3)"
  fi
  grep -q 'execve("[^"]*git"' "$t.trace" && bad "installed $t ran git"
done
ok "installed compare and verify work without the source tree"

# The order: --reference over $ROCKSPH_REFERENCE_DIR over the installed folder.
mkdir -p badref
echo '{"rules": 7}' >badref/tolerances.json
out=$(cd elsewhere && env -u ROCKSPH_SOURCE_DIR ROCKSPH_REFERENCE_DIR="$work/badref" "$installed" compare "$work/result.json" "$work/golden.json" 2>&1)
rc=$?
[ "$rc" -eq 2 ] && grep -qF "badref/tolerances.json" <<<"$out" || bad "ROCKSPH_REFERENCE_DIR not used: exit $rc: $out"
out=$(cd elsewhere && env -u ROCKSPH_SOURCE_DIR ROCKSPH_REFERENCE_DIR="$work/badref" "$installed" compare --reference "$refdir" "$work/result.json" "$work/golden.json" 2>&1)
rc=$?
[ "$rc" -eq 0 ] || bad "--reference not over ROCKSPH_REFERENCE_DIR: exit $rc: $out"
out=$(inst compare --reference "$work/badref" "$work/result.json" "$work/golden.json" 2>&1)
rc=$?
[ "$rc" -eq 2 ] && grep -qF "badref/tolerances.json" <<<"$out" || bad "--reference badref not used: exit $rc: $out"
out=$(inst compare --reference "$work/nowhere" "$work/result.json" "$work/golden.json" 2>&1)
rc=$?
[ "$rc" -eq 2 ] && [ "$(wc -l <<<"$out")" -eq 1 ] && grep -qF -- "--reference" <<<"$out" || bad "--reference nowhere: exit $rc: $out"
out=$(cd elsewhere && ROCKSPH_REFERENCE_DIR="$work/nowhere" "$installed" compare "$work/result.json" "$work/golden.json" 2>&1)
rc=$?
[ "$rc" -eq 2 ] && grep -qF "ROCKSPH_REFERENCE_DIR" <<<"$out" || bad "ROCKSPH_REFERENCE_DIR nowhere: exit $rc: $out"
for cmd in compare verify reproduce gate gate-calibrate bless ensemble; do
  "$ROCKSPH" "$cmd" --help | grep -q -- "--reference" || bad "$cmd has no --reference"
done
ok "--reference, then ROCKSPH_REFERENCE_DIR, then installed"

# bless writes into the folder it resolved, and names it; the source tree and the prefix untouched.
cp -r "$refdir" myref
before=$(cat "$src/reference/golden/ensemble.json" "$refdir/golden/ensemble.json" | sha256sum)
(cd elsewhere && env -u CI -u ROCKSPH_SOURCE_DIR "$installed" bless --ensemble --reason "test" --seeds 1 --config "$work/tiny.json" \
  --jobs 1 --work "$work/bw" --reference "$work/myref") >bless.out 2>bless.err || bad "bless --reference: exit $?: $(tail -3 bless.err)"
myref=$(cd myref && pwd -P)
grep -qF "blessed into $myref/golden/ensemble.json" bless.out || bad "bless does not name the folder: $(cat bless.out)"
grep -qF "reference folder $myref (option)" bless.err || bad "bless does not say which folder: $(cat bless.err)"
[ "$(jq -r '.seeds | length' myref/golden/ensemble.json)" = 1 ] || bad "bless did not write myref/golden/ensemble.json"
[ "$(cat "$src/reference/golden/ensemble.json" "$refdir/golden/ensemble.json" | sha256sum)" = "$before" ] ||
  bad "bless wrote outside the folder it resolved"
ok "bless: $(cat bless.out)"

# The digest is the one documented in reference_dir.hpp, computed here independently, also with a
# file beyond the 256 MiB read bound (sparse: no disk); it once recorded "unknown" (issue 24).
cp -r "$refdir" bigref
truncate -s 300M bigref/big.bin
digest() (
  cd "$1" || exit 1
  find . -type f -printf '%P\n' | LC_ALL=C sort | while IFS= read -r f; do
    printf '%s\0%s\0' "$f" "$(stat -c %s "$f")"
    cat "$f"
  done | sha256sum | cut -d' ' -f1
)
before=$failures
(cd elsewhere && ROCKSPH_REFERENCE_DIR="$work/bigref" "$installed" run --scheme 1 --config "$work/tiny.json" --threads 1 \
  --quiet --out "$work/r_big") || bad "run with a 300 MiB file in the reference folder failed"
want=$(digest bigref)
[ "$(prov r_big .provenance.reference.sha256)" = "$want" ] ||
  bad "reference digest with a 300 MiB file: $(prov r_big .provenance.reference.sha256), want $want"
[ "$(prov r_inst .provenance.reference.sha256)" = "$(digest "$refdir")" ] || bad "the installed folder's digest is not the documented one"
[ "$failures" -eq "$before" ] && ok "reference digest as documented, also over a 300 MiB file"

echo "$failures failed"
[ "$failures" -eq 0 ]
