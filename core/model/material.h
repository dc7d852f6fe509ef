// POV-Ray 3.7's classic texture: a pigment (a colour, or a pattern of colours, each with filter and
// transmit), an optional normal pattern, the classic finish, layers under it, and the interior a
// transparent object refracts and fades with. Shaded by RenderScene::Shade
// (core/render/render.cpp), formula for formula POV-Ray's (trace.cpp ComputeLightedTexture): per
// layer, top first, colour × (ambient light × ambient + emission) × opacity; per light reaching
// the point, the light's colour × (colour × diffuse × opacity · cos^brilliance + phong ·
// cos_R^phong_size + specular · cos_H^(1/roughness)), highlights tinted by metallic, the whole
// tinted by irid; all of it × what the layers above let through; plus each layer's reflectivity
// × its reflected ray's colour; plus the transmitted ray's colour × the product of the layers'
// (colour × filter + transmit), refracted by the interior's ior and faded with distance.
// Patterns are evaluated by core/render/pattern.h. Defaults are POV-Ray's, except the colour,
// which POV-Ray leaves black.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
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

struct PigmentDesc;
class ExprProgram;

// pigment { function { body } }: the value of an expression in x, y and z (the native language,
// core/expr/expr.h) at the point; POV-Ray takes a value above 1 modulo 1. The expression may call
// pattern functions (`function { pattern { P } }`: P's value) and pigment functions
// (`function { pigment { P } }`: one of P's colour components) by name, at the point its three
// arguments give; P's own transforms (objectFromPattern) apply there.
struct FunctionPatternDesc {
    struct Called {
        std::string name;      // as the expression calls it
        bool pigment = false;  // a pigment function (else a pattern function)
        std::shared_ptr<const PigmentDesc> source;
        inline bool operator==(const Called &o) const;
    };
    std::string expression;
    std::vector<Called> functions;
    std::shared_ptr<const ExprProgram> program;  // compiled from expression (never null in a scene)
    bool operator==(const FunctionPatternDesc &o) const {
        return expression == o.expression && functions == o.functions;
    }
};

// The colour components a pigment function gives, in the order of the names below, and their
// names as the native expression writes them (F.red(x, y, z)); gray is POV-Ray's greyscale.
inline constexpr const char *kPigmentFunctionMembers[] = {"red",    "green",    "blue",
                                                          "filter", "transmit", "gray"};
inline constexpr int kPigmentFunctionMemberCount = 6;

// The names the expression may call, in call-index order: F for a pattern function, F.red ...
// F.gray for a pigment function (kPigmentFunctionMembers).
std::vector<std::string> FunctionPatternNames(const FunctionPatternDesc &f);
// Parses the expression with those names into f.program; the error's text if it does not parse.
std::optional<std::string> CompileFunctionPattern(FunctionPatternDesc &f);

// An image's pixels as an image_map reads them: rgb decoded into the scene's working space (as
// POV-Ray decodes the file's gamma), filter 0 and transmit 1 - alpha; five floats a pixel, rows
// from the top.
struct ImagePixels {
    int width = 0, height = 0;
    std::vector<float> rgbft;
    std::vector<std::uint8_t> indices;  // a palette image's, one a pixel (else empty)
};

// pigment { image_map { "file" map_type once interpolate filter all transmit all ... } }: the
// image wrapped around the pattern space as POV-Ray's map types do (0 planar: the unit square
// of x-y, repeated; 1 spherical and 2 cylindrical: around the y axis; 5 torus: around the
// torus of major radius 1 in x-z), looked up without interpolation or with POV-Ray's bilinear
// (2), bicubic (3) or normalized-distance (4) one. Outside a `once` image the pigment is clear
// (transmit 1).
struct ImageMapDesc {
    std::string file;  // as the scene names it
    std::string path;  // the file read
    int mapType = 0;
    int interpolate = 0;
    bool once = false;
    double filterAll = 0, transmitAll = 0;
    // The file's decoding gamma as the scene gives it (image_map's gamma): 0 the file's own (or
    // the scene's rule), -1 sRGB, else a power law.
    double gamma = 0;
    double repeatU = 1, repeatV = 1, offsetU = 0, offsetV = 0;
    // normal { bump_map { } } and texture { material_map { } }: the image's heights or texture
    // numbers, its values as stored unless `gamma` names the file's (POV-Ray does not
    // gamma-correct them), mapped as an image map.
    bool bump = false;
    std::shared_ptr<const ImagePixels> pixels;  // read at import
    // The same file read the same way (whatever name the scene gave it).
    bool operator==(const ImageMapDesc &o) const {
        return path == o.path && mapType == o.mapType && interpolate == o.interpolate &&
               once == o.once && filterAll == o.filterAll && transmitAll == o.transmitAll &&
               gamma == o.gamma && repeatU == o.repeatU && repeatV == o.repeatV &&
               offsetU == o.offsetU && offsetV == o.offsetV && bump == o.bump;
    }
};

// Some pixel of the image map lets light through, or the pigment is clear outside it.
inline bool ImageClear(const ImageMapDesc &im) {
    if (im.once || im.filterAll != 0 || im.transmitAll != 0 || !im.pixels) return true;
    const std::vector<float> &p = im.pixels->rgbft;
    for (size_t i = 0; i + 4 < p.size(); i += 5)
        if (p[i + 3] != 0 || p[i + 4] != 0) return true;
    return false;
}

// A warp { } of POV-Ray's, or a transform written between warps: one step of the point's way
// from the object's space to the pattern's (POV-Ray's Warp_EPoint).
struct WarpDesc {
    enum class Kind { Transform, Turbulence, Repeat, BlackHole };
    Kind kind = Kind::Transform;
    // Transform: the space after the step in the space before it (the point moves by the
    // inverse), as PigmentDesc::objectFromPattern.
    Transform transform;
    // warp { turbulence <v> octaves omega lambda }: the point displaced by DTurbulence x v.
    Vec3 turbulence{0, 0, 0};
    int octaves = 6;
    float omega = 0.5f, lambda = 2.0f;
    // warp { repeat <axis x width> offset <v> flip <f> }: the slab [0, width) along the axis
    // repeated, each copy moved by offset, every other one mirrored along the flipped axes
    // (flip: 1 or -1 per axis).
    int axis = 0;
    double width = 1;
    Vec3 offset{0, 0, 0}, flip{1, 1, 1};
    // warp { black_hole <center>, radius falloff strength inverse repeat <r> turbulence <u> }:
    // points within the radius pulled toward the centre (pushed away: inverse) by
    // ((radius - d) / radius)^falloff x strength (at most all the way), repeated over a grid of
    // cells of size `repeat` (its zero components: not repeated), each cell's centre moved by up
    // to `uncertainty` (POV-Ray's random table at the cell's hash).
    Point3 center{0, 0, 0};
    double radius = 1, falloff = 2, strength = 1;
    bool inverse = false;
    bool repeats = false, uncertain = false;
    Vec3 repeat{0, 0, 0}, uncertainty{0, 0, 0};
    bool operator==(const WarpDesc &o) const = default;
};
// The most warps one pattern may have (natively; the SDL reader bounds them by its tokens).
inline constexpr size_t kMaxWarps = 64;

// The most wave sources ripples and waves may sum (global_settings { number_of_waves }).
inline constexpr int kMaxPatternWaves = 1000;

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
        Agate,  // noise (core/render/noise.h)
        Cells,
        Crackle,  // cells of a lattice of random points (Voronoi)
        Ripples,
        Waves,           // sums of waves from random sources
        PigmentPattern,  // the greyscale of a pigment
        ImageMap,        // a pigment only: an image's colours (ImageMapDesc)
        Function,        // an expression's value (FunctionPatternDesc)
        Average,         // a pigment only: its pigment map's pigments, weighted by their values
        Quilted          // a cubic of the distance from each unit cube's centre (control0, 1)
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
    // crackle: the distances to the nearest three points weighted by form, in the metric's
    // norm, plus offset; solid: the noise at the nearest point (one value per cell).
    Vec3 crackleForm{-1, 1, 0};
    double crackleMetric = 2, crackleOffset = 0;
    bool crackleSolid = false;
    int waves = 10;  // ripples, waves: global_settings { number_of_waves }
    // quilted: the Bezier control values of the cubic in the distance from the cell's centre.
    double control0 = 1, control1 = 1;
    // pigment_pattern: the pigment whose greyscale is the value (its transforms relative to
    // this pattern's space).
    std::shared_ptr<const PigmentDesc> pigment;
    std::shared_ptr<const ImageMapDesc> image;            // image_map
    std::shared_ptr<const FunctionPatternDesc> function;  // function
    // warp { }s and the transforms between them, in the order they move the point after
    // objectFromPattern's inverse (the reverse of the order the SDL writes them), before the
    // classic turbulence above, which POV-Ray always applies last.
    std::vector<WarpDesc> warps;
    inline bool operator==(const PatternDesc &o) const;
    bool Discrete() const {
        return kind == Kind::Checker || kind == Kind::Hexagon || kind == Kind::Brick;
    }
    int Cells() const { return kind == Kind::Hexagon ? 3 : 2; }  // discrete patterns
};

// The SDL and native names of the kinds and waves, indexed by the enums.
inline constexpr const char *kPatternNames[] = {
    "checker", "hexagon", "brick",     "gradient",        "radial",    "onion",    "spiral1",
    "spiral2", "boxed",   "spherical", "cylindrical",     "planar",    "wood",     "marble",
    "leopard", "bozo",    "granite",   "wrinkles",        "dents",     "agate",    "cells",
    "crackle", "ripples", "waves",     "pigment_pattern", "image_map", "function", "average",
    "quilted"};
inline constexpr const char *kWaveNames[] = {"ramp",    "sine",  "triangle",
                                             "scallop", "cubic", "poly"};

// A colour map's (or pigment map's) entry: at `value`, the colour, or a pigment of its own
// (pigment_map), evaluated in the enclosing pattern's space at the point its turbulence moved;
// `color` is then that pigment's average, for previews.
struct ColorMapEntry {
    double value = 0;
    ColorFT color;
    std::shared_ptr<const PigmentDesc> pigment;
    inline bool operator==(const ColorMapEntry &o) const;
};

// A pattern pigment: discrete patterns take one colour per cell (colors), continuous ones a
// colour map (sorted by value; between two entries the colour is interpolated, beyond the ends
// it is the end's colour).
struct PigmentDesc {
    PatternDesc pattern;
    std::vector<ColorFT> colors;
    // A discrete pattern's cells that hold a pigment of their own (checker pigment { } ...):
    // empty, or one per cell, null where the cell is its colour.
    std::vector<std::shared_ptr<const PigmentDesc>> cellPigments;
    std::vector<ColorMapEntry> colorMap;
    // Pattern space → the space of the object the material is attached to (POV-Ray: the
    // pigment's own transforms, then the object's transforms written after the texture).
    Transform objectFromPattern;
    // uv_mapping: the pattern is evaluated at (u, v, 0), the surface's texture coordinates,
    // through objectFromPattern's inverse (shapes without coordinates: at the point, as without).
    bool uvMapping = false;
    bool operator==(const PigmentDesc &o) const {
        if (cellPigments.size() != o.cellPigments.size()) return false;
        for (size_t i = 0; i < cellPigments.size(); ++i)
            if (!(cellPigments[i] == o.cellPigments[i] ||
                  (cellPigments[i] && o.cellPigments[i] && *cellPigments[i] == *o.cellPigments[i])))
                return false;
        return pattern == o.pattern && colors == o.colors && colorMap == o.colorMap &&
               objectFromPattern == o.objectFromPattern && uvMapping == o.uvMapping;
    }
    // Some cell or map entry is a pigment of its own.
    bool Nested() const {
        return std::any_of(cellPigments.begin(), cellPigments.end(),
                           [](const auto &p) { return p != nullptr; }) ||
               std::any_of(colorMap.begin(), colorMap.end(),
                           [](const ColorMapEntry &e) { return e.pigment != nullptr; });
    }
    // Some colour it can show lets light through.
    bool Clear() const {
        auto clear = [](const ColorFT &c) { return c.filter != 0 || c.transmit != 0; };
        if (pattern.image) return ImageClear(*pattern.image);
        return std::any_of(colors.begin(), colors.end(), clear) ||
               std::any_of(cellPigments.begin(), cellPigments.end(),
                           [](const auto &p) { return p && p->Clear(); }) ||
               std::any_of(colorMap.begin(), colorMap.end(), [&](const ColorMapEntry &e) {
                   return e.pigment ? e.pigment->Clear() : clear(e.color);
               });
    }
};

bool PatternDesc::operator==(const PatternDesc &o) const {
    return kind == o.kind && gradient == o.gradient && arms == o.arms && brickSize == o.brickSize &&
           mortar == o.mortar && wave == o.wave && frequency == o.frequency && phase == o.phase &&
           exponent == o.exponent && turbulence == o.turbulence && octaves == o.octaves &&
           omega == o.omega && lambda == o.lambda && agateTurbulence == o.agateTurbulence &&
           noiseGenerator == o.noiseGenerator && crackleForm == o.crackleForm &&
           crackleMetric == o.crackleMetric && crackleOffset == o.crackleOffset &&
           crackleSolid == o.crackleSolid && waves == o.waves && control0 == o.control0 &&
           control1 == o.control1 && warps == o.warps &&
           (pigment == o.pigment || (pigment && o.pigment && *pigment == *o.pigment)) &&
           (image == o.image || (image && o.image && *image == *o.image)) &&
           (function == o.function || (function && o.function && *function == *o.function));
}

bool FunctionPatternDesc::Called::operator==(const Called &o) const {
    return name == o.name && pigment == o.pigment &&
           (source == o.source || (source && o.source && *source == *o.source));
}

bool ColorMapEntry::operator==(const ColorMapEntry &o) const {
    return value == o.value && color == o.color &&
           (pigment == o.pigment || (pigment && o.pigment && *pigment == *o.pigment));
}

struct SlopeMapEntry {
    double value = 0, height = 0, slope = 0;  // [value <height, slope>]
    bool operator==(const SlopeMapEntry &o) const = default;
};

// normal { pattern bump_size ... }: the surface normal perturbed by a pattern. Bumps, dents and
// wrinkles use their noise gradients (POV-Ray's normal-only forms), ripples and waves the
// directions to their sources (as POV-Ray always does for them); every other pattern its slope,
// from samples `accuracy` apart, shaped by the slope map.
struct NormalDesc;

// A normal map's entry: at `value` (a weight, in an average), the normal perturbed by `normal`
// (null: as it comes), in the enclosing normal's pattern space at the point its warps moved.
struct NormalMapEntry {
    double value = 0;
    std::shared_ptr<const NormalDesc> normal;
    inline bool operator==(const NormalMapEntry &o) const;
};

struct NormalDesc {
    enum class Form { Slope, Bumps, Dents, Wrinkles };
    Form form = Form::Slope;
    PatternDesc pattern;
    double amount = 0.5;     // bump_size
    double accuracy = 0.02;  // POV-Ray's accuracy (sample spacing)
    std::vector<SlopeMapEntry> slopeMap;
    // pattern image_map: POV-Ray's bump_map, the image's greyscale × bump_size as a height
    // field over its pixels, whose slope turns the normal.
    // normal_map { [v N] ... } on a continuous pattern, a normal per cell (checker normal { },
    // normal { }: one entry per cell, valued by its index), or `average normal_map { [w N] ... }`
    // (pattern Average): the pattern's value picks the entries and blends their normals (POV-Ray's
    // Perturb_Normal); the average weighs them all. Empty: the pattern's own bumps or slope.
    std::vector<NormalMapEntry> normalMap;
    Transform objectFromPattern;  // as PigmentDesc's
    bool operator==(const NormalDesc &o) const = default;
};

bool NormalMapEntry::operator==(const NormalMapEntry &o) const {
    return value == o.value && (normal == o.normal || (normal && o.normal && *normal == *o.normal));
}

struct TextureMapDesc;

// The most layers one texture may have (the renderer keeps each layer's state on the stack).
inline constexpr size_t kMaxTextureLayers = 32;

struct Material;

// A texture and its share of a surface point.
struct WeightedTexture {
    double weight;
    const Material *texture;
};

// Textures that share a surface by weights varying over it: a blob whose components have
// textures of their own (POV-Ray's Blob::Determine_Textures). Set by BuildObjects.
class TextureBlend {
  public:
    virtual ~TextureBlend() = default;
    // The textures at render-space point p, with weights summing to 1 (appended to out; none
    // appended: the object's own texture).
    virtual void At(const Point3 &p, std::vector<WeightedTexture> &out) const = 0;
};

// One texture layer's or a plain texture's finish values, and the layers under it.
struct Material {
    RGB color{1, 1, 1};  // pigment { rgb <...> }; with a pattern: its average, for previews
    double filter = 0, transmit = 0;             // pigment { rgbft <..., f, t> }
    std::shared_ptr<const PigmentDesc> pigment;  // a pattern pigment; null: the colour above
    std::shared_ptr<const NormalDesc> normal;    // normal { }; null: the surface's own
    RGB ambient{0.1, 0.1, 0.1};                  // finish { ambient }
    RGB emission;                                // finish { emission } (POV-Ray 3.7)
    double diffuse = 0.6;                        // finish { diffuse }
    double diffuseBack = 0;                      // finish { diffuse front, back }
    double brilliance = 1;                       // finish { brilliance }
    double phong = 0;                            // finish { phong }
    double phongSize = 40;                       // finish { phong_size }
    double specular = 0;                         // finish { specular }
    double roughness = 0.05;                     // finish { roughness }
    double metallic = 0;                         // finish { metallic }: highlights take the colour
    double crand = 0;                            // finish { crand }: graininess
    // finish { irid { amount thickness t turbulence u } }: thin-film interference.
    double irid = 0, iridThickness = 0, iridTurbulence = 0;
    // finish { reflection { min, max fresnel falloff exponent metallic } }: the reflectivity
    // facing the ray (min) and at grazing incidence (max), blended by (1 - cos)^falloff or by
    // Fresnel's formula for the interior's ior; the reflected colour is raised to 1/exponent.
    // reflection x (one value) sets both.
    RGB reflectionMin, reflectionMax;
    bool fresnel = false;
    double reflectionFalloff = 1, reflectionExponent = 1, reflectionMetallic = 0;
    bool conserveEnergy = false;  // finish { conserve_energy }: reflection takes from transmission
    // interior { ior fade_distance fade_power fade_color }: the object's inside, for the rays it
    // transmits. fade_distance 0: no fading. (Only the top layer's is used.)
    double ior = 1;
    double fadeDistance = 0, fadePower = 0;
    RGB fadeColor{0, 0, 0};
    // interior { caustics c }: POV-Ray's fake caustics, light passing through the surface in
    // a shadow brightened by 1 + |cos|^(45 c) at each crossing (0: none).
    double caustics = 0;
    // texture { } texture { } on one object: the layers under this one, top first (POV-Ray puts
    // a later texture on top of an earlier one); each layer has its own pigment, normal and
    // finish, and shows where the layers above it let light through.
    std::vector<Material> under;
    // interior_texture { }: the texture the back of the surface shows (where its outward normal
    // faces away from the ray); one layer, no interior of its own (the object's is used).
    std::shared_ptr<const Material> inside;
    // A patterned texture (texture_map, texture { checker texture {} texture {} }, tiles,
    // average): the textures a pattern blends, each shaded on its own; this material's own
    // pigment, normal, finish and layers are then unused (its interior is the object's).
    std::shared_ptr<const TextureMapDesc> textureMap;
    // Set by BuildObjects (core/build), not by importers: render space → pattern space (and of
    // the normal's pattern), and the object's double_illuminate (ObjectDesc).
    Transform patternFromRender, normalFromRender;
    bool doubleIlluminate = false;
    // Set by BuildObjects on an object whose surface blends textures (see TextureBlend); the
    // material itself is then only the object's interior and flags.
    std::shared_ptr<const TextureBlend> blend;

    ColorFT PlainColor() const { return {color, filter, transmit}; }
    bool Reflects() const { return !reflectionMin.IsBlack() || !reflectionMax.IsBlack(); }
    // Some layer's pigment is evaluated at the surface's texture coordinates (uv_mapping).
    inline bool MapsUv() const;
    inline bool Transparent() const;
    inline bool operator==(const Material &o) const;
};

// A patterned texture: the pattern's value at a point picks the textures (a discrete pattern's
// cell picks one; a continuous pattern's value falls between two entries of the map, whose
// shaded colours are blended linearly; average: every texture, weighted by its value). The
// textures' own patterns sit in this pattern's space, evaluated at the point the pattern's
// turbulence moved (POV-Ray's ComputeOneTextureColour).
// pattern image_map: POV-Ray's material_map, the texture of the image's palette index at the
// point (its red × 255 for an image without a palette; 0 outside a `once` image), modulo the
// count where it is above it, held at the last where it equals it.
struct TextureMapDesc {
    PatternDesc pattern;
    Transform objectFromPattern;  // as PigmentDesc's
    bool average = false;
    std::vector<double> values;      // continuous and average: one per texture, not decreasing
    std::vector<Material> textures;  // discrete: one per cell
    bool operator==(const TextureMapDesc &o) const = default;
};

// Moves every pattern of m by t (objectFromPattern becomes t × objectFromPattern): its
// pigment's and normal's, its layers', and a patterned texture's with its textures' (whose
// patterns sit in its pattern's space). A uv_mapping pigment stays: it lives in the surface's
// texture coordinates, which no transform of the object moves.
inline void MovePatterns(Material &m, const Transform &t) {
    if (m.pigment && !m.pigment->uvMapping) {
        auto pig = std::make_shared<PigmentDesc>(*m.pigment);
        pig->objectFromPattern = t * pig->objectFromPattern;
        m.pigment = pig;
    }
    if (m.normal) {
        auto nd = std::make_shared<NormalDesc>(*m.normal);
        nd->objectFromPattern = t * nd->objectFromPattern;
        m.normal = nd;
    }
    for (Material &layer : m.under) MovePatterns(layer, t);
    if (m.textureMap) {
        auto map = std::make_shared<TextureMapDesc>(*m.textureMap);
        map->objectFromPattern = t * map->objectFromPattern;
        for (Material &inner : map->textures) MovePatterns(inner, t);
        m.textureMap = map;
    }
}

// Calls f on a pattern and on every pattern it holds: pigment_pattern's pigment's, and those of
// the pigments and patterns a function pattern calls.
template <class F>
void ForEachPattern(const PatternDesc &pat, F &&f);

// The same for every pattern of a pigment: its own, and its cells' and map entries' pigments'.
template <class F>
void ForEachPattern(const PigmentDesc &pig, F &&f) {
    ForEachPattern(pig.pattern, f);
    for (const auto &cell : pig.cellPigments)
        if (cell) ForEachPattern(*cell, f);
    for (const ColorMapEntry &e : pig.colorMap)
        if (e.pigment) ForEachPattern(*e.pigment, f);
}

template <class F>
void ForEachPattern(const PatternDesc &pat, F &&f) {
    f(pat);
    if (pat.pigment) ForEachPattern(*pat.pigment, f);
    if (pat.function)
        for (const FunctionPatternDesc::Called &c : pat.function->functions)
            if (c.source) ForEachPattern(*c.source, f);
}

// The same for a normal's pattern and its map entries' normals.
template <class F>
void ForEachPattern(const NormalDesc &nd, F &&f) {
    ForEachPattern(nd.pattern, f);
    for (const NormalMapEntry &e : nd.normalMap)
        if (e.normal) ForEachPattern(*e.normal, f);
}

// The same for every pattern of a material: its pigment's, normal's, layers', patterned
// texture's and interior texture's.
template <class F>
void ForEachPattern(const Material &m, F &&f) {
    if (m.pigment) ForEachPattern(*m.pigment, f);
    if (m.normal) ForEachPattern(*m.normal, f);
    for (const Material &layer : m.under) ForEachPattern(layer, f);
    if (m.textureMap) {
        ForEachPattern(m.textureMap->pattern, f);
        for (const Material &t : m.textureMap->textures) ForEachPattern(t, f);
    }
    if (m.inside) ForEachPattern(*m.inside, f);
}

bool Material::Transparent() const {
    if (textureMap)
        return std::any_of(textureMap->textures.begin(), textureMap->textures.end(),
                           [](const Material &m) { return m.Transparent(); }) ||
               (inside && inside->Transparent());
    const bool top = pigment ? pigment->Clear() : filter != 0 || transmit != 0;
    // A layered texture is see-through only where every layer is.
    return (top && std::all_of(under.begin(), under.end(),
                               [](const Material &m) { return m.Transparent(); })) ||
           (inside && inside->Transparent());
}

bool Material::MapsUv() const {
    auto maps = [](const Material &m) { return m.pigment && m.pigment->uvMapping; };
    return maps(*this) || (!under.empty() && std::any_of(under.begin(), under.end(), maps));
}

bool Material::operator==(const Material &o) const {
    auto samePigment = [&] {
        return pigment == o.pigment || (pigment && o.pigment && *pigment == *o.pigment);
    };
    auto sameNormal = [&] {
        return normal == o.normal || (normal && o.normal && *normal == *o.normal);
    };
    auto sameInside = [&] {
        return inside == o.inside || (inside && o.inside && *inside == *o.inside);
    };
    return sameInside() && color == o.color && filter == o.filter && transmit == o.transmit &&
           samePigment() && sameNormal() && ambient == o.ambient && emission == o.emission &&
           diffuse == o.diffuse && diffuseBack == o.diffuseBack && brilliance == o.brilliance &&
           phong == o.phong && phongSize == o.phongSize && specular == o.specular &&
           roughness == o.roughness && metallic == o.metallic && crand == o.crand &&
           irid == o.irid && iridThickness == o.iridThickness &&
           iridTurbulence == o.iridTurbulence && reflectionMin == o.reflectionMin &&
           reflectionMax == o.reflectionMax && fresnel == o.fresnel &&
           reflectionFalloff == o.reflectionFalloff && reflectionExponent == o.reflectionExponent &&
           reflectionMetallic == o.reflectionMetallic && conserveEnergy == o.conserveEnergy &&
           ior == o.ior && fadeDistance == o.fadeDistance && fadePower == o.fadePower &&
           fadeColor == o.fadeColor && caustics == o.caustics && under == o.under &&
           (textureMap == o.textureMap ||
            (textureMap && o.textureMap && *textureMap == *o.textureMap)) &&
           blend == o.blend;
}

}  // namespace zs
