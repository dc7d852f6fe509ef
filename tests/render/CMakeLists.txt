target_sources(zeroset_tests PRIVATE aggregate_test.cpp antialias_test.cpp camera_test.cpp image_exr_test.cpp image_png_test.cpp
               render_test.cpp)
# These read the written files back with OIIO directly (see the root CMakeLists.txt).
target_sources(zeroset_image_tests PRIVATE blender_exr_test.cpp image_io_test.cpp)
