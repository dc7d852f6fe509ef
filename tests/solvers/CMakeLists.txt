target_sources(zeroset_tests PRIVATE root_solver_test.cpp scaling_test.cpp certified_roots_test.cpp horner_bound_test.cpp
               differential_test.cpp)
if(ZEROSET_QUADMATH_OPTIONS)
    set_source_files_properties(horner_bound_test.cpp DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES
                                COMPILE_OPTIONS "${ZEROSET_QUADMATH_OPTIONS}")
endif()
