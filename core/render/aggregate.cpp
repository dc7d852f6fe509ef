#include "core/render/aggregate.h"

#include <algorithm>
#include <cmath>

namespace zs {

namespace {

// Leaves hold at most this many shapes; a shape test costs far more than a box test here (a ray
// polynomial and a root search), so leaves stay small.
constexpr int kMaxLeafShapes = 2;
// Below this depth the split is the surface-area heuristic's; deeper, the median.
constexpr int kSahDepth = 40;
constexpr int kBins = 16;

bool HitBox(const Bounds3 &b, const RayReciprocal &rr, double lo, double hi) {
    return b.IntersectP(rr, &lo, &hi);
}

}  // namespace

Aggregate::Aggregate(std::vector<const Shape *> shapes, std::vector<uint8_t> masks) {
    std::vector<const Shape *> bounded;
    std::vector<Bounds3> boxes;
    std::vector<uint8_t> boundedMasks;
    for (size_t k = 0; k < shapes.size(); ++k) {
        const Shape *s = shapes[k];
        const uint8_t mask = k < masks.size() ? masks[k] : 0;
        Bounds3 b = s->Bounds();
        if (b.IsEmpty()) continue;
        if (!b.IsFinite()) {
            unbounded_.push_back(s);
            unboundedMasks_.push_back(mask);
        } else {
            bounded.push_back(s);
            boxes.push_back(b);
            boundedMasks.push_back(mask);
        }
    }
    if (boxes.empty()) return;
    Bvh bvh = BuildBvh(boxes, {kMaxLeafShapes, kBins, false, kSahDepth});
    nodes_ = std::move(bvh.nodes);
    depth_ = bvh.depth;
    shapes_.reserve(bvh.order.size());
    shapeBounds_.reserve(bvh.order.size());
    for (int i : bvh.order) {
        shapes_.push_back(bounded[size_t(i)]);
        shapeBounds_.push_back(boxes[size_t(i)]);
        masks_.push_back(boundedMasks[size_t(i)]);
    }
}

std::optional<ShapeHit> Aggregate::Intersect(const Ray &r, double tMin, double tMax,
                                             uint8_t skip) const {
    std::optional<ShapeHit> best;
    for (size_t k = 0; k < unbounded_.size(); ++k) {
        if (unboundedMasks_[k] & skip) continue;
        if (auto h = unbounded_[k]->Intersect(r, tMin, tMax)) {
            best = h;
            tMax = h->t;
        }
    }
    if (nodes_.empty()) return best;
    const RayReciprocal rr(r);
    const bool dirNeg[3] = {r.d.x < 0, r.d.y < 0, r.d.z < 0};
    TraverseBvh(
        nodes_, [&](const BvhNode &node) { return HitBox(node.bounds, rr, tMin, tMax); },
        [&](const BvhNode &node) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                if (masks_[i] & skip) continue;
                if (node.count > 1 && !HitBox(shapeBounds_[i], rr, tMin, tMax)) continue;
                if (auto h = shapes_[i]->Intersect(r, tMin, tMax)) {
                    best = h;
                    tMax = h->t;
                }
            }
            return false;
        },
        // The nearer child first.
        [&](const BvhNode &node) { return dirNeg[node.axis]; });
    return best;
}

bool Aggregate::Occluded(const Ray &r, double tMin, double tMax, const Shape **occluder,
                         uint8_t skip) const {
    auto blocks = [&](const Shape *s) {
        if (!s->Occluded(r, tMin, tMax)) return false;
        if (occluder) *occluder = s;
        return true;
    };
    for (size_t k = 0; k < unbounded_.size(); ++k)
        if (!(unboundedMasks_[k] & skip) && blocks(unbounded_[k])) return true;
    const RayReciprocal rr(r);
    bool blocked = false;
    TraverseBvh(
        nodes_, [&](const BvhNode &node) { return HitBox(node.bounds, rr, tMin, tMax); },
        [&](const BvhNode &node) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                if (masks_[i] & skip) continue;
                if (node.count > 1 && !HitBox(shapeBounds_[i], rr, tMin, tMax)) continue;
                if (blocks(shapes_[i])) return blocked = true;
            }
            return false;
        },
        // Any order finds a blocker; the second child first, as it always was, so the shadow
        // cache remembers the same blockers.
        [](const BvhNode &) { return true; });
    return blocked;
}

}  // namespace zs
