target_sources(zeroset_tests PRIVATE camera_test.cpp render_test.cpp)
