target_sources(zeroset_tests PRIVATE polynomial_test.cpp)
target_sources(zeroset_tests PRIVATE poly3_test.cpp)
