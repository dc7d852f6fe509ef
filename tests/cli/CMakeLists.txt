target_sources(zeroset_tests PRIVATE cli_test.cpp)
target_sources(zeroset_tests PRIVATE chaos_test.cpp)
target_sources(zeroset_tests PRIVATE limits_test.cpp)
target_sources(zeroset_tests PRIVATE tile_test.cpp)
