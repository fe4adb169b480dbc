#!/usr/bin/env bash
# The flagship scenario (adaptive law, Mach 0.9 -> 0.3 at 6 s) under valgrind memcheck.
#   scripts/valgrind_flagship.sh [BUILD_DIR]     (default: build, built with the default preset if needed)
# Exit status: 0 clean; 3 if memcheck saw an error (invalid read/write, use of uninitialised
# values, invalid free, a definite leak); otherwise the run's own exit status.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${1:-build}
if [ ! -x "$build/bin/superblock" ]; then
  cmake --preset default
  cmake --build "$build" --target superblock superblock_std superblock_aero superblock_adaptive
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Definite leaks are errors; Qt keeps its loaded plugins and their metadata until exit (still
# reachable, possibly lost in its hash tables), which is not a bug of ours.
valgrind --tool=memcheck --error-exitcode=3 --track-origins=yes \
  --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
  "$build/bin/superblock" run diagrams/thesis/scenarios/adaptive_parameter_change.json --out "$out"
echo "valgrind memcheck: clean ($(($(wc -l <"$out/signals.csv") - 1)) rows in signals.csv)"
