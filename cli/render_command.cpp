// zeroset render [SCENE] [-o OUT] [--width W --height H --aa N --threads N --solver NAME
//                 --aov depth,normal,mask --max-depth N --quiet --frames A..B --fps F
//                 --transparent --region X0,Y0,X1,Y1 (--crop) | --tile I/N
//                 --progress auto|bar|lines|none
//                 --exr-layout plain|blender --view-layer NAME --limit NAME=VALUE
//                 --only-frame F | --slurm [--tiles N] [Slurm options]]
// zeroset stitch -o OUT TILE...
#include <unistd.h>

#include <cctype>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <string_view>

#include "cli/commands.h"
#include "core/model/animate.h"
#include "core/render/render.h"
#include "core/render/render_job.h"
#include "core/render/stitch.h"
#include "core/solvers/root_solver.h"
#include "importers/native/native_importer.h"
#include "importers/scene_file.h"
#include "showcase.h"

namespace zs::cli {

SceneDesc LoadSceneOrShowcase(const std::string &path) {
    if (path.empty()) return ParseNativeScene(kShowcaseYaml, "<builtin showcase>");
    return LoadSceneFile(path).scene;
}

Limits SceneInput::Bounds() const {
    Limits l;
    for (const std::string &a : limits) SetLimit(l, a);  // each was checked when parsed
    return l;
}

void AddSceneInputOptions(CLI::App *cmd, SceneInput &in) {
    cmd->add_option("--limit", in.limits,
                    "NAME=VALUE: change a bound on the work (image_side, image_pixels, objects, "
                    "csg_depth, expr_nodes, iso_depth, iso_pieces, mesh_triangles, "
                    "blob_components, sdl_tokens, sdl_loop, sdl_macro_depth, sdl_include_depth, "
                    "sdl_nesting; docs/limits.md); may be repeated")
        ->check(CLI::Validator(
            [](std::string &v) {
                Limits scratch;
                return SetLimit(scratch, v);
            },
            "NAME=VALUE"));
    cmd->add_option("scene", in.path,
                    "Scene file: .yaml or .json (native), or .pov (POV-Ray 3.7); default: the "
                    "built-in showcase");
    cmd->add_option("-L,--include-path", in.includePaths,
                    ".pov: a folder searched for #include files after the scene's own (POV-Ray's "
                    "+L); may be repeated");
    cmd->add_flag("--skip-unsupported", in.skipUnsupported,
                  ".pov: leave out objects zeroset does not model (mesh, text, lathe, ...) with a "
                  "warning each, instead of failing");
    cmd->add_option("--clock", in.clock, ".pov: the value of clock (POV-Ray's +K)")
        ->capture_default_str();
    cmd->add_option("--frame", in.frame, ".pov: the value of frame_number")->capture_default_str();
}

SceneDesc LoadSceneOrShowcase(const SceneInput &in, int width, int height, double clock, bool quiet,
                              PovImportResult *report, int frame, const FrameRange *frames) {
    if (in.path.empty()) return ParseNativeScene(kShowcaseYaml, "<builtin showcase>", in.Bounds());
    PovImportOptions po;
    po.width = width > 0 ? width : po.width;
    po.height = height > 0 ? height : po.height;
    po.clock = clock;
    po.frameNumber = frames ? frame : in.frame;
    if (frames) {
        po.initialFrame = frames->first;
        po.finalFrame = frames->last;
        po.initialClock = frames->first / frames->fps;
        po.finalClock = frames->last / frames->fps;
    }
    po.includePaths = in.includePaths;
    po.skipUnsupported = in.skipUnsupported;
    LoadedScene loaded = LoadSceneFile(in.path, po, in.Bounds());
    if (loaded.pov && !quiet) {
        for (const std::string &w : loaded.report.warnings) std::fprintf(stderr, "%s\n", w.c_str());
        for (const std::string &a : loaded.report.approximations)
            std::fprintf(stderr, "%s: warning: appearance approximated: %s\n",
                         a.substr(0, a.find(": ")).c_str(), a.substr(a.find(": ") + 2).c_str());
    }
    if (report) *report = std::move(loaded.report);
    return std::move(loaded.scene);
}

void PovAntialiasArgs::ApplyTo(AdaptiveAntialias &aa) const {
    if (!Given()) return;
    aa.method = method != 0 ? method : std::max(aa.method, 1);
    if (threshold >= 0) aa.threshold = threshold;
    if (depth != 0) aa.depth = depth;
    if (jitter >= 0) aa.jitter = jitter;
    if (gamma >= 0) aa.gamma = gamma;
}

void AddPovAntialiasOptions(CLI::App *cmd, PovAntialiasArgs &aa) {
    const char *group = "POV-Ray antialiasing";
    cmd->add_option("--aa-threshold", aa.threshold,
                    "POV-Ray's +A: supersample where neighbours' colours differ by this "
                    "(summed over r, g, b; default 0.3)")
        ->check(CLI::Range(0.0, 1.0))
        ->group(group);
    cmd->add_option("--aa-method", aa.method,
                    "POV-Ray's +AM: 1 non-adaptive (a grid per pixel), 2 adaptive (subdivision)")
        ->check(CLI::Range(1, 2))
        ->group(group);
    cmd->add_option("--aa-depth", aa.depth,
                    "POV-Ray's +R: method 1's grid side, method 2's levels (1..9, default 3)")
        ->check(CLI::Range(1, 9))
        ->group(group);
    cmd->add_option("--aa-jitter", aa.jitter,
                    "POV-Ray's +J: jitter amount 0..1 (zeroset's own deterministic offsets; "
                    "default 0, POV-Ray's -J)")
        ->check(CLI::Range(0.0, 1.0))
        ->group(group);
    cmd->add_option("--aa-gamma", aa.gamma,
                    "POV-Ray's Antialias_Gamma: colours compared as value^(1/gamma) (default 2.5)")
        ->check(CLI::Range(0.01, 10.0))
        ->group(group);
}

namespace {

struct RenderArgs {
    SceneInput in;
    std::string output = "zeroset.png", solver, aovs;
    int width = 0, height = 0, aa = 0, threads = 0, maxDepth = 0, bits = 8;
    PovAntialiasArgs povAa;
    double depthMax = 0;
    double accuracy = -1;  // < 0: the scene's
    bool quiet = false, transparent = false;
    std::string region, crop;       // "X0,Y0,X1,Y1"; --crop is --region's old name
    std::string tile;               // "I/N"
    std::string progress = "auto";  // auto: the bar on a terminal unless --quiet
    std::string exrLayout = "plain", viewLayer = "ViewLayer";
    std::string frames;  // "A..B": render frames A to B at time frame / fps
    double fps = 24;
    int onlyFrame = -1;        // with frames: only this one (what a Slurm array task renders)
    int tiles = 0;             // --slurm: split the frame into this many tiles, stitched after
    bool missingOnly = false;  // --slurm: only the frames or tiles whose file does not exist
    SlurmArgs slurm;
};

// --frames A..B; false (with the message printed) if it is not that.
bool ParseFrames(const std::string &frames, int *first, int *last) {
    char tail = 0;
    if (std::sscanf(frames.c_str(), "%d..%d%c", first, last, &tail) == 2 && *first >= 0 &&
        *last >= *first)
        return true;
    std::fprintf(stderr, "zeroset: error: --frames expects A..B with 0 <= A <= B, got '%s'\n",
                 frames.c_str());
    return false;
}

// "out.png", 3 -> "out.tile3.png"
std::string TilePath(const std::string &out, const std::string &index) {
    std::filesystem::path p(out);
    return (p.parent_path() / (p.stem().string() + ".tile" + index + p.extension().string()))
        .string();
}

// --slurm: the frames (or the tiles of one frame) as an sbatch array, each task this same render
// command for one frame (--only-frame) or one tile (--tile I/N), then a step that checks every
// frame is there (afterany) or stitches the tiles (afterok).
int SubmitRender(const RenderArgs &a) {
    if (!a.frames.empty() && a.tiles > 0) {
        std::fprintf(stderr,
                     "zeroset: error: give --frames or --tiles with --slurm, not both (tiled "
                     "animations are not supported yet)\n");
        return 1;
    }
    if (a.onlyFrame >= 0 || !a.tile.empty() || !a.region.empty() || !a.crop.empty()) {
        std::fprintf(stderr,
                     "zeroset: error: --slurm splits the work itself: leave out "
                     "--only-frame, --tile, --region and --crop\n");
        return 1;
    }
    if (a.tiles > 0 && (!a.aovs.empty() || a.exrLayout == "blender")) {
        std::fprintf(stderr,
                     "zeroset: error: --tiles: stitch assembles the beauty image only, so "
                     "--aov and --exr-layout blender cannot be tiled yet\n");
        return 1;
    }
    if (std::string err = CheckOutputPath(a.output, a.in.path); !err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 1;
    }
    std::error_code ec;
    const std::string exe = SelfExecutable();
    const std::filesystem::path out = std::filesystem::absolute(a.output, ec);
    SlurmJobSpec spec;
    spec.name = out.stem().string();
    spec.scriptDir = (out.parent_path() / (out.stem().string() + ".slurm")).string();
    spec.workDir = std::filesystem::current_path(ec).string();
    spec.shared = {exe, out.parent_path().string()};
    if (!a.in.path.empty())
        spec.shared.push_back(std::filesystem::absolute(a.in.path, ec).string());
    std::string base = ShellQuote(exe) + " render";
    auto words = [](const std::vector<std::string> &v) { return " " + ShellWords(v); };
    SlurmOptions o = a.slurm.options;
    o.cpusPerTask = a.threads > 0 ? a.threads : 1;
    size_t count = 1;
    std::string afterWhat;
    if (!a.frames.empty()) {
        int first = 0, last = 0;
        if (!ParseFrames(a.frames, &first, &last)) return 1;
        for (int f = first; f <= last; ++f)
            if (!a.missingOnly || !std::filesystem::exists(FramePath(out.string(), f), ec))
                spec.indices.push_back(f - first);
        count = spec.indices.size();
        if (count == 0) {
            std::printf("every frame of %s already exists: nothing to submit\n", a.frames.c_str());
            return 0;
        }
        spec.taskCommand = base + words(ArgumentsWithout("render", {"--tiles"})) +
                           " --only-frame \"$((" + std::to_string(first) + " + TASK))\"";
        // The step after: every frame's file is there, or it says which are not.
        std::string files;
        for (int f = first; f <= last; ++f) files += " " + ShellQuote(FramePath(out.string(), f));
        spec.afterName = "check";
        spec.afterCommand =
            "bash -c 'missing=0; for f in \"$@\"; do [ -s \"$f\" ] || { echo "
            "\"zeroset: frame missing: $f\" >&2; missing=1; }; done; exit "
            "$missing' check" +
            files;
        afterWhat = "checks every frame, after any";
    } else if (a.tiles > 0) {
        if (a.tiles > 100000) {
            std::fprintf(stderr, "zeroset: error: --tiles expects 1 to 100000, got %d\n", a.tiles);
            return 1;
        }
        if (a.missingOnly && std::filesystem::exists(out, ec)) {
            std::printf("%s already exists: nothing to submit\n", a.output.c_str());
            return 0;
        }
        for (int i = 0; i < a.tiles; ++i)
            if (!a.missingOnly ||
                !std::filesystem::exists(TilePath(out.string(), std::to_string(i)), ec))
                spec.indices.push_back(i);
        count = spec.indices.size();
        const std::string n = std::to_string(a.tiles);
        const std::string marker = "@TILE@";
        const std::string pattern = TilePath(out.string(), marker);
        const size_t at = pattern.find(marker);
        spec.taskCommand = base + words(ArgumentsWithout("render", {"--tiles", "-o", "--output"})) +
                           " --tile \"$TASK\"/" + n + " -o " + ShellQuote(pattern.substr(0, at)) +
                           "\"$TASK\"" + ShellQuote(pattern.substr(at + marker.size()));
        std::string tiles;
        for (int i = 0; i < a.tiles; ++i)
            tiles += " " + ShellQuote(TilePath(out.string(), std::to_string(i)));
        spec.afterName = "stitch";
        spec.afterOk = true;
        spec.afterCommand = "bash -c '\"$@\" && rm -f \"${@:5}\"' stitch " + ShellQuote(exe) +
                            " stitch -o " + ShellQuote(out.string()) + tiles;
        afterWhat = "stitches the tiles, after all succeed";
    } else {
        spec.indices = {0};
        spec.taskCommand = base + words(ArgumentsWithout("render", {"--tiles"}));
    }
    SlurmSubmission sub = SubmitToSlurm(spec, o);
    return ReportSubmission(sub, o, count, afterWhat);
}

void PrintStats(const RenderResult &r, const std::string &solver) {
    const Stats &s = r.stats;
    std::fprintf(stderr, "zeroset: %dx%d in %.3f s on %d thread%s\n", r.beauty.width,
                 r.beauty.height, r.seconds, r.threads, r.threads == 1 ? "" : "s");
    std::fprintf(stderr, "  rays: %llu camera, %llu shadow, %llu reflection; %llu hits\n",
                 (unsigned long long)s.cameraRays, (unsigned long long)s.shadowRays,
                 (unsigned long long)s.reflectionRays, (unsigned long long)s.hits);
    if (s.transmittedRays > 0)
        std::fprintf(stderr, "  rays: %llu refracted\n", (unsigned long long)s.transmittedRays);
    std::vector<std::string_view> names = RootSolverNames();
    for (size_t i = 0; i < names.size() && i < size_t(kMaxSolvers); ++i) {
        if (s.solverCalls[i] == 0) continue;
        std::fprintf(stderr, "  solver %-18.*s %llu calls, %llu iterations\n", int(names[i].size()),
                     names[i].data(), (unsigned long long)s.solverCalls[i],
                     (unsigned long long)s.solverIterations[i]);
    }
    std::fprintf(stderr, "  NaN misses: %llu; default solver: %s\n",
                 (unsigned long long)s.nanMisses, solver.c_str());
}

int RunRenderOne(const RenderArgs &a, SceneDesc scene);

int RunRender(RenderArgs a) {
    if (std::string flag = a.slurm.Conflict(); !flag.empty()) {
        std::fprintf(stderr, "zeroset: error: %s goes with --slurm\n", flag.c_str());
        return 1;
    }
    if (a.missingOnly && !a.slurm.slurm) {
        std::fprintf(stderr, "zeroset: error: --missing-only goes with --slurm\n");
        return 1;
    }
    if (a.tiles > 0 && !a.slurm.slurm) {
        std::fprintf(stderr,
                     "zeroset: error: --tiles goes with --slurm (here, render --tile I/N "
                     "renders one tile)\n");
        return 1;
    }
    if (a.onlyFrame >= 0 && a.frames.empty()) {
        std::fprintf(stderr, "zeroset: error: --only-frame goes with --frames A..B\n");
        return 1;
    }
    if (a.slurm.slurm) return SubmitRender(a);
    // One window option at most, checked before the scene is loaded.
    if (!a.region.empty() && !a.crop.empty()) {
        std::fprintf(stderr,
                     "zeroset: error: --crop is the old name of --region: give one of them, "
                     "not both\n");
        return 1;
    }
    if (a.region.empty()) a.region = a.crop;
    if (!a.tile.empty() && !a.region.empty()) {
        std::fprintf(stderr,
                     "zeroset: error: --tile cannot be combined with --region or --crop (a "
                     "tile is a window of its own)\n");
        return 1;
    }
    // A .pov scene is parsed at the output size (image_width, image_height) and, per frame,
    // at its clock, as POV-Ray parses it again for every frame.
    const bool pov = IsPovScene(a.in.path);
    auto load = [&](double clock, int frame, const FrameRange *frames) {
        return LoadSceneOrShowcase(a.in, a.width > 0 ? a.width : 320, a.height > 0 ? a.height : 240,
                                   clock, a.quiet, nullptr, frame, frames);
    };
    if (a.frames.empty())
        return RunRenderOne(
            a, pov ? load(a.in.clock, 0, nullptr) : SceneAtTime(load(0, 0, nullptr), 0));
    SceneDesc scene = pov ? SceneDesc{} : load(0, 0, nullptr);
    int first = 0, last = 0;
    if (!ParseFrames(a.frames, &first, &last)) return 1;
    if (a.onlyFrame >= 0 && (a.onlyFrame < first || a.onlyFrame > last)) {
        std::fprintf(stderr, "zeroset: error: --only-frame %d is not in --frames %s\n", a.onlyFrame,
                     a.frames.c_str());
        return 1;
    }
    for (int f = first; f <= last; ++f) {
        if (a.onlyFrame >= 0 && f != a.onlyFrame) continue;
        RenderArgs one = a;
        one.output = FramePath(a.output, f);
        // Frame f shows time f / fps, POV-Ray's clock with +KFI<A> +KFF<B> +KI<A/fps> +KF<B/fps>.
        double time = f / a.fps;
        FrameRange range{first, last, a.fps};
        if (int rc = RunRenderOne(one, pov ? load(time, f, &range) : SceneAtTime(scene, time));
            rc != 0)
            return rc;
    }
    return 0;
}

int RunRenderOne(const RenderArgs &a, SceneDesc scene) {
    RenderSettings &set = scene.settings;
    if (a.width > 0) set.width = a.width;
    if (a.height > 0) set.height = a.height;
    if (a.aa > 0) set.antialias = a.aa;
    if (a.aa > 0 && a.povAa.Given()) {
        std::fprintf(stderr,
                     "zeroset: error: --aa (a grid) and POV-Ray's antialiasing "
                     "(--aa-threshold, --aa-method, ...) exclude each other\n");
        return 1;
    }
    if (a.aa > 0) set.adaptive.method = 0;
    a.povAa.ApplyTo(set.adaptive);
    if (a.maxDepth > 0) set.maxDepth = a.maxDepth;
    if (!a.solver.empty()) {
        if (!FindRootSolver(a.solver)) {
            std::ostringstream names;
            for (auto n : RootSolverNames()) names << " " << n;
            std::fprintf(stderr, "zeroset: error: unknown solver '%s' (expected one of:%s)\n",
                         a.solver.c_str(), names.str().c_str());
            return 1;
        }
        set.solver = a.solver;
    }
    if (a.accuracy >= 0) set.accuracy = a.accuracy;
    if (std::string err = CheckImageSize(set.width, set.height, scene.limits); !err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 1;
    }
    bool wantDepth = false, wantNormal = false, wantMask = false;
    std::stringstream aovList(a.aovs);
    for (std::string item; std::getline(aovList, item, ',');) {
        if (item == "depth")
            wantDepth = true;
        else if (item == "normal")
            wantNormal = true;
        else if (item == "mask")
            wantMask = true;
        else if (!item.empty()) {
            std::fprintf(stderr,
                         "zeroset: error: unknown output '%s' (expected depth, normal or mask)\n",
                         item.c_str());
            return 1;
        }
    }

    // --region (or its old name --crop) and --tile pick a window of the full image; its image
    // records where it belongs, for stitch.
    std::optional<PixelWindow> crop;
    const char *regionFlag = a.crop.empty() ? "--region" : "--crop";
    if (!a.region.empty()) {
        PixelWindow c;
        char tail = 0;
        if (std::sscanf(a.region.c_str(), "%d,%d,%d,%d%c", &c.x0, &c.y0, &c.x1, &c.y1, &tail) !=
            4) {
            std::fprintf(stderr,
                         "zeroset: error: %s expects X0,Y0,X1,Y1 (four integers), got '%s'\n",
                         regionFlag, a.region.c_str());
            return 1;
        }
        if (std::string err = ValidateCrop(c, set.width, set.height); !err.empty()) {
            std::fprintf(stderr, "zeroset: error: %s: %s\n", regionFlag, err.c_str());
            return 1;
        }
        crop = c;
    }
    if (!a.tile.empty()) {
        // Two plain decimal numbers: from_chars takes no sign, space or '+' and reports overflow.
        auto number = [](std::string_view text, int *value) {
            const char *end = text.data() + text.size();
            auto [ptr, ec] = std::from_chars(text.data(), end, *value);
            return !text.empty() && std::isdigit(static_cast<unsigned char>(text[0])) &&
                   ec == std::errc() && ptr == end;
        };
        const std::string_view tile = a.tile;
        const size_t slash = tile.find('/');
        int index = -1, count = 0;
        if (slash == std::string_view::npos || !number(tile.substr(0, slash), &index) ||
            !number(tile.substr(slash + 1), &count) || count < 1 || index >= count ||
            count > set.height) {
            std::fprintf(stderr,
                         "zeroset: error: --tile expects I/N with 0 <= I < N <= height, got '%s'\n",
                         a.tile.c_str());
            return 1;
        }
        crop = TileWindow(index, count, set.width, set.height);
    }

    RenderJob job;
    job.output = a.output;
    job.depth = wantDepth;
    job.normal = wantNormal;
    job.mask = wantMask;
    job.bits = a.bits;
    if (a.depthMax > 0) job.depthMax = a.depthMax;
    job.transparent = a.transparent;
    job.blenderExr = a.exrLayout == "blender";
    job.viewLayer = a.viewLayer;
    job.window = crop;
    job.threads = a.threads;
    job.progress = a.progress == "lines" ? ProgressStyle::Lines
                   : a.progress == "bar" || (a.progress == "auto" && !a.quiet)
                       ? ProgressStyle::Bar
                       : ProgressStyle::None;
    job.inputPath = a.in.path;
    // Every file this render writes is checked before the work starts.
    if (std::string err = CheckRenderJob(job); !err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 1;
    }
    RenderResult result;
    std::string err = RenderToFiles(scene, job, &result);
    // Printed even with --quiet: the image may lack what the limit cut off.
    for (const std::string &w : result.warnings)
        std::fprintf(stderr, "%s: %s\n", a.in.path.empty() ? "zeroset" : a.in.path.c_str(),
                     w.c_str());
    if (!err.empty()) {
        std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
        return 1;
    }
    if (!a.quiet) PrintStats(result, set.solver);
    return 0;
}

}  // namespace

void AddRenderCommand(CLI::App &app, std::function<int()> &run) {
    auto args = std::make_shared<RenderArgs>();
    CLI::App *cmd =
        app.add_subcommand("render", "Render a scene (the built-in showcase without one)");
    AddSceneInputOptions(cmd, args->in);
    cmd->add_option("-o,--output", args->output,
                    "Output image: .png (8-bit sRGB), .tif, .exr (linear half float)")
        ->capture_default_str();
    cmd->add_option("--exr-layout", args->exrLayout,
                    "plain: OUT.exr holds the beauty image; blender: one multilayer EXR as "
                    "Blender loads it (<view layer>.Combined.RGBA, .Depth.Z, .Normal.XYZ, float)")
        ->check(CLI::IsMember({"plain", "blender"}))
        ->capture_default_str();
    cmd->add_option("--view-layer", args->viewLayer,
                    "The view layer name in a --exr-layout blender file")
        ->capture_default_str();
    cmd->add_flag("--transparent", args->transparent,
                  "Transparent film: the background contributes nothing and alpha is the covered "
                  "fraction (PNG/TIFF: straight alpha; EXR: premultiplied)");
    cmd->add_option("--region", args->region,
                    "Render only the window X0,Y0,X1,Y1 of the full image (pixels, y down from the "
                    "top, X1 and Y1 exclusive); the output has the window's size, and a .png/.exr "
                    "records the window for stitch");
    cmd->add_option("--crop", args->crop, "The old name of --region");
    cmd->add_option(
        "--tile", args->tile,
        "Render only tile I of N (0-based): N bands of whole rows of the full image, "
        "the first height % N one row taller; written like a --region, for stitch (which "
        "assembles the beauty images only, not the --aov outputs yet)");
    cmd->add_option("--progress", args->progress,
                    "auto: a bar on a terminal unless --quiet; bar; lines: 'progress DONE TOTAL' "
                    "(tiles) on stderr, one flushed line per tile, even with --quiet; none")
        ->check(CLI::IsMember({"auto", "bar", "lines", "none"}))
        ->capture_default_str();
    cmd->add_option("--width", args->width, "Image width (default: the scene's, else 320)");
    cmd->add_option("--height", args->height, "Image height (default: the scene's, else 240)");
    cmd->add_option("--aa", args->aa, "Supersampling: N x N samples per pixel")
        ->check(CLI::Range(1, 16));
    AddPovAntialiasOptions(cmd, args->povAa);
    cmd->add_option("--threads", args->threads, "Worker threads (0: all cores)")
        ->check(CLI::Range(0, 1024));
    cmd->add_option("--solver", args->solver,
                    "Root solver for objects that name none (auto, closed-form, laguerre, sturm, "
                    "newton-bisection)");
    cmd->add_option("--accuracy", args->accuracy,
                    "Target error of every hit distance, scene units, for objects that set none "
                    "(0: full double precision, the default); trades accuracy for speed")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--max-depth", args->maxDepth, "Reflection depth limit (max_trace_level)")
        ->check(CLI::Range(1, 64));
    cmd->add_option("--aov", args->aovs,
                    "Geometry outputs, comma-separated: depth,normal,mask (written beside OUT as "
                    "OUT.depth.png, ...)");
    cmd->add_option("--depth-max", args->depthMax,
                    "Distance that maps to white in a depth PNG (default 100)");
    cmd->add_option("--bits", args->bits, "Bits per channel of PNG/TIFF output (8 or 16)")
        ->check(CLI::IsMember({8, 16}))
        ->capture_default_str();
    cmd->add_flag("-q,--quiet", args->quiet, "No progress bar and no statistics");
    cmd->add_option("--frames", args->frames,
                    "Render frames A..B of an animated scene as OUT.0000.png, ... (frame f at "
                    "time f / fps seconds)");
    cmd->add_option("--fps", args->fps, "Frames per second for --frames")
        ->capture_default_str()
        ->check(CLI::Range(1e-3, 1e6));
    cmd->add_option("--only-frame", args->onlyFrame,
                    "With --frames A..B: render only frame F, as part of the animation (what each "
                    "array task of render --frames --slurm runs)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--tiles", args->tiles,
                    "With --slurm: render the frame as N tiles, one array task each "
                    "(OUT.tileI.EXT), and stitch them into OUT in a step after them all")
        ->check(CLI::Range(1, 100000));
    cmd->add_flag("--missing-only", args->missingOnly,
                  "With --slurm: submit only the frames (or tiles) whose file does not exist yet, "
                  "as a campaign resubmits only its missing tasks");
    AddSlurmOptions(cmd, args->slurm);
    cmd->callback([&run, args]() { run = [args]() { return RunRender(*args); }; });
}

void AddStitchCommand(CLI::App &app, std::function<int()> &run) {
    struct StitchArgs {
        std::string output;
        std::vector<std::string> tiles;
    };
    auto args = std::make_shared<StitchArgs>();
    CLI::App *cmd = app.add_subcommand(
        "stitch",
        "Assemble the images of render --tile or --region into the full image, pixel for pixel "
        "what a whole render writes. Only the beauty images: --aov outputs are not stitched yet");
    cmd->add_option("-o,--output", args->output,
                    "The full image, in the tiles' format (.png or .exr, as they are)")
        ->required();
    cmd->add_option("tiles", args->tiles,
                    "The tiles, any order: .png/.exr files written by render --tile or --region, "
                    "which must cover the full image exactly once")
        ->required();
    cmd->callback([&run, args]() {
        run = [args]() {
            if (std::string err = StitchTiles(args->tiles, args->output); !err.empty()) {
                std::fprintf(stderr, "zeroset: error: %s\n", err.c_str());
                return 1;
            }
            return 0;
        };
    });
}

}  // namespace zs::cli
