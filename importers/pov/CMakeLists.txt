target_sources(zeroset_importers PRIVATE sdl_lexer.cpp sdl_stream.cpp sdl_expr.cpp sdl_scene.cpp
               sdl_function.cpp)
