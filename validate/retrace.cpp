#include "validate/retrace.h"

#include <algorithm>
#include <cmath>

#include "core/math/stats.h"
#include "core/solvers/root_solver.h"

namespace zs {

std::string ReferenceSolverName() {
    for (const char *name : {"reference", "sturm"})
        if (FindRootSolver(name)) return name;
    return "auto";
}

double PlanarDepth(const Camera &camera, const Ray &r, const Point3 &p) {
    // From the ray's origin along the unit forward axis: the location for a perspective camera,
    // the image plane for an orthographic one (render.cpp measures it the same way).
    return Dot(p - r.o, Normalize(camera.Direction()));
}

Verdict Retrace(const RenderScene &ref, int x, int y) {
    const Camera &cam = ref.GetCamera();
    const uint64_t gaveUpBefore = ThreadStats().referenceGaveUp;
    Verdict v;
    Ray r = cam.GenerateRay(x + 0.5, y + 0.5);
    if (auto si = ref.FirstHit(r)) {
        v.hit = true;
        v.depth = Distance(si->p, r.o);
        v.cameraDepth = PlanarDepth(cam, r, si->p);
        v.normal = FaceForward(si->n, -r.d);
        v.pError = si->pError;
    }
    const double e = 1e-3;
    const double offsets[4][2] = {{e, 0}, {-e, 0}, {0, e}, {0, -e}};
    for (const auto &o : offsets) {
        auto si = ref.FirstHit(cam.GenerateRay(x + 0.5 + o[0], y + 0.5 + o[1]));
        if (si.has_value() != v.hit) v.onSilhouette = true;
        // A jump in depth within a thousandth of a pixel is an occluding edge.
        if (si && v.hit && std::abs(Distance(si->p, r.o) - v.depth) > 1e-3 * v.depth)
            v.onSilhouette = true;
    }
    if (ThreadStats().referenceGaveUp != gaveUpBefore) v.referenceGaveUp = v.onSilhouette = true;
    return v;
}

bool CrossingNear(const RenderScene &scene, int x, int y, double distance, double halfWidth) {
    const Ray r = scene.GetCamera().GenerateRay(x + 0.5, y + 0.5);
    const Vec3 u = Normalize(r.d);
    const double a = std::max(0.0, distance - halfWidth), b = distance + halfWidth;
    return scene.SurfaceBetween(r.o + a * u, r.o + b * u);
}

namespace {

// Where the segment from a to b crosses a surface, by bisection on which objects are inside;
// nullopt if no object's inside differs between its ends.
std::optional<Point3> BisectCrossing(const RenderScene &scene, Point3 a, Point3 b) {
    if (!scene.SurfaceBetween(a, b)) return std::nullopt;
    for (int i = 0; i < 64; ++i) {
        const Point3 m = a + 0.5 * (b - a);
        if (m == a || m == b) break;
        if (scene.SurfaceBetween(a, m))
            b = m;
        else
            a = m;
    }
    return a + 0.5 * (b - a);
}

std::optional<Vec3> ChordNormal(const RenderScene &scene, const Point3 &p, const Vec3 &d,
                                const Vec3 &u, const Vec3 &w, double h) {
    // Up to 60 degrees from grazing: a crossing of the offset rays lies within h * tan(89 deg).
    const double reach = 60 * h;
    Point3 q[4];
    const Vec3 offsets[4] = {h * u, -h * u, h * w, -h * w};
    for (int k = 0; k < 4; ++k) {
        const Point3 c = p + offsets[k];
        auto x = BisectCrossing(scene, c - reach * d, c + reach * d);
        if (!x) return std::nullopt;
        q[k] = *x;
    }
    const Vec3 n = Cross(q[0] - q[1], q[2] - q[3]);
    if (!(Length(n) > 0)) return std::nullopt;
    return FaceForward(Normalize(n), -d);
}

}  // namespace

std::optional<Vec3> NormalFromInside(const RenderScene &scene, int x, int y, const Verdict &v,
                                     double agreeDegrees) {
    if (!v.hit) return std::nullopt;
    const Ray r = scene.GetCamera().GenerateRay(x + 0.5, y + 0.5);
    const Vec3 d = Normalize(r.d);
    const Point3 p = r.o + v.depth * d;
    Vec3 u = Cross(d, std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0});
    u = Normalize(u);
    const Vec3 w = Cross(d, u);
    // A hundred-thousandth of the distance: far below a pixel, far above rounding.
    const double h = 1e-5 * v.depth;
    auto a = ChordNormal(scene, p, d, u, w, h), b = ChordNormal(scene, p, d, u, w, h / 4);
    if (!a || !b) return std::nullopt;
    const double c = std::clamp(Dot(*a, *b), -1.0, 1.0);
    if (Degrees(std::acos(c)) > agreeDegrees) return std::nullopt;
    return b;
}

}  // namespace zs
