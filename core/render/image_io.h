// Images in memory and on disk. PNG and EXR (up to 4 channels, and layered) are written by the
// program itself (image_png.h, image_exr.h); everything else goes through OpenImageIO in the image
// module (image_module.h), loaded on first use: those calls throw std::runtime_error if it cannot
// be loaded.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/model/material.h"

namespace zs {

// Linear float pixels, row-major from the top-left, `channels` interleaved.
struct Image {
    int width = 0, height = 0, channels = 3;
    std::vector<float> pixels;

    Image() = default;
    Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, 0.f) {}
    float *At(int x, int y) { return &pixels[(size_t(y) * width + x) * channels]; }
    const float *At(int x, int y) const { return &pixels[(size_t(y) * width + x) * channels]; }
};

struct ImageWriteOptions {
    bool srgb = true;  // PNG/TIFF 8-bit: encode sRGB; ignored for EXR (always linear)
    int bits = 8;      // 8 or 16 for PNG/TIFF; EXR is half float
    // Text metadata stored with the pixels (key, value): a tEXt chunk in PNG, a string attribute in
    // EXR; TIFF and JPEG drop it. Render writes its window here ("zeroset:window", stitch.h).
    std::vector<std::pair<std::string, std::string>> text;
    // Write even after an interrupt (PNG only): the report of work that was stopped, which the
    // interrupt asks for rather than forbids.
    bool afterInterrupt = false;
};

// Writes by extension (.png, .exr, .tif/.tiff, .jpg), to a temporary name renamed when complete, so
// a failure leaves no partial file. Returns an empty string on success, else the error.
// A 4-channel image is premultiplied RGBA (the renderer's transparent film). EXR stores it as is,
// premultiplied as EXR expects; PNG and TIFF get straight (unassociated) alpha, the colour divided
// by alpha in linear light before the sRGB encoding, as PNG requires; JPEG, having no alpha,
// refuses it.
std::string WriteImage(const std::string &path, const Image &image, const ImageWriteOptions &opts);

// One channel of a layered EXR: its full name ("ViewLayer.Combined.R") and the image channel that
// holds its values.
struct ExrChannel {
    std::string name;
    const Image *image = nullptr;
    int channel = 0;
};
// Writes one scanline OpenEXR file with 32-bit float channels named exactly as given (OpenEXR
// groups names with dots into layers), all images the same size, atomically like WriteImage.
std::string WriteLayeredExr(const std::string &path, const std::vector<ExrChannel> &channels);
// Reads any format OIIO knows as linear floats (8/16-bit PNG is read as stored, not linearised,
// unless `linearize`). Returns false and sets *error on failure.
bool ReadImage(const std::string &path, Image *image, std::string *error, bool linearize = false);
// Reads every channel as float, as stored (no colour conversion), with the channels' names in file
// order (e.g. a multilayer EXR's "ViewLayer.Depth.Z"). Returns false and sets *error on failure.
bool ReadImageChannels(const std::string &path, Image *image, std::vector<std::string> *names,
                       std::string *error);

// An image exactly as its file stores it: the samples in the file's own type (8/16-bit integers,
// half or float; integers little-endian in memory), interleaved, never converted, never
// premultiplied. What stitch (stitch.h) moves between files so that pixels keep their bits.
struct StoredImage {
    int width = 0, height = 0, channels = 0;
    std::string format;      // OIIO's name of the file format: "png", "openexr", "tiff", ...
    std::string sampleType;  // "uint8", "uint16", "half" or "float"
    int sampleBytes = 0;     // 1, 2, 2 or 4
    std::vector<std::string> channelNames;
    std::string colorSpace;  // the file's oiio:ColorSpace, written back with the samples
    float gamma = 0;  // the file's oiio:Gamma (a PNG's gAMA chunk, as 1 / its value); 0: none
    // The file's string metadata (PNG tEXt chunks, EXR string attributes) named "zeroset:...".
    std::vector<std::pair<std::string, std::string>> text;
    std::vector<std::uint8_t> bytes;  // width * height * channels samples, row-major
};
// Reads a file's samples as stored (image module). False with *error set on failure, or if its
// channels mix sample types.
bool ReadStoredImage(const std::string &path, StoredImage *image, std::string *error);
// Writes samples as read by ReadStoredImage to `path` in the format its extension names, the bits
// unchanged, atomically like WriteImage (image module). "" on success, else the error.
std::string WriteStoredImage(const std::string &path, const StoredImage &image);

// How an image_map's file is decoded into the scene's working space (POV-Ray 3.7's rules,
// its parstxtr.cpp and png.cpp): integer samples through the file's gamma (the scene's
// image_map gamma where it names one, else a PNG's gAMA chunk, else `defaultGamma`: sRGB for a
// 3.7 scene, the assumed_gamma of an older one), then re-encoded by the working gamma; float
// samples are linear. A scene whose gamma handling is off takes the values as stored.
struct ImageDecoding {
    bool gammaCorrect = true;
    double workingGamma = 1;
    bool overrideGamma = false;
    double fileGamma = -1;            // with overrideGamma: < 0 sRGB, else the power law's exponent
    double defaultGamma = -1;         // the same, for a file that names none
    int64_t maxPixels = 100'000'000;  // larger images are refused (a PNG before its pixels)
};
// Reads `path` (any format the image module reads) as an image_map's pixels. False with *error
// set on failure.
bool ReadImagePixels(const std::string &path, const ImageDecoding &how, ImagePixels *out,
                     std::string *error);

}  // namespace zs
