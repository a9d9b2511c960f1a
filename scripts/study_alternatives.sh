#!/usr/bin/env bash
# The study of why some of the paper's AE trends are not reproduced (issue 4): the same Weibull-seed
# ensemble (every scheme on seeds 1..N) under each alternative reading of what the paper leaves
# open — platen friction, the x0 reading, the artificial viscosity, the kernel-gradient correction —
# against SPEC.md's defaults. Nothing here changes a default; each variant is a --config file.
#   scripts/study_alternatives.sh [BUILD_DIR] [OUT_DIR] [SEEDS]
# Writes OUT_DIR/<variant>/ensemble.json (resumable: an interrupted study keeps its finished runs)
# and OUT_DIR/study.md, the table quoted in the README. About 100 s per variant at 8 seeds here.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
out=${2:-$root/out/study}
seeds=${3:-8}
rocksph=$build/rocksph
[ -x "$rocksph" ] || { echo "study: no $rocksph (run scripts/build.sh first)" >&2; exit 1; }
command -v jq >/dev/null || { echo "study: jq not found (scripts/setup.sh installs it)" >&2; exit 1; }
mkdir -p "$out"

# name | config | what it tests
variants=(
  'default|{}|SPEC.md defaults: frictionless platen, x0 = 33 MPa as the scale, alpha = beta = 1'
  'bonded_platen|{"loading": {"platen": "bonded"}}|platen friction: no slip at the platen (SPEC.md §3 option)'
  'mean_matched_x0|{"heterogeneity": {"mean_matched": true}}|x0 read as the mean cohesion: scale x0 / Gamma(1 + 1/m)'
  'viscosity_0.2|{"numerics": {"av_alpha": 0.2, "av_beta": 0.2}}|artificial viscosity five times weaker'
  'viscosity_2|{"numerics": {"av_alpha": 2.0, "av_beta": 2.0}}|artificial viscosity twice as strong'
  'gradient_correction|{"numerics": {"gradient_correction": true}}|corrected kernel gradient (no 0.9452 lattice factor)'
)

for v in "${variants[@]}"; do
  IFS='|' read -r name config _ <<<"$v"
  echo "$config" >"$out/$name.json"
  echo "study: $name" >&2
  "$rocksph" ensemble --config "$out/$name.json" --seeds "$seeds" --jobs 2 --out "$out/$name" --quiet
done

# One row per variant: the per-scheme means and the verdicts of the AE trends, with the
# consecutive comparisons that decide them (seeds holding / seeds).
mean() { jq -r --arg m "$2" '[.per_scheme[] | .metrics[$m].mean] | map(if . >= 100 then (round | tostring) else ((. * 10 | round) / 10 | tostring | if test("[.]") then . else . + ".0" end) end) | join(" / ")' "$1"; }
trend() {
  jq -r --arg t "$2" '.trends[] | select(.name == $t) |
    (.verdict // "-") + " (" + ([.comparisons[] | "\(.from | ltrimstr("scheme"))→\(.to | ltrimstr("scheme")) \(.holds)/\(.n)"] | join(", ")) + ")"' "$1"
}
{
  echo "# Alternatives study: $seeds Weibull seeds x 4 schemes per variant"
  echo
  echo "Means over seeds 1-$seeds for schemes 1 / 2 / 3 / 4 (m = 2.5, 3, 4, 5). Paper (one field): σ_c rising,"
  echo "AE before the peak 318 → 105, final AE 1082 → 491. Verdicts as in ensemble.json (robust / on"
  echo "average only / not reproduced), with seeds holding per consecutive pair."
  echo
  echo "| variant | what it tests | σ_c (MPa) | AE before peak | final AE | AE before peak falls | final AE falls |"
  echo "|---|---|---|---|---|---|---|"
  for v in "${variants[@]}"; do
    IFS='|' read -r name _ what <<<"$v"
    e=$out/$name/ensemble.json
    echo "| $name | $what | $(mean "$e" peak_stress_MPa) | $(mean "$e" ae_before_peak) | $(mean "$e" ae_total) |" \
         "$(trend "$e" ae_before_peak_falls) | $(trend "$e" ae_total_falls) |"
  done
} >"$out/study.md.tmp"
mv "$out/study.md.tmp" "$out/study.md"
cat "$out/study.md"
