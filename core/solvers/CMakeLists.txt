target_sources(zeroset_solvers PRIVATE root_solver.cpp auto_solver.cpp closed_form.cpp laguerre.cpp
               sturm.cpp newton_bisection.cpp reference_solver.cpp certified_roots.cpp)
# quadmath.h (libquadmath's header) is in g++'s own include folder, which clang does not search:
# the sanitizer build (clang-16) finds it there, after every other folder. The files that include
# it: this one, and tests/solvers/horner_bound_test.cpp (ZEROSET_QUADMATH_OPTIONS).
set(ZEROSET_QUADMATH_OPTIONS "" CACHE INTERNAL "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    execute_process(COMMAND gcc -print-file-name=include OUTPUT_VARIABLE gcc_include
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(ZEROSET_QUADMATH_OPTIONS "-idirafter;${gcc_include}" CACHE INTERNAL "")
    set_source_files_properties(certified_roots.cpp DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES
                                COMPILE_OPTIONS "${ZEROSET_QUADMATH_OPTIONS}")
endif()
