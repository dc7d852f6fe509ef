// Writes a SceneDesc as the native YAML format (docs/scene-format.md). The text is built as a small
// YAML tree first, so that each map or list is printed in flow style (`[0, 1, 2]`) when it fits on
// its line and in block style otherwise. Every value is written the way the importer
// (importers/native) reads it back exactly; where a named form (a cylinder, a supertorus) would not
// reproduce the stored numbers bit for bit, the general form is written and a comment says so.
#include "exporters/native/native_exporter.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <optional>
#include <utility>
#include <variant>
#include <vector>

#include "core/format.h"
#include "core/model/superquadric_expr.h"
#include "core/poly/poly3.h"

namespace zs {
namespace {

constexpr size_t kLineWidth = 100;

// ---- a YAML tree, printed flow or block by width ------------------------------------------------

struct Entry;

struct Node {
    enum class Kind { Scalar, Seq, Map };
    Kind kind = Kind::Scalar;
    std::string scalar;          // Scalar: the text as printed (quoted already where needed)
    std::vector<Entry> entries;  // Seq: the keys are empty
    bool block = false;          // always block style (the scene's sections, objects)
    bool spaced = false;         // a blank line between entries, in block style

    Node &Add(std::string key, Node value, std::vector<std::string> comments = {});
    Node &Push(Node value, std::vector<std::string> comments = {});
};

struct Entry {
    std::string key;
    Node value;
    std::vector<std::string> comments;  // whole lines before the entry, without the '#'
};

Node &Node::Add(std::string key, Node value, std::vector<std::string> comments) {
    entries.push_back({std::move(key), std::move(value), std::move(comments)});
    return *this;
}

Node &Node::Push(Node value, std::vector<std::string> comments) {
    return Add("", std::move(value), std::move(comments));
}

Node Scalar(std::string text) {
    Node n;
    n.scalar = std::move(text);
    return n;
}

Node MapNode(bool block = false) {
    Node n;
    n.kind = Node::Kind::Map;
    n.block = block;
    return n;
}

Node SeqNode(bool block = false) {
    Node n;
    n.kind = Node::Kind::Seq;
    n.block = block;
    return n;
}

// The flow text of `n`, or nullopt when it must be a block (comments inside, forced block style) or
// is already too long for any line.
std::optional<std::string> Flow(const Node &n) {
    if (n.kind == Node::Kind::Scalar) return n.scalar;
    if (n.block) return std::nullopt;
    const bool map = n.kind == Node::Kind::Map;
    std::string s = map ? "{" : "[";
    for (size_t i = 0; i < n.entries.size(); ++i) {
        const Entry &e = n.entries[i];
        if (!e.comments.empty()) return std::nullopt;
        std::optional<std::string> v = Flow(e.value);
        if (!v) return std::nullopt;
        if (i > 0) s += ", ";
        if (map) s += e.key + ": ";
        s += *v;
        if (s.size() > kLineWidth) return std::nullopt;
    }
    return s + (map ? "}" : "]");
}

class Printer {
  public:
    std::string Print(const Node &root) {
        Block(root, 0, "");
        return std::move(out_);
    }

  private:
    static std::string Spaces(size_t n) { return std::string(n, ' '); }

    // The entries of a map or list at `indent`; `lead`, when given, replaces the indentation of
    // the first line (a map that starts on its list item's "- " line).
    void Block(const Node &n, size_t indent, const std::string &lead) {
        for (size_t i = 0; i < n.entries.size(); ++i) {
            const Entry &e = n.entries[i];
            if (n.spaced && i > 0) out_ += "\n";
            for (const std::string &c : e.comments) out_ += Spaces(indent) + "#" + c + "\n";
            const std::string start = i == 0 && !lead.empty() ? lead : Spaces(indent);
            if (n.kind == Node::Kind::Map)
                Value(start + e.key + ":", e.value, indent + 2, false);
            else
                Value(start + "-", e.value, indent + 2, true);
        }
    }

    // `value` after `prefix` ("key:" or "-"): on the same line when it is a scalar or fits in
    // flow style, else as a block at `indent`.
    void Value(const std::string &prefix, const Node &value, size_t indent, bool item) {
        if (value.kind != Node::Kind::Scalar && value.entries.empty()) {
            out_ += prefix + (value.kind == Node::Kind::Seq ? " []\n" : " {}\n");
            return;
        }
        if (value.kind == Node::Kind::Scalar) {
            out_ += prefix + " " + value.scalar + "\n";
            return;
        }
        if (std::optional<std::string> f = Flow(value);
            f && prefix.size() + 1 + f->size() <= kLineWidth) {
            out_ += prefix + " " + *f + "\n";
            return;
        }
        if (item && value.kind == Node::Kind::Map) {
            Block(value, indent, prefix + " ");
            return;
        }
        out_ += prefix + "\n";
        Block(value, indent, "");
    }

    std::string out_;
};

// ---- the same tree as strict JSON --------------------------------------------------------------

// The scalars of the tree are of four kinds, told apart by their first character: quoted
// strings (from Quote, already JSON), numbers (from Num and Int: a digit or '-'), the booleans
// `true`/`false`, and plain words (IsPlainWord, or the writer's own keywords: a letter or '_').
std::string JsonScalar(const std::string &text) {
    if (text.empty()) return "\"\"";
    if (text[0] == '"') return text;  // Quote wrote it as JSON
    if (text == "true" || text == "false") return text;
    if (std::isdigit(static_cast<unsigned char>(text[0])) || text[0] == '-') return text;
    return JsonString(text);
}

// A map or list on one line when it fits and is not a block, else one entry a line indented by
// two; comments are left out (JSON has none).
class JsonPrinter {
  public:
    std::string Print(const Node &root) {
        Value(root, 0, 0);
        return std::move(out_) + "\n";
    }

  private:
    static std::optional<std::string> Flow(const Node &n) {
        if (n.kind == Node::Kind::Scalar) return JsonScalar(n.scalar);
        if (n.block) return std::nullopt;
        const bool map = n.kind == Node::Kind::Map;
        std::string s = map ? "{" : "[";
        for (size_t i = 0; i < n.entries.size(); ++i) {
            std::optional<std::string> v = Flow(n.entries[i].value);
            if (!v) return std::nullopt;
            if (i > 0) s += ", ";
            if (map) s += JsonScalar(n.entries[i].key) + ": ";
            s += *v;
            if (s.size() > kLineWidth) return std::nullopt;
        }
        return s + (map ? "}" : "]");
    }

    // `n` at `indent`, its first line starting after `used` columns (a key, the indentation).
    void Value(const Node &n, size_t indent, size_t used) {
        const bool map = n.kind == Node::Kind::Map;
        if (n.kind == Node::Kind::Scalar) {
            out_ += JsonScalar(n.scalar);  // however long
            return;
        }
        if (std::optional<std::string> f = Flow(n); f && used + f->size() + 1 <= kLineWidth) {
            out_ += *f;
            return;
        }
        if (n.entries.empty()) {
            out_ += map ? "{}" : "[]";
            return;
        }
        out_ += map ? "{\n" : "[\n";
        for (size_t i = 0; i < n.entries.size(); ++i) {
            const std::string key = map ? JsonScalar(n.entries[i].key) + ": " : "";
            out_ += std::string(indent + 2, ' ') + key;
            Value(n.entries[i].value, indent + 2, indent + 2 + key.size());
            out_ += i + 1 < n.entries.size() ? ",\n" : "\n";
        }
        out_ += std::string(indent, ' ') + (map ? "}" : "]");
    }

    std::string out_;
};

// ---- scalars ------------------------------------------------------------------------------------

// Comments are single lines.
std::string OneLine(std::string s) {
    for (char &ch : s)
        if (ch == '\n' || ch == '\r') ch = ' ';
    return s;
}

// Words YAML reads as-is: identifiers, but not those it would take for null or a boolean.
bool IsPlainWord(const std::string &s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    for (char ch : s)
        if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.'))
            return false;
    std::string lower;
    for (char ch : s) lower += char(std::tolower(static_cast<unsigned char>(ch)));
    for (const char *w : {"null", "true", "false", "yes", "no", "on", "off", "y", "n"})
        if (lower == w) return false;
    return true;
}

// A YAML double-quoted string: safe for any text (expressions hold '*', ':', '#', quotes). It is
// written as a JSON string, which YAML reads the same way, so the JSON printer keeps it as it is.
std::string Quote(const std::string &s) { return JsonString(s); }

std::string Text(const std::string &s) { return IsPlainWord(s) ? s : Quote(s); }

Node Str(const std::string &s) { return Scalar(Text(s)); }
Node Int(int v) { return Scalar(std::to_string(v)); }

// ---- the scene ----------------------------------------------------------------------------------

// The importer's formulas for the named quadrics (native_importer.cpp, ReadQuadric), so that a
// named form is written only when it gives back the very same coefficients.
using Coef = std::array<double, 10>;
Coef CylinderCoef(double r) { return {1, 0, 1, 0, 0, 0, 0, 0, 0, -r * r}; }
Coef ConeCoef(double s) { return {1, -s * s, 1, 0, 0, 0, 0, 0, 0, 0}; }
Coef ParaboloidCoef(double a) { return {1, 0, 1, 0, 0, 0, 0, -a, 0, 0}; }
Coef HyperboloidCoef(double a, double b, bool twoSheets) {
    double j = twoSheets ? a * a : -a * a;
    return {1, -(a / b) * (a / b), 1, 0, 0, 0, 0, 0, 0, j};
}

// x and its two neighbours: a square root may land one ulp beside the value that was squared.
std::array<double, 3> Near(double x) {
    return {x, std::nextafter(x, std::numeric_limits<double>::infinity()),
            std::nextafter(x, -std::numeric_limits<double>::infinity())};
}

struct ShapeOut {
    std::string key;
    Node value;
    std::vector<std::string> comments;
};

class Writer {
  public:
    Writer(const SceneDesc &scene, const NativeWriteOptions &opt) : scene_(scene), opt_(opt) {}

    Node Scene() {
        Node root = MapNode(true);
        root.spaced = true;
        std::vector<std::string> header;
        if (!scene_.path.empty()) header = Note("written by zeroset from " + OneLine(scene_.path));
        root.Add("zeroset", Int(1), header);  // the only version there is (Validate checks it)
        root.Add("camera", Camera(scene_.camera));
        Node lights = SeqNode(true);
        for (const LightDesc &l : scene_.lights) lights.Push(Light(l));
        root.Add("lights", std::move(lights));
        root.Add("background", Rgb(scene_.background));
        if (const auto &sky = scene_.skySphere) {
            Node n = MapNode();
            Node layers = SeqNode();
            for (const SkyPigment &l : sky->layers)
                layers.Push(l.pattern ? Pigment(*l.pattern) : ColorFTNode(l.color));
            n.Add("pigments", std::move(layers));
            if (!(sky->emission == RGB{1, 1, 1})) n.Add("emission", Rgb(sky->emission));
            root.Add("sky_sphere", std::move(n));
        }
        if (!scene_.fogs.empty()) {
            Node fogs = SeqNode(true);
            const FogDesc def;
            for (const FogDesc &f : scene_.fogs) {
                Node n = MapNode();
                n.Add("type", Scalar(f.type == 2 ? "ground" : "constant"));
                n.Add("distance", Num(f.distance)).Add("color", ColorFTNode(f.color));
                if (!(f.turbulence == def.turbulence))
                    n.Add("turbulence", Vec(f.turbulence))
                        .Add("turb_depth", Num(f.turbDepth))
                        .Add("octaves", Int(f.octaves))
                        .Add("omega", Num(f.omega))
                        .Add("lambda", Num(f.lambda));
                if (f.type == 2)
                    n.Add("offset", Num(f.offset)).Add("alt", Num(f.alt)).Add("up", Vec(f.up));
                fogs.Push(std::move(n));
            }
            root.Add("fog", std::move(fogs));
        }
        if (!scene_.rainbows.empty()) {
            Node list = SeqNode(true);
            const RainbowDesc def;
            for (const RainbowDesc &rb : scene_.rainbows) {
                Node n = MapNode();
                n.Add("angle", Num(rb.angle)).Add("width", Num(rb.width));
                if (rb.distance != def.distance) n.Add("distance", Num(rb.distance));
                n.Add("direction", Vec(rb.direction));
                if (!(rb.up == def.up)) n.Add("up", Vec(rb.up));
                if (rb.jitter != 0) n.Add("jitter", Num(rb.jitter));
                if (rb.arcAngle != kRainbowNoArc) n.Add("arc_angle", Num(rb.arcAngle));
                if (rb.falloffAngle != rb.arcAngle) n.Add("falloff_angle", Num(rb.falloffAngle));
                Node map = SeqNode();
                for (const ColorMapEntry &e : rb.colorMap) {
                    Node entry = SeqNode();
                    entry.Push(Num(e.value)).Push(ColorFTNode(e.color));
                    map.Push(std::move(entry));
                }
                n.Add("color_map", std::move(map));
                list.Push(std::move(n));
            }
            root.Add("rainbow", std::move(list));
        }
        if (scene_.noiseGenerator != 2) root.Add("noise_generator", Int(scene_.noiseGenerator));
        root.Add("ambient_light", Rgb(scene_.ambientLight));
        if (Node s = Settings(scene_.settings); !s.entries.empty()) root.Add("settings", s);
        if (!scene_.materials.empty()) {
            Node materials = MapNode(true);
            for (const auto &[name, m] : scene_.materials)
                materials.Add(Text(name), MaterialMap(m));
            root.Add("materials", std::move(materials));
        }
        Node objects = SeqNode(true);
        objects.spaced = true;
        for (const ObjectDesc &o : scene_.objects) objects.Push(Object(o), Origin(o));
        root.Add("objects", std::move(objects));
        return root;
    }

  private:
    std::vector<std::string> Note(const std::string &s) const {
        if (!opt_.comments) return {};
        return {" " + s};
    }

    // `# from scenes/foo.pov:12:3 (name)`: what makes an imported object traceable.
    std::vector<std::string> Origin(const ObjectDesc &o) const {
        if (o.loc.file.empty()) return {};
        std::string s = "from " + o.loc.ToString();
        if (!o.name.empty()) s += " (" + OneLine(o.name) + ")";
        return Note(s);
    }

    // The shortest of %.15g, %.16g, %.17g that reads back as the same double; %.17g always does.
    Node Num(double v) const {
        if (!std::isfinite(v))
            throw SceneError(where_, "cannot write a non-finite number in a native scene");
        return Scalar(FormatDouble(v));
    }

    Node Vec(const Vec3 &v) const {
        Node n = SeqNode();
        n.Push(Num(v.x)).Push(Num(v.y)).Push(Num(v.z));
        return n;
    }

    Node Rgb(const RGB &c) const {
        Node n = SeqNode();
        n.Push(Num(c.r)).Push(Num(c.g)).Push(Num(c.b));
        return n;
    }

    Node Light(const LightDesc &l) const {
        const LightDesc def;
        using Type = LightDesc::Type;
        Node n = MapNode();
        n.Add("position", Vec(l.position)).Add("color", Rgb(l.color));
        if (l.type != Type::Point)
            n.Add("type", Scalar(l.type == Type::Spot ? "spotlight" : "cylinder"))
                .Add("radius", Num(l.radius))
                .Add("falloff", Num(l.falloff))
                .Add("tightness", Num(l.tightness));
        if (l.parallel) n.Add("parallel", Scalar("true"));
        if (l.type != Type::Point || l.parallel) n.Add("point_at", Vec(l.pointAt));
        if (l.shadowless) n.Add("shadowless", Scalar("true"));
        if (l.fadeDistance != def.fadeDistance) n.Add("fade_distance", Num(l.fadeDistance));
        if (l.fadePower != def.fadePower) n.Add("fade_power", Num(l.fadePower));
        if (l.size1 > 0 && l.size2 > 0) {
            Node area = MapNode();
            area.Add("axis1", Vec(l.axis1)).Add("axis2", Vec(l.axis2));
            Node sizes = SeqNode();
            sizes.Push(Int(l.size1)).Push(Int(l.size2));
            area.Add("size", std::move(sizes));
            if (l.adaptive != def.adaptive) area.Add("adaptive", Int(l.adaptive));
            if (l.jitter) area.Add("jitter", Scalar("true"));
            if (l.circular) area.Add("circular", Scalar("true"));
            if (l.orient) area.Add("orient", Scalar("true"));
            n.Add("area_light", std::move(area));
        }
        return n;
    }

    // Only what a scene states: keys at their defaults are left out.
    Node Camera(const CameraDesc &c) const {
        const CameraDesc def;
        Node n = MapNode(true);
        if (c.type == CameraDesc::Type::Orthographic) n.Add("type", Scalar("orthographic"));
        n.Add("location", Vec(c.location));
        if (!(c.direction == def.direction)) n.Add("direction", Vec(c.direction));
        if (c.right) n.Add("right", Vec(*c.right));
        if (!(c.up == def.up)) n.Add("up", Vec(c.up));
        if (!(c.sky == def.sky)) n.Add("sky", Vec(c.sky));
        if (c.angle) n.Add("angle", Num(*c.angle));
        if (c.lookAt) n.Add("look_at", Vec(*c.lookAt));
        return n;
    }

    Node Settings(const RenderSettings &s) const {
        const RenderSettings def;
        Node n = MapNode();
        if (s.width != def.width) n.Add("width", Int(s.width));
        if (s.height != def.height) n.Add("height", Int(s.height));
        if (s.antialias != def.antialias) n.Add("antialias", Int(s.antialias));
        if (const AdaptiveAntialias &aa = s.adaptive, d = def.adaptive; aa.On()) {
            Node a = MapNode();
            a.Add("method", Int(aa.method));
            if (aa.threshold != d.threshold) a.Add("threshold", Num(aa.threshold));
            if (aa.depth != d.depth) a.Add("depth", Int(aa.depth));
            if (aa.jitter != d.jitter) a.Add("jitter", Num(aa.jitter));
            if (aa.gamma != d.gamma) a.Add("gamma", Num(aa.gamma));
            n.Add("povray_antialias", a);
        }
        if (s.maxDepth != def.maxDepth) n.Add("max_depth", Int(s.maxDepth));
        if (s.solver != def.solver) n.Add("solver", Str(s.solver));
        if (s.accuracy != def.accuracy) n.Add("accuracy", Num(s.accuracy));
        if (s.adcBailout != def.adcBailout) n.Add("adc_bailout", Num(s.adcBailout));
        if (s.legacyOpacity) n.Add("legacy_opacity", Scalar("true"));
        if (s.workingGamma != def.workingGamma) n.Add("working_gamma", Num(s.workingGamma));
        if (s.gammaOff) n.Add("gamma_off", Scalar("true"));
        if (!(s.iridWavelength == def.iridWavelength))
            n.Add("irid_wavelength", Rgb(s.iridWavelength));
        return n;
    }

    Node MaterialMap(const Material &m, bool layer = false) const {
        const Material def;
        Node n = MapNode();
        if (!m.textureMap) n.Add("color", Rgb(m.color));
        auto add = [&](const char *key, double v, double d) {
            if (v != d || std::signbit(v) != std::signbit(d)) n.Add(key, Num(v));
        };
        // A colour value: one number where it is a grey.
        auto colour = [&](const RGB &c) { return c.r == c.g && c.g == c.b ? Num(c.r) : Rgb(c); };
        if (!(m.ambient == def.ambient)) n.Add("ambient", colour(m.ambient));
        if (!(m.emission == def.emission)) n.Add("emission", colour(m.emission));
        add("diffuse", m.diffuse, def.diffuse);
        add("diffuse_back", m.diffuseBack, def.diffuseBack);
        add("brilliance", m.brilliance, def.brilliance);
        add("phong", m.phong, def.phong);
        add("phong_size", m.phongSize, def.phongSize);
        add("specular", m.specular, def.specular);
        add("roughness", m.roughness, def.roughness);
        add("metallic", m.metallic, def.metallic);
        add("crand", m.crand, def.crand);
        if (m.conserveEnergy) n.Add("conserve_energy", Scalar("true"));
        if (m.irid != def.irid || m.iridThickness != def.iridThickness ||
            m.iridTurbulence != def.iridTurbulence) {
            Node irid = MapNode();
            irid.Add("amount", Num(m.irid));
            irid.Add("thickness", Num(m.iridThickness));
            irid.Add("turbulence", Num(m.iridTurbulence));
            n.Add("irid", irid);
        }
        const bool plainReflection = !m.fresnel && m.reflectionFalloff == 1 &&
                                     m.reflectionExponent == 1 && m.reflectionMetallic == 0 &&
                                     m.reflectionMin == m.reflectionMax;
        if (plainReflection && m.Reflects()) {
            n.Add("reflection", colour(m.reflectionMax));
        } else if (!plainReflection) {
            Node r = MapNode();
            r.Add("min", colour(m.reflectionMin));
            r.Add("max", colour(m.reflectionMax));
            if (m.fresnel) r.Add("fresnel", Scalar("true"));
            if (m.reflectionFalloff != 1) r.Add("falloff", Num(m.reflectionFalloff));
            if (m.reflectionExponent != 1) r.Add("exponent", Num(m.reflectionExponent));
            if (m.reflectionMetallic != 0) r.Add("metallic", Num(m.reflectionMetallic));
            n.Add("reflection", r);
        }
        add("filter", m.filter, def.filter);
        add("transmit", m.transmit, def.transmit);
        if (m.pigment) n.Add("pigment", Pigment(*m.pigment));
        if (m.normal) n.Add("normal", Normal(*m.normal));
        if (m.textureMap) n.Add("texture_map", TextureMap(*m.textureMap));
        if (!layer) {
            add("ior", m.ior, def.ior);
            add("fade_distance", m.fadeDistance, def.fadeDistance);
            add("fade_power", m.fadePower, def.fadePower);
            if (!(m.fadeColor == def.fadeColor)) n.Add("fade_color", Rgb(m.fadeColor));
            add("caustics", m.caustics, def.caustics);
        }
        if (m.inside) n.Add("interior_texture", MaterialMap(*m.inside, true));
        if (!m.under.empty()) {
            Node layers = SeqNode();
            for (const Material &u : m.under) layers.Push(MaterialMap(u, true));
            n.Add("layers", layers);
        }
        return n;
    }

    // A transform as one POV-Ray matrix: the images of x, y and z, then the translation.
    Node MatrixTransform(const zs::Transform &t) const {
        const Matrix4 &m = t.GetMatrix();
        TransformDesc td;
        TransformOp op;
        op.kind = TransformOp::Kind::Matrix;
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 3; ++row) op.m[size_t(col * 3 + row)] = m.m[row][col];
        td.ops.push_back(op);
        return Transform(td);
    }

    Node TextureMap(const TextureMapDesc &map) const {
        PigmentDesc pig;
        pig.pattern = map.pattern;
        pig.objectFromPattern = map.objectFromPattern;
        Node n = MapNode();
        if (map.average) {
            n.Add("pattern", Scalar("average"));
            if (!map.objectFromPattern.IsIdentity())
                n.Add("transform", MatrixTransform(map.objectFromPattern));
        } else {
            n = PatternNode(pig, false);
        }
        Node list = SeqNode();
        // A material map (image_map) lists its textures as a discrete pattern does.
        const bool discrete = !map.average && (map.pattern.Discrete() ||
                                               map.pattern.kind == PatternDesc::Kind::ImageMap);
        for (size_t i = 0; i < map.textures.size(); ++i) {
            if (discrete) {
                list.Push(MaterialMap(map.textures[i], true));
                continue;
            }
            Node entry = SeqNode();
            entry.Push(Num(map.values[i])).Push(MaterialMap(map.textures[i], true));
            list.Push(std::move(entry));
        }
        n.Add("textures", std::move(list));
        return n;
    }

    Node ColorFTNode(const ColorFT &c) const {
        if (c.filter == 0 && c.transmit == 0) return Rgb(c.rgb);
        Node n = SeqNode();
        n.Push(Num(c.rgb.r)).Push(Num(c.rgb.g)).Push(Num(c.rgb.b));
        n.Push(Num(c.filter)).Push(Num(c.transmit));
        return n;
    }

    Node Normal(const NormalDesc &nd) const {
        using F = NormalDesc::Form;
        PigmentDesc pig;
        pig.pattern = nd.pattern;
        pig.objectFromPattern = nd.objectFromPattern;
        Node n = PatternNode(pig, false);
        if (nd.form != F::Slope)
            n.Add("form", Scalar(nd.form == F::Bumps   ? "bumps"
                                 : nd.form == F::Dents ? "dents"
                                                       : "wrinkles"));
        n.Add("bump_size", Num(nd.amount));
        if (nd.accuracy != NormalDesc{}.accuracy) n.Add("accuracy", Num(nd.accuracy));
        if (!nd.slopeMap.empty()) {
            Node map = SeqNode();
            for (const SlopeMapEntry &e : nd.slopeMap) {
                Node entry = SeqNode();
                entry.Push(Num(e.value)).Push(Num(e.height)).Push(Num(e.slope));
                map.Push(std::move(entry));
            }
            n.Add("slope_map", std::move(map));
        }
        if (!nd.normalMap.empty()) {
            Node map = SeqNode();
            for (const NormalMapEntry &e : nd.normalMap) {
                Node entry = SeqNode();
                entry.Push(Num(e.value)).Push(e.normal ? Normal(*e.normal) : Scalar("null"));
                map.Push(std::move(entry));
            }
            n.Add("normal_map", std::move(map));
        }
        return n;
    }

    Node Pigment(const PigmentDesc &pig) const { return PatternNode(pig, true); }

    // A pattern's warps, in the order the point meets them.
    Node Warps(const std::vector<WarpDesc> &warps) const {
        Node list = SeqNode();
        using K = WarpDesc::Kind;
        const WarpDesc def;
        for (const WarpDesc &w : warps) {
            Node n = MapNode(false);
            switch (w.kind) {
                case K::Transform:
                    n.Add("transform", MatrixTransform(w.transform));
                    break;
                case K::Turbulence:
                    n.Add("turbulence", Vec(w.turbulence));
                    if (w.octaves != def.octaves) n.Add("octaves", Int(w.octaves));
                    if (w.omega != def.omega) n.Add("omega", Num(w.omega));
                    if (w.lambda != def.lambda) n.Add("lambda", Num(w.lambda));
                    break;
                case K::Repeat: {
                    Vec3 v{0, 0, 0};
                    v[w.axis] = w.width;
                    n.Add("repeat", Vec(v));
                    if (!(w.offset == def.offset)) n.Add("offset", Vec(w.offset));
                    if (!(w.flip == def.flip))
                        n.Add("flip", Vec({w.flip.x < 0 ? 1.0 : 0.0, w.flip.y < 0 ? 1.0 : 0.0,
                                           w.flip.z < 0 ? 1.0 : 0.0}));
                    break;
                }
                case K::BlackHole:
                    n.Add("black_hole", Vec(Vec3(w.center)));
                    n.Add("radius", Num(w.radius));
                    if (w.falloff != def.falloff) n.Add("falloff", Num(w.falloff));
                    if (w.strength != def.strength) n.Add("strength", Num(w.strength));
                    if (w.inverse) n.Add("inverse", Scalar("true"));
                    if (w.repeats) n.Add("repeat", Vec(w.repeat));
                    if (w.uncertain) n.Add("turbulence", Vec(w.uncertainty));
                    break;
            }
            list.Push(std::move(n));
        }
        return list;
    }

    // A pattern and, for a pigment (colored), its colours.
    Node PatternNode(const PigmentDesc &pig, bool colored) const {
        const PatternDesc &p = pig.pattern;
        const PatternDesc def;
        Node n = MapNode();
        n.Add("pattern", Scalar(kPatternNames[int(p.kind)]));
        using K = PatternDesc::Kind;
        if (p.kind == K::Gradient) n.Add("gradient", Vec(p.gradient));
        if (p.kind == K::Spiral1 || p.kind == K::Spiral2) n.Add("arms", Int(p.arms));
        if (p.kind == K::Brick) n.Add("brick_size", Vec(p.brickSize)).Add("mortar", Num(p.mortar));
        if (p.Discrete()) {
            Node colors = SeqNode();
            for (size_t i = 0; i < pig.colors.size(); ++i)
                colors.Push(i < pig.cellPigments.size() && pig.cellPigments[i]
                                ? Pigment(*pig.cellPigments[i])
                                : ColorFTNode(pig.colors[i]));
            if (colored) n.Add("colors", std::move(colors));
        } else if (p.kind != K::ImageMap) {
            n.Add("wave", Scalar(kWaveNames[int(p.wave)]));
            if (p.wave == PatternDesc::Wave::Poly) n.Add("exponent", Num(p.exponent));
            if (p.frequency != def.frequency) n.Add("frequency", Num(p.frequency));
            if (p.phase != def.phase) n.Add("phase", Num(p.phase));
            Node map = SeqNode();
            for (const ColorMapEntry &e : pig.colorMap) {
                Node entry = SeqNode();
                entry.Push(Num(e.value))
                    .Push(e.pigment ? Pigment(*e.pigment) : ColorFTNode(e.color));
                map.Push(std::move(entry));
            }
            if (colored) n.Add("color_map", std::move(map));
        }
        if (!(p.turbulence == def.turbulence)) n.Add("turbulence", Vec(p.turbulence));
        if (p.octaves != def.octaves) n.Add("octaves", Int(p.octaves));
        if (p.omega != def.omega) n.Add("omega", Num(p.omega));
        if (p.lambda != def.lambda) n.Add("lambda", Num(p.lambda));
        if (p.agateTurbulence != def.agateTurbulence) n.Add("agate_turb", Num(p.agateTurbulence));
        if (p.noiseGenerator != def.noiseGenerator) n.Add("noise_generator", Int(p.noiseGenerator));
        if (p.kind == K::Crackle) {
            if (!(p.crackleForm == def.crackleForm)) n.Add("crackle_form", Vec(p.crackleForm));
            if (p.crackleMetric != def.crackleMetric) n.Add("metric", Num(p.crackleMetric));
            if (p.crackleOffset != def.crackleOffset) n.Add("offset", Num(p.crackleOffset));
            if (p.crackleSolid) n.Add("solid", Scalar("true"));
        }
        if (p.kind == K::Quilted) {
            if (p.control0 != def.control0) n.Add("control0", Num(p.control0));
            if (p.control1 != def.control1) n.Add("control1", Num(p.control1));
        }
        if ((p.kind == K::Ripples || p.kind == K::Waves) && p.waves != def.waves)
            n.Add("number_of_waves", Int(p.waves));
        if (p.kind == K::PigmentPattern && p.pigment) n.Add("pigment", Pigment(*p.pigment));
        if (p.kind == K::Function && p.function) {
            n.Add("function", Str(p.function->expression));
            if (!p.function->functions.empty()) {
                Node list = SeqNode();
                for (const FunctionPatternDesc::Called &c : p.function->functions) {
                    if (!c.source) continue;
                    Node f = MapNode();
                    f.Add("name", Str(c.name));
                    f.Add(c.pigment ? "pigment" : "pattern", PatternNode(*c.source, c.pigment));
                    list.Push(std::move(f));
                }
                n.Add("functions", std::move(list));
            }
        }
        if (!p.warps.empty()) n.Add("warps", Warps(p.warps));
        if (p.kind == K::ImageMap && p.image) {
            // The file read, by its full path (the written scene may be elsewhere).
            const ImageMapDesc &im = *p.image;
            const ImageMapDesc none;
            std::error_code ec;
            const std::filesystem::path full = std::filesystem::absolute(im.path, ec);
            n.Add("file", Str(ec ? im.path : full.string()));
            if (im.mapType != none.mapType) n.Add("map_type", Int(im.mapType));
            if (im.once) n.Add("once", Scalar("true"));
            if (im.interpolate != none.interpolate) n.Add("interpolate", Int(im.interpolate));
            if (im.filterAll != 0) n.Add("filter_all", Num(im.filterAll));
            if (im.transmitAll != 0) n.Add("transmit_all", Num(im.transmitAll));
            if (im.gamma != 0) n.Add("gamma", im.gamma < 0 ? Scalar("srgb") : Num(im.gamma));
            if (im.repeatU != 1 || im.repeatV != 1) {
                Node r = SeqNode();
                r.Push(Num(im.repeatU)).Push(Num(im.repeatV));
                n.Add("repeat", std::move(r));
            }
            if (im.offsetU != 0 || im.offsetV != 0) {
                Node o = SeqNode();
                o.Push(Num(im.offsetU)).Push(Num(im.offsetV));
                n.Add("image_offset", std::move(o));
            }
        }
        if (!pig.objectFromPattern.IsIdentity())
            n.Add("transform", MatrixTransform(pig.objectFromPattern));
        if (pig.uvMapping) n.Add("uv_mapping", Scalar("true"));
        return n;
    }

    // ---- objects

    // Objects in lists are blocks, one key a line; a bound or clip may fit on its key's line.
    Node Object(const ObjectDesc &o, bool block = true) {
        const FileLoc outer = where_;
        where_ = o.loc;
        Node n = MapNode(block);
        if (!o.name.empty()) n.Add("name", Str(o.name));
        ShapeOut shape = std::visit([&](const auto &d) { return ShapeOf(d); }, o.shape);
        std::optional<Node> material;
        std::vector<std::string> materialNotes;
        if (!o.materialName.empty()) {
            auto it = scene_.materials.find(o.materialName);
            const std::string name = OneLine(o.materialName);
            if (it != scene_.materials.end() && (!o.material || *o.material == it->second)) {
                material = Str(o.materialName);
            } else if (o.material) {
                material = MaterialMap(*o.material);
                materialNotes = Note("material '" + name +
                                     "' written inline: the scene's material of that name differs");
            } else {
                for (std::string &c :
                     Note("material '" + name + "' left out: the scene defines none of that name"))
                    shape.comments.push_back(std::move(c));
            }
        } else if (o.material) {
            material = MaterialMap(*o.material);
        }
        n.Add(shape.key, std::move(shape.value), std::move(shape.comments));
        if (material) n.Add("material", *std::move(material), std::move(materialNotes));
        if (!o.transform.Empty()) n.Add("transform", Transform(o.transform));
        if (o.boundedBy) n.Add("bounded_by", Object(*o.boundedBy, false), Origin(*o.boundedBy));
        if (o.clippedBy) n.Add("clipped_by", Object(*o.clippedBy, false), Origin(*o.clippedBy));
        if (o.boundedBy && o.boundMode == ObjectDesc::BoundMode::Ray)
            n.Add("bound_mode", Scalar("ray"));
        if (o.inverse) n.Add("inverse", Scalar("true"));
        if (o.noImage) n.Add("no_image", Scalar("true"));
        if (o.noReflection) n.Add("no_reflection", Scalar("true"));
        if (o.noShadow) n.Add("no_shadow", Scalar("true"));
        if (o.doubleIlluminate) n.Add("double_illuminate", Scalar("true"));
        if (!o.solver.empty()) n.Add("solver", Str(o.solver));
        if (o.accuracy >= 0) n.Add("accuracy", Num(o.accuracy));
        if (o.povSturm) n.Add("povray_sturm", Scalar(*o.povSturm ? "true" : "false"));
        where_ = outer;
        return n;
    }

    Node Transform(const TransformDesc &t) const {
        Node n = SeqNode();
        for (const TransformOp &op : t.ops) {
            Node item = MapNode();
            switch (op.kind) {
                case TransformOp::Kind::Translate:
                    item.Add("translate", Vec(op.v));
                    break;
                case TransformOp::Kind::Rotate:
                    item.Add("rotate", Vec(op.v));
                    break;
                case TransformOp::Kind::Scale:
                    item.Add("scale",
                             op.v.x == op.v.y && op.v.y == op.v.z ? Num(op.v.x) : Vec(op.v));
                    break;
                case TransformOp::Kind::Matrix: {
                    Node m = SeqNode();
                    for (double x : op.m) m.Push(Num(x));
                    item.Add("matrix", std::move(m));
                    break;
                }
            }
            n.Push(std::move(item));
        }
        return n;
    }

    // ---- shapes: one overload per ShapeDesc alternative, so a new kind fails to compile here

    ShapeOut ShapeOf(const SphereDesc &s) const {
        Node n = MapNode();
        n.Add("center", Vec(s.center)).Add("radius", Num(s.radius));
        return {"sphere", std::move(n), {}};
    }

    ShapeOut ShapeOf(const PlaneDesc &p) const {
        Node n = MapNode();
        n.Add("normal", Vec(p.normal)).Add("distance", Num(p.distance));
        return {"plane", std::move(n), {}};
    }

    ShapeOut ShapeOf(const BoxDesc &b) const {
        Node n = MapNode();
        n.Add("corner1", Vec(b.corner1)).Add("corner2", Vec(b.corner2));
        return {"box", std::move(n), {}};
    }

    ShapeOut ShapeOf(const QuadricDesc &q) const {
        ShapeOut out = QuadricSurface(q);
        if (q.slab) {
            Node y = SeqNode();
            y.Push(Num(q.slab->ylo)).Push(Num(q.slab->yhi));
            out.value.Add("slab", std::move(y));
            if (q.slab->open) out.value.Add("open", Scalar("true"));
        }
        return out;
    }

    // The surface, named where its form reads back exactly, else by its coefficients.
    ShapeOut QuadricSurface(const QuadricDesc &q) const {
        if (std::optional<ShapeOut> named = NamedQuadric(q)) return *std::move(named);
        Node co = SeqNode();
        for (double c : q.coef) co.Push(Num(c));
        Node n = MapNode();
        n.Add("coefficients", std::move(co));
        std::vector<std::string> notes;
        if (q.form != "quadric")
            notes = Note("a " + OneLine(q.form) + ", written as its coefficients A..J");
        return {"quadric", std::move(n), std::move(notes)};
    }

    // The quadric's own form (cylinder, cone, ..., a 4x4 matrix) when that reads back to exactly
    // its coefficients.
    std::optional<ShapeOut> NamedQuadric(const QuadricDesc &q) const {
        const Coef &c = q.coef;
        // Of the parameters that give back c, the one with the shortest decimals.
        std::optional<std::vector<double>> best;
        size_t bestLength = 0;
        auto consider = [&](std::vector<double> params, const Coef &made) {
            for (double p : params)
                if (!(p > 0) || !std::isfinite(p)) return;
            if (made != c) return;
            size_t length = 0;
            for (double p : params) length += Num(p).scalar.size();
            if (!best || length < bestLength) best = std::move(params), bestLength = length;
        };
        std::vector<const char *> keys;
        if (q.form == "cylinder" && c[9] < 0) {
            keys = {"radius"};
            for (double r : Near(std::sqrt(-c[9]))) consider({r}, CylinderCoef(r));
        } else if (q.form == "cone" && c[1] < 0) {
            keys = {"slope"};
            for (double s : Near(std::sqrt(-c[1]))) consider({s}, ConeCoef(s));
        } else if (q.form == "paraboloid") {
            keys = {"a"};
            consider({-c[7]}, ParaboloidCoef(-c[7]));
        } else if ((q.form == "hyperboloid" || q.form == "hyperboloid2") && c[1] < 0) {
            keys = {"a", "b"};
            const bool two = q.form == "hyperboloid2";
            for (double a : Near(std::sqrt(two ? c[9] : -c[9])))
                for (double ratio : Near(std::sqrt(-c[1])))
                    for (double b : Near(a / ratio)) consider({a, b}, HyperboloidCoef(a, b, two));
        }
        if (best) {
            Node n = MapNode();
            for (size_t i = 0; i < keys.size(); ++i) n.Add(keys[i], Num((*best)[i]));
            return ShapeOut{q.form, std::move(n), {}};
        }
        if (q.form == "matrix") {
            // F = Xᵀ M X on X = (x, y, z, 1): diagonal A, B, C, J; off-diagonals half of D..I.
            const double m[4][4] = {{c[0], c[3] / 2, c[4] / 2, c[6] / 2},
                                    {c[3] / 2, c[1], c[5] / 2, c[7] / 2},
                                    {c[4] / 2, c[5] / 2, c[2], c[8] / 2},
                                    {c[6] / 2, c[7] / 2, c[8] / 2, c[9]}};
            const Coef back = {m[0][0],     m[1][1],     m[2][2],     2 * m[0][1], 2 * m[0][2],
                               2 * m[1][2], 2 * m[0][3], 2 * m[1][3], 2 * m[2][3], m[3][3]};
            if (back != c) return std::nullopt;
            Node rows = SeqNode();
            for (const auto &row : m) {
                Node r = SeqNode();
                for (double x : row) r.Push(Num(x));
                rows.Push(std::move(r));
            }
            Node n = MapNode();
            n.Add("matrix", std::move(rows));
            return ShapeOut{"quadric", std::move(n), {}};
        }
        return std::nullopt;
    }

    ShapeOut ShapeOf(const TorusDesc &t) const {
        Node n = MapNode();
        n.Add("major", Num(t.major)).Add("minor", Num(t.minor));
        if (t.sheets == TorusDesc::Sheets::Inner) n.Add("sheets", Scalar("inner"));
        if (t.sheets == TorusDesc::Sheets::Both) n.Add("sheets", Scalar("both"));
        return {"torus", std::move(n), {}};
    }

    // "x4y2z" as the importer spells exponents; "1" for the constant.
    static std::string MonomialKey(const Monomial &m) {
        std::string s;
        auto var = [&](char v, int p) {
            if (p == 0) return;
            s += v;
            if (p > 1) s += std::to_string(p);
        };
        var('x', m.i);
        var('y', m.j);
        var('z', m.k);
        return s.empty() ? "\"1\"" : s;
    }

    ShapeOut ShapeOf(const PolyDesc &p) const {
        int maxDegree = 0;
        for (const Monomial &m : p.terms) maxDegree = std::max(maxDegree, m.i + m.j + m.k);
        Node n = MapNode();
        n.Add("degree", Int(p.degree > 0 ? p.degree : maxDegree));
        std::vector<std::string> notes;
        // The expression is the source text; it is written only if it still gives these terms.
        bool expressionGives = false;
        if (!p.expression.empty()) {
            auto parsed = ParsePolyExpression(p.expression);
            if (const Poly3 *poly = std::get_if<Poly3>(&parsed))
                expressionGives = poly->Terms() == p.terms;
        }
        if (expressionGives) {
            n.Add("expression", Str(p.expression));
        } else {
            if (!p.expression.empty())
                notes =
                    Note("written as terms; the source expression was: " + OneLine(p.expression));
            Node terms = MapNode();
            for (const Monomial &m : p.terms)
                if (m.c != 0) terms.Add(MonomialKey(m), Num(m.c));
            n.Add("terms", std::move(terms));
        }
        return {"poly", std::move(n), std::move(notes)};
    }

    ShapeOut ShapeOf(const CsgDesc &c) {
        Node children = SeqNode(true);
        for (const ObjectDesc &child : c.children) children.Push(Object(child), Origin(child));
        const char *key = c.op == CsgDesc::Op::Union          ? "union"
                          : c.op == CsgDesc::Op::Intersection ? "intersection"
                          : c.op == CsgDesc::Op::Difference   ? "difference"
                                                              : "merge";
        return {key, std::move(children), {}};
    }

    ShapeOut ShapeOf(const SuperellipsoidDesc &d) const {
        Node n = MapNode();
        n.Add("e", Num(d.e)).Add("n", Num(d.n)).Add("radii", Vec(d.radii));
        return {"superellipsoid", std::move(n), {}};
    }

    ShapeOut ShapeOf(const RatioquadricDesc &d) const {
        Node n = MapNode();
        const bool toroid = d.kind == RatioquadricDesc::Kind::Toroid;
        n.Add("shape", Scalar(toroid ? "toroid" : "ellipsoid"));
        n.Add("e", Num(d.e)).Add("n", Num(d.n));
        if (toroid)
            n.Add("major", Num(d.major)).Add("minor", Num(d.minor));
        else
            n.Add("radii", Vec(d.radii));
        return {"ratioquadric", std::move(n), {}};
    }

    // The parts of an isosurface its reader sets; the compiled program follows from them.
    static bool SameIsosurface(const IsosurfaceDesc &a, const IsosurfaceDesc &b) {
        return a.expression == b.expression && a.constants == b.constants && a.boxMin == b.boxMin &&
               a.boxMax == b.boxMax && a.threshold == b.threshold && a.form == b.form &&
               a.params == b.params && a.sphereContainer == b.sphereContainer &&
               a.sphereCenter == b.sphereCenter && a.sphereRadius == b.sphereRadius &&
               a.open == b.open && a.povray == b.povray;
    }

    ShapeOut ShapeOf(const IsosurfaceDesc &d) const {
        // The supertorus and the Batman solid are stored as the isosurfaces their native kinds
        // generate; written as those kinds when they generate exactly this one again.
        auto param = [&](const char *k) -> std::optional<double> {
            auto it = d.params.find(k);
            if (it == d.params.end()) return std::nullopt;
            return it->second;
        };
        if (d.form == "supertorus") {
            auto R = param("major"), r = param("minor"), e = param("e"), n = param("n");
            if (R && r && e && n && SameIsosurface(SupertorusIsosurface(*R, *r, *e, *n), d)) {
                Node m = MapNode();
                m.Add("major", Num(*R)).Add("minor", Num(*r)).Add("e", Num(*e)).Add("n", Num(*n));
                return {"supertorus", std::move(m), {}};
            }
        } else if (d.form == "batman") {
            // The stored parameter is the half depth; the native key is the whole depth.
            if (auto h = param("depth");
                h && (2 * *h) / 2 == *h && SameIsosurface(BatmanIsosurface(*h), d)) {
                Node m = MapNode();
                m.Add("depth", Num(2 * *h));
                return {"batman", std::move(m), {}};
            }
        }
        Node n = MapNode();
        n.Add("function", Str(d.expression));
        if (!d.constants.empty()) {
            Node c = MapNode();
            for (const auto &[name, v] : d.constants) c.Add(Text(name), Num(v));
            n.Add("constants", std::move(c));
        }
        if (d.sphereContainer) {
            Node sp = MapNode();
            sp.Add("center", Vec(d.sphereCenter)).Add("radius", Num(d.sphereRadius));
            Node c = MapNode();
            c.Add("sphere", std::move(sp));
            n.Add("contained_by", std::move(c));
        } else {
            Node box = SeqNode();
            box.Push(Vec(d.boxMin)).Push(Vec(d.boxMax));
            n.Add("contained_by", std::move(box));
        }
        if (d.threshold != 0) n.Add("threshold", Num(d.threshold));
        if (d.open) n.Add("open", Scalar("true"));
        if (d.povray.given) {
            const IsosurfaceDesc::PovSearch &s = d.povray;
            Node p = MapNode();
            if (s.maxGradient) p.Add("max_gradient", Num(*s.maxGradient));
            if (s.accuracy) p.Add("accuracy", Num(*s.accuracy));
            if (s.maxTrace) p.Add("max_trace", Num(*s.maxTrace));
            if (s.allIntersections) p.Add("all_intersections", Scalar("true"));
            if (s.evaluate)
                p.Add("evaluate", Vec(Vec3((*s.evaluate)[0], (*s.evaluate)[1], (*s.evaluate)[2])));
            n.Add("povray", std::move(p));
        }
        std::vector<std::string> notes;
        if (d.form != "isosurface")
            notes = Note("a " + OneLine(d.form) + ", written as a general isosurface");
        return {"isosurface", std::move(n), std::move(notes)};
    }

    Node Component(const BlobComponentDesc &c) const {
        using Type = BlobComponentDesc::Type;
        Node n = MapNode();
        switch (c.type) {
            case Type::Point:
                n.Add("point", Vec(c.a));
                break;
            case Type::Segment: {
                Node s = SeqNode();
                s.Push(Vec(c.a)).Push(Vec(c.b));
                n.Add("segment", std::move(s));
                break;
            }
            case Type::Triangle: {
                Node s = SeqNode();
                s.Push(Vec(c.a)).Push(Vec(c.b)).Push(Vec(c.c));
                n.Add("triangle", std::move(s));
                break;
            }
            case Type::Ellipsoid:
                n.Add("ellipsoid", Vec(c.a));
                break;
            case Type::Plane:
                n.Add("plane", Vec(c.a));
                break;
            case Type::Cube:
                n.Add("cube", Vec(c.a));
                break;
        }
        n.Add("radius", Num(c.radius)).Add("strength", Num(c.strength));
        // The importer refuses size and rotate on the other types (they have neither).
        if (c.type == Type::Ellipsoid || c.type == Type::Plane || c.type == Type::Cube) {
            if (c.type == Type::Plane && c.size.z == 0 && !std::signbit(c.size.z)) {
                // A plane's size is two numbers (docs/scene-format.md); the importer sets z = 0.
                Node s = SeqNode();
                s.Push(Num(c.size.x)).Push(Num(c.size.y));
                n.Add("size", std::move(s));
            } else if (!(c.size == Vec3{1, 1, 1})) {
                n.Add("size", Vec(c.size));
            }
            if (!(c.rotate == Vec3{0, 0, 0})) n.Add("rotate", Vec(c.rotate));
        }
        if (c.material) n.Add("material", MaterialMap(*c.material));
        return n;
    }

    Node Track(const BlobTrackDesc &t) const {
        using P = BlobTrackDesc::Param;
        Node n = MapNode();
        if (t.param != P::Threshold) n.Add("component", Int(t.component));
        const char *param = t.param == P::Position    ? "position"
                            : t.param == P::PositionB ? "b"
                            : t.param == P::PositionC ? "c"
                            : t.param == P::Radius    ? "radius"
                            : t.param == P::Strength  ? "strength"
                                                      : "threshold";
        n.Add("param", Scalar(param));
        if (t.interp == BlobTrackDesc::Interp::Smooth) n.Add("interpolation", Scalar("smooth"));
        const bool vector =
            t.param == P::Position || t.param == P::PositionB || t.param == P::PositionC;
        Node keys = SeqNode();
        for (size_t i = 0; i < t.times.size() && i < t.values.size(); ++i) {
            Node key = SeqNode();
            key.Push(Num(t.times[i])).Push(vector ? Vec(t.values[i]) : Num(t.values[i].x));
            keys.Push(std::move(key));
        }
        n.Add("keys", std::move(keys));
        return n;
    }

    ShapeOut ShapeOf(const BlobDesc &b) const {
        Node n = MapNode();
        n.Add("kernel", Scalar(BlobKernelName(b.kernel)));
        if (b.blend == BlobBlend::Max) n.Add("blend", Scalar("max"));
        if (b.blend == BlobBlend::Min) n.Add("blend", Scalar("min"));
        n.Add("threshold", Num(b.threshold));
        Node components = SeqNode(true);
        for (const BlobComponentDesc &c : b.components) components.Push(Component(c));
        // Generated components are written one by one: the generator's box and radii are not kept.
        n.Add("components", std::move(components),
              b.generated.empty() ? std::vector<std::string>{} : Note(OneLine(b.generated)));
        if (!b.tracks.empty()) {
            Node animate = SeqNode(true);
            for (const BlobTrackDesc &t : b.tracks) animate.Push(Track(t));
            n.Add("animate", std::move(animate));
        }
        return {"blob", std::move(n), {}};
    }

    Node TreeNode(const BlobTreeNodeDesc &d) const {
        using Op = BlobTreeNodeDesc::Op;
        if (d.op == Op::Leaf) return Component(d.leaf);
        Node children = SeqNode();
        for (const BlobTreeNodeDesc &c : d.children) children.Push(TreeNode(c));
        Node n = MapNode();
        n.Add(d.op == Op::Blend       ? "blend"
              : d.op == Op::Union     ? "union"
              : d.op == Op::Intersect ? "intersect"
                                      : "subtract",
              std::move(children));
        return n;
    }

    ShapeOut ShapeOf(const BlobTreeDesc &t) const {
        Node n = MapNode();
        n.Add("kernel", Scalar(BlobKernelName(t.kernel)));
        n.Add("threshold", Num(t.threshold));
        n.Add("root", TreeNode(t.root));
        return {"blob_tree", std::move(n), {}};
    }

    // A mesh read from a file is written as that file; otherwise inline arrays.
    ShapeOut ShapeOf(const MeshDesc &m) const {
        Node n = MapNode();
        if (!m.file.empty()) {
            n.Add("file", Str(m.file));
            return {"mesh", std::move(n), {}};
        }
        const MeshData &d = *m.data;
        Node vs = SeqNode();
        for (const Point3 &v : d.vertices) vs.Push(Vec(v));
        n.Add("vertices", std::move(vs));
        Node ts = SeqNode();
        for (const auto &t : d.triangles) {
            Node tri = SeqNode();
            for (int k : t) tri.Push(Int(k));
            ts.Push(std::move(tri));
        }
        n.Add("triangles", std::move(ts));
        if (!d.normals.empty()) {
            Node ns = SeqNode();
            for (const Normal3 &v : d.normals) ns.Push(Vec(v));
            n.Add("normals", std::move(ns));
        }
        if (!d.uvs.empty()) {
            Node us = SeqNode();
            for (const auto &uv : d.uvs) {
                Node item = SeqNode();
                for (float c : uv) item.Push(Num(c));
                us.Push(std::move(item));
            }
            n.Add("uvs", std::move(us));
        }
        return {"mesh", std::move(n), {}};
    }

    const SceneDesc &scene_;
    const NativeWriteOptions &opt_;
    FileLoc where_;  // the object being written, for errors
};

}  // namespace

std::string WriteNativeScene(const SceneDesc &scene, const NativeWriteOptions &opt) {
    if (opt.json) {
        NativeWriteOptions noComments = opt;
        noComments.comments = false;
        return JsonPrinter().Print(Writer(scene, noComments).Scene());
    }
    return Printer().Print(Writer(scene, opt).Scene());
}

}  // namespace zs
