target_sources(zeroset_tests PRIVATE expr_test.cpp)
