// Writes a SceneDesc as POV-Ray 3.7 SDL. Semantics checked against POV-Ray 3.7.0.9's parser
// (backend/parser/parse.cpp: Parse_Camera, Parse_Object_Mods, Post_Process, Link_To_Frame) and
// its shapes (backend/shape/*.cpp); see pov_exporter.h for the mapping.
#include "exporters/pov/pov_exporter.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>
#include <type_traits>

#include "core/expr/expr.h"
#include "exporters/pov/blob_export.h"
#include "exporters/pov/pov_number.h"
#include "exporters/pov/superquadric_export.h"

namespace zs {

namespace {

// A string literal as POV-Ray's SDL reads it: quotes and backslashes escaped, other control
// characters as POV-Ray's escapes.
std::string PovString(const std::string &text) {
    std::string s = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\')
            s += std::string("\\") + c;
        else if (c == '\n')
            s += "\\n";
        else if (c == '\t')
            s += "\\t";
        else if (c == '\r')
            s += "\\r";
        else
            s += c;
    }
    return s + "\"";
}

std::string VecText(const Vec3 &v) {
    return "<" + PovNumber(v.x) + ", " + PovNumber(v.y) + ", " + PovNumber(v.z) + ">";
}
std::string RgbText(const RGB &c) {
    return "rgb <" + PovNumber(c.r) + ", " + PovNumber(c.g) + ", " + PovNumber(c.b) + ">";
}

bool Finite(const Vec3 &v) { return IsFinite(v); }

std::string LocText(const FileLoc &loc) {
    if (loc.file.empty() && loc.line == 0) return "unknown location";
    std::string s = loc.file.empty() ? "<input>" : loc.file;
    if (loc.line > 0) s += ":" + std::to_string(loc.line);
    return s;
}

// Quotes a name for a comment; a comment ends at the line end, so keep it on one line.
std::string CommentSafe(const std::string &s) {
    std::string out;
    for (char c : s) out += (c == '\n' || c == '\r') ? ' ' : c;
    return out;
}

const char *KindName(const ShapeDesc &shape) {
    return std::visit(
        [](const auto &s) -> const char * {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, SphereDesc>)
                return "sphere";
            else if constexpr (std::is_same_v<T, PlaneDesc>)
                return "plane";
            else if constexpr (std::is_same_v<T, BoxDesc>)
                return "box";
            else if constexpr (std::is_same_v<T, QuadricDesc>)
                return "quadric";
            else if constexpr (std::is_same_v<T, TorusDesc>)
                return "torus";
            else if constexpr (std::is_same_v<T, PolyDesc>)
                return "poly";
            else if constexpr (std::is_same_v<T, SuperellipsoidDesc>)
                return "superellipsoid";
            else if constexpr (std::is_same_v<T, RatioquadricDesc>)
                return "ratioquadric";
            else if constexpr (std::is_same_v<T, IsosurfaceDesc>)
                return "isosurface";
            else if constexpr (std::is_same_v<T, BlobDesc>)
                return "blob";
            else if constexpr (std::is_same_v<T, BlobTreeDesc>)
                return "blob_tree";
            else if constexpr (std::is_same_v<T, MeshDesc>)
                return "mesh";
            else {
                switch (s.op) {
                    case CsgDesc::Op::Union:
                        return "union";
                    case CsgDesc::Op::Intersection:
                        return "intersection";
                    case CsgDesc::Op::Difference:
                        return "difference";
                    case CsgDesc::Op::Merge:
                        return "merge";
                }
                return "csg";
            }
        },
        shape);
}

// An upper bound on how much an op can stretch lengths (for isosurface accuracy).
// POV-Ray has no cut quadric: a quadric with a slab is written as the solid it is,
// intersection { quadric, plane, plane } (closed), or the quadric clipped by the slab (open).
ObjectDesc WithoutSlab(const ObjectDesc &obj, const QuadricDesc &q) {
    auto plane = [](Vec3 normal, double distance) {
        ObjectDesc p;
        p.shape = PlaneDesc{normal, distance + 0.0};  // + 0.0: no -0 from -ylo
        return p;
    };
    ObjectDesc surface;
    surface.shape = QuadricDesc{q.coef, q.form, std::nullopt};
    CsgDesc slab;
    slab.op = CsgDesc::Op::Intersection;
    slab.children.push_back(plane({0, 1, 0}, q.slab->yhi));    // y < yhi
    slab.children.push_back(plane({0, -1, 0}, -q.slab->ylo));  // y > ylo
    ObjectDesc out = obj;
    if (q.slab->open) {
        out.shape = surface.shape;
        ObjectDesc clip;
        clip.shape = slab;
        if (obj.clippedBy) {
            CsgDesc both;
            both.op = CsgDesc::Op::Intersection;
            both.children.push_back(clip);
            both.children.push_back(*obj.clippedBy);
            clip.shape = both;
        }
        out.clippedBy = std::make_shared<ObjectDesc>(clip);
    } else {
        CsgDesc solid;
        solid.op = CsgDesc::Op::Intersection;
        solid.children.push_back(surface);
        for (ObjectDesc &c : slab.children) solid.children.push_back(std::move(c));
        out.shape = solid;
    }
    return out;
}

double Stretch(const TransformOp &op) {
    switch (op.kind) {
        case TransformOp::Kind::Translate:
        case TransformOp::Kind::Rotate:
            return 1;
        case TransformOp::Kind::Scale:
            return MaxComponent(Abs(op.v));
        case TransformOp::Kind::Matrix: {
            double f = 0;  // Frobenius norm of the linear part bounds the spectral norm
            for (int i = 0; i < 9; ++i) f += op.m[i] * op.m[i];
            return std::sqrt(f);
        }
    }
    return 1;
}

double Det3(const std::array<double, 12> &m) {
    return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
           m[2] * (m[3] * m[7] - m[4] * m[6]);
}

bool Invertible(const TransformDesc &t) {
    for (const TransformOp &op : t.ops) {
        if (op.kind == TransformOp::Kind::Scale && (op.v.x == 0 || op.v.y == 0 || op.v.z == 0))
            return false;
        if (op.kind == TransformOp::Kind::Matrix && !(std::abs(Det3(op.m)) > 0)) return false;
    }
    return true;
}

// A camera inside the outer sheet of a top-level spindle torus sees its inner sheet.
bool CameraInsideTorus(const ObjectDesc &obj, const Point3 &camera) {
    const auto *t = std::get_if<TorusDesc>(&obj.shape);
    if (!t || !Invertible(obj.transform)) return false;
    const Point3 p = obj.transform.Compose().Inverse().ApplyPoint(camera);
    const double rho = std::sqrt(p.x * p.x + p.z * p.z);
    return Sqr(rho - t->major) + p.y * p.y <= Sqr(t->minor) * (1 + 1e-9);
}

// How the object being written is used.
struct Context {
    int indent = 0;
    bool exposed = false;  // its interior or hidden sheets can show (CSG, clipping, clip object)
    bool textured = true;  // write materials (Beauty, and not inside a clip/bound object)
    double scale = 1;      // bound on renderFromObject's stretch, for isosurface accuracy
};

class PovWriter {
  public:
    PovWriter(const SceneDesc &scene, const PovExportOptions &options)
        : scene_(scene), opt_(options) {}

    std::string Write() {
        Header();
        Camera(scene_.camera);
        Lights();
        for (const ObjectDesc &obj : scene_.objects) {
            Context ctx;
            ctx.exposed =
                obj.boundedBy || obj.clippedBy || CameraInsideTorus(obj, scene_.camera.location);
            ctx.textured = opt_.mode == PovExportOptions::Mode::Beauty;
            out_ << "\n";
            Object(obj, ctx, /*topLevel=*/true);
        }
        return out_.str();
    }

  private:
    void Line(int indent, const std::string &text) {
        out_ << std::string(size_t(indent) * 4, ' ') << text << "\n";
    }

    // Throws unless approximations are allowed; then the caller writes a warning comment.
    void Inexact(const FileLoc &loc, const std::string &why, int indent) {
        if (!opt_.approximate)
            throw SceneError(loc, "cannot export to POV-Ray 3.7 exactly: " + why);
        Line(indent, "// warning: " + why);
    }

    void CheckFinite(double v, const FileLoc &loc, const char *what) {
        if (!std::isfinite(v)) throw SceneError(loc, std::string("non-finite ") + what);
    }
    void CheckFinite(const Vec3 &v, const FileLoc &loc, const char *what) {
        if (!Finite(v)) throw SceneError(loc, std::string("non-finite ") + what);
    }

    // A finish colour: one number where it is a grey.
    static std::string FinishColour(const RGB &c) {
        return c.r == c.g && c.g == c.b ? PovNumber(c.r) : RgbText(c);
    }
    static std::string FinishText(const Material &m) {
        std::string s = "finish { ambient " + FinishColour(m.ambient);
        if (!m.emission.IsBlack()) s += " emission " + FinishColour(m.emission);
        s += " diffuse " + PovNumber(m.diffuse);
        if (m.diffuseBack != 0) s += ", " + PovNumber(m.diffuseBack);
        s += " brilliance " + PovNumber(m.brilliance) + " phong " + PovNumber(m.phong) +
             " phong_size " + PovNumber(m.phongSize) + " specular " + PovNumber(m.specular) +
             " roughness " + PovNumber(m.roughness);
        if (m.metallic != 0) s += " metallic " + PovNumber(m.metallic);
        if (m.crand != 0) s += " crand " + PovNumber(m.crand);
        if (m.irid != 0)
            s += " irid { " + PovNumber(m.irid) + " thickness " + PovNumber(m.iridThickness) +
                 " turbulence " + PovNumber(m.iridTurbulence) + " }";
        if (!m.fresnel && m.reflectionFalloff == 1 && m.reflectionExponent == 1 &&
            m.reflectionMetallic == 0 && m.reflectionMin == m.reflectionMax) {
            s += " reflection " + FinishColour(m.reflectionMax);
        } else {
            // Both colours, so that fresnel keeps the first.
            s += " reflection { " + FinishColour(m.reflectionMin) + ", " +
                 FinishColour(m.reflectionMax);
            if (m.fresnel) s += " fresnel on";
            if (m.reflectionFalloff != 1) s += " falloff " + PovNumber(m.reflectionFalloff);
            if (m.reflectionExponent != 1) s += " exponent " + PovNumber(m.reflectionExponent);
            if (m.reflectionMetallic != 0) s += " metallic " + PovNumber(m.reflectionMetallic);
            s += " }";
        }
        if (m.conserveEnergy) s += " conserve_energy";
        return s + " }";
    }
    static std::string ColorFTText(const ColorFT &c) {
        if (c.filter == 0 && c.transmit == 0) return RgbText(c.rgb);
        return "rgbft <" + PovNumber(c.rgb.r) + ", " + PovNumber(c.rgb.g) + ", " +
               PovNumber(c.rgb.b) + ", " + PovNumber(c.filter) + ", " + PovNumber(c.transmit) + ">";
    }
    static std::string MatrixText(const Transform &t) {
        const Matrix4 &m = t.GetMatrix();
        std::string s = "matrix <";
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 3; ++row)
                s += PovNumber(m.m[row][col]) + (col == 3 && row == 2 ? ">" : ", ");
        return s;
    }
    std::string PatternText(const PatternDesc &p) const {
        using K = PatternDesc::Kind;
        std::string s = kPatternNames[int(p.kind)];
        if (p.kind == K::Gradient) s += " " + VecText(p.gradient);
        if (p.kind == K::Spiral1 || p.kind == K::Spiral2) s += " " + std::to_string(p.arms);
        if (p.kind == K::PigmentPattern && p.pigment) s += " { " + PigmentBody(*p.pigment) + " }";
        if (p.kind == K::ImageMap && p.image) s += " " + ImageMapText(*p.image);
        if (p.kind == K::Function) {
            auto names = p.function ? functionNames_.find(p.function.get()) : functionNames_.end();
            if (names == functionNames_.end() || !p.function->program)
                throw SceneError({}, "internal: a function pattern the export did not declare");
            s += " { " + p.function->program->ToPov(&names->second) + " }";
        }
        return s;
    }
    // The pattern and pigment functions of every function pattern in the scene, declared before
    // the objects as POV-Ray needs them (the functions a declaration's pigment calls before it),
    // each by a name of its own (zs_fn<N>), recorded in functionNames_ for PatternText.
    void DeclareFunctions() {
        auto visit = [&](const PatternDesc &p) {
            if (p.function) DeclareFunctions(*p.function);
        };
        std::function<void(const ObjectDesc &)> object = [&](const ObjectDesc &o) {
            if (o.material) ForEachPattern(*o.material, visit);
            if (const auto *csg = std::get_if<CsgDesc>(&o.shape))
                for (const ObjectDesc &c : csg->children) object(c);
        };
        for (const ObjectDesc &o : scene_.objects) object(o);
        for (const auto &[name, m] : scene_.materials) ForEachPattern(m, visit);
        if (scene_.skySphere)
            for (const SkyPigment &l : scene_.skySphere->layers)
                if (l.pattern) ForEachPattern(*l.pattern, visit);
    }
    void DeclareFunctions(const FunctionPatternDesc &f) {
        if (functionNames_.count(&f)) return;
        std::vector<std::string> names;
        for (const FunctionPatternDesc::Called &c : f.functions) {
            if (!c.source)
                throw SceneError({}, "function pattern: '" + c.name + "' has no pigment");
            ForEachPattern(*c.source, [&](const PatternDesc &p) {
                if (p.function) DeclareFunctions(*p.function);
            });
            // One declaration per function, however many patterns call it.
            std::string &name = declaredSources_[{c.source.get(), c.pigment}];
            const PigmentDesc &src = *c.source;
            if (name.empty()) {
                name = "zs_fn" + std::to_string(declaredFunctions_++);
                if (c.pigment) {
                    out_ << "#declare " << name << " = function { " << PigmentText(src) << " }\n";
                } else {
                    std::string body = PatternText(src.pattern) + PatternModifiers(src.pattern) +
                                       WarpsText(src.pattern);
                    if (!src.objectFromPattern.IsIdentity())
                        body += " " + MatrixText(src.objectFromPattern);
                    out_ << "#declare " << name << " = function { pattern { " << body << " } }\n";
                }
            }
            if (c.pigment) {
                for (const char *member : kPigmentFunctionMembers)
                    names.push_back(name + "." + member);
            } else {
                names.push_back(name);
            }
        }
        functionNames_[&f] = std::move(names);
    }
    // The image map's block: the file read (by its full path), its gamma where the scene named
    // one, and its mapping.
    static std::string ImageMapText(const ImageMapDesc &im) {
        std::error_code ec;
        const std::string path = std::filesystem::absolute(im.path, ec).string();
        std::string s = "{ " + PovString(ec ? im.path : path);
        if (im.gamma < 0) s += " gamma srgb";
        if (im.gamma > 0) s += " gamma " + PovNumber(im.gamma);
        s += " map_type " + std::to_string(im.mapType);
        if (im.once) s += " once";
        if (im.interpolate) s += " interpolate " + std::to_string(im.interpolate);
        if (im.filterAll != 0) s += " filter all " + PovNumber(im.filterAll);
        if (im.transmitAll != 0) s += " transmit all " + PovNumber(im.transmitAll);
        if (im.repeatU != 1 || im.repeatV != 1)
            s += " repeat <" + PovNumber(im.repeatU) + ", " + PovNumber(im.repeatV) + ">";
        if (im.offsetU != 0 || im.offsetV != 0)
            s += " offset <" + PovNumber(im.offsetU) + ", " + PovNumber(im.offsetV) + ">";
        return s + " }";
    }
    std::string PigmentText(const Material &m) const {
        if (!m.pigment) return "pigment { " + ColorFTText(m.PlainColor()) + " }";
        return PigmentText(*m.pigment);
    }
    std::string PigmentText(const PigmentDesc &pig) const {
        return "pigment { " + PigmentBody(pig) + " }";
    }
    std::string PigmentBody(const PigmentDesc &pig) const {
        const PatternDesc &p = pig.pattern;
        std::string s = (pig.uvMapping ? "uv_mapping " : "") + PatternText(p);
        // A cell or entry with a pigment of its own: pigment { } in the list, a pigment_map.
        if (p.Discrete()) {
            // A list is all colours or all pigments.
            const bool pigments = pig.Nested();
            for (size_t i = 0; i < pig.colors.size(); ++i) {
                const bool own = i < pig.cellPigments.size() && pig.cellPigments[i];
                s += (i ? ", " : " ") + (own ? PigmentText(*pig.cellPigments[i])
                                         : pigments
                                             ? "pigment { " + ColorFTText(pig.colors[i]) + " }"
                                             : ColorFTText(pig.colors[i]));
            }
            if (p.kind == PatternDesc::Kind::Brick)
                s += " brick_size " + VecText(p.brickSize) + " mortar " +
                     PovNumber(p.mortar + 2e-10);
        } else if (p.kind == PatternDesc::Kind::ImageMap) {
        } else if (pig.Nested() || p.kind == PatternDesc::Kind::Average) {
            // An average takes a pigment map only (an entry's colour is a pigment's body).
            s += " pigment_map {";
            for (const ColorMapEntry &e : pig.colorMap)
                s += " [" + PovNumber(e.value) + " " +
                     (e.pigment ? PigmentBody(*e.pigment) : ColorFTText(e.color)) + "]";
            s += " }";
        } else {
            s += " color_map {";
            for (const ColorMapEntry &e : pig.colorMap)
                s += " [" + PovNumber(e.value) + " " + ColorFTText(e.color) + "]";
            s += " }";
        }
        s += PatternModifiers(p) + WarpsText(p);
        if (!pig.objectFromPattern.IsIdentity()) s += " " + MatrixText(pig.objectFromPattern);
        return s;
    }
    // The wave, turbulence and noise of a pattern, as SDL modifiers.
    // The warps, in the order SDL writes them (the reverse of the order they move the point):
    // each warp, and each transform after one, goes to the head of POV-Ray's chain.
    static std::string WarpsText(const PatternDesc &p) {
        std::string s;
        using K = WarpDesc::Kind;
        for (auto it = p.warps.rbegin(); it != p.warps.rend(); ++it) {
            const WarpDesc &w = *it;
            switch (w.kind) {
                case K::Transform:
                    s += " " + MatrixText(w.transform);
                    break;
                case K::Turbulence:
                    s += " warp { turbulence " + VecText(w.turbulence) + " octaves " +
                         std::to_string(w.octaves) + " omega " + PovNumber(w.omega) + " lambda " +
                         PovNumber(w.lambda) + " }";
                    break;
                case K::Repeat: {
                    Vec3 axis{0, 0, 0};
                    axis[w.axis] = w.width;
                    s += " warp { repeat " + VecText(axis) + " offset " + VecText(w.offset) +
                         " flip <" + std::string(w.flip.x < 0 ? "1" : "0") + ", " +
                         (w.flip.y < 0 ? "1" : "0") + ", " + (w.flip.z < 0 ? "1" : "0") + "> }";
                    break;
                }
                case K::BlackHole:
                    // The centre and repeat as POV-Ray's check left them (a second check
                    // changes nothing).
                    s += " warp { black_hole " + VecText(Vec3(w.center)) + ", " +
                         PovNumber(w.radius) + " falloff " + PovNumber(w.falloff) + " strength " +
                         PovNumber(w.strength) + (w.inverse ? " inverse" : "");
                    if (w.uncertain) s += " turbulence " + VecText(w.uncertainty);
                    if (w.repeats) s += " repeat " + VecText(w.repeat);
                    s += " }";
                    break;
            }
        }
        return s;
    }
    static std::string PatternModifiers(const PatternDesc &p) {
        std::string s;
        if (!p.Discrete() && p.kind != PatternDesc::Kind::ImageMap &&
            p.kind != PatternDesc::Kind::Average) {
            s += std::string(" ") + kWaveNames[int(p.wave)] + "_wave";
            if (p.wave == PatternDesc::Wave::Poly) s += " " + PovNumber(p.exponent);
            s += " frequency " + PovNumber(p.frequency) + " phase " + PovNumber(p.phase);
        }
        const PatternDesc def;
        if (p.turbulence.x != 0 || p.turbulence.y != 0 || p.turbulence.z != 0 ||
            p.kind == PatternDesc::Kind::Agate)
            s += " turbulence " + VecText(p.turbulence) + " octaves " + std::to_string(p.octaves) +
                 " omega " + PovNumber(p.omega) + " lambda " + PovNumber(p.lambda);
        if (p.kind == PatternDesc::Kind::Agate) s += " agate_turb " + PovNumber(p.agateTurbulence);
        if (p.kind == PatternDesc::Kind::Crackle) {
            s += " form " + VecText(p.crackleForm) + " metric " + PovNumber(p.crackleMetric);
            if (p.crackleOffset != 0) s += " offset " + PovNumber(p.crackleOffset);
            if (p.crackleSolid) s += " solid";
        }
        if (p.kind == PatternDesc::Kind::Quilted)
            s += " control0 " + PovNumber(p.control0) + " control1 " + PovNumber(p.control1);
        if (p.noiseGenerator != def.noiseGenerator)
            s += " noise_generator " + std::to_string(p.noiseGenerator);
        return s;
    }
    std::string NormalText(const NormalDesc &n) const { return "normal { " + NormalBody(n) + " }"; }
    std::string NormalBody(const NormalDesc &n) const {
        using F = NormalDesc::Form;
        std::string s;
        const bool bump = n.pattern.kind == PatternDesc::Kind::ImageMap && n.pattern.image;
        s += n.form == F::Bumps      ? std::string("bumps")
             : n.form == F::Dents    ? std::string("dents")
             : n.form == F::Wrinkles ? std::string("wrinkles")
             : bump                  ? "bump_map " + ImageMapText(*n.pattern.image)
                                     : PatternText(n.pattern);
        // A discrete pattern's normals follow it, one a cell; a normal map is a modifier.
        // An entry that perturbs nothing is bumps of size 0 (POV-Ray wants a pattern).
        const bool cells = n.pattern.Discrete() && !n.normalMap.empty();
        auto entry = [&](const NormalMapEntry &e) {
            return e.normal ? NormalBody(*e.normal) : std::string("bumps 0");
        };
        if (cells)
            for (size_t i = 0; i < n.normalMap.size(); ++i)
                s += (i ? ", normal { " : " normal { ") + entry(n.normalMap[i]) + " }";
        s += ", " + PovNumber(n.amount);
        if (!cells && !n.normalMap.empty()) {
            s += " normal_map {";
            for (const NormalMapEntry &e : n.normalMap)
                s += " [" + PovNumber(e.value) + " " + entry(e) + "]";
            s += " }";
        }
        if (n.form == F::Slope)
            s += PatternModifiers(n.pattern);
        else if (n.pattern.noiseGenerator != PatternDesc{}.noiseGenerator)
            s += " noise_generator " + std::to_string(n.pattern.noiseGenerator);
        s += " accuracy " + PovNumber(n.accuracy);
        if (!n.slopeMap.empty()) {
            s += " slope_map {";
            for (const SlopeMapEntry &e : n.slopeMap)
                s += " [" + PovNumber(e.value) + " <" + PovNumber(e.height) + ", " +
                     PovNumber(e.slope) + ">]";
            s += " }";
        }
        s += WarpsText(n.pattern);
        if (!n.objectFromPattern.IsIdentity()) s += " " + MatrixText(n.objectFromPattern);
        return s;
    }
    std::string LayerText(const Material &m) const { return "texture { " + LayerBody(m) + " }"; }
    // What goes inside texture { }: a plain texture's pigment, normal and finish, or a
    // patterned texture.
    std::string LayerBody(const Material &m) const {
        if (m.textureMap) return PatternedBody(*m.textureMap);
        return PigmentText(m) + (m.normal ? " " + NormalText(*m.normal) : "") + " " + FinishText(m);
    }
    // A patterned texture: its textures are written in its pattern's space (natively their
    // patterns include its transform). A texture in it with layers keeps its top one.
    std::string PatternedBody(const TextureMapDesc &map) const {
        const Transform outerInverse = map.objectFromPattern.Inverse();
        auto inner = [&](const Material &t) {
            Material own = t;
            MovePatterns(own, outerInverse);
            return (own.under.empty() ? "" : "/* warning: its layers left out */ ") +
                   LayerBody(own);
        };
        const PatternDesc &p = map.pattern;
        std::string s;
        if (map.average) {
            s = "average texture_map {";
            for (size_t i = 0; i < map.textures.size(); ++i)
                s += " [" + PovNumber(map.values[i]) + " " + inner(map.textures[i]) + "]";
            s += " }";
        } else if (p.kind == PatternDesc::Kind::ImageMap && p.image) {
            // material_map { file ... texture { } ... }: the textures inside the image's block.
            std::string image = ImageMapText(*p.image);
            image.pop_back();  // its '}'
            s = "material_map " + image;
            for (const Material &t : map.textures) s += "texture { " + inner(t) + " } ";
            s += "}";
        } else if (p.Discrete()) {
            s = PatternText(p);
            for (const Material &t : map.textures) s += " texture { " + inner(t) + " }";
            if (p.kind == PatternDesc::Kind::Brick)
                s += " brick_size " + VecText(p.brickSize) + " mortar " +
                     PovNumber(p.mortar + 2e-10);
        } else {
            s = PatternText(p) + " texture_map {";
            for (size_t i = 0; i < map.textures.size(); ++i)
                s += " [" + PovNumber(map.values[i]) + " " + inner(map.textures[i]) + "]";
            s += " }";
        }
        if (!map.average && p.kind != PatternDesc::Kind::ImageMap) s += PatternModifiers(p);
        s += WarpsText(p);
        if (!map.objectFromPattern.IsIdentity()) s += " " + MatrixText(map.objectFromPattern);
        return s;
    }
    // A layered texture: POV-Ray puts each texture on top of the ones before it.
    std::string TextureText(const Material &m) const {
        std::string s;
        for (size_t i = m.under.size(); i-- > 0;) s += LayerText(m.under[i]) + " ";
        return s + LayerText(m);
    }
    static std::string InteriorText(const Material &m) {
        const Material def;
        if (m.ior == def.ior && m.fadeDistance == def.fadeDistance &&
            m.fadePower == def.fadePower && m.fadeColor == def.fadeColor &&
            m.caustics == def.caustics)
            return "";
        return "interior { ior " + PovNumber(m.ior) + " fade_distance " +
               PovNumber(m.fadeDistance) + " fade_power " + PovNumber(m.fadePower) +
               " fade_color " + RgbText(m.fadeColor) +
               (m.caustics != 0 ? " caustics " + PovNumber(m.caustics) : "") + " }";
    }

    // The count of wave sources the scene's ripples and waves sum: one for the whole scene in
    // POV-Ray (global_settings { number_of_waves }).
    int NumberOfWaves() const {
        std::optional<int> waves;
        auto look = [&](const PatternDesc &p, const FileLoc &loc) {
            using K = PatternDesc::Kind;
            if (p.kind != K::Ripples && p.kind != K::Waves) return;
            if (waves && *waves != p.waves)
                throw SceneError(loc,
                                 "cannot export to POV-Ray 3.7 exactly: its ripples and waves "
                                 "share one number_of_waves, and this scene's patterns use " +
                                     std::to_string(*waves) + " and " + std::to_string(p.waves));
            waves = p.waves;
        };
        std::function<void(const ObjectDesc &)> object = [&](const ObjectDesc &o) {
            if (o.material)
                ForEachPattern(*o.material, [&](const PatternDesc &p) { look(p, o.loc); });
            if (const auto *csg = std::get_if<CsgDesc>(&o.shape))
                for (const ObjectDesc &c : csg->children) object(c);
        };
        for (const ObjectDesc &o : scene_.objects) object(o);
        for (const auto &[name, m] : scene_.materials)
            ForEachPattern(m, [&](const PatternDesc &p) { look(p, scene_.camera.loc); });
        if (scene_.skySphere)
            for (const SkyPigment &l : scene_.skySphere->layers)
                if (l.pattern)
                    ForEachPattern(*l.pattern,
                                   [&](const PatternDesc &p) { look(p, scene_.camera.loc); });
        return waves.value_or(PatternDesc{}.waves);
    }

    void Header() {
        using Mode = PovExportOptions::Mode;
        static const char *kModeNames[] = {"beauty", "depth", "normal", "mask"};
        out_ << "// Exported by zeroset from "
             << CommentSafe(scene_.path.empty() ? "<memory>" : scene_.path) << " ("
             << kModeNames[int(opt_.mode)] << " image)\n";
        // A beauty image keeps the scene's opacity and gamma rules (an older scene's, from
        // before 3.7, with its gamma switched off where it named no assumed_gamma); geometry
        // images are linear.
        const bool beauty = opt_.mode == Mode::Beauty;
        const RenderSettings &st = scene_.settings;
        // Antialiasing is a command-line option in POV-Ray, not part of the scene.
        if (const AdaptiveAntialias &aa = st.adaptive; beauty && aa.On())
            out_ << "// Render with POV-Ray's antialiasing as the scene asks: +A"
                 << PovNumber(aa.threshold) << " +AM" << aa.method << " +R" << aa.depth
                 << (aa.jitter > 0 ? " +J" + PovNumber(aa.jitter) : std::string(" -J"))
                 << " Antialias_Gamma=" << PovNumber(aa.gamma) << "\n";
        out_ << (beauty && st.legacyOpacity ? "#version 3.62;\n\n" : "#version 3.7;\n\n");
        const RGB amb = scene_.ambientLight;
        out_ << "global_settings {\n";
        if (!beauty)
            Line(1, "assumed_gamma 1.0");
        else if (!st.gammaOff)
            Line(1, "assumed_gamma " + PovNumber(st.workingGamma));
        Line(1, "ambient_light " + RgbText(amb));
        Line(1, "max_trace_level " + std::to_string(std::max(1, scene_.settings.maxDepth)));
        // POV-Ray stops tracing rays whose weight falls below adc_bailout (its default 1/255);
        // natively the default is 0, every ray.
        Line(1, "adc_bailout " + PovNumber(scene_.settings.adcBailout));
        if (!(st.iridWavelength == RenderSettings{}.iridWavelength))
            Line(1, "irid_wavelength " + RgbText(st.iridWavelength));
        if (const int waves = NumberOfWaves(); waves != PatternDesc{}.waves)
            Line(1, "number_of_waves " + std::to_string(waves));
        out_ << "}\n\n";
        DeclareFunctions();
        if (declaredFunctions_ > 0) out_ << "\n";

        if (opt_.mode == Mode::Beauty) {
            out_ << "background { " << RgbText(scene_.background) << " }\n";
            if (const auto &sky = scene_.skySphere) {
                out_ << "sky_sphere {";
                for (const SkyPigment &l : sky->layers) {
                    Material m;
                    m.color = l.color.rgb;
                    m.filter = l.color.filter;
                    m.transmit = l.color.transmit;
                    m.pigment = l.pattern;
                    out_ << " " << PigmentText(m);
                }
                out_ << " emission " << RgbText(sky->emission) << " }\n";
            }
            for (const FogDesc &f : scene_.fogs) {
                out_ << "fog { fog_type " << f.type << " distance " << PovNumber(f.distance)
                     << " color " << ColorFTText(f.color);
                if (f.turbulence.x != 0 || f.turbulence.y != 0 || f.turbulence.z != 0)
                    out_ << " turbulence " << VecText(f.turbulence) << " turb_depth "
                         << PovNumber(f.turbDepth) << " octaves " << f.octaves << " omega "
                         << PovNumber(f.omega) << " lambda " << PovNumber(f.lambda);
                if (f.type == 2)
                    out_ << " fog_offset " << PovNumber(f.offset) << " fog_alt " << PovNumber(f.alt)
                         << " up " << VecText(f.up);
                out_ << " }\n";
            }
            for (const RainbowDesc &rb : scene_.rainbows) {
                out_ << "rainbow { angle " << PovNumber(rb.angle) << " width "
                     << PovNumber(rb.width) << " distance " << PovNumber(rb.distance)
                     << " direction " << VecText(rb.direction) << " up " << VecText(rb.up);
                if (rb.jitter != 0) out_ << " jitter " << PovNumber(rb.jitter);
                // The defaults are POV-Ray's unconverted 180: written only where given.
                if (rb.arcAngle != kRainbowNoArc) out_ << " arc_angle " << PovNumber(rb.arcAngle);
                if (rb.falloffAngle != kRainbowNoArc)
                    out_ << " falloff_angle " << PovNumber(rb.falloffAngle);
                out_ << " color_map {";
                for (const ColorMapEntry &e : rb.colorMap)
                    out_ << " [" << PovNumber(e.value) << " " << ColorFTText(e.color) << "]";
                out_ << " } }\n";
            }
            if (scene_.noiseGenerator != 2 && !scene_.fogs.empty())
                out_ << "global_settings { noise_generator " << scene_.noiseGenerator << " }\n";
            out_ << "// The native default material.\n";
            out_ << "#default { " << LayerText(Material{}) << " }\n";
            return;
        }
        for (double d : opt_.depthFog.distance)
            if (opt_.mode == Mode::Depth && !(d > 0 && std::isfinite(d)))
                throw SceneError(scene_.camera.loc,
                                 "the depth fog distances must be positive and finite");
        // Objects without a texture get the default one (after all their transforms).
        const PovGeometrySdl g = PovGeometryEncoding(opt_.mode, opt_.depthFog);
        out_ << "// Geometry image (" << kModeNames[int(opt_.mode)]
             << "): every object's texture encodes a geometry value.\n"
             << g.prologue << "\n"
             << g.epilogue;
    }

    void Camera(const CameraDesc &cam) {
        const FileLoc &loc = cam.loc;
        CheckFinite(cam.location, loc, "camera location");
        CheckFinite(cam.direction, loc, "camera direction");
        CheckFinite(cam.up, loc, "camera up");
        CheckFinite(cam.sky, loc, "camera sky");
        if (cam.right) CheckFinite(*cam.right, loc, "camera right");
        if (cam.lookAt) CheckFinite(*cam.lookAt, loc, "camera look_at");
        if (cam.angle) {
            CheckFinite(*cam.angle, loc, "camera angle");
            // Parse_Camera rejects these outright.
            if (*cam.angle < 0 || *cam.angle >= 180)
                throw SceneError(loc, "camera angle must be in [0, 180) for POV-Ray (got " +
                                          PovNumber(*cam.angle) + ")");
        }
        if (opt_.width <= 0 || opt_.height <= 0)
            throw SceneError(loc, "export image size must be positive");
        out_ << "\ncamera {\n";
        if (cam.type == CameraDesc::Type::Orthographic)
            Line(1, "orthographic");
        else
            Line(1, "perspective");
        // POV-Ray 3.5+ applies these in a fixed order whatever the order written; this one
        // matches it: vectors, then angle (rescales direction), then look_at (turns the frame).
        Line(1, "location " + VecText(cam.location));
        Line(1, "direction " + VecText(cam.direction));
        // An orthographic camera given neither right nor up (nor an angle) has both scaled by
        // |look_at - location| / |direction| to match the perspective view; since this export
        // always writes right and up, which turns that rule off in POV-Ray, write them scaled.
        double orthoScale = 1;
        if (cam.type == CameraDesc::Type::Orthographic && !cam.angle && !cam.right &&
            cam.up == Vec3(0, 1, 0)) {
            const double k1 = Distance(cam.lookAt.value_or(Point3(0, 0, 1)), cam.location);
            const double k2 = Length(cam.direction);
            if (k1 > 1e-10 && k2 > 1e-10) orthoScale = k1 / k2;
        }
        if (cam.right)
            Line(1, "right " + VecText(*cam.right));
        else if (orthoScale != 1)
            Line(1, "right x*" + PovNumber(orthoScale) + "*" + std::to_string(opt_.width) + "/" +
                        std::to_string(opt_.height) + "  // square pixels, orthographic scale");
        else
            Line(1, "right x*" + std::to_string(opt_.width) + "/" + std::to_string(opt_.height) +
                        "  // square pixels");
        Line(1, "up " + VecText(cam.up * orthoScale));
        Line(1, "sky " + VecText(cam.sky));
        if (cam.angle) Line(1, "angle " + PovNumber(*cam.angle));
        if (!cam.lookAt) {
            // look_at would make them perpendicular; without it POV-Ray only warns.
            const Vec3 r = cam.right.value_or(Vec3(double(opt_.width) / opt_.height, 0, 0));
            const double eps = 1e-10;  // POV-Ray's EPSILON in Parse_Camera
            if (std::abs(Dot(r, cam.up)) > eps || std::abs(Dot(r, cam.direction)) > eps ||
                std::abs(Dot(cam.up, cam.direction)) > eps)
                Line(1,
                     "// note: direction, right and up are not perpendicular (POV-Ray warns; "
                     "the image is still the same)");
        }
        if (cam.lookAt) {
            const Vec3 d = *cam.lookAt - cam.location;
            if (LengthSquared(d) < 1e-10)
                throw SceneError(loc, "camera location and look_at must differ (POV-Ray errors)");
            // POV-Ray warns and keeps the given right when sky is parallel to the view.
            if (LengthSquared(Cross(cam.sky, Normalize(d))) < 1e-20)
                Inexact(loc, "camera sky is parallel to the viewing direction", 1);
            Line(1, "look_at " + VecText(*cam.lookAt));
        }
        out_ << "}\n";
    }

    void Lights() {
        if (opt_.mode != PovExportOptions::Mode::Beauty) {
            if (!scene_.lights.empty())
                out_ << "\n// " << scene_.lights.size()
                     << " light(s) omitted: geometry images are emitted, not lit.\n";
            return;
        }
        for (const LightDesc &l : scene_.lights) {
            CheckFinite(l.position, l.loc, "light position");
            out_ << "// light from " << CommentSafe(LocText(l.loc)) << "\n";
            out_ << "light_source { " << VecText(l.position) << " " << RgbText(l.color);
            using Type = LightDesc::Type;
            if (l.type == Type::Spot) out_ << " spotlight";
            if (l.type == Type::Cylinder) out_ << " cylinder";
            if (l.type != Type::Point)
                out_ << " radius " << PovNumber(l.radius) << " falloff " << PovNumber(l.falloff)
                     << " tightness " << PovNumber(l.tightness);
            if (l.parallel) out_ << " parallel";
            if (l.type != Type::Point || l.parallel) out_ << " point_at " << VecText(l.pointAt);
            if (l.shadowless) out_ << " shadowless";
            if (l.fadePower != 0 || l.fadeDistance != 0)
                out_ << " fade_distance " << PovNumber(l.fadeDistance) << " fade_power "
                     << PovNumber(l.fadePower);
            if (l.size1 > 0 && l.size2 > 0) {
                out_ << " area_light " << VecText(l.axis1) << ", " << VecText(l.axis2) << ", "
                     << l.size1 << ", " << l.size2 << " adaptive " << l.adaptive;
                if (l.jitter) out_ << " jitter";
                if (l.circular) out_ << " circular";
                if (l.orient) out_ << " orient";
            }
            out_ << " }\n";
        }
    }

    void Transforms(const TransformDesc &t, int indent) {
        for (const TransformOp &op : t.ops) {
            switch (op.kind) {
                case TransformOp::Kind::Translate:
                    CheckFinite(op.v, op.loc, "translate");
                    Line(indent, "translate " + VecText(op.v));
                    break;
                case TransformOp::Kind::Rotate:
                    CheckFinite(op.v, op.loc, "rotate");
                    Line(indent, "rotate " + VecText(op.v));
                    break;
                case TransformOp::Kind::Scale:
                    CheckFinite(op.v, op.loc, "scale");
                    // POV-Ray silently replaces a zero scale component by 1.
                    if (op.v.x == 0 || op.v.y == 0 || op.v.z == 0)
                        throw SceneError(op.loc, "scale by zero");
                    Line(indent, "scale " + VecText(op.v));
                    break;
                case TransformOp::Kind::Matrix: {
                    if (!(std::abs(Det3(op.m)) > 0)) throw SceneError(op.loc, "singular matrix");
                    std::string s = "matrix <";
                    for (int i = 0; i < 12; ++i) {
                        CheckFinite(op.m[i], op.loc, "matrix entry");
                        s += PovNumber(op.m[i]);
                        if (i < 11) s += (i % 3 == 2) ? ",  " : ", ";
                    }
                    Line(indent, s + ">");
                    break;
                }
            }
        }
    }

    void Object(const ObjectDesc &obj, const Context &ctxIn, bool topLevel) {
        if (const auto *q = std::get_if<QuadricDesc>(&obj.shape); q && q->slab)
            return Object(WithoutSlab(obj, *q), ctxIn, topLevel);
        Context ctx = ctxIn;
        for (const TransformOp &op : obj.transform.ops) ctx.scale *= Stretch(op);
        const int in = ctx.indent;
        std::string comment = std::string("// ") + KindName(obj.shape);
        if (!obj.name.empty()) comment += " \"" + CommentSafe(obj.name) + "\"";
        comment += " from " + CommentSafe(LocText(obj.loc));
        if (const auto *q = std::get_if<QuadricDesc>(&obj.shape); q && q->form != "quadric")
            comment += " (written as " + CommentSafe(q->form) + ")";
        if (const auto *p = std::get_if<PolyDesc>(&obj.shape); p && !p->expression.empty())
            comment += ": " + CommentSafe(p->expression);
        Line(in, comment);

        bool keepsBound = false;  // POV-Ray keeps (does not remove) a manual bound on this kind
        std::visit(
            [&](const auto &s) {
                using T = std::decay_t<decltype(s)>;
                // Link_To_Frame spares polys and CSG (a difference is a CSGIntersection).
                keepsBound = std::is_same_v<T, PolyDesc> || std::is_same_v<T, CsgDesc>;
                Shape(s, obj, ctx);
            },
            obj.shape);

        const int body = in + 1;
        if (obj.inverse) Line(body, "inverse");
        if (obj.noImage) Line(body, "no_image");
        if (obj.noReflection) Line(body, "no_reflection");
        if (obj.noShadow) Line(body, "no_shadow");
        if (obj.doubleIlluminate) Line(body, "double_illuminate");

        // Restrictions are in the object's own space: written before its transforms.
        const bool rayBound = obj.boundedBy && obj.boundMode == ObjectDesc::BoundMode::Ray;
        Context sub;  // restrictions: exposed, untextured, one level in
        sub.indent = body + 1;
        sub.exposed = true;
        sub.textured = false;
        sub.scale = ctx.scale;
        if (rayBound) {
            // POV-Ray's own rule, written as it is.
            Line(body, "bounded_by {");
            Object(*obj.boundedBy, sub, false);
            Line(body, "}");
        }
        if ((obj.boundedBy && !rayBound) || obj.clippedBy) {
            Line(body, "clipped_by {");
            if (obj.boundedBy && !rayBound) Object(*obj.boundedBy, sub, false);
            if (obj.clippedBy) Object(*obj.clippedBy, sub, false);
            Line(body, "}");
            // bounded_by alone may let parts of infinite surfaces show; linked to the clip it
            // is exact. At top level POV-Ray drops (with a warning) manual bounds of kinds it
            // bounds well itself, so there the clip alone is written: same image.
            if (obj.boundedBy && !rayBound && (keepsBound || !topLevel))
                Line(body, "bounded_by { clipped_by }");
        }
        // The texture before the transforms: its pattern moves with the object (natively a
        // pattern is fixed to the object's own space).
        if (ctx.textured && obj.material) {
            if (!obj.materialName.empty())
                Line(body, "// material " + CommentSafe(obj.materialName));
            Line(body, TextureText(*obj.material));
            if (const auto &back = obj.material->inside)  // a texture's contents
                Line(body, "interior_texture" + LayerText(*back).substr(std::strlen("texture")));
            if (const std::string in = InteriorText(*obj.material); !in.empty()) Line(body, in);
        }
        Transforms(obj.transform, body);
        Line(in, "}");
    }

    void Shape(const SphereDesc &s, const ObjectDesc &obj, const Context &ctx) {
        CheckFinite(s.center, obj.loc, "sphere centre");
        if (!(s.radius > 0)) throw SceneError(obj.loc, "sphere radius must be positive");
        Line(ctx.indent, "sphere {");
        Line(ctx.indent + 1, VecText(s.center) + ", " + PovNumber(s.radius));
    }

    void Shape(const PlaneDesc &p, const ObjectDesc &obj, const Context &ctx) {
        CheckFinite(p.normal, obj.loc, "plane normal");
        CheckFinite(p.distance, obj.loc, "plane distance");
        double len = Length(p.normal);
        if (!(len > 1e-5)) throw SceneError(obj.loc, "degenerate plane normal");
        Line(ctx.indent, "plane {");
        // POV-Ray normalises the normal but keeps the distance; normal·p = distance means
        // n̂·p = distance/|n|.
        if (len == 1)
            Line(ctx.indent + 1, VecText(p.normal) + ", " + PovNumber(p.distance));
        else
            Line(ctx.indent + 1, VecText(p.normal / len) + ", " + PovNumber(p.distance / len));
    }

    void Shape(const BoxDesc &b, const ObjectDesc &obj, const Context &ctx) {
        CheckFinite(b.corner1, obj.loc, "box corner");
        CheckFinite(b.corner2, obj.loc, "box corner");
        Line(ctx.indent, "box {");
        Line(ctx.indent + 1, VecText(b.corner1) + ", " + VecText(b.corner2));
    }

    void Shape(const QuadricDesc &q, const ObjectDesc &obj, const Context &ctx) {
        for (double c : q.coef) CheckFinite(c, obj.loc, "quadric coefficient");
        const auto &c = q.coef;
        Line(ctx.indent, "quadric {");
        Line(ctx.indent + 1, VecText({c[0], c[1], c[2]}) + ",  // x², y², z²");
        Line(ctx.indent + 1, VecText({c[3], c[4], c[5]}) + ",  // xy, xz, yz");
        Line(ctx.indent + 1, VecText({c[6], c[7], c[8]}) + ",  // x, y, z");
        Line(ctx.indent + 1, PovNumber(c[9]));
    }

    void Shape(const TorusDesc &t, const ObjectDesc &obj, const Context &ctx) {
        CheckFinite(t.major, obj.loc, "torus radius");
        CheckFinite(t.minor, obj.loc, "torus radius");
        if (!(t.major > 0 && t.minor > 0))
            throw SceneError(obj.loc, "torus radii must be positive");
        const double R = t.major, r = t.minor;
        const int in = ctx.indent;
        const bool spindle = r > R;
        // POV-Ray 3.7.0's torus draws both sheets of a spindle torus, but its normal on the
        // inner sheet is wrong and its inside test knows only the outer sheet. Where neither
        // can show (a plain visible object seen from outside), it is exact.
        if (!spindle || (t.sheets == TorusDesc::Sheets::Both && !ctx.exposed)) {
            Line(in, "torus {");
            Line(in + 1,
                 PovNumber(R) + ", " + PovNumber(r) + (spindle ? "  // spindle: both sheets" : ""));
            if (obj.povSturm.value_or(false)) Line(in + 1, "sturm");  // as the original had it
            return;
        }
        // An isosurface of a 1-Lipschitz function: the distance to the nearest (outer sheet) or
        // farthest (inner sheet) point of the core circle, minus r. A max of distances is
        // 1-Lipschitz too, so max_gradient 1 is a true bound everywhere, in object units
        // (POV-Ray measures the gradient along the object-space ray).
        const std::string R_ = PovNumber(R), r_ = PovNumber(r);
        const std::string rho = "sqrt(x*x + z*z)";
        const std::string dNear =
            "sqrt((" + rho + " - " + R_ + ")*(" + rho + " - " + R_ + ") + y*y)";
        const std::string dFar =
            "sqrt((" + rho + " + " + R_ + ")*(" + rho + " + " + R_ + ") + y*y)";
        std::string fn, which;
        Vec3 half;
        const double margin = 1.01;  // keep the container off the surface (no tangent caps)
        switch (t.sheets) {
            case TorusDesc::Sheets::Outer:
                fn = dNear + " - " + r_;
                which = "outer sheet";
                half = Vec3(R + r, r, R + r) * margin;
                break;
            case TorusDesc::Sheets::Inner:
                fn = dFar + " - " + r_;
                which = "inner sheet (lemon)";
                half = Vec3(r - R, std::sqrt(r * r - R * R), r - R) * margin;
                break;
            case TorusDesc::Sheets::Both:
                fn = "max(" + dNear + " - " + r_ + ", " + r_ + " - " + dFar + ")";
                which = "both sheets, inside between them";
                half = Vec3(R + r, r, R + r) * margin;
                break;
        }
        // Hits are found to `accuracy` world units (POV-Ray bisects in world t).
        const double accuracy = 1e-6 * (R + r) * ctx.scale;
        Line(in, "// spindle torus " + R_ + ", " + r_ + ", " + which +
                     ": no 3.7.0 primitive, isosurface of a distance function");
        Line(in, "isosurface {");
        Line(in + 1, "function { " + fn + " }");
        Line(in + 1, "contained_by { box { " + VecText(-half) + ", " + VecText(half) + " } }");
        Line(in + 1, "accuracy " + PovNumber(accuracy));
        Line(in + 1, "max_gradient 1.01  // the function is 1-Lipschitz; 1% for rounding");
        if (ctx.exposed || t.sheets == TorusDesc::Sheets::Both) Line(in + 1, "all_intersections");
    }

    void Shape(const PolyDesc &p, const ObjectDesc &obj, const Context &ctx) {
        if (p.degree > 35) throw SceneError(obj.loc, "POV-Ray polys have degree at most 35");
        const int n = std::max(2, p.degree);  // poly needs order >= 2; zero tops are exact
        std::vector<double> coef(size_t(PovPolyCoefficientCount(n)), 0.0);
        for (const Monomial &m : p.terms) {
            CheckFinite(m.c, obj.loc, "poly coefficient");
            if (m.i < 0 || m.j < 0 || m.k < 0 || m.i + m.j + m.k > n)
                throw SceneError(obj.loc, "poly term exceeds the degree");
            coef[size_t(PovPolyIndex(n, m.i, m.j, m.k))] += m.c;
        }
        const int in = ctx.indent;
        std::string open;
        if (n == 3)
            open = "cubic {";
        else if (n == 4)
            open = "quartic {";
        else
            open = "poly {";
        Line(in, open);
        if (n != 3 && n != 4) Line(in + 1, std::to_string(n) + ",");
        // One line per power of x (per power of x and y above degree 4), each named, so the
        // order can be checked by eye.
        Line(in + 1, "<");
        int idx = 0;
        const int total = PovPolyCoefficientCount(n);
        for (int i = n; i >= 0; --i) {
            std::string row;
            for (int j = n - i; j >= 0; --j) {
                for (int k = n - i - j; k >= 0; --k, ++idx) {
                    row += PovNumber(coef[size_t(idx)]);
                    if (idx + 1 < total) row += ", ";
                }
                if (n > 4) {
                    Line(in + 2, row + " // x^" + std::to_string(i) + " y^" + std::to_string(j));
                    row.clear();
                }
            }
            if (n <= 4) Line(in + 2, row + " // x^" + std::to_string(i));
        }
        Line(in + 1, ">");
        // Sturm sequences are more robust than POV-Ray's closed-form cubic/quartic solver
        // (degree 5 and up always use them); a scene read from POV-Ray keeps its own choice.
        if (obj.povSturm ? *obj.povSturm : (n == 3 || n == 4)) Line(in + 1, "sturm");
    }

    // The superquadric family: exporters/pov/superquadric_export.cpp.
    void Shape(const SuperellipsoidDesc &d, const ObjectDesc &obj, const Context &ctx) {
        Lines(PovSuperellipsoid(d, obj.loc, {ctx.scale, ctx.exposed}), ctx.indent);
    }
    void Shape(const RatioquadricDesc &d, const ObjectDesc &obj, const Context &ctx) {
        Lines(PovRatioquadric(d, obj.loc, {ctx.scale, ctx.exposed}), ctx.indent);
    }
    void Shape(const IsosurfaceDesc &d, const ObjectDesc &obj, const Context &ctx) {
        Lines(PovIsosurface(d, obj.loc, {ctx.scale, ctx.exposed}), ctx.indent);
    }
    void Lines(const PovLines &lines, int indent) {
        for (const auto &[in, text] : lines) Line(indent + in, text);
    }
    void Shape(const BlobDesc &b, const ObjectDesc &obj, const Context &ctx) {
        out_ << ExportBlobPov(b, obj.loc, ctx.indent, ctx.scale, ctx.exposed, blobIds_++,
                              obj.povSturm.value_or(true),
                              // A geometry image's encoding is the object's texture alone.
                              opt_.mode == PovExportOptions::Mode::Beauty
                                  ? std::function<std::string(const Material &)>(
                                        [&](const Material &m) { return TextureText(m); })
                                  : nullptr);
    }
    void Shape(const BlobTreeDesc &b, const ObjectDesc &obj, const Context &ctx) {
        out_ << ExportBlobTreePov(b, obj.loc, ctx.indent, ctx.scale, ctx.exposed, blobIds_++);
    }
    // mesh2 with the same vertices, faces and (when given) per-vertex normals. inside_vector +z
    // is the parity direction zeroset's mesh uses for inside tests (core/shapes/mesh.h).
    void Shape(const MeshDesc &m, const ObjectDesc &, const Context &ctx) {
        const MeshData &d = *m.data;
        const int in = ctx.indent;
        Line(in, "mesh2 {" + (m.file.empty() ? std::string() : "  // " + CommentSafe(m.file)));
        Line(in + 1, "vertex_vectors { " + std::to_string(d.vertices.size()));
        for (const Point3 &v : d.vertices) Line(in + 2, ", " + VecText(v));
        Line(in + 1, "}");
        if (!d.normals.empty()) {
            Line(in + 1, "normal_vectors { " + std::to_string(d.normals.size()));
            for (const Normal3 &n : d.normals) Line(in + 2, ", " + VecText(n));
            Line(in + 1, "}");
        }
        // Texture coordinates per corner: three uv vectors a triangle, indexed in turn.
        const bool uvs = d.uvs.size() == d.triangles.size() && !d.uvs.empty();
        if (uvs) {
            Line(in + 1, "uv_vectors { " + std::to_string(3 * d.uvs.size()));
            for (const auto &uv : d.uvs)
                for (int k = 0; k < 3; ++k)
                    Line(in + 2,
                         ", <" + PovNumber(uv[2 * k]) + ", " + PovNumber(uv[2 * k + 1]) + ">");
            Line(in + 1, "}");
        }
        Line(in + 1, "face_indices { " + std::to_string(d.triangles.size()));
        for (const auto &t : d.triangles)
            Line(in + 2, ", <" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                             std::to_string(t[2]) + ">");
        Line(in + 1, "}");
        if (uvs) {
            Line(in + 1, "uv_indices { " + std::to_string(d.uvs.size()));
            for (size_t k = 0; k < d.uvs.size(); ++k)
                Line(in + 2, ", <" + std::to_string(3 * k) + ", " + std::to_string(3 * k + 1) +
                                 ", " + std::to_string(3 * k + 2) + ">");
            Line(in + 1, "}");
        }
        Line(in + 1, "inside_vector <0, 0, 1>");
    }

    void Shape(const CsgDesc &c, const ObjectDesc &obj, const Context &ctx) {
        if (c.children.empty()) throw SceneError(obj.loc, "CSG without children");
        Line(ctx.indent, std::string(KindName(obj.shape)) + " {");
        // Exact, but POV-Ray warns "Should have at least 2 objects in csg".
        if (c.children.size() < 2) Line(ctx.indent + 1, "// note: a single child (POV-Ray warns)");
        Context sub = ctx;
        sub.indent = ctx.indent + 1;
        sub.exposed = true;
        for (const ObjectDesc &child : c.children) Object(child, sub, false);
    }

    const SceneDesc &scene_;
    const PovExportOptions &opt_;
    std::ostringstream out_;
    // The POV-Ray names of each function pattern's calls (DeclareFunctions).
    std::map<const FunctionPatternDesc *, std::vector<std::string>> functionNames_;
    int declaredFunctions_ = 0;
    std::map<std::pair<const PigmentDesc *, bool>, std::string> declaredSources_;
    int blobIds_ = 0;  // unique names for blob declarations
};

}  // namespace

int PovPolyCoefficientCount(int degree) { return (degree + 1) * (degree + 2) * (degree + 3) / 6; }

// Descending lexicographic order over (i, j, k) with i + j + k <= N: the terms with a larger
// power of x come first (a tetrahedral number of them), then those with the same i and a
// larger j (a triangular number), then the larger k.
int PovPolyIndex(int degree, int i, int j, int k) {
    const int a = degree - i, b = degree - i - j, c = degree - i - j - k;
    return a * (a + 1) * (a + 2) / 6 + b * (b + 1) / 2 + c;
}

std::string ExportPov(const SceneDesc &scene, const PovExportOptions &options) {
    return PovWriter(scene, options).Write();
}

PovGeometrySdl PovGeometryEncoding(PovExportOptions::Mode mode, const DepthFog &fog) {
    using Mode = PovExportOptions::Mode;
    PovGeometrySdl g;
    // Emission only: no light, shadow, ambient_light or reflection reaches the image.
    const std::string emit = "ambient 0 diffuse 0 specular 0 phong 0 reflection 0 emission 1";
    const std::string dark = "ambient 0 diffuse 0 specular 0 phong 0 reflection 0 emission 0";
    switch (mode) {
        case Mode::Beauty:
            return g;
        case Mode::Mask:
            g.pigment = "rgb 1";
            g.finish = emit;
            break;
        case Mode::Depth:
            g.pigment = "rgb 0";
            g.finish = dark;
            break;
        case Mode::Normal:
            // `average` divides by the total weight, hence rgb 3 per channel.
            g.pigment =
                "average pigment_map { [1 slope { x } color_map { [0 rgb 0] [1 rgb <3, 0, 0>] }] "
                "[1 slope { y } color_map { [0 rgb 0] [1 rgb <0, 3, 0>] }] "
                "[1 slope { z } color_map { [0 rgb 0] [1 rgb <0, 0, 3>] }] }";
            g.finish = emit;
            break;
    }
    g.texture = "pigment { " + g.pigment + " } finish { " + g.finish + " }";
    g.prologue = "#default { texture { " + g.texture + " } }";
    g.epilogue = "background { rgb 0 }\n";
    if (mode == Mode::Depth) {
        g.epilogue +=
            "// Depth: channel j = 1 - exp(-d / D_j), d along the camera ray (three fogs).\n";
        static const char *kColors[] = {"<1, 0, 0>", "<0, 1, 0>", "<0, 0, 1>"};
        for (int j = 0; j < 3; ++j)
            g.epilogue += "fog { fog_type 1 distance " + PovNumber(fog.distance[j]) +
                          " color rgb " + kColors[j] + " }\n";
    }
    return g;
}

}  // namespace zs
