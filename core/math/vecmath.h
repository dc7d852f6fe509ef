// Small double-precision vector algebra: vectors, points and normals share one type, Vec3, because
// the distinction pbrt draws with separate types buys little for implicit surfaces, whose normals
// are gradients and are transformed explicitly (Transform::ApplyNormal).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace zs {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kMachineEpsilon = std::numeric_limits<double>::epsilon() * 0.5;

// Higham's gamma_n bound on n rounded operations (pbrt's gamma()).
constexpr double Gamma(int n) { return (n * kMachineEpsilon) / (1 - n * kMachineEpsilon); }

inline double Radians(double deg) { return deg * (kPi / 180.0); }
inline double Degrees(double rad) { return rad * (180.0 / kPi); }
// a * b + c. std::fma is a libm call unless the target has FMA (-march=native), several times
// slower than Horner's multiply-add; without FMA the plain form rounds twice, as the Horner error
// bounds assume.
inline double MulAdd(double a, double b, double c) {
#ifdef __FMA__
    return std::fma(a, b, c);
#else
    return a * b + c;
#endif
}
inline double Sqr(double x) { return x * x; }
inline double SafeSqrt(double x) { return std::sqrt(std::max(0.0, x)); }

// a*b - c*d with one rounding error (Kahan's algorithm with FMA).
inline double DifferenceOfProducts(double a, double b, double c, double d) {
    double cd = c * d;
    double err = std::fma(-c, d, cd);
    double dop = std::fma(a, b, -cd);
    return dop + err;
}

struct Vec3 {
    double x = 0, y = 0, z = 0;

    constexpr Vec3() = default;
    constexpr Vec3(double x, double y, double z) : x(x), y(y), z(z) {}

    // Component i (0, 1, 2): a load at an offset from a table of the members, no branches.
    inline double operator[](int i) const;
    inline double &operator[](int i);

    Vec3 operator+(const Vec3 &v) const { return {x + v.x, y + v.y, z + v.z}; }
    Vec3 operator-(const Vec3 &v) const { return {x - v.x, y - v.y, z - v.z}; }
    Vec3 operator-() const { return {-x, -y, -z}; }
    Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
    Vec3 operator/(double s) const { return {x / s, y / s, z / s}; }
    Vec3 &operator+=(const Vec3 &v) {
        x += v.x;
        y += v.y;
        z += v.z;
        return *this;
    }
    Vec3 &operator-=(const Vec3 &v) {
        x -= v.x;
        y -= v.y;
        z -= v.z;
        return *this;
    }
    Vec3 &operator*=(double s) {
        x *= s;
        y *= s;
        z *= s;
        return *this;
    }
    bool operator==(const Vec3 &v) const = default;
};

inline constexpr double Vec3::*kVec3Axes[3] = {&Vec3::x, &Vec3::y, &Vec3::z};
double Vec3::operator[](int i) const { return this->*kVec3Axes[i]; }
double &Vec3::operator[](int i) { return this->*kVec3Axes[i]; }

using Point3 = Vec3;
using Normal3 = Vec3;

inline Vec3 operator*(double s, const Vec3 &v) { return v * s; }
inline Vec3 Mul(const Vec3 &a, const Vec3 &b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
inline double Dot(const Vec3 &a, const Vec3 &b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double AbsDot(const Vec3 &a, const Vec3 &b) { return std::abs(Dot(a, b)); }
inline Vec3 Cross(const Vec3 &a, const Vec3 &b) {
    return {DifferenceOfProducts(a.y, b.z, a.z, b.y), DifferenceOfProducts(a.z, b.x, a.x, b.z),
            DifferenceOfProducts(a.x, b.y, a.y, b.x)};
}
inline double LengthSquared(const Vec3 &v) { return Dot(v, v); }
inline double Length(const Vec3 &v) { return std::sqrt(Dot(v, v)); }
inline Vec3 Normalize(const Vec3 &v) { return v / Length(v); }
inline Vec3 Abs(const Vec3 &v) { return {std::abs(v.x), std::abs(v.y), std::abs(v.z)}; }
inline Vec3 Min(const Vec3 &a, const Vec3 &b) {
    return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
inline Vec3 Max(const Vec3 &a, const Vec3 &b) {
    return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}
inline double MaxComponent(const Vec3 &v) { return std::max(v.x, std::max(v.y, v.z)); }
inline double Distance(const Point3 &a, const Point3 &b) { return Length(a - b); }
inline bool IsFinite(const Vec3 &v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
// Flip n to lie in the hemisphere of v.
inline Normal3 FaceForward(const Normal3 &n, const Vec3 &v) { return Dot(n, v) < 0 ? -n : n; }

struct Ray {
    Point3 o;
    Vec3 d;  // not necessarily normalised: t is measured in units of |d|
    Point3 operator()(double t) const { return o + d * t; }
};

// A ray's origin and reciprocal direction, for slab tests.
struct RayReciprocal {
    Point3 o;
    Vec3 inv;
    explicit RayReciprocal(const Ray &r) : o(r.o), inv(1 / r.d.x, 1 / r.d.y, 1 / r.d.z) {}
};

// Axis-aligned box; the default is empty (min > max).
struct Bounds3 {
    Point3 pMin{kInf, kInf, kInf};
    Point3 pMax{-kInf, -kInf, -kInf};

    Bounds3() = default;
    Bounds3(const Point3 &a, const Point3 &b) : pMin(Min(a, b)), pMax(Max(a, b)) {}
    static Bounds3 Infinite() { return Bounds3({-kInf, -kInf, -kInf}, {kInf, kInf, kInf}); }

    bool IsEmpty() const { return pMin.x > pMax.x || pMin.y > pMax.y || pMin.z > pMax.z; }
    bool IsFinite() const { return zs::IsFinite(pMin) && zs::IsFinite(pMax); }
    Point3 Centroid() const { return (pMin + pMax) * 0.5; }
    Vec3 Diagonal() const { return pMax - pMin; }
    Point3 Corner(int i) const {
        return {(i & 1) ? pMax.x : pMin.x, (i & 2) ? pMax.y : pMin.y, (i & 4) ? pMax.z : pMin.z};
    }
    bool Inside(const Point3 &p) const {
        return p.x >= pMin.x && p.x <= pMax.x && p.y >= pMin.y && p.y <= pMax.y && p.z >= pMin.z &&
               p.z <= pMax.z;
    }
    // Slab test; on a hit narrows [*t0, *t1] to the part of the ray inside the box.
    bool IntersectP(const Ray &r, double *t0, double *t1) const;
    // The same test with the ray's reciprocal direction computed once (a BVH traversal tests many
    // boxes against one ray): the same products, so the same answers, without three divisions.
    bool IntersectP(const RayReciprocal &r, double *t0, double *t1) const {
        double lo = *t0, hi = *t1;
        // One slab (the axes written out: the compiler keeps everything in registers); false:
        // the ray misses the box.
        auto slab = [&](double mn, double mx, double o, double inv) {
            double tNear = (mn - o) * inv;
            double tFar = (mx - o) * inv;
            if (tNear > tFar) std::swap(tNear, tFar);
            tFar *= 1 + 2 * Gamma(3);            // conservative, as in pbrt
            if (!(tNear <= hi && lo <= tFar)) {  // also rejects NaN from 0 * inf
                // NaN: the ray is parallel to the slab and exactly on its plane: inside iff
                // within.
                return (std::isnan(tNear) || std::isnan(tFar)) && !(o < mn || o > mx);
            }
            lo = std::max(lo, tNear);
            hi = std::min(hi, tFar);
            return true;
        };
        if (!slab(pMin.x, pMax.x, r.o.x, r.inv.x) || !slab(pMin.y, pMax.y, r.o.y, r.inv.y) ||
            !slab(pMin.z, pMax.z, r.o.z, r.inv.z))
            return false;
        *t0 = lo;
        *t1 = hi;
        return true;
    }
};

inline bool Bounds3::IntersectP(const Ray &r, double *t0, double *t1) const {
    return IntersectP(RayReciprocal(r), t0, t1);
}

inline Bounds3 Union(const Bounds3 &b, const Point3 &p) {
    Bounds3 r;
    r.pMin = Min(b.pMin, p);
    r.pMax = Max(b.pMax, p);
    return r;
}
inline Bounds3 Union(const Bounds3 &a, const Bounds3 &b) {
    Bounds3 r;
    r.pMin = Min(a.pMin, b.pMin);
    r.pMax = Max(a.pMax, b.pMax);
    return r;
}
inline Bounds3 Intersect(const Bounds3 &a, const Bounds3 &b) {
    Bounds3 r;
    r.pMin = Max(a.pMin, b.pMin);
    r.pMax = Min(a.pMax, b.pMax);
    return r;
}

}  // namespace zs
