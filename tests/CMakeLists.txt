# One gtest binary; each folder adds its own files (the files of core/ itself: here).
target_sources(zeroset_tests PRIVATE format_test.cpp)
add_subdirectory(math)
add_subdirectory(poly)
add_subdirectory(expr)
add_subdirectory(solvers)
add_subdirectory(model)
add_subdirectory(shapes)
add_subdirectory(build)
add_subdirectory(render)
add_subdirectory(importers)
add_subdirectory(exporters)
add_subdirectory(images)
add_subdirectory(cli)
add_subdirectory(cross)
add_subdirectory(corpus)
add_subdirectory(hardcases)
add_subdirectory(validate)
add_subdirectory(blender)
add_subdirectory(install)
add_subdirectory(sanitize)

# tests/bench/scale.py (the scale bench, docs/bench.md "Scale") as a smoke test: every family at
# N = 1 and 10, two small image sizes, the CSV's rows checked; no timing is asserted.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME bench_scale_smoke
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/scale_smoke.py
                     $<TARGET_FILE:zeroset> ${PROJECT_BINARY_DIR}/test-output/bench-scale)
    # COST (seconds, as measured): ctest starts the longest tests first, also on a fresh clone
    # that has no timings of its own yet, so that none of them is left running alone at the end.
    set_tests_properties(bench_scale_smoke PROPERTIES TIMEOUT 600 COST 35)
    # tests/slurm/cluster.py (a one-node Slurm cluster, the fixture of the Slurm tests) checked by
    # itself: job arrays, a dependency, a cancelled task; prints the per-task scheduler overhead.
    # Its daemons use the fixed ports 6817 and 6818: one such test at a time (RESOURCE_LOCK).
    add_test(NAME slurm_cluster_selftest
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/selftest.py
                     --workdir ${PROJECT_BINARY_DIR}/test-output/slurm-selftest)
    set_tests_properties(slurm_cluster_selftest PROPERTIES RESOURCE_LOCK slurm_ports TIMEOUT 300
                         COST 45)
    # zeroset itself on that cluster: frames, tiles and a campaign with a cancelled task, each
    # byte-identical to the local run.
    add_test(NAME slurm_zeroset_cluster
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/slurm/campaign_cluster_test.py
                     $<TARGET_FILE:zeroset> ${PROJECT_SOURCE_DIR}/scenes
                     ${PROJECT_BINARY_DIR}/test-output/slurm-zeroset)
    set_tests_properties(slurm_zeroset_cluster PROPERTIES RESOURCE_LOCK slurm_ports TIMEOUT 600
                         COST 40)
    # tests/docs/check_links.py: every relative Markdown link (files and #anchors) in README.md,
    # docs/ and tests/ resolves; a broken one is printed as file:line.
    add_test(NAME docs_links
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.py
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(docs_links PROPERTIES TIMEOUT 60 LABELS docs)
    # tests/layers/check_layers.py: no #include runs upward through the floors of the tree
    # (core/math ... core/render, then importers and exporters, validate, cli); and the check
    # itself finds such includes in a made-up tree.
    add_test(NAME core_layers
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME core_layers_selftest
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py
                     --self-test)
    set_tests_properties(core_layers core_layers_selftest PROPERTIES TIMEOUT 60 LABELS docs)
    # tests/style/check_columns.py: no C++ line over the 100 columns of .clang-format.
    add_test(NAME style_columns
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_columns.py
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME style_columns_selftest
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_columns.py
                     --self-test)
    set_tests_properties(style_columns style_columns_selftest PROPERTIES TIMEOUT 60 LABELS docs)
    # tests/style/check_format.py: every C++ file as clang-format-16 writes it (.clang-format).
    add_test(NAME style_format
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.py
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME style_format_selftest
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/style/check_format.py
                     --self-test)
    set_tests_properties(style_format style_format_selftest
                         PROPERTIES TIMEOUT 120 LABELS docs SKIP_RETURN_CODE 77)
endif()

# The mutation tests of the validation (tests/mutation/README.md): zeroset built with deliberate
# errors (core/mutation.h), one switched on per compare, each of which compare must fail and name.
# Only in a build with the mutants (the sanitizer build of .ci/setup.sh); 77: povray is missing.
if(ZEROSET_MUTATIONS AND Python3_Interpreter_FOUND)
    add_test(NAME compare_catches_mutants
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mutation/mutants.py
                     $<TARGET_FILE:zeroset> ${PROJECT_BINARY_DIR}/test-output/mutation)
    set_tests_properties(compare_catches_mutants PROPERTIES TIMEOUT 1200 SKIP_RETURN_CODE 77
                         COST 100)
endif()
# ZEROSET_MUTANT is checked before anything runs: in a build without mutants any value stops the
# program (a mutation test must not pass by running the correct code), and in one with them an
# unknown name does.
if(ZEROSET_MUTATIONS)
    add_test(NAME mutant_name_checked COMMAND zeroset render --help)
    set_tests_properties(mutant_name_checked PROPERTIES ENVIRONMENT ZEROSET_MUTANT=no-such-mutant
                         PASS_REGULAR_EXPRESSION "unknown mutant 'no-such-mutant' \\(expected one of: hit-distance")
else()
    add_test(NAME mutant_needs_mutation_build COMMAND zeroset render --help)
    set_tests_properties(mutant_needs_mutation_build PROPERTIES ENVIRONMENT ZEROSET_MUTANT=hit-distance
                         PASS_REGULAR_EXPRESSION "this build has no mutants")
endif()
