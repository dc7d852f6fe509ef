// POV-Ray's superellipsoid { <e, n> } with Barr's per-axis radii, intersected directly rather than
// as a general interval isosurface.
//
// Parameters (core/model/superquadric_desc.h): e > 0 (POV-Ray's first exponent, the x–y section),
// n > 0 (the second, along the polar axis z), radii > 0 (POV-Ray: scale). Blender: none.
//
// In coordinates X = |x/a|, Y = |y/b|, Z = |z/c| the function is F = N − 1 with the nested
// (quasi-)norm N = ‖(M, Z)‖_q, M = ‖(X, Y)‖_p, p = 2/e, q = 2/n: POV-Ray's F, written out in
// core/model/superquadric_desc.h. Along a ray:
//  - e, n ≤ 2 (p, q ≥ 1): N is a norm of the point, so N(o + s d) is convex in s;
//  - e, n ≥ 2 (p, q ≤ 1): in each octant M and then N are concave (a p-mean with p ≤ 1 is concave
//    on the positive orthant, and a concave nondecreasing function of concave ones is concave),
//    so N(o + s d) is concave between the ray's crossings of the planes x = 0, y = 0, z = 0.
// On a piece where f = N − 1 is convex (concave), every tangent line lies below (above) f, so a
// Newton step from an end where f is positive (negative) never passes a root: marching from that
// end either reaches the first root or proves there is none (the tangent's zero leaves the piece,
// or it points away). From an end of the other sign, f has a root on the piece iff the far end
// changes sign, and then exactly one, found by a bracketed solve. So every crossing is found,
// tangencies included, with a handful of evaluations and no subdivision. Mixed exponents (one
// below 2, one above) have neither property: their pieces are subdivided as the interval
// isosurface does, but with exact enclosures of N and N' taken from the end values (M is convex
// or concave per octant, Z linear, N nondecreasing in both), with the same guarantee (crossings
// closer than 2^-34 of the piece may pair up). The interval isosurface (core/shapes/
// isosurface.h) takes over the rare ray whose march does not converge.
#pragma once

#include <memory>

#include "core/model/superquadric_desc.h"
#include "core/shapes/isosurface.h"
#include "core/shapes/shape.h"

namespace zs {

class Superellipsoid : public ObjectShape {
  public:
    enum class Curvature { kConvex, kConcave, kMixed };
    static constexpr int kMaxSteps = 100;  // Newton steps per march before the fallback

    Superellipsoid(const Transform &renderFromObject, const Material *material,
                   const RootSolver *solver, const SuperellipsoidDesc &d);

    // F = N − 1 at an object-space point (negative inside).
    double F(const Point3 &p) const;
    Curvature Kind() const { return kind_; }

  protected:
    Bounds3 ObjBounds() const override { return box_; }
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override { return F(p) < 0; }
    Normal3 ObjGradient(const Point3 &p) const override;
    double ObjError(const Point3 &p) const override;

  private:
    struct Line;  // the normalised ray of one query
    enum class March { kRoot, kNone, kStall };
    struct Parts {
        double m, dm;  // M = ‖(X, Y)‖_p and dM/ds
        double z, dz;  // Z = |z/c| and dZ/ds
        double n, dn;  // N and dN/ds
    };
    void EvalParts(const Line &l, double s, double dir, Parts *out) const;
    // N and its one-sided derivative (towards increasing s if dir > 0) at o + s d.
    void Eval(const Line &l, double s, double dir, double *v, double *dv) const;
    // start: N and its derivative at `from`, if already known.
    March MarchFrom(const Line &l, double from, double to, double kappa, double tol, double *root,
                    const double *start = nullptr) const;
    double Bracket(const Line &l, double a, double b, bool insideAtA, double tol) const;
    // Crossings on a piece [a, b] of curvature sign kappa, f(a) = fa, f(b) = fb; -1 on a stall.
    int Piece(const Line &l, double a, double b, double fa, double fb, double kappa, double tol,
              double *ss, int maxCount, const double *start) const;

    // Mixed exponents: crossings on one octant's piece [a, b] by subdivision with exact
    // enclosures from the structure of N (see the .cpp).
    int MixedPiece(const Line &l, double a, double b, double len, double tol, double *ss,
                   int maxCount) const;

    double p_, q_, invP_, invQ_;
    Vec3 invRadii_;
    Bounds3 box_;
    Curvature kind_;
    std::unique_ptr<IsoSurface> general_;  // mixed exponents, and marches that stall
};

}  // namespace zs
