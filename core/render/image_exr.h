// The lean output path for OpenEXR: the beauty and the Blender multilayer file that the Blender
// add-on asks for on every frame, written with OpenEXR's core C library (which links only zlib and
// loads hundreds of times faster) instead of OpenImageIO's module (image_module.h; the load times:
// docs/bench.md, "Start-up"). Same channel names, pixel types and compression (ZIP) as the module's
// writer, so readers see the same file.
#pragma once

#include <string>
#include <vector>

#include "core/render/image_io.h"

namespace zs {

// A beauty or AOV EXR of a 1-4 channel image (Y; R,G,B; R,G,B,A as stored, premultiplied), in half
// float, atomically, with `text` as string attributes (ImageWriteOptions::text). Returns "" on
// success, else the error, leaving no file behind.
std::string WriteExr(const std::string &path, const Image &image,
                     const std::vector<std::pair<std::string, std::string>> &text = {});

// Samples as ReadStoredImage read them (half or float, interleaved), as planes of the same
// names: what WriteExr writes for a whole render, so that a stitched image is the same file.
std::string WriteStoredExr(const std::string &path, const StoredImage &image);

// WriteLayeredExr's work once its arguments are checked: 32-bit float channels named as given.
std::string WriteExrChannels(const std::string &path, const std::vector<ExrChannel> &channels);

}  // namespace zs
