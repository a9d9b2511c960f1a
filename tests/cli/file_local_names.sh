#!/usr/bin/env bash
# The unity builds' rule (CMakeLists.txt, ROCKSPH_UNITY; docs/developing.md): a name a file defines
# in its anonymous namespace is defined there by no other file of its folder. In a unity build eight
# files of a folder share one translation unit, so two such definitions of one name either do not
# compile (the same signature) or, worse, overload each other silently (other parameter types), and
# which files share a batch changes as files are added. This reads every .cpp of verification/*/
# and tests/ (the solver is never batched): inside `namespace {` ... `}  // namespace`, each line at
# column 0 that defines a function, a variable or a type gives its name; a name found in two files
# of one folder fails the test, naming both. The probe at the end checks that the scan finds one.
set -u
: "${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source folder}"
cd "$ROCKSPH_SOURCE_DIR" || exit 1
fail=0

# NAME FILE per file-local definition of the files given.
local_names() {
  awk '
    FNR == 1 { depth = 0 }
    /^namespace \{/ { depth = 1; next }
    depth && /^\}  \/\/ namespace/ { depth = 0; next }
    !depth || /^[ \t#\/}]/ || /^(using|namespace|TEST|template|extern|friend)[ (<]/ { next }
    {
      line = $0
      if (match(line, /^(struct|class|enum class|enum) [A-Za-z_][A-Za-z0-9_]*/)) {
        n = split(substr(line, RSTART, RLENGTH), w, " "); print w[n], FILENAME; next
      }
      # A function: the identifier before the first "(" (a return type before it); a variable:
      # the identifier before " =", "{" or "[".
      if (match(line, /[A-Za-z_][A-Za-z0-9_]*(\(| = |\{|\[)/) && RSTART > 1) {
        name = substr(line, RSTART, RLENGTH); sub(/(\(| = |\{|\[)$/, "", name)
        if (name != "operator" && name != "registered") print name, FILENAME
      }
    }' "$@"
}

# The solver is never batched (solver/CMakeLists.txt), so its folder is not read.
# NAME: FILE FILE... per name that more than one of the files given defines.
duplicates() {
  local_names "$@" | sort -u | awk '{ n[$1]++; f[$1] = f[$1] " " $2 } END { for (k in n) if (n[k] > 1) print k ":" f[k] }'
}

for dir in verification/* tests; do
  [ -d "$dir" ] || continue
  files=("$dir"/*.cpp)
  [ -e "${files[0]}" ] || continue
  dups=$(duplicates "${files[@]}")
  if [ -n "$dups" ]; then
    while read -r d; do echo "FAIL $dir: the file-local name ${d%%:*} is defined in${d#*:}"; done <<<"$dups"
    fail=1
  fi
done

# The scan finds what it looks for: two files defining one helper.
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
printf 'namespace rocksph {\nnamespace {\n\nstd::string shown(double v) { return ""; }\n\n}  // namespace\n}\n' >"$probe/a.cpp"
printf 'namespace rocksph {\nnamespace {\n\nint shown(int v, int w) { return v; }\n\n}  // namespace\n}\n' >"$probe/b.cpp"
[ "$(duplicates "$probe/a.cpp" "$probe/b.cpp")" = "shown: $probe/a.cpp $probe/b.cpp" ] ||
  { echo "FAIL the scan does not find a name two files define"; fail=1; }

[ $fail -eq 0 ] && echo "ok   no file-local name is defined twice in one folder"
exit $fail
