#!/bin/sh
# The Section 4.3.4 design sweep (diagrams/thesis/studies/design_sweep.json, 100 runs of the
# nominal closed loop), its report (OUTDIR/report/{sigma1,sigma2,rho}.png) and a summary table.
# Usage: scripts/design_study.sh [OUTDIR]   (default build/studies/design_sweep)
set -eu
cd "$(dirname "$0")/.."
SB=${SUPERBLOCK:-build/bin/superblock}
OUT=${1:-build/studies/design_sweep}
"$SB" sweep diagrams/thesis/studies/design_sweep.json --out "$OUT" ${THREADS:+--threads "$THREADS"} --resume
"$SB" report "$OUT" > /dev/null
/usr/bin/python3 scripts/design_study.py "$OUT" | tee "$OUT/summary.md"
