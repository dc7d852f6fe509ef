// The image module (libzeroset_oiio.so): every call into OpenImageIO, loaded by image_io.cpp on
// first use so that commands which write no image never load OIIO. See image_module.h.
#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/math/srgb.h"
#include "core/render/image_module.h"

// Its own namespace, so these definitions hide the program's forwarders of the same names.
namespace zs::oiio {
namespace {

std::string Lower(std::string s) {
    for (char &c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Opens a temporary file beside `path`, writes `data` (samples of `type`, interleaved as `spec`
// says), closes and renames it to `path`; on any failure the temporary file is removed.
std::string WriteAtomically(const std::string &path, const OIIO::ImageSpec &spec,
                            OIIO::TypeDesc type, const void *data) {
    namespace fs = std::filesystem;
    // Same folder, so the rename is atomic; the extension is kept so OIIO picks the format.
    fs::path target(path);
    fs::path tmp = target.parent_path() /
                   (".zeroset-tmp-" + target.stem().string() + target.extension().string());
    auto out = OIIO::ImageOutput::create(tmp.string());
    if (!out) return "cannot create an image writer for '" + path + "': " + OIIO::geterror();
    if (!out->open(tmp.string(), spec)) {
        std::string err = out->geterror();
        std::error_code ec;
        fs::remove(tmp, ec);
        return "cannot open '" + path + "' for writing: " + err;
    }
    errno = 0;
    bool ok = out->write_image(type, data);
    std::string err = ok ? "" : out->geterror();
    ok = out->close() && ok;
    // OIIO's writers say "write error" at best; errno says why (a full disk, EFBIG).
    if (const int why = errno; !ok && why != 0)
        err = err.empty() ? std::strerror(why) : err + " (" + std::strerror(why) + ")";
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

std::string WriteImage(const std::string &path, const Image &image, const ImageWriteOptions &opts) {
    namespace fs = std::filesystem;
    const bool isFloat = Lower(fs::path(path).extension().string()) == ".exr";
    const bool alpha = image.channels == 4;

    OIIO::TypeDesc type = isFloat
                              ? OIIO::TypeDesc::HALF
                              : (opts.bits == 16 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
    std::vector<float> data = image.pixels;
    if (!isFloat) {
        const int c = image.channels;
        for (size_t i = 0; i < data.size(); i += c) {
            // Straight alpha: un-premultiply in linear light, before the transfer function.
            float a = alpha ? std::clamp(data[i + 3], 0.f, 1.f) : 1.f;
            for (int k = 0; k < (alpha ? 3 : c); ++k) {
                float v = a > 0 ? data[i + k] / a : 0.f;
                data[i + k] = opts.srgb ? LinearToSrgb(v) : std::clamp(v, 0.f, 1.f);
            }
            if (alpha) data[i + 3] = a;
        }
        spec.attribute("oiio:ColorSpace", opts.srgb ? "sRGB" : "linear");
        // The data is already straight: OIIO must not un-premultiply it again.
        if (alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
    } else {
        spec.attribute("oiio:ColorSpace", "linear");
    }
    for (const auto &[key, value] : opts.text) spec.attribute(key, value);
    return WriteAtomically(path, spec, OIIO::TypeDesc::FLOAT, data.data());
}

std::string WriteLayeredExr(const std::string &path, const std::vector<ExrChannel> &channels) {
    const int w = channels[0].image->width, h = channels[0].image->height;
    const int nc = int(channels.size());
    OIIO::ImageSpec spec(w, h, nc, OIIO::TypeDesc::FLOAT);
    spec.channelnames.clear();
    spec.alpha_channel = spec.z_channel = -1;  // the names say what each channel is
    for (const ExrChannel &c : channels) spec.channelnames.push_back(c.name);
    spec.attribute("oiio:ColorSpace", "linear");
    std::vector<float> data(size_t(w) * h * nc);
    for (int i = 0; i < nc; ++i) {
        const Image &img = *channels[i].image;
        for (size_t p = 0; p < size_t(w) * h; ++p)
            data[p * nc + i] = img.pixels[p * img.channels + channels[i].channel];
    }
    return WriteAtomically(path, spec, OIIO::TypeDesc::FLOAT, data.data());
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

bool ReadImageChannels(const std::string &path, Image *image, std::vector<std::string> *names,
                       std::string *error) {
    OIIO::ImageBuf buf(path);
    if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
        *error = buf.geterror();
        return false;
    }
    const OIIO::ImageSpec &spec = buf.spec();
    *image = Image(spec.width, spec.height, spec.nchannels);
    buf.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image->pixels.data());
    *names = spec.channelnames;
    return true;
}

// The sample types a StoredImage holds, by name and size.
struct SampleType {
    const char *name;
    OIIO::TypeDesc type;
};
constexpr SampleType kSampleTypes[] = {{"uint8", OIIO::TypeDesc::UINT8},
                                       {"uint16", OIIO::TypeDesc::UINT16},
                                       {"half", OIIO::TypeDesc::HALF},
                                       {"float", OIIO::TypeDesc::FLOAT}};

bool ReadStoredImage(const std::string &path, StoredImage *image, std::string *error) {
    // PNG readers premultiply straight alpha by default, which would change the samples of a
    // transparent film: ask for them as stored.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) {
        *error = OIIO::geterror();
        if (error->empty()) *error = "cannot open '" + path + "'";
        return false;
    }
    const OIIO::ImageSpec &spec = in->spec();
    const SampleType *type = nullptr;
    for (const SampleType &t : kSampleTypes)
        if (spec.format == t.type) type = &t;
    bool mixed = false;
    for (OIIO::TypeDesc t : spec.channelformats) mixed |= t != spec.format;
    if (!type || mixed) {
        *error = "'" + path + "' stores " +
                 (mixed ? "channels of different types" : spec.format.c_str()) +
                 " samples (expected uint8, uint16, half or float in every channel)";
        return false;
    }
    StoredImage img;
    img.width = spec.width;
    img.height = spec.height;
    img.channels = spec.nchannels;
    img.format = in->format_name();
    img.sampleType = type->name;
    img.sampleBytes = int(type->type.size());
    img.channelNames = spec.channelnames;
    img.colorSpace = spec.get_string_attribute("oiio:ColorSpace");
    img.gamma = spec.get_float_attribute("oiio:Gamma", 0.0f);
    for (const OIIO::ParamValue &p : spec.extra_attribs)
        if (p.type() == OIIO::TypeDesc::STRING && OIIO::Strutil::starts_with(p.name(), "zeroset:"))
            img.text.emplace_back(p.name().string(), p.get_string());
    img.bytes.resize(size_t(img.width) * img.height * img.channels * img.sampleBytes);
    if (!in->read_image(0, 0, 0, img.channels, type->type, img.bytes.data())) {
        *error = "reading '" + path + "' failed: " + in->geterror();
        return false;
    }
    in->close();
    *image = std::move(img);
    return true;
}

std::string WriteStoredImage(const std::string &path, const StoredImage &image) {
    const SampleType *type = nullptr;
    for (const SampleType &t : kSampleTypes)
        if (image.sampleType == t.name) type = &t;
    if (!type) return "cannot write '" + path + "': unknown sample type '" + image.sampleType + "'";
    OIIO::ImageSpec spec(image.width, image.height, image.channels, type->type);
    if (int(image.channelNames.size()) == image.channels) {
        spec.channelnames = image.channelNames;
        spec.alpha_channel = -1;
        for (int c = 0; c < image.channels; ++c)
            if (image.channelNames[c] == "A") spec.alpha_channel = c;
    }
    if (!image.colorSpace.empty()) spec.attribute("oiio:ColorSpace", image.colorSpace);
    // ZIP, as the program's own EXR writer (image_exr.cpp). Elsewhere (PNG, TIFF) the samples are
    // straight alpha already: the writer must not un-premultiply them again.
    if (Lower(std::filesystem::path(path).extension().string()) == ".exr")
        spec.attribute("compression", "zip");
    else
        spec.attribute("oiio:UnassociatedAlpha", 1);
    for (const auto &[key, value] : image.text) spec.attribute(key, value);
    return WriteAtomically(path, spec, type->type, image.bytes.data());
}

OIIO::ImageBuf Wrap(const Image &img) {
    OIIO::ImageSpec spec(img.width, img.height, img.channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buf(spec);
    buf.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, img.pixels.data());
    return buf;
}

CompareStats CompareImages(const Image &a, const Image &b, float failThreshold,
                           float warnThreshold) {
    OIIO::ImageBuf A = Wrap(a), B = Wrap(b);
    OIIO::ImageBufAlgo::CompareResults r =
        OIIO::ImageBufAlgo::compare(A, B, failThreshold, warnThreshold);
    CompareStats s;
    s.meanError = r.meanerror;
    s.rmsError = r.rms_error;
    s.psnr = r.PSNR;
    s.maxError = r.maxerror;
    s.maxX = r.maxx;
    s.maxY = r.maxy;
    s.maxC = r.maxc;
    s.nWarn = r.nwarn;
    s.nFail = r.nfail;
    // r.error is also raised by failing pixels; only a size mismatch (checked by the caller) is an
    // error.
    return s;
}

const ImageModuleApi kApi{kImageModuleVersion, WriteImage,      WriteLayeredExr,  ReadImage,
                          ReadImageChannels,   ReadStoredImage, WriteStoredImage, CompareImages};

}  // namespace

}  // namespace zs::oiio

extern "C" __attribute__((visibility("default"))) const zs::ImageModuleApi *zeroset_image_module() {
    return &zs::oiio::kApi;
}
