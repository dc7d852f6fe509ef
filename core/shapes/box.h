// Axis-aligned box. POV-Ray: `box { corner1, corner2 }` (any two opposite corners).
//   corner1  Point3  default <-1,-1,-1>
//   corner2  Point3  default <1,1,1>
// Inside is the open box; the normal is the outward normal of the face nearest the point.
#pragma once

#include "core/shapes/shape.h"

namespace zs {

class Box : public ObjectShape {
  public:
    Box(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
        const Point3 &corner1, const Point3 &corner2)
        : ObjectShape(renderFromObject, material, solver), box_(corner1, corner2) {}

  protected:
    Bounds3 ObjBounds() const override { return box_; }
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    // POV-Ray's cube map: the face's coordinates, normalised to the box, in a 4 × 3 cross (the
    // faces unmirrored seen from outside).
    void ObjUv(const Point3 &pObj, const Point3 &pRender, double *u, double *v) const override;
    double ObjError(const Point3 &p) const override;

  private:
    bool Crossings(const Ray &r, double *t0, double *t1) const;
    // The face nearest to p: axis and side (+1 for pMax).
    void NearestFace(const Point3 &p, int *axis, int *side, double *dist) const;
    Bounds3 box_;
};

}  // namespace zs
