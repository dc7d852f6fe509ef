// zeroset compare-blender --scene SCENE.json --exact ZEROSET.exr --other BLENDER.exr
//     --resolution R [--other ... --resolution ...] [--label NAME ...] [--vertices N ...]
//     [--json OUT] [--markdown OUT] [--svg OUT] [--threads N]
// Flags only; the comparison is validate/blender_compare.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/commands.h"
#include "importers/native/native_importer.h"
#include "validate/blender_compare.h"

namespace zs::cli {

namespace {

struct CompareBlenderArgs {
    std::string scene, exact;
    std::vector<std::string> others, labels;
    std::vector<double> resolutions;
    std::vector<long> vertices;
    std::string json, markdown, svg;
    int threads = 0;
};

bool WriteFile(const std::string &path, const std::string &text) {
    if (path.empty()) return true;
    if (WriteTextOutput(path, text, "") == 0) return true;
    return false;
}

int RunCompareBlender(const CompareBlenderArgs &a) {
    const size_t n = a.others.size();
    auto perImage = [&](const auto &v, const char *flag) {
        if (v.size() > 1 && v.size() != n) {
            std::fprintf(stderr, "zeroset: error: give %s once, or once per --other (%zu)\n", flag,
                         n);
            return false;
        }
        return true;
    };
    if (!perImage(a.resolutions, "--resolution") || !perImage(a.labels, "--label") ||
        !perImage(a.vertices, "--vertices"))
        return 2;
    SceneDesc scene = LoadNativeScene(a.scene);
    BlenderPasses exact;
    if (std::string err = ReadBlenderExr(a.exact, &exact); !err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 2;
    }
    std::vector<PolygonisationRow> rows;
    std::string json = "[\n";
    bool holds = true;
    for (size_t i = 0; i < n; ++i) {
        BlenderPasses other;
        if (std::string err = ReadBlenderExr(a.others[i], &other); !err.empty()) {
            std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
            return 2;
        }
        BlenderCompareOptions o;
        o.cellSize = a.resolutions.empty() ? 0 : a.resolutions[a.resolutions.size() > 1 ? i : 0];
        o.threads = a.threads;
        PolygonisationRow row;
        row.renderer = a.labels.empty() ? std::filesystem::path(a.others[i]).stem().string()
                                        : a.labels[a.labels.size() > 1 ? i : 0];
        row.vertices = a.vertices.empty() ? -1 : a.vertices[a.vertices.size() > 1 ? i : 0];
        row.result = CompareWithBlender(scene, exact, other, o);
        if (!row.result.error.empty()) {
            std::fprintf(stderr, "zeroset: error: %s: %s\n", a.others[i].c_str(),
                         row.result.error.c_str());
            return 2;
        }
        holds &= PolygonisationClaimHolds(row.result);
        std::fputs(FormatBlenderComparison(row.renderer + " " + a.others[i], row.result).c_str(),
                   stdout);
        json += (i ? ",\n" : "") + std::string("{\"renderer\": \"") + row.renderer +
                "\", \"image\": \"" + a.others[i] +
                "\", \"vertices\": " + std::to_string(row.vertices) +
                ", \"result\": " + BlenderComparisonJson(row.result, true) + "}";
        rows.push_back(std::move(row));
    }
    json += "\n]\n";
    if (!WriteFile(a.json, json) || !WriteFile(a.markdown, PolygonisationMarkdown(rows)) ||
        !WriteFile(a.svg, PolygonisationSvg(rows)))
        return 2;
    return holds ? 0 : 1;
}

}  // namespace

void AddCompareBlenderCommand(CLI::App &app, std::function<int()> &run) {
    auto a = std::make_shared<CompareBlenderArgs>();
    CLI::App *cmd = app.add_subcommand(
        "compare-blender",
        "Compare zeroset's exact render of a metaball scene with Blender's renders of its "
        "polygonisation (multilayer EXRs from the add-on and from Cycles/Workbench): coverage, "
        "arbitrated by the reference solver, and depth.\n"
        "Exit status: 0 every disagreement within the polygonisation error and none where the "
        "reference sides with Blender, 1 not, 2 could not compare");
    cmd->add_option("--scene", a->scene, "The native scene zeroset rendered (the add-on's JSON)")
        ->required();
    cmd->add_option("--exact", a->exact, "zeroset's multilayer EXR (--exr-layout blender)")
        ->required();
    cmd->add_option("--other", a->others, "Blender's multilayer EXR (repeat for several)")
        ->required();
    cmd->add_option("--resolution", a->resolutions,
                    "The metaball's render_resolution for each --other (or once for all)");
    cmd->add_option("--label", a->labels,
                    "The renderer's name for each --other (default: file stem)");
    cmd->add_option("--vertices", a->vertices, "Vertices of Blender's polygonisation, per --other");
    cmd->add_option("--json", a->json, "Write every number and every disputed pixel as JSON");
    cmd->add_option("--markdown", a->markdown, "Write the table (one row per --other)");
    cmd->add_option("--svg", a->svg, "Write the plot against render_resolution");
    cmd->add_option("--threads", a->threads, "Threads for the re-traces (0: all cores)");
    cmd->callback([&run, a]() { run = [a]() { return RunCompareBlender(*a); }; });
}

}  // namespace zs::cli
