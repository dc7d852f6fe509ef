target_sources(zeroset PRIVATE main.cpp)
