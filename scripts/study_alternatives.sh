#!/usr/bin/env bash
# The study of why some of the paper's AE trends are not reproduced: the same Weibull-seed
# ensemble (every scheme on seeds 1..N) under each alternative reading of what the paper leaves
# open — platen friction, the x0 reading, the artificial viscosity, the kernel-gradient correction,
# unilateral platens that push but never pull, and every failure rule beyond the paper's — against
# SPEC.md's defaults. Nothing here changes a default; each variant is a --config file.
#   scripts/study_alternatives.sh [BUILD_DIR] [OUT_DIR] [SEEDS]
#   VARIANTS="default unilateral_platens" scripts/study_alternatives.sh ...   (only those variants)
# Writes OUT_DIR/<variant>/ensemble.json (resumable: an interrupted study keeps its finished runs)
# and OUT_DIR/study.md, the tables quoted in docs/results.md. About 100 s per variant at 8 seeds on this
# machine when idle (13 min when it is shared with other work).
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
  'unilateral_platens|{"loading": {"contact": "unilateral", "bottom_contact": "unilateral"}}|unilateral platens: the platen and the base push, never pull'
)
# One more variant per failure rule of the registry beyond the paper's (docs/failure-rules.md): a rule
# added to the registry gets its row here with no edit.
while IFS= read -r rule; do
  variants+=("rule_$rule|{\"material\": {\"rule\": \"$rule\"}}|failure rule $rule (rocksph rules)")
done < <("$rocksph" rules --names | tail -n +2)
# The variants whose tensile failures are located (scripts/tensile_locations.sh).
located=(default unilateral_platens)
if [ -n "${VARIANTS:-}" ]; then  # a subset, in the order above
  keep=()
  for v in "${variants[@]}"; do [[ " $VARIANTS " == *" ${v%%|*} "* ]] && keep+=("$v"); done
  variants=("${keep[@]}")
  keep=()
  for v in "${located[@]}"; do [[ " $VARIANTS " == *" $v "* ]] && keep+=("$v"); done
  located=("${keep[@]}")
fi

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
  echo
  echo "Final AE per scheme, seed range (min-max over seeds 1-$seeds), against the paper's 1082 (scheme 1) and 491 (scheme 4):"
  echo
  echo "| variant | scheme 1 | scheme 2 | scheme 3 | scheme 4 | scheme 4 − scheme 3 (seeds where the final AE falls) |"
  echo "|---|---|---|---|---|---|"
  for v in "${variants[@]}"; do
    IFS='|' read -r name _ _ <<<"$v"
    e=$out/$name/ensemble.json
    echo "| $name | $(jq -r '[.per_scheme[] | .metrics.ae_total | "\(.min | round)-\(.max | round)"] | join(" | ")' "$e") |" \
         "$(jq -r '.trends[] | select(.name == "ae_total_falls") | .comparisons[] | select(.to == "scheme4") |
                    "\(.mean_difference | round) [\(.ci95[0] | round), \(.ci95[1] | round)] (\(.holds)/\(.n))"' "$e") |"
  done
  echo
  echo "Where the tensile failures were (scripts/tensile_locations.sh): means per run over seeds 1-$seeds; the"
  echo "post-peak tensile events split into the main shear band (the largest 8-connected failed cluster at the"
  echo "end), else the bottom 15 rows, else the top 15 rows, else elsewhere."
  echo
  echo "| variant | scheme | runs | tensile events | after the peak | in the band | bottom 15 rows | top 15 rows | elsewhere |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for name in ${located[@]+"${located[@]}"}; do
    "$root/scripts/tensile_locations.sh" "$out/$name" 15 | sed "s/^| /| $name | /"
  done
} >"$out/study.md.tmp"
mv "$out/study.md.tmp" "$out/study.md"
cat "$out/study.md"
