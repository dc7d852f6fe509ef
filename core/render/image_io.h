// Images in memory and on disk. The only user of OpenImageIO in the core.
#pragma once

#include <string>
#include <vector>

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
    bool srgb = true;   // PNG/TIFF 8-bit: encode sRGB; ignored for EXR (always linear)
    int bits = 8;       // 8 or 16 for PNG/TIFF; EXR is half float
};

// Writes by extension (.png, .exr, .tif/.tiff, .jpg), to a temporary name renamed when complete, so
// a failure leaves no partial file. Returns an empty string on success, else the error.
std::string WriteImage(const std::string &path, const Image &image, const ImageWriteOptions &opts);
// Reads any format OIIO knows as linear floats (8/16-bit PNG is read as stored, not linearised,
// unless `linearize`). Returns false and sets *error on failure.
bool ReadImage(const std::string &path, Image *image, std::string *error, bool linearize = false);

}  // namespace zs
