target_sources(zeroset_core PRIVATE polynomial.cpp)
target_sources(zeroset_core PRIVATE poly3.cpp)
