# `cmake --install` into a fresh prefix under the build folder, then the installed files and binary
# are checked (install_test.cmake). Needs the build to be complete, as every test does.
add_test(NAME Install.IntoAPrefix
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DPREFIX=${PROJECT_BINARY_DIR}/test-output/install/prefix
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
