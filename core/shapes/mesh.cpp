#include "core/shapes/mesh.h"

#include <algorithm>
#include <cmath>

#include "core/math/bvh.h"
#include "core/math/stats.h"

// Compiled with -ffp-contract=off (CMakeLists.txt): the watertight test relies on the edge
// functions of a shared edge being exact negatives, which a fused multiply-add would break.

namespace zs {

namespace {

constexpr BvhOptions kBvhOptions{/*maxLeaf=*/4, /*bins=*/12, /*allAxes=*/true, /*sahDepth=*/64};

float RoundDown(double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -INFINITY) : f;
}
float RoundUp(double x) {
    float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, INFINITY) : f;
}

int MaxAxis(const Vec3 &d) { return d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2); }

bool BoxHit(const Mesh::Node &n, const Point3 &o, const Vec3 &inv, double tMin, double tMax) {
    for (int a = 0; a < 3; ++a) {
        double tNear = (n.lo[a] - o[a]) * inv[a];
        double tFar = (n.hi[a] - o[a]) * inv[a];
        if (tNear > tFar) std::swap(tNear, tFar);
        tFar *= 1 + 2 * Gamma(3);  // conservative, as in pbrt
        // A NaN (origin on a slab plane of a parallel ray) leaves the interval as it is.
        if (tNear > tMin) tMin = tNear;
        if (tFar < tMax) tMax = tFar;
    }
    return tMin <= tMax;
}

// Is the edge function e (exact sign) on the inside, for a triangle of determinant sign `pos`?
// e == 0 (the crossing is on the edge or a vertex): decided as if the crossing point were moved by
// (eps1, eps2), eps2 << eps1, in the sheared plane, so that exactly one of the triangles around a
// shared edge or vertex owns it. (ex, ey) is the edge's direction in that plane.
inline bool EdgeInside(double e, double ex, double ey, bool pos) {
    if (e != 0) return (e > 0) == pos;
    if (ex == 0 && ey == 0) return false;
    return (ey > 0 || (ey == 0 && ex < 0)) == pos;
}

// The last hit found by Intersect on this thread, so that Surface() need not search again.
struct LastHit {
    const Mesh *mesh = nullptr;
    Ray r;
    double t = 0;
    int tri = -1;
};
thread_local LastHit tLastHit;

}  // namespace

// Watertight ray-triangle intersection (Woop, Benthin & Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013): shear so the ray is +z through the origin, then 2D edge
// functions. Their signs here are exact (a zero is recomputed with Kahan's difference of
// products), so the test is an exact predicate on the sheared vertices, which depend only on the
// vertex and the ray: triangles sharing an edge agree on it.
class Mesh::RayTest {
  public:
    explicit RayTest(const Ray &r) : o_(r.o) {
        // The axes as members (a load at an offset per vertex coordinate).
        const int z = MaxAxis(Abs(r.d));
        kz_ = kVec3Axes[z];
        kx_ = kVec3Axes[(z + 1) % 3];
        ky_ = kVec3Axes[(z + 2) % 3];
        const double dz = r.d.*kz_;
        sx_ = r.d.*kx_ / dz;
        sy_ = r.d.*ky_ / dz;
        sz_ = 1 / dz;
    }

    // Crossing in (tMin, tMax): its t, and optionally the barycentrics of a, b, c.
    bool Hit(const Point3 &a, const Point3 &b, const Point3 &c, double tMin, double tMax, double *t,
             double *bary = nullptr) const {
        Vec3 A = a - o_, B = b - o_, C = c - o_;
        double ax = A.*kx_ - sx_ * A.*kz_, ay = A.*ky_ - sy_ * A.*kz_;
        double bx = B.*kx_ - sx_ * B.*kz_, by = B.*ky_ - sy_ * B.*kz_;
        double cx = C.*kx_ - sx_ * C.*kz_, cy = C.*ky_ - sy_ * C.*kz_;
        // Rounded products keep the sign or give zero; a zero gets the exact sign.
        double u = cx * by - cy * bx;
        double v = ax * cy - ay * cx;
        double w = bx * ay - by * ax;
        if (u == 0) u = DifferenceOfProducts(cx, by, cy, bx);
        if (v == 0) v = DifferenceOfProducts(ax, cy, ay, cx);
        if (w == 0) w = DifferenceOfProducts(bx, ay, by, ax);
        double det = u + v + w;
        if (!(det != 0) || std::isnan(det)) return false;
        bool pos = det > 0;
        if (!EdgeInside(u, cx - bx, cy - by, pos) || !EdgeInside(v, ax - cx, ay - cy, pos) ||
            !EdgeInside(w, bx - ax, by - ay, pos))
            return false;
        double tHit = (u * (sz_ * A.*kz_) + v * (sz_ * B.*kz_) + w * (sz_ * C.*kz_)) / det;
        if (!(tHit > tMin && tHit < tMax)) return false;
        *t = tHit;
        if (bary) {
            bary[0] = u / det;
            bary[1] = v / det;
            bary[2] = w / det;
        }
        return true;
    }

  private:
    Point3 o_;
    double Vec3::*kx_, Vec3::*ky_, Vec3::*kz_;
    double sx_, sy_, sz_;
};

Mesh::Mesh(const Transform &renderFromObject, const Material *material,
           std::shared_ptr<const MeshData> data)
    : material_(material) {
    if (!data) return;
    const int nv = static_cast<int>(data->vertices.size());
    p_.reserve(nv);
    for (const Point3 &v : data->vertices) p_.push_back(renderFromObject.ApplyPoint(v));
    if (nv > 0 && static_cast<int>(data->normals.size()) == nv) {
        n_.reserve(nv);
        for (const Normal3 &nn : data->normals) {
            Normal3 m = renderFromObject.ApplyNormal(nn);
            double len = Length(m);
            n_.push_back(len > 0 && std::isfinite(len) ? m / len : Normal3());
        }
    }
    // A mirroring transform turns (b - a) x (c - a) inwards: swap the winding to keep it outward.
    const Matrix4 &m = renderFromObject.GetMatrix();
    double det3 = m.m[0][0] * (m.m[1][1] * m.m[2][2] - m.m[1][2] * m.m[2][1]) -
                  m.m[0][1] * (m.m[1][0] * m.m[2][2] - m.m[1][2] * m.m[2][0]) +
                  m.m[0][2] * (m.m[1][0] * m.m[2][1] - m.m[1][1] * m.m[2][0]);
    bool mirror = det3 < 0;
    mirrored_ = mirror;

    // Triangles with an index out of range or a non-finite vertex are dropped.
    std::vector<Tri> tris;
    std::vector<Bounds3> boxes;
    tris.reserve(data->triangles.size());
    boxes.reserve(data->triangles.size());
    const bool uvs = !data->uvs.empty() && data->uvs.size() == data->triangles.size();
    std::vector<uint32_t> source;  // each kept triangle's index in data (its uvs)
    for (size_t k = 0; k < data->triangles.size(); ++k) {
        const std::array<int, 3> &t = data->triangles[k];
        bool ok = true;
        for (int i : t) ok = ok && i >= 0 && i < nv && IsFinite(p_[i]);
        if (!ok) continue;
        Tri tri{{static_cast<uint32_t>(t[0]), static_cast<uint32_t>(t[1]),
                 static_cast<uint32_t>(t[2])}};
        // Swapped corners keep their texture coordinates (Surface swaps them back).
        if (mirror) std::swap(tri.v[1], tri.v[2]);
        boxes.push_back(Union(Bounds3(p_[tri.v[0]], p_[tri.v[1]]), p_[tri.v[2]]));
        tris.push_back(tri);
        if (uvs) source.push_back(static_cast<uint32_t>(k));
    }
    if (boxes.empty()) return;
    // The shared builder's nodes, stored as 32-byte nodes with float boxes rounded outwards.
    const Bvh bvh = BuildBvh(boxes, kBvhOptions);
    nodes_.reserve(bvh.nodes.size());
    for (const BvhNode &b : bvh.nodes) {
        Node n{};
        for (int a = 0; a < 3; ++a) {
            n.lo[a] = RoundDown(b.bounds.pMin[a]);
            n.hi[a] = RoundUp(b.bounds.pMax[a]);
        }
        const bool leaf = b.count > 0;
        n.offset = static_cast<uint32_t>(leaf ? b.first : b.secondChild);
        n.count = static_cast<uint16_t>(b.count);
        n.axis = static_cast<uint8_t>(leaf ? 0 : b.axis);
        nodes_.push_back(n);
    }
    tris_.reserve(bvh.order.size());
    for (int i : bvh.order) tris_.push_back(tris[size_t(i)]);
    if (uvs) {
        uvs_.reserve(bvh.order.size());
        for (int i : bvh.order) uvs_.push_back(data->uvs[source[size_t(i)]]);
    }
}

size_t Mesh::MemoryBytes() const {
    return p_.size() * sizeof(Point3) + n_.size() * sizeof(Normal3) + tris_.size() * sizeof(Tri) +
           nodes_.size() * sizeof(Node) + uvs_.size() * sizeof(uvs_[0]);
}

Bounds3 Mesh::Bounds() const {
    if (nodes_.empty()) return Bounds3();
    const Node &n = nodes_[0];
    return Bounds3({n.lo[0], n.lo[1], n.lo[2]}, {n.hi[0], n.hi[1], n.hi[2]});
}

template <typename F>
void Mesh::Traverse(const Ray &r, double tMin, double tMax, F &&f) const {
    if (nodes_.empty()) return;
    if (!IsFinite(r.o) || !IsFinite(r.d) || std::isnan(tMin) || std::isnan(tMax)) {
        ++ThreadStats().nanMisses;
        return;
    }
    if (r.d.x == 0 && r.d.y == 0 && r.d.z == 0) return;
    RayTest test(r);
    Vec3 inv(1 / r.d.x, 1 / r.d.y, 1 / r.d.z);
    const bool neg[3] = {inv.x < 0, inv.y < 0, inv.z < 0};
    uint32_t stack[kBvhStackSize];
    int sp = 0;
    uint32_t cur = 0;
    for (;;) {
        const Node &node = nodes_[cur];
        if (BoxHit(node, r.o, inv, tMin, tMax)) {
            if (node.count == 0) {
                // Interior: visit the child nearer the origin along the split axis first.
                if (neg[node.axis]) {
                    stack[sp++] = cur + 1;
                    cur = node.offset;
                } else {
                    stack[sp++] = node.offset;
                    cur = cur + 1;
                }
                continue;
            }
            for (uint32_t k = node.offset; k < node.offset + node.count; ++k) {
                const Tri &tri = tris_[k];
                double t;
                if (test.Hit(p_[tri.v[0]], p_[tri.v[1]], p_[tri.v[2]], tMin, tMax, &t)) {
                    if (!f(static_cast<int>(k), t, tMax)) return;
                }
            }
        }
        if (sp == 0) return;
        cur = stack[--sp];
    }
}

std::optional<ShapeHit> Mesh::Intersect(const Ray &r, double tMin, double tMax) const {
    int best = -1;
    double tBest = 0;
    Traverse(r, tMin, tMax, [&](int k, double t, double &tFar) {
        best = k;
        tBest = t;
        tFar = t;
        return true;
    });
    if (best < 0) return std::nullopt;
    tLastHit = {this, r, tBest, best};
    return ShapeHit{tBest, this};
}

bool Mesh::Occluded(const Ray &r, double tMin, double tMax) const {
    bool hit = false;
    Traverse(r, tMin, tMax, [&](int, double, double &) {
        hit = true;
        return false;
    });
    return hit;
}

void Mesh::AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const {
    HitList mine;  // keeps the nearest kCapacity
    Traverse(r, tMin, tMax, [&](int, double t, double &) {
        mine.Add({t, this});
        return true;
    });
    mine.Sort();
    for (const ShapeHit &h : mine) out.Add(h);
}

bool Mesh::Inside(const Point3 &p) const {
    // Parity of the crossings along +z (POV-Ray's default inside_vector).
    int count = 0;
    Traverse({p, {0, 0, 1}}, 0, kInf, [&](int, double, double &) {
        ++count;
        return true;
    });
    return count % 2 == 1;
}

int Mesh::FindTriangle(const Ray &r, double t) const {
    const LastHit &last = tLastHit;
    if (last.mesh == this && last.t == t && last.r.o == r.o && last.r.d == r.d) return last.tri;
    // Search a narrow window around t for the crossing nearest to it (CSG hands back any of the
    // crossings AllIntersections reported, which this reproduces exactly).
    double w = 1e-7 * std::abs(t) + 1e-12;
    int best = -1;
    double bestErr = kInf;
    Traverse(r, t - w, t + w, [&](int k, double tk, double &) {
        if (std::abs(tk - t) < bestErr) {
            bestErr = std::abs(tk - t);
            best = k;
        }
        return true;
    });
    return best;
}

SurfaceInteraction Mesh::Surface(const Ray &r, double t) const {
    int k = FindTriangle(r, t);
    if (k < 0) {
        // Not a crossing of this mesh (should not happen): a point on the ray facing it.
        Point3 p = r(t);
        return {p, -Normalize(r.d), Gamma(16) * MaxComponent(Abs(p)), material_};
    }
    const Tri &tri = tris_[k];
    const Point3 &a = p_[tri.v[0]], &b = p_[tri.v[1]], &c = p_[tri.v[2]];
    double bary[3] = {1.0 / 3, 1.0 / 3, 1.0 / 3};
    double tHit;
    RayTest(r).Hit(a, b, c, -kInf, kInf, &tHit, bary);
    // The point from the barycentrics (more accurate than r(t)); its error as pbrt-v4's triangle
    // (gamma(7) times the sum of |b_i p_i|), here bounded by the vertices' magnitudes and widened
    // so that a restart from it clears the plane whatever the triangle's size.
    Point3 p = a * bary[0] + b * bary[1] + c * bary[2];
    double mag = MaxComponent(Abs(a)) + MaxComponent(Abs(b)) + MaxComponent(Abs(c));
    double pError = Gamma(16) * mag;

    Normal3 ng = Cross(b - a, c - a);
    double len = Length(ng);
    Normal3 n;
    if (!(len > 0) || !std::isfinite(len)) {
        n = -Normalize(r.d);  // degenerate triangle: face the ray
    } else {
        n = ng / len;
        if (!n_.empty()) {
            // Smooth shading: interpolated vertex normals, on the side of the face normal.
            Normal3 ns = n_[tri.v[0]] * bary[0] + n_[tri.v[1]] * bary[1] + n_[tri.v[2]] * bary[2];
            double ls = Length(ns);
            if (ls > 0 && std::isfinite(ls)) n = Dot(ns, n) < 0 ? -ns / ls : ns / ls;
        }
    }
    SurfaceInteraction si{p, n, pError, material_};
    if (!uvs_.empty()) {
        // The corners as the file gave them: a mirrored mesh swapped the second and third.
        const std::array<float, 6> &uv = uvs_[size_t(k)];
        const double w1 = mirrored_ ? bary[2] : bary[1], w2 = mirrored_ ? bary[1] : bary[2];
        si.hasUv = true;
        si.u = uv[0] * bary[0] + uv[2] * w1 + uv[4] * w2;
        si.v = uv[1] * bary[0] + uv[3] * w1 + uv[5] * w2;
    }
    return si;
}

}  // namespace zs
