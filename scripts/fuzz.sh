#!/usr/bin/env bash
# Fuzz the diagram loader+checker, the Table CSV reader and the sweep file with its --resume path
# with libFuzzer (clang-14, ASan+UBSan).
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default: 600 s, fuzz_diagram fuzz_table fuzz_sweep)
# Configures and builds build-fuzz (SUPERBLOCK_FUZZ=ON, engine and plugins instrumented), seeds
# each target from diagrams/ and tests/data/ (plus the loader test data), runs it, and prints the
# executions, the rate and the findings (crash-/leak-/timeout-/oom- files in build-fuzz/findings/).
# Each run is also appended to build-fuzz/fuzz-history.txt (the corpus is reused, so the totals add up).
# Exit status 1 if any target found something. JOBS (default 2) sets the build parallelism.
# ASAN_OPTIONS defaults to malloc_context_size=0 (no allocation stacks: the same checks, faster);
# reproduce a finding with full stacks by running the target on the file without it.
# FUZZ_TIMEOUT (default 10 s) is libFuzzer's -timeout: a unit running longer is a finding. The
# targets themselves default to -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048
# (tests/fuzz/fuzz_support.hpp), so a target run by hand has the same limits.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
secs=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_diagram fuzz_table fuzz_sweep)
build=build-fuzz
sanitize="-fsanitize=address,undefined -fno-sanitize-recover=undefined"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link $sanitize -fno-omit-frame-pointer" \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DCMAKE_EXE_LINKER_FLAGS="$sanitize" -DCMAKE_SHARED_LINKER_FLAGS="$sanitize" \
  -DCMAKE_MODULE_LINKER_FLAGS="$sanitize" \
  -DSUPERBLOCK_FUZZ=ON -DSUPERBLOCK_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j"${JOBS:-2}" --target "${targets[@]}"

seed() {  # seed files of a target, one per line
  case "$1" in
    fuzz_diagram) find diagrams tests/data tests/loader/data -name '*.json' -not -name superblock.schema.json ;;
    fuzz_table) find diagrams tests/data -name '*.csv' ;;
    # Sweep files, and a sweep with the results.csv of its run (tests/fuzz/fuzz_sweep.cpp).
    fuzz_sweep) grep -rl --include='*.json' 'superblock-sweep/1' tests/sweep/data tests/data/invalid; find tests/fuzz/seeds -name 'sweep_*' ;;
    fuzz_model_description) find tests/fmi ../shared/reference-fmus -name '*.xml' -o -name '*.xml.in' 2>/dev/null || true ;;
  esac
}

options() {  # libFuzzer options of a target
  case "$1" in
    # Diagrams: 16 kB is twice the largest seed. Fast inputs get more of the time (a mutation of
    # the thesis' closed loop costs ~40 ms, a broken file well under 1 ms).
    fuzz_diagram) echo -max_len=16384 -entropic_scale_per_exec_time=1 ;;
    # Tables: a few hundred rows; the reader is line by line.
    fuzz_table) echo -max_len=8192 ;;
    # A sweep file and a results.csv of a few dozen rows.
    fuzz_sweep) echo -max_len=8192 ;;
    # Model descriptions: the Reference FMUs' are up to 8 kB.
    fuzz_model_description) echo -max_len=32768 -rss_limit_mb=2048 ;;
  esac
}

# Scratch folders of fuzzers that died (a finding ends the process before its exit handler).
for d in /dev/shm/superblock-fuzz-* "${TMPDIR:-/tmp}"/superblock-fuzz-*; do
  [ -d "$d" ] || continue
  kill -0 "${d##*-}" 2>/dev/null || rm -rf "$d"  # links only: rm does not follow them
done

export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export ASAN_OPTIONS=${ASAN_OPTIONS:-malloc_context_size=0}
status=0
summary=""
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t" seeds="$build/seeds/$t" findings="$build/findings/$t"
  mkdir -p "$corpus" "$seeds" "$findings"
  rm -f "$seeds"/*
  seed "$t" | while read -r f; do cp "$f" "$seeds/$(echo "$f" | tr / _)"; done
  dict=()
  [ -f "tests/fuzz/$t.dict" ] && dict=(-dict="tests/fuzz/$t.dict")
  log="$build/$t.log"
  echo "== $t: ${secs}s, seeds $(ls "$seeds" | wc -l), corpus $(ls "$corpus" | wc -l)"
  set +e
  # shellcheck disable=SC2046
  "$build/bin/$t" "$corpus" "$seeds" "${dict[@]}" $(options "$t") -max_total_time="$secs" \
    -print_final_stats=1 -artifact_prefix="$findings/" -timeout="${FUZZ_TIMEOUT:-10}" -rss_limit_mb=2048 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | awk '{print $2}' | tail -1)
  rate=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | awk '{print $2}' | tail -1)
  found=$(find "$findings" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  line="$t: ${execs:-?} executions, ${rate:-?} exec/s, $found finding(s), corpus $(ls "$corpus" | wc -l), exit $rc"
  echo "$line"
  echo "$(date -u +%FT%TZ) ${secs}s $line" >>"$build/fuzz-history.txt"
  [ "$rc" -eq 0 ] || { status=1; grep -m5 -E 'ERROR|SUMMARY|Test unit written' "$log" || true; }
  [ "$found" -eq 0 ] || status=1
  summary+="$line"$'\n'
done
echo "== summary"
printf '%s' "$summary"
exit $status
