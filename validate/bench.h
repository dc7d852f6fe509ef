// `zeroset bench`: speed against error (docs/bench.md). The solver bench times every registered
// solver on the same polynomial sets and scores its roots against the "reference" solver (the exact
// real roots of the double coefficients, certified: core/solvers/certified_roots.h); the render
// bench times whole frames against a reference render, beside POV-Ray on the exported scene.
#pragma once

#include <string>
#include <vector>

#include "validate/svg_plot.h"

namespace zs::bench {

// One polynomial: coef[i] multiplies t^i; roots are wanted in [tMin, tMax].
struct PolyCase {
    std::vector<double> coef;
    double tMin = 0, tMax = 1;
};

struct PolySet {
    std::string name;         // short, used in tables and plots
    std::string description;  // one line for the sets list of solvers.md
    std::vector<PolyCase> cases;
};

// Input file format (`--input FILE`): one polynomial per line, whitespace-separated numbers
//   tMin tMax c0 c1 ... cn        (c_i multiplies t^i, n >= 1)
// Blank lines and lines starting with '#' are ignored. Returns false with *error "file:line: why".
bool ReadPolyFile(const std::string &path, PolySet *set, std::string *error);

struct SolverBenchOptions {
    bool quick = false;  // small sets and short timings (a few seconds): the smoke test
    std::string input;   // optional --input file, benched as one more set
    std::string
        scenesDir;  // where barth_sextic.yaml etc. live; sets from missing scenes are skipped
};

// The generated and recorded sets, with fixed seeds.
std::vector<PolySet> MakeSolverSets(const SolverBenchOptions &options);

struct SolverRow {
    std::string set, solver;
    double tolerance = 0;  // RootSolver's tolerance knob (0: full precision; the sweep's others)
    int polys = 0, refRoots = 0;
    double nsAll = 0, nsFirst = 0;  // ns per solve: Roots(), FirstRoot()
    int countMismatch = 0;          // polynomials whose root count differs from the reference
    int lost = 0, extra = 0;        // reference roots not found / roots the reference lacks
    int firstMismatch = 0;  // FirstRoot() found a root where the reference has none, or v.v.
    // Over the roots paired with reference roots (polynomials with matching counts): absolute
    // error, relative error |x - r| / max(1, |r|), and error over the conditioning limit
    // eps * sum |c_i| |r|^i / |p'(r)| of the double coefficients (at least eps |r| and
    // eps max(|tMin|, |tMax|) / 1024).
    double maxErr = 0, medErr = 0, maxRel = 0, medRel = 0, maxLim = 0, medLim = 0;
    double firstMaxRel = 0, firstMaxLim = 0;  // FirstRoot() against the reference's first root
    double firstMaxErr = 0;                   // ... absolute
};

std::vector<SolverRow> RunSolverBench(const std::vector<PolySet> &sets,
                                      const SolverBenchOptions &options);

std::string SolverTableMarkdown(const std::vector<SolverRow> &rows,
                                const std::vector<PolySet> &sets);
std::string SolverCsv(const std::vector<SolverRow> &rows);
std::string SolverSvg(const std::vector<SolverRow> &rows);

// The log-log plot (validate/svg_plot.h).
using zs::LogLogSvg;
using zs::PlotPanel;
using zs::PlotPoint;
using zs::PlotSeries;

// Render bench.
struct RenderBenchOptions {
    std::vector<std::string> scenes;
    int width = 0, height = 0;  // 0: the scene's own size
    int antialias = 1;
    int threads = 1;
    int repeat = 2;      // each timing is the best of `repeat` frames
    bool povray = true;  // also time POV-Ray when it is installed
    std::string povrayExe = "povray";
    std::string outDir;  // also holds the exported .pov and the images
    // Each also renders with `auto` at that accuracy (scene units; settings.accuracy), a row
    // "auto@A": render time against image error as the accuracy is traded for speed.
    std::vector<double> accuracies;
};

struct RenderRow {
    std::string scene, renderer;  // renderer: a solver name, or "povray"
    int width = 0, height = 0, threads = 1, antialias = 1;
    double seconds = -1;                // trace time per frame (POV-Ray: its own trace statistics)
    double rmsError = 0, maxError = 0;  // linear RGB, clamped to [0, 1], against the reference
    double badPixels = 0;               // fraction of pixels off by more than 1/255 in some channel
    std::string note;
};

std::vector<RenderRow> RunRenderBench(const RenderBenchOptions &options);
std::string RenderTableMarkdown(const std::vector<RenderRow> &rows);
std::string RenderCsv(const std::vector<RenderRow> &rows);
std::string RenderSvg(const std::vector<RenderRow> &rows);

}  // namespace zs::bench
