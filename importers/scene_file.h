// One entry point for scene files: native YAML/JSON or POV-Ray SDL, chosen by the extension.
#pragma once

#include <string>

#include "importers/pov/pov_importer.h"

namespace zs {

// Is this a POV-Ray scene (.pov, any case)?
bool IsPovScene(const std::string &path);

struct LoadedScene {
    SceneDesc scene;
    bool pov = false;
    PovImportResult report;  // .pov only: warnings, approximations, skipped objects
};

// Reads a scene. A .pov file is parsed for the image size and clock in `pov` (its
// image_width, image_height and clock); a native file ignores them. Both are held to `limits`
// (the .pov importer's bounds included). Throws SceneError.
LoadedScene LoadSceneFile(const std::string &path, const PovImportOptions &pov = {},
                          const Limits &limits = {});

}  // namespace zs
