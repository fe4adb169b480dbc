#!/usr/bin/env bash
# Superblock quick start on Debian 12: install what is missing, build, then
#   run   simulate the flagship thesis scenario (adaptive_parameter_change)
#   test  run the whole test suite (ctest)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

mode="${1:-run}"
case "$mode" in run|test) ;; *) echo "usage: $0 run|test" >&2; exit 2 ;; esac

packages=(cmake ninja-build g++ pkg-config libeigen3-dev qt6-base-dev nlohmann-json3-dev
          libboost-dev libboost-graph-dev libmuparser-dev googletest libgtest-dev
          libbenchmark-dev python3 python3-matplotlib python3-jsonschema graphviz libmatio-dev
          libopenmpi-dev openmpi-bin libsundials-dev libzip-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "==> installing: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

jobs="$(nproc)"
cmake --preset default
if [ "$mode" = run ]; then
  # Only what running a diagram needs: the CLI and the plugins (target superblock_runtime).
  echo "==> building the CLI and the plugins (build/, $jobs jobs)"
  cmake --build --preset default -j "$jobs" --target superblock_runtime
  flagship=diagrams/thesis/scenarios/adaptive_parameter_change.json
  echo "==> running the flagship scenario $flagship"
  build/bin/superblock run "$flagship" --out out/adaptive_parameter_change
else
  echo "==> building everything (build/, $jobs jobs)"
  cmake --build --preset default -j "$jobs"
  echo "==> running the test suite"
  ctest --preset default -j "$jobs"
fi
