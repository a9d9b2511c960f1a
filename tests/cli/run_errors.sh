#!/usr/bin/env bash
# rocksph run refuses bad input: non-zero exit, ONE line on stderr naming the field, and no
# result.json (nor a half-written file) left in --out.
set -u
. "$(dirname "$0")/common.bash"
fail=0

echo '{"numerics": {"steps": 10,}}' > malformed.json
echo '{"material": {"phii0": 30}}' > unknown.json
echo '{"geometry": {"dx": -1}}' > negative_dx.json
echo '{"numerics": {"steps": "many"}}' > wrong_type.json
echo '{"loading": {"platen": "glued"}}' > platen.json
touch not_a_folder

# expect NAME FIELD ARGS...: the run must fail, print one stderr line containing FIELD, write nothing.
expect() {
  local name=$1 field=$2
  shift 2
  local out="$work/out-$name"
  # A short run, so that a wrongly accepted input costs seconds, not a full 9000-step run.
  case " $* " in *" --steps "*) ;; *) set -- "$@" --steps 2 ;; esac
  "$ROCKSPH" run "$@" --out "$out" --quiet >"$work/$name.stdout" 2>"$work/$name.stderr"
  local rc=$?
  local lines bad=0
  lines=$(wc -l <"$work/$name.stderr")
  if [ "$rc" -eq 0 ]; then
    echo "FAIL $name: exit 0"; bad=1
  fi
  if [ "$lines" -ne 1 ]; then
    echo "FAIL $name: $lines lines on stderr:"; cat "$work/$name.stderr"; bad=1
  fi
  if ! grep -qF -- "$field" "$work/$name.stderr"; then
    echo "FAIL $name: stderr does not name '$field':"; cat "$work/$name.stderr"; bad=1
  fi
  if [ -e "$out/result.json" ] || [ -n "$(find "$out" -name '*.tmp.*' 2>/dev/null)" ]; then
    echo "FAIL $name: output left behind in $out:"; ls -la "$out"; bad=1
  fi
  if [ "$bad" -eq 0 ]; then echo "ok   $name ($(cat "$work/$name.stderr"))"; else fail=1; fi
}

expect missing_config   config            --scheme 1 --config "$work/absent.json"
expect malformed_json   "malformed JSON"  --scheme 1 --config malformed.json
expect unknown_key      material.phii0    --scheme 1 --config unknown.json
expect scheme_7         scheme            --scheme 7
expect steps_negative   steps             --scheme 1 --steps -5
expect negative_dx      geometry.dx       --scheme 1 --config negative_dx.json
expect wrong_type       numerics.steps    --scheme 1 --config wrong_type.json
expect bad_platen       loading.platen    --scheme 1 --config platen.json
expect scheme_and_m     scheme            --scheme 1 --m 3
expect no_shape         scheme
expect m_zero           heterogeneity.weibull_m --m 0
expect seed_negative    seed              --scheme 1 --seed -3
expect threads_negative threads           --scheme 1 --threads -2
# One number syntax everywhere: CLI11 alone read 0x10 as 16 and took "+5" and " 5".
expect steps_hex        "not a decimal integer" --scheme 1 --steps 0x10
expect steps_plus       "not a decimal integer" --scheme 1 --steps +5
expect threads_blank    "not a decimal integer" --scheme 1 --threads " 2"
# Validated once, with the options over the file: a config's steps that --steps replaces are not judged.
echo '{"numerics": {"steps": -5}, "geometry": {"width": 0.006, "height": 0.012}}' > replaced.json
if "$ROCKSPH" run --scheme 1 --config replaced.json --steps 2 --quiet --out "$work/replaced" 2>"$work/replaced.stderr" &&
   [ -s "$work/replaced/result.json" ]; then
  echo "ok   replaced_by_option (the file's steps -5 under --steps 2)"
else
  echo "FAIL replaced_by_option: $(cat "$work/replaced.stderr")"; fail=1
fi
# The run itself fails (its snapshot folder cannot be made under a file): nothing is written.
"$ROCKSPH" run --scheme 1 --steps 2 --vtk-every 1 --quiet --out "$work/not_a_folder/run" 2>"$work/io.stderr"
rc=$?
if [ "$rc" -eq 0 ] || [ "$(wc -l <"$work/io.stderr")" -ne 1 ] || [ -e "$work/not_a_folder/run" ]; then
  echo "FAIL unwritable_out: rc=$rc"; cat "$work/io.stderr"; fail=1
else
  echo "ok   unwritable_out ($(cat "$work/io.stderr"))"
fi
exit $fail
