#include "core/shapes/superellipsoid.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <limits>

#include "core/expr/expr.h"
#include "core/model/superquadric_expr.h"
#include "core/shapes/ray_condition.h"

namespace zs {

namespace {

constexpr double kInfD = std::numeric_limits<double>::infinity();

// r^p and w^(1/p) for r, w ≥ 0: exact products and square roots for the common exponents p = 1,
// 2, 4 (e or n = 2, 1, 0.5), which also spares two transcendental calls each.
inline double PowP(double r, double p) {
    if (p == 2) return r * r;
    if (p == 1) return r;
    if (p == 4) return (r * r) * (r * r);
    return std::exp2(p * std::log2(r));  // 0 when r = 0
}
inline double RootP(double w, double p, double invP) {
    if (p == 2) return std::sqrt(w);
    if (p == 1) return w;
    if (p == 4) return std::sqrt(std::sqrt(w));
    return std::exp2(invP * std::log2(w));
}

// v = ‖(a, b)‖_p for a, b ≥ 0 and its derivative from the rates da, db, with no overflow or
// underflow: v = m (1 + (s/m)^p)^(1/p), m = max, s = min. From v^p = m^p + s^p,
// v' = (m/v)^(p−1) m' + (s/v)^(p−1) s' = v / (m w) · (m' + r^(p−1) s'), w = 1 + r^p, r = s/m,
// so the derivative costs no further powers. `dir` is the side of the one-sided derivative.
inline void PNorm2(double a, double da, double b, double db, double p, double invP, double dir,
                   double *v, double *dv) {
    double m = a, dm = da, s = b, ds = db;
    if (b > a) {
        m = b, dm = db, s = a, ds = da;
    }
    if (m == 0) {
        // The apex: the norm is homogeneous, so it grows like the norm of the rates.
        *v = 0;
        double ra = std::abs(da), rb = std::abs(db), big = std::max(ra, rb);
        if (big == 0) {
            *dv = 0;
            return;
        }
        *dv = dir * big * RootP(1 + PowP(std::min(ra, rb) / big, p), p, invP);
        return;
    }
    double r = s / m;
    double u = PowP(r, p);
    double w = 1 + u;
    double val = m * RootP(w, p, invP);
    double term = 0;
    if (ds != 0) {
        double rp1 = r > 0 ? u / r : (p > 1 ? 0 : p == 1 ? 1 : kInfD);  // r^(p−1)
        term = rp1 * ds;
    }
    *v = val;
    *dv = val / (w * m) * (dm + term);
}

}  // namespace

// A query's ray in normalised coordinates (x/a, y/b, z/c), its origin moved to the box entry, and
// the octant of the current piece (0: take each coordinate's own sign).
struct Superellipsoid::Line {
    Point3 o;
    Vec3 d;
    double sig[3] = {0, 0, 0};
};

Superellipsoid::Superellipsoid(const Transform &renderFromObject, const Material *material,
                               const RootSolver *solver, const SuperellipsoidDesc &d)
    : ObjectShape(renderFromObject, material, solver),
      p_(2 / d.e),
      q_(2 / d.n),
      invP_(d.e / 2),
      invQ_(d.n / 2),
      invRadii_(1 / d.radii.x, 1 / d.radii.y, 1 / d.radii.z),
      box_(SuperellipsoidBox(d)) {
    kind_ = (d.e <= 2 && d.n <= 2)   ? Curvature::kConvex
            : (d.e >= 2 && d.n >= 2) ? Curvature::kConcave
                                     : Curvature::kMixed;
    auto parsed = ParseExpression(SuperellipsoidExpression(d));
    general_ = std::make_unique<IsoSurface>(
        Transform(), material, solver,
        std::make_shared<const ExprProgram>(std::get<ExprProgram>(std::move(parsed))), box_, 0.0,
        SuperellipsoidKinkPlanes(d));
}

void Superellipsoid::EvalParts(const Line &l, double s, double dir, Parts *out) const {
    double c[3], dc[3];
    for (int i = 0; i < 3; ++i) {
        double x = l.o[i] + s * l.d[i];
        double sg = l.sig[i];
        // On a coordinate plane |x| leaves 0 at the rate |dx| on either side.
        if (sg == 0) sg = x > 0 ? 1 : x < 0 ? -1 : (l.d[i] >= 0 ? dir : -dir);
        c[i] = std::max(0.0, sg * x);
        dc[i] = sg * l.d[i];
    }
    PNorm2(c[0], dc[0], c[1], dc[1], p_, invP_, dir, &out->m, &out->dm);
    out->z = c[2];
    out->dz = dc[2];
    PNorm2(out->m, out->dm, c[2], dc[2], q_, invQ_, dir, &out->n, &out->dn);
}

void Superellipsoid::Eval(const Line &l, double s, double dir, double *v, double *dv) const {
    Parts pt;
    EvalParts(l, s, dir, &pt);
    *v = pt.n;
    *dv = pt.dn;
}

double Superellipsoid::F(const Point3 &p) const {
    Line l;
    l.o = Point3(p.x * invRadii_.x, p.y * invRadii_.y, p.z * invRadii_.z);
    l.d = Vec3(0, 0, 0);
    double v, dv;
    Eval(l, 0, 1, &v, &dv);
    return v - 1;
}

Superellipsoid::March Superellipsoid::MarchFrom(const Line &l, double from, double to, double kappa,
                                                double tol, double *root,
                                                const double *start) const {
    // kappa·f > 0 at `from`; kappa = +1 on a convex piece, −1 on a concave one. The tangent at x
    // bounds f beyond it: kappa·f(t) ≥ kappa·(f(x) + f'(x)(t − x)), so no root lies before the
    // tangent's zero, and none at all if the tangent does not head for 0 or leaves the piece.
    const double dir = to > from ? 1 : -1;
    double x = from;
    for (int i = 0; i < kMaxSteps; ++i) {
        double v, dv;
        if (i == 0 && start) {
            v = start[0], dv = start[1];
        } else {
            Eval(l, x, dir, &v, &dv);
        }
        double f = v - 1;
        if (kappa * f <= 0) {  // reached (rounding may put x a hair past the root)
            *root = x;
            return March::kRoot;
        }
        if (!std::isfinite(dv)) return March::kStall;  // a cusp at a concave piece's end
        if (!(kappa * dv * dir < 0)) return March::kNone;
        double step = -f / dv;
        double nx = x + step;
        if ((nx - to) * dir >= 0) return March::kNone;
        if (std::abs(step) <= tol) {
            *root = nx;
            return March::kRoot;
        }
        x = nx;
    }
    return March::kStall;  // a near-tangency converging slowly: the interval search decides
}

double Superellipsoid::Bracket(const Line &l, double a, double b, bool insideAtA,
                               double tol) const {
    // One root in [a, b]: Newton kept inside the shrinking bracket, bisection as the safeguard.
    double x = 0.5 * (a + b);
    for (int i = 0; i < 100 && b - a > tol; ++i) {
        double v, dv;
        Eval(l, x, 1, &v, &dv);
        double g = v - 1;
        if (g == 0) return x;
        if ((g < 0) == insideAtA)
            a = x;
        else
            b = x;
        double nx = (std::isfinite(dv) && dv != 0) ? x - g / dv : 0.5 * (a + b);
        bool newton = nx > a && nx < b;
        if (!newton || i % 6 == 5) nx = 0.5 * (a + b);
        if (newton && std::abs(nx - x) <= tol) return nx;
        x = nx;
    }
    return 0.5 * (a + b);
}

int Superellipsoid::Piece(const Line &l, double a, double b, double fa, double fb, double kappa,
                          double tol, double *ss, int maxCount, const double *start) const {
    if (maxCount <= 0) return 0;
    if (kappa * fa >= 0) {
        // From the end whose sign the curvature favours, march; a second crossing exists only
        // if the far end has that sign too, and is then marched to from there.
        double r1;
        March m = MarchFrom(l, a, b, kappa, tol, &r1, start);
        if (m == March::kStall) return -1;
        if (m == March::kNone) return 0;
        ss[0] = r1;
        if (maxCount == 1 || !(kappa * fb > 0)) return 1;
        double r2;
        m = MarchFrom(l, b, r1, kappa, tol, &r2);
        if (m == March::kStall) return -1;
        if (m == March::kRoot && r2 > r1) {
            ss[1] = r2;
            return 2;
        }
        return 1;
    }
    // f has the other sign at a: by convexity (concavity) at most one crossing, iff b differs.
    if (kappa * fb > 0) {
        ss[0] = Bracket(l, a, b, fa < 0, tol);
        return 1;
    }
    return 0;
}

int Superellipsoid::MixedPiece(const Line &l, double a, double b, double len, double tol,
                               double *ss, int maxCount) const {
    // N = ‖(M, Z)‖_q with M convex (p ≥ 1) or concave (p ≤ 1) in the octant and Z linear; N is
    // nondecreasing in M and Z. From the values and derivatives of M at a piece's ends:
    //  - M's range: the ends if M' keeps its sign, else the ends on one side and the meeting
    //    point of the end tangents on the other (a convex M lies above both tangents, a concave
    //    one below); Z's range is its ends'; N's range follows by monotonicity;
    //  - N' = N_M M' + N_Z Z' with N_M/N_Z = (M/Z)^(q−1): when M' keeps its sign, M, Z and M'
    //    range between their end values (M' is monotone), which bounds N'/N_Z.
    // A piece whose N range excludes 1 has no crossing; a piece where N' keeps its sign has one
    // iff its ends differ in sign; others are halved (the interval isosurface's rule, with these
    // exact enclosures in place of interval arithmetic).
    struct Pt {
        double s;
        Parts v;
    };
    struct Node {
        Pt a, b;
        int depth;
    };
    constexpr int kMaxDepth = IsoSurface::kMaxDepth;
    const double minWidth = len * std::ldexp(1.0, -kMaxDepth);
    const bool convexM = p_ >= 1;
    auto at = [&](double s) {
        Pt pt{s, {}};
        EvalParts(l, s, 1, &pt.v);
        return pt;
    };
    auto norm = [&](double m, double z) {
        double v, dv;
        PNorm2(m, 0, z, 0, q_, invQ_, 1, &v, &dv);
        return v;
    };
    Node stack[kMaxDepth + 2];
    int sp = 0, n = 0;
    stack[sp++] = {at(a), at(b), 0};
    const double slack = 64 * DBL_EPSILON;
    while (sp > 0 && n < maxCount) {
        Node nd = stack[--sp];
        const Parts &A = nd.a.v, &B = nd.b.v;
        bool inA = A.n < 1, inB = B.n < 1;
        bool mMono = (A.dm >= 0 && B.dm >= 0) || (A.dm <= 0 && B.dm <= 0);
        double mLo = std::min(A.m, B.m), mHi = std::max(A.m, B.m);
        if (!mMono) {
            // The end tangents meet inside the piece (M' changes sign between them).
            double den = A.dm - B.dm;
            double tm = (B.m - A.m + A.dm * nd.a.s - B.dm * nd.b.s) / den;
            double mt = A.m + A.dm * (tm - nd.a.s);
            if (convexM)
                mLo = std::isfinite(mt) ? std::clamp(mt, 0.0, mLo) : 0;
            else
                mHi = std::isfinite(mt) ? std::max(mt, mHi) : kInfD;
        }
        double zLo = std::min(A.z, B.z), zHi = std::max(A.z, B.z);
        double nLo = norm(mLo, zLo), nHi = norm(mHi, zHi);
        if (nLo * (1 - slack) > 1 || nHi * (1 + slack) < 1) continue;
        bool mono = false;
        if (mMono) {
            double sM = (A.dm != 0 ? A.dm : B.dm), dz = A.dz;
            if (dz == 0 || sM == 0 || (sM > 0) == (dz > 0)) {
                mono = true;  // M and Z move the same way
            } else {
                double uLo = mLo / zHi, uHi = mHi / zLo;
                double r1 = std::pow(uLo, q_ - 1), r2 = std::pow(uHi, q_ - 1);
                double rLo = std::min(r1, r2), rHi = std::max(r1, r2);
                double dLo = std::min(A.dm, B.dm), dHi = std::max(A.dm, B.dm);
                double lo = sM > 0 ? rLo * dLo + dz : rHi * dLo + dz;
                double hi = sM > 0 ? rHi * dHi + dz : rLo * dHi + dz;
                mono = (lo > 0 || hi < 0);  // NaN (0·∞ at a plane) is not monotone
            }
        }
        if (mono || nd.depth >= kMaxDepth || nd.b.s - nd.a.s <= minWidth) {
            if (inA != inB) ss[n++] = Bracket(l, nd.a.s, nd.b.s, inA, tol);
            continue;
        }
        Pt mid = at(0.5 * (nd.a.s + nd.b.s));
        // Far half first, so the near half is searched first.
        stack[sp++] = {mid, nd.b, nd.depth + 1};
        stack[sp++] = {nd.a, mid, nd.depth + 1};
    }
    return n;
}

int Superellipsoid::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                        int maxCount) const {
    double lo = tMin, hi = tMax;
    if (!ClipToBounds(r, box_, &lo, &hi)) return 0;
    Line l;
    Point3 o = r(lo);
    l.o = Point3(o.x * invRadii_.x, o.y * invRadii_.y, o.z * invRadii_.z);
    l.d = Vec3(r.d.x * invRadii_.x, r.d.y * invRadii_.y, r.d.z * invRadii_.z);
    const double len = hi - lo;
    const double tol = 1e-15 * len;
    const bool convex = kind_ == Curvature::kConvex, mixed = kind_ == Curvature::kMixed;
    const double kappa = convex ? 1 : -1;
    // A convex N needs no cuts; a concave one is cut where the ray changes octant.
    double cuts[5];
    int nc = 0;
    cuts[nc++] = 0;
    if (!convex)
        for (int i = 0; i < 3; ++i) {
            if (l.d[i] == 0) continue;
            double s = -l.o[i] / l.d[i];
            if (s > 0 && s < len) cuts[nc++] = s;
        }
    for (int i = 2; i < nc; ++i)  // at most three cuts: insertion sort
        for (int k = i; k > 1 && cuts[k] < cuts[k - 1]; --k) std::swap(cuts[k], cuts[k - 1]);
    cuts[nc++] = len;
    // End values, each taken when its piece is reached (none for the mixed search, which takes
    // its own). A convex nearest-hit query from outside never looks at the far end, and its
    // march starts from the entry's value.
    double fv[5], start[2];
    const Line whole = l;  // no octant fixed: values with |x|, |y|, |z|
    auto endValue = [&](int i) {
        double v, dv;
        Eval(whole, cuts[i], 1, &v, &dv);
        if (i == 0) start[0] = v, start[1] = dv;
        return v - 1;
    };
    if (!mixed) fv[0] = endValue(0);
    int n = 0;
    for (int i = 0; i + 1 < nc && n < maxCount; ++i) {
        if (!mixed) {
            bool farUnused = convex && maxCount == 1 && fv[0] >= 0;
            fv[i + 1] = farUnused ? std::numeric_limits<double>::quiet_NaN() : endValue(i + 1);
        }
        if (!(cuts[i + 1] > cuts[i])) continue;
        if (!convex) {
            double mid = 0.5 * (cuts[i] + cuts[i + 1]);
            for (int k = 0; k < 3; ++k) {
                double x = l.o[k] + mid * l.d[k];
                l.sig[k] = x > 0 ? 1 : x < 0 ? -1 : 0;
            }
        }
        double ss[HitList::kCapacity];
        int room = std::min(HitList::kCapacity, maxCount - n);
        int m = mixed ? MixedPiece(l, cuts[i], cuts[i + 1], len, tol, ss, room)
                      : Piece(l, cuts[i], cuts[i + 1], fv[i], fv[i + 1], kappa, tol, ss,
                              std::min(2, room), convex ? start : nullptr);
        if (m < 0) return general_->Crossings(r, tMin, tMax, ts, maxCount);
        for (int k = 0; k < m; ++k) {
            double t = lo + ss[k];
            if (t > tMin && t < tMax && (n == 0 || t > ts[n - 1])) ts[n++] = t;
        }
    }
    return n;
}

Normal3 Superellipsoid::ObjGradient(const Point3 &p) const {
    // ∂N/∂x = ∂N/∂M · ∂M/∂X · sign(x)/a with ∂N/∂M = (M/N)^(q−1), ∂M/∂X = (X/M)^(p−1).
    double X = std::abs(p.x * invRadii_.x), Y = std::abs(p.y * invRadii_.y),
           Z = std::abs(p.z * invRadii_.z);
    double M, N, unused;
    PNorm2(X, 0, Y, 0, p_, invP_, 1, &M, &unused);
    PNorm2(M, 0, Z, 0, q_, invQ_, 1, &N, &unused);
    // ratio^(e − 1), by the cheap powers where the ratio is positive (0^(e−1) may be infinite).
    auto powM1 = [](double ratio, double e) {
        return ratio > 0 ? PowP(ratio, e) / ratio : std::pow(ratio, e - 1);
    };
    double nm = powM1(M / N, q_), nz = powM1(Z / N, q_);
    auto sgn = [](double v) { return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0; };
    Vec3 g(sgn(p.x) * nm * powM1(X / M, p_) * invRadii_.x,
           sgn(p.y) * nm * powM1(Y / M, p_) * invRadii_.y, sgn(p.z) * nz * invRadii_.z);
    if (IsFinite(g) && !(g == Vec3(0, 0, 0))) return g;
    // At a kink or where a partial is infinite (0·∞): central differences, as the isosurface.
    double h = 1e-7 * std::max(1.0, MaxComponent(box_.Diagonal()));
    for (int i = 0; i < 3; ++i) {
        Point3 a = p, b = p;
        a[i] += h;
        b[i] -= h;
        g[i] = (F(a) - F(b)) / (2 * h);
    }
    return IsFinite(g) ? g : Vec3(0, 0, 0);
}

double Superellipsoid::ObjError(const Point3 &p) const {
    // Eight correctly rounded-ish exp2/log2 and a few products: a few dozen ulps of N.
    double f = F(p);
    return ResidualError(std::abs(f), 64 * DBL_EPSILON * (1 + std::abs(f)), Length(ObjGradient(p)),
                         p);
}

}  // namespace zs
