cmake_minimum_required(VERSION 3.25)
project(zeroset VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the renderer and the benchmarks are meaningless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS ON)   # __float128 for reference roots
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ZEROSET_NATIVE "Compile with -march=native" OFF)
option(ZEROSET_BUILD_TESTS "Build the test binary" ON)
option(ZEROSET_BUILD_BENCH "Build the benchmark binary" ON)

option(ZEROSET_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ZEROSET_FUZZ "Build the libFuzzer targets in tests/fuzz (clang; implies ZEROSET_SANITIZE)" OFF)
# Deliberate errors switched on by ZEROSET_MUTANT at run time (core/mutation.h), for the mutation
# tests of `zeroset compare` (tests/mutation). The sanitizer build of .ci/setup.sh has them.
option(ZEROSET_MUTATIONS "Compile the mutants of core/mutation.h in" OFF)
if(ZEROSET_MUTATIONS)
    add_compile_definitions(ZEROSET_MUTATIONS)
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(ZEROSET_NATIVE)
    add_compile_options(-march=native)
endif()
# The sanitizer build (.ci/setup.sh test builds it in build-asan, with clang-16): -O1 with debug
# information and with assertions on, every undefined behaviour fatal. Floating-point division by
# zero is not in -fsanitize=undefined: the tracers divide by zero on purpose (1/d of an
# axis-parallel ray is an infinity that the slab tests rely on).
if(ZEROSET_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "ZEROSET_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-16")
    endif()
    set(ZEROSET_SANITIZE ON)
    # Coverage feedback for libFuzzer from every library the targets call.
    add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ZEROSET_SANITIZE)
    set(CMAKE_CXX_FLAGS_RELEASE "-O1 -g")
    add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
endif()
# The sanitizer runtime's default options (core/sanitizer_options.cpp), in each executable.
function(zeroset_sanitizer_options target)
    if(ZEROSET_SANITIZE)
        target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/core/sanitizer_options.cpp)
    endif()
endfunction()

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
# GMP: exact integer arithmetic of the certified reference solver (core/solvers/certified_roots.cpp).
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
# libpng writes the PNGs of every render in the program itself (core/render/image_png.h): it loads
# in about a millisecond, where OpenImageIO's module takes ~0.45 s.
find_package(PNG REQUIRED)
# Likewise OpenEXR's core C library (links only zlib) for the EXR beauty and the Blender layout
# (core/render/image_exr.h).
find_package(OpenEXR CONFIG REQUIRED)

# The core in floors, one static library each, from the bottom up; each links only the floors
# below it, and tests/docs/check_layers.py (ctest core_layers) fails on an #include that runs
# upward. Each folder adds its own explicit source list with target_sources().
#   zeroset_base     core/*.cpp: the mutants of the mutation tests
#   zeroset_math     core/math: vectors, bounds, transforms, intervals, statistics
#   zeroset_poly     core/poly: univariate and trivariate polynomials
#   zeroset_expr     core/expr: the isosurface expression language
#   zeroset_solvers  core/solvers: the root solvers and the certified reference
#   zeroset_model    core/model: the scene as plain data, its validation, limits, animation
#   zeroset_shapes   core/shapes: the Shape interface and the shapes
#   zeroset_build    core/build: the model built into shapes
#   zeroset_render   core/render: camera, BVH, shading, tiles, geometry outputs
# zeroset_core is all of them, for what sits above the core.
set(zeroset_floors base math poly expr solvers model shapes build render)
set(below "")
foreach(floor ${zeroset_floors})
    add_library(zeroset_${floor} STATIC)
    target_include_directories(zeroset_${floor} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(zeroset_${floor} PUBLIC ${below})
    set(below zeroset_${floor})
endforeach()
add_library(zeroset_core INTERFACE)
target_link_libraries(zeroset_core INTERFACE zeroset_render)
# Image I/O. Only the image module links OpenImageIO: Debian's pulls ~260 shared libraries and
# ~0.4 s of dynamic linking into every process that links it, so zeroset_image (what the program
# calls) dlopens libzeroset_oiio.so on first use (core/render/image_module.h). The module sits
# beside the executables in the build tree and in <libdir>/zeroset when installed.
include(GNUInstallDirs)
add_library(zeroset_image STATIC)
target_link_libraries(zeroset_image PUBLIC zeroset_core PRIVATE PNG::PNG OpenEXR::OpenEXRCore
                      ${CMAKE_DL_LIBS})
add_library(zeroset_oiio MODULE)
target_include_directories(zeroset_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(zeroset_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(zeroset_oiio PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(ZEROSET_MODULE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/zeroset)
if(IS_ABSOLUTE ${CMAKE_INSTALL_BINDIR} OR IS_ABSOLUTE ${ZEROSET_MODULE_INSTALL_DIR})
    file(RELATIVE_PATH module_reldir ${CMAKE_INSTALL_FULL_BINDIR}
         ${CMAKE_INSTALL_FULL_LIBDIR}/zeroset)
else()
    file(RELATIVE_PATH module_reldir /p/${CMAKE_INSTALL_BINDIR} /p/${ZEROSET_MODULE_INSTALL_DIR})
endif()
target_compile_definitions(zeroset_image PRIVATE ZEROSET_IMAGE_MODULE_RELDIR="${module_reldir}")
target_link_libraries(zeroset_base PUBLIC Threads::Threads)
target_link_libraries(zeroset_solvers PUBLIC quadmath PkgConfig::GMP)
add_subdirectory(core)

# The programs and files zeroset drives from outside the renderer: POV-Ray runs, Slurm job arrays,
# files written whole. validate/ and the commands both reach them.
add_library(zeroset_system STATIC)
target_link_libraries(zeroset_system PUBLIC zeroset_core)
add_subdirectory(system)

add_library(zeroset_importers STATIC)
target_link_libraries(zeroset_importers PUBLIC zeroset_core PRIVATE zeroset_image yaml-cpp)
add_subdirectory(importers)

add_library(zeroset_exporters STATIC)
target_link_libraries(zeroset_exporters PUBLIC zeroset_core)
# Surface meshes of the scene's objects (CGAL); apart from zeroset_exporters so that CGAL's
# build time and licence (GPL-3+ for Mesh_3) stay with this one library.
add_library(zeroset_mesher STATIC)
target_link_libraries(zeroset_mesher PUBLIC zeroset_core)
add_subdirectory(exporters)

# The Blender add-on (Python: a render engine, export and import), zipped by the build.
add_subdirectory(blender)

# Engines above the core (validate/): compare with POV-Ray and Blender, arbitration, the benches,
# campaigns, plots. The CLI, the tests and (through the CLI) the Blender add-on call them.
add_library(zeroset_validate STATIC)
target_link_libraries(zeroset_validate PUBLIC zeroset_core zeroset_image zeroset_system
                      zeroset_importers zeroset_exporters yaml-cpp)
add_subdirectory(validate)

add_library(zeroset_cli STATIC)
target_link_libraries(zeroset_cli PUBLIC zeroset_importers zeroset_exporters zeroset_mesher
                      zeroset_image zeroset_system zeroset_validate CLI11::CLI11)
add_executable(zeroset)
target_link_libraries(zeroset PRIVATE zeroset_cli)
zeroset_sanitizer_options(zeroset)
add_dependencies(zeroset zeroset_oiio)
add_subdirectory(cli)

# `cmake --install build [--prefix P]`: the executable, the sample scenes (with whatever files they
# use) and the documentation, in the usual places below P.
install(TARGETS zeroset RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS zeroset_oiio LIBRARY DESTINATION ${ZEROSET_MODULE_INSTALL_DIR})
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/zeroset/scenes)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(ZEROSET_BUILD_TESTS)
    enable_testing()
    find_package(GTest REQUIRED)
    add_executable(zeroset_tests)
    target_link_libraries(zeroset_tests PRIVATE zeroset_cli zeroset_importers zeroset_exporters
                          zeroset_mesher zeroset_image PkgConfig::MPFR GTest::gtest)
    # The few tests that check written files with OpenImageIO itself, independently of the image
    # module, are a binary of their own: the other test processes never load OIIO unless they
    # read or write an image.
    add_executable(zeroset_image_tests)
    target_link_libraries(zeroset_image_tests PRIVATE zeroset_cli zeroset_importers
                          OpenImageIO::OpenImageIO GTest::gtest)
    foreach(t zeroset_tests zeroset_image_tests)
        # GoogleTest's main, then LeakSanitizer's check before the exit handlers (core/leak_check.h).
        target_sources(${t} PRIVATE tests/test_main.cpp)
        zeroset_sanitizer_options(${t})
        target_compile_definitions(${t} PRIVATE
            ZEROSET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
            ZEROSET_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    endforeach()
    add_subdirectory(tests)
    include(GoogleTest)
    foreach(t zeroset_tests zeroset_image_tests)
        gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60
                             PROPERTIES ENVIRONMENT "ZEROSET_EXE=$<TARGET_FILE:zeroset>")
        add_dependencies(${t} zeroset zeroset_oiio)
    endforeach()
endif()

if(ZEROSET_FUZZ)
    add_subdirectory(tests/fuzz)
endif()

if(ZEROSET_BUILD_BENCH)
    find_package(benchmark QUIET)
    if(benchmark_FOUND AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/bench/CMakeLists.txt)
        add_subdirectory(tests/bench)
    endif()
endif()
