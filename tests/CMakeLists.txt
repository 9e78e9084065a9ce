find_package(GTest REQUIRED)
include(GoogleTest)

# Header-only helpers (tests/support/*.hpp) plus the paths tests need.
add_library(hf_test_support INTERFACE)
target_include_directories(hf_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(hf_test_support INTERFACE
  HF_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
  HF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HF_CLI_PATH="$<TARGET_FILE:hlsfusion>")

# One executable per test folder, linking only the layers that folder tests, labelled by folder.
function(hf_add_test_folder folder label)
  file(GLOB srcs CONFIGURE_DEPENDS ${folder}/*_test.cpp)
  if(srcs)
    set(target test_${folder})
    add_executable(${target} ${srcs})
    target_link_libraries(${target} PRIVATE hf_test_support GTest::gtest_main OpenMP::OpenMP_CXX ${ARGN})
    gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60
                         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
endfunction()

hf_add_test_folder(core unit hf_core)
hf_add_test_folder(kernels unit hf_kernels hf_io)
# hw: the HLS kernels' C-simulation testbenches against ref; hw_csim: our ap_fixed / hls::stream
hf_add_test_folder(hw csim hf_kernels hf_io hf_eval)
hf_add_test_folder(io unit hf_io hf_eval)
hf_add_test_folder(eval unit hf_eval hf_io)
hf_add_test_folder(pipeline e2e hf_pipeline hf_io hf_eval)
hf_add_test_folder(apps unit hf_io hf_eval)
if(TARGET test_apps)
  add_dependencies(test_apps hlsfusion)
endif()
