#include "core/render/aggregate.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace zs {

namespace {

// Leaves hold at most this many shapes; a shape test costs far more than a box test here (a ray
// polynomial and a root search), so leaves stay small.
constexpr int kMaxLeafShapes = 2;
// Below this depth the split is the surface-area heuristic's; deeper, the median (which halves
// the count, so the tree's depth stays below kSahDepth + log2(N) and the traversal stack bounded).
constexpr int kSahDepth = 40;
constexpr int kStackSize = 128;
constexpr int kBins = 16;

double SurfaceArea(const Bounds3 &b) {
    if (b.IsEmpty()) return 0;
    Vec3 d = b.Diagonal();
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
}

bool HitBox(const Bounds3 &b, const RayReciprocal &rr, double lo, double hi) {
    return b.IntersectP(rr, &lo, &hi);
}

}  // namespace

Aggregate::Aggregate(std::vector<const Shape *> shapes) {
    std::vector<BuildItem> items;
    for (const Shape *s : shapes) {
        Bounds3 b = s->Bounds();
        if (b.IsEmpty()) continue;
        if (!b.IsFinite())
            unbounded_.push_back(s);
        else
            items.push_back({b, b.Centroid(), s});
    }
    if (items.empty()) return;
    shapes_.reserve(items.size());
    shapeBounds_.reserve(items.size());
    nodes_.reserve(2 * items.size());
    Build(items, 0, int(items.size()), 0);
}

int Aggregate::Build(std::vector<BuildItem> &items, int first, int count, int depth) {
    const int index = int(nodes_.size());
    nodes_.push_back({});
    depth_ = std::max(depth_, depth);
    Bounds3 bounds, centroids;
    for (int i = first; i < first + count; ++i) {
        bounds = Union(bounds, items[i].bounds);
        centroids = Union(centroids, items[i].centroid);
    }
    nodes_[index].bounds = bounds;
    Vec3 extent = centroids.Diagonal();
    int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    auto makeLeaf = [&] {
        nodes_[index].first = int(shapes_.size());
        nodes_[index].count = count;
        for (int i = first; i < first + count; ++i) {
            shapes_.push_back(items[i].shape);
            shapeBounds_.push_back(items[i].bounds);
        }
        return index;
    };
    if (count <= kMaxLeafShapes) return makeLeaf();

    auto begin = items.begin() + first, end = begin + count;
    int mid = -1;
    if (extent[axis] > 0 && depth < kSahDepth) {
        // Binned SAH: cost of a split ∝ N_left · area_left + N_right · area_right.
        struct Bin {
            int n = 0;
            Bounds3 b;
        } bins[kBins];
        const double lo = centroids.pMin[axis], scale = kBins / extent[axis];
        auto binOf = [&](const BuildItem &it) {
            return std::clamp(int((it.centroid[axis] - lo) * scale), 0, kBins - 1);
        };
        for (auto it = begin; it != end; ++it) {
            Bin &bin = bins[binOf(*it)];
            ++bin.n;
            bin.b = Union(bin.b, it->bounds);
        }
        double rightArea[kBins];
        int rightCount[kBins];
        Bounds3 acc;
        int n = 0;
        for (int i = kBins - 1; i > 0; --i) {
            acc = Union(acc, bins[i].b);
            n += bins[i].n;
            rightArea[i] = SurfaceArea(acc);
            rightCount[i] = n;
        }
        double best = kInf;
        int bestSplit = -1;
        acc = Bounds3();
        n = 0;
        for (int i = 1; i < kBins; ++i) {  // split between bins i - 1 and i
            acc = Union(acc, bins[i - 1].b);
            n += bins[i - 1].n;
            if (n == 0 || rightCount[i] == 0) continue;
            double cost = n * SurfaceArea(acc) + rightCount[i] * rightArea[i];
            if (cost < best) {
                best = cost;
                bestSplit = i;
            }
        }
        if (bestSplit > 0) {
            auto m = std::partition(begin, end,
                                    [&](const BuildItem &it) { return binOf(it) < bestSplit; });
            mid = int(m - items.begin());
        }
    }
    if (mid <= first || mid >= first + count) {
        // All centroids in one bin (or too deep): split at the median along the axis.
        mid = first + count / 2;
        std::nth_element(begin, items.begin() + mid, end,
                         [&](const BuildItem &a, const BuildItem &b) {
                             return a.centroid[axis] < b.centroid[axis];
                         });
    }
    nodes_[index].axis = axis;
    Build(items, first, mid - first, depth + 1);
    int second = Build(items, mid, first + count - mid, depth + 1);
    nodes_[index].secondChild = second;
    return index;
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
    int stack[kStackSize], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int index = stack[--top];
        const Node &node = nodes_[index];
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
            assert(top + 2 <= kStackSize);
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
    int stack[kStackSize], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const int index = stack[--top];
        const Node &node = nodes_[index];
        if (!HitBox(node.bounds, rr, tMin, tMax)) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i) {
                if (node.count > 1 && !HitBox(shapeBounds_[i], rr, tMin, tMax)) continue;
                if (blocks(shapes_[i])) return true;
            }
        } else {
            assert(top + 2 <= kStackSize);
            stack[top++] = index + 1;
            stack[top++] = node.secondChild;
        }
    }
    return false;
}

}  // namespace zs
