target_sources(zeroset_tests PRIVATE polynomial_test.cpp)
