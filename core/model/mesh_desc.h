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
struct MeshData {
    std::vector<Point3> vertices;
    std::vector<Normal3> normals;  // empty, or one per vertex
    std::vector<std::array<int, 3>> triangles;
};

struct MeshDesc {
    std::shared_ptr<const MeshData> data;  // never null after import
    std::string file;  // the PLY/OBJ/STL file it was read from, if any (kept for exports)
};

}  // namespace zs
