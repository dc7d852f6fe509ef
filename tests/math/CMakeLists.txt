target_sources(zeroset_tests PRIVATE transform_test.cpp)
