// zeroset bench solvers [--input FILE] [--out DIR] [--quick] [--scenes DIR]
// zeroset bench render SCENE... [--width W --height H --aa N --threads N --repeat N --out DIR
//                                --no-povray --povray EXE --accuracy A,B,...]
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "validate/bench.h"

namespace zs::cli {

namespace {

namespace fs = std::filesystem;

bool WriteText(const fs::path &path, const std::string &text) {
    std::ofstream out(path);
    out << text;
    if (!out) {
        std::fprintf(stderr, "zeroset: error: cannot write %s\n", path.c_str());
        return false;
    }
    return true;
}

struct SolverArgs {
    bench::SolverBenchOptions options;
    std::string out = "zeroset-bench";
};

int RunBenchSolvers(const SolverArgs &a) {
    std::vector<bench::PolySet> sets = bench::MakeSolverSets(a.options);
    std::vector<bench::SolverRow> rows = bench::RunSolverBench(sets, a.options);
    std::string md = bench::SolverTableMarkdown(rows, sets);
    std::fputs(md.c_str(), stdout);
    if (a.out.empty()) return 0;
    fs::create_directories(a.out);
    bool ok = WriteText(fs::path(a.out) / "solvers.md", md) &&
              WriteText(fs::path(a.out) / "solvers.csv", bench::SolverCsv(rows)) &&
              WriteText(fs::path(a.out) / "solvers.svg", bench::SolverSvg(rows));
    if (ok) std::fprintf(stderr, "zeroset bench: wrote %s/solvers.{md,csv,svg}\n", a.out.c_str());
    return ok ? 0 : 1;
}

struct RenderArgs {
    bench::RenderBenchOptions options;
    bool noPovray = false;
    std::string out = "zeroset-bench";
};

int RunBenchRender(RenderArgs a) {
    a.options.povray = !a.noPovray;
    a.options.outDir = a.out;
    std::vector<bench::RenderRow> rows = bench::RunRenderBench(a.options);
    std::string md = bench::RenderTableMarkdown(rows);
    std::fputs(md.c_str(), stdout);
    if (a.out.empty()) return 0;
    fs::create_directories(a.out);
    bool ok = WriteText(fs::path(a.out) / "render.md", md) &&
              WriteText(fs::path(a.out) / "render.csv", bench::RenderCsv(rows)) &&
              WriteText(fs::path(a.out) / "render.svg", bench::RenderSvg(rows));
    if (ok) std::fprintf(stderr, "zeroset bench: wrote %s/render.{md,csv,svg}\n", a.out.c_str());
    return ok ? 0 : 1;
}

}  // namespace

void AddBenchCommand(CLI::App &app, std::function<int()> &run) {
    CLI::App *bench = app.add_subcommand("bench", "Speed against error: solvers and renders");
    bench->require_subcommand(1);

    auto s = std::make_shared<SolverArgs>();
#ifdef ZEROSET_SCENES_DIR
    s->options.scenesDir = ZEROSET_SCENES_DIR;
#endif
    CLI::App *sc = bench->add_subcommand(
        "solvers",
        "Every solver on generated and recorded polynomial sets: ns per solve, root "
        "count mismatches, error against the reference (also over the conditioning "
        "limit)");
    sc->add_option("--input", s->options.input,
                   "Extra polynomials, one per line: tMin tMax c0 c1 ... cn (c_i multiplies t^i; "
                   "'#' starts a comment line)");
    sc->add_option("--out", s->out, "Folder for solvers.md, .csv and .svg ('' for none)")
        ->capture_default_str();
    sc->add_flag("--quick", s->options.quick, "Small sets, short timings (a few seconds)");
    sc->add_option("--scenes", s->options.scenesDir,
                   "Folder with the scenes whose polynomials are recorded")
        ->capture_default_str();
    sc->callback([&run, s]() { run = [s]() { return RunBenchSolvers(*s); }; });

    auto r = std::make_shared<RenderArgs>();
    CLI::App *rc = bench->add_subcommand(
        "render",
        "Time per frame against image error for every solver (against a reference "
        "render), beside POV-Ray on the exported scene");
    rc->add_option("scene", r->options.scenes, "Scene files (.yaml or .json)")->required();
    rc->add_option("--width", r->options.width, "Image width (default: the scene's)");
    rc->add_option("--height", r->options.height, "Image height (default: the scene's)");
    rc->add_option("--aa", r->options.antialias, "Samples per pixel side")->capture_default_str();
    rc->add_option("--threads", r->options.threads, "Threads for both renderers (0: all cores)")
        ->capture_default_str();
    rc->add_option("--repeat", r->options.repeat, "Frames per timing (the best counts)")
        ->capture_default_str();
    rc->add_option("--out", r->out, "Folder for render.md, .csv, .svg and the POV-Ray files")
        ->capture_default_str();
    rc->add_flag("--no-povray", r->noPovray, "Do not run POV-Ray");
    rc->add_option("--accuracy", r->options.accuracies,
                   "Also render with auto at each of these accuracies (scene units, "
                   "comma-separated): the speed-error trade-off")
        ->delimiter(',')
        ->check(CLI::PositiveNumber);
    rc->add_option("--povray", r->options.povrayExe, "The POV-Ray executable")
        ->capture_default_str();
    rc->callback([&run, r]() { run = [r]() { return RunBenchRender(*r); }; });
}

}  // namespace zs::cli
