target_sources(zeroset_build PRIVATE build.cpp superquadric_build.cpp)
