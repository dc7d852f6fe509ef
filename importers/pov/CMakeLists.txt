target_sources(zeroset_importers PRIVATE sdl_lexer.cpp)
