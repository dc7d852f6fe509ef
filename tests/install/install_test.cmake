# cmake -DBUILD_DIR=... -DPREFIX=... -DSOURCE_DIR=... -P install_test.cmake
# Installs the build into PREFIX and checks the layout: bin/zeroset runs, its image module is in
# lib/zeroset, every sample scene and the documentation are in share/, and an installed scene renders
# to the same PNG bytes as the build tree's binary writes.
include(GNUInstallDirs)
file(REMOVE_RECURSE ${PREFIX})

execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cmake --install failed (${rc}):\n${out}")
endif()

set(scenes ${PREFIX}/${CMAKE_INSTALL_DATADIR}/zeroset/scenes)
set(doc ${PREFIX}/${CMAKE_INSTALL_DATADIR}/doc/zeroset)
set(expected ${PREFIX}/${CMAKE_INSTALL_BINDIR}/zeroset ${doc}/README.md ${doc}/docs/scene-format.md
             ${doc}/docs/render-output.md ${PREFIX}/${CMAKE_INSTALL_DATADIR}/zeroset/blender/zeroset_blender.zip
             ${PREFIX}/${CMAKE_INSTALL_LIBDIR}/zeroset/libzeroset_oiio.so)
file(GLOB_RECURSE sources RELATIVE ${SOURCE_DIR}/scenes ${SOURCE_DIR}/scenes/*)
list(LENGTH sources count)
if(count EQUAL 0)
    message(FATAL_ERROR "no sample scenes found in ${SOURCE_DIR}/scenes")
endif()
foreach(f IN LISTS sources)
    list(APPEND expected ${scenes}/${f})
endforeach()
foreach(f IN LISTS expected)
    if(NOT EXISTS ${f})
        message(FATAL_ERROR "not installed: ${f}")
    endif()
endforeach()

set(exe ${PREFIX}/${CMAKE_INSTALL_BINDIR}/zeroset)
execute_process(COMMAND ${exe} --help RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "render")
    message(FATAL_ERROR "${exe} --help failed (${rc}):\n${out}")
endif()
execute_process(COMMAND ${exe} render ${scenes}/sphere_plane.yaml -o ${PREFIX}/sphere_plane.png
                        --width 16 --height 12 -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT EXISTS ${PREFIX}/sphere_plane.png)
    message(FATAL_ERROR "the installed zeroset did not render an installed scene (${rc}):\n${out}")
endif()
# The PNG came through the installed image module (lib/zeroset), the same bytes as the build's.
execute_process(COMMAND ${BUILD_DIR}/zeroset render ${scenes}/sphere_plane.yaml
                        -o ${PREFIX}/sphere_plane.build.png --width 16 --height 12 -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
file(SHA256 ${PREFIX}/sphere_plane.png installed_hash)
file(SHA256 ${PREFIX}/sphere_plane.build.png build_hash)
if(NOT rc EQUAL 0 OR NOT installed_hash STREQUAL build_hash)
    message(FATAL_ERROR "the installed and the built zeroset wrote different PNGs (${rc}):\n${out}")
endif()
message(STATUS "installed ${count} scene files, the docs, bin/zeroset and its image module into ${PREFIX}")
