#!/usr/bin/env bash
# The layers of verification/ (docs/developing.md, Layout and layers) are enforced by the build: each layer compiles with
# the include roots of the layers it links and no others. For every pair of layers, a one-line
# probe that includes a header of the other layer is preprocessed with this layer's include roots
# (build/layers/NAME.includes, written by CMake): it must succeed exactly for the layers below in
# the table here and fail with "No such file" for every other, so a new target link that breaks the
# layering, or a lost one, fails this test until the table and docs/developing.md say so.
set -u
: "${ROCKSPH_BUILD_DIR:?set ROCKSPH_BUILD_DIR to the build folder}"
: "${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source folder}"
cxx=${CXX:-c++}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
bad() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }

# What each layer may include, itself and the solver aside (the closure of its links).
declare -A sees=(
  [documents]=""
  [checks]="documents"
  [golden]="documents checks"
  [ensemble]="documents checks"
  [convergence]="documents checks ensemble"
  [gate]="documents checks ensemble"
  [report]="documents checks golden ensemble gate"
)
layers=(documents checks golden ensemble convergence gate report)
for layer in "${layers[@]}"; do
  list="$ROCKSPH_BUILD_DIR/layers/$layer.includes"
  [ -f "$list" ] || { bad "$layer: no $list (configure the build)"; continue; }
  flags=()
  # The system folders stay the compiler's own (as -I they would reorder libstdc++'s #include_next).
  while IFS= read -r dir; do [ -n "$dir" ] && [ "$dir" != /usr/include ] && flags+=("-I$dir"); done <"$list"
  for other in "${layers[@]}" solver; do
    header=$(cd "$ROCKSPH_SOURCE_DIR" && ls "$( [ "$other" = solver ] && echo solver || echo "verification/$other")"/*.hpp | head -1)
    printf '#include "%s"\n' "$header" >"$work/probe.cpp"
    # From a scratch folder: a quoted include must not be found beside the including file either.
    if "$cxx" -std=c++20 -E "${flags[@]}" "$work/probe.cpp" -o /dev/null 2>"$work/err"; then found=yes; else found=no; fi
    allowed=no
    [ "$other" = "$layer" ] || [ "$other" = solver ] || [[ " ${sees[$layer]} " == *" $other "* ]] && allowed=yes
    if [ "$allowed" = yes ] && [ "$found" = yes ]; then
      :
    elif [ "$allowed" = no ] && [ "$found" = no ] && grep -q "No such file" "$work/err"; then
      :
    elif [ "$allowed" = yes ]; then
      bad "$layer cannot include $header: $(head -1 "$work/err")"
    else
      bad "$layer can include $header, a layer it must not see"
    fi
  done
  ok "$layer sees ${sees[$layer]:-only itself} (and the solver), nothing else"
done
((failures == 0)) || { echo "$failures failure(s)"; exit 1; }
