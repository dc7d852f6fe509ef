#include "core/shapes/sphere.h"

#include <cmath>

#include "core/mutation.h"

namespace zs {

Bounds3 Sphere::ObjBounds() const {
    Vec3 e(radius_, radius_, radius_);
    return Bounds3(center_ - e, center_ + e);
}

// pbrt-v4's robust quadratic (Pharr et al., "Physically Based Rendering", 4th ed., §6.8.1), from
// the ray point nearest the centre so that |o'| ~ radius whatever the camera distance.
bool Sphere::Crossings(const Ray &r, double *t0, double *t1) const {
    double a = Dot(r.d, r.d);
    if (!(a > 0)) return false;
    Vec3 oc = r.o - center_;
    double shift = -Dot(oc, r.d) / a;
    Vec3 v = oc + r.d * shift;
    double len = Length(v);
    double disc = 4 * a * (radius_ - len) * (radius_ + len);
    if (disc < 0 || std::isnan(disc)) return false;
    double b = 2 * Dot(v, r.d);
    double c = (len - radius_) * (len + radius_);
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double s0 = q / a;
    double s1 = q != 0 ? c / q : -s0;
    if (s0 > s1) std::swap(s0, s1);
    *t0 = shift + s0;
    *t1 = shift + s1;
    return true;
}

int Sphere::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                int maxCount) const {
    double t[2];
    if (!Crossings(r, &t[0], &t[1])) return 0;
    return KeepInRange(t, 2, tMin, tMax, ts, maxCount);
}

bool Sphere::ObjInside(const Point3 &p) const {
    return LengthSquared(p - center_) < radius_ * radius_;
}

Normal3 Sphere::ObjGradient(const Point3 &p) const {
    Normal3 g = (p - center_) * 2.0;
    if (ZS_MUTANT("normal-flip")) g = -g;
    if (ZS_MUTANT("normal-tilt")) {
        // Turned about the object's z axis: 180 degrees mirrors x and y.
        const double a = Radians(ZS_MUTANT_AMOUNT()), c = std::cos(a), s = std::sin(a);
        g = Normal3{c * g.x - s * g.y, s * g.x + c * g.y, g.z};
    }
    return g;
}

double Sphere::ObjError(const Point3 &p) const {
    double d = Length(p - center_);
    double ulps = Gamma(6) * (MaxComponent(Abs(p)) + MaxComponent(Abs(center_)) + radius_);
    return 2 * std::abs(d - radius_) + ulps;
}

}  // namespace zs
