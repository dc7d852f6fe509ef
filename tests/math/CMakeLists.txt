target_sources(zeroset_tests PRIVATE transform_test.cpp)
target_sources(zeroset_tests PRIVATE format_test.cpp)
