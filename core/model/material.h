// POV-Ray 3.7's classic texture: a pigment (a colour, or a pattern of colours, each with filter and
// transmit), the classic finish, and the interior a transparent object refracts and fades with.
// Shaded by RenderScene::Shade (core/render/render.cpp), formula for formula POV-Ray's (trace.cpp):
// colour × ambient light × ambient × opacity; per light reaching the point, the light's colour ×
// (colour × diffuse × opacity · cos^brilliance + phong · cos_R^phong_size + specular ·
// cos_H^(1/roughness)); plus reflection × the reflected ray's colour; plus the transmitted ray's
// colour × (colour × filter + transmit), refracted by the interior's ior and faded with distance.
// Patterns are evaluated by core/render/pattern.h. Defaults are POV-Ray's, except the colour,
// which POV-Ray leaves black.
#pragma once

#include <algorithm>
#include <memory>
#include <vector>

#include "core/math/transform.h"
#include "core/math/vecmath.h"

namespace zs {

struct RGB {
    double r = 0, g = 0, b = 0;
    RGB operator+(const RGB &o) const { return {r + o.r, g + o.g, b + o.b}; }
    RGB operator-(const RGB &o) const { return {r - o.r, g - o.g, b - o.b}; }
    RGB operator*(const RGB &o) const { return {r * o.r, g * o.g, b * o.b}; }
    RGB operator*(double s) const { return {r * s, g * s, b * s}; }
    RGB &operator+=(const RGB &o) {
        r += o.r;
        g += o.g;
        b += o.b;
        return *this;
    }
    RGB &operator*=(const RGB &o) {
        r *= o.r;
        g *= o.g;
        b *= o.b;
        return *this;
    }
    bool operator==(const RGB &o) const = default;
    double Max() const { return std::max(r, std::max(g, b)); }
    // POV-Ray's greyscale weights (base/colour.h: 0.297, 0.589, 0.114).
    double Grey() const { return 0.297 * r + 0.589 * g + 0.114 * b; }
    bool IsBlack() const { return r == 0 && g == 0 && b == 0; }
};

// A pigment colour: rgb with POV-Ray's two transparencies. filter lets light through tinted by
// rgb, transmit lets it through untinted (rgbft <r, g, b, f, t>).
struct ColorFT {
    RGB rgb;
    double filter = 0, transmit = 0;
    bool operator==(const ColorFT &o) const = default;
    // What passes through the surface: rgb × filter + transmit (POV-Ray's TransmittedColour).
    RGB Transmitted() const {
        return {rgb.r * filter + transmit, rgb.g * filter + transmit, rgb.b * filter + transmit};
    }
    // The share of the surface's own light (POV-Ray 3.7's opacity; 1 - filter × max(rgb) -
    // transmit for scenes older than 3.7).
    double Opacity(bool legacy) const {
        return legacy ? 1 - (filter * rgb.Max() + transmit) : 1 - filter - transmit;
    }
    ColorFT Lerp(const ColorFT &o, double t) const {
        return {rgb * (1 - t) + o.rgb * t, filter * (1 - t) + o.filter * t,
                transmit * (1 - t) + o.transmit * t};
    }
};

// A POV-Ray pattern: a function of the point in pattern space with values in [0, 1] (continuous
// patterns, shaped by the wave, frequency and phase, then looked up in a colour map) or a cell
// index (discrete patterns: checker 0-1, hexagon 0-2, brick 0 mortar / 1 brick).
struct PatternDesc {
    enum class Kind {
        Checker,
        Hexagon,
        Brick,  // discrete
        Gradient,
        Radial,
        Onion,
        Spiral1,
        Spiral2,
        Boxed,
        Spherical,
        Cylindrical,
        Planar,
        Wood,
        Marble,
        Leopard,
        Bozo,
        Granite,
        Wrinkles,
        Dents,
        Agate  // noise (core/render/noise.h)
    };
    enum class Wave { Ramp, Sine, Triangle, Scallop, Cubic, Poly };
    Kind kind = Kind::Checker;
    Vec3 gradient{1, 0, 0};  // gradient: the axis (the value is the point's dot with it)
    int arms = 0;            // spiral1, spiral2
    Vec3 brickSize{8, 3, 4.5};
    double mortar = 0.5;
    Wave wave = Wave::Ramp;
    double frequency = 1, phase = 0, exponent = 1;  // exponent: poly_wave's
    // POV-Ray's classic turbulence: the point is displaced by DTurbulence × turbulence before
    // the pattern (marble and wood use it inside instead, spirals both ways, agate always).
    Vec3 turbulence{0, 0, 0};
    int octaves = 6;
    float omega = 0.5f, lambda = 2.0f;  // single precision, as POV-Ray keeps them
    double agateTurbulence = 1;         // agate_turb
    int noiseGenerator = 2;             // noise_generator 1, 2 (POV-Ray's default) or 3
    bool operator==(const PatternDesc &o) const = default;
    bool Discrete() const {
        return kind == Kind::Checker || kind == Kind::Hexagon || kind == Kind::Brick;
    }
    int Cells() const { return kind == Kind::Hexagon ? 3 : 2; }  // discrete patterns
};

// The SDL and native names of the kinds and waves, indexed by the enums.
inline constexpr const char *kPatternNames[] = {
    "checker", "hexagon", "brick",     "gradient",    "radial", "onion", "spiral1",
    "spiral2", "boxed",   "spherical", "cylindrical", "planar", "wood",  "marble",
    "leopard", "bozo",    "granite",   "wrinkles",    "dents",  "agate"};
inline constexpr const char *kWaveNames[] = {"ramp",    "sine",  "triangle",
                                             "scallop", "cubic", "poly"};

struct ColorMapEntry {
    double value = 0;
    ColorFT color;
    bool operator==(const ColorMapEntry &o) const = default;
};

// A pattern pigment: discrete patterns take one colour per cell (colors), continuous ones a
// colour map (sorted by value; between two entries the colour is interpolated, beyond the ends
// it is the end's colour).
struct PigmentDesc {
    PatternDesc pattern;
    std::vector<ColorFT> colors;
    std::vector<ColorMapEntry> colorMap;
    // Pattern space → the space of the object the material is attached to (POV-Ray: the
    // pigment's own transforms, then the object's transforms written after the texture).
    Transform objectFromPattern;
    bool operator==(const PigmentDesc &o) const = default;
};

struct SlopeMapEntry {
    double value = 0, height = 0, slope = 0;  // [value <height, slope>]
    bool operator==(const SlopeMapEntry &o) const = default;
};

// normal { pattern bump_size ... }: the surface normal perturbed by a pattern. Bumps, dents and
// wrinkles use their noise gradients (POV-Ray's normal-only forms); every other pattern its
// slope, from samples `accuracy` apart, shaped by the slope map.
struct NormalDesc {
    enum class Form { Slope, Bumps, Dents, Wrinkles };
    Form form = Form::Slope;
    PatternDesc pattern;
    double amount = 0.5;     // bump_size
    double accuracy = 0.02;  // POV-Ray's accuracy (sample spacing)
    std::vector<SlopeMapEntry> slopeMap;
    Transform objectFromPattern;  // as PigmentDesc's
    bool operator==(const NormalDesc &o) const = default;
};

struct Material {
    RGB color{1, 1, 1};  // pigment { rgb <...> }; with a pattern: its average, for previews
    double filter = 0, transmit = 0;             // pigment { rgbft <..., f, t> }
    std::shared_ptr<const PigmentDesc> pigment;  // a pattern pigment; null: the colour above
    std::shared_ptr<const NormalDesc> normal;    // normal { }; null: the surface's own
    double ambient = 0.1;                        // finish { ambient }
    double diffuse = 0.6;                        // finish { diffuse }
    double brilliance = 1;                       // finish { brilliance }
    double phong = 0;                            // finish { phong }
    double phongSize = 40;                       // finish { phong_size }
    double specular = 0;                         // finish { specular }
    double roughness = 0.05;                     // finish { roughness }
    double reflection = 0;                       // finish { reflection }
    // interior { ior fade_distance fade_power fade_color }: the object's inside, for the rays it
    // transmits. fade_distance 0: no fading.
    double ior = 1;
    double fadeDistance = 0, fadePower = 0;
    RGB fadeColor{0, 0, 0};
    // Set by BuildObjects (core/build), not by importers: render space → pattern space.
    // (and of the normal's pattern)
    Transform patternFromRender, normalFromRender;

    ColorFT PlainColor() const { return {color, filter, transmit}; }
    bool Transparent() const {
        if (!pigment) return filter != 0 || transmit != 0;
        auto clear = [](const ColorFT &c) { return c.filter != 0 || c.transmit != 0; };
        return std::any_of(pigment->colors.begin(), pigment->colors.end(), clear) ||
               std::any_of(pigment->colorMap.begin(), pigment->colorMap.end(),
                           [&](const ColorMapEntry &e) { return clear(e.color); });
    }
    bool operator==(const Material &o) const {
        auto samePigment = [&] {
            return pigment == o.pigment || (pigment && o.pigment && *pigment == *o.pigment);
        };
        auto sameNormal = [&] {
            return normal == o.normal || (normal && o.normal && *normal == *o.normal);
        };
        return color == o.color && filter == o.filter && transmit == o.transmit && samePigment() &&
               sameNormal() && ambient == o.ambient && diffuse == o.diffuse &&
               brilliance == o.brilliance && phong == o.phong && phongSize == o.phongSize &&
               specular == o.specular && roughness == o.roughness && reflection == o.reflection &&
               ior == o.ior && fadeDistance == o.fadeDistance && fadePower == o.fadePower &&
               fadeColor == o.fadeColor;
    }
};

}  // namespace zs
