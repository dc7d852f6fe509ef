// A quadric cut to a slab ylo < y < yhi, with the slab's two caps (POV-Ray's cylinder and cone) or
// without them (`open`): the model's QuadricDesc with a slab. The same solid as intersection
// { quadric, plane, plane } (or the quadric clipped_by the slab), but as one leaf: one ray
// transform instead of three, no CSG bookkeeping, and finite bounds where the quadric's
// cross-sections are ellipses centred on the y axis, A x² + C z² + (B y² + H y + J) with A, C > 0
// (a cylinder's and a cone's), so the BVH holds it; other quadrics are bounded by the slab.
#pragma once

#include <optional>

#include "core/shapes/quadric.h"

namespace zs {

class SlabQuadric : public Quadric {
  public:
    // The cut piece's bounds; nullopt when its cross-sections are not ellipses around y.
    static std::optional<Bounds3> PieceBounds(const std::array<double, 10> &coef, double ylo,
                                              double yhi);
    // The slab itself, infinite across y, a little wider than [ylo, yhi].
    static Bounds3 SlabBounds(double ylo, double yhi);

    SlabQuadric(const Transform &renderFromObject, const Material *material,
                const RootSolver *solver, const std::array<double, 10> &coef, double ylo,
                double yhi, bool open, const Bounds3 &pieceBounds);

  protected:
    // Not Quadric's (the side alone): ObjectShape's, the nearest of ObjAllIntersections.
    std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const override {
        return ObjectShape::ObjIntersect(r, tMin, tMax);
    }
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    double ObjError(const Point3 &p) const override;

  private:
    // Crossings in (tMin, tMax), ascending: the quadric's inside the slab, then (closed) the caps'
    // inside the quadric. At most 4.
    int Crossings4(const Ray &r, double tMin, double tMax, double t[4]) const;
    // Which piece a surface point lies on: -1 the bottom cap, +1 the top cap, 0 the quadric.
    int Piece(const Point3 &p) const;
    double ylo_, yhi_;
    bool open_;
};

}  // namespace zs
