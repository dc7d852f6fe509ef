#include "core/render/image_io.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace zs {

namespace {

float LinearToSrgb(float v) {
    v = std::clamp(v, 0.f, 1.f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

std::string Lower(std::string s) {
    for (char &c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

}  // namespace

std::string WriteImage(const std::string &path, const Image &image, const ImageWriteOptions &opts) {
    namespace fs = std::filesystem;
    std::string ext = Lower(fs::path(path).extension().string());
    bool isFloat = ext == ".exr";
    if (!isFloat && ext != ".png" && ext != ".tif" && ext != ".tiff" && ext != ".jpg" &&
        ext != ".jpeg")
        return "unsupported image extension '" + ext + "' (expected .png, .exr, .tif or .jpg)";

    OIIO::TypeDesc type = isFloat ? OIIO::TypeDesc::HALF
                                  : (opts.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    std::vector<float> data = image.pixels;
    if (!isFloat) {
        for (float &v : data) v = opts.srgb ? LinearToSrgb(v) : std::clamp(v, 0.f, 1.f);
        spec.attribute("oiio:ColorSpace", opts.srgb ? "sRGB" : "linear");
    } else {
        spec.attribute("oiio:ColorSpace", "linear");
    }

    // Same folder, so the rename is atomic; the extension is kept so OIIO picks the format.
    fs::path target(path);
    fs::path tmp = target.parent_path() / (".zeroset-tmp-" + target.stem().string() + ext);
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) return "cannot create an image writer for '" + path + "': " + OIIO::geterror();
    if (!out->open(tmp.string(), spec)) {
        std::string err = out->geterror();
        return "cannot open '" + path + "' for writing: " + err;
    }
    bool ok = out->write_image(OIIO::TypeDesc::FLOAT, data.data());
    std::string err = ok ? "" : out->geterror();
    ok = out->close() && ok;
    if (!ok) {
        std::error_code ec;
        fs::remove(tmp, ec);
        return "writing '" + path + "' failed: " + err;
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return "cannot rename the finished image to '" + path + "': " + ec.message();
    }
    return "";
}

bool ReadImage(const std::string &path, Image *image, std::string *error, bool linearize) {
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        *error = buf.geterror();
        return false;
    }
    if (linearize) {
        OIIO::ImageBuf lin;
        if (OIIO::ImageBufAlgo::colorconvert(lin, buf, "sRGB", "linear")) buf = std::move(lin);
    }
    const OIIO::ImageSpec &spec = buf.spec();
    *image = Image(spec.width, spec.height, spec.nchannels);
    buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image->pixels.data());
    return true;
}

}  // namespace zs
