target_sources(zeroset_math PRIVATE bvh.cpp stats.cpp transform.cpp)
