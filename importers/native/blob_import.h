// Reads the `blob` and `blob_tree` shapes of the native format (docs/scene-format.md,
// "Metaballs"). Errors are SceneErrors at file:line:col.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/model/limits.h"
#include "core/model/scene.h"

namespace zs {

// `limits.blobComponents` bounds a `generate` before it makes anything.
BlobDesc ReadBlobShape(const YAML::Node &n, const std::string &file, const Limits &limits);
BlobTreeDesc ReadBlobTreeShape(const YAML::Node &n, const std::string &file);

}  // namespace zs
