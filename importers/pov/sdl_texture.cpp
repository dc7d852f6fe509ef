// Textures and transforms: see sdl_texture.h.
#include "importers/pov/sdl_texture.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/format.h"
#include "core/mutation.h"
#include "core/render/image_io.h"

namespace zs::pov {

namespace {

const std::set<std::string> kPatterns = {
    "agate",        "aoi",       "average",       "boxed",      "brick",     "bozo",
    "bumps",        "cells",     "checker",       "crackle",    "cubic",     "cylindrical",
    "density_file", "dents",     "facets",        "function",   "gradient",  "granite",
    "hexagon",      "image_map", "image_pattern", "julia",      "leopard",   "magnet",
    "mandel",       "marble",    "object",        "onion",      "pavement",  "pigment_pattern",
    "planar",       "quilted",   "radial",        "ripples",    "slope",     "spherical",
    "spiral1",      "spiral2",   "spotted",       "square",     "tiling",    "triangular",
    "waves",        "wood",      "wrinkles",      "uv_mapping", "projection"};

TransformOp MakeOp(TransformOp::Kind k, Vec3 v) {
    TransformOp op;
    op.kind = k;
    op.v = v;
    return op;
}

TransformOp MatrixOp(const Transform &t) {
    TransformOp op;
    op.kind = TransformOp::Kind::Matrix;
    const Matrix4 &m = t.GetMatrix();
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) op.m[col * 3 + row] = m.m[row][col];
    op.m[9] = m.m[0][3];
    op.m[10] = m.m[1][3];
    op.m[11] = m.m[2][3];
    return op;
}

// Average of a piecewise-linear colour map over [0, 1] (constant beyond its ends).
Num MapAverage(const ColorMap &map) {
    Num avg;
    avg.n = 5;
    avg.color = true;
    if (map.entries.empty()) {
        for (int i = 0; i < 3; ++i) avg.c[i] = 0.5;
        return avg;
    }
    auto e = map.entries;
    std::stable_sort(e.begin(), e.end(), [](auto &a, auto &b) { return a.first < b.first; });
    double prev = 0;
    Num last = e.front().second;
    for (size_t i = 0; i <= e.size(); ++i) {
        double at = i < e.size() ? std::clamp(e[i].first, 0.0, 1.0) : 1.0;
        const Num &c = i < e.size() ? e[i].second : e.back().second;
        double w = at - prev;
        for (int k = 0; k < 5; ++k) avg.c[k] += w * 0.5 * (last.c[k] + c.c[k]);
        prev = at;
        last = c;
    }
    return avg;
}

}  // namespace

std::vector<TransformOp> InverseOps(const std::vector<TransformOp> &ops) {
    std::vector<TransformOp> inv;
    for (size_t i = ops.size(); i-- > 0;) {
        const TransformOp &op = ops[i];
        switch (op.kind) {
            case TransformOp::Kind::Translate:
                inv.push_back(MakeOp(op.kind, -op.v));
                break;
            case TransformOp::Kind::Scale:
                inv.push_back(MakeOp(op.kind, {1 / op.v.x, 1 / op.v.y, 1 / op.v.z}));
                break;
            case TransformOp::Kind::Rotate:
                // rotate <a,b,c> is x, then y, then z: undo z, then y, then x.
                inv.push_back(MakeOp(op.kind, {0, 0, -op.v.z}));
                inv.push_back(MakeOp(op.kind, {0, -op.v.y, 0}));
                inv.push_back(MakeOp(op.kind, {-op.v.x, 0, 0}));
                break;
            case TransformOp::Kind::Matrix:
                inv.push_back(MatrixOp(Transform::FromPovMatrix(op.m.data()).Inverse()));
                break;
        }
    }
    return inv;
}

TextureReader::TextureReader(const PovImportOptions &opt, PovImportResult &result)
    : ExprReader(opt, result) {
    defaultTexture_.m.color = {0, 0, 0};  // POV-Ray's default pigment is black
}

void TextureReader::NoteApproximation(Texture &tex, const Token &at,
                                      const std::string &what) const {
    tex.approximations.push_back(Loc(at).ToString() + ": " + what);
}

// ---- textures ----------------------------------------------------------------------------------

namespace {

void SetColor(Texture &tex, const Num &c) {
    tex.m.color = {c.c[0], c.c[1], c.c[2]};
    tex.m.filter = c.c[3];
    tex.m.transmit = c.c[4];
    tex.m.pigment.reset();
}

ColorFT ToColorFT(const Num &c) { return {{c.c[0], c.c[1], c.c[2]}, c.c[3], c.c[4]}; }

Num ToNum(const ColorFT &c) {
    Num n;
    n.n = 5;
    n.color = true;
    n.c[0] = c.rgb.r, n.c[1] = c.rgb.g, n.c[2] = c.rgb.b, n.c[3] = c.filter, n.c[4] = c.transmit;
    return n;
}

Num PlainNum(const Texture &t) { return ToNum(t.m.PlainColor()); }

// The patterns zeroset models, with POV-Ray's default wave where it is not a ramp.
struct PatternInfo {
    PatternDesc::Kind kind;
    PatternDesc::Wave wave = PatternDesc::Wave::Ramp;
};
const std::map<std::string, PatternInfo> &ModelledPatterns() {
    using K = PatternDesc::Kind;
    using W = PatternDesc::Wave;
    static const std::map<std::string, PatternInfo> k = {{"checker", {K::Checker}},
                                                         {"hexagon", {K::Hexagon}},
                                                         {"brick", {K::Brick}},
                                                         {"gradient", {K::Gradient}},
                                                         {"radial", {K::Radial}},
                                                         {"onion", {K::Onion}},
                                                         {"spiral1", {K::Spiral1, W::Triangle}},
                                                         {"spiral2", {K::Spiral2, W::Triangle}},
                                                         {"boxed", {K::Boxed}},
                                                         {"spherical", {K::Spherical}},
                                                         {"cylindrical", {K::Cylindrical}},
                                                         {"planar", {K::Planar}},
                                                         {"wood", {K::Wood, W::Triangle}},
                                                         {"marble", {K::Marble, W::Triangle}},
                                                         {"leopard", {K::Leopard}},
                                                         {"bozo", {K::Bozo}},
                                                         {"spotted", {K::Bozo}},
                                                         {"bumps", {K::Bozo}},
                                                         {"granite", {K::Granite}},
                                                         {"wrinkles", {K::Wrinkles}},
                                                         {"dents", {K::Dents}},
                                                         {"agate", {K::Agate}},
                                                         {"cells", {K::Cells}},
                                                         {"crackle", {K::Crackle}},
                                                         {"ripples", {K::Ripples}},
                                                         {"waves", {K::Waves}},
                                                         {"pigment_pattern", {K::PigmentPattern}},
                                                         {"image_map", {K::ImageMap}},
                                                         {"function", {K::Function}},
                                                         {"average", {K::Average}},
                                                         {"quilted", {K::Quilted}}};
    return k;
}

// POV-Ray's default colours of a pattern given none (pattern.cpp's default blend maps).
void DefaultColors(PigmentDesc &pig) {
    using K = PatternDesc::Kind;
    auto c = [](double r, double g, double b) { return ColorFT{{r, g, b}, 0, 0}; };
    auto e = [](double at, ColorFT color) { return ColorMapEntry{at, color, nullptr}; };
    switch (pig.pattern.kind) {
        case K::Checker:
            pig.colors = {c(0, 0, 1), c(0, 1, 0)};
            return;
        case K::Hexagon:
            pig.colors = {c(0, 0, 1), c(0, 1, 0), c(1, 0, 0)};
            return;
        case K::Brick:
            pig.colors = {c(0.5, 0.5, 0.5), c(0.6, 0.15, 0.15)};
            return;
        case K::Radial:
            pig.colorMap = {e(0, c(0, 1, 1)), e(0.333, c(1, 1, 0)), e(0.666, c(1, 0, 1)),
                            e(1, c(0, 1, 1))};
            return;
        case K::Marble:
            pig.colorMap = {e(0, c(0.9, 0.8, 0.8)), e(0.9, c(0.9, 0.08, 0.08)), e(0.9, c(0, 0, 0))};
            return;
        case K::Wood:
            pig.colorMap = {e(0.6, c(0.666, 0.312, 0.2)), e(0.6, c(0.4, 0.1333, 0.066))};
            return;
        case K::Bozo:
            pig.colorMap = {e(0.4, c(1, 1, 1)), e(0.4, c(0, 1, 0)), e(0.6, c(0, 1, 0)),
                            e(0.6, c(0, 0, 1)), e(0.8, c(0, 0, 1)), e(0.8, c(1, 0, 0))};
            return;
        case K::Agate:
            pig.colorMap = {e(0, c(1, 1, 1)),         e(0.5, c(0.95, 0.75, 0.5)),
                            e(0.5, c(0.9, 0.7, 0.5)), e(0.6, c(0.9, 0.7, 0.4)),
                            e(0.6, c(1, 0.7, 0.4)),   e(1, c(0.6, 0.3, 0))};
            return;
        default:
            pig.colorMap = {e(0, c(0, 0, 0)), e(1, c(1, 1, 1))};
    }
}

// The average of a pigment's colours: the stand-in colour (previews, exporters that cannot
// write a pattern).
ColorFT AverageColor(const PigmentDesc &pig) {
    ColorMap map;
    if (const auto &im = pig.pattern.image; im && im->pixels && !im->pixels->rgbft.empty()) {
        double sum[5] = {0, 0, 0, 0, 0};
        const std::vector<float> &px = im->pixels->rgbft;
        for (size_t i = 0; i < px.size(); ++i) sum[i % 5] += px[i];
        const double n = double(px.size() / 5);
        return {{sum[0] / n, sum[1] / n, sum[2] / n}, sum[3] / n, sum[4] / n};
    }
    if (pig.pattern.Discrete()) {
        ColorFT sum;
        for (const ColorFT &c : pig.colors) {
            sum.rgb += c.rgb * (1.0 / double(pig.colors.size()));
            sum.filter += c.filter / double(pig.colors.size());
            sum.transmit += c.transmit / double(pig.colors.size());
        }
        return sum;
    }
    if (pig.pattern.kind == PatternDesc::Kind::Average) {
        ColorFT sum{{0, 0, 0}, 0, 0};
        double total = 0;
        for (const ColorMapEntry &e : pig.colorMap) {
            sum = {sum.rgb + e.color.rgb * e.value, sum.filter + e.color.filter * e.value,
                   sum.transmit + e.color.transmit * e.value};
            total += e.value;
        }
        if (total == 0) return sum;
        return {sum.rgb * (1 / total), sum.filter / total, sum.transmit / total};
    }
    for (const ColorMapEntry &e : pig.colorMap) map.entries.push_back({e.value, ToNum(e.color)});
    return ToColorFT(MapAverage(map));
}

}  // namespace

struct TextureBuilder {
    TextureReader &p;

    // `texture { T ... }`, `material { M ... }`: a leading identifier of a texture is copied.
    bool CopyTextureIdentifier(Texture &tex) {
        Token first = p.Peek();
        if (first.kind != TokKind::Identifier) return false;
        Value *v = p.Lookup(first.text);
        if (!v || v->Kind() != VKind::Texture) return false;
        p.Next();
        tex = std::get<Texture>(v->d);
        return true;
    }

    bool AtColor() {
        Token t = p.Peek();
        if (t.IsPunct("<")) return true;
        if (t.kind != TokKind::Identifier) return t.kind == TokKind::Number;
        const std::string &w = t.text;
        if (w == "color" || w == "colour" || w.rfind("rgb", 0) == 0 || w.rfind("srgb", 0) == 0)
            return true;
        Value *v = p.Lookup(w);
        return v && v->Kind() == VKind::Num;
    }

    // pigment { ... } contents up to `close` ("}" or "]"), which is consumed: an optional
    // pigment identifier, a colour or a pattern, then modifiers.
    void PigmentContents(Texture &tex, const Token &kw, const char *close) {
        Token t = p.Peek();
        if (t.kind == TokKind::Identifier) {
            Value *v = p.Lookup(t.text);
            if (kPatterns.count(t.text) || (v && v->Kind() == VKind::ColorMap)) {
                Pattern(tex, close);
                return;
            }
            if (v && v->Kind() == VKind::Texture) {
                p.Next();
                const Texture &src = std::get<Texture>(v->d);
                tex.m.color = src.m.color;
                tex.m.filter = src.m.filter;
                tex.m.transmit = src.m.transmit;
                tex.m.pigment = src.m.pigment;
                for (auto &a : src.approximations) tex.approximations.push_back(a);
                Modifiers(tex, kw, close, nullptr);
                return;
            }
        }
        if (!p.Peek().IsPunct(close) && !IsPigmentModifier(p.Peek())) SetColor(tex, p.ParseColor());
        Modifiers(tex, kw, close, nullptr);
    }
    bool IsPigmentModifier(const Token &t) {
        static const std::set<std::string> k = {"translate",    "rotate",     "scale",
                                                "matrix",       "transform",  "quick_color",
                                                "quick_colour", "turbulence", "warp"};
        return t.kind == TokKind::Identifier && k.count(t.text);
    }

    // A pattern's own modifiers (brick_size, mortar, the waves, frequency, phase, turbulence
    // with octaves, omega, lambda, agate_turb, noise_generator): true if `m` is one, read.
    bool PatternModifier(PatternDesc &pat, const Token &m) {
        const std::string &w = m.text;
        if (w == "brick_size") {
            Num n = p.ParseNum("a brick size");
            pat.brickSize = n.n == 1 ? Vec3{n.c[0], n.c[0], n.c[0]} : n.V3();
        } else if (w == "poly_wave") {
            pat.wave = PatternDesc::Wave::Poly;
            if (p.Peek().kind == TokKind::Number || p.Peek().IsPunct("("))
                pat.exponent = p.ParseFloat("a poly_wave exponent");
        } else if (w == "frequency" || w == "phase" || w == "mortar") {
            const double v = p.ParseFloat(("a " + w).c_str());
            if (w == "frequency") pat.frequency = v;
            if (w == "phase") pat.phase = v;
            if (w == "mortar") pat.mortar = v - 2e-10;
        } else if (w == "ramp_wave" || w == "sine_wave" || w == "triangle_wave" ||
                   w == "scallop_wave" || w == "cubic_wave") {
            using W = PatternDesc::Wave;
            pat.wave = w == "ramp_wave"       ? W::Ramp
                       : w == "sine_wave"     ? W::Sine
                       : w == "triangle_wave" ? W::Triangle
                       : w == "scallop_wave"  ? W::Scallop
                                              : W::Cubic;
        } else if (w == "turbulence") {
            Num n = p.ParseNum("a turbulence");
            pat.turbulence = n.n == 1 ? Vec3{n.c[0], n.c[0], n.c[0]} : n.V3();
        } else if (w == "octaves") {
            pat.octaves = std::clamp(int(p.ParseFloat("octaves")), 1, 10);
        } else if (w == "omega") {
            pat.omega = float(p.ParseFloat("an omega"));
        } else if (w == "lambda") {
            pat.lambda = float(p.ParseFloat("a lambda"));
        } else if (w == "agate_turb") {
            pat.agateTurbulence = float(p.ParseFloat("an agate_turb"));
        } else if (w == "noise_generator") {
            pat.noiseGenerator = std::clamp(int(p.ParseFloat("a noise generator")), 1, 3);
        } else if (w == "control0" || w == "control1") {
            if (pat.kind != PatternDesc::Kind::Quilted)
                p.Fail(m, w + " is not with this pattern (POV-Ray: quilted only)");
            (w == "control0" ? pat.control0 : pat.control1) = p.ParseFloat(("a " + w).c_str());
        } else if (pat.kind == PatternDesc::Kind::Crackle && w == "form") {
            pat.crackleForm = p.ParseVector("a crackle form");
        } else if (pat.kind == PatternDesc::Kind::Crackle && w == "metric") {
            pat.crackleMetric = p.ParseFloat("a crackle metric");
            if (!(pat.crackleMetric > 0) || !std::isfinite(pat.crackleMetric))
                p.Fail(m, "crackle's metric must be > 0");
        } else if (pat.kind == PatternDesc::Kind::Crackle && w == "offset") {
            pat.crackleOffset = p.ParseFloat("a crackle offset");
        } else if (pat.kind == PatternDesc::Kind::Crackle && w == "solid") {
            pat.crackleSolid = true;
        } else {
            return false;
        }
        return true;
    }

    // A vector written as a vector or as one number for all three.
    Vec3 ParseVectorOrFloat(const char *what) {
        const Num n = p.ParseNum(what);
        return n.n == 1 ? Vec3{n.c[0], n.c[0], n.c[0]} : n.V3();
    }

    // warp { ... } after its keyword: turbulence, repeat and black_hole; the mapping warps
    // (cylindrical, spherical, toroidal, planar, cubic) are noted on `tex` and left out.
    std::optional<WarpDesc> ParseWarp(const Token &kw, Texture &tex) {
        p.ExpectPunct("{", "after warp");
        const Token kind = p.Next();
        WarpDesc w;
        using K = WarpDesc::Kind;
        if (kind.IsWord("turbulence")) {
            w.kind = K::Turbulence;
            w.turbulence = ParseVectorOrFloat("a turbulence");
            while (true) {
                if (p.AcceptWord("octaves"))
                    w.octaves = std::clamp(int(p.ParseFloat("octaves")), 1, 10);
                else if (p.AcceptWord("omega"))
                    w.omega = float(p.ParseFloat("an omega"));
                else if (p.AcceptWord("lambda"))
                    w.lambda = float(p.ParseFloat("a lambda"));
                else
                    break;
            }
        } else if (kind.IsWord("repeat")) {
            w.kind = K::Repeat;
            const Vec3 v = p.ParseVector("a repeat direction");
            int axes = 0;
            for (int k = 0; k < 3; ++k)
                if (v[k] != 0) w.axis = k, ++axes;
            if (axes == 0) p.Fail(kind, "warp repeat needs an axis (a vector along x, y or z)");
            if (axes > 1) p.Fail(kind, "warp repeat can only repeat along one axis");
            w.width = v[w.axis];
            if (!std::isfinite(w.width)) p.Fail(kind, "warp repeat width must be finite");
            while (true) {
                if (p.AcceptWord("offset")) {
                    w.offset = p.ParseVector("a repeat offset");
                } else if (p.AcceptWord("flip")) {
                    const Vec3 f = p.ParseVector("a repeat flip");
                    for (int k = 0; k < 3; ++k) w.flip[k] = f[k] != 0 ? -1 : 1;
                } else {
                    break;
                }
            }
        } else if (kind.IsWord("black_hole")) {
            w.kind = K::BlackHole;
            w.center = Point3(p.ParseVector("a black hole's centre"));
            p.AcceptPunct(",");
            w.radius = p.ParseFloat("a black hole's radius");
            if (!(w.radius > 0) || !std::isfinite(w.radius))
                p.Fail(kind, "a black hole's radius must be > 0");
            // POV-Ray's Check_BH_Parameters, applied where it applies them: a repeated hole
            // keeps inside its cell.
            auto check = [&] {
                if (!w.repeats) return;
                for (int k = 0; k < 3; ++k) {
                    if (!(w.repeat[k] > 0)) continue;
                    if (w.center[k] < w.radius) w.center[k] = w.radius;
                    w.repeat[k] = std::max(w.repeat[k], w.center[k] + w.radius + w.uncertainty[k]);
                }
            };
            while (true) {
                if (p.AcceptWord("strength")) {
                    w.strength = p.ParseFloat("a black hole's strength");
                } else if (p.AcceptWord("falloff")) {
                    w.falloff = p.ParseFloat("a black hole's falloff");
                } else if (p.AcceptWord("inverse")) {
                    w.inverse = true;
                } else if (const Token t = p.Peek(); t.IsWord("type")) {
                    p.Next();
                    if (p.ParseFloat("a black hole's type") != 0)
                        p.NoteApproximation(tex, t, "black_hole type other than 0 (no effect)");
                } else if (p.AcceptWord("repeat")) {
                    w.repeat = p.ParseVector("a black hole's repeat");
                    w.repeats = true;
                    check();
                } else if (p.AcceptWord("turbulence")) {
                    w.uncertainty = p.ParseVector("a black hole's turbulence");
                    w.uncertain = true;
                    check();
                } else {
                    break;
                }
            }
        } else if (kind.IsWord("cylindrical") || kind.IsWord("spherical") ||
                   kind.IsWord("toroidal") || kind.IsWord("planar") || kind.IsWord("cubic")) {
            p.NoteApproximation(tex, kind,
                                "warp " + kind.text + " (the pattern is drawn without it)");
            p.Unget(kind);
            p.SkipBlockBody(kw);
            return std::nullopt;
        } else {
            p.Fail(kind, "unexpected '" + kind.text +
                             "' in warp (expected turbulence, repeat, black_hole, cylindrical, "
                             "spherical, toroidal, planar or cubic)");
        }
        p.ExpectPunct("}", "closing the warp");
        return w;
    }

    // warp { ... } in a pattern whose transforms since its last warp are `ops` (over
    // objectFromPattern): POV-Ray puts each warp, and each transform after a warp, at the head of
    // the pattern's chain, so the point meets them in the reverse of their written order.
    void AddWarp(const Token &kw, PatternDesc &pat, Transform &objectFromPattern,
                 std::vector<TransformOp> &ops, Texture &tex) {
        if (!ops.empty()) {
            TransformDesc td;
            td.ops = ops;
            objectFromPattern = td.Compose() * objectFromPattern;
            ops.clear();
        }
        const std::optional<WarpDesc> w = ParseWarp(kw, tex);
        if (!w) return;
        std::vector<WarpDesc> chain = {*w};
        if (!objectFromPattern.IsIdentity()) {
            WarpDesc t;
            t.transform = objectFromPattern;
            chain.push_back(t);
        }
        chain.insert(chain.end(), pat.warps.begin(), pat.warps.end());
        pat.warps = std::move(chain);
        objectFromPattern = Transform();
    }

    // What a pattern's keyword takes before its modifiers: gradient's direction, a spiral's
    // arms, pigment_pattern's pigment (whose notes go to `tex`). Ripples and waves take the
    // scene's number_of_waves.
    void PatternArguments(PatternDesc &pat, const Token &kw, Texture &tex) {
        using K = PatternDesc::Kind;
        if (pat.kind == K::Gradient) {
            const Num n = p.ParseNum("the gradient's direction");
            const Vec3 g = n.n == 1 ? Vec3{n.c[0], n.c[0], n.c[0]} : n.V3();
            // POV-Ray uses the unit vector along the one written.
            if (!(Length(g) > 0)) p.Fail(kw, "gradient needs a non-zero direction");
            pat.gradient = Normalize(g);
        } else if (pat.kind == K::Spiral1 || pat.kind == K::Spiral2) {
            pat.arms = int(p.ParseFloat("the number of spiral arms"));
        } else if (pat.kind == K::Ripples || pat.kind == K::Waves) {
            pat.waves = 0;  // the scene's, set when it ends
        } else if (pat.kind == K::ImageMap) {
            pat.image = ImageMap(kw, tex);
        } else if (pat.kind == K::Function) {
            pat.function = FunctionPattern(kw, tex);
        } else if (pat.kind == K::PigmentPattern) {
            TextureReader::Nest guard(p, kw);  // pigments nest
            Texture sub = p.DefaultTexture();
            p.ExpectPunct("{", "after pigment_pattern");
            PigmentContents(sub, kw, "}");
            for (auto &a : sub.approximations) tex.approximations.push_back(a);
            if (sub.m.pigment) {
                pat.pigment = sub.m.pigment;
            } else {
                // A plain colour: a pattern of one value.
                auto one = std::make_shared<PigmentDesc>();
                one->pattern.kind = K::Gradient;
                one->pattern.frequency = 0;
                one->colorMap = {{0, sub.m.PlainColor(), nullptr}};
                pat.pigment = one;
            }
        }
    }

    // `function { body }` after its keyword: the body translated into the native language, with
    // the pattern and pigment functions it calls (their notes go to `tex`).
    std::shared_ptr<const FunctionPatternDesc> FunctionPattern(const Token &kw, Texture &tex) {
        std::shared_ptr<FunctionDef> body = p.ParseFunctionBody({}, kw);
        if (body->pigment)
            p.Fail(kw,
                   "a pattern or pigment function written as a pattern itself: write the "
                   "pattern, or call the function in the body (function { F(x, y, z) })");
        auto lookup = [this](std::string_view name) -> const FunctionDef * {
            Value *v = p.Lookup(std::string(name));
            if (!v || v->Kind() != VKind::Function) return nullptr;
            return std::get<std::shared_ptr<FunctionDef>>(v->d).get();
        };
        const size_t maxText = size_t(std::min<int64_t>(p.opt_.limits.exprNodes, 1'000'000)) * 64;
        auto desc = TranslateFunctionPattern(*body, lookup, maxText, &tex.approximations);
        if (auto *err = std::get_if<FunctionError>(&desc)) {
            // A body zeroset cannot evaluate (a noise function of functions.inc, say): the
            // pattern is its map's middle, listed, as other patterns it does not model are.
            p.NoteApproximation(
                tex, err->where.file >= 0 ? err->where : kw,
                "function pattern drawn at its map's middle value (" + err->message + ")");
            auto middle = std::make_shared<FunctionPatternDesc>();
            middle->expression = "0.5";
            CompileFunctionPattern(*middle);
            return middle;
        }
        return std::get<std::shared_ptr<FunctionPatternDesc>>(desc);
    }

    // A pigment's modifiers up to `close`: transforms and colour maps change a pattern (pig,
    // null for a copied or plain pigment, whose own pattern, if any, is copied first); the wave
    // and turbulence keywords shape it.
    void Modifiers(Texture &tex, const Token &kw, const char *close, PigmentDesc *pig) {
        std::shared_ptr<PigmentDesc> own;
        auto pattern = [&]() -> PigmentDesc * {
            if (pig) return pig;
            if (!tex.m.pigment) return nullptr;
            if (!own) {
                own = std::make_shared<PigmentDesc>(*tex.m.pigment);
                tex.m.pigment = own;
            }
            return own.get();
        };
        std::vector<TransformOp> ops;
        while (true) {
            Token m = p.Next();
            if (m.kind == TokKind::End) p.Fail(kw, "pigment not closed");
            if (m.IsPunct(close)) break;
            if (m.IsPunct("{")) {
                p.Unget(m);
                p.SkipBlock(m);
                continue;
            }
            if (m.kind != TokKind::Identifier) continue;
            const std::string &w = m.text;
            if (w == "uv_mapping") {  // pigment { P uv_mapping }
                UvMapped(tex);
                continue;
            }
            if (kPatterns.count(w)) {
                p.Unget(m);
                Pattern(tex, close);
                return;
            }
            if (p.ParseTransformModifier(m, ops)) continue;
            PigmentDesc *pd = pattern();
            if (w == "color_map" || w == "colour_map" || w == "pigment_map") {
                const bool average = pd && pd->pattern.kind == PatternDesc::Kind::Average;
                if (average && w != "pigment_map")
                    p.Fail(m, "an average pigment takes a pigment_map, not a " + w);
                ColorMap map = p.ParseColorMap(m, average);
                for (auto &a : map.approximations) tex.approximations.push_back(a);
                if (pd && !pd->pattern.Discrete()) {
                    pd->colorMap.clear();
                    for (size_t i = 0; i < map.entries.size(); ++i)
                        pd->colorMap.push_back(
                            {map.entries[i].first, ToColorFT(map.entries[i].second),
                             i < map.pigments.size() ? map.pigments[i] : nullptr});
                } else {
                    SetColor(tex, MapAverage(map));
                    p.NoteApproximation(tex, m,
                                        "a colour map on a pattern zeroset does not model: drawn "
                                        "in its average colour");
                }
            } else if (pd && PatternModifier(pd->pattern, m)) {
            } else if (pd && w == "warp") {
                AddWarp(m, pd->pattern, pd->objectFromPattern, ops, tex);
            } else if (w == "turbulence" || w == "warp" || w == "octaves" || w == "omega" ||
                       w == "lambda") {
                // A plain colour's turbulence and warps change nothing.
                if (w == "warp")
                    p.SkipBlock(m);
                else
                    p.ParseNum(("a " + w).c_str());
            } else if (w == "quick_color" || w == "quick_colour") {
                p.ParseColor();
            } else if (!pd && (w == "red" || w == "green" || w == "blue" || w == "filter" ||
                               w == "transmit" || w == "color" || w == "colour" ||
                               w.rfind("rgb", 0) == 0 || w.rfind("srgb", 0) == 0)) {
                // A colour after a copied plain pigment replaces its colour (POV-Ray starts the
                // new one from black: pigment { P transmit 0.5 }).
                p.Unget(m);
                SetColor(tex, p.ParseColor());
            }
        }
        if (!ops.empty()) {
            if (PigmentDesc *pd = pattern()) {
                TransformDesc td;
                td.ops = ops;
                pd->objectFromPattern = td.Compose() * pd->objectFromPattern;
            }
        }
        if (PigmentDesc *pd = pig ? pig : own.get()) {
            const ColorFT avg = AverageColor(*pd);
            tex.m.color = avg.rgb;
            tex.m.filter = avg.filter;
            tex.m.transmit = avg.transmit;
        }
    }

    // A colour or a pigment { } as an entry of a discrete pattern (checker A, B): its colour
    // (a pattern's average) and, for a pattern, the pigment.
    struct Cell {
        ColorFT color;
        std::shared_ptr<const PigmentDesc> pigment;
    };
    std::optional<Cell> ListEntry(Texture &tex) {
        Token t = p.Peek();
        if (t.IsWord("pigment")) {
            p.Next();
            TextureReader::Nest guard(p, t);  // pigments nest
            Texture sub = p.DefaultTexture();
            p.ExpectPunct("{", "after pigment");
            PigmentContents(sub, t, "}");
            for (auto &a : sub.approximations) tex.approximations.push_back(a);
            return Cell{sub.m.PlainColor(), sub.m.pigment};
        }
        if (t.kind == TokKind::Identifier) {
            Value *v = p.Lookup(t.text);
            if (v && v->Kind() == VKind::Texture) {
                p.Next();
                const Texture &src = std::get<Texture>(v->d);
                for (auto &a : src.approximations) tex.approximations.push_back(a);
                return Cell{src.m.PlainColor(), src.m.pigment};
            }
        }
        if (!AtColor()) return std::nullopt;
        return Cell{ToColorFT(p.ParseColor()), nullptr};
    }

    // Skips to `close` at this nesting ('}' of a block whose '{' is read, ']' of a map entry).
    void SkipTo(const Token &kw, const char *close) {
        if (std::string_view(close) == "}") {
            p.SkipBlockBody(kw);
            return;
        }
        for (int depth = 0;;) {
            const Token t = p.Next();
            if (t.kind == TokKind::End) p.Fail(kw, std::string("not closed by '") + close + "'");
            if (depth == 0 && t.IsPunct(close)) return;
            if (t.IsPunct("{")) ++depth;
            if (t.IsPunct("}")) --depth;
        }
    }

    // A normal of a map or a cell: `body` up to `close` (a map entry's ']', a cell's '}'), from
    // the default texture's normal; null where it perturbs nothing.
    std::shared_ptr<const NormalDesc> InnerNormal(Texture &tex, const Token &at,
                                                  const char *close) {
        TextureReader::Nest guard(p, at);  // normals nest
        Texture sub = p.DefaultTexture();
        NormalContents(sub, at, close);
        for (auto &a : sub.approximations) tex.approximations.push_back(a);
        return sub.m.normal;
    }

    // normal_map { [value N] ... } after its keyword (an average's weights may be left out: 1).
    std::vector<NormalMapEntry> ParseNormalMap(Texture &tex, const Token &kw, bool average) {
        p.ExpectPunct("{", "after normal_map");
        std::vector<NormalMapEntry> map;
        while (!p.AcceptPunct("}")) {
            const Token e = p.Next();
            if (!e.IsPunct("[")) p.Fail(e, "expected '[' in normal_map");
            NormalMapEntry entry;
            entry.value = average && !p.FloatFollows() ? 1 : p.ParseListFloat("a map value");
            p.AcceptPunct(",");
            entry.normal = InnerNormal(tex, e, "]");
            map.push_back(std::move(entry));
        }
        if (map.empty()) p.Fail(kw, "a normal_map needs at least one entry");
        return map;
    }

    // normal { [identifier] [pattern [amount]] modifiers } up to `close` (consumed): a block's
    // body after its '{', or a normal map entry's after its value.
    void NormalContents(Texture &tex, const Token &kw, const char *close = "}") {
        Token first = p.Peek();
        std::shared_ptr<NormalDesc> nd;
        if (first.kind == TokKind::Identifier) {
            if (Value *v = p.Lookup(first.text); v && v->Kind() == VKind::Texture) {
                p.Next();
                const Texture &src = std::get<Texture>(v->d);
                if (src.m.normal) nd = std::make_shared<NormalDesc>(*src.m.normal);
                for (auto &a : src.approximations) tex.approximations.push_back(a);
                first = p.Peek();
            }
        }
        using F = NormalDesc::Form;
        using K = PatternDesc::Kind;
        static const std::map<std::string, F> kForms = {
            {"bumps", F::Bumps}, {"dents", F::Dents}, {"wrinkles", F::Wrinkles}};
        if (first.IsWord("bump_map")) {
            p.Next();
            nd = std::make_shared<NormalDesc>();
            nd->pattern.kind = K::ImageMap;
            nd->pattern.noiseGenerator = 0;
            nd->pattern.image = ImageMap(first, tex, &nd->amount);
            p.AcceptPunct(",");
            if (p.Peek().kind == TokKind::Number || p.Peek().IsPunct("(") || p.Peek().IsPunct("-"))
                nd->amount = p.ParseFloat("a bump size");
        } else if (first.kind == TokKind::Identifier &&
                   (kForms.count(first.text) || ModelledPatterns().count(first.text)) &&
                   !first.IsWord("image_map")) {
            p.Next();
            nd = std::make_shared<NormalDesc>();
            auto form = kForms.find(first.text);
            if (form != kForms.end()) {
                nd->form = form->second;
                nd->pattern.kind = K::Bozo;
            } else {
                const PatternInfo &info = ModelledPatterns().at(first.text);
                nd->pattern.kind = info.kind;
                nd->pattern.wave = info.wave;
            }
            nd->pattern.noiseGenerator = 0;  // the scene's
            PatternArguments(nd->pattern, first, tex);
            // checker, hexagon and brick take a normal per cell (or, without, step at the
            // cells' edges).
            if (nd->pattern.Discrete() && p.Peek().IsWord("normal")) {
                for (int i = 0; i < nd->pattern.Cells(); ++i) {
                    if (i > 0) p.AcceptPunct(",");
                    if (!p.Peek().IsWord("normal")) break;
                    const Token cell = p.Next();
                    p.ExpectPunct("{", "after normal");
                    nd->normalMap.push_back({double(i), InnerNormal(tex, cell, "}")});
                }
            }
            p.AcceptPunct(",");
            if (p.Peek().kind == TokKind::Number || p.Peek().IsPunct("(") || p.Peek().IsPunct("-"))
                nd->amount = p.ParseFloat("a bump size");
        } else if (first.kind == TokKind::Identifier && kPatterns.count(first.text)) {
            p.NoteApproximation(tex, first, "normal pattern '" + first.text + "' (no bumps)");
            SkipTo(kw, close);
            return;
        }
        std::vector<TransformOp> ops;
        while (true) {
            Token m = p.Next();
            if (m.kind == TokKind::End) p.Fail(kw, "normal not closed");
            if (m.IsPunct(close)) break;
            if (m.IsPunct("{")) {
                p.SkipBlockBody(m);
                continue;
            }
            if (m.kind != TokKind::Identifier) continue;
            const std::string &w = m.text;
            if (p.ParseTransformModifier(m, ops)) continue;
            if (!nd) continue;
            PatternDesc &pat = nd->pattern;
            if (w == "bump_size") {
                nd->amount = p.ParseFloat("a bump size");
            } else if (w == "accuracy") {
                nd->accuracy = p.ParseFloat("an accuracy");
                if (!(nd->accuracy > 0)) p.Fail(m, "a normal's accuracy must be > 0");
            } else if (w == "slope_map") {
                nd->slopeMap = ParseSlopeMap(m);
            } else if (w == "normal_map") {
                if (pat.Discrete())
                    p.Fail(m, "a normal_map on " + std::string(kPatternNames[int(pat.kind)]) +
                                  " (POV-Ray: its normals are listed after it, normal { }, ...)");
                nd->normalMap = ParseNormalMap(tex, m, pat.kind == PatternDesc::Kind::Average);
            } else if (w != "mortar" && w != "brick_size" && PatternModifier(pat, m)) {
            } else if (w == "warp") {
                AddWarp(m, pat, nd->objectFromPattern, ops, tex);
            } else if (w == "no_bump_scale") {
                p.ParseBool();
                p.NoteApproximation(tex, m, "no_bump_scale");
            } else {
                p.NoteApproximation(tex, m, "normal " + w + " (not modelled)");
                if (p.Peek().IsPunct("{")) p.SkipBlock(m);
            }
        }
        if (nd && !ops.empty()) {
            TransformDesc td;
            td.ops = ops;
            nd->objectFromPattern = td.Compose() * nd->objectFromPattern;
        }
        if (nd && nd->pattern.kind == PatternDesc::Kind::Average && nd->normalMap.empty())
            p.Fail(kw, "an average normal needs a normal_map (POV-Ray: average must have map)");
        if (nd) tex.m.normal = nd;
    }

    // slope_map { [value <height, slope>] ... }
    std::vector<SlopeMapEntry> ParseSlopeMap(const Token &kw) {
        p.ExpectPunct("{", "after slope_map");
        std::vector<SlopeMapEntry> map;
        while (!p.AcceptPunct("}")) {
            const Token e = p.Next();
            if (!e.IsPunct("[")) p.Fail(e, "expected '[' in slope_map");
            SlopeMapEntry entry;
            entry.value = p.ParseListFloat("a slope map value");
            p.AcceptPunct(",");
            const Num hs = p.ParseNum("<height, slope>");
            entry.height = hs.At(0);
            entry.slope = hs.n > 1 ? hs.At(1) : 0;
            p.ExpectPunct("]", "closing the slope map entry");
            map.push_back(entry);
        }
        (void)kw;
        return map;
    }

    // image_map { [type] "file" [gamma g] [premultiplied b] modifiers }, after the keyword.
    // image_map { } after its keyword; with bumpSize, a normal's bump_map { }: not gamma
    // corrected unless it names the file's gamma (POV-Ray's Parse_Bump_Map), and its
    // bump_size into *bumpSize.
    // With materials, a texture's material_map { }: decoded as a bump map is, and its textures
    // into *materials.
    std::shared_ptr<const ImageMapDesc> ImageMap(const Token &kw, Texture &tex,
                                                 double *bumpSize = nullptr,
                                                 std::vector<Texture> *materials = nullptr) {
        p.ExpectPunct("{", ("after " + kw.text).c_str());
        static const std::set<std::string> kTypes = {"gif",  "tga",  "iff", "ppm", "pgm", "png",
                                                     "jpeg", "tiff", "sys", "exr", "hdr", "bmp"};
        if (Token t = p.Peek(); t.kind == TokKind::Identifier && kTypes.count(t.text)) p.Next();
        const Token at = p.Peek();
        auto im = std::make_shared<ImageMapDesc>();
        im->file = p.ParseString("an image file name");
        // The file's gamma and premultiplication come right after its name.
        ImageDecoding how;
        how.maxPixels = p.opt_.limits.imagePixels;
        if (p.languageVersion_ >= 3.7 - 1e-9) {
            how.workingGamma = p.assumedGamma_;
        } else if (p.sawAssumedGamma_) {
            how.workingGamma = how.defaultGamma = p.assumedGamma_;
        } else {
            how.gammaCorrect = false;  // POV-Ray's gamma handling is off for this scene
        }
        if (bumpSize || materials) {  // as stored, or from the gamma named to linear
            im->bump = true;
            how.gammaCorrect = false;
            how.workingGamma = how.defaultGamma = 1;
        }
        while (true) {
            const Token m = p.Peek();
            if (m.IsWord("gamma")) {
                p.Next();
                how.gammaCorrect = how.overrideGamma = true;
                if (p.AcceptWord("srgb")) {
                    im->gamma = -1;
                } else {
                    im->gamma = p.ParseFloat("an image gamma");
                    if (!(im->gamma > 0) || !std::isfinite(im->gamma))
                        p.Fail(m, "image gamma must be > 0");
                }
                how.fileGamma = im->gamma;
            } else if (m.IsWord("premultiplied")) {
                p.Next();
                if (p.ParseBool())
                    p.NoteApproximation(tex, m, "premultiplied image (read as straight alpha)");
            } else {
                break;
            }
        }
        im->path = p.ResolveFile(at, im->file, "image file");
        // Each file is read once per way of decoding it (a loop may name it a thousand times).
        const std::string key = im->path + "|" + std::to_string(how.gammaCorrect) + "|" +
                                FormatDouble(how.workingGamma) + "|" +
                                std::to_string(how.overrideGamma) + "|" +
                                FormatDouble(how.fileGamma) + "|" + FormatDouble(how.defaultGamma);
        std::shared_ptr<const ImagePixels> &cached = p.images_[key];
        if (!cached) {
            auto pixels = std::make_shared<ImagePixels>();
            std::string error;
            if (!ReadImagePixels(im->path, how, pixels.get(), &error))
                p.Fail(at, "cannot read image '" + im->file + "': " + error);
            cached = pixels;
        }
        im->pixels = cached;
        while (!p.AcceptPunct("}")) {
            const Token m = p.Next();
            if (m.kind == TokKind::End) p.Fail(kw, "image_map not closed");
            const std::string &w = m.text;
            if (w == "once") {
                im->once = true;
            } else if (w == "map_type") {
                const int t = int(p.ParseFloat("a map type"));
                if (t != 0 && t != 1 && t != 2 && t != 5)
                    p.Fail(m, "map_type " + std::to_string(t) +
                                  " is not one of POV-Ray's (0 planar, 1 spherical, 2 cylindrical, "
                                  "5 torus)");
                im->mapType = t;
            } else if (w == "interpolate") {
                const int t = int(p.ParseFloat("an interpolation"));
                if (t != 2 && t != 3 && t != 4)
                    p.Fail(m, "interpolate " + std::to_string(t) +
                                  " is not one of POV-Ray's (2 bilinear, 3 bicubic, 4 normalized "
                                  "distance)");
                im->interpolate = t;
            } else if (!bumpSize && !materials && (w == "filter" || w == "transmit")) {
                if (p.AcceptWord("all")) {
                    (w == "filter" ? im->filterAll : im->transmitAll) =
                        p.ParseFloat(("a " + w + " amount").c_str());
                } else {
                    p.ParseFloat("a palette index");
                    p.AcceptPunct(",");
                    p.ParseFloat(("a " + w + " amount").c_str());
                    p.NoteApproximation(tex, m,
                                        w + " of one palette entry (zeroset reads the image's "
                                            "colours, not its palette)");
                }
            } else if (w == "repeat" || w == "offset") {
                const Num uv = p.ParseNum(("an image " + w).c_str());
                const double u = uv.At(0), v = uv.n > 1 ? uv.At(1) : uv.At(0);
                if (w == "repeat") {
                    if (!(u > 0) || !(v > 0)) p.Fail(m, "image repeat must be > 0");
                    im->repeatU = u, im->repeatV = v;
                } else {
                    im->offsetU = u, im->offsetV = v;
                }
            } else if (materials && w == "texture") {
                materials->push_back(ParseBlock(m, std::nullopt));
            } else if (bumpSize && w == "bump_size") {
                *bumpSize = p.ParseFloat("a bump size");
            } else if (bumpSize && w == "use_index") {
                p.NoteApproximation(tex, m,
                                    "bump_map use_index (zeroset reads the image's colours, not "
                                    "its palette indices)");
            } else if (w == "use_color" || w == "use_colour" || w == "use_index") {
            } else {
                p.Fail(m, "unexpected '" + w + "' in " + kw.text +
                              " (expected map_type, once, interpolate, " +
                              (bumpSize    ? "bump_size, use_color, use_index"
                               : materials ? "texture"
                                           : "filter, transmit") +
                              ", repeat, offset or '}')");
            }
        }
        return im;
    }

    // A pattern pigment, from its keyword to `close`.
    void Pattern(Texture &tex, const char *close) {
        Token kw = p.Next();
        if (kw.IsWord("uv_mapping")) {  // pigment { uv_mapping P ... }
            Pattern(tex, close);
            UvMapped(tex);
            return;
        }
        auto info = ModelledPatterns().find(kw.text);
        if (kw.kind == TokKind::Identifier && info == ModelledPatterns().end() &&
            !(p.Lookup(kw.text) && p.Lookup(kw.text)->Kind() == VKind::ColorMap)) {
            AveragedPattern(tex, kw, close);
            return;
        }
        auto pig = std::make_shared<PigmentDesc>();
        if (info == ModelledPatterns().end()) {
            // A colour map identifier alone: POV-Ray reads it as a gradient-less map... keep
            // the old reading, its average.
            p.Unget(kw);
            AveragedPattern(tex, kw, close);
            return;
        }
        if (info->second.kind == PatternDesc::Kind::ImageMap) {
            // An image made of a function (image_map { function w, h { } }) is not read.
            Token brace = p.Next(), next = p.Peek();
            p.Unget(brace);
            if (next.IsWord("function")) {
                AveragedPattern(tex, kw, close);
                return;
            }
        }
        pig->pattern.kind = info->second.kind;
        pig->pattern.wave = info->second.wave;
        pig->pattern.noiseGenerator = 0;  // the scene's (global_settings), set when it ends
        if (pig->pattern.kind != PatternDesc::Kind::ImageMap &&
            pig->pattern.kind != PatternDesc::Kind::Average)
            DefaultColors(*pig);
        PatternArguments(pig->pattern, kw, tex);
        if (pig->pattern.Discrete()) {
            for (int i = 0; i < pig->pattern.Cells(); ++i) {
                if (i > 0) p.AcceptPunct(",");
                std::optional<Cell> c = ListEntry(tex);
                if (!c) break;
                pig->colors[size_t(i)] = c->color;
                if (c->pigment) {
                    pig->cellPigments.resize(size_t(pig->pattern.Cells()));
                    pig->cellPigments[size_t(i)] = c->pigment;
                }
            }
        }
        tex.m.pigment = pig;
        Modifiers(tex, kw, close, pig.get());
        if (pig->pattern.kind == PatternDesc::Kind::Average && pig->colorMap.empty())
            p.Fail(kw, "an average pigment needs a pigment_map (POV-Ray: average must have map)");
    }

    // uv_mapping: the pigment's pattern at the surface's texture coordinates (u, v, 0). A plain
    // colour has none to move.
    static void UvMapped(Texture &tex) {
        if (!tex.m.pigment) return;
        auto own = std::make_shared<PigmentDesc>(*tex.m.pigment);
        own->uvMapping = true;
        tex.m.pigment = own;
    }

    // A pattern zeroset does not model: every colour it names, averaged (colour maps by their
    // integral), with a note.
    void AveragedPattern(Texture &tex, const Token &kw, const char *close) {
        std::vector<Num> colors;
        std::vector<Num> maps;
        int depth = 0;
        while (true) {
            Token t = p.Next();
            if (t.kind == TokKind::End) p.Fail(kw, "pigment not closed");
            if (depth == 0 && t.IsPunct(close)) break;
            if (t.IsPunct("{")) {
                ++depth;
                continue;
            }
            if (t.IsPunct("}")) {
                --depth;
                continue;
            }
            if (t.kind != TokKind::Identifier) continue;
            const std::string &w = t.text;
            if (w == "color" || w == "colour" || w.rfind("rgb", 0) == 0 ||
                w.rfind("srgb", 0) == 0) {
                p.Unget(t);
                colors.push_back(p.ParseColor());
            } else if (w == "color_map" || w == "colour_map" || w == "pigment_map") {
                maps.push_back(MapAverage(p.ParseColorMap(t)));
            } else if (w == "pigment") {
                Texture sub = p.DefaultTexture();
                p.ExpectPunct("{", "after pigment");
                PigmentContents(sub, t, "}");
                colors.push_back(PlainNum(sub));
            } else if (Value *v = p.Lookup(w)) {
                if (v->Kind() == VKind::ColorMap)
                    maps.push_back(MapAverage(std::get<ColorMap>(v->d)));
                else if (v->Kind() == VKind::Num && std::get<Num>(v->d).color)
                    colors.push_back(std::get<Num>(v->d));
                else if (v->Kind() == VKind::Texture)
                    colors.push_back(PlainNum(std::get<Texture>(v->d)));
            }
        }
        Num avg;
        avg.n = 5;
        std::vector<Num> &src = maps.empty() ? colors : maps;
        if (src.empty()) {
            for (int i = 0; i < 3; ++i) avg.c[i] = 0.5;  // POV-Ray's default map is grey
        } else {
            for (const Num &c : src)
                for (int i = 0; i < 5; ++i) avg.c[i] += c.c[i] / double(src.size());
        }
        SetColor(tex, avg);
        p.NoteApproximation(tex, kw,
                            "pattern pigment '" + kw.text + "' drawn in its average colour");
    }

    // The finish { } values of `src` into `dst`.
    static void CopyFinish(Material &dst, const Material &src) {
        dst.ambient = src.ambient;
        dst.emission = src.emission;
        dst.diffuse = src.diffuse;
        dst.diffuseBack = src.diffuseBack;
        dst.brilliance = src.brilliance;
        dst.phong = src.phong;
        dst.phongSize = src.phongSize;
        dst.specular = src.specular;
        dst.roughness = src.roughness;
        dst.metallic = src.metallic;
        dst.crand = src.crand;
        dst.irid = src.irid;
        dst.iridThickness = src.iridThickness;
        dst.iridTurbulence = src.iridTurbulence;
        dst.reflectionMin = src.reflectionMin;
        dst.reflectionMax = src.reflectionMax;
        dst.fresnel = src.fresnel;
        dst.reflectionFalloff = src.reflectionFalloff;
        dst.reflectionExponent = src.reflectionExponent;
        dst.reflectionMetallic = src.reflectionMetallic;
        dst.conserveEnergy = src.conserveEnergy;
    }

    void FinishContents(Texture &tex, const Token &kw) {
        Material &m = tex.m;
        Token first = p.Peek();
        if (first.kind == TokKind::Identifier) {
            Value *v = p.Lookup(first.text);
            if (v && v->Kind() == VKind::Texture) {
                // A finish identifier: its finish values only (the pigment, normal and layers
                // stay the texture's own).
                p.Next();
                const Texture &src = std::get<Texture>(v->d);
                CopyFinish(m, src.m);
                if (src.interior) tex.interior = src.interior;  // an old finish's ior
            }
        }
        // `albedo` rescales diffuse, phong and specular at the finish's end (POV-Ray's rule).
        bool diffuseAlbedo = false, phongAlbedo = false, specularAlbedo = false;
        auto colour = [&]() {
            Num n = p.ParseNum("a finish colour");
            return RGB{n.At(0), n.At(1), n.At(2)};
        };
        while (true) {
            Token t = p.Next();
            if (t.IsPunct("}")) break;
            if (t.kind == TokKind::End) p.Fail(kw, "finish not closed");
            const std::string &w = t.text;
            auto value = [&](bool *albedo = nullptr) {
                if (p.AcceptWord("albedo") && albedo) *albedo = true;
                return p.ParseFloat(("a " + w + " value").c_str());
            };
            if (w == "ambient")
                m.ambient = colour();
            else if (w == "emission")
                m.emission = colour();
            else if (w == "diffuse") {
                m.diffuse = value(&diffuseAlbedo);
                m.diffuseBack = p.AcceptPunct(",") ? p.ParseFloat("the backside diffuse") : 0;
            } else if (w == "brilliance")
                m.brilliance = value();
            else if (w == "phong")
                m.phong = value(&phongAlbedo);
            else if (w == "phong_size")
                m.phongSize = value();
            else if (w == "specular")
                m.specular = value(&specularAlbedo);
            else if (w == "roughness")
                m.roughness = value();
            else if (w == "metallic")
                m.metallic = p.ParseOptionalFloat(1, "a metallic amount");
            else if (w == "crand") {
                m.crand = value();
                if (m.crand != 0)
                    p.NoteApproximation(tex, t,
                                        "crand (zeroset's own grain, not POV-Ray's random "
                                        "sequence)");
            } else if (w == "conserve_energy")
                m.conserveEnergy = p.ParseBool();
            else if (w == "reflection")
                Reflection(tex, t);
            else if (w == "reflection_exponent")
                m.reflectionExponent = ReflectionExponent(t);
            else if (w == "irid") {
                p.ExpectPunct("{", "after irid");
                m.irid = p.ParseFloat("an irid amount");
                while (!p.AcceptPunct("}")) {
                    Token x = p.Next();
                    if (x.IsWord("thickness"))
                        m.iridThickness = p.ParseFloat("an irid thickness");
                    else if (x.IsWord("turbulence"))
                        m.iridTurbulence = p.ParseVector("an irid turbulence").x;
                    else
                        p.Fail(x, "unexpected '" + x.text +
                                      "' in irid (expected thickness, turbulence or '}')");
                }
            } else if (w == "ior") {
                // POV-Ray 3.7 still reads the old syntax (with a warning): the interior's ior.
                InteriorVal in = tex.interior.value_or(InteriorVal{});
                in.ior = p.ParseFloat("an ior");
                tex.interior = in;
            } else if (w == "refraction") {
                if (p.ParseFloat("a refraction amount") != 1)
                    p.NoteApproximation(tex, t, "finish { refraction } other than 1");
            } else if (w == "caustics") {
                // POV-Ray 3.7 still reads the old syntax: the interior's caustics, which it
                // takes from here without the interior's factor of 45.
                InteriorVal in = tex.interior.value_or(InteriorVal{});
                in.caustics = p.ParseFloat("a caustics amount") / 45;
                tex.interior = in;
            } else if (w == "subsurface") {
                p.NoteApproximation(tex, t, w);
                p.SkipBlock(t);
            } else {
                p.Fail(t,
                       "unexpected '" + w +
                           "' in finish (expected ambient, emission, diffuse, brilliance, phong, "
                           "phong_size, specular, roughness, metallic, reflection, irid, crand, "
                           "conserve_energy, ...)");
            }
        }
        // POV-Ray's albedo: a value of 1 reflects all the light that arrives.
        if (diffuseAlbedo) {
            m.diffuse *= (m.brilliance + 1) / 2;
            m.diffuseBack *= (m.brilliance + 1) / 2;
        }
        if (phongAlbedo) m.phong *= (m.phongSize + 1) / 2;
        if (specularAlbedo) {
            const double e = m.roughness != 0 ? 1 / m.roughness : 0;
            m.specular *= (e + 2) / (4 * (2 - std::pow(2.0, -e / 2)));
        }
    }

    // POV-Ray raises the reflected colour to 1 / exponent.
    double ReflectionExponent(const Token &at) {
        const double e = p.ParseFloat("a reflection exponent");
        if (e == 0 || !std::isfinite(e))
            p.Fail(at, "reflection exponent must be a non-zero number");
        return e;
    }

    // reflection x | reflection { min [, max] [fresnel] [falloff f] [exponent e] [metallic m] }.
    void Reflection(Texture &tex, const Token &kw) {
        Material &m = tex.m;
        auto colour = [&]() {
            Num n = p.ParseNum("a reflection colour");
            return RGB{n.At(0), n.At(1), n.At(2)};
        };
        if (!p.AcceptPunct("{")) {
            m.reflectionMin = m.reflectionMax = colour();
            m.reflectionFalloff = 1;
            m.fresnel = false;
            return;
        }
        m.reflectionMin = colour();
        p.AcceptPunct(",");
        bool second = false;
        if (p.FloatFollows() || p.Peek().IsPunct("<") || p.Peek().IsWord("rgb") ||
            p.Peek().IsWord("color") || p.Peek().IsWord("colour")) {
            m.reflectionMax = colour();
            second = true;
        } else {
            m.reflectionMax = m.reflectionMin;
        }
        while (!p.AcceptPunct("}")) {
            Token x = p.Next();
            if (x.kind == TokKind::End) p.Fail(kw, "reflection not closed");
            if (x.IsWord("fresnel")) {
                m.fresnel = p.ParseBool();
                // With one colour, fresnel blends from none to it.
                if (!second && m.fresnel) m.reflectionMin = {};
            } else if (x.IsWord("falloff")) {
                m.reflectionFalloff = p.ParseFloat("a reflection falloff");
            } else if (x.IsWord("exponent")) {
                m.reflectionExponent = ReflectionExponent(x);
            } else if (x.IsWord("metallic")) {
                m.reflectionMetallic = p.ParseOptionalFloat(1, "a metallic amount");
            } else {
                p.Fail(x, "unexpected '" + x.text +
                              "' in reflection (expected fresnel, falloff, exponent, metallic "
                              "or '}')");
            }
        }
    }

    // texture { ... } contents up to `close` ("}", or "]" for a texture_map entry), which is
    // consumed: an optional texture identifier, then pigment, normal, finish and transforms; or
    // a patterned texture.
    void TextureContents(Texture &tex, const Token &kw, const char *close = "}") {
        Token first = p.Peek();
        if (!CopyTextureIdentifier(tex) && first.kind == TokKind::Identifier) {
            if (PatternedTexture(tex, kw, close)) return;
            if (kPatterns.count(first.text) && !first.IsWord("uv_mapping")) {
                // Patterns zeroset does not model, and image maps of textures: the first
                // texture stands in.
                p.NoteApproximation(
                    tex, first,
                    "patterned texture '" + first.text + "' (its first texture is used)");
                bool got = false;
                int depth = 0;
                while (true) {
                    Token x = p.Next();
                    if (x.kind == TokKind::End) p.Fail(kw, "texture not closed");
                    if (x.IsWord("texture") && !got) {
                        tex = ParseBlock(x, tex);
                        got = true;
                        continue;
                    }
                    if (x.IsPunct("{")) ++depth;
                    if (x.IsPunct("}") && depth-- == 0) return;
                }
            }
        }
        bool uv = false;  // texture { uv_mapping ... }: its pigment at the texture coordinates
        while (true) {
            Token t = p.Next();
            if (t.IsPunct(close)) {
                if (uv) TextureReader::UvMapPigments(tex);
                return;
            }
            if (t.kind == TokKind::End) p.Fail(kw, "texture not closed");
            if (t.IsWord("uv_mapping")) {
                uv = true;
            } else if (t.IsWord("pigment")) {
                p.ExpectPunct("{", "after pigment");
                PigmentContents(tex, t, "}");
            } else if (t.IsWord("finish")) {
                p.ExpectPunct("{", "after finish");
                FinishContents(tex, t);
            } else if (t.IsWord("normal")) {
                p.ExpectPunct("{", "after normal");
                NormalContents(tex, t);
            } else if (std::vector<TransformOp> ops; p.ParseTransformModifier(t, ops)) {
                // A texture's transform moves its pattern only.
                MovePattern(tex, ops);
            } else {
                p.Fail(t, "unexpected '" + t.text +
                              "' in texture (expected pigment, finish, "
                              "normal or a transform)");
            }
        }
    }

    // A patterned texture, its contents up to `close`: `pattern texture_map { [v body] ... }`,
    // a discrete pattern's list (`checker texture { } texture { }`), `tiles { texture { }
    // tile2 texture { } }` or `average texture_map { [weight body] ... }`, then the pattern's
    // modifiers and transforms. false, reading nothing, for a pattern zeroset does not model.
    bool PatternedTexture(Texture &tex, const Token &kw, const char *close) {
        const Token first = p.Peek();
        const bool tiles = first.IsWord("tiles"), average = first.IsWord("average");
        const bool material = first.IsWord("material_map");
        auto info = ModelledPatterns().find(first.text);
        if (!tiles && !average && !material &&
            (info == ModelledPatterns().end() || first.IsWord("image_map")))
            return false;
        p.Next();
        TextureReader::Nest guard(p, first);  // texture maps nest
        auto map = std::make_shared<TextureMapDesc>();
        PatternDesc &pat = map->pattern;
        pat.noiseGenerator = 0;  // the scene's, set when it ends
        map->average = average;
        using K = PatternDesc::Kind;
        std::vector<Texture> materials;
        if (tiles) {
            pat.kind = K::Checker;
        } else if (material) {  // material_map { file ... texture { } ... }
            pat.kind = K::ImageMap;
            pat.image = ImageMap(first, tex, nullptr, &materials);
        } else if (average) {
            pat.kind = K::Gradient;  // not evaluated: average weighs every texture
        } else {
            pat.kind = info->second.kind;
            pat.wave = info->second.wave;
            PatternArguments(pat, first, tex);
        }
        auto keep = [&](Texture &&t) {
            for (auto &a : t.approximations) tex.approximations.push_back(a);
            map->textures.push_back(std::move(t.m));
        };
        for (Texture &t : materials) keep(std::move(t));
        if (tiles) {
            // tiles { texture {} ... tile2 texture {} ... }: each side may be layered.
            p.ExpectPunct("{", "after tiles");
            for (int side = 0; side < 2; ++side) {
                std::optional<Texture> t;
                while (true) {
                    const Token x = p.Next();
                    if (x.kind == TokKind::End) p.Fail(first, "tiles not closed");
                    if (x.IsWord("texture")) {
                        Texture next = ParseBlock(x, std::nullopt);
                        t = t ? p.LayerOver(std::move(next), *t, x) : std::move(next);
                        continue;
                    }
                    if (side == 0 && x.IsWord("tile2")) break;
                    if (side == 1 && x.IsPunct("}")) break;
                    p.Fail(x, "unexpected '" + x.text + "' in tiles (expected texture" +
                                  (side == 0 ? ", tile2" : " or '}'") + ")");
                }
                if (!t) p.Fail(first, "tiles needs a texture on each side of tile2");
                keep(std::move(*t));
            }
            // The first texture is the checker's second cell (POV-Ray's Parse_Tiles).
            std::swap(map->textures[0], map->textures[1]);
        } else if (pat.Discrete()) {
            for (int i = 0; i < pat.Cells(); ++i) {
                if (i > 0) p.AcceptPunct(",");
                const Token x = p.Peek();
                if (!x.IsWord("texture")) break;
                p.Next();
                keep(ParseBlock(x, std::nullopt));
            }
        }
        std::vector<TransformOp> ops;
        while (true) {
            const Token m = p.Next();
            if (m.kind == TokKind::End) p.Fail(kw, "texture not closed");
            if (m.IsPunct(close)) break;
            if (m.IsWord("texture_map") && !pat.Discrete() && !material) {
                p.ExpectPunct("{", "after texture_map");
                map->values.clear();
                map->textures.clear();
                while (!p.AcceptPunct("}")) {
                    const Token b = p.Next();
                    if (!b.IsPunct("["))
                        p.Fail(b, "expected '[' or '}' in texture_map, got '" + b.text + "'");
                    // An average's weights may be left out (1) and come in any order.
                    const double v =
                        average && !p.FloatFollows() ? 1 : p.ParseFloat("a texture_map value");
                    if (!average && !map->values.empty() && v < map->values.back())
                        p.Fail(b, "texture_map values must not decrease");
                    p.AcceptPunct(",");
                    Texture t = p.DefaultTexture();
                    TextureContents(t, b, "]");
                    map->values.push_back(v);
                    keep(std::move(t));
                }
            } else if (m.IsWord("warp")) {
                AddWarp(m, pat, map->objectFromPattern, ops, tex);
            } else if (p.ParseTransformModifier(m, ops)) {
            } else if (!PatternModifier(pat, m)) {
                p.Fail(m, "unexpected '" + m.text + "' in a patterned texture (expected " +
                              (pat.Discrete() ? "" : "texture_map, ") +
                              "a pattern modifier or a transform)");
            }
        }
        const size_t want = pat.Discrete() ? size_t(pat.Cells()) : 0;
        if (want && map->textures.size() != want)
            p.Fail(first, std::string(tiles ? "tiles" : first.text) + " needs " +
                              std::to_string(want) + " textures, got " +
                              std::to_string(map->textures.size()));
        if (material && map->textures.empty())
            p.Fail(first, "material_map needs at least one texture");
        if (!want && map->textures.empty())
            p.Fail(first, "patterned texture '" + first.text + "' needs a texture_map");
        TransformDesc td;
        td.ops = ops;
        map->objectFromPattern = td.Compose() * map->objectFromPattern;
        // The textures' patterns live in this pattern's space.
        for (Material &t : map->textures) MovePatterns(t, map->objectFromPattern);
        Material m;
        m.color = map->textures[0].color;  // for previews
        m.textureMap = map;
        tex.m = std::move(m);
        return true;
    }

    // A transform written in a texture (or material) after its pigment moves the pattern, in
    // every layer (POV-Ray's Transform_Textures).
    static void MovePattern(Texture &tex, const std::vector<TransformOp> &ops) {
        if (ops.empty()) return;
        TransformDesc td;
        td.ops = ops;
        TextureReader::TransformPatterns(tex, td.Compose());
    }

    Texture ParseBlock(const Token &kw, std::optional<Texture> base) {
        Texture tex = base ? *base : p.DefaultTexture();
        p.ExpectPunct("{", "after " + kw.text);
        if (kw.IsWord("pigment")) {
            PigmentContents(tex, kw, "}");
        } else if (kw.IsWord("normal")) {
            NormalContents(tex, kw);
        } else if (kw.IsWord("finish")) {
            FinishContents(tex, kw);
        } else if (kw.IsWord("texture")) {
            TextureContents(tex, kw);
        } else if (kw.IsWord("material")) {
            bool layered = CopyTextureIdentifier(tex);
            while (true) {
                Token t = p.Next();
                if (t.IsPunct("}")) break;
                if (t.kind == TokKind::End) p.Fail(kw, "material not closed");
                if (t.IsWord("texture")) {
                    // A second texture in a material is a layer over the first.
                    if (layered)
                        tex = p.LayerOver(ParseBlock(t, std::nullopt), tex, t);
                    else
                        tex = ParseBlock(t, tex);
                    layered = true;
                } else if (t.IsWord("interior"))
                    tex.interior = p.ParseInterior(t, tex.interior);
                else if (std::vector<TransformOp> ops; p.ParseTransformModifier(t, ops)) {
                    MovePattern(tex, ops);
                } else
                    p.Fail(t, "unexpected '" + t.text + "' in material");
            }
        }
        return tex;
    }
};

Texture TextureReader::ParsePigmentBody(const Token &at, const char *close) {
    Texture tex = defaultTexture_;
    TextureBuilder{*this}.PigmentContents(tex, at, close);
    return tex;
}

void TextureReader::TransformPatterns(Texture &tex, const Transform &t) { MovePatterns(tex.m, t); }

void TextureReader::UvMapPigments(Texture &tex) {
    auto mark = [](Material &m) {
        if (!m.pigment || m.pigment->uvMapping) return;
        auto own = std::make_shared<PigmentDesc>(*m.pigment);
        own->uvMapping = true;
        m.pigment = own;
    };
    mark(tex.m);
    for (Material &layer : tex.m.under) mark(layer);
}

Texture TextureReader::LayerOver(Texture top, const Texture &below, const Token &at) {
    Material lower = below.m;
    // POV-Ray's Link_Textures refuses a patterned texture in a layered one, either way.
    if (lower.textureMap)
        Fail(at,
             "cannot layer over a patterned texture (POV-Ray: \"Cannot layer over a "
             "patterned texture\")");
    if (top.m.textureMap)
        Fail(at,
             "cannot layer a patterned texture over another texture (POV-Ray: \"Cannot "
             "layer a patterned texture over another\")");
    std::vector<Material> rest = std::move(lower.under);
    lower.under.clear();
    top.m.under.push_back(std::move(lower));
    for (Material &m : rest) top.m.under.push_back(std::move(m));
    if (top.m.under.size() + 1 > kMaxTextureLayers)
        Fail(at, "more than " + std::to_string(kMaxTextureLayers) + " texture layers");
    std::vector<std::string> notes = below.approximations;
    notes.insert(notes.end(), top.approximations.begin(), top.approximations.end());
    top.approximations = std::move(notes);
    if (!top.interior) top.interior = below.interior;
    return top;
}

Texture TextureReader::ParseTextureBlock(const Token &kw, std::optional<Texture> base) {
    Nest guard(*this, kw);
    return TextureBuilder{*this}.ParseBlock(kw, std::move(base));
}

void TextureReader::ReadFunctionPigment(const Token &kw, FunctionDef &fn) {
    Nest guard(*this, kw);  // pigments nest
    Texture sub = defaultTexture_;
    ExpectPunct("{", "after " + kw.text);
    TextureBuilder{*this}.PigmentContents(sub, kw, "}");
    fn.approximations = sub.approximations;
    if (sub.m.pigment) {
        fn.pigment = sub.m.pigment;
        return;
    }
    // A plain colour: a pigment of one colour, whose pattern has one value.
    auto one = std::make_shared<PigmentDesc>();
    one->pattern.kind = PatternDesc::Kind::Gradient;
    one->pattern.gradient = {0, 0, 0};
    one->colorMap = {{0, sub.m.PlainColor(), nullptr}};
    fn.pigment = one;
}

void TextureReader::ReadDefault(const Token &t) {
    ExpectPunct("{", "after #default");
    while (true) {
        Token k = Next();
        if (k.IsPunct("}")) break;
        if (k.kind == TokKind::End) Fail(t, "#default not closed by '}'");
        if (k.IsWord("texture") || k.IsWord("pigment") || k.IsWord("finish")) {
            defaultTexture_ = ParseTextureBlock(k, defaultTexture_);
            RecordEdit(k, k.IsWord("texture")   ? PovSourceEdit::Kind::Texture
                          : k.IsWord("pigment") ? PovSourceEdit::Kind::Pigment
                                                : PovSourceEdit::Kind::Finish);
        } else if (k.IsWord("normal")) {
            defaultTexture_ = ParseTextureBlock(k, defaultTexture_);
            RecordEdit(k, PovSourceEdit::Kind::Normal);
        } else {
            Fail(k, "unexpected '" + k.text + "' in #default (expected texture, pigment, finish)");
        }
    }
}

// [value colour] entries; pigment maps contribute their pigments' colours.
ColorMap TextureReader::ParseColorMap(const Token &kw, bool average) {
    ExpectPunct("{", "after " + kw.text);
    ColorMap map;
    while (!AcceptPunct("}")) {
        Token e = Next();
        if (!e.IsPunct("[")) {
            if (e.kind == TokKind::Identifier) {
                Value *id = Lookup(e.text);
                if (id && id->Kind() == VKind::ColorMap) {
                    map = std::get<ColorMap>(id->d);
                    continue;
                }
            }
            Fail(e, "expected '[' in " + kw.text);
        }
        // An average's weights may be left out (1), as POV-Ray's Allow_Float reads them.
        double at = average && !FloatFollows() ? 1 : ParseListFloat("a map value");
        AcceptPunct(",");
        if (kw.IsWord("pigment_map")) {
            Nest guard(*this, e);  // pigments nest
            Texture tex = ParsePigmentBody(e, "]");
            map.pigments.resize(map.entries.size());
            map.entries.push_back({at, PlainNum(tex)});
            map.pigments.push_back(tex.m.pigment);
            for (auto &a : tex.approximations) map.approximations.push_back(a);
            continue;
        }
        // Old maps give two values and two colours: [a, b color c color d].
        if (Peek().kind == TokKind::Number) {
            double at2 = ParseListFloat("a map value");
            Num c1 = ParseColor();
            AcceptPunct(",");
            Num c2 = ParseColor();
            ExpectPunct("]", "closing the map entry");
            map.entries.push_back({at, c1});
            map.entries.push_back({at2, c2});
            continue;
        }
        Num c = ParseColor();
        ExpectPunct("]", "closing the map entry");
        map.entries.push_back({at, c});
    }
    return map;
}

Material TextureReader::ObjectMaterial(const Texture &tex,
                                       const std::optional<InteriorVal> &interior) {
    for (const std::string &a : tex.approximations) result_.approximations.push_back(a);
    Material m = tex.m;
    const InteriorVal in = interior ? *interior : tex.interior.value_or(InteriorVal{});
    m.ior = in.ior;
    m.fadeDistance = in.fadeDistance;
    m.fadePower = in.fadePower;
    m.fadeColor = in.fadeColor;
    m.caustics = in.caustics;
    for (const std::string &a : in.approximations) {
        const auto &list = result_.approximations;
        if (std::find(list.begin(), list.end(), a) != list.end()) continue;
        result_.approximations.push_back(a);
        const size_t colon = a.rfind(": ");
        result_.warnings.push_back(a.substr(0, colon) + ": warning: " + a.substr(colon + 2) +
                                   " is not modelled (drawn without it)");
    }
    return m;
}

InteriorVal TextureReader::ParseInterior(const Token &kw, std::optional<InteriorVal> base) {
    InteriorVal in = base.value_or(InteriorVal{});
    ExpectPunct("{", "after interior");
    if (Token first = Peek(); first.kind == TokKind::Identifier) {
        if (Value *v = Lookup(first.text); v && v->Kind() == VKind::Interior) {
            Next();
            in = std::get<InteriorVal>(v->d);
        }
    }
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) return in;
        if (t.kind == TokKind::End) Fail(kw, "interior not closed");
        const std::string &w = t.text;
        if (w == "ior") {
            in.ior = ParseFloat("an ior");
        } else if (w == "fade_distance") {
            in.fadeDistance = ParseFloat("a fade_distance");
        } else if (w == "fade_power") {
            in.fadePower = ParseFloat("a fade_power");
        } else if (w == "fade_color" || w == "fade_colour") {
            Num c = ParseColor();
            in.fadeColor = {c.c[0], c.c[1], c.c[2]};
        } else if (w == "caustics") {
            in.caustics = ParseFloat("a caustics amount");
        } else if (w == "dispersion" || w == "dispersion_samples") {
            if (ParseFloat(("a " + w).c_str()) != (w == "dispersion" ? 1 : 0) &&
                w != "dispersion_samples")
                in.approximations.push_back(Loc(t).ToString() + ": interior dispersion");
        } else if (w == "media") {
            Warn(t, "media is not modelled (drawn without it)");
            SkipBlock(t);
        } else {
            Fail(t, "unexpected '" + w +
                        "' in interior (expected ior, fade_distance, fade_power, fade_color, "
                        "caustics, dispersion or media)");
        }
    }
}

// ---- transforms --------------------------------------------------------------------------------

bool TextureReader::ParseTransformModifier(const Token &t, std::vector<TransformOp> &ops) {
    if (t.kind != TokKind::Identifier) return false;
    const std::string &w = t.text;
    if (w == "translate" || w == "rotate" || w == "scale") {
        TransformOp op;
        op.loc = Loc(t);
        op.kind = w == "translate" ? TransformOp::Kind::Translate
                  : w == "rotate"  ? TransformOp::Kind::Rotate
                                   : TransformOp::Kind::Scale;
        Num n = ParseNum("a vector");
        op.v = n.V3();
        if (n.n == 1) op.v = {n.c[0], n.c[0], n.c[0]};
        if (ZS_MUTANT("import-drop-transform") && op.kind == TransformOp::Kind::Translate &&
            !droppedTranslate_) {
            droppedTranslate_ = true;
            return true;
        }
        if (op.kind == TransformOp::Kind::Scale) {
            for (int i = 0; i < 3; ++i) {
                if (op.v[i] == 0) {
                    Warn(t, "scale by 0 replaced by 1 (as POV-Ray does)");
                    op.v[i] = 1;
                }
            }
        }
        ops.push_back(op);
        return true;
    }
    if (w == "matrix") {
        ExpectPunct("<", "after matrix");
        TransformOp op;
        op.loc = Loc(t);
        op.kind = TransformOp::Kind::Matrix;
        for (int i = 0; i < 12; ++i) {
            if (i) AcceptPunct(",");
            op.m[i] = ParseListFloat("a matrix value");
        }
        ExpectPunct(">", "closing the matrix");
        ops.push_back(op);
        return true;
    }
    if (w == "transform") {
        Token n = Peek();
        std::vector<TransformOp> block;
        if (n.IsPunct("{")) {
            block = ParseTransformBlock(t);
        } else {
            Next();
            Value *v = Lookup(n.text);
            if (!v || v->Kind() != VKind::Transform)
                Fail(n, "expected a transform identifier or '{' after transform");
            block = std::get<std::vector<TransformOp>>(v->d);
        }
        ops.insert(ops.end(), block.begin(), block.end());
        return true;
    }
    return false;
}

std::vector<TransformOp> TextureReader::ParseTransformBlock(const Token &kw) {
    ExpectPunct("{", "after transform");
    std::vector<TransformOp> ops;
    bool inverse = false;
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) break;
        if (t.kind == TokKind::End) Fail(kw, "transform not closed");
        if (t.IsWord("inverse")) {
            inverse = true;
            continue;
        }
        if (t.kind == TokKind::Identifier) {
            Value *v = Lookup(t.text);
            if (v && v->Kind() == VKind::Transform) {
                auto &o = std::get<std::vector<TransformOp>>(v->d);
                ops.insert(ops.end(), o.begin(), o.end());
                continue;
            }
        }
        if (!ParseTransformModifier(t, ops))
            Fail(t, "unexpected '" + t.text +
                        "' in transform (expected translate, rotate, scale, "
                        "matrix, transform or inverse)");
    }
    return inverse ? InverseOps(ops) : ops;
}

}  // namespace zs::pov
