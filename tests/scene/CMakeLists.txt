target_sources(zeroset_tests PRIVATE scene_test.cpp)
