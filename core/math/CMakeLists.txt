target_sources(zeroset_math PRIVATE format.cpp stats.cpp transform.cpp)
