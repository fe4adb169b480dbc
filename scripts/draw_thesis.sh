#!/usr/bin/env bash
# Regenerates docs/drawings/*.svg: one drawing per thesis superblock (docs/drawings.md places each
# next to the thesis figure it reproduces). Needs a build (cmake --build build) and Graphviz `dot`.
# Usage: scripts/draw_thesis.sh [path/to/superblock]
set -euo pipefail
cd "$(dirname "$0")/.."
sb=${1:-build/bin/superblock}
out=docs/drawings
mkdir -p "$out"
# figure  diagram                                depth
drawings=(
  "4-2    diagrams/thesis/ac.json                 0"
  "4-5    diagrams/thesis/actuator.json           0"
  "4-6    diagrams/thesis/limited_integrator.json 0"
  "4-8    diagrams/thesis/sensors.json            0"
  "4-9    diagrams/thesis/ctrl.json               0"
  "4-10   diagrams/thesis/closed_loop.json        0"
  "4-70   diagrams/thesis/adapt2.json             0"
  "4-71   diagrams/thesis/pindx.json              0"
)
for d in "${drawings[@]}"; do
  read -r figure diagram depth <<<"$d"
  svg="$out/figure_${figure}_$(basename "$diagram" .json).svg"
  "$sb" draw "$diagram" --depth "$depth" --out "$svg"
  echo "$svg"
done
# The whole closed loop, every superblock opened.
"$sb" draw diagrams/thesis/closed_loop.json --out "$out/closed_loop_all_levels.svg"
echo "$out/closed_loop_all_levels.svg"
