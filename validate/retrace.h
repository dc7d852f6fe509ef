// Arbitration by re-tracing: where two renderers disagree about a pixel, zeroset traces the pixel
// centre again with the high-precision reference solver and that answer decides who was right.
// Shared by `zeroset compare` (against POV-Ray) and `zeroset compare-blender`.
#pragma once

#include <optional>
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
    double pError = 0;       // the hit's error bound (SurfaceInteraction::pError)
    // The certified reference gave up (a resource cap) on one of the five rays: the pixel is
    // undecided, and is also marked onSilhouette so that every arbitration counts it as within
    // tolerance (neither renderer is shown wrong by an answer that was not computed).
    bool referenceGaveUp = false;
};

Verdict Retrace(const RenderScene &reference, int x, int y);

// The reference shares the scene's shapes with the renderer, so an error in their intersection
// code would make both agree and blame POV-Ray. These checks use only Inside() (point
// evaluations of each object's F; RenderScene::SurfaceBetween), which no intersection, culling or
// normal code touches.
//
// Does a surface cross pixel (x, y)'s centre ray within `halfWidth` of `distance` along it?
bool CrossingNear(const RenderScene &scene, int x, int y, double distance, double halfWidth);
// The surface normal at pixel (x, y)'s reference hit from crossings of four rays parallel to the
// centre ray, offset by +-h in two directions across it, each found by bisection on Inside():
// the cross product of the two chords. Computed at two offsets; nullopt unless they agree within
// `agreeDegrees` (a crease or an edge between the rays) or a crossing is not bracketed (a grazing
// surface). Faces the camera.
std::optional<Vec3> NormalFromInside(const RenderScene &scene, int x, int y, const Verdict &v,
                                     double agreeDegrees);

// The planar depth of p seen along ray r (RenderResult::cameraDepth's definition).
double PlanarDepth(const Camera &camera, const Ray &r, const Point3 &p);

}  // namespace zs
