// Scene-model kind of triangle meshes, held in ShapeDesc (scene.h). Plain data; the render shape
// is core/shapes/mesh.h.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/math/vecmath.h"

namespace zs {

// A triangle mesh: vertices, triangles as vertex indices (counter-clockwise seen from outside
// in POV-Ray's left-handed space: the face normal is (b - a) x (c - a)), and optionally one
// normal per vertex for smooth shading (POV-Ray's smooth_triangle / mesh2 normal_vectors).
// The arrays are shared, so copying a desc (CSG, animation, WithSolver) never copies a million
// triangles.
// Texture coordinates are per triangle corner (u0 v0 u1 v1 u2 v2), so a seam needs no split
// vertices: POV-Ray's mesh2 uv_vectors with uv_indices, a file's per-vertex coordinates.
struct MeshData {
    std::vector<Point3> vertices;
    std::vector<Normal3> normals;  // empty, or one per vertex
    std::vector<std::array<int, 3>> triangles;
    std::vector<std::array<float, 6>> uvs;  // empty, or one per triangle
};

struct MeshDesc {
    std::shared_ptr<const MeshData> data;  // never null after import
    std::string file;  // the PLY/OBJ/STL file it was read from, if any (kept for exports)
};

}  // namespace zs
