// Runs the `povray` executable on a scene file, headless and deterministic, and reports what it
// said: exit status, warnings, and its own timing statistics.
#pragma once

#include <string>
#include <vector>

#include "core/model/scene.h"

namespace zs {

struct PovRunOptions {
    // Samples per pixel side. 1: one ray through each pixel centre (-A). n > 1: +A0.0 +AM1 +Rn -J,
    // which with threshold 0 supersamples EVERY pixel: the centre ray plus an n x n grid of
    // sub-pixel centres, all weighted 1/(n² + 1) (TraceTask::SupersampleOnePixel).
    int antialias = 1;
    // POV-Ray's own antialiasing (+A<threshold> +AM<method> +R<depth>, +J<jitter> or -J,
    // Antialias_Gamma), used instead of `antialias` when on.
    AdaptiveAntialias adaptive;
    // Geometry images: 16-bit PNG with linear values (+FN16 File_Gamma=1.0). Otherwise 8-bit
    // PNG, sRGB-encoded (POV-Ray's default for PNG).
    bool linear16 = false;
    double displayGamma = 1.0;           // Display_Gamma (only matters for POV-Ray's own previews)
    int threads = 0;                     // +WT<n>; 0 leaves POV-Ray's default (one per core)
    bool verbose = false;                // +V instead of -V
    std::string executable = "povray";   // a name looked up on PATH, or a path
    std::vector<std::string> extraArgs;  // appended as given (each one argument)
    // Where povray runs and writes its temporary image. Empty: the scene's own folder (an
    // exported scene). Set it for a user's original .pov, whose folder may not be writable: the
    // scene's folder and `includePaths` are then given to POV-Ray as library paths.
    std::string workDir;
    std::vector<std::string> includePaths;
    // Stop povray (SIGTERM, then SIGKILL a second later) after this many seconds; 0: no limit.
    double timeoutSeconds = 0;
};

struct PovRunResult {
    enum class Status {
        Ok,        // exit 0 and the image was written
        NotFound,  // no povray executable: install it (`apt-get install povray`)
        Failed,    // povray ran and failed (parse error, bad option, crash): see output
        TimedOut,  // stopped at options.timeoutSeconds
    };
    Status status = Status::Failed;
    int exitCode = -1;    // povray's exit code; -1 if it did not exit normally
    std::string message;  // one line for people: why it failed, or what to install
    std::string output;   // everything povray printed (stdout then stderr)
    std::vector<std::string>
        warnings;                   // each "... Warning: ..." message, continuation lines joined
    std::vector<std::string> args;  // the command line run, for reports
    // POV-Ray's statistics; negative when not printed.
    double parseSeconds = -1;
    double traceSeconds = -1;     // wall time of the trace phase
    double traceCpuSeconds = -1;  // CPU seconds of the trace phase, all threads
    int traceThreads = 0;
    // Its render statistics: pixels traced (the image's, and with antialiasing the rows and
    // columns traced beside each block) and the samples added by antialiasing; -1 if not printed.
    long long pixelsTraced = -1, samplesAdded = -1;
    double wallSeconds = 0;  // the whole process, measured here

    bool Ok() const { return status == Status::Ok; }
};

// Renders povFile to outPng at width x height. povray runs in povFile's directory (its default
// I/O restrictions allow only that directory and /tmp), writes to a temporary name there and the
// result is renamed to outPng when complete, so a failure leaves no partial image; an image povray
// leaves cut off (exit 0 on a full disk) is a failure too. No shell is involved: arguments are
// passed to posix_spawn as they are. After SIGINT/SIGTERM (core/render/interrupt.h) povray gets the
// same signal (SIGKILL a second later), its files are removed and Interrupted is thrown.
PovRunResult RunPovray(const std::string &povFile, const std::string &outPng, int width, int height,
                       const PovRunOptions &options);

// Parses POV-Ray's console text into result's warnings and statistics (exposed for tests).
void ParsePovrayOutput(const std::string &text, PovRunResult *result);

}  // namespace zs
