// Reads the `blob` and `blob_tree` shapes of the native format (docs/scene-format.md,
// "Metaballs"). Values are read by the scene's YamlReader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/model/limits.h"
#include "core/model/scene.h"
#include "importers/native/yaml_reader.h"

namespace zs {

// `limits.blobComponents` bounds a `generate` before it makes anything.
BlobDesc ReadBlobShape(const YAML::Node &n, const YamlReader &reader, const Limits &limits);
BlobTreeDesc ReadBlobTreeShape(const YAML::Node &n, const YamlReader &reader);

}  // namespace zs
