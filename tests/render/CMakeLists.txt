target_sources(zeroset_tests PRIVATE blender_exr_test.cpp camera_test.cpp image_io_test.cpp render_test.cpp)
target_link_libraries(zeroset_tests PRIVATE OpenImageIO::OpenImageIO)
