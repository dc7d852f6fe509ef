#include "core/shapes/slab_quadric.h"

#include <algorithm>
#include <cmath>

#include "core/shapes/ray_condition.h"

namespace zs {

std::optional<Bounds3> SlabQuadric::PieceBounds(const std::array<double, 10> &coef, double ylo,
                                                double yhi) {
    const auto &[A, B, C, D, E, F, G, H, I, J] = coef;
    if (!(A > 0 && C > 0 && D == 0 && E == 0 && F == 0 && G == 0 && I == 0)) return std::nullopt;
    if (!(ylo < yhi) || !std::isfinite(ylo) || !std::isfinite(yhi)) return std::nullopt;
    // The cross-section at y is the ellipse A x² + C z² < g(y) = -(B y² + H y + J); its largest
    // g on [ylo, yhi] is at an end or at the vertex of a concave g.
    auto g = [&](double y) { return -(B * y * y + H * y + J); };
    double gmax = std::max(g(ylo), g(yhi));
    if (B > 0) {
        double yv = -H / (2 * B);
        if (yv > ylo && yv < yhi) gmax = std::max(gmax, g(yv));
    }
    if (!std::isfinite(gmax)) return std::nullopt;
    if (!(gmax > 0)) return Bounds3();  // empty: no cross-section has an inside
    double ex = std::sqrt(gmax / A) * (1 + 1e-9), ez = std::sqrt(gmax / C) * (1 + 1e-9);
    const Bounds3 slab = SlabBounds(ylo, yhi);
    return Bounds3(Point3(-ex, slab.pMin.y, -ez), Point3(ex, slab.pMax.y, ez));
}

Bounds3 SlabQuadric::SlabBounds(double ylo, double yhi) {
    double pad = 1e-9 * std::max({1.0, std::abs(ylo), std::abs(yhi)});
    return Bounds3(Point3(-kInf, ylo - pad, -kInf), Point3(kInf, yhi + pad, kInf));
}

SlabQuadric::SlabQuadric(const Transform &renderFromObject, const Material *material,
                         const RootSolver *solver, const std::array<double, 10> &coef, double ylo,
                         double yhi, bool open, const Bounds3 &pieceBounds)
    : Quadric(renderFromObject, material, solver, coef), ylo_(ylo), yhi_(yhi), open_(open) {
    SetObjBounds(pieceBounds);
}

int SlabQuadric::Crossings4(const Ray &r, double tMin, double tMax, double t[4]) const {
    double lo = tMin, hi = tMax;
    if (!ClipToBounds(r, ObjBounds(), &lo, &hi)) return 0;
    double side[2];
    int n = 0;
    // The quadric where it is inside the slab (the planes' own inside tests, strict).
    int ns = Crossings(r, tMin, tMax, side);
    for (int i = 0; i < ns; ++i) {
        double y = r.o.y + side[i] * r.d.y;
        if (y > ylo_ && y < yhi_) t[n++] = side[i];
    }
    // The caps where they are inside the quadric, at the plane's own t.
    if (!open_ && r.d.y != 0) {
        for (double yc : {ylo_, yhi_}) {
            double tc = (yc - r.o.y) / r.d.y;
            if (!(tc > tMin && tc < tMax)) continue;
            Point3 p(r.o.x + tc * r.d.x, yc, r.o.z + tc * r.d.z);
            if (F(p) < 0) t[n++] = tc;
        }
    }
    std::sort(t, t + n);
    return n;
}

int SlabQuadric::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                     int maxCount) const {
    double t[4];
    int n = std::min(Crossings4(r, tMin, tMax, t), maxCount);
    std::copy(t, t + n, ts);
    return n;
}

bool SlabQuadric::ObjInside(const Point3 &p) const { return p.y > ylo_ && p.y < yhi_ && F(p) < 0; }

int SlabQuadric::Piece(const Point3 &p) const {
    if (open_) return 0;
    Normal3 g = Quadric::ObjGradient(p);
    double gl = Length(g);
    double side = gl > 0 ? std::abs(F(p)) / gl : kInf;
    double bottom = std::abs(p.y - ylo_), top = std::abs(p.y - yhi_);
    if (side <= std::min(bottom, top)) return 0;
    return bottom < top ? -1 : 1;
}

Normal3 SlabQuadric::ObjGradient(const Point3 &p) const {
    switch (Piece(p)) {
        case -1:
            return {0, -1, 0};
        case 1:
            return {0, 1, 0};
        default:
            return Quadric::ObjGradient(p);
    }
}

double SlabQuadric::ObjError(const Point3 &p) const {
    int piece = Piece(p);
    if (piece == 0) return Quadric::ObjError(p);
    // As Plane::ObjError for the cap y = yc.
    double yc = piece < 0 ? ylo_ : yhi_;
    return 2 * std::abs(p.y - yc) + Gamma(6) * (MaxComponent(Abs(p)) + std::abs(yc));
}

}  // namespace zs
