target_sources(zeroset_model PRIVATE scene.cpp limits.cpp blob_desc.cpp animate.cpp superquadric_expr.cpp)
