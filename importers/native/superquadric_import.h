// The native importer's superquadric kinds (docs/scene-format.md, "Superquadrics and
// isosurfaces"): superellipsoid, supertorus, ratioquadric, isosurface, batman. The reader's own
// value parsers are passed in, so messages and locations are the same as for every other kind.
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <initializer_list>
#include <string>

#include "core/model/scene.h"

namespace zs {

struct SuperquadricReaderHooks {
    std::function<double(const YAML::Node &)> number;
    std::function<Vec3(const YAML::Node &)> vector;
    std::function<std::string(const YAML::Node &)> string;
    std::function<void(const YAML::Node &, const std::string &,
                       std::initializer_list<const char *>)>
        checkKeys;
    std::function<FileLoc(const YAML::Node &)> loc;
    // A byte offset inside a scalar's value, as a place in the file.
    std::function<FileLoc(const YAML::Node &, size_t)> offsetLoc;
};

bool IsSuperquadricKind(const std::string &kind);
// `n` is the kind's map (already checked to be one).
ShapeDesc ReadSuperquadricShape(const std::string &kind, const YAML::Node &n,
                                const SuperquadricReaderHooks &h);

}  // namespace zs
