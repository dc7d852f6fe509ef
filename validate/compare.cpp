#include "validate/compare.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "core/math/srgb.h"
#include "core/render/aov.h"
#include "core/render/interrupt.h"
#include "core/render/render.h"
#include "exporters/pov/pov_exporter.h"
#include "system/povray_runner.h"
#include "validate/pov_original.h"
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

Image SrgbEncoded(const Image &img) {
    Image out = img;
    for (float &v : out.pixels) v = LinearToSrgb(v);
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
    o.afterInterrupt = true;  // a stopped compare still writes what it has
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
        // A folder of an earlier report (original.<mode>/, the rewritten scene) is replaced: a
        // rename cannot replace a folder that is not empty.
        std::error_code ignored;
        if (e.is_directory(ignored) && fs::is_directory(target, ignored))
            fs::remove_all(target, ignored);
        fs::rename(e.path(), target, ec);
        if (ec) break;
        moved.push_back(target);
    }
    if (!ec) return "";
    std::error_code ignored;
    for (const fs::path &m : moved) fs::remove_all(m, ignored);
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
        return p.verdict == "readings differ" ? 0
               : p.verdict == "zeroset wrong" ? 1
               : p.verdict == "POV-Ray wrong" ? 2
                                              : 3;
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

}  // namespace

std::string HtmlEscape(const std::string &s) {
    std::string o;
    for (char c : s) {
        if (c == '<')
            o += "&lt;";
        else if (c == '>')
            o += "&gt;";
        else if (c == '&')
            o += "&amp;";
        else if (c == '\'')
            o += "&#39;";
        else if (c == '"')
            o += "&quot;";
        else
            o += c;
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
             "<th>POV-Ray t</th><th>reference t</th><th>difference</th><th>evidence</th></tr>";
        for (const DisputedPixel &d : c.disputed)
            h << "<tr><td>" << c.name << "</td><td>" << d.x << "</td><td>" << d.y << "</td><td>"
              << d.verdict << "</td><td>" << distance(d.zerosetDepth) << "</td><td>"
              << distance(d.povrayDepth) << "</td><td>" << distance(d.referenceDepth) << "</td><td>"
              << Fmt("%.3g", d.difference) << "</td><td style='text-align:left'>"
              << HtmlEscape(d.evidence.empty() ? "reference re-trace" : d.evidence) << "</td></tr>";
        h << "</table>";
    }
    return h.str();
}

void UseOriginal(CompareOptions &o, const std::string &povPath,
                 const std::vector<std::string> &includePaths, double clock,
                 const PovImportResult &imported) {
    o.originalPov = povPath;
    o.includePaths = includePaths;
    o.clock = clock;
    o.originalSource = std::make_shared<const PovSource>(imported.source);
    o.approximations = imported.approximations;
    o.skipped = imported.skipped;
}

int CompareExitCode(CompareVerdict v) {
    switch (v) {
        case CompareVerdict::kPassed:
            return 0;
        case CompareVerdict::kFailed:
            return 1;
        case CompareVerdict::kPassedGeometryOnly:
            return 3;
        case CompareVerdict::kIncomplete:
        case CompareVerdict::kError:
            return 2;
    }
    return 2;
}

namespace {

const char *CheckStatus(const ImageCheck &c) {
    if (!c.made) return "not made";
    if (!c.counted) return c.pass ? "not counted (within)" : "not counted (over)";
    return c.pass ? "ok" : "FAIL";
}

std::string HtmlReport(const std::string &title, const CompareOutcome &out,
                       const CompareOptions &opt) {
    std::ostringstream h;
    h << "<!doctype html><html><head><meta charset='utf-8'><title>zeroset compare: "
      << HtmlEscape(title) << "</title><style>"
      << "body{font-family:sans-serif;margin:2em;background:#fafafa;color:#222}"
      << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:4px 8px;"
      << "text-align:right}th{background:#eee}.pass{color:#070;font-weight:bold}"
      << ".fail{color:#b00;font-weight:bold}.uncounted{color:#a60;font-weight:bold}"
      << "figure{display:inline-block;margin:0 1em 1em 0}"
      << "img{image-rendering:pixelated;width:" << std::max(opt.width, 320)
      << "px;border:1px solid #999}figcaption{font-size:90%}</style></head><body>";
    h << "<h1>zeroset vs POV-Ray 3.7: " << HtmlEscape(title) << "</h1>";
    const bool good = out.verdict == CompareVerdict::kPassed;
    const bool partial = out.verdict == CompareVerdict::kPassedGeometryOnly;
    h << "<p class='"
      << (good      ? "pass"
          : partial ? "uncounted"
                    : "fail")
      << "'>" << HtmlEscape(CompareVerdictLine(out)) << "</p>";
    h << "<p>" << opt.width << "&times;" << opt.height
      << ", one ray per pixel centre in both renderers, " << out.threads << " thread(s). "
      << "Geometry images from " << HtmlEscape(out.geometrySource) << ".</p>";
    h << "<h2>Summary</h2><table><tr><th>image</th><th>result</th><th>pixels compared</th>"
      << "<th>over threshold</th><th>worst</th><th>POV-Ray wrong</th><th>zeroset wrong</th>"
      << "<th>within tolerance</th><th>readings differ</th><th>unsettled</th><th>OIIO mean</th>"
      << "<th>rms</th>"
      << "<th>PSNR</th><th>max</th><th>max at</th><th>nwarn</th><th>nfail</th><th>against</th>"
      << "<th>what</th></tr>";
    for (const ImageCheck &c : out.checks) {
        const char *cls = !c.made || !c.counted ? "uncounted" : c.pass ? "pass" : "fail";
        h << "<tr><td>" << c.name << "</td><td class='" << cls << "'>" << CheckStatus(c)
          << "</td><td>" << c.pixelsCompared << "</td><td>" << c.pixelsOver << "</td><td>"
          << Fmt("%.3g", c.worst) << "</td><td>" << c.arbitration.povrayWrong << "</td><td>"
          << c.arbitration.zerosetWrong << "</td><td>" << c.arbitration.withinTolerance
          << "</td><td>" << c.arbitration.readingDiffers << "</td><td>" << c.arbitration.unsettled
          << "</td><td>" << Fmt("%.3g", c.stats.meanError) << "</td><td>"
          << Fmt("%.3g", c.stats.rmsError) << "</td><td>" << Fmt("%.1f", c.stats.psnr)
          << "</td><td>" << Fmt("%.3g", c.stats.maxError) << "</td><td>(" << c.stats.maxX << ", "
          << c.stats.maxY << ")</td><td>" << c.stats.nWarn << "</td><td>" << c.stats.nFail
          << "</td><td style='text-align:left'>" << HtmlEscape(c.against)
          << "</td><td style='text-align:left'>" << HtmlEscape(c.detail) << "</td></tr>";
    }
    h << "</table>";
    if (!out.message.empty()) h << "<p class='fail'>" << HtmlEscape(out.message) << "</p>";
    h << DisputedPixelsHtml(out.checks);
    h << "<h2>Time</h2><table><tr><th></th><th>trace (wall) s</th><th>CPU s</th></tr>"
      << "<tr><td>zeroset</td><td>" << Fmt("%.3f", out.nativeSeconds) << "</td><td>"
      << Fmt("%.3f", out.nativeCpuSeconds) << "</td></tr><tr><td>POV-Ray</td><td>"
      << Fmt("%.3f", out.povTraceSeconds) << "</td><td>" << Fmt("%.3f", out.povCpuSeconds)
      << "</td></tr><tr><td>POV-Ray / zeroset</td><td>"
      << Fmt("%.2f", out.nativeSeconds > 0 ? out.povTraceSeconds / out.nativeSeconds : 0)
      << "</td><td>"
      << Fmt("%.2f", out.nativeCpuSeconds > 0 ? out.povCpuSeconds / out.nativeCpuSeconds : 0)
      << "</td></tr><tr><td>the whole compare</td><td>" << Fmt("%.3f", out.wallSeconds)
      << "</td><td></td></tr></table>";
    auto fig = [&](const std::string &file, const char *caption) {
        h << "<figure><img src='" << file << "'><figcaption>" << caption
          << "</figcaption></figure>";
    };
    for (const ImageCheck &c : out.checks) {
        if (!c.made) continue;
        h << "<h2>" << c.name << "</h2><p>" << HtmlEscape(c.against) << ".</p>";
        const bool rt = c.name == "roundtrip";
        fig("zeroset." + c.name + ".png", rt ? "POV-Ray, zeroset's re-export" : "zeroset");
        fig("povray." + c.name + ".png", rt ? "POV-Ray, the original" : "POV-Ray");
        fig("diff." + c.name + ".png", "difference (black: none; white: at or over the threshold)");
    }
    if (!out.approximations.empty() || !out.skipped.empty()) {
        h << "<h2>What the import approximated or left out</h2><p>Geometry is exact; the beauty "
             "image lacks these, so it is shown but not counted.</p><ul>";
        for (const auto &a : out.approximations) h << "<li>" << HtmlEscape(a) << "</li>";
        for (const auto &s : out.skipped)
            h << "<li>" << HtmlEscape(s)
              << " left out (--skip-unsupported), also of POV-Ray's "
                 "geometry images</li>";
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

// The images of one POV-Ray run, or why there are none.
struct PovImage {
    Image image;
    bool made = false;
};

// One compare, in named phases (Run). Every phase can stop at the time limit or an interrupt; the
// report is then written with the checks made so far.
class CompareRun {
  public:
    CompareRun(const SceneDesc &scene, const CompareOptions &opt)
        : scene_(scene), opt_(opt), th_(opt.thresholds), w_(opt.width), h_(opt.height) {
        start_ = std::chrono::steady_clock::now();
        if (w_ > 0 && h_ > 0) {
            geometryWrong_.assign(size_t(w_) * size_t(h_), 0);
            povGeometryWrong_.assign(size_t(w_) * size_t(h_), 0);
        }
        if (opt.timeLimit > 0)
            deadline_ = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(opt.timeLimit));
        out_.approximations = opt.approximations;
        out_.skipped = opt.skipped;
    }

    CompareOutcome Run() {
        if (!PrepareFolder()) return Finish(CompareVerdict::kError);
        try {
            if (!RenderNative()) return Finish(CompareVerdict::kIncomplete);
            ChooseDepthScale();
            if (!RenderPovray())
                return Finish(stopped_ ? CompareVerdict::kIncomplete : CompareVerdict::kError);
            reference_ = std::make_unique<RenderScene>(WithSolver(scene_, ReferenceSolverName()),
                                                       ReferenceSolverName(), w_, h_);
            CheckCoverage();
            CheckDepthAndNormal();
            CheckBeauty();
            CheckRoundTrip();
        } catch (const Interrupted &e) {
            out_.interruptSignal = e.Signal();
            out_.message = e.what();
            stopped_ = true;
        }
        return Finish(Decide());
    }

  private:
    // ---- phases ----

    // A folder of our own for the work files: with --report a hidden one inside the report folder,
    // whose files move into it once all are written; else one in $TMPDIR, removed at the end.
    bool PrepareFolder() {
        std::error_code ec;
        temporary_ = opt_.reportDir.empty();
        if (temporary_) {
            const char *tmpdir = std::getenv("TMPDIR");
            const fs::path parent = tmpdir && *tmpdir ? tmpdir : "/tmp";
            dir_ = MakeTemporaryFolder(parent, "zeroset-compare-");
            if (dir_.empty()) {
                out_.message = "cannot create a temporary folder in '" + parent.string() +
                               "': " + std::strerror(errno);
                return false;
            }
        } else {
            reportDir_ = opt_.reportDir;
            createdReportDir_ = !fs::exists(reportDir_, ec);
            fs::create_directories(reportDir_, ec);
            if (ec) {
                out_.message = "cannot create the report folder '" + reportDir_.string() +
                               "': " + ec.message();
                return false;
            }
            dir_ = MakeTemporaryFolder(reportDir_, ".zeroset-tmp-report-");
            if (dir_.empty()) {
                out_.message = "cannot write in the report folder '" + reportDir_.string() +
                               "': " + std::strerror(errno);
                if (createdReportDir_) fs::remove(reportDir_, ec);
                return false;
            }
        }
        return true;
    }

    bool RenderNative() {
        const std::string solver = opt_.solver.empty() ? scene_.settings.solver : opt_.solver;
        native_ = std::make_unique<RenderScene>(scene_, solver, w_, h_);
        ro_.width = w_;
        ro_.height = h_;
        ro_.antialias = 1;
        ro_.adaptive = opt_.adaptive;
        ro_.adaptive.jitter = 0;
        ro_.maxDepth = scene_.settings.maxDepth;
        ro_.threads = opt_.threads;
        ro_.geometry = true;
        RenderOptions ro = ro_;
        ro.deadline = deadline_;
        const double cpu0 = CpuSeconds();
        nat_ = native_->Render(ro);
        out_.nativeCpuSeconds = CpuSeconds() - cpu0;
        out_.nativeSeconds = nat_.seconds;
        out_.threads = nat_.threads;
        if (nat_.stoppedAtDeadline) return Stop("zeroset rendered");
        return true;
    }

    // The depth fogs around the median covered depth (core/render/aov.h: within 1e-4 of the depth
    // from 0.07 to 8 times it), and the scale of the depth images in the report.
    void ChooseDepthScale() {
        std::vector<float> depths;
        for (size_t i = 0; i < nat_.mask.pixels.size(); ++i)
            if (nat_.mask.pixels[i] > 0) depths.push_back(nat_.depth.pixels[i]);
        double median = 1, p90 = 1;
        if (!depths.empty()) {
            auto m = depths.begin() + long(depths.size() / 2);
            std::nth_element(depths.begin(), m, depths.end());
            median = std::max(1e-6, double(*m));
            auto p = depths.begin() + long(depths.size() * 9 / 10);
            std::nth_element(depths.begin(), p, depths.end());
            p90 = *p;
        }
        fog_ = DepthFog::Around(median);
        displayDepth_ = std::max(1e-6, 1.25 * p90);
    }

    // POV-Ray's images: beauty, mask, depth, normal, and for a .pov the re-export's beauty.
    bool RenderPovray() {
        using Mode = PovExportOptions::Mode;
        const bool fromPov = !opt_.originalPov.empty();
        std::string why;
        useOriginalGeometry_ =
            fromPov && opt_.originalSource && opt_.originalSource->problem.empty();
        if (fromPov && !useOriginalGeometry_)
            why = opt_.originalSource ? opt_.originalSource->problem : "the source was not kept";
        out_.geometrySource =
            !fromPov ? "POV-Ray's render of zeroset's export of the scene"
            : useOriginalGeometry_
                ? "POV-Ray's render of the original .pov with its textures replaced by the "
                  "geometry encodings (POV-Ray evaluates every object, macro, CSG and flag)"
                : "POV-Ray's render of zeroset's re-export (the original could not be written "
                  "back: " +
                      why + ")";
        pov_["beauty"] =
            fromPov ? RenderOriginal("beauty", Mode::Beauty) : RenderExport("beauty", Mode::Beauty);
        if (!pov_["beauty"].made) return false;
        const std::pair<const char *, Mode> geometry[3] = {
            {"mask", Mode::Mask}, {"depth", Mode::Depth}, {"normal", Mode::Normal}};
        for (const auto &[name, mode] : geometry) {
            PovImage &img = pov_[name];
            img = useOriginalGeometry_ ? RenderOriginal(name, mode) : RenderExport(name, mode);
            if (!img.made) return false;
            // The witness: POV-Ray's render of zeroset's reading of the same scene.
            if (useOriginalGeometry_) {
                PovImage &w = pov_[std::string(name) + "-export"];
                w = RenderExport(std::string(name) + "-export", mode);
                if (!w.made) return false;
            }
        }
        if (fromPov) {
            pov_["roundtrip"] = RenderExport("roundtrip", Mode::Beauty);
            if (!pov_["roundtrip"].made) return false;
        }
        return true;
    }

    void CheckCoverage() {
        ImageCheck c = NewCheck("mask");
        c.pixelsCompared = w_ * h_;
        const Image povMask = TakeChannels(pov_["mask"].image, 1);
        const Image *witness = Witness("mask");
        povMask_ = Image(w_, h_, 1);
        for (int y = 0; y < h_; ++y) {
            if (!Continue("arbitrating the coverage")) return Unfinished(c);
            for (int x = 0; x < w_; ++x) {
                const int i = y * w_ + x;
                const bool n = nat_.mask.pixels[i] > 0.5f, p = povMask.pixels[i] > 0.5f;
                povMask_.pixels[i] = p ? 1.f : 0.f;
                if (n == p) continue;
                ++c.pixelsOver;
                Verdict v = Retrace(*reference_, x, y);
                // POV-Ray covers this pixel in its render of the re-export as zeroset does, not
                // as in its render of the original: the readings differ here.
                const bool readings = witness && (witness->At(x, y)[0] > 0.5f) != p;
                const bool within = v.onSilhouette, povWrong = !within && !readings && v.hit == n;
                const double dp = p ? PovDepth(i) : kNaN;
                const char *overruled = povWrong
                                            ? InsideOverrules(v, x, y, th_.depthRelative * v.depth,
                                                              dp, PovDepthWindow(i, dp))
                                            : nullptr;
                const char *verdict =
                    Classify(c.arbitration, x, y, within, readings, povWrong, overruled);
                AddDisputed(c.disputed, {x, y, verdict, overruled ? overruled : "",
                                         n ? double(nat_.depth.pixels[i]) : kNaN, dp,
                                         v.hit ? v.depth : kNaN, 1.0});
            }
        }
        KeepWorstDisputed(c.disputed);
        c.stats = CompareImages(nat_.mask, povMask_, 0.5f, 0.5f);
        c.worst = double(c.pixelsOver) / (w_ * h_);
        // Pixels where the reference shows POV-Ray wrong (holes of an underestimated
        // max_gradient, a lost root) are its error, not zeroset's.
        const int unexplained = c.pixelsOver - c.arbitration.povrayWrong;
        c.pass = double(unexplained) / (w_ * h_) <= th_.maskFraction &&
                 c.arbitration.zerosetWrong == 0 && c.arbitration.readingDiffers == 0;
        c.detail = "coverage differs on at most " + Fmt("%g", th_.maskFraction * 100) +
                   "% of pixels besides those where the reference shows POV-Ray wrong, on none "
                   "where it sides with POV-Ray" +
                   (witness ? ", and on none where POV-Ray's renders of the original and of the "
                              "re-export differ"
                            : "");
        Keep(c, nat_.mask, povMask_, DifferenceHeatMap(nat_.mask, povMask_, 1));
    }

    void CheckDepthAndNormal() {
        ImageCheck depth = NewCheck("depth"), normal = NewCheck("normal");
        const Image &povNormal = pov_["normal"].image;
        const Image *depthWitness = Witness("depth"), *normalWitness = Witness("normal");
        Image natDepth(w_, h_, 1), povDepth(w_, h_, 1),
            natNormal = EncodeNormalImage(nat_.normal, nat_.mask);
        Image povNormalShown(w_, h_, 3);
        int saturated = 0;
        for (int i = 0; i < w_ * h_; ++i) {
            if (i % w_ == 0 && !Continue("arbitrating the depth and normal images")) {
                Unfinished(depth);
                return Unfinished(normal);
            }
            const bool n = nat_.mask.pixels[i] > 0.5f, p = povMask_.pixels[i] > 0;
            if (n) natDepth.pixels[i] = EncodeDepth(nat_.depth.pixels[i], displayDepth_);
            double step = 0;
            const double dp =
                p ? DecodeFogDepth(pov_["depth"].image.At(i % w_, i / w_), fog_, &step) : kNaN;
            if (p) {
                povDepth.pixels[i] = std::isfinite(dp) ? EncodeDepth(dp, displayDepth_) : 1.f;
                for (int k = 0; k < 3; ++k)
                    povNormalShown.pixels[i * 3 + k] = povNormal.pixels[i * 3 + k];
            }
            if (!n || !p) continue;
            const int x = i % w_, y = i / w_;
            const double dn = nat_.depth.pixels[i];
            const bool depthKnown = std::isfinite(dp) && std::isfinite(step);
            if (!depthKnown) ++saturated;
            if (depthKnown) ++depth.pixelsCompared;
            ++normal.pixelsCompared;
            const double rel = std::abs(dn - dp) / std::max(dn, 1e-12);
            if (depthKnown) depth.worst = std::max(depth.worst, rel);
            const Vec3 nn{nat_.normal.pixels[i * 3], nat_.normal.pixels[i * 3 + 1],
                          nat_.normal.pixels[i * 3 + 2]};
            const Vec3 np = DecodeNormal(&povNormal.pixels[i * 3]);
            const double angle = AngleDegrees(nn, np);
            normal.worst = std::max(normal.worst, angle);
            // POV-Ray's depth is quantised: one step and a half of its 16 bits is noise.
            const double depthTolerance = std::max(th_.depthRelative * dn, 1.5 * step);
            const bool depthOver = depthKnown && std::abs(dn - dp) > depthTolerance;
            const bool normalOver = angle > th_.normalDegrees;
            // Both renderers' normal images face the camera, so they cannot show a normal that
            // points into its object; zeroset's outward normal is checked against Inside().
            const bool reversed = NormalPointsInside(x, y);
            if (!depthOver && !normalOver && !reversed) continue;
            const Verdict v = Retrace(*reference_, x, y);
            if (depthOver) {
                ++depth.pixelsOver;
                const double en = std::abs(dn - v.depth), ep = std::abs(dp - v.depth);
                bool readings = false;
                if (depthWitness) {
                    // POV-Ray's depth of the re-export against its depth of the original.
                    double we;
                    const double de = DecodeFogDepth(depthWitness->At(x, y), fog_, &we);
                    readings =
                        !(std::abs(de - dp) <= std::max(th_.depthRelative * dp, 1.5 * (step + we)));
                }
                const bool within = v.onSilhouette || !v.hit ||
                                    (!readings && en <= depthTolerance && ep <= depthTolerance);
                const bool povWrong = !readings && en <= depthTolerance && ep > depthTolerance;
                const char *overruled =
                    povWrong && !within
                        ? InsideOverrules(v, x, y, depthTolerance / 2, dp, depthTolerance)
                        : nullptr;
                const char *verdict =
                    Classify(depth.arbitration, x, y, within, readings, povWrong, overruled);
                AddDisputed(depth.disputed, {x, y, verdict, overruled ? overruled : "", dn, dp,
                                             v.hit ? v.depth : kNaN, rel});
            }
            if (reversed) {
                ++normal.pixelsOver;
                const char *why = "Inside(): zeroset's outward normal points into its primitive";
                Classify(normal.arbitration, x, y, false, false, false, why);
                AddDisputed(normal.disputed,
                            {x, y, "zeroset wrong", why, dn, dp, v.hit ? v.depth : kNaN, 180});
            } else if (normalOver) {
                ++normal.pixelsOver;
                const double an = AngleDegrees(nn, v.normal), ap = AngleDegrees(np, v.normal);
                const bool readings =
                    normalWitness && AngleDegrees(DecodeNormal(&normalWitness->pixels[i * 3]), np) >
                                         th_.normalDegrees;
                const bool within =
                    v.onSilhouette || !v.hit ||
                    (!readings && an <= th_.normalDegrees && ap <= th_.normalDegrees);
                const bool povWrong =
                    !readings && an <= th_.normalDegrees && ap > th_.normalDegrees;
                const char *overruled = nullptr;
                if (povWrong && !within) {
                    overruled = InsideOverrules(v, x, y, depthTolerance / 2, depthKnown ? dp : kNaN,
                                                depthTolerance);
                    // The normal from crossings of neighbouring rays (retrace.h), where they
                    // give one: zeroset's must agree with it too.
                    const auto byInside =
                        NormalFromInside(*reference_, x, y, v, th_.normalDegrees / 4);
                    if (!overruled && byInside && AngleDegrees(nn, *byInside) > th_.normalDegrees)
                        overruled =
                            "Inside(): the normal from neighbouring rays' crossings is "
                            "not zeroset's";
                }
                const char *verdict =
                    Classify(normal.arbitration, x, y, within, readings, povWrong, overruled);
                AddDisputed(normal.disputed, {x, y, verdict, overruled ? overruled : "", dn, dp,
                                              v.hit ? v.depth : kNaN, angle});
            }
        }
        KeepWorstDisputed(depth.disputed);
        KeepWorstDisputed(normal.disputed);
        depth.stats = CompareImages(natDepth, povDepth, 1e-3f, 5e-4f);
        normal.stats = CompareImages(natNormal, povNormalShown, 1e-3f, 5e-4f);
        depth.pass =
            depth.arbitration.zerosetWrong == 0 && depth.arbitration.readingDiffers == 0 &&
            depth.pixelsOver == depth.arbitration.povrayWrong + depth.arbitration.withinTolerance;
        depth.detail = "depth along the ray within " + Fmt("%g", th_.depthRelative) +
                       " relative (or 1.5 steps of POV-Ray's 16-bit fog encoding, fogs at " +
                       Fmt("%.4g", fog_.distance[0]) + ", " + Fmt("%.4g", fog_.distance[1]) + ", " +
                       Fmt("%.4g", fog_.distance[2]) +
                       ") where both cover, except where the reference shows POV-Ray wrong or a "
                       "silhouette" +
                       (saturated ? "; " + std::to_string(saturated) +
                                        " pixels beyond the fogs' reach not compared"
                                  : "");
        normal.pass =
            normal.arbitration.zerosetWrong == 0 && normal.arbitration.readingDiffers == 0;
        normal.detail =
            "normals within " + Fmt("%g", th_.normalDegrees) +
            " degrees where both cover, except where the reference shows POV-Ray wrong or a "
            "silhouette; zeroset's outward normals point out of their objects (Inside())";
        Keep(depth, natDepth, povDepth,
             DifferenceHeatMap(natDepth, povDepth, float(th_.depthRelative)));
        Keep(normal, natNormal, povNormalShown,
             DifferenceHeatMap(natNormal, povNormalShown, float(Radians(th_.normalDegrees) / kPi)));
    }

    // Beauty, compared as a person sees it: both sRGB-encoded. From a .pov, POV-Ray's image is its
    // render of the original file.
    // POV-Ray's 16-bit linear file holds a gamma-off scene's values unencoded: what it shows is
    // those values, the sRGB encoding of their decoding.
    Image PovShown(const Image &raw) const {
        if (!scene_.settings.gammaOff) return SrgbEncoded(raw);
        Image out = raw;
        for (float &v : out.pixels) v = std::clamp(v, 0.f, 1.f);
        return out;
    }

    void CheckBeauty() {
        const Image natB = SrgbEncoded(nat_.beauty),
                    povB = PovShown(TakeChannels(pov_["beauty"].image, 3));
        const bool approximated = !opt_.approximations.empty() || !opt_.skipped.empty();
        ImageCheck c = BeautyCheck("beauty", natB, povB, !approximated);
        if (c.made) Keep(c, natB, povB, DifferenceHeatMap(natB, povB, float(th_.beautyPixel)));
    }

    // The import and export round trip, without zeroset's renderer: POV-Ray's render of the
    // original against its render of the re-export.
    void CheckRoundTrip() {
        if (opt_.originalPov.empty()) return;
        const Image exportB = PovShown(TakeChannels(pov_["roundtrip"].image, 3));
        const Image originalB = PovShown(TakeChannels(pov_["beauty"].image, 3));
        const bool approximated = !opt_.approximations.empty() || !opt_.skipped.empty();
        ImageCheck c = BeautyCheck("roundtrip", exportB, originalB, !approximated);
        c.against =
            "POV-Ray's render of the original .pov against its render of zeroset's re-export";
        if (c.made)
            Keep(c, exportB, originalB,
                 DifferenceHeatMap(originalB, exportB, float(th_.beautyPixel)));
    }

    CompareVerdict Decide() {
        bool failed = false, uncounted = false, missing = stopped_;
        for (const ImageCheck &c : out_.checks) {
            if (!c.made)
                missing = true;
            else if (!c.counted)
                uncounted = true;
            else if (!c.pass)
                failed = true;
        }
        if (failed) return CompareVerdict::kFailed;
        if (missing) return CompareVerdict::kIncomplete;
        return uncounted ? CompareVerdict::kPassedGeometryOnly : CompareVerdict::kPassed;
    }

    // Writes the report (with --report; also when stopped, with the checks made, but not after
    // an error, which leaves the report folder as it was) and fills in the outcome.
    CompareOutcome Finish(CompareVerdict verdict) {
        out_.verdict = verdict;
        out_.exitCode = CompareExitCode(verdict);
        out_.wallSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        // The report's order: beauty first, then the geometry, then the round trip.
        static const char *kOrder[] = {"beauty", "mask", "depth", "normal", "roundtrip"};
        auto rank = [](const ImageCheck &c) {
            return int(std::find(std::begin(kOrder), std::end(kOrder), c.name) -
                       std::begin(kOrder));
        };
        std::stable_sort(
            out_.checks.begin(), out_.checks.end(),
            [&](const ImageCheck &a, const ImageCheck &b) { return rank(a) < rank(b); });
        if (!temporary_ && !dir_.empty() && verdict != CompareVerdict::kError) {
            std::string err;
            for (const auto &[file, img, srgb] : reportImages_)
                WriteReportImage(dir_ / file, img, srgb, &err);
            if (err.empty())
                err = WriteTextFile(dir_ / "report.html", HtmlReport(scene_.path, out_, opt_));
            if (err.empty()) err = MoveReport(dir_, reportDir_);
            if (!err.empty()) {
                out_.verdict = CompareVerdict::kError;
                out_.exitCode = 2;
                out_.message = "the report was not written: " + Shown(err);
            } else {
                out_.reportPath = (reportDir_ / "report.html").string();
                createdReportDir_ = false;  // it has a report now: kept
            }
        }
        Cleanup();
        return out_;
    }

    // ---- POV-Ray runs ----

    // The beauty images are antialiased as zeroset's is; the geometry images never.
    PovRunOptions RunOptions(PovExportOptions::Mode mode) const {
        PovRunOptions po;
        if (mode == PovExportOptions::Mode::Beauty) po.adaptive = ro_.adaptive;
        po.linear16 = true;
        po.threads = nat_.threads;
        po.executable = opt_.povray;
        po.timeoutSeconds = RemainingSeconds();
        return po;
    }

    // POV-Ray on zeroset's export of the scene (`name` names the files).
    PovImage RenderExport(const std::string &name, PovExportOptions::Mode mode) {
        PovExportOptions eo;
        eo.mode = mode;
        eo.width = w_;
        eo.height = h_;
        eo.depthFog = fog_;
        std::string pov;
        try {
            pov = ExportPov(scene_, eo);
        } catch (const SceneError &e) {
            out_.message = std::string("the scene cannot be exported to POV-Ray: ") + e.what();
            return {};
        }
        const fs::path povFile = dir_ / ("scene." + name + ".pov");
        if (std::string err = WriteTextFile(povFile, pov); !err.empty()) {
            out_.message = Shown(err);
            return {};
        }
        return RunAndRead(povFile.string(), name, RunOptions(mode),
                          mode == PovExportOptions::Mode::Beauty && opt_.originalPov.empty());
    }

    // POV-Ray on the original .pov: as it is for the beauty image, else written back with the
    // geometry encoding (validate/pov_original.h), in a folder of its own (POV-Ray finds the
    // rewritten includes there first).
    PovImage RenderOriginal(const std::string &name, PovExportOptions::Mode mode) {
        PovRunOptions po = RunOptions(mode);
        po.includePaths = opt_.includePaths;
        if (opt_.clock != 0) po.extraArgs.push_back("+K" + Fmt("%.17g", opt_.clock));
        std::string scene = opt_.originalPov;
        const fs::path work = dir_ / ("original." + name);
        std::error_code ec;
        fs::create_directories(work, ec);
        po.workDir = work.string();
        if (mode != PovExportOptions::Mode::Beauty) {
            std::string err;
            scene = WriteOriginalForGeometry(*opt_.originalSource, mode, fog_, work, &err);
            if (scene.empty()) {
                out_.message =
                    "the original cannot be written back for the " + name + " image: " + Shown(err);
                return {};
            }
            // The original's folder, for the includes and images that were not rewritten.
            po.includePaths.insert(po.includePaths.begin(),
                                   fs::absolute(opt_.originalPov, ec).parent_path().string());
        }
        return RunAndRead(scene, name, po, mode == PovExportOptions::Mode::Beauty);
    }

    PovImage RunAndRead(const std::string &povFile, const std::string &name,
                        const PovRunOptions &po, bool timesTheTrace) {
        const fs::path png = dir_ / ("povray." + name + ".raw.png");
        if (!Continue("starting POV-Ray")) return {};
        PovRunResult r = RunPovray(povFile, png.string(), w_, h_, po);
        if (r.status == PovRunResult::Status::TimedOut) {
            Stop("POV-Ray rendered the " + name + " image");
            return {};
        }
        if (!r.Ok()) {
            out_.message = "POV-Ray could not render the " + name + " image: " + r.message;
            return {};
        }
        for (const auto &warning : r.warnings) out_.povWarnings.push_back(name + ": " + warning);
        if (timesTheTrace) {
            out_.povTraceSeconds = r.traceSeconds;
            out_.povCpuSeconds = r.traceCpuSeconds;
            out_.povWallSeconds = r.wallSeconds;
        }
        PovImage img;
        std::string err;
        if (!ReadImage(png.string(), &img.image, &err)) {
            out_.message = "cannot read POV-Ray's " + name + " image: " + err;
            return {};
        }
        if (std::string bad = WrongSize(img.image, w_, h_); !bad.empty()) {
            out_.message = "POV-Ray's " + name + " image " + bad;
            return {};
        }
        img.made = true;
        return img;
    }

    // ---- helpers ----

    ImageCheck NewCheck(const std::string &name) {
        ImageCheck c;
        c.name = name;
        c.against = useOriginalGeometry_ || opt_.originalPov.empty()
                        ? (opt_.originalPov.empty() ? "POV-Ray's render of zeroset's export"
                                                    : "POV-Ray's render of the original .pov")
                        : "POV-Ray's render of zeroset's re-export";
        if (name == "beauty" && !opt_.originalPov.empty())
            c.against = "POV-Ray's render of the original .pov";
        return c;
    }

    ImageCheck BeautyCheck(const char *name, const Image &a, const Image &b, bool counted) {
        ImageCheck c = NewCheck(name);
        c.pixelsCompared = w_ * h_;
        c.counted = counted;
        c.stats = CompareImages(a, b, float(th_.beautyPixel), float(th_.beautyPixel) / 2);
        c.pixelsOver = int(c.stats.nFail);
        c.worst = c.stats.maxError;
        // The failing pixels are shaded again with the reference solver. The reference shades
        // with zeroset's own model, so its agreeing with zeroset shows only that zeroset's
        // solvers did not change the pixel, not that POV-Ray's picture is wrong: a pixel is left
        // out of the pass test as POV-Ray's error only where a geometry check showed POV-Ray's
        // hit wrong there too (a hole, a lost root); where the reference agrees with zeroset
        // and nothing shows POV-Ray wrong, the pixel is unsettled and counts. The round trip
        // (POV-Ray against POV-Ray) and uncounted checks are not arbitrated.
        const bool arbitrate = counted && std::string_view(name) == "beauty";
        double errorSum = 0;
        for (int y = 0; y < h_; ++y) {
            if (!Continue(std::string("arbitrating the ") + name + " image")) {
                Unfinished(c);
                return c;
            }
            for (int x = 0; x < w_; ++x) {
                const float *pa = a.At(x, y), *pb = b.At(x, y);
                const float d = std::max(
                    {std::abs(pa[0] - pb[0]), std::abs(pa[1] - pb[1]), std::abs(pa[2] - pb[2])});
                const double meanHere =
                    (std::abs(pa[0] - pb[0]) + std::abs(pa[1] - pb[1]) + std::abs(pa[2] - pb[2])) /
                    3;
                if (d <= th_.beautyPixel || !arbitrate) {
                    errorSum += meanHere;
                    continue;
                }
                const size_t i = size_t(y) * w_ + x;
                const RGB ref = reference_->RenderPixel(
                    x, y, ro_, !nat_.supersampled.empty() && nat_.supersampled[i]);
                const float r[3] = {LinearToSrgb(float(ref.r)), LinearToSrgb(float(ref.g)),
                                    LinearToSrgb(float(ref.b))};
                float en = 0, ep = 0;
                for (int k = 0; k < 3; ++k) {
                    en = std::max(en, std::abs(pa[k] - r[k]));
                    ep = std::max(ep, std::abs(pb[k] - r[k]));
                }
                // Not where a geometry check found zeroset wrong: the reference re-shades
                // zeroset's reading with zeroset's shapes, which agree with zeroset's errors.
                const bool geometryWrong = geometryWrong_[i] != 0;
                if (en <= th_.beautyPixel && ep > th_.beautyPixel && !geometryWrong &&
                    povGeometryWrong_[i]) {
                    ++c.arbitration.povrayWrong;
                    continue;
                }
                if (!geometryWrong && CoincidentSurfaces(x, y)) {
                    // Two objects' surfaces meet at the pixel's hit: which one a renderer shows
                    // is rounding, and either is right.
                    ++c.arbitration.withinTolerance;
                    continue;
                }
                errorSum += meanHere;
                if ((en > th_.beautyPixel && ep <= th_.beautyPixel) || geometryWrong)
                    ++c.arbitration.zerosetWrong;
                else
                    ++c.arbitration.unsettled;
            }
        }
        const int excused =
            c.arbitration.povrayWrong + (arbitrate ? c.arbitration.withinTolerance : 0);
        const int countedPixels = w_ * h_ - excused;
        const double mean = countedPixels > 0 ? errorSum / countedPixels : 0;
        c.pass = !c.stats.error && mean <= th_.beautyMean &&
                 double(c.stats.nFail - excused) / (w_ * h_) <= th_.beautyFraction;
        c.detail =
            "sRGB mean error at most " + Fmt("%g", th_.beautyMean) + ", at most " +
            Fmt("%g", th_.beautyFraction * 100) + "% of pixels over " + Fmt("%g", th_.beautyPixel) +
            (counted && arbitrate
                 ? ", leaving out pixels where a geometry check shows POV-Ray's hit wrong and "
                   "pixels on coincident surfaces (two objects' surfaces at the hit)"
             : counted
                 ? ""
                 : "; not counted: the import approximated the appearance at " +
                       std::to_string(opt_.approximations.size()) + " place(s) and left out " +
                       std::to_string(opt_.skipped.size()) + " object(s), listed below");
        return c;
    }

    // POV-Ray's render of zeroset's re-export in a geometry mode, for a .pov whose geometry images
    // come from the original; else null.
    const Image *Witness(const std::string &name) {
        auto it = pov_.find(name + "-export");
        return it != pov_.end() && it->second.made ? &it->second.image : nullptr;
    }

    // Do two objects' surfaces cross the pixel's camera ray within the depth tolerance of its hit
    // (by Inside() alone)?
    bool CoincidentSurfaces(int x, int y) const {
        const Ray r = native_->GetCamera().GenerateRay(x + 0.5, y + 0.5);
        const std::optional<SurfaceInteraction> hit = native_->FirstHit(r);
        if (!hit) return false;
        const Vec3 d = hit->p - r.o;
        const double e = std::max(th_.depthRelative, 1e-9);
        return native_->SurfacesBetween(r.o + d * (1 - e), r.o + d * (1 + e)) >= 2;
    }

    // Does zeroset's outward normal at pixel (x, y)'s hit point into the primitive it belongs to?
    // By Inside() alone (RenderScene::NormalOrientation): never for an undecided pixel.
    bool NormalPointsInside(int x, int y) const {
        return native_->NormalOrientation(native_->GetCamera().GenerateRay(x + 0.5, y + 0.5)) < 0;
    }

    // Counts one disputed pixel in `a`: on a silhouette (within tolerance), where the readings
    // differ, where the reference shows POV-Ray wrong, else zeroset wrong. Returns the verdict.
    const char *Classify(Arbitration &a, int x, int y, bool within, bool readingsDiffer,
                         bool povWrong, const char *overruled) {
        if (within) {
            ++a.withinTolerance;
            return "within tolerance";
        }
        if (readingsDiffer) {
            geometryWrong_[size_t(y) * w_ + x] = 1;
            ++a.readingDiffers;
            return "readings differ";
        }
        if (povWrong && !overruled) {
            povGeometryWrong_[size_t(y) * w_ + x] = 1;
            ++a.povrayWrong;
            return "POV-Ray wrong";
        }
        if (overruled) ++a.insideOverruled;
        geometryWrong_[size_t(y) * w_ + x] = 1;
        ++a.zerosetWrong;
        return "zeroset wrong";
    }

    // Before the reference's answer blames POV-Ray, Inside() must agree (Arbitration): the
    // reference's hit lies within `halfWidth` of a surface, and POV-Ray's hit at `povDepth` (NaN:
    // none or unknown), if nearer than the reference's by more than `povHalfWidth`, does not.
    // Returns why it overrules the reference, or null.
    const char *InsideOverrules(const Verdict &v, int x, int y, double halfWidth, double povDepth,
                                double povHalfWidth) const {
        // Where POV-Ray's depth is unknown (beyond its fogs) the tolerance is infinite: the
        // reference is held to the relative one.
        if (!(halfWidth < kInf)) halfWidth = th_.depthRelative * v.depth;
        if (v.hit && !CrossingNear(*reference_, x, y, v.depth, halfWidth))
            return "Inside(): the hit zeroset and the reference agree on is not on a surface";
        if (std::isfinite(povDepth) && povHalfWidth > 0 && povHalfWidth < kInf &&
            (!v.hit || povDepth < v.depth - povHalfWidth) &&
            CrossingNear(*reference_, x, y, povDepth, povHalfWidth))
            return "Inside(): POV-Ray's nearer hit is on a surface";
        return nullptr;
    }

    // How far POV-Ray's decoded depth at pixel i may be from the surface it hit: its fog
    // quantisation and the depth tolerance.
    double PovDepthWindow(int i, double povDepth) {
        if (!std::isfinite(povDepth)) return 0;
        double step;
        DecodeFogDepth(pov_["depth"].image.At(i % w_, i / w_), fog_, &step);
        return std::isfinite(step) ? std::max(th_.depthRelative * povDepth, 1.5 * step) : 0;
    }

    // POV-Ray's depth at pixel i (for the disputed-pixel tables), NaN if unknown.
    double PovDepth(int i) {
        double step;
        const double d = DecodeFogDepth(pov_["depth"].image.At(i % w_, i / w_), fog_, &step);
        return std::isfinite(d) ? d : kNaN;
    }

    void Keep(ImageCheck &c, const Image &ours, const Image &theirs, const Image &diff) {
        const bool srgb = c.name == "beauty" || c.name == "roundtrip";
        reportImages_.push_back({"zeroset." + c.name + ".png", ours, srgb});
        reportImages_.push_back({"povray." + c.name + ".png", theirs, srgb});
        reportImages_.push_back({"diff." + c.name + ".png", diff, false});
        out_.checks.push_back(std::move(c));
    }

    void Unfinished(ImageCheck &c) {
        c.made = false;
        c.pass = false;
        c.detail = "not made: " + out_.message;
        out_.checks.push_back(c);
    }

    // False, with the outcome marked as stopped, once the time limit has passed; throws
    // Interrupted on SIGINT/SIGTERM (Run catches it and writes the report).
    bool Continue(const std::string &doing) {
        ThrowIfInterrupted(doing);
        if (stopped_) return false;
        if (deadline_ && std::chrono::steady_clock::now() > *deadline_) return Stop(doing);
        return true;
    }

    bool Stop(const std::string &doing) {
        stopped_ = true;
        if (out_.message.empty())
            out_.message =
                "stopped at the time limit of " + Fmt("%g", opt_.timeLimit) + " s while " + doing;
        return false;
    }

    double RemainingSeconds() const {
        if (!deadline_) return 0;
        return std::max(
            0.001,
            std::chrono::duration<double>(*deadline_ - std::chrono::steady_clock::now()).count());
    }

    // A file named in a message as the user asked for it, not by the staging folder's name.
    std::string Shown(std::string message) const {
        if (temporary_) return message;
        for (size_t at; (at = message.find(dir_.string())) != std::string::npos;)
            message.replace(at, dir_.string().size(), reportDir_.string());
        return message;
    }

    void Cleanup() {
        std::error_code ec;
        if (!dir_.empty()) fs::remove_all(dir_, ec);
        if (createdReportDir_) fs::remove(reportDir_, ec);  // only if empty
        dir_.clear();
    }

    const SceneDesc &scene_;
    const CompareOptions &opt_;
    const CompareThresholds &th_;
    const int w_, h_;
    std::chrono::steady_clock::time_point start_;
    std::optional<std::chrono::steady_clock::time_point> deadline_;
    fs::path dir_, reportDir_;
    bool temporary_ = true, createdReportDir_ = false, stopped_ = false;
    bool useOriginalGeometry_ = false;
    std::unique_ptr<RenderScene> native_, reference_;
    // Pixels a geometry check counted as zeroset wrong or as readings that differ: the beauty
    // check does not excuse them as POV-Ray's error.
    std::vector<char> geometryWrong_;
    // Pixels a geometry check showed POV-Ray wrong at (confirmed by Inside()): the only beauty
    // disagreements the arbitration may lay at POV-Ray's door.
    std::vector<char> povGeometryWrong_;
    RenderOptions ro_;
    RenderResult nat_;
    DepthFog fog_;
    double displayDepth_ = 1;
    std::map<std::string, PovImage> pov_;
    Image povMask_;
    struct ReportImage {
        std::string file;
        Image image;
        bool srgb;
    };
    std::vector<ReportImage> reportImages_;
    CompareOutcome out_;
};

}  // namespace

CompareOutcome CompareWithPovray(const SceneDesc &scene, const CompareOptions &opt) {
    CompareRun run(scene, opt);
    CompareOutcome out = run.Run();
    if (out.interruptSignal)
        throw Interrupted(
            out.interruptSignal,
            out.message + (out.reportPath.empty() ? "" : "; the report so far: " + out.reportPath));
    return out;
}

std::string CompareVerdictLine(const CompareOutcome &out) {
    auto overOf = [&](const char *name) {
        for (const ImageCheck &c : out.checks)
            if (c.name == name && c.made) return std::to_string(c.pixelsOver);
        return std::string("?");
    };
    switch (out.verdict) {
        case CompareVerdict::kPassed:
            return "PASS";
        case CompareVerdict::kPassedGeometryOnly:
            return "PASS on geometry only (beauty not counted: " + overOf("beauty") +
                   " pixels over; " + std::to_string(out.approximations.size()) +
                   " appearance approximation(s), " + std::to_string(out.skipped.size()) +
                   " object(s) left out)";
        case CompareVerdict::kFailed: {
            std::string failed;
            for (const ImageCheck &c : out.checks)
                if (c.made && c.counted && !c.pass) failed += (failed.empty() ? "" : ", ") + c.name;
            return "FAIL (" + failed + ")";
        }
        case CompareVerdict::kIncomplete:
            return "INCOMPLETE (" + out.message + ")";
        case CompareVerdict::kError:
            return "ERROR (" + out.message + ")";
    }
    return "";
}

std::string FormatCompareSummary(const std::string &sceneName, const CompareOutcome &out) {
    std::ostringstream s;
    s << "compare " << sceneName << ": " << CompareVerdictLine(out) << "\n";
    s << "  geometry from " << out.geometrySource << "\n";
    char line[256];
    std::snprintf(line, sizeof line, "  %-9s %-20s %9s %9s %10s %8s %8s %8s %8s %9s\n", "image", "",
                  "compared", "over", "worst", "pov-bad", "zs-bad", "in-tol", "reading",
                  "unsettled");
    s << line;
    for (const ImageCheck &c : out.checks) {
        std::snprintf(line, sizeof line, "  %-9s %-20s %9d %9d %10.3g %8d %8d %8d %8d %9d\n",
                      c.name.c_str(), CheckStatus(c), c.pixelsCompared, c.pixelsOver, c.worst,
                      c.arbitration.povrayWrong, c.arbitration.zerosetWrong,
                      c.arbitration.withinTolerance, c.arbitration.readingDiffers,
                      c.arbitration.unsettled);
        s << line;
    }
    std::snprintf(line, sizeof line,
                  "  time: zeroset %.3f s (CPU %.3f s), POV-Ray trace %.3f s (CPU %.3f s), "
                  "POV-Ray/zeroset %.2fx wall, %.2fx CPU, %d thread(s); the whole compare %.1f s\n",
                  out.nativeSeconds, out.nativeCpuSeconds, out.povTraceSeconds, out.povCpuSeconds,
                  out.nativeSeconds > 0 ? out.povTraceSeconds / out.nativeSeconds : 0,
                  out.nativeCpuSeconds > 0 ? out.povCpuSeconds / out.nativeCpuSeconds : 0,
                  out.threads, out.wallSeconds);
    s << line;
    if (!out.reportPath.empty()) s << "  report: " << out.reportPath << "\n";
    return s.str();
}

}  // namespace zs
