#!/usr/bin/env bash
# Fuzz the diagram loader+checker and the Table CSV reader with libFuzzer (clang-14, ASan+UBSan).
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]     (default: 600 s, fuzz_diagram fuzz_table)
# Configures and builds build-fuzz (SUPERBLOCK_FUZZ=ON, engine and plugins instrumented), seeds
# each target from diagrams/ and tests/data/ (plus the loader test data), runs it, and prints the
# executions, the rate and the findings (crash-/leak-/timeout-/oom- files in build-fuzz/findings/).
# Exit status 1 if any target found something. JOBS (default 2) sets the build parallelism.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
secs=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_diagram fuzz_table)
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
    fuzz_diagram) find diagrams tests/data tests/loader/data -name '*.json' ;;
    fuzz_table) find diagrams tests/data -name '*.csv' ;;
  esac
}

export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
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
  "$build/bin/$t" "$corpus" "$seeds" "${dict[@]}" -max_total_time="$secs" -print_final_stats=1 \
    -artifact_prefix="$findings/" -timeout=10 -rss_limit_mb=2048 -max_len=65536 >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | awk '{print $2}' | tail -1)
  rate=$(grep -oE 'stat::average_exec_per_sec: *[0-9]+' "$log" | awk '{print $2}' | tail -1)
  found=$(find "$findings" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | wc -l)
  line="$t: ${execs:-?} executions, ${rate:-?} exec/s, $found finding(s), corpus $(ls "$corpus" | wc -l), exit $rc"
  echo "$line"
  [ "$rc" -eq 0 ] || { status=1; grep -m5 -E 'ERROR|SUMMARY|Test unit written' "$log" || true; }
  [ "$found" -eq 0 ] || status=1
  summary+="$line"$'\n'
done
echo "== summary"
printf '%s' "$summary"
exit $status
