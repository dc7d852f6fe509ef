// Plane. POV-Ray: `plane { normal, distance }`.
//   normal    Vec3    default <0,1,0>, non-zero (not normalised here; POV-Ray normalises it and
//                     scales distance by the same factor, which describes the same set)
//   distance  double  default 0
// normal · p = distance is the surface; inside is normal · p < distance. Bounds are infinite.
#pragma once

#include "core/shapes/shape.h"

namespace zs {

class Plane : public ObjectShape {
  public:
    Plane(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
          const Vec3 &normal, double distance)
        : ObjectShape(renderFromObject, material, solver), normal_(normal), distance_(distance) {}

  protected:
    Bounds3 ObjBounds() const override { return Bounds3::Infinite(); }
    std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override { return Dot(normal_, p) < distance_; }
    Normal3 ObjGradient(const Point3 &) const override { return normal_; }
    double ObjError(const Point3 &p) const override;

  private:
    Vec3 normal_;
    double distance_;
};

}  // namespace zs
