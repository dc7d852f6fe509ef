#include "validate/compare.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/render/aov.h"
#include "core/render/interrupt.h"
#include "core/render/render.h"
#include "exporters/pov/pov_exporter.h"
#include "exporters/pov/pov_runner.h"
#include "validate/retrace.h"

namespace zs {

namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double CpuSeconds() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

float SrgbEncode(float v) {
    v = std::clamp(v, 0.f, 1.f);
    return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1 / 2.4f) - 0.055f;
}

Image SrgbEncoded(const Image &img) {
    Image out = img;
    for (float &v : out.pixels) v = SrgbEncode(v);
    return out;
}

double AngleDegrees(const Vec3 &a, const Vec3 &b) {
    double la = Length(a), lb = Length(b);
    if (!(la > 0) || !(lb > 0)) return 180;
    double c = std::clamp(Dot(a, b) / (la * lb), -1.0, 1.0);
    // atan2 of |a x b| and a.b is accurate for small angles, unlike acos.
    return Degrees(std::atan2(Length(Cross(a, b)) / (la * lb), c));
}

Vec3 DecodeNormal(const float *p) {
    return {DecodeNormalChannel(p[0]), DecodeNormalChannel(p[1]), DecodeNormalChannel(p[2])};
}

// Grey or colour image in [0, 1] for the report; the first error is kept in *error, and once
// there is one nothing more is written.
void WriteReportImage(const fs::path &path, const Image &img, bool srgb, std::string *error) {
    if (!error->empty()) return;
    ImageWriteOptions o;
    o.srgb = srgb;
    *error = WriteImage(path.string(), img, o);
}

// Writes `text` to `path`, checking the write and the close (a full disk). Returns "" or the error.
std::string WriteTextFile(const fs::path &path, const std::string &text) {
    std::FILE *f = std::fopen(path.c_str(), "wb");
    if (!f) return "cannot create '" + path.string() + "': " + std::strerror(errno);
    bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    int why = ok ? 0 : errno;
    if (std::fclose(f) != 0 && ok) {
        ok = false;
        why = errno;
    }
    return ok ? "" : "cannot write '" + path.string() + "': " + std::strerror(why);
}

// Moves every file of the finished report from its staging folder into `to`. On failure the
// files already moved are removed again. Returns "" or the error.
std::string MoveReport(const fs::path &from, const fs::path &to) {
    std::vector<fs::path> moved;
    std::error_code ec;
    for (const fs::directory_entry &e : fs::directory_iterator(from, ec)) {
        const fs::path target = to / e.path().filename();
        fs::rename(e.path(), target, ec);
        if (ec) break;
        moved.push_back(target);
    }
    if (!ec) return "";
    std::error_code ignored;
    for (const fs::path &m : moved) fs::remove(m, ignored);
    return "cannot move the report into '" + to.string() + "': " + ec.message();
}

// "" if POV-Ray's image is w x h, else what is wrong with it: every check below indexes it so.
std::string WrongSize(const Image &img, int w, int h) {
    if (img.width == w && img.height == h && img.channels >= 1) return "";
    return "is " + std::to_string(img.width) + "x" + std::to_string(img.height) + ", expected " +
           std::to_string(w) + "x" + std::to_string(h);
}

// A folder of our own for temporary files, in $TMPDIR (else /tmp); empty on failure.
fs::path MakeTemporaryFolder(const fs::path &parent, const std::string &prefix) {
    std::string pattern = (parent / (prefix + "XXXXXX")).string();
    if (!mkdtemp(pattern.data())) return {};
    return pattern;
}

std::string Fmt(const char *fmt, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}


// Keeps the kMaxDisputed most telling disputed pixels (ImageCheck::disputed's order).
void KeepWorstDisputed(std::vector<DisputedPixel> &d) {
    auto rank = [](const DisputedPixel &p) {
        return p.verdict == "zeroset wrong" ? 0 : p.verdict == "POV-Ray wrong" ? 1 : 2;
    };
    auto before = [&](const DisputedPixel &a, const DisputedPixel &b) {
        if (rank(a) != rank(b)) return rank(a) < rank(b);
        if (a.difference != b.difference) return a.difference > b.difference;
        return a.y != b.y ? a.y < b.y : a.x < b.x;
    };
    const size_t keep = std::min(d.size(), size_t(kMaxDisputed));
    std::partial_sort(d.begin(), d.begin() + keep, d.end(), before);
    d.resize(keep);
}

// Adds a disputed pixel, keeping the list short: at a few times kMaxDisputed it is cut back to the
// worst ones (the order is total, so the final cut is the same as one over every pixel).
void AddDisputed(std::vector<DisputedPixel> &d, DisputedPixel p) {
    d.push_back(std::move(p));
    if (d.size() >= 8 * size_t(kMaxDisputed)) KeepWorstDisputed(d);
}

const char *VerdictName(int zerosetWrong, int povrayWrong) {
    return zerosetWrong ? "zeroset wrong" : povrayWrong ? "POV-Ray wrong" : "within tolerance";
}

}  // namespace

std::string HtmlEscape(const std::string &s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '\'') o += "&#39;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string DisputedPixelsHtml(const std::vector<ImageCheck> &checks) {
    std::ostringstream h;
    auto distance = [](double t) { return std::isnan(t) ? std::string("miss") : Fmt("%.9g", t); };
    bool any = false;
    for (const ImageCheck &c : checks) {
        if (c.disputed.empty()) continue;
        if (!any)
            h << "<h2>Disputed pixels</h2><p>The worst pixels of each check where the two "
                 "renderers disagree, with the hit distances (from the camera location) that "
                 "decided them: each renderer's and the reference re-trace's.</p>";
        any = true;
        h << "<table><tr><th>check</th><th>x</th><th>y</th><th>verdict</th><th>zeroset t</th>"
             "<th>POV-Ray t</th><th>reference t</th><th>difference</th></tr>";
        for (const DisputedPixel &d : c.disputed)
            h << "<tr><td>" << c.name << "</td><td>" << d.x << "</td><td>" << d.y << "</td><td>"
              << d.verdict << "</td><td>" << distance(d.zerosetDepth) << "</td><td>"
              << distance(d.povrayDepth) << "</td><td>" << distance(d.referenceDepth)
              << "</td><td>" << Fmt("%.3g", d.difference) << "</td></tr>";
        h << "</table>";
    }
    return h.str();
}

namespace {

std::string HtmlReport(const std::string &title, const CompareOutcome &out,
                       const CompareOptions &opt) {
    std::ostringstream h;
    h << "<!doctype html><html><head><meta charset='utf-8'><title>zeroset compare: "
      << HtmlEscape(title) << "</title><style>"
      << "body{font-family:sans-serif;margin:2em;background:#fafafa;color:#222}"
      << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:4px 8px;"
      << "text-align:right}th{background:#eee}.pass{color:#070;font-weight:bold}"
      << ".fail{color:#b00;font-weight:bold}figure{display:inline-block;margin:0 1em 1em 0}"
      << "img{image-rendering:pixelated;width:" << std::max(opt.width, 320)
      << "px;border:1px solid #999}figcaption{font-size:90%}</style></head><body>";
    h << "<h1>zeroset vs POV-Ray 3.7: " << HtmlEscape(title) << "</h1>";
    h << "<p>" << opt.width << "&times;" << opt.height
      << ", one ray per pixel centre in both renderers, " << out.threads << " thread(s).</p>";
    h << "<h2>Summary</h2><table><tr><th>image</th><th>result</th><th>pixels compared</th>"
      << "<th>over threshold</th><th>worst</th><th>POV-Ray wrong</th><th>zeroset wrong</th>"
      << "<th>within tolerance</th><th>OIIO mean</th><th>rms</th><th>PSNR</th><th>max</th>"
      << "<th>max at</th><th>nwarn</th><th>nfail</th><th>what</th></tr>";
    for (const ImageCheck &c : out.checks) {
        h << "<tr><td>" << c.name << "</td><td class='" << (c.pass ? "pass'>pass" : "fail'>FAIL")
          << "</td><td>" << c.pixelsCompared << "</td><td>" << c.pixelsOver << "</td><td>"
          << Fmt("%.3g", c.worst) << "</td><td>" << c.arbitration.povrayWrong << "</td><td>"
          << c.arbitration.zerosetWrong << "</td><td>" << c.arbitration.withinTolerance
          << "</td><td>" << Fmt("%.3g", c.stats.meanError) << "</td><td>"
          << Fmt("%.3g", c.stats.rmsError) << "</td><td>" << Fmt("%.1f", c.stats.psnr)
          << "</td><td>" << Fmt("%.3g", c.stats.maxError) << "</td><td>(" << c.stats.maxX << ", "
          << c.stats.maxY << ")</td><td>" << c.stats.nWarn << "</td><td>" << c.stats.nFail
          << "</td><td style='text-align:left'>" << HtmlEscape(c.detail) << "</td></tr>";
    }
    h << "</table>";
    h << DisputedPixelsHtml(out.checks);
    h << "<h2>Time</h2><table><tr><th></th><th>trace (wall) s</th><th>CPU s</th></tr>"
      << "<tr><td>zeroset</td><td>" << Fmt("%.3f", out.nativeSeconds) << "</td><td>"
      << Fmt("%.3f", out.nativeCpuSeconds) << "</td></tr><tr><td>POV-Ray</td><td>"
      << Fmt("%.3f", out.povTraceSeconds) << "</td><td>" << Fmt("%.3f", out.povCpuSeconds)
      << "</td></tr><tr><td>POV-Ray / zeroset</td><td>"
      << Fmt("%.2f", out.nativeSeconds > 0 ? out.povTraceSeconds / out.nativeSeconds : 0)
      << "</td><td>"
      << Fmt("%.2f", out.nativeCpuSeconds > 0 ? out.povCpuSeconds / out.nativeCpuSeconds : 0)
      << "</td></tr></table>";
    auto fig = [&](const char *file, const char *caption) {
        h << "<figure><img src='" << file << "'><figcaption>" << caption << "</figcaption></figure>";
    };
    std::vector<std::string> names = {"beauty", "mask", "depth", "normal"};
    if (!opt.originalPov.empty()) names.push_back("roundtrip");
    for (const std::string &nm : names) {
        const char *name = nm.c_str();
        h << "<h2>" << name << "</h2>";
        if (nm == "roundtrip") {
            h << "<p>POV-Ray's render of zeroset's re-export (left) and of the original .pov "
                 "(right).</p>";
        } else if (nm == "beauty" && !opt.originalPov.empty()) {
            h << "<p>POV-Ray's image is its render of the original .pov file.</p>";
        }
        std::string z = std::string("zeroset.") + name + ".png",
                    p = std::string("povray.") + name + ".png",
                    d = std::string("diff.") + name + ".png";
        bool rt = nm == "roundtrip";
        fig(z.c_str(), rt ? "POV-Ray, zeroset's re-export" : "zeroset");
        fig(p.c_str(), rt ? "POV-Ray, the original" : "POV-Ray");
        fig(d.c_str(), "difference (black: none; white: at or over the threshold)");
    }
    if (!out.approximations.empty()) {
        h << "<h2>Appearance the import approximated</h2><p>Geometry is exact; the beauty image "
             "lacks these, so it is shown but not counted.</p><ul>";
        for (const auto &a : out.approximations) h << "<li>" << HtmlEscape(a) << "</li>";
        h << "</ul>";
    }
    if (!out.povWarnings.empty()) {
        h << "<h2>POV-Ray warnings</h2><ul>";
        for (const auto &w : out.povWarnings) h << "<li>" << HtmlEscape(w) << "</li>";
        h << "</ul>";
    }
    h << "<p>Arbitration: each disputed pixel is re-traced by zeroset with the reference solver ("
      << HtmlEscape(ReferenceSolverName())
      << "); a pixel whose coverage or depth changes within a thousandth of a pixel is on a "
         "silhouette and counts as within tolerance.</p></body></html>\n";
    return h.str();
}

}  // namespace

CompareOutcome CompareWithPovray(const SceneDesc &scene, const CompareOptions &opt) {
    CompareOutcome out;
    const int w = opt.width, h = opt.height;
    const CompareThresholds &th = opt.thresholds;

    // Where the files go: a folder of our own, removed at the end. With --report it is inside the
    // report folder and its files are moved there once all are written, so a failure, a full disk
    // or an interrupt leaves no half-written report.
    fs::path dir, reportDir;
    std::error_code ec;
    bool temporary = opt.reportDir.empty();
    bool createdReportDir = false;
    if (temporary) {
        const char *tmpdir = std::getenv("TMPDIR");
        const fs::path parent = tmpdir && *tmpdir ? tmpdir : "/tmp";
        dir = MakeTemporaryFolder(parent, "zeroset-compare-");
        if (dir.empty()) {
            out.message = "cannot create a temporary folder in '" + parent.string() +
                          "': " + std::strerror(errno);
            return out;
        }
    } else {
        reportDir = opt.reportDir;
        createdReportDir = !fs::exists(reportDir, ec);
        fs::create_directories(reportDir, ec);
        if (ec) {
            out.message =
                "cannot create the report folder '" + reportDir.string() + "': " + ec.message();
            return out;
        }
        dir = MakeTemporaryFolder(reportDir, ".zeroset-tmp-report-");
        if (dir.empty()) {
            out.message = "cannot write in the report folder '" + reportDir.string() +
                          "': " + std::strerror(errno);
            if (createdReportDir) fs::remove(reportDir, ec);
            return out;
        }
    }
    struct Cleanup {
        fs::path d, created;  // created: the report folder, if made here and still empty
        ~Cleanup() {
            std::error_code ec;
            fs::remove_all(d, ec);
            if (!created.empty()) fs::remove(created, ec);  // only if empty
        }
    } cleanup{dir, createdReportDir ? reportDir : fs::path()};
    // A file named in a message as the user asked for it, not by the staging folder's name.
    auto shown = [&](std::string message) {
        if (temporary) return message;
        for (size_t at; (at = message.find(dir.string())) != std::string::npos;)
            message.replace(at, dir.string().size(), reportDir.string());
        return message;
    };

    // Native render, with geometry.
    const std::string solver = opt.solver.empty() ? scene.settings.solver : opt.solver;
    RenderScene native(scene, solver, w, h);
    RenderOptions ro;
    ro.width = w;
    ro.height = h;
    ro.antialias = 1;
    ro.maxDepth = scene.settings.maxDepth;
    ro.threads = opt.threads;
    ro.geometry = true;
    double cpu0 = CpuSeconds();
    RenderResult nat = native.Render(ro);
    out.nativeCpuSeconds = CpuSeconds() - cpu0;
    out.nativeSeconds = nat.seconds;
    out.threads = nat.threads;

    // One depth scale for both. POV-Ray's depth is 16 bits of [0, depthMax], so a far horizon would
    // make the steps coarse for everything near: the scale is 1.25 x the 90th percentile of the
    // covered depths, and pixels beyond it (POV-Ray saturates them) are left out of the depth check.
    std::vector<float> depths;
    for (size_t i = 0; i < nat.mask.pixels.size(); ++i)
        if (nat.mask.pixels[i] > 0) depths.push_back(nat.depth.pixels[i]);
    double depthMax = 1;
    if (!depths.empty()) {
        auto p90 = depths.begin() + (depths.size() * 9) / 10;
        std::nth_element(depths.begin(), p90, depths.end());
        depthMax = std::max(1.0, 1.25 * *p90);
    }

    // POV-Ray renders of the exported scene, one per mode.
    struct Mode {
        const char *name;
        PovExportOptions::Mode mode;
        Image image;
    };
    Mode modes[4] = {{"beauty", PovExportOptions::Mode::Beauty, {}},
                     {"mask", PovExportOptions::Mode::Mask, {}},
                     {"depth", PovExportOptions::Mode::Depth, {}},
                     {"normal", PovExportOptions::Mode::Normal, {}}};
    out.povTraceSeconds = out.povCpuSeconds = 0;
    for (Mode &m : modes) {
        PovExportOptions eo;
        eo.mode = m.mode;
        eo.width = w;
        eo.height = h;
        eo.depthMax = depthMax;
        std::string pov;
        try {
            pov = ExportPov(scene, eo);
        } catch (const SceneError &e) {
            out.message = std::string("the scene cannot be exported to POV-Ray: ") + e.what();
            return out;
        }
        fs::path povFile = dir / (std::string("scene.") + m.name + ".pov");
        if (std::string err = WriteTextFile(povFile, pov); !err.empty()) {
            out.message = shown(err);
            return out;
        }
        fs::path png = dir / (std::string("povray.") + m.name + ".raw.png");
        PovRunOptions po;
        po.linear16 = true;
        po.threads = nat.threads;
        po.executable = opt.povray;
        PovRunResult r = RunPovray(povFile.string(), png.string(), w, h, po);
        if (!r.Ok()) {
            out.message = "POV-Ray could not render the " + std::string(m.name) +
                          " image: " + r.message;
            return out;
        }
        for (const auto &warning : r.warnings) out.povWarnings.push_back(warning);
        if (m.mode == PovExportOptions::Mode::Beauty) {
            out.povTraceSeconds = r.traceSeconds;
            out.povCpuSeconds = r.traceCpuSeconds;
            out.povWallSeconds = r.wallSeconds;
        }
        std::string err;
        if (!ReadImage(png.string(), &m.image, &err)) {
            out.message = "cannot read POV-Ray's image: " + err;
            return out;
        }
        if (std::string bad = WrongSize(m.image, w, h); !bad.empty()) {
            out.message = "POV-Ray's " + std::string(m.name) + " image " + bad;
            return out;
        }
    }
    // The original .pov, rendered by POV-Ray as its author would: the beauty reference.
    Image povOriginal;
    if (!opt.originalPov.empty()) {
        PovRunOptions po;
        po.linear16 = true;
        po.threads = nat.threads;
        po.executable = opt.povray;
        po.workDir = dir.string();
        po.includePaths = opt.includePaths;
        if (opt.clock != 0) po.extraArgs.push_back("+K" + Fmt("%.17g", opt.clock));
        fs::path png = dir / "povray.original.raw.png";
        PovRunResult r = RunPovray(opt.originalPov, png.string(), w, h, po);
        if (!r.Ok()) {
            out.message = "POV-Ray could not render the original scene: " + r.message;
            return out;
        }
        for (const auto &warning : r.warnings) out.povWarnings.push_back("original: " + warning);
        out.povTraceSeconds = r.traceSeconds;
        out.povCpuSeconds = r.traceCpuSeconds;
        out.povWallSeconds = r.wallSeconds;
        std::string err;
        Image img;
        if (!ReadImage(png.string(), &img, &err)) {
            out.message = "cannot read POV-Ray's image of the original: " + err;
            return out;
        }
        if (std::string bad = WrongSize(img, w, h); !bad.empty()) {
            out.message = "POV-Ray's image of the original " + bad;
            return out;
        }
        povOriginal = TakeChannels(img, 3);
    }
    out.approximations = opt.approximations;
    const bool fromOriginal = !opt.originalPov.empty();
    const Image povBeauty = TakeChannels(modes[0].image, 3);
    const Image povMask = TakeChannels(modes[1].image, 1);
    const Image povDepth = TakeChannels(modes[2].image, 1);
    const Image povNormal = TakeChannels(modes[3].image, 3);

    // The reference scene, for arbitration.
    const std::string refSolver = ReferenceSolverName();
    RenderScene reference(WithSolver(scene, refSolver), refSolver, w, h);
    const int pixels = w * h;

    // Coverage.
    ImageCheck mask{"mask", {}, pixels, 0, 0, {}, false, "", {}};
    Image natMask = nat.mask;
    Image povMaskBinary(w, h, 1);
    std::vector<char> bothCover(pixels, 0);
    for (int y = 0; y < h; ++y) {
        ThrowIfInterrupted("arbitrating the coverage");
        for (int x = 0; x < w; ++x) {
            int i = y * w + x;
            bool n = nat.mask.pixels[i] > 0.5f, p = povMask.pixels[i] > 0.5f;
            povMaskBinary.pixels[i] = p ? 1.f : 0.f;
            bothCover[i] = n && p;
            if (n == p) continue;
            ++mask.pixelsOver;
            Verdict v = Retrace(reference, x, y);
            const bool within = v.onSilhouette, povWrong = !within && v.hit == n;
            if (within) ++mask.arbitration.withinTolerance;
            else if (povWrong) ++mask.arbitration.povrayWrong;
            else ++mask.arbitration.zerosetWrong;
            AddDisputed(mask.disputed, {x, y, VerdictName(!within && !povWrong, povWrong),
                                        n ? double(nat.depth.pixels[i]) : kNaN,
                                        p ? double(povDepth.pixels[i]) * depthMax : kNaN,
                                        v.hit ? v.depth : kNaN, 1.0});
        }
    }
    KeepWorstDisputed(mask.disputed);
    mask.stats = CompareImages(natMask, povMaskBinary, 0.5f, 0.5f);
    mask.worst = double(mask.pixelsOver) / pixels;
    mask.pass = mask.worst <= th.maskFraction && mask.arbitration.zerosetWrong == 0;
    mask.detail = "coverage differs on at most " + Fmt("%g", th.maskFraction * 100) +
                  "% of pixels, none where the reference sides with POV-Ray";

    // Depth and normal on pixels both cover.
    ImageCheck depth{"depth", {}, 0, 0, 0, {}, false, "", {}};
    ImageCheck normal{"normal", {}, 0, 0, 0, {}, false, "", {}};
    Image natDepthEnc = EncodeDepthImage(nat.depth, nat.mask, depthMax);
    Image natNormalEnc = EncodeNormalImage(nat.normal, nat.mask);
    Image povDepthMasked(w, h, 1), povNormalMasked(w, h, 3);
    int depthOutOfRange = 0;
    for (int i = 0; i < pixels; ++i) {
        if (i % w == 0) ThrowIfInterrupted("arbitrating the depth and normal images");
        if (nat.mask.pixels[i] > 0.5f || povMaskBinary.pixels[i] > 0) {
            povDepthMasked.pixels[i] = povMaskBinary.pixels[i] > 0 ? povDepth.pixels[i] : 0;
            for (int c = 0; c < 3; ++c)
                povNormalMasked.pixels[i * 3 + c] =
                    povMaskBinary.pixels[i] > 0 ? povNormal.pixels[i * 3 + c] : 0;
        }
        if (!bothCover[i]) continue;
        int x = i % w, y = i / w;
        const bool depthInRange = nat.depth.pixels[i] < depthMax && povDepth.pixels[i] < 1.f;
        if (!depthInRange) ++depthOutOfRange;
        if (depthInRange) ++depth.pixelsCompared;
        ++normal.pixelsCompared;
        double dn = nat.depth.pixels[i], dp = povDepth.pixels[i] * depthMax;
        double rel = std::abs(dn - dp) / std::max(dn, 1e-12);
        if (depthInRange) depth.worst = std::max(depth.worst, rel);
        Vec3 nn{nat.normal.pixels[i * 3], nat.normal.pixels[i * 3 + 1], nat.normal.pixels[i * 3 + 2]};
        Vec3 np = DecodeNormal(&povNormal.pixels[i * 3]);
        double angle = AngleDegrees(nn, np);
        normal.worst = std::max(normal.worst, angle);
        // POV-Ray's depth is quantised to 16 bits of depthMax: a step of that size is noise.
        double depthTolerance = std::max(th.depthRelative * dn, depthMax / 65535);
        bool depthOver = depthInRange && std::abs(dn - dp) > depthTolerance;
        bool normalOver = angle > th.normalDegrees;
        if (!depthOver && !normalOver) continue;
        Verdict v = Retrace(reference, x, y);
        if (depthOver) {
            ++depth.pixelsOver;
            double en = std::abs(dn - v.depth), ep = std::abs(dp - v.depth);
            int zw = 0, pw = 0;
            if (v.onSilhouette || !v.hit) ++depth.arbitration.withinTolerance;
            else if (en <= depthTolerance && ep > depthTolerance) pw = ++depth.arbitration.povrayWrong;
            else if (en > depthTolerance) zw = ++depth.arbitration.zerosetWrong;
            else ++depth.arbitration.withinTolerance;
            AddDisputed(depth.disputed,
                        {x, y, VerdictName(zw, pw), dn, dp, v.hit ? v.depth : kNaN, rel});
        }
        if (normalOver) {
            ++normal.pixelsOver;
            double an = AngleDegrees(nn, v.normal), ap = AngleDegrees(np, v.normal);
            int zw = 0, pw = 0;
            if (v.onSilhouette || !v.hit) ++normal.arbitration.withinTolerance;
            else if (an <= th.normalDegrees && ap > th.normalDegrees) pw = ++normal.arbitration.povrayWrong;
            else if (an > th.normalDegrees) zw = ++normal.arbitration.zerosetWrong;
            else ++normal.arbitration.withinTolerance;
            AddDisputed(normal.disputed,
                        {x, y, VerdictName(zw, pw), dn, dp, v.hit ? v.depth : kNaN, angle});
        }
    }
    KeepWorstDisputed(depth.disputed);
    KeepWorstDisputed(normal.disputed);
    depth.stats = CompareImages(natDepthEnc, povDepthMasked, 1e-3f, 5e-4f);
    normal.stats = CompareImages(natNormalEnc, povNormalMasked, 1e-3f, 5e-4f);
    depth.pass = depth.arbitration.zerosetWrong == 0 &&
                 depth.pixelsOver == depth.arbitration.povrayWrong + depth.arbitration.withinTolerance;
    depth.detail = "depth difference at most " + Fmt("%g", th.depthRelative) +
                   " relative (or one 16-bit step of " + Fmt("%.4g", depthMax) +
                   ") where both cover, except where the reference shows POV-Ray wrong or a silhouette; " +
                   std::to_string(depthOutOfRange) + " pixels beyond " + Fmt("%.4g", depthMax) +
                   " not compared";
    normal.pass = normal.arbitration.zerosetWrong == 0;
    normal.detail = "normals within " + Fmt("%g", th.normalDegrees) +
                    " degrees where both cover, except where the reference shows POV-Ray wrong or a silhouette";

    // Beauty, compared as a person sees it: both sRGB-encoded. From a .pov, the reference is
    // POV-Ray's render of the original file.
    const Image &povBeautyRef = fromOriginal ? povOriginal : povBeauty;
    Image natB = SrgbEncoded(nat.beauty), povB = SrgbEncoded(povBeautyRef);
    auto beautyCheck = [&](const char *name, const Image &a, const Image &b, bool arbitrate) {
        ImageCheck c{name, {}, pixels, 0, 0, {}, false, "", {}};
        c.stats = CompareImages(a, b, float(th.beautyPixel), float(th.beautyPixel) / 2);
        c.pixelsOver = int(c.stats.nFail);
        c.worst = c.stats.maxError;
        // Arbitrate the failing pixels: shade them again with the reference solver (this
        // settles shadow rays, which the geometry images do not see). `a` is the image under
        // test, `b` POV-Ray's. Pixels where the reference shows POV-Ray wrong are left out of
        // the pass test, as in the depth and normal checks.
        double errorSum = 0;  // mean channel error over the pixels not shown POV-Ray's fault
        for (int y = 0; y < h; ++y) {
            ThrowIfInterrupted("arbitrating the beauty image");
            for (int x = 0; x < w; ++x) {
                const float *pa = a.At(x, y), *pb = b.At(x, y);
                float d = std::max({std::abs(pa[0] - pb[0]), std::abs(pa[1] - pb[1]),
                                    std::abs(pa[2] - pb[2])});
                double meanHere = (std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) +
                                   std::abs(pa[2] - pb[2])) / 3;
                if (d <= th.beautyPixel || !arbitrate) {
                    errorSum += meanHere;
                    continue;
                }
                RGB ref = reference.RenderPixel(x, y, ro);
                float r[3] = {SrgbEncode(float(ref.r)), SrgbEncode(float(ref.g)),
                              SrgbEncode(float(ref.b))};
                float en = 0, ep = 0;
                for (int k = 0; k < 3; ++k) {
                    en = std::max(en, std::abs(pa[k] - r[k]));
                    ep = std::max(ep, std::abs(pb[k] - r[k]));
                }
                if (en <= th.beautyPixel && ep > th.beautyPixel) {
                    ++c.arbitration.povrayWrong;
                    continue;
                }
                errorSum += meanHere;
                if (en > th.beautyPixel && ep <= th.beautyPixel) ++c.arbitration.zerosetWrong;
                else ++c.arbitration.withinTolerance;
            }
        }
        const int counted = pixels - c.arbitration.povrayWrong;
        const double mean = counted > 0 ? errorSum / counted : 0;
        c.pass = !c.stats.error && mean <= th.beautyMean &&
                 double(c.stats.nFail - c.arbitration.povrayWrong) / pixels <= th.beautyFraction;
        c.detail = "sRGB mean error at most " + Fmt("%g", th.beautyMean) + ", at most " +
                   Fmt("%g", th.beautyFraction * 100) + "% of pixels over " +
                   Fmt("%g", th.beautyPixel) +
                   ", leaving out pixels where the reference shows POV-Ray wrong";
        if (!opt.approximations.empty()) {
            c.detail = "not counted: the import approximated the appearance at " +
                       std::to_string(opt.approximations.size()) +
                       " place(s), listed below; the geometry images decide (" +
                       (c.pass ? "would pass: " : "would fail: ") + c.detail + ")";
            c.pass = true;
        }
        return c;
    };
    // Re-shading with the reference settles solver disputes, not a material the import could
    // not model, so approximated scenes are not arbitrated.
    ImageCheck beauty = beautyCheck("beauty", natB, povB, opt.approximations.empty());
    if (fromOriginal) beauty.detail = "against POV-Ray's render of the original .pov; " + beauty.detail;
    Image povExportB = SrgbEncoded(povBeauty);
    ImageCheck roundTrip;
    if (fromOriginal) {
        // The re-export under test, the original as POV-Ray's answer: "POV-Ray wrong" here means
        // POV-Ray's render of the original is the one the reference contradicts.
        roundTrip = beautyCheck("roundtrip", povExportB, povB, opt.approximations.empty());
        roundTrip.detail = "POV-Ray's render of the original against its render of zeroset's "
                           "re-export; " + roundTrip.detail;
    }

    out.checks = {beauty, mask, depth, normal};
    if (fromOriginal) out.checks.push_back(roundTrip);
    bool pass = true;
    for (const ImageCheck &c : out.checks) pass &= c.pass;
    out.exitCode = pass ? 0 : 1;

    if (!temporary) {
        std::string err;
        WriteReportImage(dir / "zeroset.beauty.png", nat.beauty, true, &err);
        WriteReportImage(dir / "povray.beauty.png", povBeautyRef, true, &err);
        if (fromOriginal) {
            WriteReportImage(dir / "zeroset.roundtrip.png", povBeauty, true, &err);
            WriteReportImage(dir / "povray.roundtrip.png", povOriginal, true, &err);
            WriteReportImage(dir / "diff.roundtrip.png",
                             DifferenceHeatMap(povB, povExportB, float(th.beautyPixel)), false,
                             &err);
        }
        WriteReportImage(dir / "diff.beauty.png",
                         DifferenceHeatMap(natB, povB, float(th.beautyPixel)), false, &err);
        WriteReportImage(dir / "zeroset.mask.png", natMask, false, &err);
        WriteReportImage(dir / "povray.mask.png", povMaskBinary, false, &err);
        WriteReportImage(dir / "diff.mask.png", DifferenceHeatMap(natMask, povMaskBinary, 1), false,
                         &err);
        WriteReportImage(dir / "zeroset.depth.png", natDepthEnc, false, &err);
        WriteReportImage(dir / "povray.depth.png", povDepthMasked, false, &err);
        WriteReportImage(dir / "diff.depth.png",
                         DifferenceHeatMap(natDepthEnc, povDepthMasked, float(th.depthRelative)),
                         false, &err);
        WriteReportImage(dir / "zeroset.normal.png", natNormalEnc, false, &err);
        WriteReportImage(dir / "povray.normal.png", povNormalMasked, false, &err);
        WriteReportImage(dir / "diff.normal.png",
                         DifferenceHeatMap(natNormalEnc, povNormalMasked,
                                           float(Radians(th.normalDegrees) / kPi)), false, &err);
        if (err.empty()) err = WriteTextFile(dir / "report.html", HtmlReport(scene.path, out, opt));
        ThrowIfInterrupted("writing the report");
        if (err.empty()) err = MoveReport(dir, reportDir);
        if (!err.empty()) {
            out.exitCode = 2;
            out.message = "the report was not written: " + shown(err);
            return out;
        }
        out.reportPath = (reportDir / "report.html").string();
        cleanup.created.clear();
    }
    return out;
}

std::string FormatCompareSummary(const std::string &sceneName, const CompareOutcome &out) {
    std::ostringstream s;
    s << "compare " << sceneName << ": " << (out.exitCode == 0 ? "PASS" : "FAIL") << "\n";
    char line[256];
    std::snprintf(line, sizeof line, "  %-7s %-5s %9s %9s %10s %8s %8s %8s\n", "image", "", "compared",
                  "over", "worst", "pov-bad", "zs-bad", "in-tol");
    s << line;
    for (const ImageCheck &c : out.checks) {
        std::snprintf(line, sizeof line, "  %-7s %-5s %9d %9d %10.3g %8d %8d %8d\n", c.name.c_str(),
                      c.pass ? "ok" : "FAIL", c.pixelsCompared, c.pixelsOver, c.worst,
                      c.arbitration.povrayWrong, c.arbitration.zerosetWrong,
                      c.arbitration.withinTolerance);
        s << line;
    }
    std::snprintf(line, sizeof line,
                  "  time: zeroset %.3f s (CPU %.3f s), POV-Ray trace %.3f s (CPU %.3f s), "
                  "POV-Ray/zeroset %.2fx wall, %.2fx CPU, %d thread(s)\n",
                  out.nativeSeconds, out.nativeCpuSeconds, out.povTraceSeconds, out.povCpuSeconds,
                  out.nativeSeconds > 0 ? out.povTraceSeconds / out.nativeSeconds : 0,
                  out.nativeCpuSeconds > 0 ? out.povCpuSeconds / out.nativeCpuSeconds : 0,
                  out.threads);
    s << line;
    if (!out.reportPath.empty()) s << "  report: " << out.reportPath << "\n";
    return s.str();
}

}  // namespace zs
