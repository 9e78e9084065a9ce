#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, clang only) in build-asan/ and runs each of them from its
# seed corpus: `scripts/fuzz.sh 20` runs every target 20 s (what CI does), `scripts/fuzz.sh
# --runs 1000000` runs each for a million inputs (the figures in docs/reliability.md). Any
# crash, hang (-timeout), leak or ASan/UBSan report fails the script and leaves the input in
# build-asan/fuzz-findings/. Without clang it says so and succeeds: the targets are optional.
# Timed runs go nproc targets at a time (each fuzzer is one process on one core, so every target
# still gets its full time); --runs goes one at a time, so the figures are one core's. FUZZ_JOBS=N
# overrides either.
set -euo pipefail
cd "$(dirname "$0")/.."
limit=(-max_total_time="${1:-20}")
jobs="${FUZZ_JOBS:-$(nproc)}"
if [ "${1:-}" = "--runs" ]; then limit=(-runs="${2:?--runs N}"); jobs="${FUZZ_JOBS:-1}"; fi
only="${FUZZ_TARGETS:-}"  # e.g. FUZZ_TARGETS="ply volume_file"

if ! command -v clang++ > /dev/null; then
  echo "fuzz: SKIPPED (clang++ not found; scripts/install_deps.sh installs it)"
  exit 0
fi
# The sanitizer build folder of scripts/sanitize.sh (same configuration), so CI compiles the
# libraries once for both.
source scripts/generator.sh
cmake -S . -B build-asan $(cmake_generator build-asan) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS_DEBUG="-O1 -gline-tables-only" \
  -DHF_SANITIZE=ON -DHF_FUZZ=ON >> build-asan.log 2>&1 || { tail -30 build-asan.log; exit 1; }
cmake --build build-asan -j"$(nproc)" --target fuzzers >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }

seeds=build-asan/fuzz-seeds
rm -rf "$seeds" build-asan/fuzz-corpus
build-asan/bin/fuzz_make_seeds "$seeds" ../shared/data/icl_nuim_lr2.gt.freiburg > /dev/null
mkdir -p build-asan/fuzz-findings
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
# One target: its line on success; on failure its line, the log's tail and a .failed marker.
fuzz_one() {
  local name="$1" bin="$2" corpus="build-asan/fuzz-corpus/$1" log="build-asan/fuzz-$1.log" start runs
  start=$(date +%s)
  if "$bin" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="build-asan/fuzz-findings/$name-" "$corpus" > "$log" 2>&1; then
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
    echo "fuzz: $name ok, $runs executions in $(( $(date +%s) - start )) s"
  else
    touch "build-asan/fuzz-$name.failed"
    echo "fuzz: $name FAILED (log $log, input in build-asan/fuzz-findings/)"
    tail -40 "$log"
  fi
}
rm -f build-asan/fuzz-*.failed
for bin in build-asan/bin/fuzz_*; do
  name="${bin##*/fuzz_}"
  [ "$name" = make_seeds ] && continue
  if [ -n "$only" ] && [[ " $only " != *" $name "* ]]; then continue; fi
  mkdir -p "build-asan/fuzz-corpus/$name"
  cp "$seeds/$name"/* "build-asan/fuzz-corpus/$name/"
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do sleep 0.2; done
  fuzz_one "$name" "$bin" &
done
wait
if compgen -G "build-asan/fuzz-*.failed" > /dev/null; then exit 1; fi
