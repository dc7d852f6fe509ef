#include "core/shapes/isosurface.h"

#include <algorithm>
#include <cmath>

#include "core/math/stats.h"
#include "core/shapes/ray_condition.h"

namespace zs {

IsoSurface::IsoSurface(const Transform &renderFromObject, const Material *material,
                       const RootSolver *solver, std::shared_ptr<const ExprProgram> f,
                       const Bounds3 &box, double threshold, std::vector<Vec3> splitNormals)
    : IsoSurface(renderFromObject, material, solver, std::move(f), IsoContainer{box}, threshold,
                 std::move(splitNormals)) {}

IsoSurface::IsoSurface(const Transform &renderFromObject, const Material *material,
                       const RootSolver *solver, std::shared_ptr<const ExprProgram> f,
                       const IsoContainer &container, double threshold,
                       std::vector<Vec3> splitNormals)
    : ObjectShape(renderFromObject, material, solver),
      f_(std::move(f)),
      box_(container.box),
      container_(container),
      threshold_(threshold),
      split_(std::move(splitNormals)) {
    if (container_.sphere) {
        Vec3 rv(container_.radius, container_.radius, container_.radius);
        box_ = Bounds3(container_.center - rv, container_.center + rv);
        container_.box = box_;
    }
}

bool IsoSurface::ClipToContainer(const Ray &r, double *lo, double *hi) const {
    if (!box_.IsFinite() || !ClipToBounds(r, box_, lo, hi)) return false;
    if (!container_.sphere) return true;
    // |o + t d − c|² = R², solved without cancellation (pbrt-v4's quadratic).
    Vec3 oc = r.o - container_.center;
    double a = Dot(r.d, r.d), b = 2 * Dot(r.d, oc);
    double c = Dot(oc, oc) - container_.radius * container_.radius;
    double disc = b * b - 4 * a * c;
    if (!(disc > 0) || a == 0) return false;
    double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double t0 = q / a, t1 = q != 0 ? c / q : t0;
    if (t0 > t1) std::swap(t0, t1);
    *lo = std::max(*lo, t0);
    *hi = std::min(*hi, t1);
    return *lo < *hi;
}

bool IsoSurface::InContainer(const Point3 &p) const {
    if (!box_.Inside(p)) return false;
    if (!container_.sphere) return true;
    Vec3 v = p - container_.center;
    return Dot(v, v) <= container_.radius * container_.radius;
}

namespace {

struct Piece {
    double a, b;
    double ga, gb;
    int depth;
};

}  // namespace

double IsoSurface::Refine(const Point3 &o, const Vec3 &d, double a, double b, bool insideAtA,
                          double tol) const {
    // Newton from the midpoint, each step kept inside the bracket; the bracket shrinks by the sign
    // of every evaluation, so the worst case is bisection. tol > 0: done once the bracket is
    // narrower than 2 tol (its midpoint is within tol of the root).
    double x = 0.5 * (a + b);
    for (int i = 0;
         i < 80 && b - a > std::max(1e-15 * (std::abs(a) + std::abs(b)) + 1e-300, 2 * tol); ++i) {
        using D = Dual<double>;
        D X{o.x + x * d.x, d.x}, Y{o.y + x * d.y, d.y}, Z{o.z + x * d.z, d.z};
        D g = f_->Eval<D>(X, Y, Z);
        double gv = g.v - threshold_;
        if (gv == 0) return x;
        bool in = gv < 0;
        if (in == insideAtA)
            a = x;
        else
            b = x;
        double nx = (std::isfinite(g.d) && g.d != 0) ? x - gv / g.d : 0.5 * (a + b);
        bool newton = nx > a && nx < b;
        if (!newton) nx = 0.5 * (a + b);
        // A Newton step below rounding level has converged: its bracket side is the root's.
        if (newton && std::abs(nx - x) <= std::max(1e-15 * std::abs(x) + 1e-300, tol)) return nx;
        // Newton that stalls (the bracket not halving) gives way to bisection now and then.
        if (i % 6 == 5) nx = 0.5 * (a + b);
        x = nx;
    }
    return 0.5 * (a + b);
}

void IsoSurface::SetSubdivisionLimits(int maxDepth, int maxPieces) {
    maxDepth_ = std::clamp(maxDepth, 1, kMaxDepthCap);
    maxPieces_ = std::max(maxPieces, 1);
}

int IsoSurface::Search(const Point3 &o, const Vec3 &d, double a, double b, double *ss, int maxCount,
                       double tol, bool *limited) const {
    auto g = [&](double s) { return (*f_)(o + d * s) - threshold_; };
    // Depth-first: at most one pending sibling per level.
    Piece stack[kMaxDepthCap + 2];
    int sp = 0;
    stack[sp++] = {a, b, g(a), g(b), 0};
    int n = 0, pieces = 0;
    const double minWidth = (b - a) * std::ldexp(1.0, -maxDepth_);
    while (sp > 0 && n < maxCount) {
        Piece p = stack[--sp];
        // A function that is zero on a whole interval (a plateau at the threshold) never lets
        // the enclosure exclude 0: past the budget, pieces are only tested for a sign change.
        if (++pieces > maxPieces_) {
            *limited = true;
            if ((p.ga < 0) != (p.gb < 0)) ss[n++] = Refine(o, d, p.a, p.b, p.ga < 0, tol);
            continue;
        }
        using DI = Dual<Interval>;
        Interval s(p.a, p.b);
        DI X{Interval(o.x) + s * Interval(d.x), Interval(d.x)};
        DI Y{Interval(o.y) + s * Interval(d.y), Interval(d.y)};
        DI Z{Interval(o.z) + s * Interval(d.z), Interval(d.z)};
        DI e = f_->Eval<DI>(X, Y, Z);
        // Where F is undefined (NaN) the point is outside, as Inside() has it: a piece that is
        // all outside where defined holds no crossing, but one that is all inside where defined
        // and undefined elsewhere may (the edge of the defined part), and is not monotone.
        Interval v = e.v - Interval(threshold_);
        if (v.IsEmpty() || v.lo > 0 || (v.hi < 0 && !v.partial)) continue;
        bool inA = p.ga < 0, inB = p.gb < 0;
        bool monotone = !v.partial && !e.d.IsEmpty() && !e.d.partial && (e.d.lo > 0 || e.d.hi < 0);
        // A piece within the accuracy is not split further: a crossing there is refined, a
        // touch without a sign change is given up (POV-Ray's isosurface `accuracy` does the same).
        if (monotone || p.depth >= maxDepth_ || p.b - p.a <= std::max(minWidth, tol)) {
            // Undecided at the depth limit (not at the requested accuracy): a crossing pair
            // closer than the piece, or a touch, may be missed here.
            // The edge of F's domain (a jump to undefined) is located here on purpose.
            if (!monotone && p.b - p.a > tol && !(v.partial && inA != inB)) *limited = true;
            if (inA != inB) ss[n++] = Refine(o, d, p.a, p.b, inA, tol);
            continue;
        }
        double m = 0.5 * (p.a + p.b);
        double gm = g(m);
        // Far half first, so the near half is searched first.
        stack[sp++] = {m, p.b, gm, p.gb, p.depth + 1};
        stack[sp++] = {p.a, m, p.ga, gm, p.depth + 1};
    }
    return n;
}

int IsoSurface::Crossings(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const {
    double lo = tMin, hi = tMax;
    if (!ClipToContainer(r, &lo, &hi)) return 0;
    // Cut points: the planes where F has kinks, so the pieces between are smooth.
    double cuts[24];
    int nc = 0;
    cuts[nc++] = lo;
    for (const Vec3 &nrm : split_) {
        double den = Dot(nrm, r.d);
        if (den == 0 || nc >= 15) continue;
        double t = -Dot(nrm, r.o) / den;
        if (t > lo && t < hi) cuts[nc++] = t;
    }
    std::sort(cuts + 1, cuts + nc);
    cuts[nc++] = hi;
    const Point3 o = r(lo);
    const double tol = TTolerance(r);
    int n = 0;
    bool limited = false;
    // The solid is the box ∩ {F < threshold} (POV-Ray's closed isosurface): where F is negative
    // on the container, its faces are surface too (not when open).
    const bool closed = !container_.open;
    if (closed && lo > tMin && Value(o) < 0 && maxCount > 0) ts[n++] = lo;
    for (int i = 0; i + 1 < nc && n < maxCount; ++i) {
        double a = cuts[i] - lo, b = cuts[i + 1] - lo;
        if (!(b > a)) continue;
        double ss[HitList::kCapacity];
        int m = Search(o, r.d, a, b, ss, std::min(maxCount - n, HitList::kCapacity), tol, &limited);
        for (int k = 0; k < m; ++k) {
            double t = lo + ss[k];
            if (t > tMin && t < tMax && (n == 0 || t > ts[n - 1])) ts[n++] = t;
        }
    }
    if (closed && hi < tMax && n < maxCount && Value(r(hi)) < 0 && (n == 0 || hi > ts[n - 1]))
        ts[n++] = hi;
    if (limited) ++ThreadStats().isoLimitRays;
    return n;
}

int IsoSurface::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                    int maxCount) const {
    return Crossings(r, tMin, tMax, ts, maxCount);
}

bool IsoSurface::ObjInside(const Point3 &p) const { return InContainer(p) && Value(p) < 0; }

Normal3 IsoSurface::ObjGradient(const Point3 &p) const {
    // On a container face where F is clearly negative the face is the surface.
    Vec3 size = box_.Diagonal();
    double tol = 1e-7 * MaxComponent(size);
    if (!container_.open && container_.sphere && Value(p) < -1e-6 * MaxComponent(size)) {
        Vec3 v = p - container_.center;
        if (std::abs(Length(v) - container_.radius) <= tol) return v;
    } else if (!container_.open && Value(p) < -1e-6 * MaxComponent(size)) {
        for (int i = 0; i < 3; ++i) {
            Vec3 n(0, 0, 0);
            if (std::abs(p[i] - box_.pMin[i]) <= tol)
                n[i] = -1;
            else if (std::abs(p[i] - box_.pMax[i]) <= tol)
                n[i] = 1;
            if (n[i] != 0) return n;
        }
    }
    // At the edge of F's domain (F undefined on one side, which Inside() counts as outside) the
    // surface is that edge, whose normal F's gradient does not give: it points from where F is
    // defined towards where it is not, estimated from the 26 neighbours of p at distance h. Only
    // looked for where F's enclosure over a small box around p says it may be undefined.
    const double h = 1e-7 * std::max(1.0, MaxComponent(size));
    {
        const Interval near = f_->Eval<Interval>(
            Interval(p.x - h, p.x + h), Interval(p.y - h, p.y + h), Interval(p.z - h, p.z + h));
        if (near.IsEmpty() || near.partial) {
            Vec3 edge(0, 0, 0);
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz) {
                        Vec3 d(dx, dy, dz);
                        if (d == Vec3(0, 0, 0)) continue;
                        if (std::isnan(Value(p + Normalize(d) * h))) edge += Normalize(d);
                    }
            // Undefined on every side, or on opposite sides alike: no edge direction.
            if (Length(edge) > 1e-9) return edge;
        }
    }
    Vec3 g = f_->Gradient(p);
    if (IsFinite(g) && !(g == Vec3(0, 0, 0))) return g;
    // At a kink or a singular point of the derivative (0·∞): central differences instead.
    for (int i = 0; i < 3; ++i) {
        Point3 hi = p, lo = p;
        hi[i] += h;
        lo[i] -= h;
        g[i] = (Value(hi) - Value(lo)) / (2 * h);
    }
    return IsFinite(g) ? g : Vec3(0, 0, 0);
}

double IsoSurface::ObjError(const Point3 &p) const {
    // The interval value at the point bounds the rounding error of evaluating F there.
    Interval v = f_->Eval<Interval>(Interval(p.x), Interval(p.y), Interval(p.z));
    double err = v.IsEmpty() ? 0 : v.Width();
    return ResidualError(std::abs(Value(p)), err, Length(ObjGradient(p)), p);
}

}  // namespace zs
