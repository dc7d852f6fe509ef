target_sources(zeroset_tests PRIVATE bvh_test.cpp transform_test.cpp)
