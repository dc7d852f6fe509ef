add_subdirectory(pov)
add_subdirectory(native)
add_subdirectory(mesh)
