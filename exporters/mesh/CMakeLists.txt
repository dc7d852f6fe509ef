# zeroset_mesher: `zeroset mesh`. CGAL (header-only) is private to implicit_mesher.cpp, the one
# file that includes it; Assimp writes the files.
# pkg_check_modules(MPFR) at the top level caches MPFR_LIBRARIES = "mpfr;gmp", which CGAL's
# FindMPFR takes for a single path and fails on; in this folder's scope, give it the library.
set(MPFR_LIBRARIES ${pkgcfg_lib_MPFR_mpfr})
find_package(CGAL CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
target_sources(zeroset_mesher PRIVATE implicit_mesher.cpp mesh_writer.cpp)
target_link_libraries(zeroset_mesher PRIVATE CGAL::CGAL assimp::assimp)
