// Triangle meshes of a scene's surfaces: `zeroset mesh`. Each top-level object is built in world
// space (core/build/build.h) and polygonised by CGAL's Delaunay refinement (Mesh_3 with an
// implicit domain; Boissonnat & Oudot 2005, "Provably good sampling and meshing of surfaces"),
// whose only question about the object is its sign: Shape::Inside(p). So every kind meshes the
// same way — implicit surfaces, CSG, blobs, isosurfaces, triangle meshes.
//
// Why Delaunay refinement and not marching cubes: every vertex is a point where Inside changes,
// found by bisection to `vertexTolerance` (1e-10 of the domain, or the coordinates' precision),
// not a linear interpolation on a grid; the output is a closed manifold whose topology matches a
// smooth surface once facets are small against its local feature size, and facets shrink where
// the surface curves (facet distance) instead of everywhere.
//
// What it cannot promise: sharp creases (CSG edges, the faces of --box) are sampled, not
// followed, so a crease is cut by small facets; a surface component smaller than a cell of the
// seed grid (resolution cells across, clamped to 8..64) may be missed; an object without volume
// (an open mesh, a disc) has no inside and meshes to nothing. A clip (clipped_by, bounded_by,
// --box) is capped: the mesh bounds the clipped solid, where POV-Ray draws the cut surface open.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/math/vecmath.h"
#include "core/model/mesh_desc.h"
#include "core/model/scene.h"

namespace zs {

inline constexpr int kMinMeshResolution = 4;
inline constexpr int kMaxMeshResolution = 1024;

struct MesherOptions {
    // Facet size = (domain box diagonal) / resolution; facet distance = size / 10; facet angle
    // 30°. The domain box is the object's world bounds, clipped by `box`, with a 2% margin.
    int resolution = 64;
    int object = -1;             // index into SceneDesc::objects; -1: all, concatenated
    std::optional<Bounds3> box;  // clips every object (required for unbounded ones)
    // Cap on CGAL's vertices over the whole run (surface and the few interior ones); reaching it
    // is an error, so the run stays bounded in time and memory: the default is some 1.5 GB and a
    // minute or two (the cost per vertex: docs/bench.md, "Measurements cited by the code").
    std::size_t maxVertices = 500'000;
};

struct MeshStats {
    std::size_t vertices = 0, triangles = 0;
    int objects = 0;     // objects meshed
    double seconds = 0;  // wall time of the meshing (build included)
    // Every vertex lies within this distance of a point where Inside changes (bisection bound);
    // the largest over the objects.
    double vertexTolerance = 0;
    // Largest distance, along the facet normal, from a facet's centroid to the surface, over a
    // sample of at most 20000 facets per object: the chordal error, which facet distance bounds.
    double maxCentroidDistance = 0;
};

struct MeshResult {
    // Vertices and triangles in world (scene) coordinates; each triangle counter-clockwise seen
    // from outside: (b - a) x (c - a) points out, the convention of MeshData.
    MeshData mesh;
    MeshStats stats;
    std::vector<std::string> warnings;  // "file:line:col: warning: ..." (objects left empty)
};

// Meshes options.object, or every object. Throws std::invalid_argument for a resolution outside
// [kMinMeshResolution, kMaxMeshResolution] or an object index out of range, and SceneError at
// the object's location for an unbounded object without --box, an object outside the box, the
// vertex cap reached, or (when one object was asked for) an object whose surface is not found.
MeshResult MeshObjects(const SceneDesc &scene, const MesherOptions &options);

}  // namespace zs
