// The program's image I/O: argument checks here; PNG and EXR written here (image_png.cpp,
// image_exr.cpp), everything else in the image module (image_oiio.cpp), loaded with dlopen on
// first use. See image_module.h for why.
#include "core/render/image_io.h"

#include <dlfcn.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <future>
#include <mutex>
#include <stdexcept>

#include "core/render/image_exr.h"
#include "core/render/image_module.h"
#include "core/render/image_png.h"
#include "core/render/interrupt.h"

#ifndef ZEROSET_IMAGE_MODULE_RELDIR
#define ZEROSET_IMAGE_MODULE_RELDIR "../lib/zeroset"
#endif

namespace zs {

namespace {

namespace fs = std::filesystem;

constexpr const char *kModuleName = "libzeroset_oiio.so";

std::string Lower(std::string s) {
    for (char &c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

fs::path ModulePath() {
    if (const char *env = std::getenv("ZEROSET_IMAGE_MODULE"); env && *env) return env;
    std::error_code ec;
    fs::path dir = fs::read_symlink("/proc/self/exe", ec).parent_path();
    fs::path installed = (dir / ZEROSET_IMAGE_MODULE_RELDIR / kModuleName).lexically_normal();
    fs::path beside = dir / kModuleName;
    if (!fs::exists(installed, ec) && fs::exists(beside, ec)) return beside;
    return installed;
}

std::string DlError() {
    const char *e = dlerror();
    return e ? e : "unknown error";
}

struct Loaded {
    const ImageModuleApi *api = nullptr;
    std::string error;
};

Loaded Load() {
    const fs::path path = ModulePath();
    auto fail = [&](const std::string &why) {
        return Loaded{nullptr, "cannot load the image module " + path.string() + ": " + why};
    };
    // Never closed: OIIO keeps threads and caches until exit.
    void *handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return fail(DlError());
    using Entry = const ImageModuleApi *(*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, ZEROSET_IMAGE_MODULE_ENTRY));
    if (!entry) return fail(DlError());
    const ImageModuleApi *api = entry();
    if (!api || api->version != kImageModuleVersion)
        return fail("version " + std::to_string(api ? api->version : 0) + ", expected " +
                    std::to_string(kImageModuleVersion) + " (a module from another build?)");
    return Loaded{api, ""};
}

// Never destroyed, so a preload still running at exit has no destructor to race with.
const Loaded &Module() {
    static const Loaded *loaded = new Loaded(Load());
    return *loaded;
}

// Joined at exit, so a process never ends while the loader is still running OIIO's initialisers.
std::future<void> preload;
std::once_flag preloadOnce;

}  // namespace

const ImageModuleApi &ImageModule() {
    const Loaded &m = Module();
    if (!m.api) throw std::runtime_error(m.error);
    return *m.api;
}

bool ImageWriteNeedsModule(const std::string &path) {
    const std::string ext = Lower(fs::path(path).extension().string());
    return ext != ".png" && ext != ".exr";
}

void PreloadImageModule() {
    std::call_once(preloadOnce, [] { preload = std::async(std::launch::async, [] { Module(); }); });
}

void WaitForImageModulePreload() {
    // A launch::async future's wait() joins its thread. PreloadImageModule runs on the thread
    // that renders, before the work; this runs after it, on the same or a joined thread.
    if (preload.valid()) preload.wait();
}

std::string WriteImage(const std::string &path, const Image &image, const ImageWriteOptions &opts) {
    std::string ext = Lower(fs::path(path).extension().string());
    bool isFloat = ext == ".exr";
    bool isJpeg = ext == ".jpg" || ext == ".jpeg";
    if (!isFloat && !isJpeg && ext != ".png" && ext != ".tif" && ext != ".tiff")
        return "unsupported image extension '" + ext + "' (expected .png, .exr, .tif or .jpg)";
    if (image.channels == 4 && isJpeg)
        return "'" + path + "': JPEG has no alpha channel (use .png, .tif or .exr)";
    if (ext == ".png") return WritePng(path, image, opts);
    if (isFloat && image.channels <= 4) return WriteExr(path, image, opts.text);
    // The module renames its own temporary file (it cannot see the interrupt flag): an interrupt
    // that came while it wrote removes the finished file, as CommitTemporaryImage would have.
    ThrowIfInterrupted("writing '" + path + "'");
    std::string err = ImageModule().writeImage(path, image, opts);
    if (InterruptSignal() && err.empty()) {
        std::error_code ec;
        fs::remove(path, ec);
        ThrowIfInterrupted("writing '" + path + "'");
    }
    return err;
}

std::string WriteLayeredExr(const std::string &path, const std::vector<ExrChannel> &channels) {
    if (Lower(fs::path(path).extension().string()) != ".exr")
        return "a layered image must be written as .exr, got '" + path + "'";
    if (channels.empty() || !channels[0].image) return "no channels to write to '" + path + "'";
    const int w = channels[0].image->width, h = channels[0].image->height;
    for (const ExrChannel &c : channels)
        if (!c.image || c.image->width != w || c.image->height != h || c.channel < 0 ||
            c.channel >= c.image->channels)
            return "channel '" + c.name + "' does not match the image written to '" + path + "'";
    return WriteExrChannels(path, channels);
}

bool ReadImage(const std::string &path, Image *image, std::string *error, bool linearize) {
    // A plain PNG (POV-Ray's images, in compare) is read here, without loading the module.
    if (!linearize) {
        bool handled = false;
        const bool ok = ReadPlainPng(path, image, error, &handled);
        if (handled) return ok;
    }
    return ImageModule().readImage(path, image, error, linearize);
}

bool ReadImageChannels(const std::string &path, Image *image, std::vector<std::string> *names,
                       std::string *error) {
    return ImageModule().readImageChannels(path, image, names, error);
}

bool ReadStoredImage(const std::string &path, StoredImage *image, std::string *error) {
    return ImageModule().readStoredImage(path, image, error);
}

std::string WriteStoredImage(const std::string &path, const StoredImage &image) {
    // As WriteImage: the module renames its own temporary file and cannot see the interrupt flag.
    ThrowIfInterrupted("writing '" + path + "'");
    std::string err = ImageModule().writeStoredImage(path, image);
    if (InterruptSignal() && err.empty()) {
        std::error_code ec;
        fs::remove(path, ec);
        ThrowIfInterrupted("writing '" + path + "'");
    }
    return err;
}

}  // namespace zs
