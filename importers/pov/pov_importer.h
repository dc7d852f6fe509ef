// The POV-Ray 3.7 SDL importer: a .pov file (with its #includes) read into the scene model.
// Layers (DESIGN.md §10): the lexer (sdl_lexer.h), the directive interpreter and expression
// evaluator (sdl_stream.cpp, sdl_expr.cpp), and the scene builder (sdl_scene.cpp) that turns
// object blocks into descs. Every message carries file:line:col and the chain of includes and
// macro calls that led there.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/scene/scene.h"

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

struct PovImportResult {
    SceneDesc scene;
    std::vector<std::string> warnings;  // "file:line:col: warning: ..."
    // Appearance the native model cannot express (patterns, normals, filter/transmit, ...):
    // one entry per location. Geometry is exact either way; the beauty image lacks these.
    std::vector<std::string> approximations;
    // Objects left out with --skip-unsupported ("file:line:col: mesh2").
    std::vector<std::string> skipped;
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
