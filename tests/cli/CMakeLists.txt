target_sources(zeroset_tests PRIVATE cli_test.cpp)
