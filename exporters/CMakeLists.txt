add_subdirectory(pov)
add_subdirectory(native)
