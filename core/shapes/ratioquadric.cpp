#include "core/shapes/ratioquadric.h"

#include <cmath>

#include "core/math/interval.h"
#include "core/model/superquadric_expr.h"
#include "core/shapes/ray_condition.h"
#include "core/solvers/root_solver.h"

namespace zs {

namespace {

template <typename T>
T Gp(double p, const T &u) {
    return u / (T(p) + T(1 - p) * u);
}
double DGp(double p, double u) { return p / Sqr(p + (1 - p) * u); }

double SqrtOf(double v) { return std::sqrt(v); }
Interval SqrtOf(const Interval &v) { return Sqrt(v); }
double MaxOf(double a, double b) { return std::max(a, b); }
Interval MaxOf(const Interval &a, const Interval &b) { return Max(a, b); }

// The region function at a point (double) or with a rigorous enclosure of its rounding
// (Interval at a point: the width bounds the evaluation error, for ObjError).
template <typename T>
T RegionF(const RatioquadricDesc &d, double pe, double pn, const T &x, const T &y, const T &z) {
    if (d.kind == RatioquadricDesc::Kind::Ellipsoid) {
        T s = Gp(pe, Sqr(x / T(d.radii.x))) + Gp(pe, Sqr(y / T(d.radii.y)));
        T f = Gp(pn / pe, s) + Gp(pn, Sqr(z / T(d.radii.z))) - T(1);
        return MaxOf(f, s - T(1));
    }
    const double R = d.major, r = d.minor, K = R + r;
    T rho = T(K) * SqrtOf(Gp(pe, Sqr(x / T(K))) + Gp(pe, Sqr(z / T(K))));
    T w = Sqr(rho - T(R)) / T(r * r), v = Sqr(y / T(r));
    return MaxOf(Gp(pn, w) + Gp(pn, v) - T(1), w - T(1));
}

// (o + s d)² / a² as a quadratic in s.
Polynomial SquareOver(double o, double d, double a2) {
    Polynomial p = Polynomial::Linear(o, d);
    return (p * p) * (1 / a2);
}

// g_p(N/D) = N / (p D + (1 − p) N): numerator and denominator.
void Pseudo(double p, const Polynomial &n, const Polynomial &d, Polynomial *on, Polynomial *od) {
    *on = n;
    *od = d * p + n * (1 - p);
}

}  // namespace

Ratioquadric::Ratioquadric(const Transform &renderFromObject, const Material *material,
                           const RootSolver *solver, const RatioquadricDesc &d)
    : ObjectShape(renderFromObject, material, solver),
      d_(d),
      pe_(RatioP(d.e)),
      pn_(RatioP(d.n)),
      box_(RatioquadricBox(d)) {}

double Ratioquadric::F(const Point3 &p) const {
    return RegionF<double>(d_, pe_, pn_, p.x, p.y, p.z);
}

Polynomial Ratioquadric::RayPolynomial(const Point3 &o, const Vec3 &d) const {
    const Polynomial one = Polynomial::Constant(1);
    if (d_.kind == RatioquadricDesc::Kind::Ellipsoid) {
        Polynomial xn, xd, yn, yd, zn, zd;
        Pseudo(pe_, SquareOver(o.x, d.x, Sqr(d_.radii.x)), one, &xn, &xd);
        Pseudo(pe_, SquareOver(o.y, d.y, Sqr(d_.radii.y)), one, &yn, &yd);
        Pseudo(pn_, SquareOver(o.z, d.z, Sqr(d_.radii.z)), one, &zn, &zd);
        Polynomial sn = xn * yd + yn * xd, sd = xd * yd, an, ad;
        Pseudo(pn_ / pe_, sn, sd, &an, &ad);
        // a/ad + zn/zd − 1 = 0 times ad·zd (both positive where the surface can be).
        return an * zd + zn * ad - ad * zd;
    }
    double R = d_.major, r = d_.minor, K = R + r;
    Polynomial xn, xd, zn, zd, gn, gd;
    Pseudo(pe_, SquareOver(o.x, d.x, K * K), one, &xn, &xd);
    Pseudo(pe_, SquareOver(o.z, d.z, K * K), one, &zn, &zd);
    Polynomial sn = (xn * zd + zn * xd) * (K * K), sd = xd * zd;
    Pseudo(pn_, SquareOver(o.y, d.y, r * r), one, &gn, &gd);
    Polynomial cn = gd - gn, cd = gd, wn, wd;  // c = 1 − g_r(v)
    Pseudo(1 / pn_, cn, cd, &wn, &wd);         // W = g_{1/r}(c)
    Polynomial a = sn * wd - sd * wd * (R * R) - wn * sd * (r * r);
    return a * a - wn * wd * sd * sd * (4 * R * R * r * r);
}

// The root the polynomial gives is as accurate as its coefficients, which are built from products
// of pseudo-power ratios: for exponents near 4 the pseudo-powers' denominators nearly cancel, and
// a relative error of 1e-16 in the coefficients can move a root by 1.7e-7 (tested by
// tests/fuzz/regressions/fuzz_shapes/ratioquadric-toroid-exponent-4), where F itself, evaluated
// directly, locates the surface to a few ulps. So each root is polished on F by Newton steps
// along the ray, kept only while |F| decreases and within a small step of the polynomial's root
// (half the distance to a neighbouring root at most), which leaves tangent and paired roots alone.
double Ratioquadric::Polish(const Ray &r, double t, double maxStep) const {
    double f = F(r(t));
    for (int i = 0; i < 4 && f != 0; ++i) {
        const double slope = Dot(Vec3(ObjGradient(r(t))), r.d);
        if (!(std::abs(slope) > 0) || !std::isfinite(slope)) break;
        const double next = t - f / slope;
        const double fn = F(r(next));
        if (!(std::abs(next - t) <= maxStep) || !(std::abs(fn) < std::abs(f))) break;
        maxStep -= std::abs(next - t);
        t = next;
        f = fn;
    }
    return t;
}

int Ratioquadric::Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const {
    RaySegment seg;
    if (!ConditionRay(r, box_, {0, 0, 0}, tMin, tMax, &seg)) return 0;
    Polynomial p = RayPolynomial(r(seg.shift), r.d);
    double all[kMaxDegree + 1];
    int n = SolveSegment(*Solver(), p, seg, tMin, all, kMaxDegree + 1, TTolerance(r));
    // The largest polishing step: far beyond the polynomial's error, far below the features.
    const double reach = 1e-5 * (seg.hi - seg.lo);
    for (int i = 0; i < n; ++i) {
        double step = reach;
        if (i > 0) step = std::min(step, 0.5 * (all[i] - all[i - 1]));
        if (i + 1 < n) step = std::min(step, 0.5 * (all[i + 1] - all[i]));
        all[i] = Polish(r, all[i], step);
    }
    int m = 0;
    for (int i = 0; i < n && m < maxCount; ++i) {
        if (!(all[i] > tMin && all[i] < tMax)) continue;
        Point3 q = r(all[i]);
        // Roots outside the pseudo-powers' domain (s > 1, past a pole) are not the surface.
        if (d_.kind == RatioquadricDesc::Kind::Ellipsoid) {
            double s = Gp(pe_, Sqr(q.x / d_.radii.x)) + Gp(pe_, Sqr(q.y / d_.radii.y));
            if (s > 1 + 1e-6) continue;
        }
        ts[m++] = all[i];
    }
    return m;
}

std::optional<double> Ratioquadric::ObjIntersect(const Ray &r, double tMin, double tMax) const {
    double ts[kMaxDegree + 1];
    if (Roots(r, tMin, tMax, ts, kMaxDegree + 1) == 0) return std::nullopt;
    return ts[0];
}

int Ratioquadric::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                      int maxCount) const {
    return Roots(r, tMin, tMax, ts, maxCount);
}

bool Ratioquadric::ObjInside(const Point3 &p) const { return box_.Inside(p) && F(p) < 0; }

// A residual bound: |F| at the point, plus F's rounding there (the width of its interval
// evaluation), over |∇F|.
double Ratioquadric::ObjError(const Point3 &p) const {
    const Interval v = RegionF<Interval>(d_, pe_, pn_, Interval(p.x), Interval(p.y), Interval(p.z));
    const double evalErr = v.IsEmpty() ? 0 : v.Width();
    return ResidualError(std::abs(F(p)), evalErr, Length(ObjGradient(p)), p);
}

Normal3 Ratioquadric::ObjGradient(const Point3 &p) const {
    if (d_.kind == RatioquadricDesc::Kind::Ellipsoid) {
        double ux = Sqr(p.x / d_.radii.x), uy = Sqr(p.y / d_.radii.y), uz = Sqr(p.z / d_.radii.z);
        double s = Gp(pe_, ux) + Gp(pe_, uy);
        double k = DGp(pn_ / pe_, s);
        return {k * DGp(pe_, ux) * 2 * p.x / Sqr(d_.radii.x),
                k * DGp(pe_, uy) * 2 * p.y / Sqr(d_.radii.y),
                DGp(pn_, uz) * 2 * p.z / Sqr(d_.radii.z)};
    }
    double R = d_.major, r = d_.minor, K = R + r;
    double ux = Sqr(p.x / K), uz = Sqr(p.z / K);
    double s = Gp(pe_, ux) + Gp(pe_, uz);
    double rho = K * std::sqrt(s);
    double w = Sqr(rho - R) / (r * r), v = Sqr(p.y / r);
    double dw = DGp(pn_, w) * 2 * (rho - R) / (r * r);
    double drho = s > 0 ? K / (2 * std::sqrt(s)) : 0;
    return {dw * drho * DGp(pe_, ux) * 2 * p.x / (K * K), DGp(pn_, v) * 2 * p.y / (r * r),
            dw * drho * DGp(pe_, uz) * 2 * p.z / (K * K)};
}

}  // namespace zs
