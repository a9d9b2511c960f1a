#!/usr/bin/env bash
# The committed report is what the main job writes today: `rocksph reproduce` (the README's main
# job, about 13 min on 2 cores) re-runs the four schemes and the ensemble, and its report.md says
# what reports/reference/report.md says, every result, verdict and committed study's section, with
# only the invocation (commit, date, machine, paths, timings) masked (scripts/compare_report.sh).
# A change that moves a number of the report and is committed without regenerating it fails here.
set -u
. "$(dirname "$0")/common.bash"
src=${ROCKSPH_SOURCE_DIR:?set ROCKSPH_SOURCE_DIR to the source folder}
"$ROCKSPH" reproduce --reference "$src/reference" --out report >reproduce.out 2>reproduce.err
rc=$?
tail -3 reproduce.out
[ $rc -eq 0 ] || { tail -5 reproduce.err; echo "FAIL reproduce: exit $rc"; exit 1; }
"$src/scripts/compare_report.sh" report/report.md "$src/reports/reference/report.md" || exit 1
echo "PASS report regenerated"
