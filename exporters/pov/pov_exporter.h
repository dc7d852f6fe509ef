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
std::string ExportPov(const SceneDesc &scene, const PovExportOptions &options);

}  // namespace zs
