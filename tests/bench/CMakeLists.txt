# Root solver benchmarks (Google Benchmark); `zeroset_bench --accuracy` also prints accuracy tables.
add_executable(zeroset_bench solver_bench.cpp)
target_link_libraries(zeroset_bench PRIVATE benchmark::benchmark zeroset_core)

# Parse time of POV-Ray sample scenes with their includes (the SDL importer).
add_executable(zeroset_parse_bench parse_bench.cpp)
target_link_libraries(zeroset_parse_bench PRIVATE benchmark::benchmark zeroset_importers)

# Triangle meshes: BVH build time, rays per second, bytes per triangle.
add_executable(zeroset_mesh_bench mesh_bench.cpp)
target_link_libraries(zeroset_mesh_bench PRIVATE benchmark::benchmark zeroset_core)
