target_sources(zeroset_tests PRIVATE native_importer_test.cpp native_build_test.cpp)
target_sources(zeroset_tests PRIVATE superquadric_import_test.cpp pov_function_test.cpp
    pov_pattern_test.cpp)
target_sources(zeroset_tests PRIVATE pov_sdl_test.cpp)
target_sources(zeroset_tests PRIVATE pov_scene_test.cpp)
target_sources(zeroset_tests PRIVATE pov_povray_test.cpp)
target_sources(zeroset_tests PRIVATE mesh_file_test.cpp yaml_reader_test.cpp)
