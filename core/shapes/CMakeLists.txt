target_sources(zeroset_core PRIVATE
    shape.cpp
    ray_condition.cpp
    sphere.cpp
    plane.cpp
    box.cpp
    quadric.cpp
    torus.cpp
    poly_surface.cpp
    csg.cpp
    isosurface.cpp
    ratioquadric.cpp
    superquadric.cpp
    blob.cpp
)
