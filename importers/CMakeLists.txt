add_subdirectory(native)
add_subdirectory(pov)
target_sources(zeroset_importers PRIVATE scene_file.cpp mesh_file.cpp)
# PLY/OBJ/STL meshes.
find_package(assimp CONFIG REQUIRED)
target_link_libraries(zeroset_importers PRIVATE assimp::assimp)
