// Metaballs: a potential field over skeletal components (kernels in kernels.h).
//   kernel     pov | blender | wyvill | nishimura | gaussian | inverse_square   (default pov)
//   blend      sum | max | min    (default sum)
//   threshold  > 0, default 1 (POV-Ray's); the surface is field = threshold, inside above it
//   components point | segment | triangle | ellipsoid | plane | cube, each with radius R > 0 and
//              strength s ≠ 0 (negative carves). POV-Ray: blob { sphere / cylinder }; Blender:
//              metaball elements BALL, CAPSULE, PLANE, CUBE, ELLIPSOID.
// Along a ray each component's r² is piecewise quadratic in t: the pieces split where the
// closest feature changes (segment ends, triangle Voronoi planes, Blender's clamping planes),
// and every piece is r² = |A(p(t) − c)|² for a fixed matrix A and point c.
// Intersection:
//  - sum blend with the pov, blender or wyvill kernel: exact. Events (piece enter/exit) are
//    sorted; each interval between events gets the polynomial of the pieces active on it (degree
//    4 or 6), built at the interval's start; intervals whose Bernstein coefficients of
//    field − T share a sign are rejected; the rest go to the root solver.
//  - every other case (nishimura, gaussian, inverse_square, max/min blends, BlobTree): certified
//    Lipschitz subdivision (after Galin et al. 2020, segment tracing): on [a, b] with slope bound
//    L = Σ maxslope_i·|A_i d| over the pieces overlapping it, no root exists if
//    |g(a)| + |g(b)| > L(b − a) (g = field − T); otherwise split. Every sign change is found;
//    a tangential touch whose excursion beyond T is below L·ε (ε = 1e-7 of the segment) can be
//    missed.
//  - gaussian and inverse_square have infinite support: each component is cut off where its
//    value is 1e-4·T/N (N components) and shifted to stay continuous, so the rendered field is
//    within 1e-4·T of the true one everywhere. Inverse-square values are capped at ±2T (exact
//    for positive components: a point above T from one component is inside regardless).
// A BVH over the supports limits each ray to the components it touches.
#pragma once

#include <memory>
#include <vector>

#include "core/math/bvh.h"
#include "core/model/blob_desc.h"
#include "core/shapes/kernels.h"
#include "core/shapes/shape.h"

namespace zs {

// r² = Σ_j (rows[j] · (p − c))² on one piece.
struct BlobFeature {
    Vec3 rows[3];
    int nRows = 0;
    Point3 c;
    double R2(const Point3 &p) const {
        Vec3 w = p - c;
        double s = 0;
        for (int j = 0; j < nRows; ++j) s += Kernel::Sq(Dot(rows[j], w));
        return s;
    }
    // ∇r² = 2 Σ rows_j (rows_j · (p − c)).
    Vec3 GradR2(const Point3 &p) const {
        Vec3 w = p - c, g;
        for (int j = 0; j < nRows; ++j) g += rows[j] * (2 * Dot(rows[j], w));
        return g;
    }
};

// One skeletal component, prepared for rendering.
class BlobPrimitive {
  public:
    BlobPrimitive(const BlobComponentDesc &d, const Kernel &k);
    const Kernel &K() const { return k_; }
    const Bounds3 &SupportBounds() const { return bounds_; }
    // The closest feature of the skeleton to p.
    BlobFeature FeatureAt(const Point3 &p) const;
    double Value(const Point3 &p) const { return k_.Value(FeatureAt(p).R2(p)); }
    Vec3 Gradient(const Point3 &p) const {
        BlobFeature f = FeatureAt(p);
        return f.GradR2(p) * k_.DerivR2(f.R2(p));
    }
    // Times where the closest feature may change along r (planes crossed), in (t0, t1), sorted;
    // returns the count (at most kMaxBreaks).
    static constexpr int kMaxBreaks = 9;
    int Breaks(const Ray &r, double t0, double t1, double *ts) const;

  private:
    BlobComponentDesc::Type type_;
    Point3 a_, b_, c_;
    Vec3 frame_[3];  // rows of the inverse rotation (frame axes in object space)
    Vec3 size_;
    Kernel k_;
    Bounds3 bounds_;
    // Planes n·p = d where the closest feature changes.
    Vec3 planeN_[kMaxBreaks];
    double planeD_[kMaxBreaks];
    int nPlanes_ = 0;
    Vec3 triN_;  // triangle normal (unit)
    // The lines through the segment or the triangle's edges (edge i from vertex i), made once.
    BlobFeature line_[3];
};

// A piece of one component's support along a ray: t in [t0, t1], with its feature.
struct BlobPiece {
    double t0, t1;
    int prim;
    BlobFeature f;
};

// The components' supports in a hierarchy (core/math/bvh.h, median splits: the supports are
// alike in size), visited in a fixed order: the field sums them in that order.
class BlobBvh {
  public:
    void Build(const std::vector<Bounds3> &boxes);
    // Calls visit(i) for every box the ray meets in [t0, t1].
    template <typename F>
    void Traverse(const RayReciprocal &r, double t0, double t1, F &&visit) const;
    // Calls visit(i) for every box that holds p.
    template <typename F>
    void Query(const Point3 &p, F &&visit) const;

  private:
    Bvh bvh_;
};

// POV-Ray's textures per component (Blob::Determine_Textures): at a point, each component whose
// field there is not zero weighs |that field|, with its own texture or, without one, the blob's;
// the weights are normalised to sum to 1. The components are the blob's at build time.
class BlobTextures final : public TextureBlend {
  public:
    // textures[i]: component i's (the blob's own where it has none), as BuildObjects placed them.
    BlobTextures(const Transform &renderFromObject, const BlobDesc &desc,
                 std::vector<const Material *> textures);
    void At(const Point3 &p, std::vector<WeightedTexture> &out) const override;

  private:
    Transform renderFromObject_;
    std::vector<BlobPrimitive> prims_;
    std::vector<const Material *> textures_;
    BlobBvh bvh_;
};

// The field's evaluation interface shared by Blob and BlobTree for the Lipschitz tracer.
class Blob : public ObjectShape {
  public:
    Blob(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
         const BlobDesc &desc);

    double Field(const Point3 &pObj) const;
    Vec3 FieldGradient(const Point3 &pObj) const;
    double Threshold() const { return threshold_; }
    bool Exact() const { return exact_; }
    int ComponentCount() const { return int(prims_.size()); }
    // Pieces of every component the ray touches in [t0, t1], unsorted; for tests.
    void Pieces(const Ray &rObj, double t0, double t1, std::vector<BlobPiece> &out) const;

  protected:
    Bounds3 ObjBounds() const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;
    double ObjError(const Point3 &p) const override;

  private:
    int Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const;
    int ExactRoots(const Ray &r, const std::vector<BlobPiece> &pieces, double tMin, double tMax,
                   double *ts, int maxCount) const;
    int LipschitzRoots(const Ray &r, const std::vector<BlobPiece> &pieces, double tMin, double tMax,
                       double *ts, int maxCount) const;
    std::vector<BlobPrimitive> prims_;
    BlobBvh bvh_;
    Bounds3 surfBounds_;     // where the surface can be
    double maxSupport_ = 0;  // largest support box side
    BlobBlend blend_;
    double threshold_;
    bool exact_;
};

// Appends the pieces of one primitive's support along r within [t0, t1].
// rr: r's reciprocal direction.
void AppendPieces(const BlobPrimitive &p, int index, const Ray &r, const RayReciprocal &rr,
                  double t0, double t1, std::vector<BlobPiece> &out);

// Bound on |d/dt k(r²(t))| for one piece on [a, b] (local: uses the piece's least r there).
double PieceSlope(const Kernel &k, const BlobPiece &pc, const Ray &r, double a, double b);

// Bernstein coefficients of p (power basis, coef[i] · u^i) on u ∈ [0, len] share one strict sign:
// then p has no root there (the convex-hull property).
bool BernsteinSameSign(const double *coef, int degree, double len);

// Certified first-roots search for g on [lo, hi] given a slope bound callback; shared by Blob
// and BlobTree. g(t) and bound(a, b) ≥ sup |g'| on [a, b].
template <typename G, typename B>
int LipschitzSearch(G &&g, B &&bound, double lo, double hi, double *ts, int maxCount);

// BlobTree: leaves are skeletal primitives; nodes blend (sum), union (max), intersect (min),
// subtract. Intersection by the Lipschitz tracer; no BVH (trees are small).
class BlobTree : public ObjectShape {
  public:
    BlobTree(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
             const BlobTreeDesc &desc);
    double Field(const Point3 &pObj) const;

  protected:
    Bounds3 ObjBounds() const override;
    int ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                            int maxCount) const override;
    bool ObjInside(const Point3 &p) const override;
    Normal3 ObjGradient(const Point3 &p) const override;

  private:
    struct Node {
        BlobTreeNodeDesc::Op op;
        int prim = -1;
        std::vector<int> children;
    };
    int Add(const BlobTreeNodeDesc &d);
    // The node's field at p, and its gradient if grad (the active branch's, at max/min nodes).
    double Eval(int node, const Point3 &p, Vec3 *grad) const;
    // Slope bound of the node along the ray on [a, b] (PieceSlope at the leaves).
    double Bound(int node, const std::vector<BlobPiece> &pieces, const Ray &r, double a,
                 double b) const;
    int Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const;
    std::vector<BlobPrimitive> prims_;
    std::vector<Node> nodes_;
    double threshold_;
    Bounds3 bounds_;
};

}  // namespace zs
