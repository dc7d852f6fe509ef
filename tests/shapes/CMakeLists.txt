target_sources(zeroset_tests PRIVATE primitives_test.cpp)
