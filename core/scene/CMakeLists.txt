target_sources(zeroset_core PRIVATE scene.cpp)
