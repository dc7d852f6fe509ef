// Ratioquadrics (A. Blanc, C. Schlick, "Ratioquadrics: an alternative model for superquadrics",
// The Visual Computer 12, 1996): superquadrics with |u|^(1/ε) replaced by the pseudo-power
// g_p(u) = u / (p + (1 − p)u) of squared coordinates, so that along a ray every term is a ratio of
// polynomials and the intersection is a polynomial root problem for the selectable solvers.
//  - Ellipsoid: F = g_q(g_p(x²/a²) + g_p(y²/b²)) + g_r(z²/c²) − 1 with p = P(e), r = P(n),
//    q = r/p (g_q∘g_p = g_qp, so the x–z section has the exponent n), P(ε) = 1/(2^ε − 1).
//    Clearing the positive denominators gives degree 2+2 (the inner sum) → 4, plus 2: degree 6.
//  - Toroid: ring S = K²(g_p(x²/K²) + g_p(z²/K²)) (K = R + r) in the x–z plane, tube
//    g_r(w) + g_r(y²/r²) = 1 with w = (√S − R)²/r². Solving for w = W(y) (W = g_{1/r}(1 − g_r(v)),
//    degree 2/2) and squaring away √S as for the torus: (S − R² − r²W)² = 4R²r²W, which after
//    clearing denominators (S: 4/4, W: 2/2) has degree 2·(4 + 2) = 12.
#pragma once

#include "core/model/superquadric_desc.h"
#include "core/poly/polynomial.h"
#include "core/shapes/shape.h"

namespace zs {

class Ratioquadric : public ObjectShape {
  public:
    Ratioquadric(const Transform &renderFromObject, const Material *material,
                 const RootSolver *solver, const RatioquadricDesc &d);

    // The region function (negative inside) and the ray polynomial, exposed for tests.
    double F(const Point3 &p) const;
    // The polynomial in s along o + s d whose sign is F's (within the box); false if degenerate.
    Polynomial RayPolynomial(const Point3 &o, const Vec3 &d) const;

  protected:
    Bounds3 ObjBounds() const override { return box_; }
    std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    double ObjError(const Point3 &p) const override;

  private:
    // Newton steps on F along r from t, at most maxStep in all (see Roots()).
    double Polish(const Ray &r, double t, double maxStep) const;
    int Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const;
    RatioquadricDesc d_;
    double pe_, pn_;
    Bounds3 box_;
};

}  // namespace zs
