// Polynomial surface. POV-Ray: `poly { N, <...> }`, `cubic`, `quartic`, `polynomial { N,
// xyz(i,j,k): c }`.
//   poly    Poly3  the polynomial Σ c x^i y^j z^k, total degree 1..16 (kMaxPolyDegree)
//   bounds  Bounds3  default infinite: object-space box known to contain the part to draw (the
//           builder passes a bounded_by box here when there is one); infinite bounds search the ray
//           up to kUnboundedReach around the point nearest the origin
// Inside is F < 0. The ray polynomial comes from Poly3::AlongRay at the conditioned origin and goes
// to the object's root solver.
#pragma once

#include "core/poly/poly3.h"
#include "core/shapes/shape.h"

namespace zs {

class PolySurface : public ObjectShape {
  public:
    PolySurface(const Transform &renderFromObject, const Material *material,
                const RootSolver *solver, Poly3 poly, const Bounds3 &bounds = Bounds3::Infinite());

    const Poly3 &GetPoly() const { return poly_; }

  protected:
    Bounds3 ObjBounds() const override { return bounds_; }
    std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override { return poly_.Eval(p) < 0; }
    Normal3 ObjGradient(const Point3 &p) const override { return poly_.Gradient(p); }
    double ObjError(const Point3 &p) const override;

  private:
    Poly3 poly_;
    Bounds3 bounds_;
};

}  // namespace zs
