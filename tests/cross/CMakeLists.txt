target_sources(zeroset_tests PRIVATE compare_test.cpp)
