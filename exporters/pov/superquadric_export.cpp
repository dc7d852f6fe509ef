#include "exporters/pov/superquadric_export.h"

#include <cmath>

#include "core/model/superquadric_expr.h"
#include "exporters/pov/pov_number.h"

namespace zs {

namespace {

std::string VecText(const Vec3 &v) {
    return "<" + PovNumber(v.x) + ", " + PovNumber(v.y) + ", " + PovNumber(v.z) + ">";
}

// The largest finite enclosure over the cell's parts; the volume of parts whose enclosure stays
// unbounded after `refine` splits goes to *unbounded.
double CellBound(const ExprProgram &f, const Vec3 &lo, const Vec3 &hi, int refine, double vol,
                 double *unbounded) {
    double g = f.GradientBound({lo.x, hi.x}, {lo.y, hi.y}, {lo.z, hi.z});
    if (std::isfinite(g)) return g;
    if (refine == 0) {
        *unbounded += vol;
        return 0;
    }
    Vec3 m = (lo + hi) * 0.5;
    double best = 0;
    for (int i = 0; i < 8; ++i) {
        Vec3 a((i & 1) ? m.x : lo.x, (i & 2) ? m.y : lo.y, (i & 4) ? m.z : lo.z);
        Vec3 b((i & 1) ? hi.x : m.x, (i & 2) ? hi.y : m.y, (i & 4) ? hi.z : m.z);
        best = std::max(best, CellBound(f, a, b, refine - 1, vol / 8, unbounded));
    }
    return best;
}

// An isosurface read from POV-Ray keeps its own search parameters (IsosurfaceDesc::PovSearch):
// POV-Ray then renders the re-export as it renders the original, in the same time and with the
// same holes where its max_gradient is too low; `zeroset compare` arbitrates those.
void PovSearchLines(const IsosurfaceDesc::PovSearch &s, PovLines &out) {
    if (s.accuracy) out.push_back({1, "accuracy " + PovNumber(*s.accuracy)});
    if (s.maxGradient)
        out.push_back({1, "max_gradient " + PovNumber(*s.maxGradient) + "  // the original's"});
    if (s.evaluate)
        out.push_back({1, "evaluate " + PovNumber((*s.evaluate)[0]) + ", " +
                              PovNumber((*s.evaluate)[1]) + ", " + PovNumber((*s.evaluate)[2])});
    if (s.maxTrace) out.push_back({1, "max_trace " + std::to_string(*s.maxTrace)});
    if (s.allIntersections) out.push_back({1, "all_intersections"});
}

PovLines IsoLines(const std::string &function, const ExprProgram &f, const Vec3 &lo, const Vec3 &hi,
                  double threshold, const PovShapeContext &ctx, const std::string &note,
                  double lipschitz = kInf, const IsosurfaceDesc *iso = nullptr) {
    PovLines out;
    out.push_back({0, "isosurface {" + (note.empty() ? "" : "  // " + note)});
    out.push_back({1, "function { " + function + " }"});
    // A sphere container: the gradient bound below is over its bounding box [lo, hi], which holds
    // the sphere, so it is safe for the sphere too.
    if (iso && iso->sphereContainer)
        out.push_back({1, "contained_by { sphere { " + VecText(iso->sphereCenter) + ", " +
                              PovNumber(iso->sphereRadius) + " } }"});
    else
        out.push_back({1, "contained_by { box { " + VecText(lo) + ", " + VecText(hi) + " } }"});
    if (iso && iso->open) out.push_back({1, "open"});
    if (threshold != 0) out.push_back({1, "threshold " + PovNumber(threshold)});
    if (iso && iso->povray.given) {
        PovSearchLines(iso->povray, out);
        return out;
    }
    double unbounded = 0, finite = 0;
    double g = GradientBoundOverBox(f, lo, hi, 24, 3, &unbounded, &finite);
    std::string gradNote;
    if (lipschitz < g) {
        g = lipschitz;
        gradNote = "  // the function's Lipschitz constant, derived (safe)";
    } else if (!std::isfinite(g)) {
        // The gradient is unbounded somewhere (a vertical tangent, a power below 1): no finite
        // max_gradient is safe there; the bound holds on the rest, and the comment says so.
        g = finite;
        gradNote = "  // NOT safe in " + PovNumber(unbounded * 100) +
                   "% of the box, where |grad F| is unbounded";
    } else {
        gradNote = "  // interval bound of |grad F| over the container (safe)";
    }
    g = std::max(g * 1.01, 1e-3);
    double size = std::max(hi.x - lo.x, std::max(hi.y - lo.y, hi.z - lo.z));
    out.push_back({1, "accuracy " + PovNumber(1e-6 * size * ctx.scale)});
    out.push_back({1, "max_gradient " + PovNumber(g) + gradNote});
    if (ctx.exposed) out.push_back({1, "all_intersections"});
    return out;
}

}  // namespace

double GradientBoundOverBox(const ExprProgram &f, const Vec3 &lo, const Vec3 &hi, int cells,
                            int refine, double *unboundedVolume, double *finitePart) {
    double unbounded = 0, best = 0;
    Vec3 size = hi - lo;
    const int n = cells;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            for (int k = 0; k < n; ++k) {
                Vec3 a = lo + Vec3(size.x * i / n, size.y * j / n, size.z * k / n);
                Vec3 b =
                    lo + Vec3(size.x * (i + 1) / n, size.y * (j + 1) / n, size.z * (k + 1) / n);
                best = std::max(best, CellBound(f, a, b, refine, 1.0 / (n * n * n), &unbounded));
            }
    if (unboundedVolume) *unboundedVolume = unbounded;
    if (finitePart) *finitePart = best;
    return unbounded > 0 ? kInf : best;
}

PovLines PovSuperellipsoid(const SuperellipsoidDesc &d, const FileLoc &, const PovShapeContext &) {
    PovLines out;
    out.push_back({0, "superellipsoid {"});
    out.push_back({1, "<" + PovNumber(d.e) + ", " + PovNumber(d.n) + ">"});
    if (!(d.radii == Vec3(1, 1, 1))) out.push_back({1, "scale " + VecText(d.radii)});
    return out;
}

PovLines PovRatioquadric(const RatioquadricDesc &d, const FileLoc &loc,
                         const PovShapeContext &ctx) {
    auto parsed = ParseExpression(RatioquadricExpression(d));
    const ExprProgram &f = std::get<ExprProgram>(parsed);
    Bounds3 b = RatioquadricBox(d);
    Vec3 margin = b.Diagonal() * 0.005;
    (void)loc;
    return IsoLines(
        f.ToPov(), f, b.pMin - margin, b.pMax + margin, 0, ctx,
        d.kind == RatioquadricDesc::Kind::Ellipsoid ? "ratio-ellipsoid" : "ratio-toroid");
}

PovLines PovIsosurface(const IsosurfaceDesc &d, const FileLoc &loc, const PovShapeContext &ctx) {
    std::shared_ptr<const ExprProgram> f = d.program;
    if (!f) {
        auto parsed = ParseExpression(d.expression, d.constants);
        if (const auto *e = std::get_if<ExprError>(&parsed))
            throw SceneError(loc, "isosurface expression: " + e->message);
        f = std::make_shared<const ExprProgram>(std::get<ExprProgram>(std::move(parsed)));
    }
    if (d.form == "batman" && d.params.count("depth") && d.threshold == 0) {
        auto parsed = ParseExpression(BatmanBoundedGradientExpression(d.params.at("depth")));
        const ExprProgram &g = std::get<ExprProgram>(parsed);
        return IsoLines(g.ToPov(), g, d.boxMin, d.boxMax, 0, ctx,
                        "batman: the region with sign-equivalent pieces of bounded gradient");
    }
    std::string note = d.form;
    for (const auto &[k, v] : d.params) note += " " + k + "=" + PovNumber(v);
    auto lip = d.params.find("lipschitz");
    Vec3 lo = d.boxMin, hi = d.boxMax;
    if (d.sphereContainer) {
        Vec3 rv(d.sphereRadius, d.sphereRadius, d.sphereRadius);
        lo = d.sphereCenter - rv;
        hi = d.sphereCenter + rv;
    }
    return IsoLines(f->ToPov(), *f, lo, hi, d.threshold, ctx, note,
                    lip == d.params.end() ? kInf : lip->second, &d);
}

}  // namespace zs
