#include "exporters/pov/blob_export.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <sstream>

#include "core/math/transform.h"
#include "core/shapes/blob.h"
#include "core/shapes/kernels.h"
#include "exporters/pov/pov_number.h"

namespace zs {

namespace {

using Type = BlobComponentDesc::Type;
using Param = BlobTrackDesc::Param;

// A component's parameters as SDL text: literals, or the identifiers of animation tracks.
struct CompText {
    std::string a[3], b[3], c[3], radius, strength;
};

class BlobWriter {
  public:
    BlobWriter(int indent, int id) : indent_(indent), id_(id) {}

    std::string Text() const { return out_.str(); }

    void Line(int extra, const std::string &s) {
        out_ << std::string(size_t(indent_ + extra) * 4, ' ') << s << "\n";
    }

    // Declares the tracks' values at `clock` and returns every component's text.
    std::vector<CompText> Params(const BlobDesc &b, std::string *threshold) {
        std::vector<CompText> t(b.components.size());
        for (size_t i = 0; i < b.components.size(); ++i) {
            const BlobComponentDesc &c = b.components[i];
            for (int k = 0; k < 3; ++k) {
                t[i].a[k] = PovNumber(c.a[k]);
                t[i].b[k] = PovNumber(c.b[k]);
                t[i].c[k] = PovNumber(c.c[k]);
            }
            t[i].radius = PovNumber(c.radius);
            t[i].strength = PovNumber(c.strength);
        }
        *threshold = PovNumber(b.threshold);
        for (size_t j = 0; j < b.tracks.size(); ++j) {
            const BlobTrackDesc &tr = b.tracks[j];
            std::string name = "ZsBlob" + std::to_string(id_) + "_T" + std::to_string(j);
            bool vec = tr.param == Param::Position || tr.param == Param::PositionB ||
                       tr.param == Param::PositionC;
            auto val = [&](size_t k) {
                const Vec3 &v = tr.values[k];
                return vec ? "<" + PovNumber(v.x) + ", " + PovNumber(v.y) + ", " + PovNumber(v.z) +
                                 ">"
                           : PovNumber(v.x);
            };
            size_t n = tr.times.size();
            Line(0, "// track " + std::to_string(j) + ": keyed at clock = time in seconds, " +
                        (tr.interp == BlobTrackDesc::Interp::Smooth ? "smoothstep" : "linear") +
                        " between keys, held outside them");
            Line(0, "#declare " + name + " = " + val(n - 1) + ";");
            Line(0, "#if (clock < " + PovNumber(tr.times[0]) + ") #declare " + name + " = " +
                        val(0) + "; #end");
            for (size_t k = 0; k + 1 < n; ++k) {
                std::string t0 = PovNumber(tr.times[k]), t1 = PovNumber(tr.times[k + 1]);
                Line(0, "#if (clock >= " + t0 + " & clock < " + t1 + ")");
                Line(1, "#local ZsU = (clock - " + t0 + ") / (" + t1 + " - " + t0 + ");");
                if (tr.interp == BlobTrackDesc::Interp::Smooth)
                    Line(1, "#local ZsU = ZsU * ZsU * (3 - 2 * ZsU);");
                Line(1, "#declare " + name + " = " + val(k) + " + (" + val(k + 1) + " - " + val(k) +
                            ") * ZsU;");
                Line(0, "#end");
            }
            if (vec) {
                for (int k = 0; k < 3; ++k)
                    Line(0,
                         "#declare " + name + "_" + "xyz"[k] + " = " + name + "." + "xyz"[k] + ";");
            }
            if (tr.param == Param::Threshold) {
                *threshold = name;
                continue;
            }
            CompText &ct = t[size_t(tr.component)];
            for (int k = 0; k < 3; ++k) {
                std::string v = name + "_" + "xyz"[k];
                if (tr.param == Param::Position) ct.a[k] = v;
                if (tr.param == Param::PositionB) ct.b[k] = v;
                if (tr.param == Param::PositionC) ct.c[k] = v;
            }
            if (tr.param == Param::Radius) ct.radius = name;
            if (tr.param == Param::Strength) ct.strength = name;
        }
        return t;
    }

    static std::string Vec(const std::string *v) {
        return "<" + v[0] + ", " + v[1] + ", " + v[2] + ">";
    }

    // (p − q) · n for text q and numeric n.
    static std::string DotDiff(const std::string *q, const Vec3 &n) {
        std::string s;
        for (int k = 0; k < 3; ++k) {
            if (n[k] == 0) continue;
            if (!s.empty()) s += " + ";
            s += "(" + std::string(1, "xyz"[k]) + " - " + q[k] + ")*" + PovNumber(n[k]);
        }
        return s.empty() ? "0" : "(" + s + ")";
    }
    static std::string Sq(const std::string &e) { return "pow(" + e + ", 2)"; }

    // Squared distance to segment pq as a declared function; returns its call. The ends may be
    // animated identifiers, so the direction is written as text too.
    std::string SegmentR2(const std::string *p, const std::string *q) {
        std::string d[3], dot, l2;
        for (int k = 0; k < 3; ++k) {
            d[k] = "(" + q[k] + " - " + p[k] + ")";
            dot += std::string(k ? " + " : "") + "(" + "xyz"[k] + " - " + p[k] + ")*" + d[k];
            l2 += std::string(k ? " + " : "") + d[k] + "*" + d[k];
        }
        std::string u = Name("U");
        Line(0, "#declare " + u + " = function(x, y, z) { min(1, max(0, (" + dot + ") / (" + l2 +
                    "))) }");
        std::string r = Name("R");
        std::string e;
        for (int k = 0; k < 3; ++k) {
            if (k) e += " + ";
            e += "pow(" + std::string(1, "xyz"[k]) + " - " + p[k] + " - " + u + "(x, y, z)*" +
                 d[k] + ", 2)";
        }
        Line(0, "#declare " + r + " = function(x, y, z) { " + e + " }");
        return r + "(x, y, z)";
    }

    // The component's r² as a declared function; returns its call.
    std::string R2(const BlobComponentDesc &c, const CompText &t) {
        Transform rot = Transform::RotateXYZ(c.rotate);
        Vec3 f[3];
        for (int j = 0; j < 3; ++j) {
            Vec3 e;
            e[j] = 1;
            f[j] = Normalize(rot.ApplyVector(e));
        }
        std::string e;
        switch (c.type) {
            case Type::Point:
                e = Sq("x - " + t.a[0]) + " + " + Sq("y - " + t.a[1]) + " + " + Sq("z - " + t.a[2]);
                break;
            case Type::Ellipsoid:
                for (int j = 0; j < 3; ++j)
                    e += (j ? " + " : "") + Sq(DotDiff(t.a, f[j] / c.size[j]));
                break;
            case Type::Plane:
            case Type::Cube:
                for (int j = 0; j < 3; ++j) {
                    bool clamp = c.type == Type::Cube || j < 2;
                    std::string v = DotDiff(t.a, f[j]);
                    e += (j ? " + " : "") +
                         (clamp ? Sq("max(abs(" + v + ") - " + PovNumber(c.size[j]) + ", 0)")
                                : Sq(v));
                }
                break;
            case Type::Segment:
                return SegmentR2(t.a, t.b);
            case Type::Triangle: {
                Vec3 n = Normalize(Cross(c.b - c.a, c.c - c.a));
                const Point3 v[3] = {c.a, c.b, c.c};
                const std::string *vt[3] = {t.a, t.b, t.c};
                std::string side, edges;
                for (int i = 0; i < 3; ++i) {
                    int j = (i + 1) % 3;
                    Vec3 m = Cross(v[j] - v[i], n);
                    side = side.empty() ? DotDiff(vt[i], m)
                                        : "max(" + side + ", " + DotDiff(vt[i], m) + ")";
                    std::string s = SegmentR2(vt[i], vt[j]);
                    edges = edges.empty() ? s : "min(" + edges + ", " + s + ")";
                }
                e = "select(" + side + ", " + Sq(DotDiff(t.a, n)) + ", " + edges + ")";
                break;
            }
        }
        std::string r = Name("R");
        Line(0, "#declare " + r + " = function(x, y, z) { " + e + " }");
        return r + "(x, y, z)";
    }

    static std::string KernelText(BlobKernel k, const std::string &r2, const CompText &t,
                                  const std::string &threshold) {
        const std::string &s = t.strength;
        std::string X = "(" + r2 + ") / (" + t.radius + " * " + t.radius + ")";
        switch (k) {
            case BlobKernel::Pov:
                return s + " * pow(max(0, 1 - " + X + "), 2)";
            case BlobKernel::Blender:
                return s + " * pow(max(0, 1 - " + X + "), 3)";
            case BlobKernel::Wyvill:
                return "select(" + X + " - 1, " + s + " * (1 + " + X + " * (-22/9 + " + X +
                       " * (17/9 - " + X + " * 4/9))), 0)";
            case BlobKernel::Nishimura:
                return "select(" + X + " - 1/9, " + s + " * (1 - 3 * " + X + "), select(" + X +
                       " - 1, 1.5 * " + s + " * pow(1 - sqrt(" + X + "), 2), 0))";
            case BlobKernel::Gaussian:
                return s + " * exp(-" + X + ")";
            case BlobKernel::InverseSquare:
                // Capped at twice the threshold (as natively): min(s/r², 2T) for s > 0.
                return s + " / max(" + r2 + ", abs(" + s + ") / (2 * " + threshold + "))";
        }
        return "0";
    }

    std::string Name(const char *what) {
        return "ZsBlob" + std::to_string(id_) + "_" + what + std::to_string(counter_++);
    }

  private:
    int indent_, id_, counter_ = 0;
    std::ostringstream out_;
};

// Kernel slope bound in object units: |dk/dr| · ‖A‖ (ellipsoids stretch r by 1/min size).
double ComponentSlope(BlobKernel kernel, const BlobComponentDesc &c, double threshold) {
    Kernel k = MakeKernel(kernel, c.radius, c.strength, threshold, 1e-30);
    double g = k.MaxSlope();
    if (c.type == Type::Ellipsoid) g /= std::min(c.size.x, std::min(c.size.y, c.size.z));
    return g;
}

// Times at which to evaluate bounds: between consecutive ones every parameter moves
// monotonically, so extremes of |s|/R, positions and threshold are attained at them.
std::vector<double> KeyTimes(const BlobDesc &b) {
    std::vector<double> ts{0};
    for (const BlobTrackDesc &t : b.tracks) ts.insert(ts.end(), t.times.begin(), t.times.end());
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    return ts;
}

// Box containing the surface at every time. `pos` overrides Σs⁺ (a BlobTree's leaves).
Bounds3 Container(const BlobDesc &blob, double posOverride = -1) {
    Bounds3 box;
    for (double time : KeyTimes(blob)) {
        BlobDesc b = BlobAtTime(blob, time);
        double pos = 0;
        for (const BlobComponentDesc &c : b.components) pos += std::max(0.0, c.strength);
        if (posOverride > 0) pos = posOverride;
        for (const BlobComponentDesc &c : b.components) {
            if (c.strength <= 0) continue;
            double S = c.radius;
            // Beyond S every positive component adds at most T/(2·Σs⁺): the sum stays below T.
            if (b.kernel == BlobKernel::Gaussian)
                S = c.radius * std::sqrt(std::max(0.0, std::log(2 * pos / b.threshold)));
            if (b.kernel == BlobKernel::InverseSquare) S = std::sqrt(2 * pos / b.threshold);
            Vec3 ext{S, S, S};
            std::vector<Point3> pts{c.a};
            if (c.type == Type::Segment) pts.push_back(c.b);
            if (c.type == Type::Triangle) pts.push_back(c.b), pts.push_back(c.c);
            // |f_j| = 1: an ellipsoid reaches S·max size along any axis, a rounded box
            // Σ_j (size_j + S).
            if (c.type == Type::Ellipsoid) ext = ext * MaxComponent(c.size);
            if (c.type == Type::Plane || c.type == Type::Cube) {
                double e = c.size.x + c.size.y + (c.type == Type::Cube ? c.size.z : 0) + 3 * S;
                ext = {e, e, e};
            }
            for (const Point3 &p : pts) box = Union(box, Bounds3(p - ext, p + ext));
        }
    }
    return box;
}

double BoxPointDistance(const Bounds3 &b, const Point3 &p) {
    Vec3 d = Max(Max(b.pMin - p, p - b.pMax), Vec3(0, 0, 0));
    return Length(d);
}

double BoxBoxDistance(const Bounds3 &a, const Bounds3 &b) {
    Vec3 d = Max(Max(a.pMin - b.pMax, b.pMin - a.pMax), Vec3(0, 0, 0));
    return Length(d);
}

// A lower bound on the component's r over the box.
double MinR(const BlobComponentDesc &c, const Bounds3 &box) {
    switch (c.type) {
        case Type::Point:
            return BoxPointDistance(box, c.a);
        case Type::Ellipsoid:
            return BoxPointDistance(box, c.a) / MaxComponent(c.size);
        case Type::Segment:
            return BoxBoxDistance(box, Bounds3(c.a, c.b));
        case Type::Triangle:
            return BoxBoxDistance(box, Union(Bounds3(c.a, c.b), c.c));
        case Type::Plane:
        case Type::Cube: {
            Transform rot = Transform::RotateXYZ(c.rotate);
            Bounds3 b;
            for (int i = 0; i < 8; ++i) {
                Vec3 v{(i & 1 ? 1 : -1) * c.size.x, (i & 2 ? 1 : -1) * c.size.y,
                       c.type == Type::Plane ? 0 : (i & 4 ? 1 : -1) * c.size.z};
                b = Union(b, c.a + rot.ApplyVector(v));
            }
            return BoxBoxDistance(box, b);
        }
    }
    return 0;
}

// Exported terms are min(k_i, 2T) when every component is positive: a point where one term
// reaches T is inside whatever the others add (and for max/min blends the test is per term), so
// the surface is unchanged, and the steep cores (where k_i > 2T) drop out of the bound. (Not at T:
// the inside of an isolated component would be a plateau exactly at the threshold.)
constexpr double kClamp = 2;
// The max_gradient written: the function is scaled so that its true bound becomes this.
constexpr double kGradient = 0.25;
bool ClampTerms(const BlobDesc &b) {
    if (!b.tracks.empty()) return false;
    for (const BlobComponentDesc &c : b.components)
        if (!(c.strength > 0)) return false;
    return true;
}

// Bound on the term's slope over the box: the kernel's slope beyond the least r there (past the
// isolated radius when clamped), times the ellipsoid's stretch.
struct SlopeTerm {
    const BlobComponentDesc *c;
    Kernel k;
    double rClamp = 0, stretch = 1;
    SlopeTerm(BlobKernel kernel, const BlobComponentDesc &comp, double T, bool clamp)
        : c(&comp), k(MakeKernel(kernel, comp.radius, comp.strength, T, 1e-30)) {
        if (clamp) rClamp = k.IsolatedRadius(kClamp * T) * (1 - 1e-9);
        if (comp.type == Type::Ellipsoid)
            stretch = 1 / std::min(comp.size.x, std::min(comp.size.y, comp.size.z));
    }
    double Over(const Bounds3 &box) const {
        double r = MinR(*c, box) * (1 - 1e-9);
        if (!(r < k.support)) return 0;
        return k.SlopeBeyond(std::max(r, rClamp)) * stretch;
    }
};

// The certified supremum of |∇f| over the box, by branch and bound: the upper bound of a box is
// the sum (max) of its terms' slope bounds, the lower bound the exact gradient at its centre;
// boxes are split until the largest upper bound is within 2% of the best lower one. Falls back to
// the largest remaining upper bound after a fixed budget, so the result is always an upper bound.
template <typename Upper, typename Lower>
double SupGradient(const Bounds3 &box, Upper &&upper, Lower &&lower) {
    struct Item {
        Bounds3 b;
        double ub;
        bool operator<(const Item &o) const { return ub < o.ub; }
    };
    std::priority_queue<Item> q;
    double best = lower(box.Centroid());
    q.push({box, upper(box)});
    for (int iter = 0; iter < 6000 && !q.empty(); ++iter) {
        Item top = q.top();
        if (top.ub <= 1.02 * best) return std::max(top.ub, best);
        q.pop();
        Vec3 d = top.b.Diagonal();
        int axis = d.x > d.y ? (d.x > d.z ? 0 : 2) : (d.y > d.z ? 1 : 2);
        double mid = 0.5 * (top.b.pMin[axis] + top.b.pMax[axis]);
        Bounds3 lo = top.b, hi = top.b;
        lo.pMax[axis] = mid;
        hi.pMin[axis] = mid;
        for (const Bounds3 &c : {lo, hi}) {
            best = std::max(best, lower(c.Centroid()));
            double ub = upper(c);
            if (ub > best) q.push({c, ub});
        }
    }
    return q.empty() ? best : std::max(q.top().ub, best);
}

}  // namespace

double BlobExportField(const BlobDesc &blob, const Point3 &p) {
    bool clamp = ClampTerms(blob);
    double acc = blob.blend == BlobBlend::Sum ? 0 : (blob.blend == BlobBlend::Max ? -kInf : kInf);
    for (const BlobComponentDesc &c : blob.components) {
        BlobPrimitive pr(c, MakeKernel(blob.kernel, c.radius, c.strength, blob.threshold, 1e-30));
        double v = pr.Value(p);
        if (clamp) v = std::min(v, kClamp * blob.threshold);
        if (blob.blend == BlobBlend::Sum)
            acc += v;
        else if (blob.blend == BlobBlend::Max)
            acc = std::max(acc, v);
        else
            acc = std::min(acc, v);
    }
    return blob.threshold - acc;
}

double BlobMaxGradient(const BlobDesc &blob) {
    if (blob.tracks.empty() && blob.components.size() <= 256) {
        // Spatially localised bound over the container (what POV-Ray searches).
        bool clamp = ClampTerms(blob);
        std::vector<BlobPrimitive> prims;
        for (const BlobComponentDesc &c : blob.components)
            prims.emplace_back(
                c, MakeKernel(blob.kernel, c.radius, c.strength, blob.threshold, 1e-30));
        Bounds3 box = Container(blob);
        box = Bounds3(box.pMin - box.Diagonal() * 0.01, box.pMax + box.Diagonal() * 0.01);
        std::vector<SlopeTerm> terms;
        for (const BlobComponentDesc &c : blob.components)
            terms.emplace_back(blob.kernel, c, blob.threshold, clamp);
        auto upper = [&](const Bounds3 &b) {
            double g = 0;
            for (const SlopeTerm &t : terms) {
                double s = t.Over(b);
                g = blob.blend == BlobBlend::Sum ? g + s : std::max(g, s);
            }
            return g;
        };
        auto lower = [&](const Point3 &p) {
            // |∇f| at p, of the exported (clamped) function.
            Vec3 g;
            double best = blob.blend == BlobBlend::Max ? -kInf : kInf;
            for (const BlobPrimitive &pr : prims) {
                double v = pr.Value(p);
                Vec3 gi = clamp && v >= kClamp * blob.threshold ? Vec3() : pr.Gradient(p);
                if (clamp) v = std::min(v, kClamp * blob.threshold);
                if (blob.blend == BlobBlend::Sum)
                    g += gi;
                else if (blob.blend == BlobBlend::Max ? v > best : v < best)
                    best = v, g = gi;
            }
            return Length(g);
        };
        return SupGradient(box, upper, lower);
    }
    // Animated or large: uniform bounds, valid at every time.
    std::vector<double> worst(blob.components.size(), 0.0);
    for (double time : KeyTimes(blob)) {
        BlobDesc b = BlobAtTime(blob, time);
        for (size_t i = 0; i < b.components.size(); ++i)
            worst[i] = std::max(worst[i], ComponentSlope(b.kernel, b.components[i], b.threshold));
    }
    double g = 0;
    for (double w : worst) g = blob.blend == BlobBlend::Sum ? g + w : std::max(g, w);
    return g;
}

std::string ExportBlobPov(const BlobDesc &blob, const FileLoc &loc, int indent, double scale,
                          bool exposed, int id, bool sturm,
                          const std::function<std::string(const Material &)> &textureText) {
    BlobWriter w(indent, id);
    if (blob.components.empty()) throw SceneError(loc, "blob has an empty skeleton");
    if (!blob.generated.empty()) w.Line(0, "// " + blob.generated);
    std::string threshold;
    std::vector<CompText> t = w.Params(blob, &threshold);
    bool blobForm = blob.kernel == BlobKernel::Pov && blob.blend == BlobBlend::Sum;
    for (const BlobComponentDesc &c : blob.components)
        blobForm = blobForm &&
                   (c.type == Type::Point || c.type == Type::Segment || c.type == Type::Ellipsoid);
    if (blobForm) {
        // POV-Ray's own field: s(1 − r²/R²)² summed; components transform their own field.
        w.Line(0, "blob {");
        w.Line(1, "threshold " + threshold);
        for (size_t i = 0; i < blob.components.size(); ++i) {
            const BlobComponentDesc &c = blob.components[i];
            const CompText &ct = t[i];
            std::string rs = ct.radius + ", strength " + ct.strength;
            // Its texture after its transforms: natively it is in the blob's space already.
            const std::string own =
                c.material && textureText ? " " + textureText(*c.material) : std::string();
            if (c.type == Type::Point) {
                w.Line(1, "sphere { " + BlobWriter::Vec(ct.a) + ", " + rs + own + " }");
            } else if (c.type == Type::Segment) {
                w.Line(1, "cylinder { " + BlobWriter::Vec(ct.a) + ", " + BlobWriter::Vec(ct.b) +
                              ", " + rs + own + " }");
            } else {
                w.Line(1, "sphere { <0, 0, 0>, " + rs + " scale <" + PovNumber(c.size.x) + ", " +
                              PovNumber(c.size.y) + ", " + PovNumber(c.size.z) + "> rotate <" +
                              PovNumber(c.rotate.x) + ", " + PovNumber(c.rotate.y) + ", " +
                              PovNumber(c.rotate.z) + "> translate " + BlobWriter::Vec(ct.a) + own +
                              " }");
            }
        }
        // Sturm sequences: POV-Ray's closed-form quartic speckles at grazing angles.
        if (sturm) w.Line(1, "sturm");
        return w.Text();
    }
    for (const BlobComponentDesc &c : blob.components)
        if (c.type == Type::Triangle)
            for (const BlobTrackDesc &tr : blob.tracks)
                if (tr.component >= 0 && &blob.components[size_t(tr.component)] == &c &&
                    tr.param != Param::Strength && tr.param != Param::Radius)
                    throw SceneError(
                        loc, "cannot export an animated triangle skeleton as an isosurface");
    if (std::any_of(blob.components.begin(), blob.components.end(),
                    [](const BlobComponentDesc &c) { return c.material != nullptr; }))
        w.Line(0, "// warning: the components' own textures are left out (an isosurface has one)");
    std::vector<std::string> terms;
    const bool clamp = ClampTerms(blob);
    for (size_t i = 0; i < blob.components.size(); ++i) {
        std::string term =
            BlobWriter::KernelText(blob.kernel, w.R2(blob.components[i], t[i]), t[i], threshold);
        terms.push_back(clamp ? "min(" + PovNumber(kClamp) + " * " + threshold + ", " + term + ")"
                              : term);
    }
    std::string f;
    for (const std::string &term : terms) {
        if (f.empty())
            f = term;
        else if (blob.blend == BlobBlend::Sum)
            f += " + " + term;
        else
            f = std::string(blob.blend == BlobBlend::Max ? "max(" : "min(") + f + ", " + term + ")";
    }
    Bounds3 box = Container(blob);
    Vec3 m = box.Diagonal() * 0.01;
    double G = BlobMaxGradient(blob) * 1.01;
    double accuracy = 1e-6 * MaxComponent(box.Diagonal()) * scale;
    w.Line(0, "// " + std::string(BlobKernelName(blob.kernel)) +
                  " kernel: isosurface of threshold − field; "
                  "max_gradient: a certified bound on |grad f| over the container (branch and "
                  "bound on the "
                  "kernels' slopes)");
    w.Line(0, "isosurface {");
    // Function and bound both divided by G/kGradient: POV-Ray's search compares |f| with
    // max_gradient·Δt, so it is unchanged, but its speed hint (printed whenever a bound exceeds the
    // gradient it happened to sample by 10% and 0.5) stays quiet: a safe bound always exceeds it.
    w.Line(1, "function { (" + threshold + " - (" + f + ")) * " + PovNumber(kGradient / G) + " }");
    w.Line(1, "contained_by { box { <" + PovNumber(box.pMin.x - m.x) + ", " +
                  PovNumber(box.pMin.y - m.y) + ", " + PovNumber(box.pMin.z - m.z) + ">, <" +
                  PovNumber(box.pMax.x + m.x) + ", " + PovNumber(box.pMax.y + m.y) + ", " +
                  PovNumber(box.pMax.z + m.z) + "> } }");
    w.Line(1, "threshold 0");
    w.Line(1, "accuracy " + PovNumber(accuracy));
    w.Line(1, "max_gradient " + PovNumber(kGradient) + "  // " + PovNumber(G) + " before scaling");
    if (exposed) w.Line(1, "all_intersections");
    return w.Text();
}

std::string ExportBlobTreePov(const BlobTreeDesc &tree, const FileLoc &loc, int indent,
                              double scale, bool exposed, int id) {
    BlobWriter w(indent, id);
    std::string T = PovNumber(tree.threshold);
    Bounds3 box;
    double pos = 0;
    std::function<void(const BlobTreeNodeDesc &)> sumPos = [&](const BlobTreeNodeDesc &n) {
        if (n.op == BlobTreeNodeDesc::Op::Leaf) pos += std::max(0.0, n.leaf.strength);
        for (const auto &c : n.children) sumPos(c);
    };
    sumPos(tree.root);
    using Op = BlobTreeNodeDesc::Op;
    std::function<std::pair<std::string, double>(const BlobTreeNodeDesc &)> node =
        [&](const BlobTreeNodeDesc &n) -> std::pair<std::string, double> {
        if (n.op == Op::Leaf) {
            BlobDesc one;
            one.kernel = tree.kernel;
            one.threshold = tree.threshold;
            one.components = {n.leaf};
            std::string th;
            std::vector<CompText> t = w.Params(one, &th);
            box = Union(box, Container(one, pos));
            return {BlobWriter::KernelText(tree.kernel, w.R2(n.leaf, t[0]), t[0], T),
                    ComponentSlope(tree.kernel, n.leaf, tree.threshold)};
        }
        std::string f;
        double g = 0;
        for (size_t i = 0; i < n.children.size(); ++i) {
            auto [cf, cg] = node(n.children[i]);
            switch (n.op) {
                case Op::Blend:
                    f = f.empty() ? cf : f + " + " + cf, g += cg;
                    break;
                case Op::Union:
                    f = f.empty() ? cf : "max(" + f + ", " + cf + ")", g = std::max(g, cg);
                    break;
                case Op::Intersect:
                    f = f.empty() ? cf : "min(" + f + ", " + cf + ")", g = std::max(g, cg);
                    break;
                case Op::Subtract:
                    f = i == 0 ? cf : "min(" + f + ", 2 * " + T + " - (" + cf + "))";
                    g = std::max(g, cg);
                    break;
                case Op::Leaf:
                    break;
            }
        }
        return {"(" + f + ")", g};
    };
    auto [f, g] = node(tree.root);
    if (box.IsEmpty()) throw SceneError(loc, "blob tree has no positive component");
    Vec3 m = box.Diagonal() * 0.01;
    w.Line(0, "// blob tree, " + std::string(BlobKernelName(tree.kernel)) +
                  " kernel; max_gradient: sums at blend nodes, maxima elsewhere");
    w.Line(0, "isosurface {");
    const double G = g * 1.01;
    w.Line(1, "function { (" + T + " - " + f + ") * " + PovNumber(kGradient / G) + " }");
    w.Line(1, "contained_by { box { <" + PovNumber(box.pMin.x - m.x) + ", " +
                  PovNumber(box.pMin.y - m.y) + ", " + PovNumber(box.pMin.z - m.z) + ">, <" +
                  PovNumber(box.pMax.x + m.x) + ", " + PovNumber(box.pMax.y + m.y) + ", " +
                  PovNumber(box.pMax.z + m.z) + "> } }");
    w.Line(1, "threshold 0");
    w.Line(1, "accuracy " + PovNumber(1e-6 * MaxComponent(box.Diagonal()) * scale));
    w.Line(1, "max_gradient " + PovNumber(kGradient) + "  // " + PovNumber(G) + " before scaling");
    if (exposed) w.Line(1, "all_intersections");
    return w.Text();
}

}  // namespace zs
