target_sources(zeroset_poly PRIVATE polynomial.cpp)
target_sources(zeroset_poly PRIVATE poly3.cpp)
