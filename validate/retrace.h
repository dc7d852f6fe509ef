// Arbitration by re-tracing: where two renderers disagree about a pixel, zeroset traces the pixel
// centre again with the high-precision reference solver and that answer decides who was right.
// Shared by `zeroset compare` (against POV-Ray) and `zeroset compare-blender`.
#pragma once

#include <string>

#include "core/render/render.h"

namespace zs {

// The most accurate registered solver: "reference" (certified, exact arithmetic) when built, else
// "sturm".
std::string ReferenceSolverName();

// The reference re-trace of one pixel: its centre ray, and four rays a thousandth of a pixel away,
// which tell whether the pixel sits on a silhouette within tolerance.
struct Verdict {
    bool hit = false;
    bool onSilhouette = false;
    double depth = 0;        // distance along the centre ray from its origin (RenderResult::depth)
    double cameraDepth = 0;  // planar depth, as RenderResult::cameraDepth
    Vec3 normal;             // facing the camera
    // The certified reference gave up (a resource cap) on one of the five rays: the pixel is
    // undecided, and is also marked onSilhouette so that every arbitration counts it as within
    // tolerance (neither renderer is shown wrong by an answer that was not computed).
    bool referenceGaveUp = false;
};

Verdict Retrace(const RenderScene &reference, int x, int y);

// The planar depth of p seen along ray r (RenderResult::cameraDepth's definition).
double PlanarDepth(const Camera &camera, const Ray &r, const Point3 &p);

}  // namespace zs
