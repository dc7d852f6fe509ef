// Reading an image_map's file: see image_io.h (ReadImagePixels).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <fstream>

#include "core/math/srgb.h"
#include "core/render/image_io.h"
#include "core/render/image_png.h"

namespace zs {

namespace {

// A stored sample as a value in [0, 1] (integers) or as is (floats).
double Sample(const StoredImage &s, size_t i) {
    const std::uint8_t *b = &s.bytes[i * size_t(s.sampleBytes)];
    if (s.sampleType == "uint8") return b[0] / 255.0;
    if (s.sampleType == "uint16") return (b[0] | (b[1] << 8)) / 65535.0;
    float f;
    std::memcpy(&f, b, sizeof f);
    return f;
}

// A PNG's size from its header, read before its pixels (0 x 0 for other files).
void PngSize(const std::string &path, int64_t &w, int64_t &h) {
    w = h = 0;
    std::ifstream in(path, std::ios::binary);
    unsigned char b[24] = {};
    if (!in.read(reinterpret_cast<char *>(b), sizeof b)) return;
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (std::memcmp(b, kSignature, 8) != 0 || std::memcmp(b + 12, "IHDR", 4) != 0) return;
    auto be32 = [&](int at) {
        return int64_t(b[at]) << 24 | int64_t(b[at + 1]) << 16 | int64_t(b[at + 2]) << 8 |
               int64_t(b[at + 3]);
    };
    w = be32(16), h = be32(20);
}

}  // namespace

bool ReadImagePixels(const std::string &path, const ImageDecoding &how, ImagePixels *out,
                     std::string *error) {
    auto tooLarge = [&](int64_t w, int64_t h) {
        if (w * h <= how.maxPixels) return false;
        *error = std::to_string(w) + " x " + std::to_string(h) +
                 " pixels, more than the image_pixels limit (" + std::to_string(how.maxPixels) +
                 ")";
        return true;
    };
    int64_t pngWidth, pngHeight;
    PngSize(path, pngWidth, pngHeight);
    if (tooLarge(pngWidth, pngHeight)) return false;
    // Integer samples as stored; half ones converted to float by the module.
    StoredImage s;
    try {
        if (!ReadStoredImage(path, &s, error)) return false;
    } catch (const std::exception &e) {  // the image module cannot be loaded
        *error = e.what();
        return false;
    }
    if (s.sampleType == "half") {
        Image img;
        std::vector<std::string> names;
        try {
            if (!ReadImageChannels(path, &img, &names, error)) return false;
        } catch (const std::exception &e) {
            *error = e.what();
            return false;
        }
        s.sampleType = "float";
        s.sampleBytes = 4;
        s.bytes.resize(img.pixels.size() * 4);
        std::memcpy(s.bytes.data(), img.pixels.data(), s.bytes.size());
    }
    if (s.width <= 0 || s.height <= 0 || s.channels <= 0) {
        *error = "'" + path + "' has no pixels";
        return false;
    }
    if (tooLarge(s.width, s.height)) return false;
    const bool integer = s.sampleType == "uint8" || s.sampleType == "uint16";
    // The file's encoding: the scene's word (gamma), else a PNG's gAMA chunk (OIIO's
    // oiio:Gamma, unless it says sRGB), else the default; float files are linear.
    double fileGamma = how.defaultGamma;
    if (how.overrideGamma)
        fileGamma = how.fileGamma;
    else if (s.gamma > 0 && s.colorSpace != "sRGB")
        fileGamma = s.gamma;
    auto decode = [&](double v) {
        if (!how.gammaCorrect) return v;
        double linear = !integer ? v : fileGamma < 0 ? SrgbToLinear(v) : std::pow(v, fileGamma);
        return how.workingGamma == 1 ? linear : std::pow(linear, 1 / how.workingGamma);
    };
    ImagePixels px;
    px.width = s.width;
    px.height = s.height;
    px.rgbft.resize(size_t(s.width) * size_t(s.height) * 5);
    const int c = s.channels;
    for (size_t p = 0; p < size_t(s.width) * size_t(s.height); ++p) {
        const size_t at = p * size_t(c);
        float *o = &px.rgbft[p * 5];
        if (c >= 3) {
            for (int k = 0; k < 3; ++k) o[k] = float(decode(Sample(s, at + size_t(k))));
        } else {
            o[0] = o[1] = o[2] = float(decode(Sample(s, at)));
        }
        const bool alpha = c == 2 || c >= 4;
        o[3] = 0;
        o[4] = alpha ? float(1 - Sample(s, at + size_t(c == 2 ? 1 : 3))) : 0.f;
    }
    // A palette PNG's indices too (a material map picks its textures by them).
    if (pngWidth > 0) ReadPngPaletteIndices(path, px.width, px.height, &px.indices);
    *out = std::move(px);
    return true;
}

}  // namespace zs
