// Isosurface F(p) = threshold of an expression (core/expr/expr.h) inside a box, intersected by
// interval arithmetic: the ray's segment in the box (cut further at caller-given planes through the
// origin, where F has kinks) is subdivided recursively; a piece whose interval enclosure of
// F(o + t d) excludes 0 is discarded, a piece on which the enclosure of dF/dt excludes 0 is
// monotone and holds a root exactly when its end values differ in sign, and that root is refined
// by Newton steps safeguarded by bisection. No Lipschitz constant is asked of the user.
// Source: D. Mitchell, "Robust ray intersection with interval arithmetic" (Graphics Interface
// 1990); A. Knoll et al., "Fast ray tracing of arbitrary implicit surfaces with interval and
// affine arithmetic" (CGF 2009).
// Guarantee: every sign change of F along the ray is found, except pairs of crossings closer than
// 2^-kMaxDepth of the segment's length (features thinner than that, or exact tangencies), and
// within kMaxPieces per segment (a plateau at the threshold exhausts it; never met in the scenes).
#pragma once

#include <memory>
#include <vector>

#include "core/expr/expr.h"
#include "core/shapes/shape.h"

namespace zs {

// Where an isosurface is searched: a box, or a sphere (box is then the sphere's bounding box).
// Closed (POV-Ray's default), the container's surface is drawn where F < threshold on it; `open`
// (POV-Ray's keyword) draws only F = threshold.
struct IsoContainer {
    Bounds3 box;
    bool sphere = false;
    Point3 center{0, 0, 0};
    double radius = 0;
    bool open = false;
};

class IsoSurface : public ObjectShape {
  public:
    static constexpr int kMaxDepth = 34;
    // Pieces examined per smooth segment before only sign changes are looked for (bounds the
    // time on plateaus where F equals the threshold).
    static constexpr int kMaxPieces = 2000;
    // The largest subdivision depth SetSubdivisionLimits accepts (the stack is a fixed array).
    static constexpr int kMaxDepthCap = 60;

    IsoSurface(const Transform &renderFromObject, const Material *material,
               const RootSolver *solver, std::shared_ptr<const ExprProgram> f, const Bounds3 &box,
               double threshold, std::vector<Vec3> splitNormals = {});
    IsoSurface(const Transform &renderFromObject, const Material *material,
               const RootSolver *solver, std::shared_ptr<const ExprProgram> f,
               const IsoContainer &container, double threshold,
               std::vector<Vec3> splitNormals = {});

    // The bounds on one ray's work (Limits::isoDepth, isoPieces); depth is clamped to
    // 1..kMaxDepthCap. A ray that reaches either is counted in Stats::isoLimitRays.
    void SetSubdivisionLimits(int maxDepth, int maxPieces);

    // Object-space crossings of the ray with tMin < t < tMax, ascending; stops after maxCount.
    int Crossings(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const;
    double Value(const Point3 &p) const { return (*f_)(p)-threshold_; }

  protected:
    Bounds3 ObjBounds() const override { return box_; }
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    double ObjError(const Point3 &p) const override;

  private:
    // Crossings in [a, b] along o + s d (s relative to the shifted origin).
    // tol: the accuracy in t (0: full precision).
    // *limited is set when the subdivision reached maxDepth_ or maxPieces_ undecided.
    int Search(const Point3 &o, const Vec3 &d, double a, double b, double *ss, int maxCount,
               double tol, bool *limited) const;
    // Cuts [*lo, *hi] to the ray's segment inside the container; false if nothing is left.
    bool ClipToContainer(const Ray &r, double *lo, double *hi) const;
    bool InContainer(const Point3 &p) const;
    double Refine(const Point3 &o, const Vec3 &d, double a, double b, bool insideAtA,
                  double tol) const;

    std::shared_ptr<const ExprProgram> f_;
    Bounds3 box_;
    IsoContainer container_;
    double threshold_;
    std::vector<Vec3> split_;
    int maxDepth_ = kMaxDepth, maxPieces_ = kMaxPieces;
};

}  // namespace zs
