#!/bin/sh
# Regenerates the Appendix D root-locus tables D-1..D-3 (closed-loop discrete roots of the Mach 0.9
# airframe under Porter's PI law, T = 0.01 s; diagrams/thesis/appendix_d_root_locus.json) and the
# z-plane plot. Usage: scripts/appendix_d.sh [OUTDIR]   (default build/appendix_d)
# SUPERBLOCK names the binary (default build/bin/superblock). Writes OUTDIR/table_d{1,2,3}.json,
# OUTDIR/tables.md (the tables of docs/reproduction.md) and OUTDIR/root_locus.png.
set -eu
cd "$(dirname "$0")/.."
SB=${SUPERBLOCK:-build/bin/superblock}
OUT=${1:-build/appendix_d}
D=diagrams/thesis/appendix_d_root_locus.json
mkdir -p "$OUT"
"$SB" linearize "$D" --set sigma2=0.7 --set rho=0.8 --sweep sigma1=0.1,0.2,0.3,0.5 --json > "$OUT/table_d1.json"
"$SB" linearize "$D" --set sigma1=0.3 --set rho=0.8 --sweep sigma2=0.4,0.5,0.7,0.8 --json > "$OUT/table_d2.json"
"$SB" linearize "$D" --set sigma1=0.3 --set sigma2=0.7 --sweep rho=0.6,0.8,1.0,1.2 --json > "$OUT/table_d3.json"
/usr/bin/python3 scripts/root_locus.py --markdown --titles "Table D-1,Table D-2,Table D-3" "$OUT"/table_d1.json "$OUT"/table_d2.json "$OUT"/table_d3.json > "$OUT/tables.md"
/usr/bin/python3 scripts/root_locus.py -o "$OUT/root_locus.png" "$OUT"/table_d1.json "$OUT"/table_d2.json "$OUT"/table_d3.json
cat "$OUT/tables.md"
