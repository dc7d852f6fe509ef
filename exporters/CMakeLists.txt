add_subdirectory(pov)
add_subdirectory(native)
add_subdirectory(blender)
add_subdirectory(mesh)
