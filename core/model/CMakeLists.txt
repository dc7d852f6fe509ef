target_sources(zeroset_model PRIVATE material.cpp scene.cpp limits.cpp blob_desc.cpp animate.cpp superquadric_expr.cpp)
