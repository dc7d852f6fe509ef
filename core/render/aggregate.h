// A bounding volume hierarchy over a scene's top-level shapes (core/math/bvh.h: binned
// surface-area heuristic, nodes in depth-first order), traversed nearer child first, with the
// ray's reciprocal direction computed once per traversal (pbrt-v4's BVHAggregate in spirit).
// Shapes with infinite bounds (planes, unbounded quadrics) are tested on every ray, outside the
// tree.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "core/math/bvh.h"
#include "core/shapes/shape.h"

namespace zs {

// POV-Ray's object flags, as bits of a shape's ray mask: a ray of a kind skips the shapes whose
// mask has its bit.
enum RayMask : uint8_t {
    kNoImage = 1,       // camera rays and the rays they refract into
    kNoReflection = 2,  // rays with a reflection on their path
    kNoShadow = 4,      // shadow rays
};

class Aggregate {
  public:
    Aggregate() = default;
    // masks: one RayMask per shape (empty: none).
    explicit Aggregate(std::vector<const Shape *> shapes, std::vector<uint8_t> masks = {});

    // skip: the RayMask bits of this ray's kind; shapes with one of them are not tested.
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax,
                                      uint8_t skip = 0) const;
    // Any hit in (tMin, tMax): stops at the first. *occluder, if given, receives the shape that
    // blocked the ray: the renderer tries it first on the next shadow ray to the same light.
    bool Occluded(const Ray &r, double tMin, double tMax, const Shape **occluder = nullptr,
                  uint8_t skip = 0) const;
    Bounds3 FiniteBounds() const { return nodes_.empty() ? Bounds3() : nodes_[0].bounds; }
    size_t ShapeCount() const { return shapes_.size() + unbounded_.size(); }
    // Deepest leaf (the root is depth 0); for tests and statistics.
    int Depth() const { return depth_; }

  private:
    std::vector<const Shape *> shapes_;  // finite bounds, in tree order
    std::vector<Bounds3> shapeBounds_;   // their render-space bounds, tested before the shape
    std::vector<const Shape *> unbounded_;
    std::vector<uint8_t> masks_, unboundedMasks_;  // RayMask per shape, as the two lists
    std::vector<BvhNode> nodes_;
    int depth_ = 0;
};

}  // namespace zs
