// The zeroset subcommands. Each Add* registers its options on the app; each returns the exit
// status.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "core/model/scene.h"
#include "core/render/render_job.h"  // CheckOutputPath
#include "importers/pov/pov_importer.h"
#include "system/slurm.h"

namespace zs::cli {

// Registers a subcommand; `run` is set to the function main() calls when it was chosen.
void AddRenderCommand(CLI::App &app, std::function<int()> &run);
void AddStitchCommand(CLI::App &app, std::function<int()> &run);
void AddExportCommand(CLI::App &app, std::function<int()> &run);
void AddCompareCommand(CLI::App &app, std::function<int()> &run);
void AddBenchCommand(CLI::App &app, std::function<int()> &run);
void AddImportCommand(CLI::App &app, std::function<int()> &run);
void AddCompareBlenderCommand(CLI::App &app, std::function<int()> &run);
void AddMeshCommand(CLI::App &app, std::function<int()> &run);
void AddCampaignCommand(CLI::App &app, std::function<int()> &run);

// The program's arguments, as main() received them (for the commands that submit themselves).
void SetCommandLine(int argc, char **argv);
const std::vector<std::string> &CommandLine();

// --slurm and the options that go with it (render, campaign).
struct SlurmArgs {
    bool slurm = false;
    SlurmOptions options;
    // The first Slurm option given without --slurm ("" if none): an error.
    std::string Conflict() const;
};
void AddSlurmOptions(CLI::App *cmd, SlurmArgs &slurm);
// The arguments after `subcommand` without the Slurm options and without `drop` (options that
// take a value; "--name value" and "--name=value" both).
std::vector<std::string> ArgumentsWithout(const std::string &subcommand,
                                          const std::vector<std::string> &drop);
// Prints the job ids and how to watch them (or the error); returns the exit status.
int ReportSubmission(const SlurmSubmission &sub, const SlurmOptions &options, size_t tasks,
                     const std::string &afterWhat);

// POV-Ray's antialiasing options (render, compare): --aa-threshold (+A), --aa-method (+AM),
// --aa-depth (+R), --aa-jitter (+J), --aa-gamma (Antialias_Gamma). Any of them turns it on.
struct PovAntialiasArgs {
    double threshold = -1, jitter = -1, gamma = -1;  // < 0: not given
    int method = 0, depth = 0;                       // 0: not given
    bool Given() const {
        return threshold >= 0 || jitter >= 0 || gamma >= 0 || method != 0 || depth != 0;
    }
    // Sets `aa` from the options given (POV-Ray's defaults for the rest: method 1, threshold
    // 0.3, depth 3, gamma 2.5; no jitter unless asked, see docs/commands.md).
    void ApplyTo(AdaptiveAntialias &aa) const;
};
void AddPovAntialiasOptions(CLI::App *cmd, PovAntialiasArgs &aa);

// The scene a command reads, and the options that matter for a POV-Ray scene.
struct SceneInput {
    std::string path;                       // empty: the built-in showcase
    std::vector<std::string> includePaths;  // -L: searched for #include after the scene's folder
    bool skipUnsupported = false;           // .pov: leave out objects zeroset does not model
    double clock = 0;                       // .pov: POV-Ray's clock (+K)
    int frame = 0;                          // .pov: frame_number
    std::vector<std::string> limits;        // --limit NAME=VALUE, checked when parsed
    Limits Bounds() const;                  // the defaults with every --limit applied
};
// Adds `scene` (positional), --limit and the .pov options (-L/--include-path, --skip-unsupported,
// --clock).
void AddSceneInputOptions(CLI::App *cmd, SceneInput &in);

// Loads the scene (or the showcase). A .pov file is parsed for width x height (its image_width
// and image_height) at `clock`; its warnings and approximations are printed to stderr unless
// `quiet`, and returned in `report` when given.
// `frames` (first, last, fps) sets initial/final frame and clock for an animation.
struct FrameRange {
    int first = 0, last = 0;
    double fps = 24;
};
SceneDesc LoadSceneOrShowcase(const SceneInput &in, int width, int height, double clock,
                              bool quiet = false, PovImportResult *report = nullptr, int frame = 0,
                              const FrameRange *frames = nullptr);
// Writes text to `output` ("" or "-": standard output) through a temporary file renamed when
// complete; refuses to overwrite `input` or a folder. Returns the exit status.
int WriteTextOutput(const std::string &output, const std::string &text, const std::string &input);

// The same for a native file or the showcase only (width and height unused).
SceneDesc LoadSceneOrShowcase(const std::string &path);

}  // namespace zs::cli
