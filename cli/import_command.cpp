// zeroset import SCENE.pov|SCENE.yaml|SCENE.json [-o OUT.yaml|OUT.json] [--width W --height H
//                           --clock C -L DIR --skip-unsupported]
// A native scene is read and written back in the canonical form (or as JSON, which the Blender
// add-on's import operator reads with Python's json module).
#include <cstdio>
#include <filesystem>

#include "cli/commands.h"
#include "exporters/native/native_exporter.h"
#include "importers/scene_file.h"

namespace zs::cli {

namespace {

struct ImportArgs {
    SceneInput in;
    std::string output;
    int width = 320, height = 240;
    bool quiet = false;
};

int RunImport(const ImportArgs &a) {
    if (a.in.path.empty()) {
        std::fprintf(stderr, "zeroset: error: import needs a scene (.pov, .yaml or .json)\n");
        return 1;
    }
    PovImportResult report;
    SceneDesc scene = LoadSceneOrShowcase(a.in, a.width, a.height, a.in.clock, a.quiet, &report);
    NativeWriteOptions wo;
    std::string ext = std::filesystem::path(a.output).extension().string();
    wo.json = ext == ".json" || ext == ".JSON";
    std::string text = WriteNativeScene(scene, wo);
    int rc = WriteTextOutput(a.output, text, a.in.path);
    if (rc == 0 && !a.quiet && !a.output.empty() && a.output != "-")
        std::fprintf(stderr,
                     "zeroset: wrote %s: %zu objects, %zu lights, %zu warnings, %zu "
                     "appearance approximations\n",
                     a.output.c_str(), scene.objects.size(), scene.lights.size(),
                     report.warnings.size(), report.approximations.size());
    return rc;
}

}  // namespace

void AddImportCommand(CLI::App &app, std::function<int()> &run) {
    auto args = std::make_shared<ImportArgs>();
    CLI::App *cmd = app.add_subcommand(
        "import",
        "Read a POV-Ray 3.7 scene (.pov), or a native one, and write the equivalent native "
        "scene (YAML, or JSON for a .json output)");
    AddSceneInputOptions(cmd, args->in);
    cmd->add_option(
        "-o,--output", args->output,
        "Output .yaml file, or .json for strict JSON (default: YAML on standard output)");
    cmd->add_option("--width", args->width, "image_width while parsing (POV-Ray's +W)")
        ->capture_default_str();
    cmd->add_option("--height", args->height, "image_height while parsing (POV-Ray's +H)")
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", args->quiet, "No warnings or summary");
    cmd->callback([&run, args]() { run = [args]() { return RunImport(*args); }; });
}

}  // namespace zs::cli
