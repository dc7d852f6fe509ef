#include "core/render/aggregate.h"

#include <algorithm>
#include <cassert>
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

Aggregate::Aggregate(std::vector<const Shape *> shapes) {
    std::vector<const Shape *> bounded;
    std::vector<Bounds3> boxes;
    for (const Shape *s : shapes) {
        Bounds3 b = s->Bounds();
        if (b.IsEmpty()) continue;
        if (!b.IsFinite()) {
            unbounded_.push_back(s);
        } else {
            bounded.push_back(s);
            boxes.push_back(b);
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
    }
}

std::optional<ShapeHit> Aggregate::Intersect(const Ray &r, double tMin, double tMax) const {
    std::optional<ShapeHit> best;
    for (const Shape *s : unbounded_)
        if (auto h = s->Intersect(r, tMin, tMax)) {
            best = h;
            tMax = h->t;
        }
    if (nodes_.empty()) return best;
    const RayReciprocal rr(r);
    const bool dirNeg[3] = {r.d.x < 0, r.d.y < 0, r.d.z < 0};
    int stack[kBvhStackSize], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int index = stack[--top];
        const BvhNode &node = nodes_[index];
        if (!HitBox(node.bounds, rr, tMin, tMax)) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                if (node.count > 1 && !HitBox(shapeBounds_[i], rr, tMin, tMax)) continue;
                if (auto h = shapes_[i]->Intersect(r, tMin, tMax)) {
                    best = h;
                    tMax = h->t;
                }
            }
        } else {
            assert(top + 2 <= kBvhStackSize);
            // Visit the nearer child first (pushed last).
            if (dirNeg[node.axis]) {
                stack[top++] = index + 1;
                stack[top++] = node.secondChild;
            } else {
                stack[top++] = node.secondChild;
                stack[top++] = index + 1;
            }
        }
    }
    return best;
}

bool Aggregate::Occluded(const Ray &r, double tMin, double tMax, const Shape **occluder) const {
    auto blocks = [&](const Shape *s) {
        if (!s->Occluded(r, tMin, tMax)) return false;
        if (occluder) *occluder = s;
        return true;
    };
    for (const Shape *s : unbounded_)
        if (blocks(s)) return true;
    if (nodes_.empty()) return false;
    const RayReciprocal rr(r);
    int stack[kBvhStackSize], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int index = stack[--top];
        const BvhNode &node = nodes_[index];
        if (!HitBox(node.bounds, rr, tMin, tMax)) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                if (node.count > 1 && !HitBox(shapeBounds_[i], rr, tMin, tMax)) continue;
                if (blocks(shapes_[i])) return true;
            }
        } else {
            assert(top + 2 <= kBvhStackSize);
            stack[top++] = index + 1;
            stack[top++] = node.secondChild;
        }
    }
    return false;
}

}  // namespace zs
