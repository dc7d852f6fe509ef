#include "validate/pov_original.h"

#include <algorithm>

#include "system/atomic_file.h"

namespace zs {

namespace {

std::string Replacement(PovSourceEdit::Kind kind, const PovGeometrySdl &g) {
    using Kind = PovSourceEdit::Kind;
    switch (kind) {
        case Kind::Texture:
            return "texture { " + g.texture + " }";
        case Kind::Pigment:
            return "pigment { " + g.pigment + " }";
        case Kind::Finish:
            return "finish { " + g.finish + " }";
        case Kind::Normal:
            return "normal { bumps 0 }";
        case Kind::Interior:
            return "interior { }";
        case Kind::Material:
            return "material { texture { " + g.texture + " } }";
        case Kind::InteriorTexture:
            return "interior_texture { " + g.texture + " }";
        case Kind::Remove:
            return "";
    }
    return "";
}

}  // namespace

std::string RewriteSourceFile(const PovSourceFile &file, const PovGeometrySdl &g, bool isScene) {
    std::string out;
    // On the first line, which the user's first line then continues: no line number moves.
    // POV-Ray keeps the first assumed_gamma it reads (and the scene's own is removed): the
    // encodings are linear.
    if (isScene) out += "global_settings { assumed_gamma 1.0 } " + g.prologue + " ";
    size_t at = 0;
    for (const PovSourceEdit &e : file.edits) {
        out.append(file.text, at, e.begin - at);
        out += Replacement(e.kind, g);
        // The replaced text's newlines, so that every later line keeps its number.
        out.append(size_t(std::count(file.text.begin() + long(e.begin),
                                     file.text.begin() + long(e.end), '\n')),
                   '\n');
        at = e.end;
    }
    out.append(file.text, at, std::string::npos);
    if (isScene) out += "\n" + g.epilogue;
    return out;
}

std::string WriteOriginalForGeometry(const PovSource &source, PovExportOptions::Mode mode,
                                     const DepthFog &fog, const std::filesystem::path &dir,
                                     std::string *error) {
    namespace fs = std::filesystem;
    if (!source.problem.empty()) {
        *error = source.problem;
        return "";
    }
    if (source.files.empty()) {
        *error = "the scene's source was not recorded";
        return "";
    }
    const PovGeometrySdl g = PovGeometryEncoding(mode, fog);
    std::string scenePath;
    for (size_t i = 0; i < source.files.size(); ++i) {
        const PovSourceFile &f = source.files[i];
        const fs::path target =
            i == 0 ? dir / fs::path(f.path).filename() : dir / fs::path(f.includeName);
        std::error_code ec;
        fs::create_directories(target.parent_path(), ec);
        if (std::string err = WriteFileAtomically(target.string(), RewriteSourceFile(f, g, i == 0));
            !err.empty()) {
            *error = err;
            return "";
        }
        if (i == 0) scenePath = target.string();
    }
    return scenePath;
}

}  // namespace zs
