cmake_minimum_required(VERSION 3.16)
project(hlsfusion VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra)
# -O2, no -ffast-math: ref is the numerical oracle. On x86-64 we target x86-64-v2 (SSE4.1/4.2,
# any x86 CPU since ~2009): one roundss per floor instead of a branchy SSE2 emulation, 6 % off
# both schedules' raycast. v2 has no FMA, so no a*b+c is contracted and every schedule's float
# results stay bit for bit what plain IEEE arithmetic gives (the fast-vs-ref tests rely on it).
# -DHF_MARCH= (empty) builds for the compiler's default target instead.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
include(CheckCXXCompilerFlag)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set(HF_MARCH "x86-64-v2" CACHE STRING "-march for x86-64 builds (empty: compiler default)")
else()
  set(HF_MARCH "" CACHE STRING "-march for x86-64 builds (empty: compiler default)")
endif()
if(HF_MARCH)
  check_cxx_compiler_flag("-march=${HF_MARCH}" HF_HAS_MARCH)
  if(HF_HAS_MARCH)
    add_compile_options(-march=${HF_MARCH} -ffp-contract=off)
  else()
    message(STATUS "hlsfusion: compiler lacks -march=${HF_MARCH}; building for its default target")
  endif()
endif()

option(HF_BUILD_TESTS "Build the test suite" ON)

# --- sanitizers and fuzzing (issue 12; docs/reliability.md) --------------------------------
# HF_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on everything (scripts/sanitize.sh
# builds the unit/e2e tests so in build-asan/). HF_FUZZ: clang only, ASan/UBSan plus libFuzzer's
# coverage on the parsers (hf_io, hf_core), and the fuzz/ targets (scripts/fuzz.sh, the same
# build-asan/).
option(HF_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HF_FUZZ "Build the libFuzzer targets of fuzz/ (needs clang)" OFF)
if(HF_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(STATUS "hlsfusion: HF_FUZZ needs clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} found, fuzz targets skipped")
  set(HF_FUZZ OFF)
endif()
if(HF_SANITIZE OR HF_FUZZ)
  # UBSan's object-size check is left out: ASan already checks every access against its object's
  # bounds, and that check stops clang inlining Eigen's accessors (941 out-of-line Eigen calls in
  # the synthetic renderer with it, 323 without). With it, and with libFuzzer's coverage on every
  # library, each interrupt test (a CLI run under the sanitizers) took 122 s; without them 41 s.
  set(HF_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize=object-size -fno-sanitize-recover=undefined
                         -fno-omit-frame-pointer)
  add_compile_options(${HF_SANITIZER_FLAGS})
  add_link_options(${HF_SANITIZER_FLAGS})
  # Link only the shared libraries used, as Debian's g++ does by default and clang does not:
  # libsystemc.so, linked through hf_fpga, otherwise demands an sc_main from every executable.
  add_link_options(-Wl,--as-needed)
endif()
# In a sanitizer build the big headers of the test executables and the CLI (gtest, Eigen, CLI11,
# nlohmann/json) are precompiled, once per executable instead of once per source file, and the
# CLI's own sources, which only parse flags and call the libraries, are compiled at -O0: the
# sanitizer build compiles in well under half the time (docs/reliability.md, "Cost in CI"). The
# libraries and the tests keep CMAKE_CXX_FLAGS_DEBUG's -O1 (scripts/sanitize.sh): the tests'
# own fixtures (ray-traced frames, Eigen geometry) ran up to 13 times slower at -O0. The Release
# build precompiles the libraries' headers instead (HF_PCH below).
function(hf_sanitizer_driver target)
  if(HF_SANITIZE OR HF_FUZZ)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <Eigen/Geometry> <string> <vector> ${ARGN})
  endif()
endfunction()

# Unity builds (CMake's UNITY_BUILD: a target's sources compiled as a few combined files, up to 8
# in each). Most of what the test executables and the CLI compile is the same code again in every
# file: gtest, Eigen and tests/support/'s fixtures in each test file, CLI11 and nlohmann/json in
# each CLI file. Combined, they compile in a fraction of the time (docs/reliability.md, "Cost in
# CI"). The libraries, whose code the benchmarks time and the bit-for-bit tests compare, stay one
# object per source file in a normal build; a sanitizer build combines them too. In a unity build
# two files of one target must not both define a file-local name (an anonymous-namespace or static
# helper or constant): the build fails on it, and a shared or renamed helper fixes it.
# -DHF_UNITY=OFF compiles every file on its own, which also checks that each includes what it uses.
option(HF_PCH "Precompile Eigen and the standard headers for each library (builds without sanitizers)" ON)
option(HF_UNITY "Unity-build the tests and the CLI, and in sanitizer builds the libraries too" ON)
function(hf_unity target)
  if(HF_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON)
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PNG REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)

# hf_core: public types (header-only plus small helpers)
file(GLOB HF_CORE_SRC CONFIGURE_DEPENDS src/core/*.cpp)
add_library(hf_core STATIC ${HF_CORE_SRC})
# Targets export only include/ (the public API); each library sees src/ privately, so nothing that
# links a library reaches into its internals by accident (tests take src/ through hf_test_support).
target_include_directories(hf_core PUBLIC include PRIVATE src)
target_link_libraries(hf_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)

# hf_hw_csim: the HLS types and streams the hw schedule compiles against. Ours (src/hw/csim)
# unless HF_VITIS_INCLUDE names the include folder of a Vitis/Vivado HLS install, in which case
# the same kernel sources build against Xilinx's own ap_fixed.h / hls_stream.h.
set(HF_VITIS_INCLUDE "" CACHE PATH "Vitis HLS include folder (empty: use src/hw/csim)")
add_library(hf_hw_csim INTERFACE)
if(HF_VITIS_INCLUDE)
  target_include_directories(hf_hw_csim INTERFACE ${HF_VITIS_INCLUDE})
else()
  target_include_directories(hf_hw_csim INTERFACE ${PROJECT_SOURCE_DIR}/src/hw/csim)
  target_compile_definitions(hf_hw_csim INTERFACE HF_CSIM_OURS=1)
endif()
# HLS pragmas mean nothing to g++, and the loop labels HLS reports use are never jumped to.
# Variable-length arrays are not synthesizable: sizes must be compile-time maxima.
target_compile_options(hf_hw_csim INTERFACE -Wno-unknown-pragmas -Wno-unused-label -Werror=vla)
# The designs' maximum sizes (src/hw/hw_limits.hpp) default to what fits the synthesis target, an
# xc7z020 (320x240 frames, 256^3 volumes). The host's C-simulation is not bound by BRAM: it builds
# them for 640x480 frames (`--ratio 1`) and 512^3 volumes, as the hw schedule has always run.
set(HF_HW_CSIM_MAXIMA HF_HW_MAX_ROWS=480 HF_HW_MAX_COLS=640 HF_HW_MAX_VOLUME_RES=512)
target_compile_definitions(hf_hw_csim INTERFACE ${HF_HW_CSIM_MAXIMA})

# hf_kernels: every kernel's math + schedules (ref, fast, and the hw drivers with the HLS tops
# they call), and the dispatch switch
file(GLOB_RECURSE HF_KERNELS_SRC CONFIGURE_DEPENDS src/kernels/*.cpp)
add_library(hf_kernels STATIC ${HF_KERNELS_SRC})
target_link_libraries(hf_kernels PUBLIC hf_core hf_hw_csim PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(hf_kernels PRIVATE src)

# hf_io: datasets, synthetic generator, writers
file(GLOB_RECURSE HF_IO_SRC CONFIGURE_DEPENDS src/io/*.cpp)
add_library(hf_io STATIC ${HF_IO_SRC})
target_link_libraries(hf_io PUBLIC hf_core PNG::PNG PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(hf_io PRIVATE src)
# libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link: edge counters and a callback on
# every comparison) only where a fuzz target can reach: the parsers of hf_io and hf_core's config
# reader. The kernels, eval, pipeline, the CLI and the tests are not linked into any fuzz target;
# instrumented, they compiled slower and ran the sanitizer suites slower for nothing. The
# synthetic generator (src/io/synthetic/) reads no outside input and no fuzz target calls it.
if(HF_FUZZ)
  target_compile_options(hf_core PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(hf_io PRIVATE -fsanitize=fuzzer-no-link)
  file(GLOB HF_IO_SYNTHETIC_SRC CONFIGURE_DEPENDS src/io/synthetic/*.cpp)
  set_source_files_properties(${HF_IO_SYNTHETIC_SRC} PROPERTIES COMPILE_OPTIONS -fno-sanitize=fuzzer-no-link)
endif()
# In a sanitizer build the synthetic renderer's arithmetic (scene, its layout, the camera paths, the
# ray marcher) is compiled without the sanitizers and optimised: it reads nothing from outside and
# is checked in the Release suite, while instrumented at -O1 its sphere tracing of 640x480 frames,
# the renders and the reconstruction score of every synthetic CLI run were most of the sanitizer
# suite's time. The dataset that reads a trajectory file (synthetic_dataset.cpp,
# shared_file_search.cpp) stays instrumented.
if(HF_SANITIZE)
  foreach(f renderer scene scene_layout camera_paths)
    set_property(SOURCE src/io/synthetic/${f}.cpp APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=address,undefined -O2)
  endforeach()
endif()

# hf_eval: trajectory and reconstruction scoring, mesh extraction
file(GLOB_RECURSE HF_EVAL_SRC CONFIGURE_DEPENDS src/eval/*.cpp)
add_library(hf_eval STATIC ${HF_EVAL_SRC})
target_link_libraries(hf_eval PUBLIC hf_core PRIVATE OpenMP::OpenMP_CXX)
target_include_directories(hf_eval PRIVATE src)

# hf_pipeline: the KinectFusion frame loop
file(GLOB_RECURSE HF_PIPELINE_SRC CONFIGURE_DEPENDS src/pipeline/*.cpp)
add_library(hf_pipeline STATIC ${HF_PIPELINE_SRC})
target_link_libraries(hf_pipeline PUBLIC hf_kernels)
target_include_directories(hf_pipeline PRIVATE src)

# hf_fpga: the system level (chapter 5 and on): the multi-kernel dataflow architectures built from
# the kernels' hw designs (src/fpga/arch/), the timed SystemC model of the SoC, the part
# descriptions (src/fpga/model/). Uses the kernels, never the reverse.
find_path(HF_SYSTEMC_INCLUDE_DIR systemc PATH_SUFFIXES include)
find_library(HF_SYSTEMC_LIBRARY systemc)
if(NOT HF_SYSTEMC_INCLUDE_DIR OR NOT HF_SYSTEMC_LIBRARY)
  message(FATAL_ERROR "SystemC not found: the timed SoC model (src/fpga) needs it "
                      "(Debian/Ubuntu: apt-get install libsystemc-dev, or scripts/install_deps.sh)")
endif()
file(GLOB_RECURSE HF_FPGA_SRC CONFIGURE_DEPENDS src/fpga/*.cpp)
add_library(hf_fpga STATIC ${HF_FPGA_SRC})
target_link_libraries(hf_fpga PUBLIC hf_kernels ${HF_SYSTEMC_LIBRARY} Threads::Threads PRIVATE hf_eval)
target_include_directories(hf_fpga PRIVATE src)
target_include_directories(hf_fpga SYSTEM PRIVATE ${HF_SYSTEMC_INCLUDE_DIR})

# the CLI
file(GLOB HF_APP_SRC CONFIGURE_DEPENDS apps/*.cpp)
add_executable(hlsfusion ${HF_APP_SRC})
target_link_libraries(hlsfusion PRIVATE hf_pipeline hf_fpga hf_io hf_eval OpenMP::OpenMP_CXX)
# The CLI uses the io/ and eval/ layers' headers (datasets, writers, scoring), which have no
# include/ counterpart yet, so it sees src/ privately; it does not include kernels/ or hw/
# internals (hw counts come through include/hlsfusion/hw_context.hpp; the ctest
# apps_use_no_kernel_internals checks this).
target_include_directories(hlsfusion PRIVATE src)
hf_sanitizer_driver(hlsfusion <CLI/CLI.hpp> <nlohmann/json.hpp>)
hf_unity(hlsfusion)
if(HF_SANITIZE OR HF_FUZZ)
  target_compile_options(hlsfusion PRIVATE -O0)  # see hf_sanitizer_driver
endif()
if(CLI11_FOUND)
  target_link_libraries(hlsfusion PRIVATE CLI11::CLI11)
endif()

if(HF_SANITIZE OR HF_FUZZ)
  foreach(lib hf_core hf_kernels hf_io hf_eval hf_pipeline hf_fpga)
    hf_unity(${lib})  # see hf_unity
  endforeach()
elseif(HF_PCH)
  # One object per source file, but Eigen and the standard headers every file includes (through
  # include/hlsfusion/types.hpp) parsed once per library instead of once per file: ~1.5 s of the
  # 3-4 s each of the ~100 library files took, about a minute of CI's two-core build. The code
  # generated is that of the same includes written first in each file (nothing here configures
  # Eigen by macro). -DHF_PCH=OFF compiles without.
  foreach(lib hf_core hf_kernels hf_io hf_eval hf_pipeline hf_fpga)
    target_precompile_headers(${lib} PRIVATE <Eigen/Core> <Eigen/Geometry> <algorithm> <cmath> <string> <vector>)
  endforeach()
endif()

if(HF_FUZZ)
  add_subdirectory(fuzz)
endif()

# developer tools (fit_bilateral_exp)
add_subdirectory(tools)

if(HF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # Google Benchmark microbenchmarks: ctest label `bench`, excluded from the default test command.
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_kernels bench/kernels_bench.cpp)
    target_link_libraries(bench_kernels PRIVATE hf_kernels hf_io benchmark::benchmark OpenMP::OpenMP_CXX)
    target_include_directories(bench_kernels PRIVATE ${PROJECT_SOURCE_DIR}/src)  # the synthetic generator's header (io/)
    add_test(NAME bench_kernels COMMAND bench_kernels --benchmark_min_time=0.2)
    set_tests_properties(bench_kernels PROPERTIES LABELS bench)
  endif()
endif()

# For users with Vitis: `cmake --build build --target hls` runs hls/<kernel>/run_hls.tcl with
# vitis_hls / vivado_hls when one is on PATH, and otherwise says it skipped them.
add_custom_target(hls COMMAND ${PROJECT_SOURCE_DIR}/scripts/run_hls.sh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  USES_TERMINAL COMMENT "Vitis HLS: csim / csynth / cosim of every hw kernel")
