target_sources(zeroset_expr PRIVATE expr.cpp)
