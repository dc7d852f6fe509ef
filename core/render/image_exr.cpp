// OpenEXR written with OpenEXRCore in the program (see image_exr.h for why not through the module).
#include "core/render/image_exr.h"

#include <Imath/half.h>
#include <OpenEXR/openexr.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "core/render/image_png.h"  // TemporaryImagePath, CommitTemporaryImage

namespace zs {

namespace {

namespace fs = std::filesystem;

// The library reports the details of an error through this callback and returns only a code; the
// last message of this thread's write is kept for the error returned to the caller.
thread_local std::string exrMessage;

void OnExrError(exr_const_context_t, exr_result_t code, const char *msg) {
    exrMessage = msg && *msg ? msg : exr_get_error_code_as_string(code);
}

// One channel to write: planar samples, either half (uint16) or float.
struct Plane {
    std::string name;
    bool half = false;
    std::vector<std::uint8_t> bytes;  // width * height samples, row-major
};

// Writes the planes to `tmp` as one ZIP-compressed scanline part. Returns "" or the error, with
// *opened false if the file could not even be created.
using TextAttrs = std::vector<std::pair<std::string, std::string>>;

std::string Encode(const std::string &tmp, int width, int height, const std::vector<Plane> &planes,
                   const TextAttrs &text, bool *opened) {
    exrMessage.clear();
    exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
    init.error_handler_fn = OnExrError;
    exr_context_t ctx = nullptr;
    auto failed = [&](exr_result_t rc) {
        std::string why = exrMessage.empty() ? exr_get_error_code_as_string(rc) : exrMessage;
        if (ctx) exr_finish(&ctx);
        return why;
    };
    exr_result_t rc = exr_start_write(&ctx, tmp.c_str(), EXR_WRITE_FILE_DIRECTLY, &init);
    *opened = rc == EXR_ERR_SUCCESS;
    if (rc != EXR_ERR_SUCCESS) return failed(rc);
    int part = 0;
    bool longNames = false;
    for (const Plane &p : planes) longNames |= p.name.size() > 31;
    // Blender's view layer names make channel names of any length; EXR 2 allows 255.
    if (longNames && (rc = exr_set_longname_support(ctx, 1)) != EXR_ERR_SUCCESS) return failed(rc);
    if ((rc = exr_add_part(ctx, "", EXR_STORAGE_SCANLINE, &part)) != EXR_ERR_SUCCESS ||
        (rc = exr_initialize_required_attr_simple(ctx, part, width, height, EXR_COMPRESSION_ZIP)) !=
            EXR_ERR_SUCCESS)
        return failed(rc);
    for (const Plane &p : planes)
        if ((rc = exr_add_channel(ctx, part, p.name.c_str(),
                                  p.half ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT,
                                  EXR_PERCEPTUALLY_LINEAR, 1, 1)) != EXR_ERR_SUCCESS)
            return failed(rc);
    // What OIIO's writer records, so that OIIO (compare, the tests) reads the file as linear.
    if ((rc = exr_attr_set_string(ctx, part, "oiio:ColorSpace", "Linear")) != EXR_ERR_SUCCESS)
        return failed(rc);
    for (const auto &[key, value] : text)
        if ((rc = exr_attr_set_string(ctx, part, key.c_str(), value.c_str())) != EXR_ERR_SUCCESS)
            return failed(rc);
    if ((rc = exr_write_header(ctx)) != EXR_ERR_SUCCESS) return failed(rc);

    exr_encode_pipeline_t encoder = EXR_ENCODE_PIPELINE_INITIALIZER;
    bool initialised = false;
    int32_t linesPerChunk = 1;
    if ((rc = exr_get_scanlines_per_chunk(ctx, part, &linesPerChunk)) != EXR_ERR_SUCCESS)
        return failed(rc);
    for (int y = 0; y < height; y += linesPerChunk) {
        exr_chunk_info_t chunk{};
        if ((rc = exr_write_scanline_chunk_info(ctx, part, y, &chunk)) != EXR_ERR_SUCCESS) break;
        rc = initialised ? exr_encoding_update(ctx, part, &chunk, &encoder)
                         : exr_encoding_initialize(ctx, part, &chunk, &encoder);
        if (rc != EXR_ERR_SUCCESS) break;
        // The library keeps its channels sorted by name: match them to the planes by name.
        for (int c = 0; c < encoder.channel_count; ++c) {
            exr_coding_channel_info_t &ch = encoder.channels[c];
            const Plane *plane = nullptr;
            for (const Plane &p : planes)
                if (p.name == ch.channel_name) plane = &p;
            const int size = plane->half ? 2 : 4;
            ch.user_bytes_per_element = int16_t(size);
            ch.user_data_type = uint16_t(plane->half ? EXR_PIXEL_HALF : EXR_PIXEL_FLOAT);
            ch.user_pixel_stride = size;
            ch.user_line_stride = size * width;
            ch.encode_from_ptr = plane->bytes.data() + size_t(chunk.start_y) * width * size;
        }
        if (!initialised) {
            if ((rc = exr_encoding_choose_default_routines(ctx, part, &encoder)) != EXR_ERR_SUCCESS)
                break;
            initialised = true;
        }
        if ((rc = exr_encoding_run(ctx, part, &encoder)) != EXR_ERR_SUCCESS) break;
    }
    if (initialised) exr_encoding_destroy(ctx, &encoder);
    if (rc != EXR_ERR_SUCCESS) return failed(rc);
    // exr_finish writes the chunk offset table: its failure is a failed write too.
    if ((rc = exr_finish(&ctx)) != EXR_ERR_SUCCESS) {
        ctx = nullptr;
        return failed(rc);
    }
    return "";
}

std::string WriteAtomically(const std::string &path, int width, int height,
                            const std::vector<Plane> &planes, const TextAttrs &text = {}) {
    const std::string tmp = TemporaryImagePath(path);
    bool opened = false;
    std::string err = Encode(tmp, width, height, planes, text, &opened);
    std::error_code ec;
    if (!err.empty()) {
        fs::remove(tmp, ec);
        // The module's messages, so that a failure reads the same whichever writer it came from.
        return opened ? "writing '" + path + "' failed: " + err
                      : "cannot open '" + path + "' for writing: " + err;
    }
    return CommitTemporaryImage(tmp, path);
}

template <typename T>
void Store(std::vector<std::uint8_t> &bytes, size_t i, T v) {
    std::memcpy(bytes.data() + i * sizeof(T), &v, sizeof(T));
}

}  // namespace

std::string WriteExr(const std::string &path, const Image &image, const TextAttrs &text) {
    const int c = image.channels;
    if (c < 1 || c > 4)
        return "writing '" + path + "' failed: " + std::to_string(c) +
               " channels (expected 1 to 4)";
    // OIIO's default names for 1-4 channels.
    static const char *const kNames[4] = {"R", "G", "B", "A"};
    const size_t n = size_t(image.width) * image.height;
    std::vector<Plane> planes(c);
    for (int k = 0; k < c; ++k) {
        planes[k].name = c == 1 ? "Y" : kNames[k];
        planes[k].half = true;
        planes[k].bytes.resize(n * 2);
        for (size_t p = 0; p < n; ++p)
            Store<std::uint16_t>(planes[k].bytes, p, imath_float_to_half(image.pixels[p * c + k]));
    }
    return WriteAtomically(path, image.width, image.height, planes, text);
}

std::string WriteExrChannels(const std::string &path, const std::vector<ExrChannel> &channels) {
    const int w = channels[0].image->width, h = channels[0].image->height;
    const size_t n = size_t(w) * h;
    std::vector<Plane> planes(channels.size());
    for (size_t i = 0; i < channels.size(); ++i) {
        const Image &img = *channels[i].image;
        planes[i].name = channels[i].name;
        planes[i].bytes.resize(n * 4);
        for (size_t p = 0; p < n; ++p)
            Store<float>(planes[i].bytes, p, img.pixels[p * img.channels + channels[i].channel]);
    }
    return WriteAtomically(path, w, h, planes);
}

std::string WriteStoredExr(const std::string &path, const StoredImage &image) {
    const int c = image.channels;
    const bool half = image.sampleType == "half";
    if (c < 1 || (!half && image.sampleType != "float") || int(image.channelNames.size()) != c)
        return "writing '" + path + "' failed: expected named half or float channels";
    const size_t n = size_t(image.width) * image.height, size = half ? 2 : 4;
    std::vector<Plane> planes(c);
    for (int k = 0; k < c; ++k) {
        planes[k].name = image.channelNames[k];
        planes[k].half = half;
        planes[k].bytes.resize(n * size);
        for (size_t p = 0; p < n; ++p)
            std::memcpy(planes[k].bytes.data() + p * size, image.bytes.data() + (p * c + k) * size,
                        size);
    }
    return WriteAtomically(path, image.width, image.height, planes, image.text);
}

}  // namespace zs
