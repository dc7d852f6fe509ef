#include "core/render/aggregate.h"

#include <algorithm>
#include <numeric>

namespace zs {

Aggregate::Aggregate(std::vector<const Shape *> shapes) {
    for (const Shape *s : shapes) {
        Bounds3 b = s->Bounds();
        if (b.IsEmpty()) continue;
        if (!b.IsFinite()) {
            unbounded_.push_back(s);
        } else {
            shapes_.push_back(s);
            shapeBounds_.push_back(b);
        }
    }
    if (!shapes_.empty()) Build(0, int(shapes_.size()));
}

int Aggregate::Build(int first, int count) {
    int index = int(nodes_.size());
    nodes_.push_back({});
    Bounds3 bounds, centroids;
    for (int i = first; i < first + count; ++i) {
        bounds = Union(bounds, shapeBounds_[i]);
        centroids = Union(centroids, shapeBounds_[i].Centroid());
    }
    nodes_[index].bounds = bounds;
    if (count <= 2) {
        nodes_[index].first = first;
        nodes_[index].count = count;
        return index;
    }
    Vec3 extent = centroids.Diagonal();
    int axis = extent.x > extent.y ? (extent.x > extent.z ? 0 : 2) : (extent.y > extent.z ? 1 : 2);
    int mid = first + count / 2;
    // Sort shapes and their bounds together by centroid along the axis.
    std::vector<int> order(count);
    std::iota(order.begin(), order.end(), first);
    std::nth_element(order.begin(), order.begin() + (mid - first), order.end(), [&](int a, int b) {
        return shapeBounds_[a].Centroid()[axis] < shapeBounds_[b].Centroid()[axis];
    });
    std::vector<const Shape *> s(count);
    std::vector<Bounds3> sb(count);
    for (int i = 0; i < count; ++i) {
        s[i] = shapes_[order[i]];
        sb[i] = shapeBounds_[order[i]];
    }
    std::copy(s.begin(), s.end(), shapes_.begin() + first);
    std::copy(sb.begin(), sb.end(), shapeBounds_.begin() + first);
    nodes_[index].axis = axis;
    Build(first, mid - first);
    int second = Build(mid, first + count - mid);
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
    int stack[64], top = 0;
    stack[top++] = 0;
    bool dirNeg[3] = {r.d.x < 0, r.d.y < 0, r.d.z < 0};
    while (top > 0) {
        const Node &node = nodes_[stack[--top]];
        double t0 = tMin, t1 = tMax;
        if (!node.bounds.IntersectP(r, &t0, &t1)) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i)
                if (auto h = shapes_[i]->Intersect(r, tMin, tMax)) {
                    best = h;
                    tMax = h->t;
                }
        } else if (top < 62) {
            // Visit the nearer child first.
            int firstChild = int(&node - nodes_.data()) + 1;
            if (dirNeg[node.axis]) {
                stack[top++] = firstChild;
                stack[top++] = node.secondChild;
            } else {
                stack[top++] = node.secondChild;
                stack[top++] = firstChild;
            }
        }
    }
    return best;
}

bool Aggregate::Occluded(const Ray &r, double tMin, double tMax) const {
    for (const Shape *s : unbounded_)
        if (s->Occluded(r, tMin, tMax)) return true;
    if (nodes_.empty()) return false;
    int stack[64], top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node &node = nodes_[stack[--top]];
        double t0 = tMin, t1 = tMax;
        if (!node.bounds.IntersectP(r, &t0, &t1)) continue;
        if (node.count > 0) {
            for (int i = node.first; i < node.first + node.count; ++i)
                if (shapes_[i]->Occluded(r, tMin, tMax)) return true;
        } else if (top < 62) {
            stack[top++] = int(&node - nodes_.data()) + 1;
            stack[top++] = node.secondChild;
        }
    }
    return false;
}

}  // namespace zs
