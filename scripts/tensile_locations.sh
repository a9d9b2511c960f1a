#!/usr/bin/env bash
# Where the tensile failures of an ensemble were: per scheme, the mean per run of the
# tensile AE events, of those after the peak, and where those post-peak events lie: in the main
# shear band (the largest 8-connected cluster of failed particles at the end, as trends.cpp's
# main_shear_band), else within ROWS rows of the bottom, else within ROWS rows of the platen, else
# elsewhere.
#   scripts/tensile_locations.sh ENSEMBLE_DIR [ROWS]     (ROWS: 15 by default)
# Reads ENSEMBLE_DIR/scheme<N>/seed<S>/result.json; prints one Markdown table row per scheme:
#   | scheme | runs | tensile | after the peak | in the band | bottom ROWS rows | top ROWS rows | elsewhere |
# Needs jq and awk.
set -euo pipefail
dir=${1:?usage: tensile_locations.sh ENSEMBLE_DIR [ROWS]}
rows=${2:-15}
command -v jq >/dev/null || { echo "tensile_locations: jq not found" >&2; exit 1; }
for sdir in "$dir"/scheme*/; do
  scheme=$(basename "$sdir")
  for r in "$sdir"seed*/result.json; do
    [ -f "$r" ] || continue
    # Three lines per run: nx ny peak_step; the final states (0 intact); the tensile events as
    # particle:step.
    jq -r '[.lattice.nx, .lattice.ny, .summary.peak_step] | @tsv' "$r"
    jq -r '.final_state.state | @tsv' "$r"
    jq -r '[.events[] | select(.mode == "tensile") | "\(.particle):\(.step)"] | if length == 0 then "-" else join("\t") end' "$r"
  done | awk -v rows="$rows" -v scheme="${scheme#scheme}" -F'\t' '
    NR % 3 == 1 { nx = $1; ny = $2; peak = $3; next }
    NR % 3 == 2 { n = NF; for (i = 0; i < n; i++) { st[i] = $(i + 1); lab[i] = -1 } next }
    {
      # The largest 8-connected cluster of failed particles (flood fill with an explicit stack).
      best = -1; bestsize = 0
      for (s = 0; s < n; s++) {
        if (st[s] == 0 || lab[s] >= 0) continue
        size = 0; top = 0; stack[top++] = s; lab[s] = s
        while (top > 0) {
          c = stack[--top]; size++
          row = int(c / nx); col = c % nx
          for (dr = -1; dr <= 1; dr++) for (dc = -1; dc <= 1; dc++) {
            r2 = row + dr; c2 = col + dc
            if (r2 < 0 || c2 < 0 || r2 >= ny || c2 >= nx) continue
            j = r2 * nx + c2
            if (lab[j] >= 0 || st[j] == 0) continue
            lab[j] = s; stack[top++] = j
          }
        }
        if (size > bestsize) { bestsize = size; best = s }
      }
      runs++
      if ($1 != "-") for (k = 1; k <= NF; k++) {
        split($k, e, ":"); p = e[1] + 0; step = e[2] + 0
        tensile++
        if (step <= peak) continue
        post++
        row = int(p / nx)
        if (lab[p] == best) band++
        else if (row < rows) bottom++
        else if (row >= ny - rows) topr++
        else other++
      }
    }
    function mean(x) { return sprintf("%.1f", runs ? x / runs : 0) }
    END { printf "| %s | %d | %s | %s | %s | %s | %s | %s |\n", scheme, runs, mean(tensile), mean(post), mean(band), mean(bottom), mean(topr), mean(other) }'
done
