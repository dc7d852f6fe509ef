# The sanitizer build only: LeakSanitizer is on for the suite and reports a leak (leak_probe.cpp),
# in a process that loaded the image module, whose libraries keep idle threads.
if(ZEROSET_SANITIZE)
    add_executable(leak_probe leak_probe.cpp)
    target_link_libraries(leak_probe PRIVATE zeroset_image)
    zeroset_sanitizer_options(leak_probe)
    add_dependencies(leak_probe zeroset_oiio)
    add_test(NAME LeakSanitizer.ReportsALeak COMMAND leak_probe)
    set_tests_properties(LeakSanitizer.ReportsALeak PROPERTIES
                         PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1;ZEROSET_IMAGE_MODULE=$<TARGET_FILE:zeroset_oiio>")

    # A dynamic TLS block where LLVM 16's __tls_get_addr interceptor misreads it
    # (core/sanitizer_options.cpp): with the build's options the check runs and scans the block;
    # with the interceptor on, the check dies. When the second test fails, the runtime no longer
    # has the bug and intercept_tls_get_addr=0 can go.
    add_library(zs_dtls_module SHARED dtls_module.cpp)
    target_compile_options(zs_dtls_module PRIVATE -ftls-model=global-dynamic)
    add_executable(dtls_probe dtls_probe.cpp)
    target_link_libraries(dtls_probe PRIVATE ${CMAKE_DL_LIBS})
    zeroset_sanitizer_options(dtls_probe)
    add_dependencies(dtls_probe zs_dtls_module)
    add_test(NAME LeakSanitizer.ScansADynamicTlsBlockPastAPageBoundary
             COMMAND dtls_probe $<TARGET_FILE:zs_dtls_module>)
    set_tests_properties(LeakSanitizer.ScansADynamicTlsBlockPastAPageBoundary PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1")
    add_test(NAME LeakSanitizer.TheTlsInterceptorKillsItsTracerThere
             COMMAND dtls_probe $<TARGET_FILE:zs_dtls_module>)
    set_tests_properties(LeakSanitizer.TheTlsInterceptorKillsItsTracerThere PROPERTIES
                         PASS_REGULAR_EXPRESSION "as arranged.*LeakSanitizer has encountered a fatal error"
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=1")
endif()
