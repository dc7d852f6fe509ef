// Constructive solid geometry over Shapes. POV-Ray: `union`, `intersection`, `difference`, `merge`,
// `inverse`, `clipped_by`, `bounded_by`.
//   Csg(op, children)   union: every child's surface; intersection: the crossings of each child
//                       inside all the others; difference: the first child minus all the others;
//                       merge: a union without the surfaces inside other children.
//   Inverted(child)     swaps inside and outside; the surface is unchanged.
//   Clipped(child, by)  keeps the child's crossings inside `by`; inside = inside both (open cut).
//   Bounded(child, by)  as Clipped, and the child is searched only on the ray's inside intervals of
//                       `by`, so its solver gets the tight segment.
// POV-Ray's approach: collect every child's crossings (AllIntersections), keep those whose point
// passes the others' Inside() tests as the operation requires. Hits report the leaf primitive,
// whose Surface() gives its own outward normal (renderers face-forward it).
#pragma once

#include <memory>
#include <vector>

#include "core/shapes/shape.h"

namespace zs {

class Csg : public Shape {
  public:
    enum class Op { Union, Intersection, Difference, Merge };
    Csg(Op op, std::vector<std::unique_ptr<Shape>> children);

    Op GetOp() const { return op_; }
    const std::vector<std::unique_ptr<Shape>> &Children() const { return children_; }

    Bounds3 Bounds() const override { return bounds_; }
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override;
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override;
    bool Inside(const Point3 &p) const override;
    SurfaceInteraction Surface(const Ray &r, double t) const override;

  private:
    // Is a crossing of child i at p part of the result's surface?
    bool KeepCrossing(int i, const Point3 &p) const;
    // The crossings of every child, sorted, with the child index; returns the count.
    int Gather(const Ray &r, double tMin, double tMax, HitList &all, int *owner) const;
    Op op_;
    std::vector<std::unique_ptr<Shape>> children_;
    Bounds3 bounds_;
};

class Inverted : public Shape {
  public:
    explicit Inverted(std::unique_ptr<Shape> child) : child_(std::move(child)) {}
    // The inside of an inverted object is unbounded.
    Bounds3 Bounds() const override { return Bounds3::Infinite(); }
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override {
        return child_->Intersect(r, tMin, tMax);
    }
    bool Occluded(const Ray &r, double tMin, double tMax) const override {
        return child_->Occluded(r, tMin, tMax);
    }
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override {
        child_->AllIntersections(r, tMin, tMax, out);
    }
    bool Inside(const Point3 &p) const override { return !child_->Inside(p); }
    SurfaceInteraction Surface(const Ray &r, double t) const override {
        return child_->Surface(r, t);
    }
    const Shape &Child() const { return *child_; }

  private:
    std::unique_ptr<Shape> child_;
};

class Clipped : public Shape {
  public:
    Clipped(std::unique_ptr<Shape> child, std::unique_ptr<Shape> clip);
    Bounds3 Bounds() const override;
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override;
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override;
    bool Inside(const Point3 &p) const override;
    SurfaceInteraction Surface(const Ray &r, double t) const override;

  protected:
    std::unique_ptr<Shape> child_, clip_;
};

class Bounded : public Clipped {
  public:
    Bounded(std::unique_ptr<Shape> child, std::unique_ptr<Shape> bound)
        : Clipped(std::move(child), std::move(bound)) {}
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override;
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override;

    // The ray's parameter intervals inside the bound within (tMin, tMax), ascending; returns the
    // count (at most maxCount; pairs in lo[i], hi[i]).
    int InsideIntervals(const Ray &r, double tMin, double tMax, double *lo, double *hi,
                        int maxCount) const;
};

// POV-Ray's bounded_by (ObjectDesc::BoundMode::Ray): a ray tests the child only if it hits the
// bound somewhere along (tMin, ∞) or starts inside it; the child is not clipped, and its inside
// test ignores the bound (POV-Ray's Inside_Object looks at clips only).
class RayBounded : public Shape {
  public:
    RayBounded(std::unique_ptr<Shape> child, std::unique_ptr<Shape> bound)
        : child_(std::move(child)), bound_(std::move(bound)) {}
    Bounds3 Bounds() const override;
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override;
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override;
    bool Inside(const Point3 &p) const override { return child_->Inside(p); }
    SurfaceInteraction Surface(const Ray &r, double t) const override {
        return child_->Surface(r, t);
    }

  private:
    bool RayPasses(const Ray &r, double tMin) const;
    std::unique_ptr<Shape> child_, bound_;
};

}  // namespace zs
