#include "validate/campaign.h"

#include <glob.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/format.h"
#include "core/model/animate.h"
#include "core/render/interrupt.h"
#include "core/render/render_job.h"
#include "core/solvers/root_solver.h"
#include "importers/native/yaml_reader.h"
#include "importers/scene_file.h"
#include "system/atomic_file.h"
#include "validate/bench.h"

namespace zs {

namespace fs = std::filesystem;

const char *TaskKindName(TaskKind kind) {
    switch (kind) {
        case TaskKind::Render:
            return "render";
        case TaskKind::Compare:
            return "compare";
        case TaskKind::Bench:
            return "bench";
    }
    return "?";
}

namespace {

// At most this many tasks: a campaign file is small, its cross products need not be.
constexpr size_t kMaxTasks = 100000;

// ---- reading the campaign file ---------------------------------------------------------------

bool HasGlobChars(const std::string &s) { return s.find_first_of("*?[") != std::string::npos; }

std::string FileSafe(std::string s) {
    for (char &c : s)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.' && c != '_')
            c = '_';
    return s;
}

std::string SizeText(int w, int h) {
    return w > 0 ? std::to_string(w) + "x" + std::to_string(h) : "scene-size";
}

// ---- the result file ---------------------------------------------------------------------------

std::string JsonNumber(double v) { return std::isfinite(v) ? FormatDouble(v) : "null"; }

std::string ResultJson(const CampaignTask &t, const TaskResult &r) {
    std::ostringstream o;
    o << "{\n  \"index\": " << t.index << ",\n  \"id\": " << JsonString(t.id)
      << ",\n  \"kind\": " << JsonString(TaskKindName(t.kind))
      << ",\n  \"scene\": " << JsonString(t.sceneName) << ",\n  \"frame\": " << t.frame
      << ",\n  \"width\": " << t.width << ",\n  \"height\": " << t.height
      << ",\n  \"solver\": " << JsonString(t.solver) << ",\n  \"status\": " << JsonString(r.status)
      << ",\n  \"message\": " << JsonString(r.message) << ",\n  \"node\": " << JsonString(r.node)
      << ",\n  \"slurm_job\": " << JsonString(r.slurmJob)
      << ",\n  \"started\": " << JsonString(r.started)
      << ",\n  \"seconds\": " << JsonNumber(r.seconds)
      << ",\n  \"zeroset_seconds\": " << JsonNumber(r.zerosetSeconds)
      << ",\n  \"povray_seconds\": " << JsonNumber(r.povraySeconds)
      << ",\n  \"image\": " << JsonString(r.image) << ",\n  \"report\": " << JsonString(r.report)
      << ",\n  \"detail\": " << JsonString(r.detail) << ",\n  \"checks\": [";
    for (size_t i = 0; i < r.checks.size(); ++i) {
        const ImageCheck &c = r.checks[i];
        o << (i ? "," : "") << "\n    {\"name\": " << JsonString(c.name)
          << ", \"pass\": " << (c.pass ? "true" : "false")
          << ", \"counted\": " << (c.counted ? "true" : "false")
          << ", \"compared\": " << c.pixelsCompared << ", \"over\": " << c.pixelsOver
          << ", \"worst\": " << JsonNumber(c.worst)
          << ", \"povray_wrong\": " << c.arbitration.povrayWrong
          << ", \"zeroset_wrong\": " << c.arbitration.zerosetWrong
          << ", \"within_tolerance\": " << c.arbitration.withinTolerance
          << ", \"readings_differ\": " << c.arbitration.readingDiffers
          << ", \"inside_overruled\": " << c.arbitration.insideOverruled
          << ", \"unsettled\": " << c.arbitration.unsettled
          << ", \"detail\": " << JsonString(c.detail) << ", \"disputed\": [";
        for (size_t k = 0; k < c.disputed.size(); ++k) {
            const DisputedPixel &d = c.disputed[k];
            o << (k ? ", " : "") << "{\"x\": " << d.x << ", \"y\": " << d.y
              << ", \"verdict\": " << JsonString(d.verdict)
              << ", \"evidence\": " << JsonString(d.evidence)
              << ", \"zeroset_t\": " << JsonNumber(d.zerosetDepth)
              << ", \"povray_t\": " << JsonNumber(d.povrayDepth)
              << ", \"reference_t\": " << JsonNumber(d.referenceDepth)
              << ", \"difference\": " << JsonNumber(d.difference) << "}";
        }
        o << "]}";
    }
    o << "\n  ]\n}\n";
    return o.str();
}

std::string UtcNow() {
    std::time_t now = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&now, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

std::string HostName() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return "?";
    return buf;
}

std::string SlurmJobName() {
    const char *array = std::getenv("SLURM_ARRAY_JOB_ID"),
               *task = std::getenv("SLURM_ARRAY_TASK_ID");
    if (array && task) return std::string(array) + "_" + task;
    const char *job = std::getenv("SLURM_JOB_ID");
    return job ? job : "";
}

// A number of a result file: null (how a non-finite value is written) reads as NaN, anything
// unreadable as `unreadable`.
double ReadNumber(const YAML::Node &n, double unreadable) {
    if (!n.IsDefined() || n.IsNull()) return std::numeric_limits<double>::quiet_NaN();
    try {
        return n.as<double>();
    } catch (const YAML::Exception &) {
        return unreadable;
    }
}

// ---- running a task -------------------------------------------------------------------------

// A .pov scene is parsed at the image size (image_width, image_height): the task's, else
// `defaultW` x `defaultH`, the size the task renders at.
SceneDesc LoadTaskScene(const CampaignTask &t, PovImportResult *report, int defaultW,
                        int defaultH) {
    PovImportOptions po;
    po.width = t.width > 0 ? t.width : defaultW;
    po.height = t.width > 0 ? t.height : defaultH;
    po.includePaths = t.includePaths;
    po.skipUnsupported = t.skipUnsupported;
    const double time = t.frame >= 0 ? t.frame / t.fps : 0;
    if (t.frame >= 0) {
        po.clock = time;
        po.frameNumber = t.frame;
        po.initialFrame = t.firstFrame;
        po.finalFrame = t.lastFrame;
        po.initialClock = t.firstFrame / t.fps;
        po.finalClock = t.lastFrame / t.fps;
    }
    LoadedScene loaded = LoadSceneFile(t.scene, po);
    if (report) *report = loaded.report;
    // A native scene is animated by time; a .pov one was parsed at its clock.
    return loaded.pov ? std::move(loaded.scene) : SceneAtTime(loaded.scene, time);
}

void ApplyTaskSettings(const CampaignTask &t, SceneDesc &scene) {
    RenderSettings &set = scene.settings;
    if (t.width > 0) set.width = t.width, set.height = t.height;
    if (t.antialias > 0) set.antialias = t.antialias;
    if (!t.solver.empty()) set.solver = t.solver;
}

void RunRenderTask(const Campaign &c, const CampaignTask &t, TaskResult &r) {
    SceneDesc scene = LoadTaskScene(t, nullptr, 320, 240);
    ApplyTaskSettings(t, scene);
    if (std::string err = CheckImageSize(scene.settings.width, scene.settings.height, scene.limits);
        !err.empty())
        throw std::runtime_error(err);
    RenderJob job;
    job.output = (fs::path(TaskFolder(c, t)) / "zeroset.png").string();
    job.threads = t.threads;
    job.inputPath = t.scene;
    RenderResult result;
    if (std::string err = RenderToFiles(scene, job, &result); !err.empty())
        throw std::runtime_error(err);
    r.status = "pass";
    r.zerosetSeconds = result.seconds;
    r.image = fs::relative(job.output, c.output).string();
    char line[160];
    std::snprintf(line, sizeof line, "%dx%d, %llu camera rays, %llu hits", result.beauty.width,
                  result.beauty.height, (unsigned long long)result.stats.cameraRays,
                  (unsigned long long)result.stats.hits);
    r.detail = line;
    for (const std::string &w : result.warnings) r.detail += "; " + w;
}

void RunCompareTask(const Campaign &c, const CampaignTask &t, TaskResult &r) {
    PovImportResult report;
    SceneDesc scene = LoadTaskScene(t, &report, 160, 120);
    CompareOptions o;
    o.width = t.width > 0 ? t.width : 160;
    o.height = t.width > 0 ? t.height : 120;
    o.threads = t.threads;
    o.solver = t.solver;
    o.reportDir = TaskFolder(c, t);
    o.thresholds = c.thresholds;
    if (IsPovScene(t.scene))
        UseOriginal(o, t.scene, t.includePaths, t.frame >= 0 ? t.frame / t.fps : 0, report);
    if (std::string err = CheckImageSize(o.width, o.height, scene.limits); !err.empty())
        throw std::runtime_error(err);
    CompareOutcome out = CompareWithPovray(scene, o);
    if (out.verdict == CompareVerdict::kError || out.verdict == CompareVerdict::kIncomplete)
        throw std::runtime_error(out.message);
    r.status = out.verdict == CompareVerdict::kPassed               ? "pass"
               : out.verdict == CompareVerdict::kPassedGeometryOnly ? "geometry-only"
                                                                    : "fail";
    r.zerosetSeconds = out.nativeSeconds;
    r.povraySeconds = out.povTraceSeconds;
    r.checks = out.checks;
    r.image = fs::relative(fs::path(o.reportDir) / "zeroset.beauty.png", c.output).string();
    r.report = fs::relative(out.reportPath, c.output).string();
    for (const ImageCheck &k : out.checks)
        if (!k.pass)
            r.message += (r.message.empty() ? "" : "; ") + k.name + " over its threshold" +
                         (k.counted ? "" : " (not counted)");
}

void RunBenchTask(const Campaign &c, const CampaignTask &t, TaskResult &r) {
    bench::RenderBenchOptions o;
    o.scenes = {t.scene};
    o.width = t.width;
    o.height = t.height;
    o.threads = t.threads;
    o.outDir = TaskFolder(c, t);
    std::vector<bench::RenderRow> rows = bench::RunRenderBench(o);
    r.status = "pass";
    r.detail = bench::RenderCsv(rows);
    for (const bench::RenderRow &row : rows) {
        if (row.renderer == "auto") r.zerosetSeconds = row.seconds;
        if (row.renderer == "povray") r.povraySeconds = row.seconds;
        if (!row.note.empty() && row.seconds < 0)
            r.message += (r.message.empty() ? "" : "; ") + row.renderer + ": " + row.note;
    }
    if (rows.empty()) throw std::runtime_error("the bench produced no rows");
}

}  // namespace

// ---- LoadCampaign ------------------------------------------------------------------------------

namespace {

using SceneList = std::vector<std::pair<std::string, std::string>>;  // (absolute, as named)

void ReadThresholds(const YamlReader &rd, const YAML::Node &th, CompareThresholds *thresholds) {
    if (!th.IsMap()) rd.Fail(th, "expected a map of thresholds, got " + rd.Describe(th));
    rd.CheckKeys(th, "'thresholds'",
                 {"mask_fraction", "depth_tolerance", "normal_tolerance", "beauty_mean",
                  "beauty_pixel", "beauty_fraction"});
    CompareThresholds &t = *thresholds;
    auto set = [&](const char *key, double &v, double hi) {
        if (th[key]) v = rd.NumberIn(th[key], std::string("'") + key + "'", 0, hi);
    };
    set("mask_fraction", t.maskFraction, 1);
    set("depth_tolerance", t.depthRelative, 1e6);
    set("normal_tolerance", t.normalDegrees, 180);
    set("beauty_mean", t.beautyMean, 1);
    set("beauty_pixel", t.beautyPixel, 1);
    set("beauty_fraction", t.beautyFraction, 1);
}

// A group's kind, and the keys that do not apply to it.
TaskKind ReadKind(const YamlReader &rd, const YAML::Node &g) {
    if (!g["kind"]) rd.Fail(g, "a task group needs 'kind' (render, compare or bench)");
    const std::string kindText = rd.String(g["kind"], "render, compare or bench");
    TaskKind kind = TaskKind::Render;
    if (kindText == "compare")
        kind = TaskKind::Compare;
    else if (kindText == "bench")
        kind = TaskKind::Bench;
    else if (kindText != "render")
        rd.Fail(g["kind"], "unknown kind '" + kindText + "' (expected render, compare or bench)");
    auto notFor = [&](const char *key, const char *why) {
        if (g[key])
            rd.Fail(g[key], std::string("'") + key + "' does not apply to a " + kindText +
                                " task (" + why + ")");
    };
    if (kind == TaskKind::Bench) {
        notFor("solvers", "the bench times every solver");
        notFor("frames", "the bench renders a still");
        notFor("include_paths", "the bench reads native scenes");
        notFor("skip_unsupported", "the bench reads native scenes");
    }
    if (kind != TaskKind::Render) notFor("aa", "it compares one ray per pixel");

    return kind;
}

// Scenes: paths or globs relative to the campaign file, each glob sorted.
SceneList ReadScenes(const YamlReader &rd, const YAML::Node &g, const fs::path &base,
                     TaskKind kind) {
    std::error_code ec;
    if (!g["scenes"]) rd.Fail(g, "a task group needs 'scenes' (paths or globs)");
    SceneList scenes;
    for (const YAML::Node &s : rd.Items(g["scenes"], "a scene path or glob")) {
        const std::string pattern = s.Scalar();
        const fs::path full = (base / pattern).lexically_normal();
        std::vector<std::string> matches;
        if (HasGlobChars(pattern)) {
            glob_t gl{};
            if (glob(full.c_str(), 0, nullptr, &gl) == 0)
                for (size_t i = 0; i < gl.gl_pathc; ++i) matches.push_back(gl.gl_pathv[i]);
            globfree(&gl);
            if (matches.empty())
                rd.Fail(s, "the glob '" + pattern + "' matches no file (relative to '" +
                               base.string() + "')");
        } else {
            if (!fs::is_regular_file(full, ec))
                rd.Fail(s,
                        "scene '" + pattern + "' not found (relative to '" + base.string() + "')");
            matches.push_back(full.string());
        }
        for (const std::string &m : matches) {
            const std::string ext = fs::path(m).extension().string();
            const bool pov = IsPovScene(m);
            if (!pov && ext != ".yaml" && ext != ".yml" && ext != ".json")
                rd.Fail(s, "'" + m + "' is not a scene (expected .yaml, .yml, .json or .pov)");
            if (pov && kind == TaskKind::Bench)
                rd.Fail(s,
                        "the bench reads native scenes (.yaml, .json); '" + m + "' is POV-Ray SDL");
            // Named as the file wrote it: a relative pattern's matches relative to the file.
            scenes.emplace_back(m, fs::path(pattern).is_absolute()
                                       ? m
                                       : fs::path(m).lexically_relative(base).string());
        }
    }
    return scenes;
}

std::vector<std::pair<int, int>> ReadSizes(const YamlReader &rd, const YAML::Node &g) {
    std::vector<std::pair<int, int>> sizes = {{0, 0}};
    if (g["sizes"]) {
        sizes.clear();
        for (const YAML::Node &s : rd.Items(g["sizes"], "a size WxH")) {
            int w = 0, h = 0;
            char tail = 0;
            if (std::sscanf(s.Scalar().c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w < 1 || h < 1 ||
                w > 65536 || h > 65536)
                rd.Fail(s, "expected a size WxH (1 to 65536 each), got '" + s.Scalar() + "'");
            sizes.emplace_back(w, h);
        }
    }
    return sizes;
}

std::vector<std::string> ReadSolvers(const YamlReader &rd, const YAML::Node &g) {
    std::vector<std::string> solvers = {""};
    if (g["solvers"]) {
        solvers.clear();
        for (const YAML::Node &s : rd.Items(g["solvers"], "a solver name")) {
            if (!FindRootSolver(s.Scalar())) {
                std::string names;
                for (auto n : RootSolverNames()) names += " " + std::string(n);
                rd.Fail(s, "unknown solver '" + s.Scalar() + "' (expected one of:" + names + ")");
            }
            solvers.push_back(s.Scalar());
        }
    }
    return solvers;
}

// `frames: A..B` or one frame; -1: a still. Sets the prototype's first and last frame.
std::vector<int> ReadFrames(const YamlReader &rd, const YAML::Node &g, CampaignTask *proto) {
    std::vector<int> frames = {-1};
    if (g["frames"]) {
        const std::string f = rd.String(g["frames"], "frames A..B");
        int a = 0, b = 0;
        char tail = 0;
        int n = std::sscanf(f.c_str(), "%d..%d%c", &a, &b, &tail);
        if (n == 1 && f.find("..") == std::string::npos) b = a, n = 2;
        if (n != 2 || a < 0 || b < a || b - a >= int(kMaxTasks))
            rd.Fail(g["frames"],
                    "expected frames A..B with 0 <= A <= B (or one frame), got '" + f + "'");
        frames.clear();
        for (int k = a; k <= b; ++k) frames.push_back(k);
        proto->firstFrame = a;
        proto->lastFrame = b;
    }
    return frames;
}

// One task group: its settings and the cross product of its scenes, sizes, solvers and frames,
// appended to c.tasks with ids unique in `ids`.
void ReadTaskGroup(const YamlReader &rd, const YAML::Node &g, const fs::path &base, Campaign *c,
                   std::set<std::string> *ids) {
    if (!g.IsMap())
        rd.Fail(g, "expected a task group (a map with kind and scenes), got " + rd.Describe(g));
    rd.CheckKeys(g, "a task group",
                 {"kind", "scenes", "sizes", "solvers", "frames", "fps", "threads", "aa",
                  "include_paths", "skip_unsupported"});
    const TaskKind kind = ReadKind(rd, g);
    CampaignTask proto;
    proto.kind = kind;
    if (g["threads"]) proto.threads = int(rd.IntIn(g["threads"], "'threads'", 0, 1024));
    if (g["aa"]) proto.antialias = int(rd.IntIn(g["aa"], "'aa'", 1, 16));
    if (g["fps"]) proto.fps = rd.NumberIn(g["fps"], "'fps'", 1e-3, 1e6);
    if (g["skip_unsupported"]) proto.skipUnsupported = rd.Bool(g["skip_unsupported"]);
    if (g["include_paths"])
        for (const YAML::Node &p : rd.Items(g["include_paths"], "a folder"))
            proto.includePaths.push_back((base / p.Scalar()).lexically_normal().string());

    const SceneList scenes = ReadScenes(rd, g, base, kind);
    const std::vector<std::pair<int, int>> sizes = ReadSizes(rd, g);
    const std::vector<std::string> solvers = ReadSolvers(rd, g);
    const std::vector<int> frames = ReadFrames(rd, g, &proto);
    const size_t count = scenes.size() * sizes.size() * solvers.size() * frames.size();
    if (count > kMaxTasks || c->tasks.size() + count > kMaxTasks)
        rd.Fail(g, "the campaign expands to more than " + std::to_string(kMaxTasks) + " tasks");
    for (const auto &[scene, named] : scenes)
        for (const auto &[w, h] : sizes)
            for (const std::string &solver : solvers)
                for (int frame : frames) {
                    CampaignTask t = proto;
                    t.index = int(c->tasks.size());
                    t.scene = scene;
                    t.sceneName = named;
                    t.width = w;
                    t.height = h;
                    t.solver = solver;
                    t.frame = frame;
                    std::string id = std::string(TaskKindName(kind)) + "-" +
                                     fs::path(scene).stem().string() + "-" + SizeText(w, h) + "-" +
                                     (solver.empty() ? "default" : solver);
                    if (frame >= 0) {
                        char num[16];
                        std::snprintf(num, sizeof num, "-f%04d", frame);
                        id += num;
                    }
                    id = FileSafe(id);
                    // Two scenes of one name in different folders: the later ones numbered.
                    std::string unique = id;
                    for (int k = 2; ids->count(unique); ++k) unique = id + "-" + std::to_string(k);
                    ids->insert(unique);
                    t.id = unique;
                    c->tasks.push_back(std::move(t));
                }
}

}  // namespace

Campaign LoadCampaign(const std::string &path, const std::string &output) {
    Campaign c;
    std::error_code ec;
    c.file = fs::absolute(path, ec).lexically_normal().string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError({path, 0, 0}, "cannot read the campaign file");
    std::stringstream text;
    text << in.rdbuf();
    const YAML::Node root = LoadYamlDocument(text.str(), path, "a campaign file");
    YamlReader rd(path);
    if (!root.IsDefined() || root.IsNull())
        throw SceneError({path, 0, 0}, "the campaign is empty (expected a list of 'tasks')");
    if (!root.IsMap()) rd.Fail(root, "expected a map at the top level, got " + rd.Describe(root));
    rd.CheckKeys(root, "the campaign", {"campaign", "output", "tasks", "thresholds"});

    const fs::path base = fs::path(c.file).parent_path();
    c.name = fs::path(path).stem().string();
    if (root["campaign"]) c.name = rd.String(root["campaign"], "a name");
    fs::path out = fs::path(c.file).parent_path() / (fs::path(path).stem().string() + ".out");
    if (root["output"]) out = base / rd.String(root["output"], "a folder");
    if (!output.empty()) out = fs::absolute(output, ec);
    c.output = out.lexically_normal().string();
    while (c.output.size() > 1 && c.output.back() == '/') c.output.pop_back();

    if (const YAML::Node th = root["thresholds"]) ReadThresholds(rd, th, &c.thresholds);

    const YAML::Node tasks = root["tasks"];
    if (!tasks) rd.Fail(root, "expected a list of 'tasks' at the top level");
    if (!tasks.IsSequence() || tasks.size() == 0)
        rd.Fail(tasks, "expected a list of 'tasks' (each a map with kind and scenes)");
    std::set<std::string> ids;
    for (const YAML::Node &g : tasks) ReadTaskGroup(rd, g, base, &c, &ids);
    return c;
}

std::string CampaignFingerprint(const Campaign &c) {
    std::uint64_t h = 0xcbf29ce484222325ull;  // FNV-1a over the ids, each ended by a newline
    for (const CampaignTask &t : c.tasks)
        for (unsigned char ch : t.id + "\n") h = (h ^ ch) * 0x100000001b3ull;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%zu-%016llx", c.tasks.size(), (unsigned long long)h);
    return buf;
}

std::string TaskResultPath(const Campaign &c, const CampaignTask &t) {
    return (fs::path(c.output) / "results" / (t.id + ".json")).string();
}

std::string TaskFolder(const Campaign &c, const CampaignTask &t) {
    return (fs::path(c.output) / "tasks" / t.id).string();
}

TaskResult ReadTaskResult(const Campaign &c, const CampaignTask &t) {
    TaskResult r;
    const std::string path = TaskResultPath(c, t);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return r;
    try {
        const YAML::Node n = YAML::LoadFile(path);  // JSON, written by ResultJson
        if (!n.IsMap() || n["id"].as<std::string>() != t.id) return r;
        r.status = n["status"].as<std::string>();
        r.message = n["message"].as<std::string>();
        r.node = n["node"].as<std::string>();
        r.slurmJob = n["slurm_job"].as<std::string>();
        r.started = n["started"].as<std::string>();
        r.seconds = ReadNumber(n["seconds"], 0);
        r.zerosetSeconds = ReadNumber(n["zeroset_seconds"], -1);
        r.povraySeconds = ReadNumber(n["povray_seconds"], -1);
        r.image = n["image"].as<std::string>();
        r.report = n["report"].as<std::string>();
        r.detail = n["detail"].as<std::string>();
        for (const YAML::Node &k : n["checks"]) {
            ImageCheck ch;
            ch.name = k["name"].as<std::string>();
            ch.pass = k["pass"].as<bool>();
            ch.counted = !k["counted"] || k["counted"].as<bool>();
            ch.pixelsCompared = k["compared"].as<int>();
            ch.pixelsOver = k["over"].as<int>();
            ch.worst = ReadNumber(k["worst"], 0);
            ch.arbitration.povrayWrong = k["povray_wrong"].as<int>();
            ch.arbitration.zerosetWrong = k["zeroset_wrong"].as<int>();
            ch.arbitration.withinTolerance = k["within_tolerance"].as<int>();
            // Absent from results written before they were recorded.
            ch.arbitration.readingDiffers = k["readings_differ"].as<int>(0);
            ch.arbitration.insideOverruled = k["inside_overruled"].as<int>(0);
            ch.arbitration.unsettled = k["unsettled"].as<int>(0);
            ch.detail = k["detail"].as<std::string>();
            for (const YAML::Node &d : k["disputed"])
                ch.disputed.push_back(
                    {d["x"].as<int>(), d["y"].as<int>(), d["verdict"].as<std::string>(),
                     d["evidence"].as<std::string>(""), ReadNumber(d["zeroset_t"], 0),
                     ReadNumber(d["povray_t"], 0), ReadNumber(d["reference_t"], 0),
                     ReadNumber(d["difference"], 0)});
            r.checks.push_back(std::move(ch));
        }
        r.present = true;
    } catch (const YAML::Exception &) {
        r = TaskResult{};  // unreadable: the task runs again
    }
    return r;
}

std::vector<int> PendingTasks(const Campaign &c, bool failedToo) {
    std::vector<int> pending;
    for (const CampaignTask &t : c.tasks) {
        TaskResult r = ReadTaskResult(c, t);
        if (!r.present || (failedToo && !TaskPassed(r.status))) pending.push_back(t.index);
    }
    return pending;
}

TaskResult RunCampaignTask(const Campaign &c, int index, bool quiet) {
    if (index < 0 || size_t(index) >= c.tasks.size())
        throw std::runtime_error("task " + std::to_string(index) +
                                 " does not exist (the campaign has " +
                                 std::to_string(c.tasks.size()) + " tasks, 0 to " +
                                 std::to_string(int(c.tasks.size()) - 1) + ")");
    const CampaignTask &t = c.tasks[index];
    TaskResult r;
    r.node = HostName();
    r.slurmJob = SlurmJobName();
    r.started = UtcNow();
    const auto start = std::chrono::steady_clock::now();
    std::error_code ec;
    fs::create_directories(fs::path(c.output) / "results", ec);
    // A task starts from an empty folder: a killed run may have left part of its files.
    fs::remove_all(TaskFolder(c, t), ec);
    fs::create_directories(TaskFolder(c, t), ec);
    if (ec) throw std::runtime_error("cannot create '" + TaskFolder(c, t) + "': " + ec.message());
    try {
        switch (t.kind) {
            case TaskKind::Render:
                RunRenderTask(c, t, r);
                break;
            case TaskKind::Compare:
                RunCompareTask(c, t, r);
                break;
            case TaskKind::Bench:
                RunBenchTask(c, t, r);
                break;
        }
    } catch (const Interrupted &) {
        throw;                           // no result: the task counts as missing and runs again
    } catch (const std::exception &e) {  // SceneError too: its what() is "file:line:col: ..."
        r.status = "error";
        r.message = e.what();
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (std::string err = WriteFileAtomically(TaskResultPath(c, t), ResultJson(t, r)); !err.empty())
        throw std::runtime_error(err);
    r.present = true;
    if (!quiet)
        std::fprintf(stderr, "zeroset: task %d/%zu %s: %s in %.2f s%s%s\n", index + 1,
                     c.tasks.size(), t.id.c_str(), r.status.c_str(), r.seconds,
                     r.message.empty() ? "" : ": ", r.message.c_str());
    return r;
}

int RunCampaignLocally(const Campaign &c, bool rerunFailed, bool quiet) {
    const std::vector<int> pending = PendingTasks(c, rerunFailed);
    if (!quiet)
        std::fprintf(stderr, "zeroset: campaign '%s': %zu tasks, %zu to run, results in %s\n",
                     c.name.c_str(), c.tasks.size(), pending.size(), c.output.c_str());
    for (int i : pending) RunCampaignTask(c, i, quiet);
    CampaignSummary s = WriteCampaignSummary(c);
    if (!quiet)
        std::fprintf(stderr,
                     "zeroset: %d passed (%d on geometry only), %d failed, %d errors, %d missing; "
                     "%s, %s\n",
                     s.passed, s.geometryOnly, s.failed, s.errors, s.missing, s.htmlPath.c_str(),
                     s.csvPath.c_str());
    return s.passed == s.total ? 0 : 1;
}

}  // namespace zs
