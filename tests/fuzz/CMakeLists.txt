# libFuzzer targets (ZEROSET_FUZZ=ON, clang): each links libFuzzer's main with ASan and UBSan.
# tests/fuzz/run.sh builds the seed corpora and runs every target for a bounded time; ctest runs
# it as `fuzz_smoke` (CI: a minute per target).
foreach(target fuzz_scene_native fuzz_scene_pov fuzz_expression fuzz_solvers fuzz_shapes)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE zeroset_importers zeroset_core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

set(ZEROSET_FUZZ_SECONDS 60 CACHE STRING "Seconds per fuzz target in ctest (fuzz_<target>)")
foreach(target fuzz_scene_native fuzz_scene_pov fuzz_expression fuzz_solvers fuzz_shapes)
    add_test(NAME ${target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${target}
                     ${ZEROSET_FUZZ_SECONDS})
    set_tests_properties(${target} PROPERTIES TIMEOUT 900 LABELS fuzz)
endforeach()
