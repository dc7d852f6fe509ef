target_sources(zeroset_tests PRIVATE
    poly_hardcases_test.cpp
    ray_hardcases_test.cpp
)
