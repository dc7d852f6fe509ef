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

LoadedScene LoadSceneFile(const std::string &path, const PovImportOptions &pov,
                          const Limits &limits) {
    LoadedScene out;
    if (IsPovScene(path)) {
        out.pov = true;
        PovImportOptions po = pov;
        po.limits = limits;
        po.maxTokens = limits.sdlTokens;
        po.maxLoopIterations = int(limits.sdlLoop);
        po.maxMacroDepth = int(limits.sdlMacroDepth);
        po.maxIncludeDepth = int(limits.sdlIncludeDepth);
        po.maxNesting = int(limits.sdlNesting);
        out.report = LoadPovScene(path, po);
        out.scene = std::move(out.report.scene);
        out.report.scene = SceneDesc{};
    } else {
        out.scene = LoadNativeScene(path, limits);
    }
    return out;
}

}  // namespace zs
