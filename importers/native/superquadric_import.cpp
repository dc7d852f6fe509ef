#include "importers/native/superquadric_import.h"

#include <cmath>

#include "core/expr/expr.h"
#include "core/format.h"
#include "core/model/superquadric_expr.h"

namespace zs {

namespace {

struct Reader {
    const YamlReader &h;

    [[noreturn]] void Fail(const YAML::Node &n, const std::string &m) const { h.Fail(n, m); }
    double Positive(const YAML::Node &n, const char *what) const { return h.Positive(n, what); }
    // Exponents: POV-Ray accepts any positive value; below 1e-3 the powers overflow doubles.
    double Exponent(const YAML::Node &n, const char *what) const {
        double v = h.Number(n);
        if (!(v >= 1e-3 && v <= 100))
            Fail(n, std::string(what) + " must be in [0.001, 100], got " + FormatDouble(v));
        return v;
    }
    Vec3 Radii(const YAML::Node &n) const {
        Vec3 v = h.Vector(n);
        if (!(v.x > 0 && v.y > 0 && v.z > 0) || !std::isfinite(v.x + v.y + v.z))
            Fail(n, "radii must be positive");
        return v;
    }

    SuperellipsoidDesc Superellipsoid(const YAML::Node &n) const {
        h.CheckKeys(n, "'superellipsoid'", {"e", "n", "radii"});
        SuperellipsoidDesc d;
        if (const YAML::Node v = n["e"]; v.IsDefined()) d.e = Exponent(v, "e");
        if (const YAML::Node v = n["n"]; v.IsDefined()) d.n = Exponent(v, "n");
        if (const YAML::Node v = n["radii"]; v.IsDefined()) d.radii = Radii(v);
        return d;
    }

    IsosurfaceDesc Supertorus(const YAML::Node &n) const {
        h.CheckKeys(n, "'supertorus'", {"major", "minor", "e", "n"});
        double R = 1, r = 0.25, e = 1, en = 1;
        if (const YAML::Node v = n["major"]; v.IsDefined()) R = Positive(v, "major");
        if (const YAML::Node v = n["minor"]; v.IsDefined()) r = Positive(v, "minor");
        if (const YAML::Node v = n["e"]; v.IsDefined()) e = Exponent(v, "e");
        if (const YAML::Node v = n["n"]; v.IsDefined()) en = Exponent(v, "n");
        if (!(r < R))
            Fail(n, "supertorus needs minor < major (a ring), got " + FormatDouble(r) +
                        " >= " + FormatDouble(R));
        IsosurfaceDesc d = SupertorusIsosurface(R, r, e, en);
        Compile(d, n);
        return d;
    }

    RatioquadricDesc Ratioquadric(const YAML::Node &n) const {
        h.CheckKeys(n, "'ratioquadric'", {"shape", "e", "n", "radii", "major", "minor"});
        RatioquadricDesc d;
        if (const YAML::Node v = n["shape"]; v.IsDefined()) {
            std::string s = h.String(v);
            if (s == "ellipsoid")
                d.kind = RatioquadricDesc::Kind::Ellipsoid;
            else if (s == "toroid")
                d.kind = RatioquadricDesc::Kind::Toroid;
            else
                Fail(v, "unknown ratioquadric shape '" + s + "' (expected: ellipsoid, toroid)");
        }
        bool toroid = d.kind == RatioquadricDesc::Kind::Toroid;
        if (const YAML::Node v = n["e"]; v.IsDefined()) d.e = Exponent(v, "e");
        if (const YAML::Node v = n["n"]; v.IsDefined()) d.n = Exponent(v, "n");
        if (const YAML::Node v = n["radii"]; v.IsDefined()) {
            if (toroid) Fail(v, "'radii' is for shape: ellipsoid (a toroid has major and minor)");
            d.radii = Radii(v);
        }
        for (const char *k : {"major", "minor"})
            if (const YAML::Node v = n[k]; v.IsDefined()) {
                if (!toroid) Fail(v, std::string("'") + k + "' is for shape: toroid");
                (std::string(k) == "major" ? d.major : d.minor) = Positive(v, k);
            }
        if (toroid && !(d.minor < d.major))
            Fail(n, "ratioquadric toroid needs minor < major, got " + FormatDouble(d.minor) +
                        " >= " + FormatDouble(d.major));
        return d;
    }

    IsosurfaceDesc Isosurface(const YAML::Node &n) const {
        h.CheckKeys(n, "'isosurface'",
                    {"function", "constants", "contained_by", "threshold", "open", "povray"});
        IsosurfaceDesc d;
        const YAML::Node fn = n["function"];
        if (!fn.IsDefined()) Fail(n, "'isosurface' needs a 'function' (an expression in x, y, z)");
        if (const YAML::Node c = n["constants"]; c.IsDefined()) {
            if (!c.IsMap()) Fail(c, "'constants' must be a map of names to numbers");
            for (const auto &kv : c) {
                std::string name = h.String(kv.first);
                if (name == "x" || name == "y" || name == "z" || name == "pi")
                    Fail(kv.first, "constant '" + name + "' would hide a built-in name");
                d.constants[name] = h.Number(kv.second);
            }
        }
        if (const YAML::Node b = n["contained_by"]; b.IsDefined()) {
            // [c1, c2] (a box), { box: [c1, c2] } or { sphere: { center: c, radius: r } }.
            if (b.IsMap()) {
                h.CheckKeys(b, "'contained_by'", {"box", "sphere"});
                if (b.size() != 1) Fail(b, "'contained_by' is one box or one sphere");
                if (const YAML::Node sp = b["sphere"]; sp.IsDefined()) {
                    if (!sp.IsMap()) Fail(sp, "'sphere' is { center: [x, y, z], radius: r }");
                    h.CheckKeys(sp, "'sphere'", {"center", "radius"});
                    d.sphereContainer = true;
                    if (const YAML::Node c = sp["center"]; c.IsDefined())
                        d.sphereCenter = h.Vector(c);
                    const YAML::Node r = sp["radius"];
                    if (!r.IsDefined()) Fail(sp, "'sphere' needs a 'radius'");
                    d.sphereRadius = h.Number(r);
                    if (!(d.sphereRadius > 0)) Fail(r, "'radius' must be > 0");
                    Vec3 rv(d.sphereRadius, d.sphereRadius, d.sphereRadius);
                    d.boxMin = d.sphereCenter - rv;
                    d.boxMax = d.sphereCenter + rv;
                }
            }
        }
        if (const YAML::Node b = n["contained_by"]; b.IsDefined() && !d.sphereContainer) {
            const YAML::Node box = b.IsMap() ? b["box"] : b;
            if (!box.IsSequence() || box.size() != 2)
                Fail(box, "'contained_by' is a box: [corner1, corner2]");
            Vec3 c1 = h.Vector(box[0]), c2 = h.Vector(box[1]);
            d.boxMin = Min(c1, c2);
            d.boxMax = Max(c1, c2);
            if (!(d.boxMin.x < d.boxMax.x && d.boxMin.y < d.boxMax.y && d.boxMin.z < d.boxMax.z))
                Fail(b, "'contained_by' box is flat");
        }
        if (const YAML::Node v = n["threshold"]; v.IsDefined()) d.threshold = h.Number(v);
        if (const YAML::Node v = n["open"]; v.IsDefined()) d.open = Bool(v, "'open'");
        if (const YAML::Node p = n["povray"]; p.IsDefined()) d.povray = PovSearch(p);
        d.expression = h.String(fn);
        auto parsed = ParseExpression(d.expression, d.constants);
        if (const auto *err = std::get_if<ExprError>(&parsed))
            throw SceneError(h.OffsetLoc(fn, err->offset), err->message);
        d.program = std::make_shared<const ExprProgram>(std::get<ExprProgram>(std::move(parsed)));
        return d;
    }

    bool Bool(const YAML::Node &v, const char *what) const {
        const std::string s = v.IsScalar() ? v.Scalar() : "";
        if (s != "true" && s != "false") Fail(v, std::string(what) + " is true or false");
        return s == "true";
    }

    // POV-Ray's own search parameters of an isosurface read from a .pov (IsosurfaceDesc::
    // PovSearch), written back to POV-Ray as they are.
    IsosurfaceDesc::PovSearch PovSearch(const YAML::Node &p) const {
        if (!p.IsMap())
            Fail(p,
                 "'povray' is a map of POV-Ray's isosurface search parameters (max_gradient, "
                 "accuracy, max_trace, all_intersections, evaluate)");
        h.CheckKeys(p, "'povray'",
                    {"max_gradient", "accuracy", "max_trace", "all_intersections", "evaluate"});
        IsosurfaceDesc::PovSearch s;
        s.given = true;
        auto positive = [&](const YAML::Node &v, const char *what) {
            const double x = h.Number(v);
            if (!(x > 0)) Fail(v, std::string(what) + " must be > 0");
            return x;
        };
        if (const YAML::Node v = p["max_gradient"]; v.IsDefined())
            s.maxGradient = positive(v, "'max_gradient'");
        if (const YAML::Node v = p["accuracy"]; v.IsDefined())
            s.accuracy = positive(v, "'accuracy'");
        if (const YAML::Node v = p["max_trace"]; v.IsDefined()) {
            const double x = h.Number(v);
            if (!(x >= 1 && x <= 1e6 && x == std::floor(x)))
                Fail(v, "'max_trace' is a whole number from 1 to 1000000");
            s.maxTrace = int(x);
        }
        if (const YAML::Node v = p["all_intersections"]; v.IsDefined())
            s.allIntersections = Bool(v, "'all_intersections'");
        if (const YAML::Node v = p["evaluate"]; v.IsDefined()) {
            const Vec3 e = h.Vector(v);
            s.evaluate = std::array<double, 3>{e.x, e.y, e.z};
        }
        return s;
    }

    IsosurfaceDesc Batman(const YAML::Node &n) const {
        h.CheckKeys(n, "'batman'", {"depth"});
        double depth = 1;
        if (const YAML::Node v = n["depth"]; v.IsDefined()) depth = Positive(v, "depth");
        IsosurfaceDesc d = BatmanIsosurface(depth / 2);
        Compile(d, n);
        return d;
    }

    void Compile(IsosurfaceDesc &d, const YAML::Node &n) const {
        auto parsed = ParseExpression(d.expression, d.constants);
        if (const auto *err = std::get_if<ExprError>(&parsed))
            Fail(n, "internal: generated expression does not parse: " + err->message);
        d.program = std::make_shared<const ExprProgram>(std::get<ExprProgram>(std::move(parsed)));
    }
};

}  // namespace

bool IsSuperquadricKind(const std::string &kind) {
    return kind == "superellipsoid" || kind == "supertorus" || kind == "ratioquadric" ||
           kind == "isosurface" || kind == "batman";
}

ShapeDesc ReadSuperquadricShape(const std::string &kind, const YAML::Node &n,
                                const YamlReader &reader) {
    Reader r{reader};
    if (kind == "superellipsoid") return r.Superellipsoid(n);
    if (kind == "supertorus") return r.Supertorus(n);
    if (kind == "ratioquadric") return r.Ratioquadric(n);
    if (kind == "batman") return r.Batman(n);
    return r.Isosurface(n);
}

}  // namespace zs
