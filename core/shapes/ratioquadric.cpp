#include "core/shapes/ratioquadric.h"

#include <cmath>

#include "core/shapes/ray_condition.h"
#include "core/shapes/superquadric.h"
#include "core/solvers/root_solver.h"

namespace zs {

namespace {

double Gp(double p, double u) { return u / (p + (1 - p) * u); }
double DGp(double p, double u) { return p / Sqr(p + (1 - p) * u); }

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
    if (d_.kind == RatioquadricDesc::Kind::Ellipsoid) {
        double s = Gp(pe_, Sqr(p.x / d_.radii.x)) + Gp(pe_, Sqr(p.y / d_.radii.y));
        double f = Gp(pn_ / pe_, s) + Gp(pn_, Sqr(p.z / d_.radii.z)) - 1;
        return std::max(f, s - 1);
    }
    double R = d_.major, r = d_.minor, K = R + r;
    double rho = K * std::sqrt(Gp(pe_, Sqr(p.x / K)) + Gp(pe_, Sqr(p.z / K)));
    double w = Sqr(rho - R) / (r * r), v = Sqr(p.y / r);
    return std::max(Gp(pn_, w) + Gp(pn_, v) - 1, w - 1);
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

int Ratioquadric::Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const {
    RaySegment seg;
    if (!ConditionRay(r, box_, {0, 0, 0}, tMin, tMax, &seg)) return 0;
    Polynomial p = RayPolynomial(r(seg.shift), r.d);
    double all[kMaxDegree + 1];
    int n = SolveSegment(*Solver(), p, seg, tMin, all, kMaxDegree + 1, TTolerance(r));
    int m = 0;
    for (int i = 0; i < n && m < maxCount; ++i) {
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
