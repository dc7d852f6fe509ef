// A bounding volume hierarchy over a scene's top-level shapes (median split on the longest axis of
// the centroids' bounds). Shapes with infinite bounds (planes, unbounded quadrics) are tested on
// every ray, outside the tree.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/shapes/shape.h"

namespace zs {

class Aggregate {
  public:
    Aggregate() = default;
    explicit Aggregate(std::vector<const Shape *> shapes);

    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const;
    bool Occluded(const Ray &r, double tMin, double tMax) const;
    Bounds3 FiniteBounds() const { return nodes_.empty() ? Bounds3() : nodes_[0].bounds; }
    size_t ShapeCount() const { return shapes_.size() + unbounded_.size(); }

  private:
    struct Node {
        Bounds3 bounds;
        int first = 0, count = 0;  // leaf: shapes_[first, first + count)
        int secondChild = -1;      // interior: the first child follows this node
        int axis = 0;
    };
    int Build(int first, int count);

    std::vector<const Shape *> shapes_;     // finite bounds, in tree order
    std::vector<Bounds3> shapeBounds_;
    std::vector<const Shape *> unbounded_;
    std::vector<Node> nodes_;
};

}  // namespace zs
