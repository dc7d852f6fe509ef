// The native scene format (YAML; JSON loads too). Format reference: docs/scene-format.md.
#pragma once

#include <string>
#include <string_view>

#include "core/model/scene.h"

namespace zs {

// Reads and validates a scene file. Throws SceneError (with file:line:col) on any problem,
// including a missing or unreadable file.
// `limits` are checked by Validate() and kept in SceneDesc::limits.
SceneDesc LoadNativeScene(const std::string &path, const Limits &limits = {});
// The same from text; `name` is used as the file name in locations.
SceneDesc ParseNativeScene(std::string_view text, const std::string &name,
                           const Limits &limits = {});

}  // namespace zs
