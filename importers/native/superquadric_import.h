// The native importer's superquadric kinds (docs/scene-format.md, "Superquadrics and
// isosurfaces"): superellipsoid, supertorus, ratioquadric, isosurface, batman. Values are read
// by the scene's YamlReader, so messages and places are those of every other kind.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/model/scene.h"
#include "importers/native/yaml_reader.h"

namespace zs {

bool IsSuperquadricKind(const std::string &kind);
// `n` is the kind's map (already checked to be one).
ShapeDesc ReadSuperquadricShape(const std::string &kind, const YAML::Node &n,
                                const YamlReader &reader);

}  // namespace zs
