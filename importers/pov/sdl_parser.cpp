// The top level and the scene: see sdl_parser.h.
#include "importers/pov/sdl_parser.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/format.h"
#include "core/mutation.h"
#include "core/render/camera.h"

namespace zs::pov {

namespace {
// Cameras with transforms: POV-Ray transforms the finished frame, so build it and move it.
CameraDesc ResolveCamera(const CameraVal &cam, int width, int height) {
    if (cam.transforms.empty()) return cam.desc;
    TransformDesc td;
    td.ops = cam.transforms;
    Transform t = td.Compose();
    Camera built(cam.desc, width, height);
    CameraDesc out;
    out.type = cam.desc.type;
    out.loc = cam.desc.loc;
    out.location = t.ApplyPoint(built.Location());
    out.direction = t.ApplyVector(built.Direction());
    out.right = t.ApplyVector(built.Right());
    out.up = t.ApplyVector(built.Up());
    return out;
}
}  // namespace

void Parser::ParseFile(const std::string &path) {
    std::string text;
    if (!ReadWholeFile(path, text)) {
        throw SceneError(FileLoc{path, 0, 0}, "cannot read the scene file");
    }
    ParseText(text, path);
}

void Parser::ParseText(std::string_view text, const std::string &name) {
    sceneName_ = name;
    scene_.settings.adcBailout = 1.0 / 255;  // POV-Ray's default
    OpenText(text, name);
    while (true) {
        Token t = Next();
        if (t.kind == TokKind::End) break;
        ParseTopLevel(t);
    }
    Finish();
}

// ---- declared values ---------------------------------------------------------------------------

Value Parser::ParseArrayDecl(const Token &kw) {
    auto a = std::make_shared<Array>();
    // Look ahead without running directives: `#declare A = array[3]` is often followed by
    // `#declare A[0] = ...`, which must not run before A exists.
    auto rawNextIs = [&](std::string_view p) {
        const Token *n = RawPeek();
        return n && n->IsPunct(p);
    };
    while (rawNextIs("[")) {
        Next();
        double n = ParseFloat("an array size");
        ExpectPunct("]", "closing the array size");
        if (n < 1 || n > 1e7) Fail(kw, "array size " + FormatDouble(n) + " out of range [1, 1e7]");
        a->dims.push_back(int(n));
    }
    if (a->dims.empty()) Fail(kw, "expected '[' and a size after array");
    size_t total = 1;
    for (int d : a->dims) {
        total *= size_t(d);
        if (total > 10'000'000) Fail(kw, "array larger than 10 million elements");
    }
    a->items.resize(total);
    if (rawNextIs("{")) {
        // Nested initialisers, one brace level per dimension.
        size_t flat = 0;
        std::function<void(size_t)> level = [&](size_t k) {
            ExpectPunct("{", "opening an array initialiser");
            for (int i = 0; i < a->dims[k]; ++i) {
                if (k + 1 < a->dims.size()) {
                    level(k + 1);
                } else {
                    a->items[flat++] = ParseRValue();
                }
                if (i + 1 < a->dims[k]) AcceptPunct(",");  // optional, as in POV-Ray
            }
            AcceptPunct(",");
            ExpectPunct("}", "closing the array initialiser (too many elements?)");
        };
        level(0);
    }
    Value v;
    v.d = a;
    return v;
}

Value Parser::ParseRValue() {
    Token t = Peek();
    if (IsStringStart(t)) return Value{ParseString("a string")};
    if (t.kind == TokKind::Identifier) {
        const std::string &w = t.text;
        if (IsObjectStart(t)) {
            Next();
            Value v;
            v.d = ParseObject(t);
            return v;
        }
        if (w == "texture" || w == "pigment" || w == "finish" || w == "material") {
            Next();
            Value v;
            v.part = w == "pigment"  ? Value::TexPart::Pigment
                     : w == "finish" ? Value::TexPart::Finish
                                     : Value::TexPart::Texture;
            Texture tex = ParseTextureBlock(t, std::nullopt);
            // `texture {..} texture {..}`: layers, the last on top.
            while (w == "texture") {
                const Token *n = RawPeek();
                if (!n || !n->IsWord("texture")) break;
                Token layer = Next();
                tex = LayerOver(ParseTextureBlock(layer, std::nullopt), tex, layer);
            }
            v.d = tex;
            return v;
        }
        if (w == "camera") {
            Next();
            Value v;
            v.d = ParseCamera(t);
            return v;
        }
        if (w == "transform") {
            Next();
            Value v;
            v.d = ParseTransformBlock(t);
            return v;
        }
        if (w == "array") {
            Next();
            return ParseArrayDecl(t);
        }
        if (w == "function") {
            Next();
            std::vector<std::string> params;
            if (AcceptPunct("(")) {
                while (true) {
                    Token p = ExpectIdentifier("a parameter name");
                    params.push_back(p.text);
                    if (AcceptPunct(")")) break;
                    ExpectPunct(",", "between parameters");
                }
            }
            Value v;
            v.d = ParseFunctionBody(params, t);
            return v;
        }
        if (w == "color_map" || w == "colour_map" || w == "pigment_map") {
            Next();
            Value v;
            v.d = ParseColorMap(t);
            return v;
        }
        if (w == "interior") {
            Next();
            Value v;
            v.d = ParseInterior(t, std::nullopt);
            return v;
        }
        if (w == "normal") {
            Next();
            Value v;
            v.part = Value::TexPart::Normal;
            v.d = ParseTextureBlock(t, Texture{});
            return v;
        }
        if (w == "sky_sphere") {
            Next();
            Opaque sky;
            sky.kind = w;
            sky.sky = std::make_shared<const SkySphereDesc>(ParseSkySphere(t, sky.approximations));
            Value v;
            v.d = std::move(sky);
            return v;
        }
        if (w == "media" || w == "fog" || w == "rainbow" || w == "density" || w == "normal_map" ||
            w == "slope_map" || w == "texture_map" || w == "density_map" ||
            w == "interior_texture" || w == "spline" || w == "photons" || w == "radiosity") {
            Next();
            ExpectPunct("{", "after " + w);
            Value v;
            int depth = 0;
            while (true) {
                Token b = Next();
                if (b.kind == TokKind::End) Fail(t, w + " block not closed");
                if (b.IsPunct("{")) ++depth;
                if (b.IsPunct("}") && depth-- == 0) break;
            }
            v.d = Opaque{w, nullptr, {}};
            return v;
        }
        if (Value *id = Lookup(w)) {
            VKind k = id->Kind();
            if (k != VKind::Num && k != VKind::String && k != VKind::Array &&
                k != VKind::Function) {
                Next();
                return *id;
            }
            if (k == VKind::Array) {
                // The array itself, read without looking further (POV-Ray copies it).
                Next();
                if (const Token *n = RawPeek(); !n || !n->IsPunct("[")) return *id;
                Unget(t);
            }
            // Array elements (of any kind) go through the expression parser, so that A[i] * 2
            // works and an element holding an object comes back as one.
        }
    }
    return ParseExpr();
}

// ---- the top level -----------------------------------------------------------------------------

void Parser::ParseTopLevel(const Token &t) {
    if (t.kind != TokKind::Identifier)
        Fail(t, "expected an object, camera, light_source or directive, got '" + t.text + "'");
    const std::string &w = t.text;
    if (IsObjectStart(t)) {
        auto o = ParseObject(t);
        if (!o) return;
        AddObject(*o, t);
        return;
    }
    if (w == "camera") {
        CameraVal cam = ParseCamera(t);
        scene_.camera = ResolveCamera(cam, opt_.width, opt_.height);
        sawCamera_ = true;
        return;
    }
    if (w == "background") {
        ExpectPunct("{", "after background");
        Num c = ParseColor();
        scene_.background = {c.c[0], c.c[1], c.c[2]};
        ExpectPunct("}", "closing background");
        RecordEdit(t, PovSourceEdit::Kind::Remove);
        return;
    }
    if (w == "global_settings") {
        ExpectPunct("{", "after global_settings");
        while (true) {
            Token k = Next();
            if (k.IsPunct("}")) break;
            if (k.kind == TokKind::End) Fail(t, "global_settings not closed");
            const std::string &g = k.text;
            if (g == "ambient_light") {
                Num c = ParseColor();
                scene_.ambientLight = {c.c[0], c.c[1], c.c[2]};
            } else if (g == "max_trace_level") {
                scene_.settings.maxDepth = std::clamp(int(ParseFloat()), 1, kMaxTraceDepth);
            } else if (g == "assumed_gamma") {
                const Token at = Peek();
                double gamma = ParseFloat();
                RecordEdit(k, PovSourceEdit::Kind::Remove, false);
                // POV-Ray keeps the first one.
                if (!sawAssumedGamma_) {
                    if (!(gamma > 0) || !std::isfinite(gamma))
                        Fail(at, "assumed_gamma must be > 0, got " + FormatDouble(gamma));
                    scene_.settings.workingGamma = gamma;
                    sawAssumedGamma_ = true;
                    assumedGamma_ = gamma;
                }
            } else if (g == "adc_bailout") {
                scene_.settings.adcBailout = std::max(0.0, ParseFloat());
            } else if (g == "noise_generator") {
                noiseGenerator_ = std::clamp(int(ParseFloat()), 1, 3);
            } else if (g == "irid_wavelength") {
                const Num c = ParseColor();
                if (!(c.c[0] > 0 && c.c[1] > 0 && c.c[2] > 0))
                    Fail(k, "irid_wavelength must be > 0 in each of red, green and blue");
                scene_.settings.iridWavelength = {c.c[0], c.c[1], c.c[2]};
            } else if (g == "number_of_waves") {
                // POV-Ray takes any count from 1; zeroset sums at most kMaxPatternWaves.
                const Token at = Peek();
                const double n = ParseFloat();
                if (!(n < kMaxPatternWaves + 1))
                    Fail(at, "number_of_waves above " + std::to_string(kMaxPatternWaves) +
                                 " is not supported (got " + FormatDouble(n) + ")");
                numberOfWaves_ = n < 1 ? 1 : int(n);
            } else if (g == "max_intersections" || g == "hf_gray_16" || g == "charset" ||
                       g == "mm_per_unit" || g == "subsurface") {
                if (g == "charset")
                    ExpectIdentifier("a charset");
                else if (g == "subsurface")
                    SkipBlock(k);
                else
                    ParseBool();
            } else if (g == "radiosity" || g == "photons") {
                Warn(k, g + " is not modelled (zeroset renders POV-Ray's classic lighting)");
                Token n = Peek();
                if (n.IsPunct("{")) {
                    // Global illumination changes the whole picture.
                    result_.approximations.push_back(
                        Loc(k).ToString() + ": " + g +
                        " (POV-Ray's global illumination; zeroset lights classically)");
                    SkipBlock(k);
                    RecordEdit(k, PovSourceEdit::Kind::Remove);
                } else {
                    ParseBool();
                }
            } else {
                Fail(k, "unexpected '" + g + "' in global_settings");
            }
        }
        return;
    }
    if (w == "sky_sphere") {
        ReadSkySphere(t);
        RecordEdit(t, PovSourceEdit::Kind::Remove);
        return;
    }
    if (w == "fog") {
        ReadFog(t);
        RecordEdit(t, PovSourceEdit::Kind::Remove);
        return;
    }
    if (w == "rainbow") {
        ReadRainbow(t);
        RecordEdit(t, PovSourceEdit::Kind::Remove);
        return;
    }
    if (w == "atmosphere" || w == "media") {
        Warn(t, w + " is not modelled; the beauty image lacks it");
        result_.approximations.push_back(Loc(t).ToString() + ": " + w);
        SkipBlock(t);
        RecordEdit(t, PovSourceEdit::Kind::Remove);
        return;
    }
    // A declared object's name alone is that object (POV-Ray 3.7 reads it as object { Name }).
    if (const Value *v = Lookup(w); v && v->Kind() == VKind::Object) {
        const auto o = std::get<std::shared_ptr<ObjectVal>>(v->d);
        AddObject(*o, t);
        return;
    }
    Fail(t, "unexpected '" + w +
                "' at the top level (expected an object, camera, light_source, "
                "background, global_settings or a directive)");
}

// sky_sphere { pigment { } ... emission rgb transforms }: the pigments in the order written.
void Parser::ReadSkySphere(const Token &kw) {
    std::vector<std::string> approximations;
    scene_.skySphere = ParseSkySphere(kw, approximations);
    for (const std::string &a : approximations) result_.approximations.push_back(a);
}

SkySphereDesc Parser::ParseSkySphere(const Token &kw, std::vector<std::string> &approximations) {
    ExpectPunct("{", "after sky_sphere");
    SkySphereDesc sky;
    // A declared sky_sphere first, then what this one adds to it.
    if (const Token first = Peek(); first.kind == TokKind::Identifier) {
        if (const Value *v = Lookup(first.text); v && v->Kind() == VKind::Opaque) {
            const Opaque &o = std::get<Opaque>(v->d);
            if (o.sky) {
                Next();
                sky = *o.sky;
                approximations = o.approximations;
            }
        }
    }
    std::vector<TransformOp> ops;
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) break;
        if (t.kind == TokKind::End) Fail(kw, "sky_sphere not closed");
        if (t.IsWord("pigment")) {
            Texture tex = ParseTextureBlock(t, Texture{});
            for (const std::string &a : tex.approximations) approximations.push_back(a);
            sky.layers.push_back({tex.m.PlainColor(), tex.m.pigment});
        } else if (t.IsWord("emission")) {
            const Num c = ParseColor();
            sky.emission = {c.c[0], c.c[1], c.c[2]};
        } else if (!ParseTransformModifier(t, ops)) {
            Fail(t, "unexpected '" + t.text +
                        "' in sky_sphere (expected pigment, emission or a transform)");
        }
    }
    // Transforms turn the sphere: every layer's pattern space moves with them. A plain colour
    // is the same in every direction.
    if (!ops.empty()) {
        TransformDesc td;
        td.ops = ops;
        for (SkyPigment &l : sky.layers)
            if (l.pattern) {
                auto p = std::make_shared<PigmentDesc>(*l.pattern);
                p->objectFromPattern = td.Compose() * p->objectFromPattern;
                l.pattern = p;
            }
    }
    return sky;
}

// fog { fog_type distance color turbulence turb_depth octaves omega lambda fog_offset fog_alt
// up transforms }.
// rainbow { angle width distance direction jitter up arc_angle falloff_angle color_map }, checked
// as POV-Ray's Parse_Rainbow checks it.
void Parser::ReadRainbow(const Token &kw) {
    ExpectPunct("{", "after rainbow");
    RainbowDesc rb;
    rb.loc = Loc(kw);
    rb.direction = {0, 0, 0};
    bool falloffGiven = false, arcGiven = false, mapGiven = false;
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) break;
        if (t.kind == TokKind::End) Fail(kw, "rainbow not closed");
        const std::string &w = t.text;
        auto angle = [&](const char *what) {
            const double a = ParseFloat(what);
            if (!(a >= 0 && a <= 360))
                Fail(t, std::string("illegal ") + what + " in rainbow (0 to 360 degrees)");
            return a;
        };
        if (w == "angle") {
            rb.angle = ParseFloat("a rainbow angle");
        } else if (w == "width") {
            rb.width = ParseFloat("a rainbow width");
        } else if (w == "distance") {
            rb.distance = ParseFloat("a rainbow distance");
        } else if (w == "jitter") {
            rb.jitter = ParseFloat("a rainbow jitter");
            if (rb.jitter > 0)
                result_.approximations.push_back(Loc(t).ToString() +
                                                 ": rainbow jitter (zeroset's own sequence)");
        } else if (w == "direction") {
            rb.direction = ParseVector("the rainbow's direction");
        } else if (w == "up") {
            rb.up = ParseVector("the rainbow's up");
        } else if (w == "falloff_angle") {
            rb.falloffAngle = angle("falloff angle");
            falloffGiven = true;
        } else if (w == "arc_angle") {
            rb.arcAngle = angle("arc angle");
            arcGiven = true;
        } else if (w == "color_map" || w == "colour_map") {
            const ColorMap map = ParseColorMap(t);
            for (auto &a : map.approximations) result_.approximations.push_back(a);
            rb.colorMap.clear();
            for (const auto &[value, c] : map.entries)
                rb.colorMap.push_back({value, {{c.c[0], c.c[1], c.c[2]}, c.c[3], c.c[4]}, nullptr});
            mapGiven = true;
        } else {
            Fail(t, "unexpected '" + w +
                        "' in rainbow (expected angle, width, distance, direction, jitter, up, "
                        "arc_angle, falloff_angle or color_map)");
        }
    }
    if (arcGiven && !falloffGiven) rb.falloffAngle = rb.arcAngle;
    if (rb.arcAngle < rb.falloffAngle)
        Fail(kw, "arc angle is smaller than falloff angle in rainbow");
    if (!(Dot(rb.direction, rb.direction) >= 1e-10)) Fail(kw, "rainbow's direction is zero");
    if (!(Dot(rb.up, rb.up) >= 1e-10)) Fail(kw, "rainbow's up vector is zero");
    if (std::abs(1 - std::abs(Dot(Normalize(rb.up), Normalize(rb.direction)))) < 1e-10)
        Fail(kw, "rainbow's up and direction vectors are co-linear");
    if (!mapGiven) return;  // POV-Ray draws a rainbow without a colour map as nothing
    scene_.rainbows.push_back(rb);
}

void Parser::ReadFog(const Token &kw) {
    ExpectPunct("{", "after fog");
    FogDesc f;
    f.loc = Loc(kw);
    std::vector<TransformOp> ops;
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) break;
        if (t.kind == TokKind::End) Fail(kw, "fog not closed");
        const std::string &w = t.text;
        if (w == "fog_type") {
            f.type = int(ParseFloat("a fog type")) == 2 ? 2 : 1;
        } else if (w == "distance") {
            f.distance = ParseFloat("a fog distance");
        } else if (w == "color" || w == "colour" || w.rfind("rgb", 0) == 0 ||
                   w.rfind("srgb", 0) == 0) {
            Unget(t);
            const Num c = ParseColor();
            f.color = {{c.c[0], c.c[1], c.c[2]}, c.c[3], c.c[4]};
        } else if (w == "turbulence") {
            const Num n = ParseNum("a turbulence");
            f.turbulence = n.n == 1 ? Vec3{n.c[0], n.c[0], n.c[0]} : n.V3();
        } else if (w == "turb_depth") {
            f.turbDepth = ParseFloat("a turb_depth");
        } else if (w == "octaves") {
            f.octaves = std::clamp(int(ParseFloat("octaves")), 1, 10);
        } else if (w == "omega") {
            f.omega = float(ParseFloat("an omega"));
        } else if (w == "lambda") {
            f.lambda = float(ParseFloat("a lambda"));
        } else if (w == "fog_offset") {
            f.offset = ParseFloat("a fog_offset");
        } else if (w == "fog_alt") {
            f.alt = ParseFloat("a fog_alt");
        } else if (w == "up") {
            f.up = ParseVector("the fog's up");
        } else if (!ParseTransformModifier(t, ops)) {
            Fail(t, "unexpected '" + w +
                        "' in fog (expected fog_type, distance, color, "
                        "turbulence, fog_offset, fog_alt, up or a transform)");
        }
    }
    if (!ops.empty()) {
        TransformDesc td;
        td.ops = ops;
        f.up = td.Compose().ApplyVector(f.up);
    }
    if (!(Length(f.up) > 0)) Fail(kw, "fog up must be a non-zero vector");
    f.up = Normalize(f.up);
    if (f.type == 2 && !(f.alt != 0)) Fail(kw, "fog_alt must not be 0");
    scene_.fogs.push_back(f);
}

void Parser::AddObject(const ObjectVal &o, const Token &at) {
    for (const LightDesc &l : o.lights) scene_.lights.push_back(l);
    for (const ObjectDesc &l : o.looksLike) scene_.objects.push_back(l);
    if (o.isLight) {
        scene_.lights.push_back(o.light);
        return;
    }
    ObjectDesc d = o.desc;
    Texture tex = o.texture ? *o.texture : DefaultTexture();
    if (!o.texture && !d.transform.Empty()) {
        // POV-Ray gives an untextured object the default texture once the object is complete
        // (Post_Process), after its transforms: the default's patterns stay where they are in
        // the scene, and natively the material moves with the object, so undo its transform.
        TransformPatterns(tex, d.transform.Compose().Inverse());
    }
    d.material = ObjectMaterial(tex, o.interior);
    if (o.interiorTexture)
        d.material->inside =
            std::make_shared<const Material>(ObjectMaterial(*o.interiorTexture, std::nullopt));
    // POV-Ray removes a manual bound at the top level except on polys, quadrics and CSG
    // ("Unnecessary bounding object removed", parse.cpp Link_To_Frame): do the same.
    static const std::set<std::string> kKeeps = {"union",      "merge",      "intersection",
                                                 "difference", "poly",       "cubic",
                                                 "quartic",    "polynomial", "quadric"};
    bool keepsBound = kKeeps.count(o.povKind) > 0;
    if (d.boundedBy && !keepsBound) {
        Warn(at, "unnecessary bounding object removed (as POV-Ray removes it)");
        d.boundedBy.reset();
    }
    scene_.objects.push_back(std::move(d));
}

namespace {
// Patterns that name no noise_generator take the scene's, and ripples and waves its
// number_of_waves, known only once it is read.
struct SceneNoise {
    int generator = 2, waves = 10;
};

void ResolveNoise(std::shared_ptr<const PigmentDesc> &pig, const SceneNoise &scene);

void ResolveNoise(PatternDesc &pat, const SceneNoise &scene) {
    if (pat.noiseGenerator == 0) pat.noiseGenerator = scene.generator;
    if (pat.waves == 0) pat.waves = scene.waves;
    ResolveNoise(pat.pigment, scene);
    if (pat.function) {
        auto f = std::make_shared<FunctionPatternDesc>(*pat.function);
        for (FunctionPatternDesc::Called &c : f->functions) ResolveNoise(c.source, scene);
        pat.function = f;
    }
}

void ResolveNoise(std::shared_ptr<const PigmentDesc> &pig, const SceneNoise &scene) {
    if (!pig) return;
    auto p = std::make_shared<PigmentDesc>(*pig);
    ResolveNoise(p->pattern, scene);
    for (auto &cell : p->cellPigments) ResolveNoise(cell, scene);
    for (ColorMapEntry &e : p->colorMap) ResolveNoise(e.pigment, scene);
    pig = p;
}

void ResolveNoise(std::shared_ptr<const NormalDesc> &normal, const SceneNoise &scene) {
    if (!normal) return;
    auto nd = std::make_shared<NormalDesc>(*normal);
    ResolveNoise(nd->pattern, scene);
    for (NormalMapEntry &e : nd->normalMap) ResolveNoise(e.normal, scene);
    normal = nd;
}

void ResolveNoise(Material &m, const SceneNoise &scene) {
    ResolveNoise(m.pigment, scene);
    ResolveNoise(m.normal, scene);
    for (Material &layer : m.under) ResolveNoise(layer, scene);
    if (m.textureMap) {
        auto map = std::make_shared<TextureMapDesc>(*m.textureMap);
        ResolveNoise(map->pattern, scene);
        for (Material &t : map->textures) ResolveNoise(t, scene);
        m.textureMap = map;
    }
    if (m.inside) {
        auto inside = std::make_shared<Material>(*m.inside);
        ResolveNoise(*inside, scene);
        m.inside = inside;
    }
}

void ResolveNoise(ObjectDesc &o, const SceneNoise &scene) {
    if (o.material) ResolveNoise(*o.material, scene);
    if (auto *blob = std::get_if<BlobDesc>(&o.shape))
        for (BlobComponentDesc &c : blob->components)
            if (c.material) {
                auto m = std::make_shared<Material>(*c.material);
                ResolveNoise(*m, scene);
                c.material = m;
            }
    if (auto *csg = std::get_if<CsgDesc>(&o.shape))
        for (ObjectDesc &c : csg->children) ResolveNoise(c, scene);
}
}  // namespace

void Parser::ResolveSceneNoise(PatternDesc &pat) {
    const int noise = noiseGenerator_ ? noiseGenerator_ : languageVersion_ < 3.5 - 1e-9 ? 1 : 2;
    ResolveNoise(pat, SceneNoise{noise, numberOfWaves_});
}

void Parser::Finish() {
    // POV-Ray 3.7 keeps 3.6's opacity for older scenes (colour.h LegacyOpacity).
    scene_.settings.legacyOpacity = languageVersion_ < 3.7 - 1e-9;
    // And it writes an older scene without assumed_gamma as it was computed, unencoded.
    scene_.settings.gammaOff = scene_.settings.legacyOpacity && !sawAssumedGamma_;
    if (scene_.settings.gammaOff)
        result_.warnings.push_back(
            FileLoc{sceneName_, 1, 1}.ToString() +
            ": warning: no #version 3.7 and no assumed_gamma: POV-Ray 3.7 switches gamma "
            "correction off for this scene and writes its colours unencoded; zeroset does the "
            "same");
    // Its default noise is the range-corrected one, the original before 3.5.
    const int noise = noiseGenerator_ ? noiseGenerator_ : languageVersion_ < 3.5 - 1e-9 ? 1 : 2;
    const SceneNoise sceneNoise{noise, numberOfWaves_};
    for (ObjectDesc &o : scene_.objects) ResolveNoise(o, sceneNoise);
    scene_.noiseGenerator = noise;
    if (scene_.skySphere)
        for (SkyPigment &l : scene_.skySphere->layers) ResolveNoise(l.pattern, sceneNoise);
    scene_.settings.width = opt_.width;
    scene_.settings.height = opt_.height;
    if (!sawCamera_) {
        scene_.camera = CameraDesc{};
        scene_.camera.right = Vec3{1.33, 0, 0};
    }
    // One note per place, in order.
    std::vector<std::string> uniq;
    std::set<std::string> seen;
    for (const std::string &a : result_.approximations)
        if (seen.insert(a).second) uniq.push_back(a);
    result_.approximations = std::move(uniq);
    if (ZS_MUTANT("import-drop-object") && !scene_.objects.empty()) scene_.objects.pop_back();
    if (ZS_MUTANT("import-add-object")) {
        // A sphere at the point the camera looks at, a twentieth of the way to it across.
        const CameraDesc &c = scene_.camera;
        const Point3 at = c.lookAt.value_or(c.location + c.direction);
        ObjectDesc extra;
        extra.shape = SphereDesc{at, 0.05 * Distance(at, c.location)};
        extra.material = DefaultTexture().m;
        scene_.objects.push_back(std::move(extra));
    }
    if (scene_.objects.empty()) {
        Token at;
        at.file = 0;
        Fail(at, "the scene has no object zeroset can render" +
                     std::string(
                         result_.skipped.empty() ? "" : " (the unsupported ones were left out)") +
                     "; POV-Ray would draw only the background (an animation's frame_number or "
                     "clock may select the objects: --frame, --clock)");
    }
    scene_.limits = opt_.limits;
    Validate(scene_);
    BuildSource();
}

}  // namespace zs::pov

namespace zs {

PovImportResult ParsePovScene(std::string_view text, const std::string &name,
                              const PovImportOptions &opt) {
    PovImportResult result;
    pov::Parser parser(opt, result);
    parser.ParseText(text, name);
    return result;
}

PovImportResult LoadPovScene(const std::string &path, const PovImportOptions &opt) {
    PovImportResult result;
    pov::Parser parser(opt, result);
    parser.ParseFile(path);
    return result;
}

}  // namespace zs
