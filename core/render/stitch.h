// Work splitting for a scheduler: an image rendered as windows (render --region, --tile) on any
// number of processes or machines, then put back together by stitch. Each window's image carries
// where it belongs in its metadata, so the pieces can be stitched in any order, from any names.
#pragma once

#include <string>
#include <vector>

#include "core/render/render.h"

namespace zs {

// The metadata key of a window's image (PNG tEXt, EXR string attribute) and its value,
// "X0,Y0,X1,Y1,W,H": the window in pixels of the full W x H image (y down, X1 and Y1 exclusive).
inline constexpr const char *kWindowKey = "zeroset:window";
std::string FormatWindow(const PixelWindow &window, int width, int height);
// False unless `text` is exactly six integers as FormatWindow writes them.
bool ParseWindow(const std::string &text, PixelWindow *window, int *width, int *height);

// Tile `index` of `count` of a width x height image: `count` horizontal bands of whole rows, the
// first height % count of them one row taller, which together cover the image exactly once.
// Needs 0 <= index < count <= height.
PixelWindow TileWindow(int index, int count, int width, int height);

// Reads the images `tiles` (each written with a window, see above), checks that they are all of
// the same full image (size, channels, sample type, file format), that none overlap and that
// together they cover it, and writes the full image to `out` atomically, in the tiles' format,
// which `out`'s extension must name: the samples are copied, never converted, so the result has
// the bits of a whole render. Returns "" on success, else why not (and writes nothing).
std::string StitchTiles(const std::vector<std::string> &tiles, const std::string &out);

}  // namespace zs
