#!/bin/sh
# The noise Monte Carlo of docs/reproduction.md: 600 runs of the adaptive parameter-change scenario
# (diagrams/thesis/studies/noise_monte_carlo.json), its report, the figure
# docs/figures/noise_monte_carlo.png and the table of the reproduction page.
# Usage: scripts/noise_study.sh [OUTDIR]   (default build/studies/noise_monte_carlo)
# SUPERBLOCK names the binary (default build/bin/superblock); THREADS the worker threads.
set -eu
cd "$(dirname "$0")/.."
SB=${SUPERBLOCK:-build/bin/superblock}
OUT=${1:-build/studies/noise_monte_carlo}
"$SB" sweep diagrams/thesis/studies/noise_monte_carlo.json --out "$OUT" ${THREADS:+--threads "$THREADS"} --resume
"$SB" report "$OUT" > /dev/null
/usr/bin/python3 scripts/noise_study.py "$OUT" -o docs/figures/noise_monte_carlo.png --markdown | tee "$OUT/summary.md"
