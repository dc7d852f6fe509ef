// The scenes under scenes/, discovered at run time so every new scene is tested.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace zs::testing_util {

inline std::vector<std::string> SceneNames() {
    std::vector<std::string> names;
    for (const auto &e : std::filesystem::directory_iterator(ZEROSET_SOURCE_DIR "/scenes"))
        if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
    std::sort(names.begin(), names.end());
    return names;
}

}  // namespace zs::testing_util
