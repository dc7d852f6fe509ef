// The POV-Ray 3.7 SDL importer: a .pov file (with its #includes) read into the scene model.
// Floors (docs/pov-import.md, "Layers"): the lexer (sdl_lexer.h), the token stream with its
// directives (sdl_stream.h), expressions (sdl_expr.h), textures (sdl_texture.h), objects
// (sdl_object.h) and the scene (sdl_parser.h), each calling only down. Every message carries
// file:line:col and the chain of includes and macro calls that led there.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.h"

namespace zs {

struct PovImportOptions {
    int width = 320, height = 240;  // image_width, image_height (POV-Ray's +W, +H)
    double clock = 0;               // POV-Ray's clock (+K)
    // An animation's frames (POV-Ray's +KFI/+KFF and +KI/+KF): frame_number, initial_frame,
    // final_frame, initial_clock, final_clock; clock_on is final_frame > initial_frame.
    int frameNumber = 0, initialFrame = 0, finalFrame = 0;
    double initialClock = 0, finalClock = 0;
    // -L/--include-path folders, searched after the scene's own folder and before POV-Ray's
    // library paths (read from povray.ini, as POV-Ray reads them).
    std::vector<std::string> includePaths;
    bool skipUnsupported = false;  // objects zeroset does not model: a warning each, not an error
    // Bounds on work, so that no input runs unbounded.
    long long maxTokens = 50'000'000;   // tokens read, loops and macros included (~5 s)
    int maxLoopIterations = 1'000'000;  // per #while / #for
    int maxMacroDepth = 200;
    int maxIncludeDepth = 64;
    int maxNesting = 1000;  // parentheses, vectors, objects and blocks inside one another
    // Everything else (image size, objects, CSG depth, ...), checked by Validate() and kept in
    // the scene; LoadSceneFile() also sets the five fields above from its sdl_* entries.
    Limits limits;
    // #debug and #warning text (default: written to stderr).
    std::function<void(const std::string &)> debugOut;
};

// The scene's own source with the places that give it its appearance, so that it can be written
// back with only those replaced: POV-Ray then renders the original's geometry itself, every
// object, macro, CSG operation and flag included (validate/compare's geometry images,
// docs/compare.md, "Three kinds of evidence"). Recorded while the scene is read: only what POV-Ray
// would execute is recorded.
struct PovSourceEdit {
    enum class Kind {
        Texture,          // texture { } of an object, a mesh triangle, a blob component, #default
        Pigment,          // pigment { } likewise
        Finish,           // finish { }
        Normal,           // normal { } (a bump pattern)
        Interior,         // interior { }
        Material,         // material { }
        InteriorTexture,  // interior_texture { }
        Remove,           // a statement or an item that only changes the picture: background,
                          // fog, sky_sphere, rainbow, atmospheric media, radiosity, photons, a
                          // camera's focal blur and normal
    };
    Kind kind = Kind::Texture;
    size_t begin = 0, end = 0;  // bytes [begin, end) of the file's text
};
struct PovSourceFile {
    std::string path;         // as read
    std::string includeName;  // as #include named it; empty for the scene file
    std::string text;
    std::vector<PovSourceEdit> edits;  // ascending, not overlapping
};
struct PovSource {
    std::vector<PovSourceFile> files;  // the scene file first, then each include with an edit
    // Why the source cannot be written back ("file:line:col: ..."), or empty.
    std::string problem;
};

struct PovImportResult {
    SceneDesc scene;
    std::vector<std::string> warnings;  // "file:line:col: warning: ..."
    // Appearance the native model cannot express (patterns, normals, filter/transmit, ...):
    // one entry per location. Geometry is exact either way; the beauty image lacks these.
    std::vector<std::string> approximations;
    // Objects left out with --skip-unsupported ("file:line:col: mesh2").
    std::vector<std::string> skipped;
    // The source and its appearance, for rendering the original's geometry in POV-Ray.
    PovSource source;
};

// Reads a .pov file. Throws SceneError (file:line:col: error: ..., with the include/macro chain)
// on any error.
PovImportResult LoadPovScene(const std::string &path, const PovImportOptions &opt = {});
// The same from text; `name` is the file name for messages and the folder for #include.
PovImportResult ParsePovScene(std::string_view text, const std::string &name,
                              const PovImportOptions &opt = {});

// POV-Ray's own include folders: the Library_Path entries of povray.ini (the user's
// ~/.povray/3.7/povray.ini, then /etc/povray/3.7/povray.ini), in order.
std::vector<std::string> PovLibraryPaths();

}  // namespace zs
