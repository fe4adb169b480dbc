#!/usr/bin/env bash
# Performance benchmarks of issue 6 (docs/performance.md): installs the peers (Scilab/Xcos, Octave
# with octave-control) with apt-get, builds the benchmarks, runs every Google Benchmark program,
# the CLI end to end (hyperfine) and the peer PI loop in Superblock, Xcos and Octave, checks the
# peers' accuracy against the exact ZOH solution, and prints the table of results.
#   scripts/bench.sh [--quick]   (--quick: fewer repetitions, for a smoke run)
# The machine may be shared: every figure is the minimum over repetitions.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
reps=5; peer_runs=3; peer_tf=1000
if [[ "${1:-}" == "--quick" ]]; then reps=1; peer_runs=1; fi
out=${BENCH_OUT:-$root/build/bench-results}
mkdir -p "$out"

# ---- peers (not needed by the test suite) ----
need=()
for p in scilab-cli scilab octave octave-control hyperfine; do
  dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done
if ((${#need[@]})); then
  sudo_=""; [[ $(id -u) -ne 0 ]] && sudo_="sudo"
  $sudo_ apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo_ apt-get install -y --no-install-recommends "${need[@]}"
fi

# ---- build ----
cmake --preset default >/dev/null
cmake --build build -j2 --target superblock superblock_std superblock_aero superblock_adaptive \
  superblock_mat bench_engine_overhead bench_realtime bench_growth bench_estimator bench_sweep peer_check
bin=$root/build/bin

# ---- Google Benchmark programs, one core ----
for b in bench_engine_overhead bench_realtime bench_estimator bench_growth; do
  echo "== $b"
  taskset -c 0 "$bin/$b" --benchmark_repetitions=$reps --benchmark_min_time=0.2 \
    --benchmark_out="$out/$b.json" --benchmark_out_format=json --benchmark_format=console \
    --benchmark_report_aggregates_only=false | grep -v '_mean\|_median\|_stddev\|_cv' || true
done

# ---- sweeps: 200-case Monte Carlo on 1 and 2 threads, 1 and 2 MPI ranks (every core, wall time) ----
echo "== bench_sweep"
# Repetitions interleaved in random order: a slow minute of the shared VM then hits a few runs of
# each benchmark, not every run of one of them (the table takes the minimum).
"$bin/bench_sweep" --benchmark_repetitions=$reps --benchmark_enable_random_interleaving=true \
  --benchmark_out="$out/bench_sweep.json" \
  --benchmark_out_format=json --benchmark_format=console | grep -v '_mean\|_median\|_stddev\|_cv' || true

# ---- the CLI end to end: load, compile, simulate, write signals.csv and run.json ----
flagship=diagrams/thesis/scenarios/adaptive_parameter_change.json
hyperfine -N --warmup 1 --runs $((reps * 2)) --export-json "$out/cli_flagship.json" \
  "taskset -c 0 $bin/superblock run $flagship --out $out/cli_flagship"
hyperfine -N --warmup 1 --runs $((reps * 2)) --export-json "$out/cli_flagship_accelerated.json" \
  "taskset -c 0 $bin/superblock run $flagship --accelerate --out $out/cli_flagship_accelerated"

# ---- peers: the PI loop for $peer_tf simulated seconds ----
afti=$root/diagrams/thesis/data/afti_f16.json
peers=$root/bench/peers
hyperfine -N --runs $peer_runs --export-json "$out/peer_superblock.json" \
  "taskset -c 0 $bin/superblock run $peers/pi_loop.json --set t_final=$peer_tf --out $out/peer_superblock"
# In accelerator mode too; the warm-up run compiles the plan into the cache.
hyperfine -N --warmup 1 --runs $peer_runs --export-json "$out/peer_superblock_accelerated.json" \
  "taskset -c 0 $bin/superblock run $peers/pi_loop.json --set t_final=$peer_tf --accelerate --out $out/peer_superblock_accelerated"
cmp "$out/peer_superblock/signals.csv" "$out/peer_superblock_accelerated/signals.csv"
hyperfine -N --runs $peer_runs --export-json "$out/peer_octave.json" \
  "taskset -c 0 octave-cli --no-gui $peers/pi_loop_octave.m $afti $peer_tf $out/peer_octave.csv"
hyperfine -N --runs $peer_runs --export-json "$out/peer_xcos.json" \
  "taskset -c 0 scilab-cli -nwni -quit -f $peers/pi_loop_xcos.sce -args $afti $peer_tf $out/peer_xcos.csv"
"$bin/peer_check" "$afti" "$peer_tf" "$out/peer_superblock/signals.csv" "$out/peer_octave.csv" \
  "$out/peer_xcos.csv" | tee "$out/peer_check.txt"

python3 "$root/bench/report.py" "$out" "$peer_tf" | tee "$out/table.md"
