#include "core/render/render_job.h"

#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/render/aov.h"
#include "core/render/blender_exr.h"
#include "core/render/image_io.h"
#include "core/render/image_module.h"
#include "core/render/stitch.h"

namespace zs {

namespace {

bool IsExr(const std::string &path) {
    std::string ext = std::filesystem::path(path).extension().string();
    return ext == ".exr" || ext == ".EXR";
}

std::vector<std::string> JobFiles(const RenderJob &job) {
    std::vector<std::string> files = {job.output};
    if (job.depth) files.push_back(AovPath(job.output, "depth"));
    if (job.normal) files.push_back(AovPath(job.output, "normal"));
    if (job.mask) files.push_back(AovPath(job.output, "mask"));
    return files;
}

}  // namespace

std::string CheckOutputPath(const std::string &output, const std::string &input) {
    std::error_code ec;
    if (!input.empty() && std::filesystem::equivalent(output, input, ec))
        return "refusing to overwrite the input scene '" + input + "' with the output '" + output +
               "'";
    if (std::filesystem::is_directory(output, ec))
        return "the output '" + output + "' is a folder, not a file";
    return "";
}

std::string AovPath(const std::string &output, const std::string &aov) {
    std::filesystem::path p(output);
    return (p.parent_path() / (p.stem().string() + "." + aov + p.extension().string())).string();
}

std::string FramePath(const std::string &output, int frame) {
    std::filesystem::path p(output);
    char num[16];
    std::snprintf(num, sizeof(num), ".%04d", frame);
    return (p.parent_path() / (p.stem().string() + num + p.extension().string())).string();
}

std::string CheckRenderJob(const RenderJob &job) {
    std::string ext = std::filesystem::path(job.output).extension().string();
    if (job.blenderExr && !IsExr(job.output))
        return "--exr-layout blender writes an OpenEXR file; the output '" + job.output +
               "' must end in .exr";
    if (job.transparent && (ext == ".jpg" || ext == ".jpeg" || ext == ".JPG" || ext == ".JPEG"))
        return "--transparent needs an output with alpha (.png, .tif or .exr), got '" + job.output +
               "'";
    for (const std::string &file : JobFiles(job))
        if (std::string err = CheckOutputPath(file, job.inputPath); !err.empty()) return err;
    return "";
}

std::string RenderToFiles(const SceneDesc &scene, const RenderJob &job, RenderResult *resultOut) {
    if (std::string err = CheckRenderJob(job); !err.empty()) return err;
    const RenderSettings &set = scene.settings;
    // The image module (OpenImageIO) loads while the scene is prepared and rendered, if the output
    // needs it; the depth/normal/mask files share the beauty's extension.
    if (ImageWriteNeedsModule(job.output)) PreloadImageModule();
    RenderScene rs(scene, set.solver, set.width, set.height);
    RenderOptions opt;
    opt.width = set.width;
    opt.height = set.height;
    opt.antialias = set.antialias;
    opt.adaptive = set.adaptive;
    opt.maxDepth = set.maxDepth;
    opt.threads = job.threads;
    opt.progress = job.progress;
    opt.geometry = job.depth || job.normal || job.mask || job.blenderExr;
    opt.transparent = job.transparent;
    opt.crop = job.window;
    RenderResult local;
    RenderResult &result = resultOut ? *resultOut : local;
    result = rs.Render(opt);

    // The image and its AOVs are kept together or not at all: a failed or interrupted write
    // removes the ones already written.
    struct Written {
        std::vector<std::string> paths;
        bool keep = false;
        ~Written() {
            std::error_code ec;
            for (const std::string &p : paths)
                if (!keep) std::filesystem::remove(p, ec);
        }
    } written;
    if (job.blenderExr) {
        if (std::string err = WriteBlenderExr(job.output, MakeBlenderPasses(result), job.viewLayer);
            !err.empty())
            return err;
    } else {
        ImageWriteOptions beautyOpts;  // sRGB PNG/TIFF, linear EXR
        beautyOpts.bits = job.bits;
        if (job.window)
            beautyOpts.text.emplace_back(kWindowKey,
                                         FormatWindow(*job.window, set.width, set.height));
        if (std::string err = WriteImage(job.output, result.beauty, beautyOpts); !err.empty())
            return err;
    }
    written.paths.push_back(job.output);
    // Geometry outputs: raw values in EXR, the POV-Ray-comparable encoding in 16-bit linear files.
    ImageWriteOptions geomOpts;
    geomOpts.srgb = false;
    geomOpts.bits = 16;
    const bool exr = IsExr(job.output);
    auto write = [&](const char *aov, const Image &img) {
        std::string path = AovPath(job.output, aov);
        std::string err = WriteImage(path, img, geomOpts);
        if (err.empty()) written.paths.push_back(path);
        return err;
    };
    std::string err;
    if (job.depth && err.empty())
        err = write("depth",
                    exr ? result.depth : EncodeDepthImage(result.depth, result.mask, job.depthMax));
    if (job.normal && err.empty())
        err = write("normal", exr ? result.normal : EncodeNormalImage(result.normal, result.mask));
    if (job.mask && err.empty()) err = write("mask", result.mask);
    written.keep = err.empty();
    return err;
}

}  // namespace zs
