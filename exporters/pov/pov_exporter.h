// Writes a SceneDesc as an equivalent POV-Ray 3.7 scene.
#pragma once

#include <string>

#include "core/model/scene.h"
#include "core/render/aov.h"

namespace zs {

struct PovExportOptions {
    // Beauty: the scene's own materials. The others replace every texture with an emitted colour
    // that encodes a geometry value (docs/compare.md, "The encodings"), for comparison with the
    // native AOVs.
    enum class Mode { Beauty, Depth, Normal, Mask };
    Mode mode = Mode::Beauty;
    int width = 320, height = 240;  // for the camera's default `right` (square pixels)
    DepthFog depthFog;              // Depth mode: the three fogs (core/render/aov.h)
    bool approximate = false;       // allow inexact exports, with a warning comment per object
};

// Throws SceneError at the object's location for anything POV-Ray 3.7 cannot express exactly
// (unless options.approximate).
// Geometry modes (every texture replaced by one that encodes a geometry value; lights do not
// matter, no finish but emission is on):
//   Mask:   1 where an object is hit, background 0.
//   Depth:  black objects in three fogs, channel j = 1 − exp(−d / depthFog.distance[j]) with d
//           the distance along the camera ray (core/render/aov.h).
//   Normal: channel v encodes n_i = sin((2v - 1) pi / 2), n facing the ray (POV-Ray's slope
//           pattern, which reads the world-space normal whatever the texture's transform);
//           background 0.
// bounded_by and clipped_by objects are in the object's own space (its transform moves them).
std::string ExportPov(const SceneDesc &scene, const PovExportOptions &options);

// The SDL of a geometry mode (used with assumed_gamma 1), as pieces that also turn a user's own
// .pov into a geometry image
// (validate/compare: every texture, pigment, finish, normal, interior and material block of the
// scene replaced by these). Every piece is independent of where the texture sits and of its
// transforms: a constant, the slope pattern (world-space normals) or black under fog.
struct PovGeometrySdl {
    std::string texture;   // the body of texture { } (a pigment and a finish)
    std::string pigment;   // the body of pigment { }
    std::string finish;    // the body of finish { }
    std::string prologue;  // first in the scene, one line: #default { texture { ... } }
    std::string epilogue;  // last: background, the depth fogs
};
PovGeometrySdl PovGeometryEncoding(PovExportOptions::Mode mode, const DepthFog &fog);

// POV-Ray's coefficient order for poly/cubic/quartic: descending lexicographic in (i, j, k)
// over i + j + k <= degree. Index of x^i y^j z^k, and the number of coefficients.
int PovPolyIndex(int degree, int i, int j, int k);
int PovPolyCoefficientCount(int degree);

}  // namespace zs
