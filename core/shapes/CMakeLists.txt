target_sources(zeroset_shapes PRIVATE
    shape.cpp
    ray_condition.cpp
    sphere.cpp
    plane.cpp
    box.cpp
    quadric.cpp
    slab_quadric.cpp
    torus.cpp
    poly_surface.cpp
    csg.cpp
    isosurface.cpp
    ratioquadric.cpp
    superellipsoid.cpp
    blob.cpp
    mesh.cpp
)
# The watertight triangle test needs unfused products (exactly negated edge functions).
set_source_files_properties(mesh.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
