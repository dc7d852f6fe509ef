// zeroset export SCENE -o OUT.pov [--mode beauty|mask|depth|normal] [--approximate]
// zeroset compare SCENE [--width W --height H --report DIR --threads N --solver S ...]
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "cli/commands.h"
#include "core/render/interrupt.h"
#include "exporters/pov/pov_exporter.h"
#include "importers/scene_file.h"
#include "validate/compare.h"

namespace zs::cli {

int WriteTextOutput(const std::string &output, const std::string &text, const std::string &input) {
    if (output.empty() || output == "-") {
        errno = 0;
        // A full disk behind `> file` shows at the write or the flush.
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
            std::fflush(stdout) != 0) {
            std::fprintf(stderr, "zeroset: error: cannot write to standard output: %s\n",
                         errno ? std::strerror(errno) : "write failed");
            return 1;
        }
        return 0;
    }
    std::error_code ec;
    std::filesystem::path target(output);
    if (std::string err = CheckOutputPath(output, input); !err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 1;
    }
    // Write beside the target and rename, so a failure leaves no partial file.
    std::filesystem::path tmp =
        target.parent_path() / (".zeroset-tmp-" + target.filename().string());
    {
        errno = 0;
        std::ofstream f(tmp);
        f << text;
        f.close();  // the last bytes are written here: a full disk may show only now
        if (!f) {
            const int why = errno;
            std::filesystem::remove(tmp, ec);
            std::fprintf(stderr, "zeroset: error: cannot write '%s': %s\n", output.c_str(),
                         why ? std::strerror(why) : "write failed");
            return 1;
        }
    }
    if (InterruptSignal()) std::filesystem::remove(tmp, ec);
    ThrowIfInterrupted("writing '" + output + "'");
    std::filesystem::rename(tmp, target, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        std::fprintf(stderr, "zeroset: error: cannot write '%s'\n", output.c_str());
        return 1;
    }
    return 0;
}

namespace {

struct ExportArgs {
    SceneInput in;
    std::string output, mode = "beauty";
    int width = 0, height = 0;
    double depthScale = 10;
    bool approximate = false;
};

int RunExport(const ExportArgs &a) {
    SceneDesc scene = LoadSceneOrShowcase(a.in, a.width, a.height, a.in.clock);
    PovExportOptions o;
    if (a.mode == "beauty")
        o.mode = PovExportOptions::Mode::Beauty;
    else if (a.mode == "mask")
        o.mode = PovExportOptions::Mode::Mask;
    else if (a.mode == "depth")
        o.mode = PovExportOptions::Mode::Depth;
    else if (a.mode == "normal")
        o.mode = PovExportOptions::Mode::Normal;
    o.width = a.width > 0 ? a.width : scene.settings.width;
    o.height = a.height > 0 ? a.height : scene.settings.height;
    o.depthFog = DepthFog::Around(a.depthScale);
    o.approximate = a.approximate;
    std::string text = ExportPov(scene, o);  // throws SceneError: nothing is written
    return WriteTextOutput(a.output, text, a.in.path);
}

struct CompareArgs {
    SceneInput in;
    CompareOptions options;
    PovAntialiasArgs povAa;
};

int RunCompare(const CompareArgs &a) {
    PovImportResult report;
    SceneDesc scene =
        LoadSceneOrShowcase(a.in, a.options.width, a.options.height, a.in.clock, false, &report);
    CompareOptions o = a.options;
    if (std::string err = CheckImageSize(o.width, o.height, scene.limits); !err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 2;
    }
    if (IsPovScene(a.in.path)) UseOriginal(o, a.in.path, a.in.includePaths, a.in.clock, report);
    // The scene's antialiasing unless the command line sets it; never jittered (POV-Ray's
    // jitter is its own random table).
    o.adaptive = scene.settings.adaptive;
    a.povAa.ApplyTo(o.adaptive);
    if (o.adaptive.jitter > 0) {
        std::fprintf(stderr,
                     "zeroset: note: compare antialiases without jitter (-J): "
                     "POV-Ray's jitter sequence is not zeroset's\n");
        o.adaptive.jitter = 0;
    }
    CompareOutcome out = CompareWithPovray(scene, o);  // throws Interrupted after its report
    if (out.verdict == CompareVerdict::kError) {
        std::fprintf(stderr, "zeroset: error: %s\n", out.message.c_str());
        return out.exitCode;
    }
    std::fputs(
        FormatCompareSummary(a.in.path.empty() ? "<builtin showcase>" : a.in.path, out).c_str(),
        stdout);
    return out.exitCode;
}

}  // namespace

void AddExportCommand(CLI::App &app, std::function<int()> &run) {
    auto args = std::make_shared<ExportArgs>();
    CLI::App *cmd = app.add_subcommand("export", "Write the equivalent POV-Ray 3.7 scene");
    AddSceneInputOptions(cmd, args->in);
    cmd->add_option("-o,--output", args->output, "Output .pov file (default: standard output)");
    cmd->add_option("--mode", args->mode,
                    "beauty, or a geometry encoding for comparisons: mask, depth, normal")
        ->check(CLI::IsMember({"beauty", "mask", "depth", "normal"}))
        ->capture_default_str();
    cmd->add_option("--width", args->width, "Image width the camera's aspect ratio is set for");
    cmd->add_option("--height", args->height, "Image height the camera's aspect ratio is set for");
    cmd->add_option("--depth-scale", args->depthScale,
                    "Depth mode: a typical distance D; fogs at D/2.5, D and 2.5 D encode the depth "
                    "in the three channels")
        ->capture_default_str();
    cmd->add_flag("--approximate", args->approximate,
                  "Export objects POV-Ray cannot express exactly, with a warning comment each");
    cmd->callback([&run, args]() { run = [args]() { return RunExport(*args); }; });
}

void AddCompareCommand(CLI::App &app, std::function<int()> &run) {
    auto args = std::make_shared<CompareArgs>();
    CompareOptions &o = args->options;
    CompareThresholds &t = o.thresholds;
    CLI::App *cmd = app.add_subcommand(
        "compare",
        "Render natively and with POV-Ray, compare beauty, mask, depth and normal images.\n"
        "Exit status: 0 passed, 1 failed, 2 could not run or stopped at the time limit,\n"
        "3 passed on geometry only (beauty not counted)");
    AddSceneInputOptions(cmd, args->in);
    cmd->add_option("--width", o.width, "Image width")->capture_default_str();
    cmd->add_option("--height", o.height, "Image height")->capture_default_str();
    cmd->add_option("--report", o.reportDir,
                    "Folder for the HTML report and its images (default: none, only the summary)");
    cmd->add_option("--threads", o.threads, "Threads for both renderers (0: all cores)");
    AddPovAntialiasOptions(cmd, args->povAa);
    cmd->add_option("--solver", o.solver, "Native solver for objects that name none");
    cmd->add_option("--povray", o.povray, "The POV-Ray executable")->capture_default_str();
    cmd->add_option("--time-limit", o.timeLimit,
                    "Stop after this many seconds (0: no limit), reporting the checks made")
        ->capture_default_str();
    cmd->add_option("--mask-fraction", t.maskFraction,
                    "Largest fraction of pixels whose coverage may differ")
        ->capture_default_str();
    cmd->add_option("--depth-tolerance", t.depthRelative,
                    "Largest relative depth difference (or 1.5 steps of POV-Ray's 16-bit depth "
                    "encoding where that is more)")
        ->capture_default_str();
    cmd->add_option("--normal-tolerance", t.normalDegrees, "Largest normal difference, degrees")
        ->capture_default_str();
    cmd->add_option("--beauty-mean", t.beautyMean, "Largest mean error of the sRGB beauty image")
        ->capture_default_str();
    cmd->add_option("--beauty-pixel", t.beautyPixel, "A beauty pixel fails above this difference")
        ->capture_default_str();
    cmd->add_option("--beauty-fraction", t.beautyFraction,
                    "Largest fraction of failing beauty pixels")
        ->capture_default_str();
    cmd->callback([&run, args]() { run = [args]() { return RunCompare(*args); }; });
}

}  // namespace zs::cli
