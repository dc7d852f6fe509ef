// The values an SDL scene computes with: numbers, vectors and colours, strings, arrays, objects
// under construction, textures, cameras, functions, transforms, colour maps and macros.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "importers/pov/pov_importer.h"
#include "importers/pov/sdl_function.h"
#include "importers/pov/sdl_lexer.h"

namespace zs::pov {

// Floats, vectors (2 to 5 components) and colours share POV-Ray's 5-component representation:
// a float used where a vector is expected is promoted to every component.
struct Num {
    int n = 1;           // 1 = float, 2..5 = vector
    bool color = false;  // r g b filter transmit
    double c[5] = {0, 0, 0, 0, 0};
    static Num Float(double v) {
        Num r;
        r.c[0] = v;
        return r;
    }
    static Num Vec(double x, double y, double z) {
        Num r;
        r.n = 3;
        r.c[0] = x, r.c[1] = y, r.c[2] = z;
        return r;
    }
    double At(int i) const { return n == 1 ? c[0] : (i < n ? c[i] : 0.0); }
    Vec3 V3() const { return {At(0), At(1), At(2)}; }
};

// Appearance: what the native Material holds, plus what the importer had to approximate.
// interior { ior fade_distance fade_power fade_color }: kept apart from the texture, as POV-Ray
// keeps it, and merged into the object's material when the object is finished.
struct InteriorVal {
    double ior = 1, fadeDistance = 0, fadePower = 0, caustics = 0;
    RGB fadeColor{0, 0, 0};
    // What it asks for that zeroset draws without ("file:line:col: interior dispersion"):
    // listed when an object uses it, not where it is declared (glass.inc declares many).
    std::vector<std::string> approximations;
};

struct Texture {
    Material m;  // the pigment's filter and transmit in m.filter, m.transmit
    std::optional<InteriorVal> interior;      // material { interior { } }, finish { ior }
    std::vector<std::string> approximations;  // "pattern pigment 'granite' (average colour)"
};

struct ObjectVal;
struct Array;
struct Value;

struct CameraVal {
    CameraDesc desc;
    std::vector<TransformOp> transforms;
};

struct MacroDef {
    std::string name;
    std::vector<std::string> params;
    int file = -1;              // the token vector it lives in
    size_t begin = 0, end = 0;  // body tokens [begin, end), end at its #end
    Token where;
};

// A colour map: entries (value, colour); a pigment map's entries hold pigments' colours (their
// averages) and, where an entry is a pattern, the pigment itself (parallel to entries; null for
// a colour), with the notes on what that pigment approximates.
struct ColorMap {
    std::vector<std::pair<double, Num>> entries;
    std::vector<std::shared_ptr<const PigmentDesc>> pigments;
    std::vector<std::string> approximations;
};

struct Opaque {  // a block the importer reads but does not model (normal, interior, media, ...)
    std::string kind;
    // A declared sky_sphere, read (and what it approximates, listed where it is used).
    std::shared_ptr<const SkySphereDesc> sky;
    std::vector<std::string> approximations;
};

using ValueData = std::variant<std::monostate, Num, std::string, std::shared_ptr<Array>,
                               std::shared_ptr<ObjectVal>, Texture, CameraVal,
                               std::shared_ptr<FunctionDef>, std::vector<TransformOp>, ColorMap,
                               Opaque, std::shared_ptr<MacroDef>, InteriorVal>;

enum class VKind {
    None,
    Num,
    String,
    Array,
    Object,
    Texture,
    Camera,
    Function,
    Transform,
    ColorMap,
    Opaque,
    Macro,
    Interior
};

struct Value {
    ValueData d;
    // Texture values also say which part they came from, so `pigment { P }` can take a
    // pigment identifier and `finish { F }` a finish identifier.
    enum class TexPart { Texture, Pigment, Finish, Normal };
    TexPart part = TexPart::Texture;
    VKind Kind() const { return VKind(d.index()); }
    const char *KindName() const;
};

struct Array {
    std::vector<int> dims;
    std::vector<std::optional<Value>> items;  // row-major
};

// An object under construction: the desc plus what POV-Ray keeps beside it.
struct ObjectVal {
    ObjectDesc desc;
    std::optional<Texture> texture;          // the object's own texture, if any
    std::optional<Texture> interiorTexture;  // interior_texture { }, if any
    bool isLight = false;
    LightDesc light;
    std::vector<LightDesc> lights;  // light sources inside a CSG
    // The looks_like objects of the light (or of the lights inside), placed as the lights are.
    std::vector<ObjectDesc> looksLike;
    bool hadTextureBlock = false;         // a second texture { } layers on top
    std::optional<InteriorVal> interior;  // the object's interior { }, if any
    std::string povKind;  // the SDL keyword it was written with (sphere, cylinder, ...)
};

}  // namespace zs::pov
