// The object kinds of the scene model that are plain numbers: sphere, plane, box, quadric, torus
// and polynomial (core/model/scene.h holds the rest and the scene). Apart so that a shape's
// header can name its kind's desc without the whole scene.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/math/vecmath.h"
#include "core/poly/poly3.h"

namespace zs {

struct SphereDesc {
    Point3 center{0, 0, 0};
    double radius = 1;
};

// normal · p = distance; inside is normal · p < distance (POV-Ray's plane).
struct PlaneDesc {
    Vec3 normal{0, 1, 0};
    double distance = 0;
};

struct BoxDesc {
    Point3 corner1{-1, -1, -1}, corner2{1, 1, 1};
};

// A x² + B y² + C z² + D xy + E xz + F yz + G x + H y + I z + J = 0, POV-Ray's order; inside < 0.
// `form` names where the coefficients came from ("quadric", "matrix", "cylinder", "cone", ...)
// so exports can say so; the coefficients alone define the surface.
// A quadric cut to the slab ylo < y < yhi of its own space: closed by the caps y = ylo and
// y = yhi where they are inside the quadric, or open. POV-Ray's cylinder and cone are read into
// one, in the frame that maps their axis onto y from 0 to 1.
struct QuadricSlab {
    double ylo = 0, yhi = 1;
    bool open = false;
};

struct QuadricDesc {
    std::array<double, 10> coef{};
    std::string form = "quadric";
    std::optional<QuadricSlab> slab;  // none: the whole surface
};

// Around the y axis. Spindle tori (minor > major) have an outer sheet and an inner "lemon".
struct TorusDesc {
    enum class Sheets { Outer, Inner, Both };
    double major = 1, minor = 0.25;
    Sheets sheets = Sheets::Outer;  // only matters for spindle tori
};

// Σ c x^i y^j z^k = 0, inside < 0 (POV-Ray's poly/polynomial). Terms are merged (no duplicate
// exponents) and none exceeds `degree`.
struct PolyDesc {
    int degree = 0;
    std::vector<Monomial> terms;
    std::string expression;  // the source text, when given as an expression (for comments)
};

}  // namespace zs
