target_sources(zeroset_core PRIVATE
    shape.cpp
)
