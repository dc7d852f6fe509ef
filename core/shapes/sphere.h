// Sphere. POV-Ray: `sphere { center, radius }`.
//   center  Point3  default <0,0,0>
//   radius  double  default 1, > 0
// F(p) = |p - center|² - radius², inside < 0. Closed form (no solver), conditioned at the point of
// the ray nearest to the centre.
#pragma once

#include "core/shapes/shape.h"

namespace zs {

class Sphere : public ObjectShape {
  public:
    Sphere(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
           const Point3 &center, double radius)
        : ObjectShape(renderFromObject, material, solver), center_(center), radius_(radius) {}

  protected:
    Bounds3 ObjBounds() const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    // POV-Ray's: u the longitude from +x towards +z over 2π, v = 1/2 + latitude/π.
    void ObjUv(const Point3 &pObj, const Point3 &pRender, double *u, double *v) const override;
    double ObjError(const Point3 &p) const override;

  private:
    // Both crossings, t0 <= t1; false if the ray misses.
    bool Crossings(const Ray &r, double *t0, double *t1) const;
    Point3 center_;
    double radius_;
};

}  // namespace zs
