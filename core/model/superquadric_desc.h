// Scene-model kinds of the superquadric family, held in ShapeDesc (scene.h). Each is plain data;
// the functions they stand for are in core/model/superquadric_expr.h.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/math/vecmath.h"

namespace zs {

class ExprProgram;

// POV-Ray's superellipsoid { <e, n> } with Barr's per-axis radii (POV-Ray: scale by the radii):
// F = ((|x/a|^(2/e) + |y/b|^(2/e))^(e/n) + |z/c|^(2/n))^(n/2) − 1, polar axis z, inside F < 0.
// e = Barr's ε₂ (east-west, the x–y cross-section), n = ε₁ (north-south).
struct SuperellipsoidDesc {
    double e = 1, n = 1;
    Vec3 radii{1, 1, 1};
};

// Blanc & Schlick's ratioquadrics on the pseudo-power g_p(u) = u / (p + (1 − p)u), with p matched
// to the superquadric exponent ε by p = 1 / (2^ε − 1), which puts the point x = y of the curve
// g_p(x²) + g_p(y²) = 1 where |x|^(2/ε) + |y|^(2/ε) = 1 has it (docs/superquadrics.md). Ellipsoid:
// radii, exponents e (x–y) and n (z), polar axis z. Toroid: ring (major, exponent e) in the x–z
// plane, tube (minor, exponent n) like Supertorus.
struct RatioquadricDesc {
    enum class Kind { Ellipsoid, Toroid };
    Kind kind = Kind::Ellipsoid;
    double e = 1, n = 1;
    Vec3 radii{1, 1, 1};
    double major = 1, minor = 0.25;
};

// A general isosurface: F(x, y, z) < threshold inside, searched in the box `containedBy`.
// Families without their own primitive (the supertoroid, the Batman solid) are written as one,
// with `form` naming them for exports and messages.
struct IsosurfaceDesc {
    std::string expression;                      // the source text
    std::map<std::string, double> constants;     // names usable in the expression
    std::shared_ptr<const ExprProgram> program;  // parsed (never null after import)
    Vec3 boxMin{-1, -1, -1}, boxMax{1, 1, 1};
    // contained_by { sphere { center, radius } } instead of the box (POV-Ray's other container).
    bool sphereContainer = false;
    Vec3 sphereCenter{0, 0, 0};
    double sphereRadius = 1;
    // POV-Ray's `open`: the container's surface is not drawn where F < threshold on it.
    bool open = false;
    double threshold = 0;
    std::string form = "isosurface";  // "isosurface", "supertorus", "batman"
    // form-specific parameters, for exports that have a better primitive
    std::map<std::string, double> params;
    // POV-Ray's own search parameters, from a .pov (or the native `povray:` key): zeroset's
    // interval tracer needs none of them, but a POV-Ray export writes these, as they were, instead
    // of a proven max_gradient and a fine accuracy, so that POV-Ray renders the re-export as it
    // renders the original (a proven bound can be far above the original's, 570,022 against 1,000,
    // and POV-Ray's search then takes minutes). Absent values are POV-Ray's defaults.
    struct PovSearch {
        bool given = false;  // read from POV-Ray: the export writes exactly these
        std::optional<double> maxGradient, accuracy;
        std::optional<int> maxTrace;
        bool allIntersections = false;
        std::optional<std::array<double, 3>> evaluate;
        bool operator==(const PovSearch &) const = default;
    };
    PovSearch povray;
};

}  // namespace zs
