#include "validate/blender_compare.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <thread>

#include "core/format.h"
#include "validate/retrace.h"
#include "validate/svg_plot.h"

namespace zs {

namespace {

constexpr double kNoEdge = std::numeric_limits<double>::infinity();

bool Covered(const BlenderPasses &p, int x, int y) { return p.combined.At(x, y)[3] > 0.5f; }

// The point at planar depth d on the ray through (px, py).
Point3 PointAtDepth(const Camera &cam, double px, double py, double d) {
    Ray r = cam.GenerateRay(px, py);
    return r.o + r.d * (d / Dot(r.d, Normalize(cam.Direction())));
}

// The width of pixel (x, y) in scene units at planar depth d.
double Footprint(const Camera &cam, int x, int y, double d) {
    return Distance(PointAtDepth(cam, x + 0.5, y + 0.5, d), PointAtDepth(cam, x + 1.5, y + 0.5, d));
}

// Blender's normal axes (x, z, y of zeroset's; the swap is its own inverse).
Vec3 FromBlenderAxes(const float *n) { return {n[0], n[2], n[1]}; }

bool RefHit(const RenderScene &ref, double px, double py) {
    return ref.FirstHit(ref.GetCamera().GenerateRay(px, py)).has_value();
}

// Pixels from the centre of (x, y) to the exact silhouette (see CoverageDispute::edgeDistance).
double EdgeDistance(const RenderScene &ref, const BlenderPasses &exact, int x, int y,
                    bool refHitHere, int radius) {
    const int w = exact.combined.width, h = exact.combined.height;
    const bool here = Covered(exact, x, y);
    // The nearest pixels zeroset covers the other way, up to a few at (nearly) the same distance:
    // the silhouette may lie closer along one of them than along the nearest.
    struct Candidate {
        double d;
        int u, v;
    };
    std::vector<Candidate> cands;
    for (int v = std::max(0, y - radius); v <= std::min(h - 1, y + radius); ++v)
        for (int u = std::max(0, x - radius); u <= std::min(w - 1, x + radius); ++u) {
            if (Covered(exact, u, v) == here) continue;
            double d = std::hypot(u - x, v - y);
            if (d <= radius) cands.push_back({d, u, v});
        }
    if (cands.empty()) return kNoEdge;
    std::sort(cands.begin(), cands.end(), [](const Candidate &a, const Candidate &b) {
        return a.d < b.d || (a.d == b.d && (a.v < b.v || (a.v == b.v && a.u < b.u)));
    });
    const double dMin = cands[0].d;
    double best = kNoEdge;
    for (size_t i = 0; i < cands.size() && i < 3 && cands[i].d <= dMin + 0.5; ++i) {
        const Candidate &c = cands[i];
        const double x0 = x + 0.5, y0 = y + 0.5, dx = c.u - x, dy = c.v - y;
        if (RefHit(ref, x0 + dx, y0 + dy) == refHitHere) {
            // The reference sees no change at the far centre: the crossing is not bracketed, and
            // the far centre itself is the bound zeroset's image gives.
            best = std::min(best, c.d);
            continue;
        }
        // Bisect the crossing to 1/1024 of the segment (a few thousandths of a pixel); each step
        // is a reference trace, the slow part of the comparison.
        double lo = 0, hi = 1;
        for (int k = 0; k < 10; ++k) {
            double mid = (lo + hi) / 2;
            (RefHit(ref, x0 + mid * dx, y0 + mid * dy) == refHitHere ? lo : hi) = mid;
        }
        best = std::min(best, hi * c.d);
    }
    return best;
}

template <typename F>
void ParallelFor(int n, int threads, F &&f) {
    threads = threads > 0 ? threads : int(std::thread::hardware_concurrency());
    threads = std::clamp(threads, 1, std::max(1, n));
    std::atomic<int> next{0};
    auto work = [&]() {
        for (int i; (i = next.fetch_add(1)) < n;) f(i);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto &t : pool) t.join();
}

const char *SupportName(Support s) {
    return s == Support::Exact ? "zeroset" : s == Support::Other ? "blender" : "undecided";
}

}  // namespace

BlenderComparison CompareWithBlender(const SceneDesc &scene, const BlenderPasses &exact,
                                     const BlenderPasses &other, const BlenderCompareOptions &opt) {
    BlenderComparison c;
    const int w = exact.combined.width, h = exact.combined.height;
    c.width = w;
    c.height = h;
    c.cellSize = opt.cellSize;
    if (w == 0 || h == 0 || other.combined.width != w || other.combined.height != h ||
        exact.depth.width != w || other.depth.width != w) {
        c.error = "the images differ in size (or lack a pass): zeroset " + std::to_string(w) + "x" +
                  std::to_string(h) + ", Blender " + std::to_string(other.combined.width) + "x" +
                  std::to_string(other.combined.height);
        return c;
    }
    const bool exactNormals = exact.normal.width == w && exact.normal.height == h;
    c.referenceSolver = ReferenceSolverName();
    RenderScene ref(WithSolver(scene, c.referenceSolver), c.referenceSolver, w, h);
    const Camera &cam = ref.GetCamera();

    // Sizes, coverage counts, and the pixels in dispute.
    Bounds3 box;
    bool any = false;
    std::vector<int> disputed;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool e = Covered(exact, x, y), o = Covered(other, x, y);
            c.exactCovered += e;
            c.otherCovered += o;
            if (e) {
                Point3 p = PointAtDepth(cam, x + 0.5, y + 0.5, exact.depth.At(x, y)[0]);
                box = any ? Union(box, p) : Bounds3(p, p);
                any = true;
            }
            if (e != o) disputed.push_back(y * w + x);
        }
    c.size = any ? Distance(box.pMin, box.pMax) : 0;

    // Coverage disputes: the reference's verdict and the distance to the exact silhouette.
    c.disputes.resize(disputed.size());
    ParallelFor(int(disputed.size()), opt.threads, [&](int i) {
        const int x = disputed[i] % w, y = disputed[i] / w;
        CoverageDispute &d = c.disputes[i];
        d.x = x;
        d.y = y;
        d.exactHit = Covered(exact, x, y);
        Verdict v = Retrace(ref, x, y);
        d.reference = v.onSilhouette        ? Support::Undecided
                      : v.hit == d.exactHit ? Support::Exact
                                            : Support::Other;
        d.edgeDistance = EdgeDistance(ref, exact, x, y, v.hit, opt.searchRadius);
        // The footprint at the depth of whichever renderer hits here.
        const double depth = d.exactHit ? exact.depth.At(x, y)[0] : other.depth.At(x, y)[0];
        d.tolerance = opt.cellSize > 0 ? opt.cellSize / Footprint(cam, x, y, depth) : 0;
    });
    double edgeSum = 0, tolSum = 0;
    int finite = 0;
    for (const CoverageDispute &d : c.disputes) {
        ++c.disagree;
        ++(d.exactHit ? c.exactOnly : c.otherOnly);
        ++(d.reference == Support::Exact   ? c.supportsExact
           : d.reference == Support::Other ? c.supportsOther
                                           : c.undecided);
        if (!(d.edgeDistance <= d.tolerance)) ++c.beyondTolerance;
        c.maxEdgeDistance = std::max(c.maxEdgeDistance, d.edgeDistance);
        c.maxEdgeRatio =
            std::max(c.maxEdgeRatio, d.tolerance > 0 ? d.edgeDistance / d.tolerance : kNoEdge);
        if (std::isfinite(d.edgeDistance)) edgeSum += d.edgeDistance, ++finite;
        tolSum += d.tolerance;
    }
    c.meanEdgeDistance = finite ? edgeSum / finite : 0;
    c.meanTolerance = c.disagree ? tolSum / c.disagree : 0;

    // Depth where both cover. The distance from Blender's surface point to the exact surface is
    // bounded above by the length of any segment joining them: along the camera ray (the depth
    // difference) and along the exact normal either way, traced with zeroset's own solver (fast;
    // the reference is kept for verdicts). Where the surfaces are locally parallel the normal
    // segment is the distance itself; the depth difference alone grows without bound at grazing
    // views and, projected on the normal, still overstates near silhouettes.
    RenderScene fast(scene, scene.settings.solver, w, h);
    const Vec3 forward = Normalize(cam.Direction());
    std::vector<int> both;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (Covered(exact, x, y) && Covered(other, x, y)) both.push_back(y * w + x);
    std::vector<double> surfaceDistance(both.size());
    ParallelFor(int(both.size()), opt.threads, [&](int i) {
        const int x = both[i] % w, y = both[i] / w;
        const double de = exact.depth.At(x, y)[0], dob = other.depth.At(x, y)[0];
        Ray r = cam.GenerateRay(x + 0.5, y + 0.5);
        double bound = std::abs(de - dob) / Dot(r.d, forward);
        Vec3 n;
        if (exactNormals) n = FromBlenderAxes(exact.normal.At(x, y));
        if (!(Length(n) > 0))
            if (auto si = fast.FirstHit(r)) n = si->n;
        if (Length(n) > 0) {
            const Point3 pb = PointAtDepth(cam, x + 0.5, y + 0.5, dob);
            const Vec3 u = Normalize(n);
            for (const Vec3 &dir : {u, -u})
                if (auto si = fast.FirstHit(Ray{pb, dir}))
                    bound = std::min(bound, Distance(si->p, pb));
        }
        surfaceDistance[i] = bound;
    });
    double depthSum = 0, surfaceSum = 0;
    std::vector<int> overTolerance;
    for (size_t i = 0; i < both.size(); ++i) {
        const int x = both[i] % w, y = both[i] / w;
        const double diff = std::abs(exact.depth.At(x, y)[0] - other.depth.At(x, y)[0]);
        const double surface = surfaceDistance[i];
        ++c.depthCompared;
        depthSum += diff;
        surfaceSum += surface;
        if (diff > c.depthMax) c.depthMax = diff, c.depthMaxX = x, c.depthMaxY = y;
        c.surfaceMax = std::max(c.surfaceMax, surface);
        if (!(opt.cellSize > 0) || surface > opt.cellSize) overTolerance.push_back(both[i]);
    }
    c.depthMean = c.depthCompared ? depthSum / c.depthCompared : 0;
    c.surfaceMean = c.depthCompared ? surfaceSum / c.depthCompared : 0;
    std::vector<Support> depthVerdicts(overTolerance.size());
    ParallelFor(int(overTolerance.size()), opt.threads, [&](int i) {
        const int x = overTolerance[i] % w, y = overTolerance[i] / w;
        Verdict v = Retrace(ref, x, y);
        const double de = exact.depth.At(x, y)[0], dob = other.depth.At(x, y)[0];
        if (!v.hit || v.onSilhouette)
            depthVerdicts[i] = Support::Undecided;
        else if (std::abs(v.cameraDepth - de) <= 1e-5 * de)
            depthVerdicts[i] = Support::Exact;
        else if (std::abs(v.cameraDepth - dob) <= std::max(opt.cellSize, 0.0))
            depthVerdicts[i] = Support::Other;
        else
            depthVerdicts[i] = Support::Undecided;
    });
    c.depthOverTolerance = int(overTolerance.size());
    for (Support s : depthVerdicts)
        ++(s == Support::Exact   ? c.depthSupportsExact
           : s == Support::Other ? c.depthSupportsOther
                                 : c.depthUndecided);
    return c;
}

bool PolygonisationClaimHolds(const BlenderComparison &c) {
    return c.error.empty() && c.beyondTolerance == 0 && c.supportsOther == 0 &&
           c.depthSupportsOther == 0;
}

std::string FormatBlenderComparison(const std::string &label, const BlenderComparison &c) {
    if (!c.error.empty()) return label + ": error: " + c.error + "\n";
    std::ostringstream s;
    s << label << " (cell " << c.cellSize << "): coverage differs on " << c.disagree << " of "
      << c.width * c.height << " pixels (" << c.exactOnly << " zeroset only, " << c.otherOnly
      << " Blender only); reference supports zeroset " << c.supportsExact << ", Blender "
      << c.supportsOther << ", undecided " << c.undecided << "; " << c.beyondTolerance
      << " beyond the polygonisation error (max " << StringPrintf("%.3g", c.maxEdgeDistance)
      << " px, max/tolerance " << StringPrintf("%.3g", c.maxEdgeRatio) << "); depth on "
      << c.depthCompared << " px: mean " << StringPrintf("%.3g", c.depthMean / c.size) << ", max "
      << StringPrintf("%.3g", c.depthMax / c.size) << " of the size "
      << StringPrintf("%.4g", c.size) << "; surface distance mean "
      << StringPrintf("%.3g", c.surfaceMean / c.size) << ", max "
      << StringPrintf("%.3g", c.surfaceMax / c.size) << "; " << c.depthOverTolerance
      << " px over the cell size (reference: zeroset " << c.depthSupportsExact << ", Blender "
      << c.depthSupportsOther << ", undecided " << c.depthUndecided << ") -> "
      << (PolygonisationClaimHolds(c) ? "agree within the polygonisation error" : "CLAIM FAILS")
      << "\n";
    return s.str();
}

std::string BlenderComparisonJson(const BlenderComparison &c, bool withDisputes) {
    std::ostringstream o;
    auto num = [](double v) {
        return std::isfinite(v) ? StringPrintf("%.9g", v) : std::string("null");
    };
    o << "{\"width\": " << c.width << ", \"height\": " << c.height
      << ", \"cell_size\": " << num(c.cellSize) << ", \"reference_solver\": \"" << c.referenceSolver
      << "\", \"error\": \"" << c.error << "\""
      << ", \"exact_covered\": " << c.exactCovered << ", \"other_covered\": " << c.otherCovered
      << ", \"size\": " << num(c.size) << ",\n \"coverage\": {\"disagree\": " << c.disagree
      << ", \"exact_only\": " << c.exactOnly << ", \"other_only\": " << c.otherOnly
      << ", \"supports_exact\": " << c.supportsExact << ", \"supports_other\": " << c.supportsOther
      << ", \"undecided\": " << c.undecided << ", \"beyond_tolerance\": " << c.beyondTolerance
      << ", \"mean_edge_distance_px\": " << num(c.meanEdgeDistance)
      << ", \"max_edge_distance_px\": " << num(c.maxEdgeDistance)
      << ", \"max_edge_over_tolerance\": " << num(c.maxEdgeRatio)
      << ", \"mean_tolerance_px\": " << num(c.meanTolerance)
      << "},\n \"depth\": {\"compared\": " << c.depthCompared << ", \"mean\": " << num(c.depthMean)
      << ", \"max\": " << num(c.depthMax) << ", \"max_at\": [" << c.depthMaxX << ", " << c.depthMaxY
      << "]"
      << ", \"surface_mean\": " << num(c.surfaceMean) << ", \"surface_max\": " << num(c.surfaceMax)
      << ", \"over_tolerance\": " << c.depthOverTolerance
      << ", \"supports_exact\": " << c.depthSupportsExact
      << ", \"supports_other\": " << c.depthSupportsOther << ", \"undecided\": " << c.depthUndecided
      << "},\n \"claim_holds\": " << (PolygonisationClaimHolds(c) ? "true" : "false");
    if (withDisputes) {
        o << ",\n \"disputes\": [";
        for (size_t i = 0; i < c.disputes.size(); ++i) {
            const CoverageDispute &d = c.disputes[i];
            o << (i ? ",\n  " : "\n  ") << "{\"x\": " << d.x << ", \"y\": " << d.y
              << ", \"zeroset_hit\": " << (d.exactHit ? "true" : "false") << ", \"reference\": \""
              << SupportName(d.reference) << "\", \"edge_distance_px\": " << num(d.edgeDistance)
              << ", \"tolerance_px\": " << num(d.tolerance) << "}";
        }
        o << "]";
    }
    o << "}";
    return o.str();
}

std::string PolygonisationMarkdown(const std::vector<PolygonisationRow> &rows) {
    std::ostringstream o;
    o << "| renderer | render_resolution | vertices | coverage differs (px) | % of pixels | "
         "zeroset only / Blender only | reference: zeroset / Blender / undecided | "
         "max distance to exact silhouette (px) | max distance / tolerance | "
         "mean / max depth error (of size) | mean / max surface distance (of size) | "
         "depth > cell: reference zeroset / Blender / undecided |\n"
      << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const PolygonisationRow &r : rows) {
        const BlenderComparison &c = r.result;
        if (!c.error.empty()) {
            o << "| " << r.renderer << " | " << StringPrintf("%g", c.cellSize)
              << " | error: " << c.error << " |||||||||\n";
            continue;
        }
        const double s = c.size > 0 ? c.size : 1;
        o << "| " << r.renderer << " | " << StringPrintf("%g", c.cellSize) << " | "
          << (r.vertices >= 0 ? std::to_string(r.vertices) : "?") << " | " << c.disagree << " | "
          << StringPrintf("%.2f", 100.0 * c.disagree / (c.width * c.height)) << " | " << c.exactOnly
          << " / " << c.otherOnly << " | " << c.supportsExact << " / " << c.supportsOther << " / "
          << c.undecided << " | " << StringPrintf("%.2f", c.maxEdgeDistance) << " | "
          << StringPrintf("%.2f", c.maxEdgeRatio) << " | " << StringPrintf("%.1e", c.depthMean / s)
          << " / " << StringPrintf("%.1e", c.depthMax / s) << " | "
          << StringPrintf("%.1e", c.surfaceMean / s) << " / "
          << StringPrintf("%.1e", c.surfaceMax / s) << " | " << c.depthSupportsExact << " / "
          << c.depthSupportsOther << " / " << c.depthUndecided << " |\n";
    }
    return o.str();
}

std::string PolygonisationSvg(const std::vector<PolygonisationRow> &rows) {
    PlotPanel depth{"where both cover: error / metaball size",
                    "render_resolution (polygonisation cell size)",
                    "error relative to the metaball's size",
                    1e-6,
                    {},
                    true};
    PlotPanel coverage{"silhouette: pixels covered differently",
                       "render_resolution (polygonisation cell size)",
                       "% of the image",
                       1e-3,
                       {},
                       true};
    auto series = [](PlotPanel &p, const std::string &name, bool dashed) -> PlotSeries & {
        for (PlotSeries &s : p.series)
            if (s.name == name) return s;
        p.series.push_back({name, {}, dashed});
        return p.series.back();
    };
    std::vector<double> cells;
    double size = 0;
    for (const PolygonisationRow &r : rows) {
        const BlenderComparison &c = r.result;
        if (!c.error.empty() || !(c.size > 0)) continue;
        // Workbench and Cycles render the same mesh: the second renderer's curves are dashed, so
        // both stay visible where they coincide.
        const bool dashed = !rows.empty() && r.renderer != rows[0].renderer;
        const std::string label = StringPrintf("%g", c.cellSize);
        series(depth, r.renderer + " mean depth error", dashed)
            .points.push_back({c.cellSize, c.depthMean / c.size, label});
        series(depth, r.renderer + " max surface distance", dashed)
            .points.push_back({c.cellSize, c.surfaceMax / c.size, label});
        series(coverage, r.renderer + " coverage", dashed)
            .points.push_back({c.cellSize, 100.0 * c.disagree / (c.width * c.height), label});
        if (std::find(cells.begin(), cells.end(), c.cellSize) == cells.end())
            cells.push_back(c.cellSize);
        size = c.size;
    }
    // The tolerance: one polygonisation cell.
    PlotSeries &cell = series(depth, "one cell (render_resolution)", false);
    std::sort(cells.begin(), cells.end());
    for (double v : cells) cell.points.push_back({v, v / size, ""});
    return LogLogSvg({depth, coverage});
}

}  // namespace zs
