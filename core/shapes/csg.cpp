#include "core/shapes/csg.h"

#include <algorithm>

#include "core/shapes/ray_condition.h"

namespace zs {

Csg::Csg(Op op, std::vector<std::unique_ptr<Shape>> children)
    : op_(op), children_(std::move(children)) {
    if (children_.empty()) return;
    switch (op_) {
        case Op::Union:
        case Op::Merge:
            for (const auto &c : children_) bounds_ = Union(bounds_, c->Bounds());
            break;
        case Op::Intersection:
            bounds_ = Bounds3::Infinite();
            for (const auto &c : children_) bounds_ = zs::Intersect(bounds_, c->Bounds());
            break;
        case Op::Difference:
            bounds_ = children_[0]->Bounds();
            break;
    }
}

bool Csg::KeepCrossing(int i, const Point3 &p) const {
    int n = int(children_.size());
    switch (op_) {
        case Op::Union:
            return true;
        case Op::Merge:
            for (int j = 0; j < n; ++j)
                if (j != i && children_[j]->Inside(p)) return false;
            return true;
        case Op::Intersection:
            for (int j = 0; j < n; ++j)
                if (j != i && !children_[j]->Inside(p)) return false;
            return true;
        case Op::Difference:
            // An intersection of the first child with the complements of the others.
            if (i != 0 && !children_[0]->Inside(p)) return false;
            for (int j = 1; j < n; ++j)
                if (j != i && children_[j]->Inside(p)) return false;
            return true;
    }
    return false;
}

int Csg::Gather(const Ray &r, double tMin, double tMax, HitList &all, int *owner) const {
    // Every kept crossing of an intersection or difference lies in bounds_: children with infinite
    // bounds (planes, polynomials) then search only that segment.
    if ((op_ == Op::Intersection || op_ == Op::Difference) &&
        !ClipToBounds(r, bounds_, &tMin, &tMax))
        return 0;
    // Tag each crossing with its child: collect per child, then sort (index, t) pairs together.
    int n = 0;
    for (int i = 0; i < int(children_.size()); ++i) {
        HitList one;
        children_[i]->AllIntersections(r, tMin, tMax, one);
        for (const ShapeHit &h : one) {
            if (n >= HitList::kCapacity) break;
            all.Add(h);
            owner[n++] = i;
        }
    }
    // Insertion sort of both arrays by t (lists are short).
    ShapeHit hits[HitList::kCapacity];
    for (int i = 0; i < n; ++i) hits[i] = all[i];
    for (int i = 1; i < n; ++i) {
        ShapeHit h = hits[i];
        int o = owner[i], j = i - 1;
        for (; j >= 0 && hits[j].t > h.t; --j) {
            hits[j + 1] = hits[j];
            owner[j + 1] = owner[j];
        }
        hits[j + 1] = h;
        owner[j + 1] = o;
    }
    all.Clear();
    for (int i = 0; i < n; ++i) all.Add(hits[i]);
    return n;
}

std::optional<ShapeHit> Csg::Intersect(const Ray &r, double tMin, double tMax) const {
    if (op_ == Op::Union) {
        std::optional<ShapeHit> best;
        for (const auto &c : children_) {
            std::optional<ShapeHit> h = c->Intersect(r, tMin, best ? best->t : tMax);
            if (h) best = h;
        }
        return best;
    }
    HitList all;
    int owner[HitList::kCapacity];
    int n = Gather(r, tMin, tMax, all, owner);
    for (int i = 0; i < n; ++i)
        if (KeepCrossing(owner[i], r(all[i].t))) return all[i];
    return std::nullopt;
}

void Csg::AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const {
    HitList all;
    int owner[HitList::kCapacity];
    int n = Gather(r, tMin, tMax, all, owner);
    for (int i = 0; i < n; ++i)
        if (KeepCrossing(owner[i], r(all[i].t))) out.Add(all[i]);
}

bool Csg::Inside(const Point3 &p) const {
    switch (op_) {
        case Op::Union:
        case Op::Merge:
            for (const auto &c : children_)
                if (c->Inside(p)) return true;
            return false;
        case Op::Intersection:
            for (const auto &c : children_)
                if (!c->Inside(p)) return false;
            return !children_.empty();
        case Op::Difference:
            if (children_.empty() || !children_[0]->Inside(p)) return false;
            for (size_t j = 1; j < children_.size(); ++j)
                if (children_[j]->Inside(p)) return false;
            return true;
    }
    return false;
}

SurfaceInteraction Csg::Surface(const Ray &r, double t) const {
    // Hits name their leaf; this is only reached if a caller asks the CSG node itself.
    std::optional<ShapeHit> h = Intersect(r, t - 1e-9 * std::max(1.0, std::abs(t)), kInf);
    if (h && h->leaf != this) return h->leaf->Surface(r, h->t);
    return children_.front()->Surface(r, t);
}

// ---- clipped_by / bounded_by --------------------------------------------------------------------

Clipped::Clipped(std::unique_ptr<Shape> child, std::unique_ptr<Shape> clip)
    : child_(std::move(child)), clip_(std::move(clip)) {}

Bounds3 Clipped::Bounds() const { return zs::Intersect(child_->Bounds(), clip_->Bounds()); }

std::optional<ShapeHit> Clipped::Intersect(const Ray &r, double tMin, double tMax) const {
    if (!ClipToBounds(r, Bounds(), &tMin, &tMax)) return std::nullopt;
    HitList all;
    child_->AllIntersections(r, tMin, tMax, all);
    all.Sort();
    for (const ShapeHit &h : all)
        if (clip_->Inside(r(h.t))) return h;
    return std::nullopt;
}

void Clipped::AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const {
    if (!ClipToBounds(r, Bounds(), &tMin, &tMax)) return;
    HitList all;
    child_->AllIntersections(r, tMin, tMax, all);
    for (const ShapeHit &h : all)
        if (clip_->Inside(r(h.t))) out.Add(h);
}

bool Clipped::Inside(const Point3 &p) const { return child_->Inside(p) && clip_->Inside(p); }

SurfaceInteraction Clipped::Surface(const Ray &r, double t) const { return child_->Surface(r, t); }

int Bounded::InsideIntervals(const Ray &r, double tMin, double tMax, double *lo, double *hi,
                             int maxCount) const {
    HitList cross;
    clip_->AllIntersections(r, tMin, tMax, cross);
    cross.Sort();
    // Segment ends: tMin, the crossings, tMax. Each segment is tested at an interior point, which
    // also copes with tangent (double) crossings and with starting inside.
    double ends[HitList::kCapacity + 2];
    int m = 0;
    ends[m++] = tMin;
    for (const ShapeHit &h : cross)
        if (h.t > ends[m - 1]) ends[m++] = h.t;
    ends[m++] = tMax;
    int n = 0;
    for (int i = 0; i + 1 < m; ++i) {
        double a = ends[i], b = ends[i + 1];
        if (!(b > a)) continue;
        double mid =
            std::isfinite(b) ? 0.5 * (a + b) : (std::isfinite(a) ? a + 1 + std::abs(a) : 0);
        if (!clip_->Inside(r(mid))) continue;
        if (n > 0 && hi[n - 1] == a) {
            hi[n - 1] = b;  // merge across a tangent crossing
        } else if (n < maxCount) {
            lo[n] = a;
            hi[n] = b;
            ++n;
        }
    }
    return n;
}

std::optional<ShapeHit> Bounded::Intersect(const Ray &r, double tMin, double tMax) const {
    double lo[HitList::kCapacity], hi[HitList::kCapacity];
    int n = InsideIntervals(r, tMin, tMax, lo, hi, HitList::kCapacity);
    for (int i = 0; i < n; ++i) {
        // Interval ends are crossings of the bound: widen by nothing, the child's open interval
        // (lo, hi) is exactly the inside part.
        std::optional<ShapeHit> h = child_->Intersect(r, lo[i], hi[i]);
        if (h) return h;
    }
    return std::nullopt;
}

void Bounded::AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const {
    double lo[HitList::kCapacity], hi[HitList::kCapacity];
    int n = InsideIntervals(r, tMin, tMax, lo, hi, HitList::kCapacity);
    for (int i = 0; i < n; ++i) child_->AllIntersections(r, lo[i], hi[i], out);
}

Bounds3 RayBounded::Bounds() const {
    // POV-Ray gives a bounded object its bound's box; a hit outside it is still reported for
    // rays that reach the box, as POV-Ray reports it.
    return bound_->Bounds();
}

bool RayBounded::RayPasses(const Ray &r, double tMin) const {
    return bound_->Inside(r.o) || bound_->Intersect(r, tMin, kInf).has_value();
}

std::optional<ShapeHit> RayBounded::Intersect(const Ray &r, double tMin, double tMax) const {
    if (!RayPasses(r, tMin)) return std::nullopt;
    return child_->Intersect(r, tMin, tMax);
}

void RayBounded::AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const {
    if (RayPasses(r, tMin)) child_->AllIntersections(r, tMin, tMax, out);
}

}  // namespace zs
