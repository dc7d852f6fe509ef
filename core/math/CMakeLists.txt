target_sources(zeroset_core PRIVATE stats.cpp transform.cpp)
