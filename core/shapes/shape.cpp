#include "core/shapes/shape.h"

#include <algorithm>

#include "core/math/stats.h"
#include "core/mutation.h"

namespace zs {

void HitList::Add(const ShapeHit &h) {
    if (n_ < kCapacity) {
        h_[n_++] = h;
        return;
    }
    // Full: replace the farthest if the new one is nearer.
    auto far = std::max_element(h_.begin(), h_.end(),
                                [](const ShapeHit &a, const ShapeHit &b) { return a.t < b.t; });
    if (h.t < far->t) *far = h;
}

void HitList::Sort() {
    std::sort(h_.begin(), h_.begin() + n_,
              [](const ShapeHit &a, const ShapeHit &b) { return a.t < b.t; });
}

bool Shape::Occluded(const Ray &r, double tMin, double tMax) const {
    return Intersect(r, tMin, tMax).has_value();
}

Bounds3 ObjectShape::Bounds() const { return renderFromObject_.ApplyBounds(ObjBounds()); }

std::optional<ShapeHit> ObjectShape::Intersect(const Ray &r, double tMin, double tMax) const {
    Ray ro = renderFromObject_.ApplyInverseRay(r);
    std::optional<double> t = ObjIntersect(ro, tMin, tMax);
    if (ZS_MUTANT("grazing-root")) {
        double ts[2];
        if (ObjAllIntersections(ro, tMin, tMax, ts, 2) == 2 &&
            ts[1] - ts[0] < ZS_MUTANT_AMOUNT() * ts[0])
            t = ts[1];
    }
    if (!t) return std::nullopt;
    if (ZS_MUTANT("hit-distance")) *t *= 1 + ZS_MUTANT_AMOUNT();
    if (std::isnan(*t)) {
        ++ThreadStats().nanMisses;
        return std::nullopt;
    }
    return ShapeHit{*t, this};
}

bool ObjectShape::Occluded(const Ray &r, double tMin, double tMax) const {
    return Intersect(r, tMin, tMax).has_value();
}

void ObjectShape::AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const {
    Ray ro = renderFromObject_.ApplyInverseRay(r);
    double ts[HitList::kCapacity];
    int n = ObjAllIntersections(ro, tMin, tMax, ts, HitList::kCapacity);
    for (int i = 0; i < n; ++i) {
        if (std::isnan(ts[i])) {
            ++ThreadStats().nanMisses;
            continue;
        }
        out.Add({ts[i], this});
    }
}

bool ObjectShape::Inside(const Point3 &p) const {
    return ObjInside(renderFromObject_.ApplyInversePoint(p));
}

SurfaceInteraction ObjectShape::Surface(const Ray &r, double t) const {
    Ray ro = renderFromObject_.ApplyInverseRay(r);
    Point3 pObj = ro(t);
    Normal3 n = renderFromObject_.ApplyNormal(ObjGradient(pObj));
    double len = Length(n);
    if (!(len > 0) || !std::isfinite(len)) {
        // Singular point (a node, a cusp): face the ray so shading stays defined.
        n = -Normalize(r.d);
    } else {
        n = n / len;
    }
    // Map the object-space error bound to render space through the largest stretch of the
    // transform.
    const Matrix4 &m = renderFromObject_.GetMatrix();
    double stretch = 0;
    for (int i = 0; i < 3; ++i)
        stretch =
            std::max(stretch, std::abs(m.m[i][0]) + std::abs(m.m[i][1]) + std::abs(m.m[i][2]));
    Point3 p = r(t);
    // p = o + t d carries the rounding of the origin's coordinates, which dominates for a far
    // camera (|o| = 1000 against |p| = 1): include it, as pbrt's ray-point error does.
    double err = ObjError(pObj) * stretch + Gamma(8) * MaxComponent(Abs(p)) +
                 Gamma(4) * (MaxComponent(Abs(r.o)) + std::abs(t) * MaxComponent(Abs(r.d)));
    SurfaceInteraction si{p, n, err, material_};
    // Texture coordinates where the material maps its pigment by them (only then: the mapping's
    // trigonometry is not free).
    if (material_ && material_->MapsUv()) {
        si.hasUv = true;
        ObjUv(pObj, p, &si.u, &si.v);
    }
    return si;
}

std::optional<double> ObjectShape::ObjIntersect(const Ray &r, double tMin, double tMax) const {
    double t;
    if (ObjAllIntersections(r, tMin, tMax, &t, 1) == 0) return std::nullopt;
    return t;
}

int ObjectShape::KeepInRange(const double *t, int n, double tMin, double tMax, double *ts,
                             int maxCount) {
    int k = 0;
    for (int i = 0; i < n; ++i)
        if (t[i] > tMin && t[i] < tMax && k < maxCount) ts[k++] = t[i];
    return k;
}

double ObjectShape::ObjError(const Point3 &p) const {
    return 1e-9 * std::max(1.0, MaxComponent(Abs(p)));
}

}  // namespace zs
