# target_sources(zeroset_tests PRIVATE ...) for this folder
target_sources(zeroset_tests PRIVATE poly3_test.cpp)
