target_sources(zeroset_tests PRIVATE build_test.cpp)
