// libFuzzer target: every shape family's ray intersection, through the scene model (so the build
// path, transforms and solvers are the renderer's own).
// Input bytes: a shape family and its parameters, a transform, then rays (origin, direction).
// Properties per ray: a hit has a finite t inside (tMin, tMax) and a finite point and normal;
// Intersect() is the nearest of AllIntersections() and agrees with Occluded(); where the ray
// crosses the surface transversally and no other crossing is near, Inside() changes across the
// hit within a distance of the reported error bound (the hit lies on the surface).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/build/build.h"
#include "importers/native/native_importer.h"

using namespace zs;

namespace {

struct Bytes {
    const uint8_t *p, *end;
    int Byte() { return p < end ? *p++ : 0; }
    // A number in [lo, hi] from two bytes.
    double In(double lo, double hi) {
        const int high = Byte();
        const int v = high << 8 | Byte();
        return lo + (hi - lo) * (v / 65535.0);
    }
};

std::string Num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}
std::string Vec(Bytes &b, double lo, double hi) {
    double x = b.In(lo, hi), y = b.In(lo, hi), z = b.In(lo, hi);
    return "[" + Num(x) + ", " + Num(y) + ", " + Num(z) + "]";
}

std::string ShapeYaml(Bytes &b, int family) {
    switch (family) {
        // Every parameter is read into a local first: the bytes are consumed in the order written
        // (operands of + and function arguments have no order of their own in C++).
        case 0: {
            const std::string c = Vec(b, -1, 1), r = Num(b.In(0.01, 2));
            return "sphere: { center: " + c + ", radius: " + r + " }";
        }
        case 1: {
            const std::string lo = Vec(b, -2, -0.01), hi = Vec(b, 0.01, 2);
            return "box: [" + lo + ", " + hi + "]";
        }
        case 2: {
            std::string s = "quadric: { coefficients: [";
            for (int i = 0; i < 10; ++i) s += (i ? ", " : "") + Num(b.In(-2, 2));
            return s + "] }\n    clipped_by: { box: [[-2, -2, -2], [2, 2, 2]] }";
        }
        case 3: {
            double major = b.In(0.05, 2), minor = b.In(0.05, 2);
            const char *sheets = minor > major && b.Byte() % 2 ? "inner" : "outer";
            return "torus: { major: " + Num(major) + ", minor: " + Num(minor) +
                   ", sheets: " + sheets + " }";
        }
        case 4: {
            static const char *kTerms[] = {"x4", "y4", "z4",  "x2y2", "x2z2", "y2z2", "x2",
                                           "y2", "z2", "xyz", "x3",   "y",    "1"};
            std::string s = "poly: { degree: 4, terms: { ";
            for (int i = 0; i < 13; ++i)
                s += std::string(i ? ", " : "") + kTerms[i] + ": " + Num(b.In(-2, 2));
            return s + " } }\n    bounded_by: { sphere: { radius: 2 } }";
        }
        case 5: {
            const std::string e = Num(b.In(0.01, 4)), n = Num(b.In(0.01, 4)), r = Vec(b, 0.1, 2);
            return "superellipsoid: { e: " + e + ", n: " + n + ", radii: " + r + " }";
        }
        case 6: {
            const std::string minor = Num(b.In(0.05, 0.9)), e = Num(b.In(0.05, 4)),
                              n = Num(b.In(0.05, 4));
            return "supertorus: { major: 1, minor: " + minor + ", e: " + e + ", n: " + n + " }";
        }
        case 7: {
            const std::string shape = b.Byte() % 2 ? "toroid" : "ellipsoid";
            const std::string e = Num(b.In(0.05, 4)), n = Num(b.In(0.05, 4));
            return "ratioquadric: { shape: " + shape + ", e: " + e + ", n: " + n + " }";
        }
        case 8: {
            static const char *kFunctions[] = {
                "x*x + y*y + z*z - r",          "sqrt(x*x + z*z) - r + 0.3*sin(4*y)",
                "abs(x) + abs(y) + abs(z) - r", "x*y*z - r*0.1",
                "max(abs(x), abs(y)) - r",      "pow(x*x + y*y + z*z, 2) - r*x*y"};
            const std::string f = kFunctions[b.Byte() % 6], r = Num(b.In(0.05, 1.5));
            return "isosurface: { function: \"" + f + "\", constants: { r: " + r +
                   " }, contained_by: [[-1.5, -1.5, -1.5], [1.5, 1.5, 1.5]] }";
        }
        case 9: {
            static const char *kKernels[] = {"pov",      "blender", "wyvill",
                                             "murakami", "blinn",   "nishimura"};
            const std::string kernel = kKernels[b.Byte() % 6], threshold = Num(b.In(0.05, 1));
            std::string s =
                "blob: { kernel: " + kernel + ", threshold: " + threshold + ", components: [";
            int n = 1 + b.Byte() % 4;
            for (int i = 0; i < n; ++i) {
                const std::string c = Vec(b, -1, 1), r = Num(b.In(0.1, 1.5)), st = Num(b.In(-1, 2));
                s += std::string(i ? ", " : "") + "{ point: " + c + ", radius: " + r +
                     ", strength: " + st + " }";
            }
            return s + "] }";
        }
        default:
            const std::string r = Num(b.In(0.5, 1.5)), lo = Vec(b, -1, 0), hi = Vec(b, 0.01, 1.5),
                              minor = Num(b.In(0.05, 0.5));
            return "difference: [ { sphere: { radius: " + r + " } }, { box: [" + lo + ", " + hi +
                   "] }, { torus: { major: 1, minor: " + minor + " } } ]";
    }
}

[[noreturn]] void Fail(const std::string &yaml, const Ray &r, const std::string &what) {
    std::fprintf(stderr, "%s\n  ray o = (%.17g, %.17g, %.17g) d = (%.17g, %.17g, %.17g)\n%s\n",
                 what.c_str(), r.o.x, r.o.y, r.o.z, r.d.x, r.d.y, r.d.z, yaml.c_str());
    std::abort();
}

bool Finite(const Point3 &p) {
    return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 512) return -1;
    Bytes b{data, data + size};
    int family = b.Byte() % 11;
    const std::string shapeYaml = ShapeYaml(b, family);
    const std::string scale = Vec(b, 0.2, 3), rotate = Vec(b, -180, 180), move = Vec(b, -1, 1);
    std::string yaml = "zeroset: 1\nobjects:\n  - " + shapeYaml +
                       "\n    transform: [ { scale: " + scale + " }, { rotate: " + rotate +
                       " }, { translate: " + move + " } ]\n";
    SceneDesc scene;
    try {
        scene = ParseNativeScene(yaml, "fuzz.yaml");
    } catch (const SceneError &) {
        return 0;  // parameters the format refuses (e.g. an invalid combination)
    }
    BuiltObjects built = BuildObjects(scene, "auto");
    const Shape &shape = *built.shapes.at(0);
    for (int k = 0; k < 4 && b.p < b.end; ++k) {
        Ray r;
        const double ox = b.In(-6, 6), oy = b.In(-6, 6), oz = b.In(-6, 6);
        const double dx = b.In(-1, 1), dy = b.In(-1, 1), dz = b.In(-1, 1);
        r.o = Point3(ox, oy, oz);
        r.d = Vec3(dx, dy, dz);
        if (Dot(r.d, r.d) < 1e-6) continue;
        const double tMax = b.Byte() % 2 ? INFINITY : b.In(0.1, 20);
        std::optional<ShapeHit> hit = shape.Intersect(r, 1e-9, tMax);
        HitList all;
        shape.AllIntersections(r, 1e-9, tMax, all);
        all.Sort();
        if (shape.Occluded(r, 1e-9, tMax) != hit.has_value())
            Fail(yaml, r, "Occluded() disagrees with Intersect()");
        if (!hit) continue;
        const double t = hit->t;
        if (!std::isfinite(t) || !(t > 1e-9 && t < tMax))
            Fail(yaml, r, "hit t out of range: " + Num(t));
        if (all.Size() == 0) Fail(yaml, r, "Intersect() hits, AllIntersections() has none");
        const double scale = std::max({1.0, std::fabs(t), 10.0});
        if (all.Size() < HitList::kCapacity && std::fabs(all[0].t - t) > 1e-7 * scale)
            Fail(yaml, r,
                 "Intersect() " + Num(t) + " is not the nearest of all hits " + Num(all[0].t));
        SurfaceInteraction si = hit->leaf->Surface(r, t);
        if (!Finite(si.p) || !std::isfinite(si.n.x) || !std::isfinite(si.pError))
            Fail(yaml, r, "non-finite surface data");
        // On the surface: Inside() differs on either side of the hit along the ray, if the ray
        // crosses transversally and no other crossing is close.
        const double len = std::sqrt(Dot(r.d, r.d));
        const double cosine = std::fabs(Dot(Vec3(si.n), r.d)) / len;
        double eps = (std::max(si.pError, 1e-10 * scale) * 16 / std::max(cosine, 1e-3)) / len;
        bool isolated = cosine > 0.2 && eps < 1e-3;
        // Smooth there: a singular point (a cone's apex, a node where the gradient vanishes)
        // can be touched without a crossing.
        for (double s : {-1.0, 1.0}) {
            if (!isolated) break;
            Normal3 m = hit->leaf->Surface(r, t + s * 8 * eps).n;
            isolated = Dot(Vec3(m), Vec3(si.n)) > 0.9;
        }
        // No other crossing close by, the hit itself counted once: a ray that touches a surface
        // at a point without crossing it (the corner of a box cut out of a sphere) has its entry
        // and exit there, at one t, and Inside() is the same on both sides.
        int near = 0;
        for (int i = 0; i < all.Size(); ++i) near += std::fabs(all[i].t - t) < 4 * eps;
        if (near > 1) isolated = false;
        if (isolated && t - eps > 1e-9 && shape.Inside(r(t - eps)) == shape.Inside(r(t + eps)))
            Fail(yaml, r,
                 "no inside/outside change across the hit at t = " + Num(t) + " (+-" + Num(eps) +
                     ")");
    }
    return 0;
}
