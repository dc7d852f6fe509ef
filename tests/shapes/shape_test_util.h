// Property checks shared by the shape tests: hits lie on the surface, normals match a
// finite-difference gradient, restarted rays do not re-hit at t≈0, far and near cameras agree, and
// Inside() agrees with the parity of crossings along a ray.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/shapes/shape.h"

namespace zs::test {

using Implicit = std::function<double(const Point3 &)>;

inline Vec3 FdGradient(const Implicit &f, const Point3 &p, double h) {
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
        Point3 hi = p, lo = p;
        hi[a] += h;
        lo[a] -= h;
        g[a] = (f(hi) - f(lo)) / (2 * h);
    }
    return g;
}

inline Vec3 RandomUnit(std::mt19937 &rng) {
    std::normal_distribution<double> n(0, 1);
    for (;;) {
        Vec3 v(n(rng), n(rng), n(rng));
        double l = Length(v);
        if (l > 1e-3) return v / l;
    }
}

inline Point3 RandomIn(std::mt19937 &rng, const Bounds3 &b) {
    std::uniform_real_distribution<double> u(0, 1);
    return {b.pMin.x + u(rng) * (b.pMax.x - b.pMin.x), b.pMin.y + u(rng) * (b.pMax.y - b.pMin.y),
            b.pMin.z + u(rng) * (b.pMax.z - b.pMin.z)};
}

struct HitCheckStats {
    int hits = 0, badSurface = 0, badNormal = 0, rehits = 0;
};

// Checks one hit: |F|/|∇F| (a distance estimate) below surfTol, the normal within normalTol
// (1 - cos) of the normalised FD gradient of F, and rays restarted from the hit (offset by pError
// along the normal face-forwarded to the new direction) do not re-hit within minDist.
inline void CheckHit(const Shape &s, const Ray &r, const ShapeHit &h, const Implicit &f,
                     double surfTol, double normalTol, HitCheckStats &st, double minDist = 1e-7) {
    ++st.hits;
    SurfaceInteraction si = h.leaf->Surface(r, h.t);
    double scale = std::max(1.0, MaxComponent(Abs(si.p)));
    Vec3 g = FdGradient(f, si.p, 1e-6 * scale);
    double gl = Length(g);
    if (gl > 1e-6) {
        if (std::abs(f(si.p)) / gl > surfTol) ++st.badSurface;
        if (1 - Dot(si.n, g / gl) > normalTol) ++st.badNormal;
    }
    EXPECT_TRUE(std::isfinite(si.pError) && si.pError >= 0);
    Vec3 d = Normalize(r.d);
    Vec3 refl = d - si.n * (2 * Dot(d, si.n));
    for (const Vec3 &dir : {d, refl}) {
        if (std::abs(Dot(dir, si.n)) < 0.05) continue;  // grazing: a genuine re-hit may be near
        Point3 o = si.p + FaceForward(si.n, dir) * si.pError;
        std::optional<ShapeHit> h2 = s.Intersect({o, dir}, 0, kInf);
        if (h2 && h2->t < minDist) ++st.rehits;
    }
}

// Shoots `n` seeded rays from a sphere of radius camDist around the target box's centre at points
// in the box; checks every first hit with CheckHit. Returns the stats.
inline HitCheckStats ShootRandom(const Shape &s, const Implicit &f, const Bounds3 &target,
                                 double camDist, int n, unsigned seed, double surfTol,
                                 double normalTol) {
    std::mt19937 rng(seed);
    HitCheckStats st;
    for (int i = 0; i < n; ++i) {
        Point3 o = target.Centroid() + RandomUnit(rng) * camDist;
        Point3 q = RandomIn(rng, target);
        Ray r{o, Normalize(q - o)};
        std::optional<ShapeHit> h = s.Intersect(r, 0, kInf);
        if (h) CheckHit(s, r, *h, f, surfTol, normalTol, st);
    }
    return st;
}

// Near camera at distance `near` and a far one 1000 units back along the same line: the first hits
// must be the same point within tol. Returns the largest distance seen; counts hit/miss mismatches.
inline double FarNearMaxError(const Shape &s, const Bounds3 &target, double nearDist, int n,
                              unsigned seed, int *mismatches) {
    std::mt19937 rng(seed);
    double worst = 0;
    *mismatches = 0;
    for (int i = 0; i < n; ++i) {
        Vec3 u = RandomUnit(rng);
        Point3 q = RandomIn(rng, target);
        Point3 oNear = q - u * nearDist, oFar = q - u * 1000.0;
        std::optional<ShapeHit> hn = s.Intersect({oNear, u}, 0, kInf);
        // The far ray searches from where the near one starts: unbounded solids may be crossed
        // between the two origins.
        std::optional<ShapeHit> hf = s.Intersect({oFar, u}, 1000.0 - nearDist, kInf);
        if (hn.has_value() != hf.has_value()) {
            ++*mismatches;
            continue;
        }
        if (!hn) continue;
        Point3 pn = oNear + u * hn->t, pf = oFar + u * hf->t;
        worst = std::max(worst, Distance(pn, pf));
    }
    return worst;
}

// Inside(p) must agree with the parity of the crossings on a segment from far away to p. Samples
// where a crossing is within `gap` of p or of another crossing (tangency) are skipped. Returns
// mismatches.
inline int InsideParityMismatches(const Shape &s, const Bounds3 &sample, int n, unsigned seed,
                                  int *tested, double gap = 1e-6) {
    std::mt19937 rng(seed);
    int bad = 0;
    *tested = 0;
    const double far = 50;
    for (int i = 0; i < n; ++i) {
        Point3 p = RandomIn(rng, sample);
        Vec3 u = RandomUnit(rng);
        Ray r{p - u * far, u};
        HitList hl;
        s.AllIntersections(r, 0, far, hl);
        hl.Sort();
        bool skip = false;
        for (int k = 0; k < hl.Size(); ++k) {
            if (far - hl[k].t < gap) skip = true;
            if (k > 0 && hl[k].t - hl[k - 1].t < gap) skip = true;
        }
        if (skip) continue;
        ++*tested;
        // Relative to the start's own state, so unbounded solids (planes, cylinders) work too.
        bool parityInside = s.Inside(r.o) != (hl.Size() % 2 == 1);
        if (parityInside != s.Inside(p)) ++bad;
    }
    return bad;
}

}  // namespace zs::test
