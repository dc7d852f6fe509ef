# The Blender add-on's tests. Pure-Python conversion tests run with the system Python; the end-to-end
# tests drive Debian's headless Blender 3.4 and are skipped (exit 77) where it is not installed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME blender_convert_unit
             COMMAND ${Python3_EXECUTABLE} -m unittest -v test_convert.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(blender_convert_unit PROPERTIES
        ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/blender/zeroset_blender")
    add_test(NAME blender_addon
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/addon_test.py
                     ${ZEROSET_ADDON_ZIP} $<TARGET_FILE:zeroset> ${CMAKE_BINARY_DIR}/blender-addon-test)
    # COST: started first (tests/CMakeLists.txt, bench_scale_smoke).
    set_tests_properties(blender_addon PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 COST 75)
endif()
