target_sources(zeroset_importers PRIVATE sdl_lexer.cpp sdl_stream.cpp sdl_expr.cpp sdl_texture.cpp
               sdl_object.cpp sdl_parser.cpp sdl_function.cpp)
