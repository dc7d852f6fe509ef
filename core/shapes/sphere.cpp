#include "core/shapes/sphere.h"

#include <algorithm>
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

void Sphere::ObjUv(const Point3 &pObj, const Point3 &, double *u, double *v) const {
    Vec3 d = pObj - center_;
    const double len = Length(d);
    *u = *v = 0;
    if (!(len > 0)) return;
    d = d / len;
    *v = 0.5 + std::asin(std::clamp(d.y, -1.0, 1.0)) / kPi;
    // At the poles any longitude does: 0, as POV-Ray's 1e-10 there.
    if (const double xz = d.x * d.x + d.z * d.z; xz > 1e-10) {
        double theta =
            d.z == 0 ? (d.x > 0 ? 0 : kPi) : std::acos(std::clamp(d.x / std::sqrt(xz), -1.0, 1.0));
        if (d.z < 0) theta = 2 * kPi - theta;
        *u = theta / (2 * kPi);
    }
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
