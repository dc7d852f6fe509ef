// The shape interface. A Shape answers ray queries in render space; most shapes are leaves derived
// from ObjectShape, which works in object space and owns the renderFromObject transform.
//
// Conventions for every shape:
//  - t is measured along the ray as given (its direction need not be unit length).
//  - Inside() is the implicit function's sign convention: F(p) < 0 (or the CSG combination) is
//    inside.
//  - Intersect() returns only t and the leaf that was hit; the normal and the error bound are
//    computed afterwards by leaf->Surface(), for the one hit that is kept.
//  - Nothing throws; a NaN is reported as a miss and counted in ThreadStats().nanMisses.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <optional>

#include "core/math/transform.h"
#include "core/math/vecmath.h"
#include "core/model/material.h"

namespace zs {

class RootSolver;
class Shape;

struct ShapeHit {
    double t;
    const Shape *leaf;  // the primitive whose surface was hit
};

struct SurfaceInteraction {
    Point3 p;       // render space
    Normal3 n;      // unit outward normal (direction of the gradient of F), not face-forwarded
    double pError;  // bound on the distance from p to the true surface, render space
    const Material *material;
    // Texture coordinates (POV-Ray's uv_mapping), for shapes that have them: meshes with uvs.
    bool hasUv = false;
    double u = 0, v = 0;
};

// Fixed-capacity list of crossings; no allocation per ray. Past capacity the farthest are dropped.
class HitList {
  public:
    static constexpr int kCapacity = 64;
    void Add(const ShapeHit &h);
    void Clear() { n_ = 0; }
    void Sort();  // ascending t
    int Size() const { return n_; }
    const ShapeHit &operator[](int i) const { return h_[i]; }
    const ShapeHit *begin() const { return h_.data(); }
    const ShapeHit *end() const { return h_.data() + n_; }

  private:
    std::array<ShapeHit, kCapacity> h_;
    int n_ = 0;
};

class Shape {
  public:
    virtual ~Shape() = default;

    // Render-space bounds; may be infinite (plane, cylinder, unbounded polynomial).
    virtual Bounds3 Bounds() const = 0;
    // Nearest crossing in (tMin, tMax).
    virtual std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const = 0;
    // Any crossing in (tMin, tMax) (shadow rays). Default: Intersect().
    virtual bool Occluded(const Ray &r, double tMin, double tMax) const;
    // Every crossing in (tMin, tMax), appended to out (not necessarily sorted). CSG uses it.
    virtual void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const = 0;
    // Is the render-space point p inside (F < 0)?
    virtual bool Inside(const Point3 &p) const = 0;
    // Surface data at r(t), for a hit this leaf reported.
    virtual SurfaceInteraction Surface(const Ray &r, double t) const = 0;
    // Is the normal Surface() reports outward by construction, the direction out of Inside()
    // (the gradient of F)? False for a mesh, whose face normals follow its file's winding.
    virtual bool NormalFollowsInside() const { return true; }
};

// A primitive defined in its own object space. Subclasses implement the Obj* methods; this class
// transforms rays and results and attaches the material.
class ObjectShape : public Shape {
  public:
    ObjectShape(const Transform &renderFromObject, const Material *material,
                const RootSolver *solver)
        : renderFromObject_(renderFromObject), material_(material), solver_(solver) {}

    Bounds3 Bounds() const override;
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override;
    bool Occluded(const Ray &r, double tMin, double tMax) const override;
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override;
    bool Inside(const Point3 &p) const override;
    SurfaceInteraction Surface(const Ray &r, double t) const override;

    const Transform &RenderFromObject() const { return renderFromObject_; }
    const Material *GetMaterial() const { return material_; }
    const RootSolver *Solver() const { return solver_; }
    // Target error of a hit's distance along the ray, object-space units; 0 (the default): full
    // double precision. The scene's accuracy (render space) divided by the transform's stretch.
    void SetAccuracy(double objectSpaceDistance) { accuracy_ = objectSpaceDistance; }
    double Accuracy() const { return accuracy_; }

  protected:
    // Object space. The ray is the render-space ray mapped by objectFromRender, not renormalised,
    // so t means the same in both spaces.
    virtual Bounds3 ObjBounds() const = 0;
    // Nearest crossing. Default: ObjAllIntersections() with room for one, which is the whole job
    // for shapes that find their crossings in order and stop when full (sphere, box, blob,
    // isosurface); shapes with a cheaper nearest-only path override it.
    virtual std::optional<double> ObjIntersect(const Ray &r, double tMin, double tMax) const;
    // Writes the crossings' t in ascending order, at most maxCount (the nearest ones); returns how
    // many were written.
    virtual int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                    int maxCount) const = 0;
    virtual bool ObjInside(const Point3 &p) const = 0;
    // Gradient of F at p (need not be unit length; zero where F is singular).
    virtual Normal3 ObjGradient(const Point3 &p) const = 0;
    // POV-Ray's texture coordinates (its UVCoord, for uv_mapping) at p on the surface, object
    // space: the shapes with a mapping of their own (sphere, torus, box) override it. The default
    // is POV-Ray's for the others: the render-space point's x and y (Surface passes it).
    virtual void ObjUv(const Point3 &pObj, const Point3 &pRender, double *u, double *v) const {
        (void)pObj;
        *u = pRender.x;
        *v = pRender.y;
    }
    // Bound on the object-space distance from the computed p to the surface. Default: a few ulps of
    // the coordinates' magnitude, scaled by the ray's length.
    virtual double ObjError(const Point3 &p) const;
    // Copies the crossings t[0..n) that lie in (tMin, tMax) to ts (at most maxCount); returns how
    // many: the tail of ObjAllIntersections for shapes that compute all their crossings at once.
    static int KeepInRange(const double *t, int n, double tMin, double tMax, double *ts,
                           int maxCount);
    // The accuracy as a tolerance in t along the object-space ray r (0: full precision).
    double TTolerance(const Ray &r) const {
        return accuracy_ > 0 ? accuracy_ / std::sqrt(Dot(r.d, r.d)) : 0;
    }

  private:
    Transform renderFromObject_;
    const Material *material_;
    const RootSolver *solver_;
    double accuracy_ = 0;
};

}  // namespace zs
