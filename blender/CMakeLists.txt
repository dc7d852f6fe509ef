# The Blender add-on, packaged as the zip that Blender's Preferences > Add-ons > Install takes:
# build/zeroset_blender.zip with the package folder zeroset_blender/ at its root.
set(ZEROSET_ADDON_SOURCES __init__.py convert.py engine.py gather.py operators.py preferences.py
    runner.py)
list(TRANSFORM ZEROSET_ADDON_SOURCES PREPEND zeroset_blender/ OUTPUT_VARIABLE addon_files)
set(ZEROSET_ADDON_ZIP ${PROJECT_BINARY_DIR}/zeroset_blender.zip CACHE INTERNAL "the add-on zip")
add_custom_command(
    OUTPUT ${ZEROSET_ADDON_ZIP}
    COMMAND ${CMAKE_COMMAND} -E tar cf ${ZEROSET_ADDON_ZIP} --format=zip ${addon_files}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    DEPENDS ${addon_files}
    COMMENT "Packaging the Blender add-on (zeroset_blender.zip)")
add_custom_target(zeroset_blender_zip ALL DEPENDS ${ZEROSET_ADDON_ZIP})
include(GNUInstallDirs)
install(FILES ${ZEROSET_ADDON_ZIP} DESTINATION ${CMAKE_INSTALL_DATADIR}/zeroset/blender)
