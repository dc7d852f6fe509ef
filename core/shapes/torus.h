// Torus around the y axis. POV-Ray: `torus { major, minor }` (3.7.1 adds the spindle keywords).
//   major   double  default 1, > 0: distance from the y axis to the tube's centre circle
//   minor   double  default 0.25, > 0: tube radius
//   sheets  TorusDesc::Sheets  default Outer; only matters for a spindle torus (minor > major):
//           Outer = the outer sheet only (3.7.1's `difference`-free default look, f_torus),
//           Inner = the lemon only, Both = the full quartic as POV-Ray 3.7.0 draws it.
// F = (|p|² − R² − r²)² + 4R²(y² − r²) = f_out · f_in with f_out = (ρ−R)² + y² − r² and
// f_in = (ρ+R)² + y² − r², ρ = √(x²+z²). Inside: f_out < 0 (Outer), f_in < 0 (Inner), F < 0
// (Both: the apple minus the lemon). Ring (r < R) and horn (r = R) tori have f_in >= 0, so every
// choice gives the same ring.
#pragma once

#include "core/model/primitive_desc.h"
#include "core/poly/polynomial.h"
#include "core/shapes/ray_condition.h"
#include "core/shapes/shape.h"

namespace zs {

class Torus : public ObjectShape {
  public:
    using Sheets = TorusDesc::Sheets;
    Torus(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
          double major, double minor, Sheets sheets = Sheets::Outer);

    bool IsSpindle() const { return minor_ > major_; }
    Sheets GetSheets() const { return sheets_; }

  protected:
    Bounds3 ObjBounds() const override;
    std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    // POV-Ray's: u the angle around y (1 − (atan2(z, x) + π)/2π), v the angle around the tube
    // ((atan2(y, ρ − R) + π)/2π, ρ the distance from the y axis).
    void ObjUv(const Point3 &pObj, const Point3 &pRender, double *u, double *v) const override;
    double ObjError(const Point3 &p) const override;

  private:
    double FOuter(const Point3 &p) const;
    double FInner(const Point3 &p) const;
    double FFull(const Point3 &p) const;
    // Does a root at p belong to a sheet that is drawn?
    bool Keep(const Point3 &p) const;
    // The ray's quartic in s = t - seg->shift; false if the ray misses the bounds.
    bool Quartic(const Ray &r, double tMin, double tMax, RaySegment *seg, Polynomial *p) const;
    int Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const;
    double major_, minor_;
    Sheets sheets_;
};

}  // namespace zs
