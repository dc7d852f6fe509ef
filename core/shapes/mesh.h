// Triangle mesh. POV-Ray: `mesh { triangle {...} smooth_triangle {...} }`, `mesh2 { ... }`.
//   data      MeshData  vertices, triangles (face normal (b - a) x (c - a) points outwards), and
//                       optionally one normal per vertex (smooth shading) and texture coordinates
//                       per corner (interpolated at the hit: SurfaceInteraction::u, v)
//   transform           applied once at build time: the mesh is stored in render space, so rays are
//                       not transformed; a mirroring transform swaps the winding so the face normal
//                       stays outward
// Method: a flattened BVH over the triangles (core/math/bvh.h: binned SAH, 12 bins on each axis,
// leaves of at most 4 triangles), stored as 32-byte nodes with outward-rounded float boxes, and
// traversed near child first; the watertight ray-triangle test of Woop, Benthin & Wald (JCGT
// 2013) with exact signs of the edge functions and a fixed tie rule (symbolic perturbation of the
// ray's crossing point), so a ray through a shared edge or vertex crosses exactly one of the
// triangles around it.
// Inside(p): odd number of crossings along +z from p (POV-Ray's rule for meshes in CSG, with its
// default inside_vector <0,0,1>); meaningful for closed meshes only; a point on the surface may go
// either way.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/model/mesh_desc.h"
#include "core/shapes/shape.h"

namespace zs {

class Mesh : public Shape {
  public:
    Mesh(const Transform &renderFromObject, const Material *material,
         std::shared_ptr<const MeshData> data);

    Bounds3 Bounds() const override;
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override;
    bool Occluded(const Ray &r, double tMin, double tMax) const override;
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override;
    bool Inside(const Point3 &p) const override;
    // The winding decides the face normal, and a file may wind some triangles the other way.
    bool NormalFollowsInside() const override { return false; }
    SurfaceInteraction Surface(const Ray &r, double t) const override;

    int TriangleCount() const { return static_cast<int>(tris_.size()); }
    int NodeCount() const { return static_cast<int>(nodes_.size()); }
    // Bytes held by the render-space arrays (vertices, normals, triangles, BVH nodes).
    size_t MemoryBytes() const;

    // 32 bytes: a float box rounded outwards; a leaf holds count > 0 triangles from `offset`, an
    // interior node's first child follows it and its second child is at `offset`.
    struct Node {
        float lo[3], hi[3];
        uint32_t offset;
        uint16_t count;
        uint8_t axis;
        uint8_t pad;
    };

  private:
    struct Tri {
        uint32_t v[3];
    };
    class RayTest;  // per-ray precomputation of the watertight test

    // Visits the triangles whose boxes the ray meets in (tMin, tMax), near first. `f(triIndex,
    // tHit)` is called for each crossing; it returns the new tMax (tMax to keep searching all, a
    // negative value to stop).
    template <typename F>
    void Traverse(const Ray &r, double tMin, double tMax, F &&f) const;
    // The triangle hit at r(t) (the one whose crossing is nearest t), or -1.
    int FindTriangle(const Ray &r, double t) const;

    const Material *material_;
    bool mirrored_ = false;   // the transform mirrors: every triangle's winding was swapped
    std::vector<Point3> p_;   // render space
    std::vector<Normal3> n_;  // render space, unit, or empty
    std::vector<Tri> tris_;   // in BVH leaf order
    std::vector<std::array<float, 6>> uvs_;  // MeshData::uvs in tris_'s order, or empty
    std::vector<Node> nodes_;
};

}  // namespace zs
