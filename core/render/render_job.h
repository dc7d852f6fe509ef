// One render written to files: the beauty image and its geometry outputs, kept together or not at
// all. `zeroset render` parses its flags into a RenderJob; the campaign runner fills one per task.
#pragma once

#include <optional>
#include <string>

#include "core/model/scene.h"
#include "core/render/render.h"

namespace zs {

struct RenderJob {
    std::string output = "zeroset.png";  // .png/.tif (sRGB), .exr (linear); AOVs sit beside it
    bool depth = false, normal = false,
         mask = false;         // OUT.depth.EXT, OUT.normal.EXT, OUT.mask.EXT
    int bits = 8;              // PNG/TIFF bits per channel
    double depthMax = 100;     // the distance a depth PNG maps to white
    bool transparent = false;  // alpha = covered fraction; the background contributes nothing
    bool blenderExr = false;   // one multilayer EXR as Blender loads it, instead of plain files
    std::string viewLayer = "ViewLayer";
    std::optional<PixelWindow> window;  // a region or tile of the full image, recorded for stitch
    int threads = 0;                    // 0: all cores
    ProgressStyle progress = ProgressStyle::None;
    std::string inputPath;  // the scene file, which no output may overwrite
};

// Renders `scene` at its settings (size, antialias, depth, solver) and writes the job's files,
// each through a temporary file; a failed write removes the ones already written. Returns "" or
// the error. Warnings of the render (limits reached) are in result->warnings.
std::string RenderToFiles(const SceneDesc &scene, const RenderJob &job, RenderResult *result);

// Checks, before any work, that the job may write its files and that their formats fit.
std::string CheckRenderJob(const RenderJob &job);

// "" if `output` may be written: it is not the input scene (any spelling, symlink or hard link)
// and not a folder; else the message.
std::string CheckOutputPath(const std::string &output, const std::string &input);

// "out.png" + "depth" -> "out.depth.png"
std::string AovPath(const std::string &output, const std::string &aov);
// "out.png", 7 -> "out.0007.png"
std::string FramePath(const std::string &output, int frame);

}  // namespace zs
