// zeroset compare: the same scene rendered natively and by POV-Ray 3.7, compared image by image
// (beauty, coverage mask, depth, normal) with OpenImageIO, and every disagreement on coverage,
// depth or normal arbitrated by re-tracing the pixel with the high-precision reference solver.
#pragma once

#include <string>
#include <vector>

#include "core/render/image_compare.h"
#include "core/render/image_io.h"
#include "core/scene/scene.h"

namespace zs {

struct CompareThresholds {
    double maskFraction = 0.0005;   // at most 0.05% of pixels may differ in coverage...
    double depthRelative = 1e-3;    // ...depth may differ by this much, relative, where both cover
    double normalDegrees = 0.1;     // ...and normals by this angle
    double beautyMean = 0.004;      // beauty (sRGB-encoded): mean error
    double beautyPixel = 0.02;      //   a pixel fails above this difference...
    double beautyFraction = 0.005;  //   ...and at most this fraction may fail
};

struct CompareOptions {
    int width = 160, height = 120;
    int threads = 0;                // both renderers; 0: all cores
    std::string solver;             // native solver for objects naming none (default: the scene's)
    std::string reportDir;          // empty: a temporary folder, removed afterwards
    std::string povray = "povray";
    CompareThresholds thresholds;
    // A scene imported from POV-Ray SDL: POV-Ray also renders the ORIGINAL file, whose image is
    // the beauty reference, and that image is compared with POV-Ray's render of the re-export
    // (the import/export round trip, checked without zeroset's renderer).
    std::string originalPov;
    std::vector<std::string> includePaths;  // the original's -L folders
    double clock = 0;
    // Appearance the import approximated ("file:line:col: what"). When there is any, the beauty
    // and round-trip checks are reported but not counted: the geometry checks decide.
    std::vector<std::string> approximations;
};

// Who was right where the two renderers disagree, by the reference re-trace.
struct Arbitration {
    int povrayWrong = 0, zerosetWrong = 0, withinTolerance = 0;
    int Total() const { return povrayWrong + zerosetWrong + withinTolerance; }
};

// One disputed pixel with the arbitration's evidence: each renderer's hit distance (from the
// camera location; NaN: no hit) and the reference re-trace's.
struct DisputedPixel {
    int x = 0, y = 0;
    std::string verdict;  // "POV-Ray wrong", "zeroset wrong", "within tolerance"
    double zerosetDepth = 0, povrayDepth = 0, referenceDepth = 0;
    double difference = 0;  // in the check's unit: 1 (coverage), relative depth, degrees
};

struct ImageCheck {
    std::string name;     // "beauty", "mask", "depth", "normal"
    CompareStats stats;   // OIIO's numbers on the stored images
    int pixelsCompared = 0, pixelsOver = 0;  // pixels considered / over the threshold
    double worst = 0;     // largest difference in the check's own unit (relative depth, degrees, ...)
    Arbitration arbitration;
    bool pass = false;
    std::string detail;   // one line: what was checked against what
    // The mask, depth and normal checks' worst disputed pixels (at most kMaxDisputed): those the
    // reference shows zeroset wrong first, then POV-Ray wrong, then within tolerance; the
    // largest difference first within each.
    std::vector<DisputedPixel> disputed;
};
inline constexpr int kMaxDisputed = 12;

struct CompareOutcome {
    int exitCode = 2;     // 0 within thresholds, 1 not, 2 a renderer could not run
    std::string message;  // why it could not run
    std::vector<ImageCheck> checks;
    double nativeSeconds = 0, nativeCpuSeconds = 0;
    double povTraceSeconds = -1, povCpuSeconds = -1, povWallSeconds = 0;
    int threads = 1;
    std::vector<std::string> povWarnings;
    std::string reportPath;  // the HTML report, if written
    std::vector<std::string> approximations;  // as given in the options
};

CompareOutcome CompareWithPovray(const SceneDesc &scene, const CompareOptions &options);

// Text for HTML, also inside quoted attributes.
std::string HtmlEscape(const std::string &text);

// The disputed pixels of `checks` as HTML tables (a section of the compare report; also used by
// the campaign report).
std::string DisputedPixelsHtml(const std::vector<ImageCheck> &checks);

// The summary table printed by the command.
std::string FormatCompareSummary(const std::string &sceneName, const CompareOutcome &outcome);

}  // namespace zs
