target_sources(zeroset_core PRIVATE polynomial.cpp)
