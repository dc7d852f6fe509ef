target_sources(zeroset_core PRIVATE scene.cpp limits.cpp)
target_sources(zeroset_core PRIVATE build.cpp slab_match.cpp)
target_sources(zeroset_core PRIVATE superquadric_build.cpp blob_desc.cpp animate.cpp)
