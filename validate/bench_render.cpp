// `zeroset bench render`: time per frame against image error for every solver, against a reference
// render made with the "reference" solver (exact roots in __float128), and POV-Ray on the exported
// scene at the same size, antialiasing and thread count.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/format.h"
#include "core/render/image_io.h"
#include "core/render/render.h"
#include "core/solvers/root_solver.h"
#include "exporters/pov/pov_exporter.h"
#include "importers/native/native_importer.h"
#include "system/povray_runner.h"
#include "validate/bench.h"

namespace zs::bench {

namespace {

namespace fs = std::filesystem;

void ScoreImage(const Image &img, const Image &ref, RenderRow *row) {
    if (img.width != ref.width || img.height != ref.height || img.channels < 3) {
        row->note = "image size differs from the reference";
        row->rmsError = row->maxError = -1;
        return;
    }
    double sum = 0, mx = 0;
    size_t bad = 0, n = size_t(ref.width) * ref.height;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            const float *a = img.At(x, y), *b = ref.At(x, y);
            bool off = false;
            for (int c = 0; c < 3; ++c) {
                double d = std::abs(std::clamp(double(a[c]), 0.0, 1.0) -
                                    std::clamp(double(b[c]), 0.0, 1.0));
                sum += d * d;
                mx = std::max(mx, d);
                off = off || d > 1.0 / 255;
            }
            bad += off;
        }
    row->rmsError = std::sqrt(sum / (3.0 * n));
    row->maxError = mx;
    row->badPixels = double(bad) / n;
}

void BenchScene(const std::string &path, const RenderBenchOptions &o,
                std::vector<RenderRow> &rows) {
    SceneDesc scene = LoadNativeScene(path);
    const std::string name = fs::path(path).stem().string();
    const int w = o.width > 0 ? o.width : scene.settings.width;
    const int h = o.height > 0 ? o.height : scene.settings.height;
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.antialias = o.antialias;
    ro.threads = o.threads;
    ro.maxDepth = scene.settings.maxDepth;

    auto timed = [&](const std::string &solver, Image *img, bool once, double accuracy = 0) {
        SceneDesc s = WithSolver(scene, solver);
        s.settings.accuracy = accuracy;
        RenderScene rs(s, solver, w, h);
        double best = 1e300;
        int threads = 1;
        RenderOptions opts = ro;
        // The reference is not what is timed: it renders once, on every core.
        if (once) opts.threads = 0;
        for (int i = 0; i < (once ? 1 : std::max(1, o.repeat)); ++i) {
            RenderResult r = rs.Render(opts);
            best = std::min(best, r.seconds);
            threads = r.threads;
            if (i == 0) *img = std::move(r.beauty);
        }
        RenderRow row;
        row.scene = name;
        row.renderer = solver;
        row.width = w;
        row.height = h;
        row.threads = threads;
        row.antialias = o.antialias;
        row.seconds = best;
        return row;
    };
    std::fprintf(stderr, "zeroset bench: %s %dx%d, reference render...\n", name.c_str(), w, h);
    Image ref;
    RenderRow refRow = timed("reference", &ref, true);
    refRow.note = "the reference (all cores)";
    rows.push_back(refRow);
    for (std::string_view s : RootSolverNames()) {
        if (s == "reference") continue;
        Image img;
        RenderRow row = timed(std::string(s), &img, false);
        ScoreImage(img, ref, &row);
        rows.push_back(row);
    }
    for (double a : o.accuracies) {
        Image img;
        RenderRow row = timed("auto", &img, false, a);
        row.renderer = "auto@" + StringPrintf("%g", a);
        ScoreImage(img, ref, &row);
        rows.push_back(row);
    }
    if (!o.povray) return;
    RenderRow pov;
    pov.scene = name;
    pov.renderer = "povray";
    pov.width = w;
    pov.height = h;
    pov.threads = o.threads;
    pov.antialias = o.antialias;
    PovExportOptions eo;
    eo.width = w;
    eo.height = h;
    std::string text;
    try {
        text = ExportPov(scene, eo);
    } catch (const SceneError &e) {
        pov.note = std::string("not exported exactly: ") + e.what();
        rows.push_back(pov);
        return;
    }
    fs::path dir = o.outDir.empty() ? fs::temp_directory_path() : fs::path(o.outDir);
    fs::create_directories(dir);
    fs::path povFile = fs::absolute(dir / (name + ".pov"));
    std::ofstream(povFile) << text;
    fs::path png = fs::absolute(dir / (name + ".povray.png"));
    PovRunOptions po;
    po.antialias = o.antialias;
    po.linear16 = true;  // linear values, comparable with the linear reference
    po.threads = o.threads;
    po.executable = o.povrayExe;
    double best = 1e300;
    PovRunResult r;
    for (int i = 0; i < std::max(1, o.repeat); ++i) {
        r = RunPovray(povFile.string(), png.string(), w, h, po);
        if (!r.Ok()) break;
        best = std::min(best, r.traceSeconds);
    }
    if (!r.Ok()) {
        pov.note = r.message;
        rows.push_back(pov);
        return;
    }
    pov.seconds = best;
    Image img;
    std::string err;
    if (!ReadImage(png.string(), &img, &err))
        pov.note = err;
    else
        ScoreImage(img, ref, &pov);
    if (!r.warnings.empty()) pov.note = std::to_string(r.warnings.size()) + " warning(s)";
    rows.push_back(pov);
}

}  // namespace

std::vector<RenderRow> RunRenderBench(const RenderBenchOptions &o) {
    std::vector<RenderRow> rows;
    for (const std::string &s : o.scenes) BenchScene(s, o, rows);
    return rows;
}

std::string RenderTableMarkdown(const std::vector<RenderRow> &rows) {
    std::ostringstream o;
    o << "| scene | renderer | size | AA | threads | s per frame | RMS error | max error | pixels "
         "off > 1/255 | note |\n|---|---|---|---:|---:|---:|---:|---:|---:|---|\n";
    for (const RenderRow &r : rows) {
        o << "| " << r.scene << " | " << r.renderer << " | " << r.width << "x" << r.height << " | "
          << r.antialias << " | " << r.threads << " | "
          << (r.seconds >= 0 ? StringPrintf("%.4f", r.seconds) : "–") << " | ";
        if (r.renderer == "reference" || r.seconds < 0)
            o << "– | – | – | ";
        else
            o << StringPrintf("%.2e", r.rmsError) << " | " << StringPrintf("%.3g", r.maxError)
              << " | " << StringPrintf("%.3g%%", 100 * r.badPixels) << " | ";
        o << r.note << " |\n";
    }
    // zeroset's default against POV-Ray, where both ran.
    bool header = false;
    for (const RenderRow &p : rows) {
        if (p.renderer != "povray" || p.seconds < 0) continue;
        auto z = std::find_if(rows.begin(), rows.end(), [&](const RenderRow &r) {
            return r.scene == p.scene && r.renderer == "auto";
        });
        if (z == rows.end()) continue;
        if (!header) {
            o << "\n| scene | zeroset auto, s | POV-Ray, s | POV-Ray / zeroset | zeroset RMS | "
                 "POV-Ray RMS |\n|---|---:|---:|---:|---:|---:|\n";
            header = true;
        }
        o << "| " << p.scene << " | " << StringPrintf("%.4f", z->seconds) << " | "
          << StringPrintf("%.4f", p.seconds) << " | "
          << StringPrintf("%.2f", p.seconds / z->seconds) << "× | "
          << StringPrintf("%.2e", z->rmsError) << " | " << StringPrintf("%.2e", p.rmsError)
          << " |\n";
    }
    return o.str();
}

std::string RenderCsv(const std::vector<RenderRow> &rows) {
    std::ostringstream o;
    o << "scene,renderer,width,height,antialias,threads,seconds,rms_error,max_error,bad_pixels,"
         "note\n";
    for (const RenderRow &r : rows) {
        std::string note = r.note;
        std::replace(note.begin(), note.end(), ',', ';');
        std::replace(note.begin(), note.end(), '\n', ' ');
        o << r.scene << "," << r.renderer << "," << r.width << "," << r.height << "," << r.antialias
          << "," << r.threads << "," << StringPrintf("%.5f", r.seconds) << ","
          << StringPrintf("%.4e", r.rmsError) << "," << StringPrintf("%.4e", r.maxError) << ","
          << StringPrintf("%.4e", r.badPixels) << "," << note << "\n";
    }
    return o.str();
}

std::string RenderSvg(const std::vector<RenderRow> &rows) {
    PlotPanel p{"time per frame against image error",
                "seconds per frame",
                "RMS error against the reference render",
                1e-6,
                {}};
    for (const RenderRow &r : rows) {
        if (r.renderer == "reference" || r.seconds <= 0 || r.rmsError < 0) continue;
        auto it = std::find_if(p.series.begin(), p.series.end(),
                               [&](const PlotSeries &s) { return s.name == r.renderer; });
        if (it == p.series.end()) {
            p.series.push_back({r.renderer, {}});
            it = p.series.end() - 1;
        }
        it->points.push_back({r.seconds, r.rmsError, r.scene});
    }
    return LogLogSvg({p});
}

}  // namespace zs::bench
