#include "core/shapes/plane.h"

#include <cmath>

namespace zs {

std::optional<double> Plane::ObjIntersect(const Ray &r, double tMin, double tMax) const {
    double nd = Dot(normal_, r.d);
    if (nd == 0) return std::nullopt;  // parallel: no crossing (a ray in the plane is not a hit)
    double t = (distance_ - Dot(normal_, r.o)) / nd;
    if (t > tMin && t < tMax) return t;
    return std::nullopt;
}

int Plane::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                               int maxCount) const {
    std::optional<double> t = ObjIntersect(r, tMin, tMax);
    if (!t || maxCount < 1) return 0;
    ts[0] = *t;
    return 1;
}

double Plane::ObjError(const Point3 &p) const {
    double len = Length(normal_);
    double residual = std::abs(Dot(normal_, p) - distance_) / len;
    double ulps = Gamma(6) * (MaxComponent(Abs(p)) + std::abs(distance_) / len);
    return 2 * residual + ulps;
}

}  // namespace zs
