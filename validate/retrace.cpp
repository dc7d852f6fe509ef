#include "validate/retrace.h"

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
    }
    const double e = 1e-3;
    const double offsets[4][2] = {{e, 0}, {-e, 0}, {0, e}, {0, -e}};
    for (const auto &o : offsets) {
        auto si = ref.FirstHit(cam.GenerateRay(x + 0.5 + o[0], y + 0.5 + o[1]));
        if (si.has_value() != v.hit) v.onSilhouette = true;
        // A jump in depth within a thousandth of a pixel is an occluding edge.
        if (si && v.hit &&
            std::abs(Distance(si->p, r.o) - v.depth) > 1e-3 * v.depth)
            v.onSilhouette = true;
    }
    if (ThreadStats().referenceGaveUp != gaveUpBefore) v.referenceGaveUp = v.onSilhouette = true;
    return v;
}

}  // namespace zs
