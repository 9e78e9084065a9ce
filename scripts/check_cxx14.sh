#!/usr/bin/env bash
# What Vitis HLS's front end sees: it takes C++11/14 through clang. Every synthesizable source
# (the kernels' designs and tops, src/hw's building blocks), our C-simulation headers and every
# hls/ testbench must compile as C++14, with C++17 extensions (nested namespace definitions,
# if constexpr, inline variables, ...) as errors, since clang would otherwise accept them in C++14
# mode with a warning. Sizes are the synthesis defaults of src/hw/hw_limits.hpp (no -D), as
# run_hls.tcl compiles them. Usage: scripts/check_cxx14.sh [clang++]
# ctest runs it (hls_sources_compile_as_cxx14); without clang++ it says SKIPPED and succeeds.
set -uo pipefail
cd "$(dirname "$0")/.."
cxx="${1:-}"
if [ -z "$cxx" ]; then
  for c in clang++ clang++-14 clang++-15 clang++-16 clang++-17 clang++-18; do
    if command -v "$c" >/dev/null 2>&1; then cxx="$c"; break; fi
  done
fi
if [ -z "$cxx" ] || ! command -v "$cxx" >/dev/null 2>&1; then
  echo "check_cxx14: SKIPPED: no clang++ on PATH (Debian: apt-get install clang)"
  exit 0
fi
# The chapter-5 architectures' synthesizable sources too (src/fpga/arch: the aggregated element, the
# stages, the tops); their host code (drivers, block design tables) is C++17 like the rest.
headers=(src/kernels/*/*_hw.hpp src/kernels/*/*_top.hpp src/hw/*.hpp src/hw/csim/*.h src/fpga/arch/arch_element.hpp
         src/fpga/arch/arch_stages.hpp src/fpga/arch/arch_*_top.hpp)
sources=(src/kernels/*/*_top.cpp hls/*/*_tb.cpp src/fpga/arch/arch_*_top.cpp)
flags=(-std=c++14 -fsyntax-only -x c++ -Werror=c++17-extensions -Werror=c++1z-extensions -Wno-unknown-pragmas
       -Wno-pragma-once-outside-header -Isrc -Iinclude -Isrc/hw/csim -DHF_CSIM_OURS=1)
failed=0
check() {  # one file; on failure its name and the first diagnostics
  if ! out=$("$cxx" "${flags[@]}" "$1" 2>&1); then
    echo "check_cxx14: FAILED: $1"
    echo "$out" | head -20
    failed=$((failed + 1))
  fi
}
# The sources one by one, as Vitis compiles them (each top or testbench with what it includes).
for f in "${sources[@]}"; do check "$f"; done
# The headers in one file that includes them all (most include the same csim headers: one parse
# instead of one per header, ~2 s instead of ~40); if that fails, each alone, to name the culprit.
all="$(mktemp --suffix=.cpp)"
trap 'rm -f "$all"' EXIT
for f in "${headers[@]}"; do echo "#include \"$PWD/$f\""; done > "$all"
if ! "$cxx" "${flags[@]}" "$all" > /dev/null 2>&1; then
  for f in "${headers[@]}"; do check "$f"; done
  [ "$failed" -gt 0 ] || { check "$all"; }  # fails only together: show that
fi
echo "check_cxx14: ${#sources[@]} sources and ${#headers[@]} headers with $cxx -std=c++14: $failed failed"
[ "$failed" -eq 0 ]
