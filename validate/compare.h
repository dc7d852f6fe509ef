// zeroset compare: the same scene rendered natively and by POV-Ray 3.7, compared image by image
// (beauty, coverage mask, depth, normal) with OpenImageIO, and every disagreement on coverage,
// depth or normal arbitrated by re-tracing the pixel with the high-precision reference solver. What
// each check compared against, and whether it counted, is part of the answer (docs/compare.md): the
// geometry images of a .pov scene are POV-Ray's renders of the ORIGINAL file with its textures
// replaced (validate/pov_original.h), so the import is checked, not only the renderer.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/model/scene.h"
#include "core/render/image_compare.h"
#include "core/render/image_io.h"
#include "importers/pov/pov_importer.h"

namespace zs {

struct CompareThresholds {
    double maskFraction = 0.0005;  // at most 0.05% of pixels may differ in coverage...
    // ...depth may differ by this much, relative, where both cover, or by 1.5 steps of POV-Ray's
    // 16-bit depth encoding where that is more (about 6e-5 relative at best: docs/compare.md)
    double depthRelative = 1e-5;
    double normalDegrees = 0.1;     // ...and normals by this angle
    double beautyMean = 0.004;      // beauty (sRGB-encoded): mean error
    double beautyPixel = 0.02;      //   a pixel fails above this difference...
    double beautyFraction = 0.005;  //   ...and at most this fraction may fail
};

struct CompareOptions {
    int width = 160, height = 120;
    int threads = 0;        // both renderers; 0: all cores
    std::string solver;     // native solver for objects naming none (default: the scene's)
    std::string reportDir;  // empty: a temporary folder, removed afterwards
    std::string povray = "povray";
    CompareThresholds thresholds;
    // POV-Ray's antialiasing for both beauty images (the geometry images keep one ray per
    // pixel); without jitter, whose sequence zeroset does not reproduce.
    AdaptiveAntialias adaptive;
    // The whole compare stops after this many seconds (0: no limit): POV-Ray is stopped, the checks
    // not made are reported as such, and the verdict is "incomplete".
    double timeLimit = 300;
    // A scene imported from POV-Ray SDL (UseOriginal): POV-Ray renders the ORIGINAL file for the
    // beauty image and, with its textures replaced, for the geometry images; a roundtrip check
    // compares its render of the original with its render of zeroset's re-export.
    std::string originalPov;
    std::vector<std::string> includePaths;  // the original's -L folders
    double clock = 0;
    std::shared_ptr<const PovSource> originalSource;  // the original's source, as read
    // Appearance the import approximated ("file:line:col: what"), and objects it left out
    // (--skip-unsupported). With any, beauty and roundtrip are reported but not counted: the
    // geometry checks decide, and the verdict says so.
    std::vector<std::string> approximations;
    std::vector<std::string> skipped;
};

// Fills the .pov fields of `options` from the file read as `imported`.
void UseOriginal(CompareOptions &options, const std::string &povPath,
                 const std::vector<std::string> &includePaths, double clock,
                 const PovImportResult &imported);

// Who was right where the two renderers disagree, by the reference re-trace. For a .pov, POV-Ray
// also renders zeroset's re-export: a pixel where its renders of the original and of the
// re-export disagree is one where the two readings of the scene differ (the import, or the export,
// got it wrong), which the reference re-trace of zeroset's reading cannot settle: it counts as
// `readingDiffers`, and fails the check.
//
// The reference re-trace shares the scene's shapes with zeroset's renderer, so before it blames
// POV-Ray, a check that uses only the objects' Inside() must agree (validate/retrace.h): the
// reference's hit lies on a surface, POV-Ray's nearer hit does not, and the normal found from
// crossings of neighbouring rays is zeroset's. Where it does not, the pixel counts as zeroset
// wrong and `insideOverruled` says how many of those it decided.
struct Arbitration {
    int povrayWrong = 0, zerosetWrong = 0, withinTolerance = 0, readingDiffers = 0;
    int insideOverruled = 0;  // of zerosetWrong
    // Beauty: the reference agrees with zeroset, but no geometry check shows POV-Ray wrong there
    // (the reference shades with zeroset's model, so it cannot settle a shading difference).
    int unsettled = 0;
    int Total() const {
        return povrayWrong + zerosetWrong + withinTolerance + readingDiffers + unsettled;
    }
};

// One disputed pixel with the arbitration's evidence: each renderer's hit distance (along the
// camera ray; NaN: no hit) and the reference re-trace's.
struct DisputedPixel {
    int x = 0, y = 0;
    // "POV-Ray wrong", "zeroset wrong", "within tolerance", "readings differ"
    std::string verdict;
    std::string evidence;  // why, where the Inside() check overruled the reference (else empty)
    double zerosetDepth = 0, povrayDepth = 0, referenceDepth = 0;
    double difference = 0;  // in the check's unit: 1 (coverage), relative depth, degrees
};

struct ImageCheck {
    std::string name;                        // "beauty", "mask", "depth", "normal", "roundtrip"
    CompareStats stats;                      // OIIO's numbers on the stored images
    int pixelsCompared = 0, pixelsOver = 0;  // pixels considered / over the threshold
    double worst = 0;  // largest difference in the check's own unit (relative depth, degrees, ...)
    Arbitration arbitration;
    bool pass = false;    // within its thresholds (also for a check that is not counted)
    bool counted = true;  // false: shown, but not part of the verdict (approximated appearance)
    bool made = true;     // false: not made (the time limit, an interrupt)
    std::string against;  // what zeroset's image was compared with
    std::string detail;   // one line: what was checked and how
    // The mask, depth and normal checks' worst disputed pixels (at most kMaxDisputed): those the
    // reference shows zeroset wrong first, then POV-Ray wrong, then within tolerance; the
    // largest difference first within each.
    std::vector<DisputedPixel> disputed;
};
inline constexpr int kMaxDisputed = 12;

enum class CompareVerdict {
    kPassed,              // every check counted and passed
    kPassedGeometryOnly,  // the counted (geometry) checks passed; beauty was not counted
    kFailed,              // a counted check failed
    kIncomplete,          // stopped (time limit, interrupt) before every check was made
    kError,               // a renderer could not run, or a file could not be written
};

struct CompareOutcome {
    CompareVerdict verdict = CompareVerdict::kError;
    // 0 passed, 1 failed, 2 could not run or incomplete, 3 passed on geometry only.
    int exitCode = 2;
    std::string message;  // why it could not run or finish
    std::vector<ImageCheck> checks;
    double nativeSeconds = 0, nativeCpuSeconds = 0;
    double povTraceSeconds = -1, povCpuSeconds = -1, povWallSeconds = 0;
    double wallSeconds = 0;  // the whole compare
    int threads = 1;
    std::vector<std::string> povWarnings;
    std::string reportPath;                            // the HTML report, if written
    std::vector<std::string> approximations, skipped;  // as given in the options
    std::string geometrySource;  // what POV-Ray rendered for the geometry images, for people
    int interruptSignal = 0;     // the signal that stopped it (rethrown by the caller), or 0
};

// The verdict's exit status.
int CompareExitCode(CompareVerdict verdict);

// Throws Interrupted after writing the report (with what was done) when SIGINT/SIGTERM arrive.
CompareOutcome CompareWithPovray(const SceneDesc &scene, const CompareOptions &options);

// Text for HTML, also inside quoted attributes.
std::string HtmlEscape(const std::string &text);

// The disputed pixels of `checks` as HTML tables (a section of the compare report; also used by
// the campaign report).
std::string DisputedPixelsHtml(const std::vector<ImageCheck> &checks);

// The verdict line ("PASS", "PASS on geometry only (beauty not counted: N pixels over)", "FAIL
// (mask, depth)", "INCOMPLETE (...)").
std::string CompareVerdictLine(const CompareOutcome &outcome);

// The summary table printed by the command.
std::string FormatCompareSummary(const std::string &sceneName, const CompareOutcome &outcome);

}  // namespace zs
