// Bounds on the work one scene may ask for, so that every import, render and export finishes or
// stops with a message. One struct with documented defaults; the CLI changes any of them with
// `--limit name=value` (docs/limits.md). Importers store the limits they were given in
// SceneDesc::limits; Validate() checks the scene against them and the renderer obeys them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace zs {

struct Limits {
    int64_t imageSide = 16384;           // image width and height, pixels
    int64_t imagePixels = 100'000'000;   // width x height (about 1.6 GB of float RGBA)
    int64_t objects = 1'000'000;         // objects, CSG nodes and bounds/clips included
    int64_t csgDepth = 1000;             // objects inside one another (CSG, bounded_by, clipped_by)
    int64_t exprNodes = 100'000;         // nodes of one isosurface function
    int64_t isoDepth = 34;               // interval halvings of one ray segment (at most 60)
    int64_t isoPieces = 2000;            // interval pieces per ray segment, then sign tests only
    int64_t meshTriangles = 50'000'000;  // triangles of one mesh (~2.4 GB with its BVH)
    int64_t blobComponents = 10'000'000;  // components of one blob
    // The POV-Ray SDL importer (PovImportOptions takes them from here).
    int64_t sdlTokens = 50'000'000;  // tokens read, loops and macros included (~5 s)
    int64_t sdlLoop = 1'000'000;     // iterations of one #while / #for
    int64_t sdlMacroDepth = 200;     // macro calls inside one another
    int64_t sdlIncludeDepth = 64;    // #include inside one another
    int64_t sdlNesting = 1000;       // parentheses, vectors, objects and blocks inside one another
};

// The upper bound of `isoDepth`: the subdivision stack is a fixed array of this size.
inline constexpr int kMaxIsoDepth = 60;

// One limit as the CLI and docs/limits.md name it.
struct LimitInfo {
    const char *name;
    int64_t Limits::*field;
    int64_t min, max;  // the values --limit accepts
    const char *what;  // what it bounds
};
const std::vector<LimitInfo> &LimitTable();

// Parses "name=value" into `limits`; returns "" or the error message (naming the known limits).
std::string SetLimit(Limits &limits, const std::string &assignment);

// The name=value text of a limit, for messages: "limit image_side = 16384".
std::string LimitNote(const char *name, int64_t value);

// "" if a width x height image is within the limits, else why not (naming the limit).
std::string CheckImageSize(int64_t width, int64_t height, const Limits &limits);

}  // namespace zs
