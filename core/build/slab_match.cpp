#include "core/build/slab_match.h"

#include <cmath>
#include <utility>

#include "core/shapes/slab_quadric.h"

namespace zs {

std::array<double, 10> QuadricInParent(const std::array<double, 10> &coef,
                                       const Transform &parentFromObject) {
    const auto &[A, B, C, D, E, F, G, H, I, J] = coef;
    const double q[3][3] = {{A, D / 2, E / 2}, {D / 2, B, F / 2}, {E / 2, F / 2, C}};
    const double l[3] = {G, H, I};
    // x = M p + b maps the parent's point p to the object's x.
    const Matrix4 &inv = parentFromObject.GetInverseMatrix();
    double m[3][3], b[3];
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m[i][j] = inv.m[i][j];
        b[i] = inv.m[i][3];
    }
    // F(Mp + b) = pᵀ (MᵀQM) p + (2 MᵀQ b + Mᵀl)ᵀ p + bᵀQb + lᵀb + J.
    double qm[3][3] = {}, qb[3] = {};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            for (int k = 0; k < 3; ++k) qm[i][j] += q[i][k] * m[k][j];
            qb[i] += q[i][j] * b[j];
        }
    double q2[3][3] = {}, l2[3] = {}, j2 = J;
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) q2[i][j] += m[k][i] * qm[k][j];
        for (int k = 0; k < 3; ++k) l2[i] += m[k][i] * (2 * qb[k] + l[k]);
        j2 += b[i] * (qb[i] + l[i]);
    }
    return {q2[0][0], q2[1][1], q2[2][2], 2 * q2[0][1], 2 * q2[0][2], 2 * q2[1][2],
            l2[0],    l2[1],    l2[2],    j2};
}

namespace {

// Nothing of its own but its shape and transform.
bool Bare(const ObjectDesc &o) {
    return !o.material && o.solver.empty() && o.accuracy < 0 && !o.clippedBy && !o.boundedBy &&
           !o.inverse;
}

// A plane child n·p < d written in its parent's space.
std::optional<PlaneDesc> PlaneInParent(const ObjectDesc &o) {
    const auto *p = std::get_if<PlaneDesc>(&o.shape);
    if (!p || !Bare(o)) return std::nullopt;
    if (o.transform.Empty()) return *p;
    // n·x < d with x = M p + b: (Mᵀn)·p < d - n·b.
    const Transform parentFromPlane = o.transform.Compose();
    const Matrix4 &inv = parentFromPlane.GetInverseMatrix();
    PlaneDesc out;
    out.distance = p->distance;
    for (int i = 0; i < 3; ++i) {
        out.normal[i] = inv.m[0][i] * p->normal.x + inv.m[1][i] * p->normal.y +
                        inv.m[2][i] * p->normal.z;
        out.distance -= p->normal[i] * inv.m[i][3];
    }
    return out;
}

std::optional<std::array<double, 10>> QuadricChild(const ObjectDesc &o) {
    const auto *q = std::get_if<QuadricDesc>(&o.shape);
    if (!q || !Bare(o)) return std::nullopt;
    if (o.transform.Empty()) return q->coef;
    return QuadricInParent(q->coef, o.transform.Compose());
}

// The axis (0, 1, 2) and slab lo < p[axis] < hi that two planes bound, if they do.
struct Slab {
    int axis;
    double lo, hi;
};
std::optional<Slab> AxisSlab(const ObjectDesc &a, const ObjectDesc &b) {
    Slab s{-1, -kInf, kInf};
    for (const ObjectDesc *o : {&a, &b}) {
        std::optional<PlaneDesc> p = PlaneInParent(*o);
        if (!p) return std::nullopt;
        int axis = -1, nonzero = 0;
        for (int i = 0; i < 3; ++i)
            if (p->normal[i] != 0) {
                axis = i;
                ++nonzero;
            }
        if (nonzero != 1 || (s.axis >= 0 && axis != s.axis)) return std::nullopt;
        s.axis = axis;
        double n = p->normal[axis], bound = p->distance / n;  // inside: n · p[axis] < distance
        if (n > 0)
            s.hi = std::min(s.hi, bound);
        else
            s.lo = std::max(s.lo, bound);
    }
    if (!std::isfinite(s.lo) || !std::isfinite(s.hi) || !(s.lo < s.hi)) return std::nullopt;
    return s;
}

// The swap of `axis` and y (the identity for y): a reflection, which maps coefficients exactly.
Transform SwapWithY(int axis) {
    Matrix4 m;
    if (axis != 1) {
        m.m[axis][axis] = m.m[1][1] = 0;
        m.m[axis][1] = m.m[1][axis] = 1;
    }
    return Transform(m, m);
}

std::optional<SlabMatch> Match(const std::array<double, 10> &coef, const ObjectDesc &p1,
                               const ObjectDesc &p2, bool open) {
    std::optional<Slab> slab = AxisSlab(p1, p2);
    if (!slab) return std::nullopt;
    SlabMatch m;
    m.objectFromLeaf = SwapWithY(slab->axis);
    m.coef = slab->axis == 1 ? coef : QuadricInParent(coef, m.objectFromLeaf.Inverse());
    m.ylo = slab->lo;
    m.yhi = slab->hi;
    m.open = open;
    std::optional<Bounds3> b = SlabQuadric::PieceBounds(m.coef, m.ylo, m.yhi);
    if (!b) return std::nullopt;
    m.leafBounds = *b;
    return m;
}

}  // namespace

std::optional<SlabMatch> MatchSlabQuadric(const ObjectDesc &obj) {
    if (const auto *csg = std::get_if<CsgDesc>(&obj.shape)) {
        if (csg->op != CsgDesc::Op::Intersection || csg->children.size() != 3) return std::nullopt;
        for (int i = 0; i < 3; ++i)
            if (std::optional<std::array<double, 10>> q = QuadricChild(csg->children[i]))
                return Match(*q, csg->children[(i + 1) % 3], csg->children[(i + 2) % 3], false);
        return std::nullopt;
    }
    const auto *q = std::get_if<QuadricDesc>(&obj.shape);
    if (!q || !obj.clippedBy) return std::nullopt;
    const ObjectDesc &clip = *obj.clippedBy;
    const auto *slab = std::get_if<CsgDesc>(&clip.shape);
    if (!slab || !clip.transform.Empty() || !Bare(clip) ||
        slab->op != CsgDesc::Op::Intersection || slab->children.size() != 2)
        return std::nullopt;
    return Match(q->coef, slab->children[0], slab->children[1], true);
}

}  // namespace zs
