# Fuzz targets (ZEROSET_FUZZ=ON, clang, ASan + UBSan). Each target's LLVMFuzzerTestOneInput is
# built twice: TARGET links libFuzzer's main, for coverage-guided campaigns
# (tests/fuzz/campaign.sh); TARGET_replay links the deterministic driver (driver.cpp), which the
# suite runs (tests/fuzz/run.sh): regressions, the committed corpus, the seeds, then a fixed
# number of seeded mutations, the same inputs on every run and machine.
set(fuzz_targets fuzz_scene_native fuzz_scene_pov fuzz_expression fuzz_solvers fuzz_shapes)
foreach(target ${fuzz_targets})
    add_library(${target}_input OBJECT ${target}.cpp)
    target_link_libraries(${target}_input PRIVATE zeroset_importers zeroset_core)
    add_executable(${target} $<TARGET_OBJECTS:${target}_input>)
    target_link_libraries(${target} PRIVATE zeroset_importers zeroset_core)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
    zeroset_sanitizer_options(${target})
    add_executable(${target}_replay driver.cpp $<TARGET_OBJECTS:${target}_input>)
    target_link_libraries(${target}_replay PRIVATE zeroset_importers zeroset_core)
    zeroset_sanitizer_options(${target}_replay)
endforeach()

# Mutations per target in the suite: each under a minute under ASan on this 2-core machine.
set(runs_fuzz_scene_native 4000)
set(runs_fuzz_scene_pov 3000)
set(runs_fuzz_expression 30000)
set(runs_fuzz_solvers 30000)
set(runs_fuzz_shapes 30000)
set(runs_file ${PROJECT_BINARY_DIR}/fuzz-runs.txt)
file(WRITE ${runs_file} "")
foreach(target ${fuzz_targets})
    add_test(NAME ${target}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${PROJECT_BINARY_DIR} ${target}
                     ${runs_${target}} 1)
    set_tests_properties(${target} PROPERTIES TIMEOUT 900 LABELS fuzz
                         FIXTURES_SETUP fuzz_hash_${target})
    file(APPEND ${runs_file} "${target} ${runs_${target}}\n")
    list(APPEND hash_fixtures fuzz_hash_${target})
endforeach()
# The same inputs again, generated under other conditions, hash for hash.
add_test(NAME fuzz_inputs_reproducible
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reproducible.sh ${PROJECT_BINARY_DIR} ${runs_file})
set_tests_properties(fuzz_inputs_reproducible PROPERTIES TIMEOUT 300 LABELS fuzz
                     FIXTURES_REQUIRED "${hash_fixtures}")
