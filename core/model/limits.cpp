#include "core/model/limits.h"

#include <cerrno>
#include <cstdlib>

namespace zs {

const std::vector<LimitInfo> &LimitTable() {
    static const std::vector<LimitInfo> table = {
        {"image_side", &Limits::imageSide, 1, 1 << 20, "image width and height, pixels"},
        {"image_pixels", &Limits::imagePixels, 1, int64_t(1) << 36, "width x height"},
        {"objects", &Limits::objects, 1, int64_t(1) << 40,
         "objects in the scene, CSG nodes, bounded_by and clipped_by included"},
        {"csg_depth", &Limits::csgDepth, 1, 100'000,
         "objects inside one another (CSG children, bounded_by, clipped_by)"},
        {"expr_nodes", &Limits::exprNodes, 1, 1'000'000, "nodes of one isosurface function"},
        {"iso_depth", &Limits::isoDepth, 1, kMaxIsoDepth,
         "interval halvings of a ray's segment through an isosurface"},
        {"iso_pieces", &Limits::isoPieces, 1, int64_t(1) << 30,
         "interval pieces examined per ray segment through an isosurface"},
        {"mesh_triangles", &Limits::meshTriangles, 1, int64_t(1) << 32, "triangles of one mesh"},
        {"blob_components", &Limits::blobComponents, 1, int64_t(1) << 32, "components of one blob"},
        {"sdl_tokens", &Limits::sdlTokens, 1, int64_t(1) << 40,
         ".pov: tokens read, loops and macros included"},
        {"sdl_loop", &Limits::sdlLoop, 1, int64_t(1) << 31, ".pov: iterations of one #while/#for"},
        {"sdl_macro_depth", &Limits::sdlMacroDepth, 1, 10'000,
         ".pov: macro calls inside one another"},
        {"sdl_include_depth", &Limits::sdlIncludeDepth, 1, 1000,
         ".pov: #include inside one another"},
        {"sdl_nesting", &Limits::sdlNesting, 1, 100'000,
         ".pov: parentheses, vectors, objects and blocks inside one another"},
    };
    return table;
}

std::string SetLimit(Limits &limits, const std::string &assignment) {
    size_t eq = assignment.find('=');
    std::string name = assignment.substr(0, eq);
    std::string known;
    for (const LimitInfo &l : LimitTable())
        known += std::string(known.empty() ? "" : ", ") + l.name;
    if (eq == std::string::npos)
        return "expected NAME=VALUE, got '" + assignment + "' (names: " + known + ")";
    for (const LimitInfo &l : LimitTable()) {
        if (name != l.name) continue;
        std::string text = assignment.substr(eq + 1);
        errno = 0;
        char *end = nullptr;
        long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != 0 || errno == ERANGE || v < l.min || v > l.max)
            return "limit " + name + " expects an integer in " + std::to_string(l.min) + ".." +
                   std::to_string(l.max) + ", got '" + text + "'";
        limits.*l.field = v;
        return "";
    }
    return "unknown limit '" + name + "' (names: " + known + ")";
}

std::string LimitNote(const char *name, int64_t value) {
    return std::string("limit ") + name + " = " + std::to_string(value) +
           "; raise it with --limit " + name + "=N";
}

std::string CheckImageSize(int64_t width, int64_t height, const Limits &limits) {
    if (width < 1 || height < 1)
        return "the image size " + std::to_string(width) + "x" + std::to_string(height) +
               " must be at least 1x1";
    if (width > limits.imageSide || height > limits.imageSide)
        return "the image size " + std::to_string(width) + "x" + std::to_string(height) +
               " exceeds the " + LimitNote("image_side", limits.imageSide);
    // Both sides are at most 2^20 here, so the product does not overflow.
    if (width * height > limits.imagePixels)
        return "the image size " + std::to_string(width) + "x" + std::to_string(height) + " (" +
               std::to_string(width * height) + " pixels) exceeds the " +
               LimitNote("image_pixels", limits.imagePixels);
    return "";
}

}  // namespace zs
