#include "importers/scene_file.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "importers/native/native_importer.h"

namespace zs {

bool IsPovScene(const std::string &path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".pov";
}

LoadedScene LoadSceneFile(const std::string &path, const PovImportOptions &pov) {
    LoadedScene out;
    if (IsPovScene(path)) {
        out.pov = true;
        out.report = LoadPovScene(path, pov);
        out.scene = std::move(out.report.scene);
        out.report.scene = SceneDesc{};
    } else {
        out.scene = LoadNativeScene(path);
    }
    return out;
}

}  // namespace zs
