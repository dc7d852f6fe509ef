# libFuzzer targets (ZEROSET_FUZZ=ON, clang): each links libFuzzer's main with ASan and UBSan.
# tests/fuzz/run.sh builds the seed corpora and runs every target for a bounded time; ctest runs
# it as `fuzz_smoke` (CI: a minute per target).
foreach(target fuzz_scene_native fuzz_scene_pov fuzz_expression fuzz_solvers fuzz_shapes)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE zeroset_importers zeroset_core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()

# ctest: a fixed number of mutations from a fixed seed per target (nearly reproducible, see
# tests/fuzz/run.sh; under a minute each under ASan on this 2-core machine), capped at
# ZEROSET_FUZZ_SECONDS.
set(ZEROSET_FUZZ_SECONDS 120 CACHE STRING "Cap in seconds per fuzz target in ctest")
set(runs_fuzz_scene_native 4000)
set(runs_fuzz_scene_pov 3000)
set(runs_fuzz_expression 30000)
# Every finding so far is fixed (tests/fuzz/regressions); a campaign may find more (open/).
set(runs_fuzz_solvers 30000)
set(runs_fuzz_shapes 30000)
foreach(target fuzz_scene_native fuzz_scene_pov fuzz_expression fuzz_solvers fuzz_shapes)
    add_test(NAME ${target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${target}
                     ${ZEROSET_FUZZ_SECONDS} ${runs_${target}})
    set_tests_properties(${target} PROPERTIES TIMEOUT 900 LABELS fuzz)
endforeach()
