# libFuzzer targets, one per parser of outside input (issue 12; docs/reliability.md). Built only
# in a clang build configured with -DHF_FUZZ=ON (scripts/fuzz.sh), which instruments everything
# with ASan + UBSan and the parsers (hf_io, hf_core) with -fsanitize=fuzzer-no-link as well
# (top-level CMakeLists.txt).
function(hf_add_fuzzer name src)
  add_executable(fuzz_${name} ${src})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE hf_io hf_core)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE ${ARGN})
  list(APPEND HF_FUZZERS fuzz_${name})
  set(HF_FUZZERS ${HF_FUZZERS} PARENT_SCOPE)
endfunction()

hf_add_fuzzer(depth_png depth_png_fuzz.cpp)
hf_add_fuzzer(tum_depth_txt tum_folder_fuzz.cpp HF_TUM_FILE="depth.txt")
hf_add_fuzzer(tum_associations_txt tum_folder_fuzz.cpp HF_TUM_FILE="associations.txt")
hf_add_fuzzer(tum_groundtruth_txt tum_folder_fuzz.cpp HF_TUM_FILE="groundtruth.txt")
hf_add_fuzzer(tum_camera_txt tum_folder_fuzz.cpp HF_TUM_FILE="camera.txt")
hf_add_fuzzer(trajectory trajectory_fuzz.cpp)
hf_add_fuzzer(seven_scenes_pose seven_scenes_fuzz.cpp HF_SEVEN_SCENES_FILE="frame-000000.pose.txt")
hf_add_fuzzer(seven_scenes_intrinsics seven_scenes_fuzz.cpp HF_SEVEN_SCENES_FILE="camera-intrinsics.txt")
hf_add_fuzzer(slambench_raw slambench_raw_fuzz.cpp)
hf_add_fuzzer(ply ply_fuzz.cpp)
hf_add_fuzzer(config_json config_json_fuzz.cpp)
hf_add_fuzzer(volume_file volume_file_fuzz.cpp)

add_executable(fuzz_make_seeds make_seeds.cpp)
target_include_directories(fuzz_make_seeds PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(fuzz_make_seeds PRIVATE hf_io hf_core)

add_custom_target(fuzzers DEPENDS ${HF_FUZZERS} fuzz_make_seeds)

# ctest (the sanitizer build's unit label): every target replays its seeds and runs 2000 mutated
# inputs, so a parser change that crashes on them fails the suite, not only the fuzz runs.
add_test(NAME fuzz_seeds COMMAND fuzz_make_seeds ${CMAKE_BINARY_DIR}/fuzz-test-seeds
                                 ${PROJECT_SOURCE_DIR}/../shared/data/icl_nuim_lr2.gt.freiburg)
set_tests_properties(fuzz_seeds PROPERTIES LABELS unit FIXTURES_SETUP fuzz_seeds)
foreach(target ${HF_FUZZERS})
  string(REPLACE "fuzz_" "" name ${target})
  add_test(NAME ${target}_smoke COMMAND ${target} -runs=2000 -timeout=10 ${CMAKE_BINARY_DIR}/fuzz-test-seeds/${name})
  set_tests_properties(${target}_smoke PROPERTIES LABELS unit FIXTURES_REQUIRED fuzz_seeds)
endforeach()
