target_sources(zeroset_math PRIVATE stats.cpp transform.cpp)
