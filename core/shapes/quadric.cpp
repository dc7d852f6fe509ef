#include "core/shapes/quadric.h"

#include <cmath>

#include "core/shapes/ray_condition.h"

namespace zs {

namespace {

// Inverse of a symmetric 3x3 matrix by cofactors; false if (nearly) singular.
bool InvertSym3(const double m[3][3], double inv[3][3], double *det) {
    double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1];
    double c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2];
    double c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
    *det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
    double scale = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) scale = std::max(scale, std::abs(m[i][j]));
    if (!(std::abs(*det) > 1e-12 * scale * scale * scale)) return false;
    double id = 1 / *det;
    inv[0][0] = c00 * id;
    inv[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) * id;
    inv[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) * id;
    inv[1][0] = c01 * id;
    inv[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) * id;
    inv[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) * id;
    inv[2][0] = c02 * id;
    inv[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) * id;
    inv[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) * id;
    return true;
}

}  // namespace

Quadric::Quadric(const Transform &renderFromObject, const Material *material,
                 const RootSolver *solver, const std::array<double, 10> &coef)
    : ObjectShape(renderFromObject, material, solver), c_(coef) {
    const auto &[A, B, C, D, E, F, G, H, I, J] = c_;
    double q[3][3] = {{A, D / 2, E / 2}, {D / 2, B, F / 2}, {E / 2, F / 2, C}};
    double inv[3][3], det;
    if (!InvertSym3(q, inv, &det)) return;
    // ∇F = 2 Q p + (G, H, I) = 0 at the centre.
    Vec3 lin(G, H, I);
    for (int i = 0; i < 3; ++i)
        center_[i] = -0.5 * (inv[i][0] * lin.x + inv[i][1] * lin.y + inv[i][2] * lin.z);
    // Positive definite (Sylvester's criterion) and F(centre) < 0: a solid ellipsoid
    // (x-c)ᵀQ(x-c) <= -F(c), whose half-extent along axis i is sqrt(-F(c) (Q⁻¹)ᵢᵢ).
    bool posDef = A > 0 && A * B - D * D / 4 > 0 && det > 0;
    double fc = this->F(center_);
    if (posDef && fc < 0) {
        Vec3 e;
        for (int i = 0; i < 3; ++i) e[i] = std::sqrt(-fc * inv[i][i]) * (1 + 1e-9);
        bounds_ = Bounds3(center_ - e, center_ + e);
    }
}

double Quadric::QuadPart(const Vec3 &v) const {
    return c_[0] * v.x * v.x + c_[1] * v.y * v.y + c_[2] * v.z * v.z + c_[3] * v.x * v.y +
           c_[4] * v.x * v.z + c_[5] * v.y * v.z;
}

double Quadric::F(const Point3 &p) const {
    return QuadPart(p) + c_[6] * p.x + c_[7] * p.y + c_[8] * p.z + c_[9];
}

Normal3 Quadric::ObjGradient(const Point3 &p) const {
    return {2 * c_[0] * p.x + c_[3] * p.y + c_[4] * p.z + c_[6],
            2 * c_[1] * p.y + c_[3] * p.x + c_[5] * p.z + c_[7],
            2 * c_[2] * p.z + c_[4] * p.x + c_[5] * p.y + c_[8]};
}

// F(o + s d) = Q(d) s² + (∇F(o)·d) s + F(o), solved in the stable form q = -(b + sign(b)√disc)/2,
// s₁ = q/a, s₂ = c/q: b and sign(b)√disc are added with equal signs, so neither root loses digits
// to cancellation. a ≈ 0 (a ray along a cylinder's axis, a paraboloid's axis) leaves s₁ huge or
// infinite and s₂ = -c/b correct, so no special linear branch is needed; a = b = 0 has no crossing.
int Quadric::Crossings(const Ray &r, double tMin, double tMax, double t[2]) const {
    RaySegment seg;
    if (!ConditionRay(r, bounds_, center_, tMin, tMax, &seg)) return 0;
    Point3 o = r(seg.shift);
    double a = QuadPart(r.d);
    double b = Dot(Quadric::ObjGradient(o), r.d);  // not a subclass's piecewise normal
    double c = F(o);
    double disc = DifferenceOfProducts(b, b, 4 * a, c);
    if (disc < 0 || !std::isfinite(disc)) return 0;
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double s[2];
    int n = 0;
    if (a != 0) s[n++] = q / a;
    if (q != 0) s[n++] = c / q;
    if (n == 2 && s[0] > s[1]) std::swap(s[0], s[1]);
    int m = 0;
    for (int i = 0; i < n; ++i) {
        double ti = seg.shift + s[i];
        if (std::isfinite(ti) && ti > tMin && ti < tMax && ti >= seg.lo && ti <= seg.hi)
            t[m++] = ti;
    }
    return m;
}

std::optional<double> Quadric::ObjIntersect(const Ray &r, double tMin, double tMax) const {
    double t[2];
    if (Crossings(r, tMin, tMax, t) == 0) return std::nullopt;
    return t[0];
}

int Quadric::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                 int maxCount) const {
    double t[2];
    int n = std::min(Crossings(r, tMin, tMax, t), maxCount);
    for (int i = 0; i < n; ++i) ts[i] = t[i];
    return n;
}

double Quadric::ObjError(const Point3 &p) const {
    Vec3 ap = Abs(p);
    double absSum = std::abs(c_[0]) * ap.x * ap.x + std::abs(c_[1]) * ap.y * ap.y +
                    std::abs(c_[2]) * ap.z * ap.z + std::abs(c_[3]) * ap.x * ap.y +
                    std::abs(c_[4]) * ap.x * ap.z + std::abs(c_[5]) * ap.y * ap.z +
                    std::abs(c_[6]) * ap.x + std::abs(c_[7]) * ap.y + std::abs(c_[8]) * ap.z +
                    std::abs(c_[9]);
    return ResidualError(std::abs(F(p)), Gamma(6) * absSum, Length(Quadric::ObjGradient(p)), p);
}

}  // namespace zs
