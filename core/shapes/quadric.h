// General quadric. POV-Ray: `quadric { <A,B,C>, <D,E,F>, <G,H,I>, J }`.
//   coef  double[10]  A..J of A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J;
//                     default all zero (no surface)
// Inside is F < 0. Closed-form, cancellation-safe quadratic (no solver). Bounds are finite only for
// an ellipsoid (positive-definite quadratic part with a non-empty interior); cylinders, cones,
// paraboloids and hyperboloids are infinite and need bounded_by/clipped_by/CSG to be finite.
#pragma once

#include <array>

#include "core/shapes/shape.h"

namespace zs {

class Quadric : public ObjectShape {
  public:
    Quadric(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
            const std::array<double, 10> &coef);

    double F(const Point3 &p) const;

  protected:
    Bounds3 ObjBounds() const override { return bounds_; }
    std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override { return F(p) < 0; }
    Normal3 ObjGradient(const Point3 &p) const override;
    double ObjError(const Point3 &p) const override;

    // Real roots of F(r(t)) in (tMin, tMax) and the object bounds, ascending; returns how many
    // (0..2).
    int Crossings(const Ray &r, double tMin, double tMax, double t[2]) const;
    // A subclass that cuts the surface (SlabQuadric) gives the cut piece's bounds, which also
    // condition the ray.
    void SetObjBounds(const Bounds3 &b) { bounds_ = b; }
    const std::array<double, 10> &Coefficients() const { return c_; }

  private:
    double QuadPart(const Vec3 &v) const;  // A x² + ... + F yz
    std::array<double, 10> c_;
    Bounds3 bounds_ = Bounds3::Infinite();
    Point3 center_;  // centre of symmetry when it exists, else the origin
};

}  // namespace zs
