#!/usr/bin/env bash
# The unit and e2e suites under AddressSanitizer + UndefinedBehaviorSanitizer, in a second build
# folder (build-asan/, -O1, line tables): the test executables of the CPU layers (core, kernels,
# io, eval, pipeline, apps and the CLI they drive), not the csim-heavy hw/fpga ones nor benchmarks.
# With clang the same folder also builds the libFuzzer targets (each replays its seeds as a
# unit test), and `scripts/sanitize.sh 15` then runs each of them 15 s (scripts/fuzz.sh). Any
# ASan/UBSan report fails the run. What the build costs and why it is set up so:
# docs/reliability.md, "Cost in CI".
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds="${1:-}"
# -O1 and line tables only (file:line and inlined frames in every report, not full debug info:
# 15 % off each compile); scripts/fuzz.sh configures the same folder the same way.
compiler=g++
debug="-O1 -g1"
fuzz=OFF
if command -v clang++ > /dev/null; then compiler=clang++; debug="-O1 -gline-tables-only"; fuzz=ON; fi
source scripts/generator.sh
cmake -S . -B build-asan $(cmake_generator build-asan) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER="$compiler" -DCMAKE_CXX_FLAGS_DEBUG="$debug" \
  -DHF_SANITIZE=ON -DHF_FUZZ="$fuzz" > build-asan.log 2>&1 || { tail -30 build-asan.log; exit 1; }
targets=(hlsfusion test_kernels test_io test_eval test_pipeline test_apps)
[ "$fuzz" = ON ] && targets+=(fuzzers)  # their seed-replay ctests run with the unit label
cmake --build build-asan -j"$(nproc)" --target "${targets[@]}" >> build-asan.log 2>&1 || { tail -50 build-asan.log; exit 1; }
echo "sanitize: built ${targets[*]} with $compiler -fsanitize=address,undefined"

# halt_on_error: a UBSan report is a failure, not a line in a log nobody reads.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
# Left to the Release run: each of these took 2 s or more under the sanitizers here (CLI runs of
# many frames, hw C-simulation, full-size fast-vs-ref comparisons; together 276 s of one core on
# 2026-12-24, the pipeline test 176 s of it); the code paths they cover are the ones the tests kept
# here run on smaller inputs. The 39 others that were once on this list (synthetic frames rendered
# by the dozen) came back when the renderer went uninstrumented (CMakeLists.txt, HF_SANITIZE): 31 s
# of one core together. Measured on the 2-core machine (docs/reliability.md).
slow=(
  Cli.EvalScoresARunsMeshAgainstTheSyntheticScene
  Cli.FpgaFullPredictsBothPartsFromARunOfTheSequence
  Cli.FpgaFullRunsOnADatasetAndDrawsTheFrame
  Cli.FpgaSelectGivesTheEquationsAndTheModelsOptimum
  Cli.KernelsEndToEndWritesTheContractJson
  Cli.SynthThenRunOnTheTumFolderThenEval
  MarchingCubes.RoomSizedVolumeHasTheRoomsArea
  Pipeline.DefaultNoisyRunAndTheFastAndHwSchedulesTrackLikeRef
  Pipeline.GarbageFramesRevertThePoseAndTheRunGoesOn
  Pipeline.NoiseFreeShortRunTracksEveryFrame
  Pipeline.StaticCameraStaysWithinOneMillimetre
  Reliability.CameraOutsideTheVolumeIsWarnedAtStart
  Reliability.GarbageFramesInASequence
  Reliability.HwRunWritesAllItsOutputs
  Reliability.SavedMapsContinueAndRender
  Robustness.ALoadedMapContinuesTheRun
  Robustness.FastIsIdenticalForOneTwoAndFourThreads
  Robustness.GarbageFramesAreLostThenTrackingRecovers
  VolumeFast.IntegrateMatchesRefVoxelForVoxelOverFrames
  VolumeFast.StaleCacheIsRebuiltAfterRefIntegrate
)
exclude="NOT_BUILT|hls_target|hls_sources_compile_as_cxx14|^($(IFS='|'; echo "${slow[*]}"))\$"
cd build-asan
# NOT_BUILT: the placeholders gtest_discover_tests leaves for executables not built here.
# hls_target_skips_without_vitis and hls_sources_compile_as_cxx14 run scripts (clang -fsyntax-only
# on the hls sources), nothing built here: the Release suite runs them (the second took 57 s here).
ctest --output-on-failure -j"$(nproc)" --timeout 900 -L 'unit|e2e' -E "$exclude" ${HF_SANITIZE_CTEST_ARGS:-}
cd ..
if [ -n "$fuzz_seconds" ]; then
  if [ "$fuzz" = ON ]; then scripts/fuzz.sh "$fuzz_seconds"; else echo "fuzz: SKIPPED (clang++ not found)"; fi
fi
