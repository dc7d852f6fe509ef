target_sources(zeroset_core PRIVATE expr.cpp)
