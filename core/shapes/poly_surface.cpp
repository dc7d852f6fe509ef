#include "core/shapes/poly_surface.h"

#include <cmath>

#include "core/shapes/ray_condition.h"
#include "core/solvers/root_solver.h"

namespace zs {

PolySurface::PolySurface(const Transform &renderFromObject, const Material *material,
                         const RootSolver *solver, Poly3 poly, const Bounds3 &bounds)
    : ObjectShape(renderFromObject, material, solver), poly_(std::move(poly)), bounds_(bounds) {}

std::optional<double> PolySurface::ObjIntersect(const Ray &r, double tMin, double tMax) const {
    RaySegment seg;
    Point3 center = bounds_.IsFinite() ? bounds_.Centroid() : Point3{0, 0, 0};
    if (!ConditionRay(r, bounds_, center, tMin, tMax, &seg)) return std::nullopt;
    Polynomial p = poly_.AlongRay(r(seg.shift), r.d);
    return SolveSegmentFirst(*Solver(), p, seg, tMin, TTolerance(r));
}

int PolySurface::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                     int maxCount) const {
    RaySegment seg;
    Point3 center = bounds_.IsFinite() ? bounds_.Centroid() : Point3{0, 0, 0};
    if (!ConditionRay(r, bounds_, center, tMin, tMax, &seg)) return 0;
    Polynomial p = poly_.AlongRay(r(seg.shift), r.d);
    return SolveSegment(*Solver(), p, seg, tMin, ts, maxCount, TTolerance(r));
}

double PolySurface::ObjError(const Point3 &p) const {
    // Rounding error of evaluating Σ c x^i y^j z^k term by term: (degree + 2) ulps of Σ|terms|.
    Vec3 ap = Abs(p);
    double absSum = 0;
    for (const Monomial &m : poly_.Terms())
        absSum += std::abs(m.c) * std::pow(ap.x, m.i) * std::pow(ap.y, m.j) * std::pow(ap.z, m.k);
    double err = Gamma(poly_.Degree() + 3) * absSum;
    return ResidualError(std::abs(poly_.Eval(p)), err, Length(poly_.Gradient(p)), p);
}

}  // namespace zs
