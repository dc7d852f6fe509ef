// zeroset's exact render of a scene against Blender's render of its polygonised metaballs (Cycles
// or Workbench on the mesh Blender tessellates at render_resolution), both as Blender multilayer
// EXRs with one sample through each pixel centre. Coverage (alpha > 0.5) is compared pixel by
// pixel; every pixel whose coverage differs is re-traced with the reference solver, which says who
// is right, and located against the exact silhouette: a polygonisation with cells of size c moves
// the silhouette by up to about c, i.e. c / (pixel footprint at that depth) pixels, so a
// disagreement farther than that from the exact silhouette is not explained by the polygonisation.
// On pixels both cover, the planar depths are compared; where Blender's surface is farther than c
// from zeroset's, the reference says whether the exact surface is where zeroset put it.
#pragma once

#include <string>
#include <vector>

#include "core/model/scene.h"
#include "core/render/blender_exr.h"

namespace zs {

struct BlenderCompareOptions {
    // Blender's polygonisation cell size (the metaball's render_resolution) in scene units, with
    // the object unscaled; <= 0: unknown, every disagreement counts as beyond tolerance.
    double cellSize = 0;
    int searchRadius = 24;  // pixels searched around a disagreement for the exact silhouette
    int threads = 0;        // re-traces; 0: all cores
};

// Whom the reference re-trace of a pixel centre supports.
enum class Support { Exact, Other, Undecided };

struct CoverageDispute {
    int x = 0, y = 0;
    bool exactHit = false;  // zeroset's coverage here; the other renderer has the opposite
    Support reference = Support::Undecided;  // Undecided: the centre is within 1e-3 px of an edge
    // Pixels from the centre to the exact silhouette: the nearest crossing found by bisection with
    // the reference solver towards the nearest pixels zeroset covers differently, an upper bound
    // on the true distance; infinity when no such pixel is within searchRadius.
    double edgeDistance = 0;
    double tolerance = 0;  // the polygonisation error here in pixels (cellSize / footprint)
};

struct BlenderComparison {
    int width = 0, height = 0;
    double cellSize = 0;
    std::string referenceSolver;
    int exactCovered = 0, otherCovered = 0;
    // The metaball's size: the diagonal of the box around the exact surface's visible points.
    double size = 0;

    // Coverage, at pixel centres.
    int disagree = 0, exactOnly = 0, otherOnly = 0;
    int supportsExact = 0, supportsOther = 0, undecided = 0;
    int beyondTolerance = 0;                           // edgeDistance > tolerance
    double meanEdgeDistance = 0, maxEdgeDistance = 0;  // pixels, over the disputes
    double maxEdgeRatio = 0;                           // max edgeDistance / tolerance
    double meanTolerance = 0;                          // pixels, over the disputes
    std::vector<CoverageDispute> disputes;

    // Depth on pixels both cover: |planar depth difference|, and an upper bound on the distance
    // from Blender's surface point to the exact surface (the shortest of the segments to it along
    // the camera ray and along the exact normal either way), which stays meaningful where the view
    // grazes the surface and the depth difference does not.
    int depthCompared = 0;
    double depthMean = 0, depthMax = 0, surfaceMean = 0, surfaceMax = 0;
    int depthMaxX = 0, depthMaxY = 0;
    // Pixels whose surface distance exceeds cellSize, and the reference's verdict on them: Exact
    // when its depth equals zeroset's (1e-5 relative), Other when it is within cellSize of
    // Blender's and not zeroset's, else undecided (also on an occluding edge).
    int depthOverTolerance = 0, depthSupportsExact = 0, depthSupportsOther = 0, depthUndecided = 0;

    std::string error;  // not empty: the images could not be compared
};

// `exact`: zeroset's passes (Combined alpha = coverage, Depth, Normal in Blender axes); `other`:
// Blender's (Normal unused). `scene`: the native scene zeroset rendered (the add-on's JSON), for
// the camera and the reference re-traces. Throws SceneError for a scene that cannot be built.
BlenderComparison CompareWithBlender(const SceneDesc &scene, const BlenderPasses &exact,
                                     const BlenderPasses &other,
                                     const BlenderCompareOptions &options);

// The claim the study checks: every coverage disagreement within the polygonisation error of the
// exact silhouette, and the reference never on Blender's side (coverage or depth).
bool PolygonisationClaimHolds(const BlenderComparison &c);

// One line for the terminal.
std::string FormatBlenderComparison(const std::string &label, const BlenderComparison &c);
// A JSON object (disputes included when `withDisputes`).
std::string BlenderComparisonJson(const BlenderComparison &c, bool withDisputes);

// The study over renderers and resolutions: docs/blender.md's table and plot.
struct PolygonisationRow {
    std::string renderer;  // "cycles", "workbench"
    long vertices = -1;    // of Blender's polygonisation; -1: unknown
    BlenderComparison result;
};
std::string PolygonisationMarkdown(const std::vector<PolygonisationRow> &rows);
std::string PolygonisationSvg(const std::vector<PolygonisationRow> &rows);

}  // namespace zs
