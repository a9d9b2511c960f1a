#!/usr/bin/env bash
# scripts/tensile_locations.sh on a hand-made ensemble: a 4 x 8 lattice, peak at step 10, a failed
# cluster of 5 particles (the band), two lone failed particles at the bottom and top; tensile events
# before and after the peak in each place. Every count is known.
set -u
: "${ROCKSPH_SOURCE_DIR:?}"
command -v jq >/dev/null || { echo "SKIP: no jq"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
die() { echo "FAIL $*"; fail=1; }
mkdir -p "$work/scheme3/seed1" "$work/scheme3/seed2"
# Rows 0-7 of 4 particles (index = 4 row + col). Band: 9, 13, 14, 18, 22 (rows 2-5, 8-connected).
# Lone: 1 (row 0), 30 (row 7). Rows = 2: bottom rows 0-1, top rows 6-7.
state='[0,1,0,0, 0,0,0,0, 0,2,0,0, 0,2,2,0, 0,0,2,0, 0,0,1,0, 0,0,0,0, 0,0,1,0]'
jq -n --argjson st "$state" '{lattice: {nx: 4, ny: 8}, summary: {peak_step: 10}, final_state: {state: $st},
  events: [{particle: 9, step: 3, mode: "shear"}, {particle: 22, step: 5, mode: "tensile"},
           {particle: 13, step: 11, mode: "shear"}, {particle: 14, step: 12, mode: "tensile"},
           {particle: 18, step: 12, mode: "tensile"}, {particle: 1, step: 20, mode: "tensile"},
           {particle: 30, step: 21, mode: "tensile"}]}' >"$work/scheme3/seed1/result.json"
# A second run with no tensile event at all: the means halve.
jq -n --argjson st "$state" '{lattice: {nx: 4, ny: 8}, summary: {peak_step: 10}, final_state: {state: $st},
  events: [{particle: 9, step: 3, mode: "shear"}]}' >"$work/scheme3/seed2/result.json"
out=$("$ROCKSPH_SOURCE_DIR/scripts/tensile_locations.sh" "$work" 2) || die "exit $?"
echo "$out"
# tensile 5 (2.5 a run), after the peak 4 (2.0): band 14, 18 (1.0); bottom 1 (0.5); top 30 (0.5); elsewhere 0.
[ "$out" = "| 3 | 2 | 2.5 | 2.0 | 1.0 | 0.5 | 0.5 | 0.0 |" ] || die "row: $out"
exit $fail
