// Reading one YAML (or JSON) document with yaml-cpp 0.7, safely and with located errors. Shared by
// the native scene importer and the campaign file (validate/campaign.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <string_view>

#include "core/model/scene.h"

namespace zs {

// The one document in `text`, or an undefined node for an empty file. Throws SceneError at
// "file:line:col" for a syntax error, for nesting past yaml-cpp's depth limit (followed by
// `depthNote(depth)` when given, in parentheses), and for a second document ("`what` holds one
// YAML document").
YAML::Node LoadYamlDocument(std::string_view text, const std::string &file,
                            const std::string &what,
                            const std::function<std::string(int)> &depthNote = {});

// yaml-cpp's 0-based mark as a 1-based FileLoc (0: unknown).
FileLoc YamlLoc(const std::string &file, const YAML::Mark &mark);

}  // namespace zs
