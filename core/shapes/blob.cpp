#include "core/shapes/blob.h"

#include <algorithm>
#include <cmath>

#include "core/math/transform.h"
#include "core/mutation.h"
#include "core/poly/polynomial.h"
#include "core/shapes/ray_condition.h"
#include "core/solvers/root_solver.h"

namespace zs {

namespace {

using Type = BlobComponentDesc::Type;

// Two unit vectors perpendicular to unit u.
void Perpendiculars(const Vec3 &u, Vec3 *v1, Vec3 *v2) {
    Vec3 t =
        std::abs(u.x) < 0.6 ? Vec3(1, 0, 0) : (std::abs(u.y) < 0.6 ? Vec3(0, 1, 0) : Vec3(0, 0, 1));
    *v1 = Normalize(Cross(u, t));
    *v2 = Cross(u, *v1);
}

BlobFeature PointFeature(const Point3 &c) {
    BlobFeature f;
    f.nRows = 3;
    f.rows[0] = {1, 0, 0};
    f.rows[1] = {0, 1, 0};
    f.rows[2] = {0, 0, 1};
    f.c = c;
    return f;
}

// The feature of the line through p and q (its two perpendicular directions): the closest feature
// of the segment pq to points beside its interior. Depends on the ends only, so each primitive
// makes it once.
BlobFeature LineFeature(const Point3 &p, const Point3 &q) {
    Vec3 ab = q - p;
    double len2 = Dot(ab, ab);
    BlobFeature f;
    if (!(len2 > 0)) return PointFeature(p);
    f.nRows = 2;
    Perpendiculars(ab / std::sqrt(len2), &f.rows[0], &f.rows[1]);
    f.c = p;
    return f;
}

// Closest feature of segment pq (its line's feature `line`) to x; *d2 receives the squared
// distance.
BlobFeature SegmentFeature(const Point3 &p, const Point3 &q, const BlobFeature &line,
                           const Point3 &x, double *d2) {
    Vec3 ab = q - p;
    double len2 = Dot(ab, ab);
    double u = len2 > 0 ? Dot(x - p, ab) / len2 : 0;
    const BlobFeature &f = u <= 0 || len2 == 0 ? PointFeature(p) : u >= 1 ? PointFeature(q) : line;
    if (d2) *d2 = f.R2(x);
    return f;
}

}  // namespace

// ---- primitives --------------------------------------------------------------------------------

BlobPrimitive::BlobPrimitive(const BlobComponentDesc &d, const Kernel &k)
    : type_(d.type), a_(d.a), b_(d.b), c_(d.c), size_(d.size), k_(k) {
    Transform rot = Transform::RotateXYZ(d.rotate);
    for (int j = 0; j < 3; ++j) {
        Vec3 e;
        e[j] = 1;
        frame_[j] = Normalize(rot.ApplyVector(e));
    }
    const double S = k_.support;
    auto ball = [&](const Point3 &p) { return Bounds3(p - Vec3(S, S, S), p + Vec3(S, S, S)); };
    auto plane = [&](const Vec3 &n, double dd) {
        planeN_[nPlanes_] = n;
        planeD_[nPlanes_++] = dd;
    };
    switch (type_) {
        case Type::Point:
            bounds_ = ball(a_);
            break;
        case Type::Segment:
            line_[0] = LineFeature(a_, b_);
            bounds_ = Union(ball(a_), ball(b_));
            plane(b_ - a_, Dot(b_ - a_, a_));
            plane(b_ - a_, Dot(b_ - a_, b_));
            break;
        case Type::Triangle: {
            bounds_ = Union(Union(ball(a_), ball(b_)), ball(c_));
            triN_ = Normalize(Cross(b_ - a_, c_ - a_));
            const Point3 v[3] = {a_, b_, c_};
            for (int i = 0; i < 3; ++i) {
                const Point3 &p = v[i], &q = v[(i + 1) % 3];
                line_[i] = LineFeature(p, q);
                Vec3 m = Cross(q - p, triN_);
                plane(m, Dot(m, p));
                plane(q - p, Dot(q - p, p));
                plane(q - p, Dot(q - p, q));
            }
            break;
        }
        case Type::Ellipsoid: {
            Vec3 ext;
            for (int i = 0; i < 3; ++i) {
                double s2 = 0;
                for (int j = 0; j < 3; ++j) s2 += Kernel::Sq(size_[j] * frame_[j][i]);
                ext[i] = S * std::sqrt(s2);
            }
            bounds_ = Bounds3(a_ - ext, a_ + ext);
            break;
        }
        case Type::Plane:
        case Type::Cube: {
            int axes = type_ == Type::Plane ? 2 : 3;
            if (type_ == Type::Plane) size_.z = 0;
            Bounds3 b;
            for (int i = 0; i < 8; ++i) {
                Point3 p = a_;
                for (int j = 0; j < 3; ++j)
                    p += frame_[j] * (((i >> j) & 1 ? 1 : -1) * (size_[j] + S));
                b = Union(b, p);
            }
            bounds_ = b;
            for (int j = 0; j < axes; ++j) {
                plane(frame_[j], Dot(frame_[j], a_) + size_[j]);
                plane(frame_[j], Dot(frame_[j], a_) - size_[j]);
            }
            break;
        }
    }
}

BlobFeature BlobPrimitive::FeatureAt(const Point3 &p) const {
    switch (type_) {
        case Type::Point:
            return PointFeature(a_);
        case Type::Segment:
            return SegmentFeature(a_, b_, line_[0], p, nullptr);
        case Type::Triangle: {
            const Point3 v[3] = {a_, b_, c_};
            bool face = true;
            for (int i = 0; i < 3 && face; ++i) {
                const Point3 &q0 = v[i], &q1 = v[(i + 1) % 3];
                if (Dot(Cross(q1 - q0, triN_), p - q0) > 0) face = false;
            }
            if (face) {
                BlobFeature f;
                f.nRows = 1;
                f.rows[0] = triN_;
                f.c = a_;
                return f;
            }
            double best = kInf;
            BlobFeature bestF;
            for (int i = 0; i < 3; ++i) {
                double d2;
                BlobFeature f = SegmentFeature(v[i], v[(i + 1) % 3], line_[i], p, &d2);
                if (d2 < best) best = d2, bestF = f;
            }
            return bestF;
        }
        case Type::Ellipsoid: {
            BlobFeature f;
            f.nRows = 3;
            for (int j = 0; j < 3; ++j) f.rows[j] = frame_[j] / size_[j];
            f.c = a_;
            return f;
        }
        case Type::Plane:
        case Type::Cube: {
            BlobFeature f;
            f.c = a_;
            int clamped = type_ == Type::Plane ? 2 : 3;
            for (int j = 0; j < 3; ++j) {
                double v = Dot(frame_[j], p - a_);
                if (j < clamped) {
                    if (std::abs(v) <= size_[j]) continue;
                    f.c += frame_[j] * (v > 0 ? size_[j] : -size_[j]);
                }
                f.rows[f.nRows++] = frame_[j];
            }
            return f;
        }
    }
    return PointFeature(a_);
}

int BlobPrimitive::Breaks(const Ray &r, double t0, double t1, double *ts) const {
    int n = 0;
    for (int i = 0; i < nPlanes_; ++i) {
        double den = Dot(planeN_[i], r.d);
        if (den == 0) continue;
        double t = (planeD_[i] - Dot(planeN_[i], r.o)) / den;
        if (t > t0 && t < t1) ts[n++] = t;
    }
    std::sort(ts, ts + n);
    return n;
}

void AppendPieces(const BlobPrimitive &p, int index, const Ray &r, const RayReciprocal &rr,
                  double t0, double t1, std::vector<BlobPiece> &out) {
    if (!p.SupportBounds().IntersectP(rr, &t0, &t1)) return;
    double br[BlobPrimitive::kMaxBreaks + 2];
    br[0] = t0;
    int nb = p.Breaks(r, t0, t1, br + 1);
    br[nb + 1] = t1;
    const double S2 = Kernel::Sq(p.K().support);
    for (int i = 0; i <= nb; ++i) {
        double u0 = br[i], u1 = br[i + 1];
        if (!(u1 > u0)) continue;
        double mid = 0.5 * (u0 + u1);
        Point3 om = r(mid);
        BlobFeature f = p.FeatureAt(om);
        // q(s) = |A(om − c) + s A d|², s = t − mid.
        Vec3 w = om - f.c;
        double qa = 0, qb = 0, qc = -S2;
        for (int j = 0; j < f.nRows; ++j) {
            double w0 = Dot(f.rows[j], w), wd = Dot(f.rows[j], r.d);
            qa += wd * wd;
            qb += 2 * w0 * wd;
            qc += w0 * w0;
        }
        double lo, hi;
        if (!(qa > 0)) {
            if (!(qc < 0)) continue;
            lo = u0, hi = u1;
        } else {
            double disc = qb * qb - 4 * qa * qc;
            if (!(disc > 0)) continue;
            double sq = std::sqrt(disc);
            double q = -0.5 * (qb + std::copysign(sq, qb));
            double s1 = q / qa, s2 = q != 0 ? qc / q : -s1;
            if (s1 > s2) std::swap(s1, s2);
            lo = std::max(u0, mid + s1);
            hi = std::min(u1, mid + s2);
            if (!(hi > lo)) continue;
        }
        out.push_back({lo, hi, index, f});
    }
}

// ---- BVH ----------------------------------------------------------------------------------------

void BlobBvh::Build(const std::vector<Bounds3> &boxes) {
    bvh_ = BuildBvh(boxes, {/*maxLeaf=*/4, /*bins=*/0, /*allAxes=*/false, /*sahDepth=*/0});
}

// Both visit the first child first, so the field sums its components in one fixed order.
template <typename F>
void BlobBvh::Traverse(const RayReciprocal &r, double t0, double t1, F &&visit) const {
    TraverseBvh(
        bvh_.nodes,
        [&](const BvhNode &n) {
            double a = t0, b = t1;
            return n.bounds.IntersectP(r, &a, &b);
        },
        [&](const BvhNode &n) {
            for (int i = n.first; i < n.first + n.count; ++i) visit(bvh_.order[size_t(i)]);
            return false;
        },
        [](const BvhNode &) { return false; });
}

template <typename F>
void BlobBvh::Query(const Point3 &p, F &&visit) const {
    TraverseBvh(
        bvh_.nodes, [&](const BvhNode &n) { return n.bounds.Inside(p); },
        [&](const BvhNode &n) {
            for (int i = n.first; i < n.first + n.count; ++i) visit(bvh_.order[size_t(i)]);
            return false;
        },
        [](const BvhNode &) { return false; });
}

// ---- Bernstein and Lipschitz helpers ------------------------------------------------------------

bool BernsteinSameSign(const double *coef, int degree, double len) {
    // Scale to x ∈ [0, 1] (u = len·x), then b_k = Σ_{i≤k} C(k,i)/C(n,i) a_i.
    double a[kMaxDegree + 1];
    double s = 1;
    for (int i = 0; i <= degree; ++i, s *= len) a[i] = coef[i] * s;
    struct Binomials {
        double c[kMaxDegree + 1][kMaxDegree + 1] = {};
        Binomials() {
            for (int n = 0; n <= kMaxDegree; ++n) {
                c[n][0] = 1;
                for (int k = 1; k <= n; ++k) c[n][k] = c[n - 1][k - 1] + (k < n ? c[n - 1][k] : 0);
            }
        }
    };
    static const Binomials kBinom;
    const auto &binom = kBinom.c;
    int sign = 0;
    double scale = 0;
    for (int i = 0; i <= degree; ++i) scale = std::max(scale, std::abs(a[i]));
    // A coefficient within rounding of zero counts as either sign: never reject on it.
    double tol = 64 * kMachineEpsilon * scale * (degree + 1);
    for (int k = 0; k <= degree; ++k) {
        double b = 0;
        for (int i = 0; i <= k; ++i) b += binom[k][i] / binom[degree][i] * a[i];
        if (std::abs(b) <= tol) return false;
        int sg = b > 0 ? 1 : -1;
        if (sign == 0)
            sign = sg;
        else if (sg != sign)
            return false;
    }
    return true;
}

namespace {

// Bisection of g on [a, b] with a sign change.
template <typename G>
double Bisect(G &g, double a, double b, double ga) {
    for (int i = 0; i < 80; ++i) {
        double m = 0.5 * (a + b);
        if (!(m > a && m < b)) break;
        double gm = g(m);
        if ((gm < 0) == (ga < 0))
            a = m, ga = gm;
        else
            b = m;
    }
    return 0.5 * (a + b);
}

}  // namespace

template <typename G, typename B>
int LipschitzSearch(G &&g, B &&bound, double lo, double hi, double *ts, int maxCount) {
    struct Item {
        double a, b, ga, gb;
    };
    Item stack[160];
    int sp = 0, n = 0, evals = 0;
    const double eps = std::max(1e-7 * (hi - lo), 1e-13 * std::max(std::abs(lo), std::abs(hi)));
    stack[sp++] = {lo, hi, g(lo), g(hi)};
    while (sp > 0 && n < maxCount) {
        Item it = stack[--sp];
        double w = it.b - it.a;
        bool change = (it.ga < 0) != (it.gb < 0);
        if (!change && std::abs(it.ga) + std::abs(it.gb) > bound(it.a, it.b) * w) continue;
        if (w <= eps || sp + 2 > 160 || ++evals > 20000) {
            if (change) {
                double t = Bisect(g, it.a, it.b, it.ga);
                if (n == 0 || t > ts[n - 1]) ts[n++] = t;
            }
            continue;
        }
        // Segment tracing's step (Galin et al. 2020): no root lies within |g|/L of either end,
        // so shrink the interval before splitting it.
        if (!change) {
            double L = bound(it.a, it.b);
            if (L > 0) {
                double a2 = it.a + std::abs(it.ga) / L * 0.999,
                       b2 = it.b - std::abs(it.gb) / L * 0.999;
                if (a2 > it.a && a2 < b2) it.a = a2, it.ga = g(a2);
                if (b2 < it.b && b2 > it.a) it.b = b2, it.gb = g(b2);
                if ((it.ga < 0) != (it.gb < 0) || it.b - it.a <= eps) {
                    stack[sp++] = it;
                    continue;
                }
            }
        }
        double m = 0.5 * (it.a + it.b);
        double gm = g(m);
        stack[sp++] = {m, it.b, gm, it.gb};
        stack[sp++] = {it.a, m, it.ga, gm};
    }
    return n;
}

// ---- Blob ---------------------------------------------------------------------------------------

namespace {

// Per-ray scratch: grows to the largest ray's need, then allocates no more.
struct Scratch {
    std::vector<BlobPiece> pieces;
    std::vector<double> events;
    std::vector<int> active;
    std::vector<int> order;
};
Scratch &ThreadScratch() {
    thread_local Scratch s;
    return s;
}

}  // namespace

double PieceSlope(const Kernel &k, const BlobPiece &pc, const Ray &r, double a, double b) {
    // Along the piece r(t) = |w0 + t·wd| (w = A(p − c)), so |dr/dt| <= |wd|; its minimum on
    // [a, b] ∩ piece is at the clamped vertex of the quadratic.
    a = std::max(a, pc.t0);
    b = std::min(b, pc.t1);
    if (!(b >= a)) return 0;
    Vec3 w = r.o - pc.f.c;
    double wd = 0, dd = 0;
    for (int j = 0; j < pc.f.nRows; ++j) {
        double w0 = Dot(pc.f.rows[j], w), d0 = Dot(pc.f.rows[j], r.d);
        wd += w0 * d0, dd += d0 * d0;
    }
    if (!(dd > 0)) return 0;
    double tv = std::clamp(-wd / dd, a, b);
    Point3 p = r(tv);
    double rMin = std::sqrt(pc.f.R2(p));
    // A little below the computed minimum, for rounding.
    return k.SlopeBeyond(rMin * (1 - 1e-9)) * std::sqrt(dd);
}

namespace {

double ErrBudget(const BlobDesc &d) {
    return 1e-4 * std::abs(d.threshold) / double(std::max<size_t>(1, d.components.size()));
}

// The blob's components prepared for rendering (appended to prims), and their supports in bvh.
void PrepareComponents(const BlobDesc &desc, std::vector<BlobPrimitive> &prims, BlobBvh &bvh) {
    const double budget = ErrBudget(desc);
    std::vector<Bounds3> boxes;
    for (const BlobComponentDesc &c : desc.components) {
        prims.emplace_back(c,
                           MakeKernel(desc.kernel, c.radius, c.strength, desc.threshold, budget));
        boxes.push_back(prims.back().SupportBounds());
    }
    bvh.Build(boxes);
}

}  // namespace

Blob::Blob(const Transform &renderFromObject, const Material *material, const RootSolver *solver,
           const BlobDesc &desc)
    : ObjectShape(renderFromObject, material, solver),
      blend_(desc.blend),
      threshold_(desc.threshold),
      exact_(desc.blend == BlobBlend::Sum && KernelIsPolynomialInR2(desc.kernel)) {
    PrepareComponents(desc, prims_, bvh_);
    // The surface lies where some positive component is active: negative ones do not grow it.
    // For the infinite kernels, beyond the radius where each positive component adds at most
    // T/(2·Σs⁺) the sum stays below T: the surface lies within those radii.
    double pos = 0;
    for (const BlobComponentDesc &c : desc.components) pos += std::max(0.0, c.strength);
    for (size_t i = 0; i < prims_.size(); ++i) {
        Kernel k = prims_[i].K();
        if (!(k.s > 0)) continue;
        if (desc.kernel == BlobKernel::Gaussian)
            k.support = std::min(k.support,
                                 k.R * std::sqrt(std::max(1e-12, std::log(2 * pos / threshold_))));
        if (desc.kernel == BlobKernel::InverseSquare)
            k.support = std::min(k.support, std::sqrt(2 * pos / threshold_));
        surfBounds_ = Union(surfBounds_, BlobPrimitive(desc.components[i], k).SupportBounds());
    }
    for (const BlobPrimitive &p : prims_)
        maxSupport_ = std::max(maxSupport_, MaxComponent(p.SupportBounds().Diagonal()));
}

Bounds3 Blob::ObjBounds() const { return surfBounds_; }

BlobTextures::BlobTextures(const Transform &renderFromObject, const BlobDesc &desc,
                           std::vector<const Material *> textures)
    : renderFromObject_(renderFromObject), textures_(std::move(textures)) {
    PrepareComponents(desc, prims_, bvh_);
}

void BlobTextures::At(const Point3 &pRender, std::vector<WeightedTexture> &out) const {
    const Point3 p = renderFromObject_.ApplyInversePoint(pRender);
    const size_t first = out.size();
    double sum = 0;
    bvh_.Query(p, [&](int i) {
        if (const double w = std::abs(prims_[size_t(i)].Value(p)); w > 0) {
            out.push_back({w, textures_[size_t(i)]});
            sum += w;
        }
    });
    if (!(sum > 0) || !std::isfinite(sum)) {
        out.resize(first);
        return;
    }
    for (size_t i = first; i < out.size(); ++i) out[i].weight /= sum;
}

double Blob::Field(const Point3 &p) const {
    double sum = 0, mx = 0, mn = kInf;
    int count = 0;
    bvh_.Query(p, [&](int i) {
        double v = prims_[size_t(i)].Value(p);
        sum += v;
        mx = std::max(mx, v);
        mn = std::min(mn, v);
        if (prims_[size_t(i)].FeatureAt(p).R2(p) < Kernel::Sq(prims_[size_t(i)].K().support))
            ++count;
    });
    switch (blend_) {
        case BlobBlend::Sum:
            return sum;
        case BlobBlend::Max:
            return mx;
        case BlobBlend::Min:
            return count == int(prims_.size()) ? mn : std::min(mn, 0.0);
    }
    return sum;
}

Vec3 Blob::FieldGradient(const Point3 &p) const {
    Vec3 g;
    double best = blend_ == BlobBlend::Max ? -kInf : kInf;
    bvh_.Query(p, [&](int i) {
        const BlobPrimitive &pr = prims_[size_t(i)];
        if (blend_ == BlobBlend::Sum) {
            g += pr.Gradient(p);
            return;
        }
        double v = pr.Value(p);
        if (blend_ == BlobBlend::Max ? v > best : v < best) best = v, g = pr.Gradient(p);
    });
    return g;
}

bool Blob::ObjInside(const Point3 &p) const { return Field(p) > threshold_; }
Normal3 Blob::ObjGradient(const Point3 &p) const { return -FieldGradient(p); }

double Blob::ObjError(const Point3 &p) const {
    double f = std::abs(Field(p) - threshold_);
    return ResidualError(f, 1e-12 * std::abs(threshold_), Length(FieldGradient(p)), p);
}

void Blob::Pieces(const Ray &r, double t0, double t1, std::vector<BlobPiece> &out) const {
    const RayReciprocal rr(r);
    bvh_.Traverse(rr, t0, t1,
                  [&](int i) { AppendPieces(prims_[size_t(i)], i, r, rr, t0, t1, out); });
}

int Blob::Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const {
    double t0 = tMin, t1 = tMax;
    if (!ClipToBounds(r, ObjBounds(), &t0, &t1)) return 0;
    if (!(Dot(r.d, r.d) > 0)) return 0;
    Scratch &s = ThreadScratch();
    // Windows along the ray, a few supports long: a ray through a large blob gathers only the
    // components near its first hit instead of all it passes. At most about kMaxWindows of them,
    // whatever the ray's scale: each window is at least span / kMaxWindows long, and a window too
    // short to move t (a + window == a: a direction 1e94 long makes the support a tiny t-step)
    // runs to the end. So the loop always ends, in at most 2 kMaxWindows + 1 steps.
    constexpr double kMaxWindows = 256;
    const double window = std::max(4 * maxSupport_ / Length(r.d), (t1 - t0) / kMaxWindows);
    int n = 0;
    for (double a = t0, b; a < t1 && n < maxCount; a = b) {
        b = a + window;
        if (!(b > a && b < t1)) b = t1;
        s.pieces.clear();
        Pieces(r, a, b, s.pieces);
        if (s.pieces.empty()) continue;
        double lo = std::max(a, tMin);
        double tmp[HitList::kCapacity];
        int cap = std::min(maxCount - n, HitList::kCapacity);
        int k = exact_ ? ExactRoots(r, s.pieces, lo, b, tmp, cap)
                       : LipschitzRoots(r, s.pieces, lo, b, tmp, cap);
        // A root on a window's edge may be found on both sides.
        for (int i = 0; i < k; ++i)
            if (n == 0 || tmp[i] > ts[n - 1] + 1e-12 * std::max(1.0, std::abs(tmp[i])))
                ts[n++] = tmp[i];
    }
    int m = 0;
    for (int i = 0; i < n; ++i)
        if (ts[i] > tMin && ts[i] < tMax) ts[m++] = ts[i];
    return m;
}

int Blob::ExactRoots(const Ray &r, const std::vector<BlobPiece> &pieces, double tMin, double tMax,
                     double *ts, int maxCount) const {
    Scratch &s = ThreadScratch();
    std::vector<double> &ev = s.events;
    ev.clear();
    for (const BlobPiece &p : pieces) {
        ev.push_back(std::max(p.t0, tMin));
        ev.push_back(std::min(p.t1, tMax));
    }
    std::sort(ev.begin(), ev.end());
    ev.erase(std::unique(ev.begin(), ev.end()), ev.end());
    // Pieces by entry, swept with an active list.
    std::vector<int> &order = s.order;
    order.resize(pieces.size());
    for (size_t i = 0; i < pieces.size(); ++i) order[i] = int(i);
    std::sort(order.begin(), order.end(),
              [&](int a, int b) { return pieces[size_t(a)].t0 < pieces[size_t(b)].t0; });
    std::vector<int> &actv = s.active;
    actv.resize(pieces.size());
    int *act = actv.data();
    int nAct = 0;
    size_t next = 0;
    int n = 0;
    double c[4];
    for (size_t e = 0; e + 1 < ev.size() && n < maxCount; ++e) {
        double ta = ev[e], tb = ev[e + 1];
        if (!(tb > ta) || tb <= tMin) continue;
        // Drop pieces that ended, admit those that started.
        int k = 0;
        for (int i = 0; i < nAct; ++i)
            if (pieces[size_t(act[i])].t1 > ta) act[k++] = act[i];
        nAct = k;
        while (next < order.size() && pieces[size_t(order[next])].t0 <= ta) {
            if (pieces[size_t(order[next])].t1 > ta) act[nAct++] = order[next];
            ++next;
        }
        if (nAct == 0) continue;
        // The interval's polynomial in u = t − ta, built at r(ta).
        Point3 o = r(ta);
        Polynomial f;
        f.SetDegree(6);
        int degree = 0;
        bool positive = false;
        for (int i = 0; i < nAct; ++i) {
            const BlobPiece &p = pieces[size_t(act[i])];
            const Kernel &kern = prims_[size_t(p.prim)].K();
            positive = positive || kern.s > 0;
            Vec3 w = o - p.f.c;
            double q0 = 0, q1 = 0, q2 = 0;
            for (int j = 0; j < p.f.nRows; ++j) {
                double w0 = Dot(p.f.rows[j], w), wd = Dot(p.f.rows[j], r.d);
                q0 += w0 * w0;
                q1 += 2 * w0 * wd;
                q2 += wd * wd;
            }
            int kd = kern.PolyInR2(c);
            if (ZS_MUTANT("blob-component") && p.prim == 0)
                for (int j = 0; j <= kd; ++j) c[j] *= 1 - ZS_MUTANT_AMOUNT();
            // Σ c_j q(u)^j with q = q0 + q1 u + q2 u², powers built in place (degree <= 6).
            const double q[3] = {q0, q1, q2};
            double qp[7] = {1, 0, 0, 0, 0, 0, 0};
            int qd = 0;
            for (int j = 0; j <= kd; ++j) {
                for (int i2 = 0; i2 <= qd; ++i2) f[i2] += c[j] * qp[i2];
                if (j == kd) break;
                double next[7] = {0, 0, 0, 0, 0, 0, 0};
                for (int i2 = 0; i2 <= qd; ++i2)
                    for (int m = 0; m < 3; ++m) next[i2 + m] += qp[i2] * q[m];
                qd += 2;
                for (int i2 = 0; i2 <= qd; ++i2) qp[i2] = next[i2];
            }
            degree = std::max(degree, 2 * kd);
        }
        if (!positive) continue;  // field <= 0 < T
        f[0] -= threshold_;
        f.SetDegree(degree);
        double len = tb - ta;
        if (BernsteinSameSign(&f[0], degree, len)) continue;
        double roots[kMaxDegree + 1];
        int nr = -1;
        if (maxCount - n == 1) {
            // Only the nearest is wanted (a first hit): the solver stops at it, unless it is one
            // the loop below would skip (at tMin, or the previous window's last root again).
            std::optional<double> first = Solver()->FirstRoot(f.Coefs(), 0, len, TTolerance(r));
            const double t = first ? ta + *first : 0;
            if (!first)
                nr = 0;
            else if (t > tMin && (n == 0 || t > ts[n - 1] + 1e-12 * std::max(1.0, std::abs(t))))
                roots[0] = *first, nr = 1;
        }
        if (nr < 0)
            nr = Solver()->Roots(f.Coefs(), 0, len, std::span<double>(roots, kMaxDegree + 1),
                                 TTolerance(r));
        for (int i = 0; i < nr && n < maxCount; ++i) {
            double t = ta + roots[i];
            if (t <= tMin) continue;
            if (n > 0 && t <= ts[n - 1] + 1e-12 * std::max(1.0, std::abs(t))) continue;
            ts[n++] = t;
        }
    }
    return n;
}

int Blob::LipschitzRoots(const Ray &r, const std::vector<BlobPiece> &pieces, double tMin,
                         double tMax, double *ts, int maxCount) const {
    const int total = int(prims_.size());
    auto field = [&](double t) {
        Point3 p = r(t);
        double sum = 0, mx = 0, mn = kInf;
        int count = 0;
        for (const BlobPiece &pc : pieces) {
            if (!(t >= pc.t0 && t < pc.t1)) continue;
            double v = prims_[size_t(pc.prim)].K().Value(pc.f.R2(p));
            if (ZS_MUTANT("blob-component") && pc.prim == 0) v *= 1 - ZS_MUTANT_AMOUNT();
            sum += v;
            mx = std::max(mx, v);
            mn = std::min(mn, v);
            ++count;
        }
        switch (blend_) {
            case BlobBlend::Sum:
                return sum - threshold_;
            case BlobBlend::Max:
                return mx - threshold_;
            case BlobBlend::Min:
                return (count == total ? mn : std::min(mn, 0.0)) - threshold_;
        }
        return sum - threshold_;
    };
    auto bound = [&](double a, double b) {
        double sum = 0, mx = 0;
        for (const BlobPiece &pc : pieces) {
            if (!(pc.t0 < b && pc.t1 > a)) continue;
            double l = PieceSlope(prims_[size_t(pc.prim)].K(), pc, r, a, b);
            sum += l;
            mx = std::max(mx, l);
        }
        return blend_ == BlobBlend::Sum ? sum : mx;
    };
    double lo = tMax, hi = tMin;
    for (const BlobPiece &pc : pieces) lo = std::min(lo, pc.t0), hi = std::max(hi, pc.t1);
    lo = std::max(lo, tMin);
    hi = std::min(hi, tMax);
    if (!(hi > lo)) return 0;
    return LipschitzSearch(field, bound, lo, hi, ts, maxCount);
}

int Blob::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                              int maxCount) const {
    return Roots(r, tMin, tMax, ts, maxCount);
}

// ---- BlobTree -----------------------------------------------------------------------------------

BlobTree::BlobTree(const Transform &renderFromObject, const Material *material,
                   const RootSolver *solver, const BlobTreeDesc &desc)
    : ObjectShape(renderFromObject, material, solver), threshold_(desc.threshold) {
    Add(desc.root);
    // Leaves are numbered in Add's depth-first order.
    size_t leaves = 0;
    for (const Node &n : nodes_) leaves += n.op == BlobTreeNodeDesc::Op::Leaf;
    double budget = 1e-4 * std::abs(threshold_) / double(std::max<size_t>(1, leaves));
    std::vector<const BlobTreeNodeDesc *> order, stack{&desc.root};
    while (!stack.empty()) {
        const BlobTreeNodeDesc *d = stack.back();
        stack.pop_back();
        if (d->op == BlobTreeNodeDesc::Op::Leaf) order.push_back(d);
        for (size_t i = d->children.size(); i-- > 0;) stack.push_back(&d->children[i]);
    }
    for (const BlobTreeNodeDesc *d : order) {
        prims_.emplace_back(d->leaf, MakeKernel(desc.kernel, d->leaf.radius, d->leaf.strength,
                                                desc.threshold, budget));
        bounds_ = Union(bounds_, prims_.back().SupportBounds());
    }
}

int BlobTree::Add(const BlobTreeNodeDesc &d) {
    int id = int(nodes_.size());
    nodes_.push_back({d.op, -1, {}});
    if (d.op == BlobTreeNodeDesc::Op::Leaf) {
        int leaves = 0;
        for (const Node &n : nodes_) leaves += n.op == BlobTreeNodeDesc::Op::Leaf;
        nodes_[size_t(id)].prim = leaves - 1;
        return id;
    }
    for (const BlobTreeNodeDesc &c : d.children) {
        int ci = Add(c);
        nodes_[size_t(id)].children.push_back(ci);
    }
    return id;
}

double BlobTree::Eval(int node, const Point3 &p, Vec3 *grad) const {
    const Node &n = nodes_[size_t(node)];
    using Op = BlobTreeNodeDesc::Op;
    if (n.op == Op::Leaf) {
        const BlobPrimitive &pr = prims_[size_t(n.prim)];
        if (grad) *grad = pr.Gradient(p);
        return pr.Value(p);
    }
    double acc = n.op == Op::Blend ? 0 : (n.op == Op::Union ? -kInf : kInf);
    Vec3 g, gc;
    for (size_t i = 0; i < n.children.size(); ++i) {
        double v = Eval(n.children[i], p, grad ? &gc : nullptr);
        switch (n.op) {
            case Op::Blend:
                acc += v, g += gc;
                break;
            case Op::Union:
                if (v > acc) acc = v, g = gc;
                break;
            case Op::Intersect:
                if (v < acc) acc = v, g = gc;
                break;
            case Op::Subtract: {
                double w = i == 0 ? v : 2 * threshold_ - v;
                if (w < acc) acc = w, g = i == 0 ? gc : -gc;
                break;
            }
            case Op::Leaf:
                break;
        }
    }
    if (grad) *grad = g;
    return acc;
}

double BlobTree::Field(const Point3 &p) const { return Eval(0, p, nullptr); }

double BlobTree::Bound(int node, const std::vector<BlobPiece> &pieces, const Ray &r, double a,
                       double b) const {
    const Node &n = nodes_[size_t(node)];
    using Op = BlobTreeNodeDesc::Op;
    if (n.op == Op::Leaf) {
        double l = 0;
        for (const BlobPiece &pc : pieces) {
            if (pc.prim != n.prim || !(pc.t0 < b && pc.t1 > a)) continue;
            l += PieceSlope(prims_[size_t(n.prim)].K(), pc, r, a, b);
        }
        return l;
    }
    double acc = 0;
    for (int c : n.children) {
        double l = Bound(c, pieces, r, a, b);
        acc = n.op == Op::Blend ? acc + l : std::max(acc, l);
    }
    return acc;
}

Bounds3 BlobTree::ObjBounds() const { return bounds_; }

int BlobTree::Roots(const Ray &r, double tMin, double tMax, double *ts, int maxCount) const {
    double t0 = tMin, t1 = tMax;
    if (!ClipToBounds(r, bounds_, &t0, &t1)) return 0;
    std::vector<BlobPiece> &pieces = ThreadScratch().pieces;
    pieces.clear();
    const RayReciprocal rr(r);
    for (size_t i = 0; i < prims_.size(); ++i)
        AppendPieces(prims_[i], int(i), r, rr, t0, t1, pieces);
    if (pieces.empty()) return 0;
    auto g = [&](double t) { return Field(r(t)) - threshold_; };
    auto bound = [&](double a, double b) { return Bound(0, pieces, r, a, b); };
    int n = LipschitzSearch(g, bound, t0, t1, ts, maxCount);
    int m = 0;
    for (int i = 0; i < n; ++i)
        if (ts[i] > tMin && ts[i] < tMax) ts[m++] = ts[i];
    return m;
}

int BlobTree::ObjAllIntersections(const Ray &r, double tMin, double tMax, double *ts,
                                  int maxCount) const {
    return Roots(r, tMin, tMax, ts, maxCount);
}

bool BlobTree::ObjInside(const Point3 &p) const { return Field(p) > threshold_; }

Normal3 BlobTree::ObjGradient(const Point3 &p) const {
    Vec3 g;
    Eval(0, p, &g);
    return -g;
}

}  // namespace zs
