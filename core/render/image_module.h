// The boundary between the program and its image module (libzeroset_oiio.so, the only code that
// links OpenImageIO). Debian's OpenImageIO pulls in hundreds of shared libraries, whose dynamic
// linking costs far more than a small render (docs/bench.md, "Start-up"), so the executable does
// not link it: image_io.cpp dlopens the module on first use and calls it through this table. Both
// sides are built together by the same compiler, so the table passes C++ types; the version guards
// against a module left over from another build.
#pragma once

#include <string>
#include <vector>

#include "core/render/image_compare.h"
#include "core/render/image_io.h"

namespace zs {

constexpr int kImageModuleVersion = 2;

struct ImageModuleApi {
    int version = kImageModuleVersion;
    // WriteImage once the extension and alpha have been checked (image_io.cpp).
    std::string (*writeImage)(const std::string &path, const Image &image,
                              const ImageWriteOptions &opts);
    // WriteLayeredExr once the channels have been checked. The program writes layered EXRs itself
    // now (image_exr.h); kept as OIIO's reference writer, which the tests compare against.
    std::string (*writeLayeredExr)(const std::string &path,
                                   const std::vector<ExrChannel> &channels);
    bool (*readImage)(const std::string &path, Image *image, std::string *error, bool linearize);
    bool (*readImageChannels)(const std::string &path, Image *image,
                              std::vector<std::string> *names, std::string *error);
    bool (*readStoredImage)(const std::string &path, StoredImage *image, std::string *error);
    // WriteStoredImage once the interrupt flag has been looked at (image_io.cpp).
    std::string (*writeStoredImage)(const std::string &path, const StoredImage &image);
    // CompareImages on images of equal size and channel count.
    CompareStats (*compareImages)(const Image &a, const Image &b, float failThreshold,
                                  float warnThreshold);
};

// The program's side (image_io.cpp). The module is looked for at $ZEROSET_IMAGE_MODULE if set,
// else at <exe dir>/<bin-to-lib>/zeroset/libzeroset_oiio.so (the installed layout), else beside
// the executable (the build tree). Loaded once, thread-safe; throws std::runtime_error
// "cannot load the image module <path>: <reason>" if it cannot be loaded.
const ImageModuleApi &ImageModule();
// Whether WriteImage(path, ...) goes through the module: PNG and EXR do not (image_png.h,
// image_exr.h), so a render to them never loads OpenImageIO.
bool ImageWriteNeedsModule(const std::string &path);
// Starts loading the module on a background thread, so that a render overlaps the time the
// dynamic loader spends on OpenImageIO. Errors surface at the first ImageModule() call.
void PreloadImageModule();
// Waits for a preload started by PreloadImageModule (joins its thread); a no-op otherwise. Called
// before the leak check at the end of main (core/leak_check.h), so that no thread of ours is still
// running OpenImageIO's initialisers while LeakSanitizer stops the world.
void WaitForImageModulePreload();

}  // namespace zs

// The module's one exported symbol.
#define ZEROSET_IMAGE_MODULE_ENTRY "zeroset_image_module"
extern "C" const zs::ImageModuleApi *zeroset_image_module();
