#!/usr/bin/env bash
# Does a regenerated report say what the committed one says? scripts/compare_report.sh REPORT_MD
# [COMMITTED_MD] (default reports/reference/report.md) diffs the two with what belongs to the
# invocation, not to the results, masked: the commit and its dirty flag, when and on what it was
# made, the reference folder's path and hash (it also hashes files the report does not read, e.g. the
# calibration pool's archive), every absolute path, the run-performance table's threads, wall times
# and rates, and the provenance table's machine rows. Every number of the physics, the verdicts and
# the committed studies' sections stays compared. Exit 0 when equal, 1 with the diff, 2 on a missing
# file.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
new=${1:?usage: scripts/compare_report.sh REPORT_MD [COMMITTED_MD]}
old=${2:-$root/reports/reference/report.md}
for f in "$new" "$old"; do [ -f "$f" ] || { echo "compare_report: no report at $f" >&2; exit 2; }; done
mask() {
  sed -E \
    -e 's/commit `[0-9a-f]{40}` \(dirty: (true|false)\)/commit <commit>/' \
    -e 's/^- made: .*/- made: <date> on <machine>/' \
    -e 's/^- reference data: .*/- reference data: <folder>/' \
    -e 's/^(\| [0-9]+ \| [0-9]+ \| [0-9]+ \| )[0-9]+ \| [0-9.]+ \| [0-9.]+ [kMG]? ?\|$/\1<threads> | <wall> | <rate> |/' \
    -e 's/^\| (git_commit|git_dirty|os|cpu|threads|date_utc|command) \| .*/| \1 | <invocation> |/' \
    -e 's#(^|[ `(])/[^ `|)]+#\1<path>#g' "$1"
}
if diff <(mask "$old") <(mask "$new"); then
  echo "compare_report: $new says what $old says (invocation details masked)"
else
  echo "compare_report: $new differs from $old (lines above: < committed, > regenerated)" >&2
  exit 1
fi
