add_subdirectory(native)
add_subdirectory(pov)
target_sources(zeroset_importers PRIVATE scene_file.cpp)
