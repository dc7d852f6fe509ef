// PNG written with libpng in the program (see image_png.h for why not through the image module).
#include "core/render/image_png.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/math/srgb.h"
#include "core/render/interrupt.h"

namespace zs {

namespace {

namespace fs = std::filesystem;

// libpng reports errors by calling this and never returning; the message is kept for the caller.
struct PngErrorState {
    std::jmp_buf jump;
    char message[256];
};

void OnPngError(png_structp png, png_const_charp msg) {
    auto *state = static_cast<PngErrorState *>(png_get_error_ptr(png));
    // libpng's own write callback says only "Write Error"; errno says why (a full disk, EFBIG).
    const int why = errno;
    if (why != 0)
        std::snprintf(state->message, sizeof state->message, "%s (%s)", msg ? msg : "libpng error",
                      std::strerror(why));
    else
        std::snprintf(state->message, sizeof state->message, "%s", msg ? msg : "libpng error");
    std::longjmp(state->jump, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// Encodes `rows` (height rows of width*channels samples, big-endian when 16-bit, as PNG stores
// them) into `file`. Only trivially destructible objects live here, since libpng's errors
// longjmp out of it. Returns false with `state->message` set on failure.
bool EncodePng(std::FILE *file, int width, int height, int channels, int bits, bool srgb,
               const std::uint8_t *rows, const png_text *text, int textCount,
               PngErrorState *state) {
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, state, OnPngError, OnPngWarning);
    if (!png) {
        std::snprintf(state->message, sizeof state->message, "out of memory");
        return false;
    }
    png_infop info = png_create_info_struct(png);
    if (!info || setjmp(state->jump)) {
        if (!info) std::snprintf(state->message, sizeof state->message, "out of memory");
        png_destroy_write_struct(&png, info ? &info : nullptr);
        return false;
    }
    png_init_io(png, file);
    static constexpr int kColorType[4] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                                          PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
    png_set_IHDR(png, info, png_uint_32(width), png_uint_32(height), bits, kColorType[channels - 1],
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The encoding, so that viewers and readers (OIIO among them) know how to decode it: sRGB
    // with its matching gAMA/cHRM for sRGB-encoded files, gamma 1.0 for linear ones.
    if (srgb)
        png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_PERCEPTUAL);
    else
        png_set_gAMA(png, info, 1.0);
    // Before the pixels, so that readers see it in the header (OIIO reads only those).
    if (textCount > 0) png_set_text(png, info, text, textCount);
    png_write_info(png, info);
    const size_t stride = size_t(width) * channels * (bits / 8);
    for (int y = 0; y < height; ++y) png_write_row(png, rows + size_t(y) * stride);
    png_write_end(png, info);
    png_destroy_write_struct(&png, &info);
    return true;
}

}  // namespace

std::string TemporaryImagePath(const std::string &path) {
    fs::path target(path);
    return (target.parent_path() /
            (".zeroset-tmp-" + target.stem().string() + target.extension().string()))
        .string();
}

std::string CommitTemporaryImage(const std::string &tmp, const std::string &path,
                                 bool afterInterrupt) {
    std::error_code ec;
    if (int s = InterruptSignal(); s && !afterInterrupt) {
        fs::remove(tmp, ec);
        throw Interrupted(s, "interrupted by " + SignalName(s) + " while writing '" + path + "'");
    }
    fs::rename(tmp, path, ec);
    if (ec) {
        const std::string why = ec.message();
        fs::remove(tmp, ec);
        return "cannot rename the finished image to '" + path + "': " + why;
    }
    return "";
}

// Encodes samples as PNG stores them (8-bit, or 16-bit big-endian) into `path`, atomically.
static std::string WritePngSamples(const std::string &path, int width, int height, int c, int bits,
                                   bool srgb, const std::vector<std::uint8_t> &bytes,
                                   const std::vector<std::pair<std::string, std::string>> &texts,
                                   bool afterInterrupt = false) {
    const std::string tmp = TemporaryImagePath(path);
    std::FILE *file = std::fopen(tmp.c_str(), "wb");
    if (!file) return "cannot open '" + path + "' for writing: " + std::strerror(errno);
    // libpng's text entries point into texts, which outlives the encoding.
    std::vector<png_text> text(texts.size());
    for (size_t i = 0; i < text.size(); ++i) {
        text[i].compression = PNG_TEXT_COMPRESSION_NONE;
        text[i].key = const_cast<char *>(texts[i].first.c_str());
        text[i].text = const_cast<char *>(texts[i].second.c_str());
        text[i].text_length = texts[i].second.size();
    }
    PngErrorState state{};
    errno = 0;
    bool ok = EncodePng(file, width, height, c, bits, srgb, bytes.data(), text.data(),
                        int(text.size()), &state);
    std::string err = ok ? "" : state.message;
    // A full disk shows only here: the last buffered bytes are written by fflush/fclose.
    if (ok && (std::fflush(file) != 0 || std::ferror(file))) {
        ok = false;
        err = std::strerror(errno);
    }
    if (std::fclose(file) != 0 && ok) {
        ok = false;
        err = std::strerror(errno);
    }
    std::error_code ec;
    if (!ok) {
        fs::remove(tmp, ec);
        return "writing '" + path + "' failed: " + err;
    }
    return CommitTemporaryImage(tmp, path, afterInterrupt);
}

std::string WritePng(const std::string &path, const Image &image, const ImageWriteOptions &opts) {
    const int c = image.channels;
    if (c < 1 || c > 4)
        return "writing '" + path + "' failed: PNG holds 1 to 4 channels, not " + std::to_string(c);
    const bool alpha = c == 4;
    const bool wide = opts.bits == 16;
    const float scale = wide ? 65535.f : 255.f;
    const size_t n = size_t(image.width) * image.height;
    std::vector<std::uint8_t> bytes(n * c * (wide ? 2 : 1));
    // Rounded to nearest like OIIO's float to integer conversion (x * scale + 0.5, truncated).
    auto store = [&](size_t i, float v) {
        // Written so that a NaN (which std::clamp passes through) becomes 0, not undefined.
        v = v > 0 ? std::min(v, 1.f) : 0.f;
        unsigned q = unsigned(v * scale + 0.5f);
        if (wide) {
            bytes[2 * i] = std::uint8_t(q >> 8);
            bytes[2 * i + 1] = std::uint8_t(q & 0xff);
        } else {
            bytes[i] = std::uint8_t(q);
        }
    };
    for (size_t p = 0; p < n; ++p) {
        const float *px = &image.pixels[p * c];
        // Straight alpha: un-premultiply in linear light, before the transfer function.
        const float a = alpha ? std::clamp(px[3], 0.f, 1.f) : 1.f;
        for (int k = 0; k < (alpha ? 3 : c); ++k) {
            float v = a > 0 ? px[k] / a : 0.f;
            store(p * c + k, opts.srgb ? LinearToSrgb(v) : std::clamp(v, 0.f, 1.f));
        }
        if (alpha) store(p * c + 3, a);
    }

    return WritePngSamples(path, image.width, image.height, c, wide ? 16 : 8, opts.srgb, bytes,
                           opts.text, opts.afterInterrupt);
}

}  // namespace zs

namespace zs {

std::string WriteStoredPng(const std::string &path, const StoredImage &image) {
    const int c = image.channels;
    if (c < 1 || c > 4 || (image.sampleType != "uint8" && image.sampleType != "uint16"))
        return "writing '" + path + "' failed: PNG holds 1 to 4 channels of 8 or 16 bits";
    std::vector<std::uint8_t> bytes = image.bytes;
    if (image.sampleType == "uint16")  // native order as read; PNG stores big-endian
        for (size_t i = 0; i + 1 < bytes.size(); i += 2) {
            std::uint16_t v;
            std::memcpy(&v, &image.bytes[i], 2);
            bytes[i] = std::uint8_t(v >> 8);
            bytes[i + 1] = std::uint8_t(v & 0xff);
        }
    return WritePngSamples(path, image.width, image.height, c,
                           image.sampleType == "uint16" ? 16 : 8, image.colorSpace == "sRGB", bytes,
                           image.text);
}

namespace {

// libpng's read state for ReadPlainPng, in two phases that each catch libpng's longjmp; only
// trivially destructible objects live in them, and the caller destroys the structs.
struct PngReader {
    PngErrorState state;
    png_structp png = nullptr;
    png_infop info = nullptr;
    png_uint_32 width = 0, height = 0;
    int bits = 0, colorType = 0;
};

bool ReadPngHeader(std::FILE *file, PngReader *r) {
    r->png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r->state, OnPngError, OnPngWarning);
    if (!r->png) return false;
    r->info = png_create_info_struct(r->png);
    if (!r->info) return false;
    if (setjmp(r->state.jump)) return false;
    // A pixel count libpng refuses before allocating anything for a hostile header.
    png_set_user_limits(r->png, 1u << 16, 1u << 16);
    png_init_io(r->png, file);
    png_read_info(r->png, r->info);
    int interlace = 0;
    png_get_IHDR(r->png, r->info, &r->width, &r->height, &r->bits, &r->colorType, &interlace,
                 nullptr, nullptr);
    return true;
}

bool ReadPngRows(PngReader *r, std::uint8_t *samples, png_bytep *rows) {
    if (setjmp(r->state.jump)) return false;
    if (r->bits == 16) png_set_swap(r->png);  // little-endian in memory
    const size_t rowBytes = png_get_rowbytes(r->png, r->info);
    for (png_uint_32 y = 0; y < r->height; ++y) rows[y] = samples + y * rowBytes;
    png_read_image(r->png, rows);
    png_read_end(r->png, nullptr);
    return true;
}

}  // namespace

bool ReadPlainPng(const std::string &path, Image *image, std::string *error, bool *handled) {
    *handled = false;
    std::FILE *file = std::fopen(path.c_str(), "rb");
    if (!file) return false;  // the module says why, in its words
    unsigned char signature[8] = {};
    const bool isPng = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
    std::rewind(file);
    if (!isPng) {
        std::fclose(file);
        return false;
    }
    PngReader r;
    r.state.message[0] = 0;
    bool ok = ReadPngHeader(file, &r);
    const bool plain = ok && (r.bits == 8 || r.bits == 16) &&
                       (r.colorType == PNG_COLOR_TYPE_GRAY || r.colorType == PNG_COLOR_TYPE_RGB) &&
                       !png_get_valid(r.png, r.info, PNG_INFO_tRNS);
    if (ok && plain) {
        *handled = true;
        const int channels = r.colorType == PNG_COLOR_TYPE_RGB ? 3 : 1;
        const size_t count = size_t(r.width) * r.height * size_t(channels);
        std::vector<std::uint8_t> samples(count * size_t(r.bits / 8));
        std::vector<png_bytep> rows(r.height);
        if (ReadPngRows(&r, samples.data(), rows.data())) {
            // Times the reciprocal, as OpenImageIO converts (measured: a division differs in the
            // last bit for half the values).
            *image = Image(int(r.width), int(r.height), channels);
            if (r.bits == 8) {
                for (size_t i = 0; i < count; ++i) image->pixels[i] = samples[i] * (1 / 255.f);
            } else {
                for (size_t i = 0; i < count; ++i) {
                    std::uint16_t v;
                    std::memcpy(&v, &samples[2 * i], 2);
                    image->pixels[i] = v * (1 / 65535.f);
                }
            }
        } else {
            *error = "cannot read '" + path + "': " + r.state.message;
            ok = false;
        }
    }
    // A damaged header, or a PNG of another kind: not handled, the module reads it or says why.
    png_destroy_read_struct(r.png ? &r.png : nullptr, r.info ? &r.info : nullptr, nullptr);
    std::fclose(file);
    return ok && plain;
}

bool ReadPngPaletteIndices(const std::string &path, int width, int height,
                           std::vector<std::uint8_t> *indices) {
    indices->clear();
    std::FILE *file = std::fopen(path.c_str(), "rb");
    if (!file) return false;
    unsigned char signature[8] = {};
    const bool isPng = std::fread(signature, 1, 8, file) == 8 && png_sig_cmp(signature, 0, 8) == 0;
    std::rewind(file);
    bool ok = false;
    PngReader r;
    r.state.message[0] = 0;
    if (isPng && ReadPngHeader(file, &r) && r.colorType == PNG_COLOR_TYPE_PALETTE &&
        int(r.width) == width && int(r.height) == height) {
        std::vector<std::uint8_t> samples;
        std::vector<png_bytep> rows(r.height);
        if (!setjmp(r.state.jump)) {
            if (r.bits < 8) png_set_packing(r.png);  // one index a byte
            png_read_update_info(r.png, r.info);
            samples.resize(png_get_rowbytes(r.png, r.info) * r.height);
            if (ReadPngRows(&r, samples.data(), rows.data())) {
                indices->assign(samples.begin(), samples.end());
                ok = indices->size() == size_t(width) * size_t(height);
                if (!ok) indices->clear();
            }
        }
    }
    png_destroy_read_struct(r.png ? &r.png : nullptr, r.info ? &r.info : nullptr, nullptr);
    std::fclose(file);
    return ok;
}

}  // namespace zs
