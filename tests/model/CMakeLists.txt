target_sources(zeroset_tests PRIVATE scene_test.cpp)
target_sources(zeroset_tests PRIVATE limits_scene_test.cpp)
