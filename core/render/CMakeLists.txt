target_sources(zeroset_image PRIVATE image_io.cpp)
