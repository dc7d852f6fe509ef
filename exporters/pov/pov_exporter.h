// Writes a SceneDesc as an equivalent POV-Ray 3.7 scene.
#pragma once

#include <string>

#include "core/scene/scene.h"

namespace zs {

struct PovExportOptions {
    // Beauty: the scene's own materials. The others replace every texture with an emitted colour
    // that encodes a geometry value (REFERENCE.md §1), for comparison with the native AOVs.
    enum class Mode { Beauty, Depth, Normal, Mask };
    Mode mode = Mode::Beauty;
    int width = 320, height = 240;  // for the camera's default `right` (square pixels)
    double depthMax = 100;          // Depth mode: encoded value = min(distance / depthMax, 1)
    bool approximate = false;       // allow inexact exports, with a warning comment per object
};

// Throws SceneError at the object's location for anything POV-Ray 3.7 cannot express exactly
// (unless options.approximate).
// Geometry modes (no lights, every texture replaced by an emitted colour, in world space):
//   Mask:   1 where an object is hit, background 0.
//   Depth:  grey min(|hit - camera.location| / depthMax, 1), background 1.
//   Normal: channel v encodes n_i = sin((2v - 1) pi / 2), n facing the ray; background 0.
// bounded_by and clipped_by objects are in the object's own space (its transform moves them).
std::string ExportPov(const SceneDesc &scene, const PovExportOptions &options);

// POV-Ray's coefficient order for poly/cubic/quartic: descending lexicographic in (i, j, k)
// over i + j + k <= degree. Index of x^i y^j z^k, and the number of coefficients.
int PovPolyIndex(int degree, int i, int j, int k);
int PovPolyCoefficientCount(int degree);

}  // namespace zs
