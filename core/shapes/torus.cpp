#include "core/shapes/torus.h"

#include <cmath>

#include "core/mutation.h"
#include "core/shapes/ray_condition.h"
#include "core/solvers/root_solver.h"

namespace zs {

Torus::Torus(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
             double major, double minor, Sheets sheets)
    : ObjectShape(renderFromObject, material, solver),
      major_(major),
      minor_(minor),
      sheets_(minor > major ? sheets : Sheets::Both) {}

Bounds3 Torus::ObjBounds() const {
    double rr = major_ + minor_;
    if (IsSpindle() && sheets_ == Sheets::Inner) {
        // The lemon: ρ <= r − R, |y| <= √(r² − R²).
        double h = std::sqrt(minor_ * minor_ - major_ * major_);
        double w = minor_ - major_;
        return Bounds3({-w, -h, -w}, {w, h, w});
    }
    return Bounds3({-rr, -minor_, -rr}, {rr, minor_, rr});
}

double Torus::FOuter(const Point3 &p) const {
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    return Sqr(rho - major_) + p.y * p.y - minor_ * minor_;
}

double Torus::FInner(const Point3 &p) const {
    double rho = std::sqrt(p.x * p.x + p.z * p.z);
    return Sqr(rho + major_) + p.y * p.y - minor_ * minor_;
}

double Torus::FFull(const Point3 &p) const {
    double R2 = major_ * major_, r2 = minor_ * minor_;
    return Sqr(Dot(p, p) - R2 - r2) + 4 * R2 * (p.y * p.y - r2);
}

bool Torus::Keep(const Point3 &p) const {
    if (sheets_ == Sheets::Both) return true;
    // The root lies on the factor nearer zero; both factors have gradient length 2·distance, so
    // their magnitudes compare like distances to the two sheets.
    bool outer = std::abs(FOuter(p)) <= std::abs(FInner(p));
    return (sheets_ == Sheets::Outer) == outer;
}

bool Torus::ObjInside(const Point3 &p) const {
    switch (sheets_) {
        case Sheets::Outer:
            return FOuter(p) < 0;
        case Sheets::Inner:
            return FInner(p) < 0;
        case Sheets::Both:
            break;
    }
    return FFull(p) < 0;
}

void Torus::ObjUv(const Point3 &p, const Point3 &, double *u, double *v) const {
    *u = 1 - (std::atan2(p.z, p.x) + kPi) / (2 * kPi);
    *v = (std::atan2(p.y, std::sqrt(p.x * p.x + p.z * p.z) - major_) + kPi) / (2 * kPi);
}

Normal3 Torus::ObjGradient(const Point3 &p) const {
    // ∇F = 4(|p|² − R² − r²) p + 8R² y ŷ. On the lemon ∇F = f_out ∇f_in with f_out < 0, so it
    // points into the lemon: right for Both (the lemon is a hole there), reversed for Inner.
    double k = Dot(p, p) - major_ * major_ - minor_ * minor_;
    Normal3 g = p * (4 * k);
    g.y += 8 * major_ * major_ * p.y;
    return sheets_ == Sheets::Inner ? -g : g;
}

// The quartic in s along r(shift + s), from |p|² = a s² + b s + c:
// F = (a s² + b s + k)² + 4R²((oy + s dy)² − r²), k = c − R² − r².
bool Torus::Quartic(const Ray &r, double tMin, double tMax, RaySegment *segOut,
                    Polynomial *out) const {
    RaySegment &seg = *segOut;
    if (!ConditionRay(r, ObjBounds(), {0, 0, 0}, tMin, tMax, &seg)) return false;
    Point3 o = r(seg.shift);
    const Vec3 &d = r.d;
    double R2 = major_ * major_, r2 = minor_ * minor_;
    double a = Dot(d, d), b = 2 * Dot(o, d), k = Dot(o, o) - R2 - r2;
    Polynomial p;
    p.SetDegree(4);
    p[4] = a * a;
    p[3] = 2 * a * b;
    p[2] = b * b + 2 * a * k + 4 * R2 * d.y * d.y;
    p[1] = 2 * b * k + 8 * R2 * o.y * d.y;
    p[0] = k * k + 4 * R2 * (o.y * o.y - r2);
    *out = p;
    return true;
}

int Torus::Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const {
    RaySegment seg;
    Polynomial p;
    if (!Quartic(r, tMin, tMax, &seg, &p)) return 0;
    double all[kMaxDegree + 1];
    int n = SolveSegment(*Solver(), p, seg, tMin, all, kMaxDegree + 1, TTolerance(r));
    int m = 0;
    for (int i = 0; i < n && m < maxCount; ++i)
        if (Keep(r(all[i]))) ts[m++] = all[i];
    return m;
}

std::optional<double> Torus::ObjIntersect(const Ray &r, double tMin, double tMax) const {
    if (ZS_MUTANT("torus-sheet")) {
        double ts[4];
        const int n = Roots(r, tMin, tMax, ts, 4);
        if (n == 0) return std::nullopt;
        return n == 4 ? ts[2] : ts[0];
    }
    if (sheets_ == Sheets::Both) {
        // Every root counts: let the solver stop at the first.
        RaySegment seg;
        Polynomial p;
        if (!Quartic(r, tMin, tMax, &seg, &p)) return std::nullopt;
        return SolveSegmentFirst(*Solver(), p, seg, tMin, TTolerance(r));
    }
    double ts[4];
    if (Roots(r, tMin, tMax, ts, 4) == 0) return std::nullopt;
    return ts[0];
}

int Torus::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                               int maxCount) const {
    return Roots(r, tMin, tMax, ts, maxCount);
}

double Torus::ObjError(const Point3 &p) const {
    double f, grad, err;
    double pp = Dot(p, p), R2 = major_ * major_, r2 = minor_ * minor_;
    if (sheets_ == Sheets::Both) {
        f = FFull(p);
        grad = Length(ObjGradient(p));
        err = Gamma(10) * (Sqr(pp + R2 + r2) + 4 * R2 * (p.y * p.y + r2));
    } else {
        // The sheet's own factor: its gradient does not vanish where the other sheet is near.
        double rho = std::sqrt(p.x * p.x + p.z * p.z);
        double s = sheets_ == Sheets::Outer ? -major_ : major_;
        f = Sqr(rho + s) + p.y * p.y - r2;
        grad = 2 * std::sqrt(Sqr(rho + s) + p.y * p.y);
        err = Gamma(8) * (Sqr(rho + std::abs(s)) + p.y * p.y + r2);
    }
    return ResidualError(std::abs(f), err, grad, p);
}

}  // namespace zs
