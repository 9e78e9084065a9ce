find_package(GTest REQUIRED)
include(GoogleTest)

# Header-only helpers (tests/support/*.hpp) plus the paths tests need.
add_library(hf_test_support INTERFACE)
target_include_directories(hf_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(hf_test_support INTERFACE
  HF_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  HF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HF_CLI_PATH="$<TARGET_FILE:hlsfusion>")

# ctest -j starts the tests of the highest COST first. In a build folder with no measured times yet
# (every CI run) it would otherwise start them in the order they are listed, which put the
# minutes-long end-to-end runs of pipeline/ (and, under the sanitizers, the CLI runs of apps/) at
# the end, alone on one core while the other idled: they are listed with a cost, so they start
# first and the short tests fill the other core beside them.
set(HF_TEST_FOLDER_COST_pipeline 100)
set(HF_TEST_FOLDER_COST_apps 50)

# One executable per test folder, linking only the layers that folder tests, labelled by folder.
function(hf_add_test_folder folder label)
  file(GLOB srcs CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  if(srcs)
    set(target test_${folder})
    add_executable(${target} ${srcs})
    target_link_libraries(${target} PRIVATE hf_test_support GTest::gtest_main OpenMP::OpenMP_CXX ${ARGN})
    hf_sanitizer_driver(${target} <gtest/gtest.h>)  # sanitizer builds only (top-level CMakeLists.txt)
    hf_unity(${target})
    # The code under test is the libraries' (-O2 in Release); the tests' own code (fixtures,
    # comparisons, gtest's macros) at -O1 compiled 23 % faster (137 to 110 s of one core for the
    # test executables, 2026-12-24) and ran no slower (the Release suite 282 vs 261 CPU s).
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-O1>)
    set(cost 0)
    if(DEFINED HF_TEST_FOLDER_COST_${folder})
      set(cost ${HF_TEST_FOLDER_COST_${folder}})
    endif()
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} COST ${cost} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endfunction()

hf_add_test_folder(core unit hf_core)
hf_add_test_folder(kernels unit hf_kernels hf_io)
# hw: the HLS kernels' C-simulation testbenches against ref; hw_csim: our ap_fixed / hls::stream
hf_add_test_folder(hw csim hf_kernels hf_io hf_eval)
# hw_csim: our C-simulation ap_int / ap_fixed / hls::stream (src/hw/csim), unit tests plus a
# bit-for-bit differential test against SystemC's sc_fixed / sc_int (Debian libsystemc-dev).
# Only with our headers: against Xilinx's there is nothing of ours to test.
if(NOT HF_VITIS_INCLUDE)
  hf_add_test_folder(hw_csim csim hf_hw_csim ${HF_SYSTEMC_LIBRARY})
  target_include_directories(test_hw_csim SYSTEM PRIVATE ${HF_SYSTEMC_INCLUDE_DIR})
  # The fixed-point differential test instantiates our ap_fixed for 256 types x 14 conversions
  # and operations: 38 s of one core at -O2, 18 s at -O0, where it still runs in a few seconds
  # (the operations are exact integer code: the optimisation level changes no result). Compiled
  # apart from the folder's unity file, so the rest builds beside it on the other core.
  set_source_files_properties(hw_csim/systemc_fixed_diff_test.cpp PROPERTIES
    SKIP_UNITY_BUILD_INCLUSION ON COMPILE_OPTIONS -O0)
endif()
# fpga: the multi-kernel architectures C-simulated against the per-kernel hw schedule, and the
# timed SoC model against the thesis's measured figures
hf_add_test_folder(fpga csim hf_fpga hf_io hf_eval)
if(TARGET test_fpga)
  target_include_directories(test_fpga SYSTEM PRIVATE ${HF_SYSTEMC_INCLUDE_DIR})
endif()
hf_add_test_folder(io unit hf_io hf_eval)
hf_add_test_folder(eval unit hf_eval hf_io)
hf_add_test_folder(pipeline e2e hf_pipeline hf_io hf_eval)
hf_add_test_folder(apps unit hf_io hf_eval)
if(TARGET test_apps)
  add_dependencies(test_apps hlsfusion)
endif()

# The Vitis testbenches of hls/<kernel>/ (what run_hls.tcl's csim_design runs), built here against
# our C-simulation library and run as csim tests: they must pass before anyone takes them to Vitis.
file(GLOB HF_HLS_TBS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/hls/*/*_tb.cpp)
foreach(tb ${HF_HLS_TBS})
  get_filename_component(name ${tb} NAME_WE)
  get_filename_component(dir ${tb} DIRECTORY)
  get_filename_component(kernel ${dir} NAME)
  # hls/arch_<a>/: the chapter-5 architectures, whose tops live in src/fpga/arch/arch_<a>_top.cpp;
  # hls/<kernel>/: the kernel's top beside its design.
  if(kernel MATCHES "^arch_")
    set(top ${PROJECT_SOURCE_DIR}/src/fpga/arch/${kernel}_top.cpp)
  else()
    set(top ${PROJECT_SOURCE_DIR}/src/kernels/${kernel}/${kernel}_top.cpp)
  endif()
  add_executable(hls_${name} ${tb} ${top})
  target_include_directories(hls_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(hls_${name} PRIVATE hf_hw_csim)
  add_test(NAME hls_${name} COMMAND hls_${name} WORKING_DIRECTORY ${dir})
  set_tests_properties(hls_${name} PROPERTIES LABELS csim)
endforeach()
# Without Vitis the hls target must say it skipped, not fail.
add_test(NAME hls_target_skips_without_vitis
         COMMAND env PATH=/usr/bin:/bin ${PROJECT_SOURCE_DIR}/scripts/run_hls.sh)
set_tests_properties(hls_target_skips_without_vitis PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "SKIPPED")
# What Vitis's front end sees: the designs, tops, src/hw, our csim headers and every hls/ testbench
# compile with clang++ -std=c++14, C++17 extensions as errors (SKIPPED without clang++).
add_test(NAME hls_sources_compile_as_cxx14 COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_cxx14.sh)
# COST: 40 s of one core, started early rather than last (see HF_TEST_FOLDER_COST above).
set_tests_properties(hls_sources_compile_as_cxx14 PROPERTIES LABELS unit SKIP_REGULAR_EXPRESSION "SKIPPED" COST 40)
# Targets export only include/: the CLI sees src/ for io/ and eval/ alone, never the kernels' or
# the hw building blocks' internals (grep finds no such include: the test passes on no match).
add_test(NAME apps_use_no_kernel_internals
         COMMAND grep -rnE "#include \"(kernels|hw)/" ${PROJECT_SOURCE_DIR}/apps)
set_tests_properties(apps_use_no_kernel_internals PROPERTIES LABELS unit WILL_FAIL TRUE)
