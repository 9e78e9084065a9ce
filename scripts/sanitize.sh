#!/usr/bin/env bash
# The unit and e2e suites under AddressSanitizer + UndefinedBehaviorSanitizer, in a second build
# folder (build-asan/, -O1 -g): the test executables of the CPU layers (core, kernels, io,
# eval, pipeline, apps and the CLI they drive), not the csim-heavy hw/fpga ones nor benchmarks.
# With clang the same folder also builds the libFuzzer targets, and `scripts/sanitize.sh 15`
# then runs each of them 15 s (scripts/fuzz.sh). Any ASan/UBSan report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${1:-}"
compiler=g++
fuzz=OFF
if command -v clang++ > /dev/null; then compiler=clang++; fuzz=ON; fi
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DHF_SANITIZE=ON -DHF_FUZZ="$fuzz" > build-asan.log 2>&1 || { tail -30 build-asan.log; exit 1; }
targets=(hlsfusion test_kernels test_io test_eval test_pipeline test_apps)
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
echo "sanitize: built ${targets[*]} with $compiler -fsanitize=address,undefined"

# halt_on_error: a UBSan report is a failure, not a line in a log nobody reads.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
cd build-asan
# NOT_BUILT: the placeholders gtest_discover_tests leaves for executables not built here.
ctest --output-on-failure -j"$(nproc)" --timeout 900 -L 'unit|e2e' -E 'NOT_BUILT|hls_target' ${HF_SANITIZE_CTEST_ARGS:-}
cd ..
if [ -n "$fuzz_seconds" ]; then
  if [ "$fuzz" = ON ]; then scripts/fuzz.sh "$fuzz_seconds"; else echo "fuzz: SKIPPED (clang++ not found)"; fi
fi
