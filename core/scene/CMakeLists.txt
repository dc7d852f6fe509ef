target_sources(zeroset_core PRIVATE build.cpp)
