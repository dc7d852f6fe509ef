// Textures and transforms: see sdl_texture.h.
#include "importers/pov/sdl_texture.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/format.h"
#include "core/mutation.h"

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
    tex.filter = c.c[3];
    tex.transmit = c.c[4];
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

    // pigment { ... } contents up to `close` ("}" or "]"), which is consumed: an optional
    // pigment identifier, a colour or a pattern, then modifiers.
    void PigmentContents(Texture &tex, const Token &kw, const char *close) {
        Token t = p.Peek();
        bool copied = false;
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
                tex.filter = src.filter;
                tex.transmit = src.transmit;
                for (auto &a : src.approximations) tex.approximations.push_back(a);
                copied = true;
            }
        }
        if (!copied && !p.Peek().IsPunct(close) && !IsPigmentModifier(p.Peek()))
            SetColor(tex, p.ParseColor());
        // Modifiers (transforms, turbulence, quick_color ...) leave a solid colour as it is;
        // a colour map given to a patterned pigment identifier replaces its colours.
        int depth = 0;
        while (true) {
            Token m = p.Next();
            if (m.kind == TokKind::End) p.Fail(kw, "pigment not closed");
            if (depth == 0 && m.IsPunct(close)) return;
            if (m.IsPunct("{")) ++depth;
            if (m.IsPunct("}")) --depth;
            if (depth != 0 || m.kind != TokKind::Identifier) continue;
            if (kPatterns.count(m.text)) {
                p.Unget(m);
                Pattern(tex, close);
                return;
            }
            if (m.IsWord("color_map") || m.IsWord("colour_map") || m.IsWord("pigment_map")) {
                SetColor(tex, MapAverage(p.ParseColorMap(m)));
                p.NoteApproximation(tex, m,
                                    "pattern pigment drawn in the average colour of its map");
            }
        }
    }
    bool IsPigmentModifier(const Token &t) {
        static const std::set<std::string> k = {"translate",    "rotate",     "scale",
                                                "matrix",       "transform",  "quick_color",
                                                "quick_colour", "turbulence", "warp"};
        return t.kind == TokKind::Identifier && k.count(t.text);
    }

    // A pattern pigment: every colour it names, averaged (colour maps by their integral).
    void Pattern(Texture &tex, const char *close) {
        Token kw = p.Next();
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
                Num c;
                c.n = 5;
                c.color = true;
                c.c[0] = sub.m.color.r, c.c[1] = sub.m.color.g, c.c[2] = sub.m.color.b;
                c.c[3] = sub.filter, c.c[4] = sub.transmit;
                colors.push_back(c);
            } else if (Value *v = p.Lookup(w)) {
                if (v->Kind() == VKind::ColorMap)
                    maps.push_back(MapAverage(std::get<ColorMap>(v->d)));
                else if (v->Kind() == VKind::Num && std::get<Num>(v->d).color)
                    colors.push_back(std::get<Num>(v->d));
                else if (v->Kind() == VKind::Texture) {
                    const Texture &s = std::get<Texture>(v->d);
                    Num c;
                    c.n = 5;
                    c.color = true;
                    c.c[0] = s.m.color.r, c.c[1] = s.m.color.g, c.c[2] = s.m.color.b;
                    colors.push_back(c);
                }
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

    void FinishContents(Texture &tex, const Token &kw) {
        Material &m = tex.m;
        Token first = p.Peek();
        if (first.kind == TokKind::Identifier) {
            Value *v = p.Lookup(first.text);
            if (v && v->Kind() == VKind::Texture) {
                p.Next();
                const Texture &src = std::get<Texture>(v->d);
                RGB keep = m.color;
                m = src.m;
                m.color = keep;
            }
        }
        while (true) {
            Token t = p.Next();
            if (t.IsPunct("}")) return;
            if (t.kind == TokKind::End) p.Fail(kw, "finish not closed");
            const std::string &w = t.text;
            auto value = [&]() {
                p.AcceptWord("albedo");
                Num n = p.ParseNum("a finish value");
                if (n.n > 1 || n.color) {
                    if (n.c[0] != n.c[1] || n.c[1] != n.c[2])
                        p.NoteApproximation(tex, t, w + " as a colour (its mean is used)");
                    return (n.c[0] + n.c[1] + n.c[2]) / 3;
                }
                return n.c[0];
            };
            if (w == "ambient")
                m.ambient = value();
            else if (w == "diffuse") {
                m.diffuse = value();
                if (p.AcceptPunct(",")) {
                    double back = p.ParseFloat("the backside diffuse");
                    if (back != 0) p.NoteApproximation(tex, t, "backside diffuse");
                }
            } else if (w == "brilliance")
                m.brilliance = value();
            else if (w == "phong")
                m.phong = value();
            else if (w == "phong_size")
                m.phongSize = value();
            else if (w == "specular")
                m.specular = value();
            else if (w == "roughness")
                m.roughness = value();
            else if (w == "reflection") {
                if (p.AcceptPunct("{")) {
                    Num n = p.ParseNum("a reflection value");
                    double r = (n.c[0] + n.At(1) + n.At(2)) / (n.n > 1 || n.color ? 3 : 1);
                    if (n.n == 1) r = n.c[0];
                    m.reflection = r;
                    bool extra = false;
                    int depth = 0;
                    while (true) {
                        Token x = p.Next();
                        if (x.kind == TokKind::End) p.Fail(t, "reflection not closed");
                        if (x.IsPunct("{")) ++depth;
                        if (x.IsPunct("}") && depth-- == 0) break;
                        extra = true;
                    }
                    if (extra)
                        p.NoteApproximation(
                            tex, t,
                            "reflection { } options (variable reflection, fresnel, metallic)");
                } else {
                    m.reflection = value();
                }
            } else if (w == "emission") {
                if (value() != 0) p.NoteApproximation(tex, t, "emission");
            } else if (w == "metallic" || w == "crand" || w == "conserve_energy" ||
                       w == "fresnel") {
                if (w != "conserve_energy") p.NoteApproximation(tex, t, w);
                p.ParseBool();  // an optional amount
            } else if (w == "irid" || w == "subsurface") {
                p.NoteApproximation(tex, t, w);
                p.ExpectPunct("{", "after " + w);
                int depth = 0;
                while (true) {
                    Token x = p.Next();
                    if (x.kind == TokKind::End) p.Fail(t, w + " not closed");
                    if (x.IsPunct("{")) ++depth;
                    if (x.IsPunct("}") && depth-- == 0) break;
                }
            } else {
                p.Fail(t,
                       "unexpected '" + w +
                           "' in finish (expected ambient, diffuse, "
                           "brilliance, phong, phong_size, specular, roughness, reflection, ...)");
            }
        }
    }

    void TextureContents(Texture &tex, const Token &kw) {
        Token first = p.Peek();
        if (!CopyTextureIdentifier(tex) && first.kind == TokKind::Identifier) {
            if (kPatterns.count(first.text) || first.text == "material_map" ||
                first.text == "tiles") {
                // texture { checker texture {A} texture {B} } and texture maps: the first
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
        while (true) {
            Token t = p.Next();
            if (t.IsPunct("}")) return;
            if (t.kind == TokKind::End) p.Fail(kw, "texture not closed");
            if (t.IsWord("pigment")) {
                p.ExpectPunct("{", "after pigment");
                PigmentContents(tex, t, "}");
            } else if (t.IsWord("finish")) {
                p.ExpectPunct("{", "after finish");
                FinishContents(tex, t);
            } else if (t.IsWord("normal")) {
                p.NoteApproximation(tex, t, "normal { } (bump pattern)");
                p.SkipBlock(t);
            } else if (std::vector<TransformOp> ops; p.ParseTransformModifier(t, ops)) {
                // A texture's transform moves its pattern only.
            } else {
                p.Fail(t, "unexpected '" + t.text +
                              "' in texture (expected pigment, finish, "
                              "normal or a transform)");
            }
        }
    }

    Texture ParseBlock(const Token &kw, std::optional<Texture> base) {
        Texture tex = base ? *base : p.DefaultTexture();
        p.ExpectPunct("{", "after " + kw.text);
        if (kw.IsWord("pigment")) {
            PigmentContents(tex, kw, "}");
        } else if (kw.IsWord("finish")) {
            FinishContents(tex, kw);
        } else if (kw.IsWord("texture")) {
            TextureContents(tex, kw);
        } else if (kw.IsWord("material")) {
            CopyTextureIdentifier(tex);
            while (true) {
                Token t = p.Next();
                if (t.IsPunct("}")) break;
                if (t.kind == TokKind::End) p.Fail(kw, "material not closed");
                if (t.IsWord("texture"))
                    tex = ParseBlock(t, tex);
                else if (t.IsWord("interior"))
                    p.SkipBlock(t);
                else if (std::vector<TransformOp> ops; p.ParseTransformModifier(t, ops)) {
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

Texture TextureReader::ParseTextureBlock(const Token &kw, std::optional<Texture> base) {
    Nest guard(*this, kw);
    return TextureBuilder{*this}.ParseBlock(kw, std::move(base));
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
            SkipBlock(k);
            RecordEdit(k, PovSourceEdit::Kind::Normal);
        } else {
            Fail(k, "unexpected '" + k.text + "' in #default (expected texture, pigment, finish)");
        }
    }
}

// [value colour] entries; pigment maps contribute their pigments' colours.
ColorMap TextureReader::ParseColorMap(const Token &kw) {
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
        double at = ParseListFloat("a map value");
        AcceptPunct(",");
        if (kw.IsWord("pigment_map")) {
            Texture tex = ParsePigmentBody(e, "]");
            Num c = Num::Vec(tex.m.color.r, tex.m.color.g, tex.m.color.b);
            c.n = 5;
            c.color = true;
            c.c[3] = tex.filter;
            c.c[4] = tex.transmit;
            map.entries.push_back({at, c});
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

void TextureReader::NoteTexture(const Texture &tex, const FileLoc &where) {
    for (const std::string &a : tex.approximations) result_.approximations.push_back(a);
    if (tex.filter > 0 || tex.transmit > 0)
        result_.approximations.push_back(where.ToString() +
                                         ": filter/transmit (transparency) drawn opaque");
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
