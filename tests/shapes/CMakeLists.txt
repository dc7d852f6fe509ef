target_sources(zeroset_tests PRIVATE primitives_test.cpp)
target_sources(zeroset_tests PRIVATE torus_test.cpp)
target_sources(zeroset_tests PRIVATE poly_surface_test.cpp)
target_sources(zeroset_tests PRIVATE csg_test.cpp)
