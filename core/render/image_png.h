// The lean output path: the formats every render writes (PNG here), encoded in the program itself
// with libpng, which loads hundreds of times faster than OpenImageIO (docs/bench.md, "Start-up"),
// so that a render does not pay for loading the image module (image_module.h) just to write its
// result. The pixel values are those the module writes (same transfer function, straight alpha and
// rounding); the bytes are libpng's own.
#pragma once

#include <string>

#include "core/render/image_io.h"

namespace zs {

// The temporary name WriteImage writes to before renaming it to `path`: in the same folder, so the
// rename is atomic, with the extension kept (the module's writers pick the format by it).
std::string TemporaryImagePath(const std::string &path);
// The last step of every atomic image write: renames the complete temporary file `tmp` to `path`.
// On failure `tmp` is removed and the error returned; after an interrupt (core/render/interrupt.h)
// `tmp` is removed and Interrupted thrown, so an interrupted command leaves no new file.
// afterInterrupt: rename it anyway (ImageWriteOptions::afterInterrupt).
std::string CommitTemporaryImage(const std::string &tmp, const std::string &path,
                                 bool afterInterrupt = false);

// Writes an 8- or 16-bit PNG of a 1-4 channel image (grey, grey+alpha, RGB, RGBA; a 4-channel
// image is premultiplied and stored straight), sRGB-encoded with an sRGB chunk or linear with
// gAMA 1.0, atomically. Returns "" on success, else the error, leaving no file behind.
std::string WritePng(const std::string &path, const Image &image, const ImageWriteOptions &opts);

// Reads an 8- or 16-bit grey or RGB PNG (no alpha, no palette) as stored: each sample divided by
// 255 or 65535, as the module's ReadImage reads it, so that reading POV-Ray's images (compare)
// does not load OpenImageIO. *handled is false, and nothing is read, for a file that is not such
// a PNG (the caller gives it to the module, whose rules for alpha and palettes are kept); else the
// result is the read's: false with *error set on a damaged file.
bool ReadPlainPng(const std::string &path, Image *image, std::string *error, bool *handled);

// Samples as ReadStoredImage read them (8 or 16 bits) through the same encoder as WritePng, so
// that a stitched image is byte for byte the file a whole render writes. sRGB when the stored
// colour space is "sRGB", else linear (gAMA 1.0).
std::string WriteStoredPng(const std::string &path, const StoredImage &image);

// A palette PNG's pixel indices, one byte a pixel, rows from the top; false (and none) for any
// other file or one whose size is not width x height.
bool ReadPngPaletteIndices(const std::string &path, int width, int height,
                           std::vector<std::uint8_t> *indices);

}  // namespace zs
