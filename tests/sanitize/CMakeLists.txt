# The sanitizer build only: LeakSanitizer is on for the suite and reports a leak (leak_probe.cpp),
# in a process that loaded the image module, whose libraries keep idle threads.
if(ZEROSET_SANITIZE)
    add_executable(leak_probe leak_probe.cpp)
    target_link_libraries(leak_probe PRIVATE zeroset_image)
    add_dependencies(leak_probe zeroset_oiio)
    add_test(NAME LeakSanitizer.ReportsALeak COMMAND leak_probe)
    set_tests_properties(LeakSanitizer.ReportsALeak PROPERTIES
                         PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;ZEROSET_IMAGE_MODULE=$<TARGET_FILE:zeroset_oiio>")
endif()
