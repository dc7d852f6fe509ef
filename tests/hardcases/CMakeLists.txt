target_sources(zeroset_tests PRIVATE
    bench_input_test.cpp
    poly_hardcases_test.cpp
    ray_hardcases_test.cpp
)

# Smoke tests of `zeroset bench`: a few seconds each; they check that the outputs are written.
add_test(NAME bench_solvers_quick
         COMMAND sh -c "$<TARGET_FILE:zeroset> bench solvers --quick --out bench-solvers-quick \
                        --input ${CMAKE_CURRENT_SOURCE_DIR}/bench_input.txt > /dev/null && \
                        test -s bench-solvers-quick/solvers.md && \
                        test -s bench-solvers-quick/solvers.csv && \
                        test -s bench-solvers-quick/solvers.svg"
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
add_test(NAME bench_render_quick
         COMMAND sh -c "$<TARGET_FILE:zeroset> bench render \
                        ${PROJECT_SOURCE_DIR}/scenes/sphere_plane.yaml --width 40 --height 30 \
                        --repeat 1 --no-povray --out bench-render-quick > /dev/null && \
                        test -s bench-render-quick/render.csv && \
                        test -s bench-render-quick/render.svg"
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
