target_sources(zeroset_build PRIVATE build.cpp slab_match.cpp superquadric_build.cpp)
