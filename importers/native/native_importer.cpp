#include "importers/native/native_importer.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "core/format.h"
#include "core/render/image_io.h"
#include "core/solvers/root_solver.h"
#include "importers/mesh_file.h"
#include "importers/native/blob_import.h"
#include "importers/native/superquadric_import.h"
#include "importers/native/yaml_reader.h"

namespace zs {
namespace {

using Keys = YamlReader::Keys;

const Keys kShapeKeys = {"sphere",         "plane",      "box",          "quadric",      "cylinder",
                         "cone",           "paraboloid", "hyperboloid",  "hyperboloid2", "torus",
                         "poly",           "union",      "intersection", "difference",   "merge",
                         "superellipsoid", "supertorus", "ratioquadric", "isosurface",   "batman",
                         "blob",           "blob_tree",  "mesh"};
const Keys kObjectKeys = {"name",       "material",         "transform", "bounded_by",
                          "clipped_by", "inverse",          "solver",    "bound_mode",
                          "accuracy",   "povray_sturm",     "no_image",  "no_reflection",
                          "no_shadow",  "double_illuminate"};

bool Contains(Keys keys, const std::string &k) {
    return std::any_of(keys.begin(), keys.end(), [&](const char *x) { return k == x; });
}

// Reads one YAML document into a SceneDesc, checking every key and value where it is written.
// Mitsuba's and pbrt's rule: a key that is not read is an error, so a typo never passes silently.
class Reader : private YamlReader {
  public:
    Reader(std::string_view text, std::string file, const Limits &limits)
        : YamlReader(std::move(file), text), text_(text), limits_(limits) {}

    SceneDesc Read() {
        // yaml-cpp's depth bound: each CSG level is two YAML levels, an object map and its list
        // of children.
        YAML::Node root = LoadYamlDocument(text_, File(), "a scene file", [](int depth) {
            return "about " + std::to_string(depth / 2) +
                   " CSG levels; a deeper scene must be written in .pov";
        });
        if (!root.IsDefined() || root.IsNull())
            throw SceneError({File(), 0, 0},
                             "the scene is empty (expected 'zeroset: 1' and a list of 'objects')");
        if (!root.IsMap()) Fail(root, "expected a map at the top level, got " + Describe(root));

        SceneDesc scene;
        scene.path = File();
        // The version first: a newer file's unknown keys are better explained by its version.
        const YAML::Node version = root["zeroset"];
        if (!version.IsDefined())
            Fail(root, "missing 'zeroset: 1' (the format version) at the top level");
        scene.version = Integer(version);
        if (scene.version != 1)
            Fail(version,
                 "unsupported format version " + std::to_string(scene.version) + " (expected 1)");
        CheckKeys(root, "the scene",
                  {"zeroset", "camera", "lights", "background", "sky_sphere", "fog", "rainbow",
                   "noise_generator", "ambient_light", "settings", "materials",
                   "objects"});  // also notes empty values

        // The settings first: image maps are decoded by their gamma rules.
        if (const YAML::Node n = root["settings"]; n.IsDefined()) scene.settings = ReadSettings(n);
        settings_ = scene.settings;
        if (const YAML::Node n = root["camera"]; n.IsDefined()) scene.camera = ReadCamera(n);
        if (const YAML::Node n = root["lights"]; n.IsDefined()) {
            ExpectList(n, "'lights'");
            for (const YAML::Node &l : n) scene.lights.push_back(ReadLight(l));
        }
        if (const YAML::Node n = root["background"]; n.IsDefined()) scene.background = Color(n);
        if (const YAML::Node n = root["sky_sphere"]; n.IsDefined()) scene.skySphere = ReadSky(n);
        if (const YAML::Node n = root["fog"]; n.IsDefined()) {
            ExpectList(n, "'fog' (a list of fogs)");
            for (const YAML::Node &f : n) scene.fogs.push_back(ReadFog(f));
        }
        if (const YAML::Node n = root["rainbow"]; n.IsDefined()) {
            ExpectList(n, "'rainbow' (a list of rainbows)");
            for (const YAML::Node &r : n) scene.rainbows.push_back(ReadRainbow(r));
        }
        if (const YAML::Node n = root["noise_generator"]; n.IsDefined())
            scene.noiseGenerator = IntIn(n, "noise_generator", 1, 3);
        if (const YAML::Node n = root["ambient_light"]; n.IsDefined())
            scene.ambientLight = Color(n);
        // Materials before objects, whatever their order in the file.
        if (const YAML::Node n = root["materials"]; n.IsDefined()) {
            ExpectMap(n, "'materials'");
            for (const auto &kv : n) {
                NoteEmpty(kv.first, kv.second);
                std::string name = KeyName(kv.first);
                if (scene.materials.count(name))
                    Fail(kv.first, "material '" + name + "' is defined twice");
                scene.materials[name] = ReadMaterial(kv.second);
            }
        }
        materials_ = &scene.materials;

        const YAML::Node objects = root["objects"];
        if (!objects.IsDefined()) Fail(root, "expected at least one object under 'objects'");
        if (objects.IsNull() || (objects.IsSequence() && objects.size() == 0))
            Fail(objects, "expected at least one object under 'objects'");
        ExpectList(objects, "'objects'");
        for (const YAML::Node &o : objects) scene.objects.push_back(ReadObject(o));

        scene.limits = limits_;
        Validate(scene);
        return scene;
    }

  private:
    // mesh: { file: path } (PLY, OBJ, STL, ... through Assimp; relative to this file's folder)
    // or { vertices: [[x, y, z], ...], triangles: [[i, j, k], ...], normals: [[x, y, z], ...],
    // uvs: [[u0, v0, u1, v1, u2, v2], ...] } (texture coordinates, one item per triangle).
    MeshDesc ReadMesh(const YAML::Node &n) const {
        ExpectMap(n, "'mesh'");
        CheckKeys(n, "'mesh'", {"file", "vertices", "triangles", "normals", "uvs"});
        if (const YAML::Node f = n["file"]; f.IsDefined()) {
            if (n.size() != 1) Fail(n, "'mesh' takes either 'file' or the inline arrays, not both");
            std::filesystem::path p(String(f));
            if (p.is_relative()) p = std::filesystem::path(File()).parent_path() / p;
            try {
                MeshDesc m = LoadMeshFile(p.string());
                m.file = std::filesystem::absolute(p).lexically_normal().string();
                return m;
            } catch (const SceneError &e) {
                Fail(f, e.Message());
            }
        }
        auto data = std::make_shared<MeshData>();
        const YAML::Node vs = n["vertices"], ts = n["triangles"], ns = n["normals"];
        if (!vs.IsDefined() || !ts.IsDefined())
            Fail(n, "'mesh' needs 'file', or 'vertices' and 'triangles'");
        ExpectList(vs, "'vertices'");
        ExpectList(ts, "'triangles'");
        for (const YAML::Node &v : vs) data->vertices.push_back(Vector(v));
        for (const YAML::Node &t : ts) {
            std::vector<double> idx = Numbers(t, 3);
            std::array<int, 3> tri;
            for (int k = 0; k < 3; ++k) {
                if (idx[k] != std::floor(idx[k]) || idx[k] < 0 ||
                    idx[k] >= double(data->vertices.size()))
                    Fail(t, "triangle vertex index " + FormatDouble(idx[k]) +
                                " is not one of the " + std::to_string(data->vertices.size()) +
                                " vertices");
                tri[k] = int(idx[k]);
            }
            data->triangles.push_back(tri);
        }
        if (ns.IsDefined()) {
            ExpectList(ns, "'normals'");
            if (ns.size() != vs.size())
                Fail(ns, "'normals' needs one normal per vertex (" + std::to_string(vs.size()) +
                             "), got " + std::to_string(ns.size()));
            for (const YAML::Node &v : ns) data->normals.push_back(Vector(v));
        }
        if (const YAML::Node us = n["uvs"]; us.IsDefined()) {
            ExpectList(us, "'uvs' (one [u0, v0, u1, v1, u2, v2] a triangle)");
            if (us.size() != ts.size())
                Fail(us, "'uvs' needs one item per triangle (" + std::to_string(ts.size()) +
                             "), got " + std::to_string(us.size()));
            for (const YAML::Node &u : us) {
                const std::vector<double> x = Numbers(u, 6);
                std::array<float, 6> uv;
                for (int k = 0; k < 6; ++k) {
                    if (!std::isfinite(x[k]) || std::fabs(x[k]) > 1e30)
                        Fail(u, "texture coordinate " + FormatDouble(x[k]) + " is not finite");
                    uv[k] = float(x[k]);
                }
                data->uvs.push_back(uv);
            }
        }
        MeshDesc m;
        m.data = data;
        return m;
    }

    // A target error in scene units: 0 (full precision) or a positive finite distance.
    double Accuracy(const YAML::Node &n) const {
        double v = Number(n);
        if (!(v >= 0) || !std::isfinite(v))
            Fail(n, "accuracy must be 0 (full precision) or a positive distance, got " +
                        FormatDouble(v));
        return v;
    }

    // ---- camera, lights, settings, materials ----------------------------------------------------

    CameraDesc ReadCamera(const YAML::Node &n) const {
        ExpectMap(n, "'camera'");
        CheckKeys(n, "'camera'",
                  {"type", "location", "look_at", "direction", "right", "up", "sky", "angle"});
        CameraDesc c;
        c.loc = Loc(n);
        if (const YAML::Node t = n["type"]; t.IsDefined()) {
            std::string s = String(t);
            if (s == "perspective")
                c.type = CameraDesc::Type::Perspective;
            else if (s == "orthographic")
                c.type = CameraDesc::Type::Orthographic;
            else
                Fail(t, "unknown camera type '" + s + "' (expected: perspective, orthographic)");
        }
        if (const YAML::Node v = n["location"]; v.IsDefined()) c.location = Vector(v);
        if (const YAML::Node v = n["direction"]; v.IsDefined()) {
            c.direction = Vector(v);
            if (!(Length(c.direction) > 0)) Fail(v, "camera direction must not be zero");
        }
        if (const YAML::Node v = n["right"]; v.IsDefined()) {
            c.right = Vector(v);
            if (!(Length(*c.right) > 0)) Fail(v, "camera right must not be zero");
        }
        if (const YAML::Node v = n["up"]; v.IsDefined()) {
            c.up = Vector(v);
            if (!(Length(c.up) > 0)) Fail(v, "camera up must not be zero");
            // look_at rebuilds up from sky, so only a camera without it needs them apart.
            if (!n["look_at"].IsDefined() &&
                Length(Cross(c.up, c.direction)) <= 1e-12 * Length(c.up) * Length(c.direction))
                Fail(v, "camera up is parallel to direction");
        }
        if (const YAML::Node v = n["sky"]; v.IsDefined()) {
            c.sky = Vector(v);
            if (!(Length(c.sky) > 0)) Fail(v, "camera sky must not be zero");
        }
        if (const YAML::Node v = n["angle"]; v.IsDefined()) {
            c.angle = Number(v);
            if (!(*c.angle > 0 && *c.angle < 180))
                Fail(v, "camera angle must be in (0, 180) degrees, got " + FormatDouble(*c.angle));
        }
        if (const YAML::Node v = n["look_at"]; v.IsDefined()) {
            c.lookAt = Vector(v);
            if (*c.lookAt == c.location) Fail(v, "camera look_at equals location");
        }
        return c;
    }

    LightDesc ReadLight(const YAML::Node &n) const {
        ExpectMap(n, "a light");
        CheckKeys(n, "a light",
                  {"position", "color", "type", "point_at", "radius", "falloff", "tightness",
                   "parallel", "shadowless", "fade_distance", "fade_power", "area_light"});
        LightDesc l;
        l.loc = Loc(n);
        if (const YAML::Node v = n["position"]; v.IsDefined()) l.position = Vector(v);
        if (const YAML::Node v = n["color"]; v.IsDefined()) l.color = Color(v);
        if (const YAML::Node v = n["type"]; v.IsDefined()) {
            const std::string t = String(v, "a light type");
            if (t == "spotlight") {
                l.type = LightDesc::Type::Spot;
            } else if (t == "cylinder") {
                l.type = LightDesc::Type::Cylinder;
                l.radius = 0.75, l.falloff = 1, l.parallel = true;
            } else if (t != "point") {
                Fail(v, "unknown light type '" + t + "' (expected point, spotlight or cylinder)");
            }
        }
        auto num = [&](const char *key, double &out) {
            if (const YAML::Node v = n[key]; v.IsDefined()) out = Number(v);
        };
        num("radius", l.radius);
        num("falloff", l.falloff);
        num("tightness", l.tightness);
        num("fade_distance", l.fadeDistance);
        num("fade_power", l.fadePower);
        if (const YAML::Node v = n["point_at"]; v.IsDefined()) l.pointAt = Vector(v);
        if (const YAML::Node v = n["parallel"]; v.IsDefined()) l.parallel = Bool(v);
        if (const YAML::Node v = n["shadowless"]; v.IsDefined()) l.shadowless = Bool(v);
        if (const YAML::Node a = n["area_light"]; a.IsDefined()) {
            ExpectMap(a, "'area_light'");
            CheckKeys(a, "'area_light'",
                      {"axis1", "axis2", "size", "adaptive", "jitter", "circular", "orient"});
            if (const YAML::Node v = a["axis1"]; v.IsDefined()) l.axis1 = Vector(v);
            if (const YAML::Node v = a["axis2"]; v.IsDefined()) l.axis2 = Vector(v);
            const YAML::Node size = a["size"];
            if (!size.IsDefined() || !size.IsSequence() || size.size() != 2)
                Fail(a, "'area_light' needs 'size: [n1, n2]'");
            l.size1 = IntIn(size[0], "an area light size", 1, 1024);
            l.size2 = IntIn(size[1], "an area light size", 1, 1024);
            if (const YAML::Node v = a["adaptive"]; v.IsDefined())
                l.adaptive = IntIn(v, "adaptive", 0, 100);
            if (const YAML::Node v = a["jitter"]; v.IsDefined()) l.jitter = Bool(v);
            if (const YAML::Node v = a["circular"]; v.IsDefined()) l.circular = Bool(v);
            if (const YAML::Node v = a["orient"]; v.IsDefined()) l.orient = Bool(v);
        }
        return l;
    }

    RenderSettings ReadSettings(const YAML::Node &n) const {
        ExpectMap(n, "'settings'");
        CheckKeys(
            n, "'settings'",
            {"width", "height", "antialias", "povray_antialias", "max_depth", "solver", "accuracy",
             "adc_bailout", "legacy_opacity", "working_gamma", "gamma_off", "irid_wavelength"});
        RenderSettings s;
        if (const YAML::Node v = n["width"]; v.IsDefined())
            s.width = IntIn(v, "width", 1, int(std::min<int64_t>(limits_.imageSide, 1 << 30)));
        if (const YAML::Node v = n["height"]; v.IsDefined())
            s.height = IntIn(v, "height", 1, int(std::min<int64_t>(limits_.imageSide, 1 << 30)));
        if (const YAML::Node v = n["antialias"]; v.IsDefined())
            s.antialias = IntIn(v, "antialias", 1, kMaxAntialias);
        if (const YAML::Node a = n["povray_antialias"]; a.IsDefined()) {
            if (n["antialias"].IsDefined())
                Fail(a, "'povray_antialias' and 'antialias' (a grid) exclude each other");
            ExpectMap(a, "'povray_antialias'");
            CheckKeys(a, "'povray_antialias'", {"method", "threshold", "depth", "jitter", "gamma"});
            AdaptiveAntialias &aa = s.adaptive;
            aa.method = 1;
            if (const YAML::Node v = a["method"]; v.IsDefined())
                aa.method = IntIn(v, "method", 1, 2);
            if (const YAML::Node v = a["threshold"]; v.IsDefined())
                aa.threshold = NumberIn(v, "threshold", 0, 1);
            if (const YAML::Node v = a["depth"]; v.IsDefined()) aa.depth = IntIn(v, "depth", 1, 9);
            if (const YAML::Node v = a["jitter"]; v.IsDefined())
                aa.jitter = NumberIn(v, "jitter", 0, 1);
            if (const YAML::Node v = a["gamma"]; v.IsDefined())
                aa.gamma = NumberIn(v, "gamma", 0.01, 10);
        }
        if (const YAML::Node v = n["max_depth"]; v.IsDefined())
            s.maxDepth = IntIn(v, "max_depth", 1, kMaxTraceDepth);
        if (const YAML::Node v = n["solver"]; v.IsDefined()) s.solver = Solver(v);
        if (const YAML::Node v = n["accuracy"]; v.IsDefined()) s.accuracy = Accuracy(v);
        if (const YAML::Node v = n["adc_bailout"]; v.IsDefined())
            s.adcBailout = NumberIn(v, "adc_bailout", 0, 1);
        if (const YAML::Node v = n["legacy_opacity"]; v.IsDefined()) s.legacyOpacity = Bool(v);
        if (const YAML::Node v = n["working_gamma"]; v.IsDefined())
            s.workingGamma = NumberIn(v, "working_gamma", 0.1, 10);
        if (const YAML::Node v = n["gamma_off"]; v.IsDefined()) s.gammaOff = Bool(v);
        if (const YAML::Node v = n["irid_wavelength"]; v.IsDefined()) {
            s.iridWavelength = Color(v);
            if (!(s.iridWavelength.r > 0 && s.iridWavelength.g > 0 && s.iridWavelength.b > 0))
                Fail(v, "irid_wavelength must be > 0");
        }
        return s;
    }

    std::string Solver(const YAML::Node &n) const {
        std::string s = String(n);
        if (!FindRootSolver(s)) {
            std::string known;
            for (std::string_view name : RootSolverNames())
                known += (known.empty() ? "" : ", ") + std::string(name);
            Fail(n, "unknown solver '" + s + "' (expected one of: " + known + ")");
        }
        return s;
    }

    Material ReadMaterial(const YAML::Node &n, int depth = 0) const {
        ExpectMap(n, "a material");
        CheckKeys(n, "a material",
                  {"color",         "filter",           "transmit",        "pigment",
                   "normal",        "ambient",          "emission",        "diffuse",
                   "diffuse_back",  "brilliance",       "phong",           "phong_size",
                   "specular",      "roughness",        "metallic",        "crand",
                   "irid",          "reflection",       "conserve_energy", "ior",
                   "fade_distance", "fade_power",       "fade_color",      "caustics",
                   "layers",        "interior_texture", "texture_map"});
        Material m;
        if (const YAML::Node v = n["texture_map"]; v.IsDefined()) {
            for (const char *k : {"color", "pigment", "normal", "layers"})
                if (n[k].IsDefined())
                    Fail(n[k], std::string("a material with a texture_map has no '") + k +
                                   "' of its own (its textures do)");
            m.textureMap = std::make_shared<const TextureMapDesc>(ReadTextureMap(v, depth));
            m.color = m.textureMap->textures[0].color;
        }
        if (const YAML::Node v = n["color"]; v.IsDefined()) m.color = Color(v);
        if (const YAML::Node v = n["filter"]; v.IsDefined()) m.filter = Number(v);
        if (const YAML::Node v = n["transmit"]; v.IsDefined()) m.transmit = Number(v);
        if (const YAML::Node v = n["pigment"]; v.IsDefined())
            m.pigment = std::make_shared<const PigmentDesc>(ReadPigment(v));
        if (const YAML::Node v = n["normal"]; v.IsDefined())
            m.normal = std::make_shared<const NormalDesc>(ReadNormal(v));
        if (const YAML::Node v = n["ior"]; v.IsDefined()) m.ior = Positive(v, "ior");
        if (const YAML::Node v = n["fade_distance"]; v.IsDefined()) m.fadeDistance = Number(v);
        if (const YAML::Node v = n["fade_power"]; v.IsDefined()) m.fadePower = Number(v);
        if (const YAML::Node v = n["fade_color"]; v.IsDefined()) m.fadeColor = Color(v);
        if (const YAML::Node v = n["caustics"]; v.IsDefined()) m.caustics = Number(v);
        auto get = [&](const char *key, double *out) {
            if (const YAML::Node v = n[key]; v.IsDefined()) *out = Number(v);
        };
        if (const YAML::Node v = n["ambient"]; v.IsDefined()) m.ambient = Color(v);
        if (const YAML::Node v = n["emission"]; v.IsDefined()) m.emission = Color(v);
        get("diffuse", &m.diffuse);
        get("diffuse_back", &m.diffuseBack);
        get("phong", &m.phong);
        get("specular", &m.specular);
        get("metallic", &m.metallic);
        get("crand", &m.crand);
        if (const YAML::Node v = n["conserve_energy"]; v.IsDefined()) m.conserveEnergy = Bool(v);
        if (const YAML::Node v = n["irid"]; v.IsDefined()) {
            ExpectMap(v, "'irid'");
            CheckKeys(v, "'irid'", {"amount", "thickness", "turbulence"});
            if (const YAML::Node a = v["amount"]; a.IsDefined()) m.irid = Number(a);
            if (const YAML::Node a = v["thickness"]; a.IsDefined()) m.iridThickness = Number(a);
            if (const YAML::Node a = v["turbulence"]; a.IsDefined()) m.iridTurbulence = Number(a);
        }
        if (const YAML::Node v = n["reflection"]; v.IsDefined()) ReadReflection(v, m);
        if (const YAML::Node v = n["brilliance"]; v.IsDefined()) {
            m.brilliance = Number(v);
            if (m.brilliance < 0)
                Fail(v, "brilliance must be >= 0, got " + FormatDouble(m.brilliance));
        }
        if (const YAML::Node v = n["phong_size"]; v.IsDefined()) {
            m.phongSize = Number(v);
            if (m.phongSize < 0)
                Fail(v, "phong_size must be >= 0, got " + FormatDouble(m.phongSize));
        }
        if (const YAML::Node v = n["roughness"]; v.IsDefined())
            m.roughness = Positive(v, "roughness");
        if (const YAML::Node v = n["layers"]; v.IsDefined()) {
            // The layers under this one, top first; they are plain layers themselves.
            if (depth > 0) Fail(v, "a layer cannot have layers of its own");
            if (!v.IsSequence()) Fail(v, "expected a list of materials for 'layers'");
            if (v.size() + 1 > kMaxTextureLayers)
                Fail(v, "more than " + std::to_string(kMaxTextureLayers) + " texture layers");
            for (const YAML::Node &layer : v) m.under.push_back(ReadMaterial(layer, depth + 1));
        }
        if (const YAML::Node v = n["interior_texture"]; v.IsDefined()) {
            // The back of the surface: one plain layer.
            if (depth > 0) Fail(v, "a layer or an interior_texture has no interior_texture");
            m.inside = std::make_shared<const Material>(ReadMaterial(v, depth + 1));
        }
        return m;
    }

    // texture_map: a pattern (a pigment's keys, or `pattern: average`) and its `textures`: one
    // material per cell for a discrete pattern, else [value, material] items (values not
    // decreasing; for average, the weights). The textures' own patterns are in the object's
    // space, as every pattern is (unlike POV-Ray's, which sit in the map's pattern space), but
    // are evaluated where the map's turbulence moved the point.
    TextureMapDesc ReadTextureMap(const YAML::Node &n, int depth) const {
        ExpectMap(n, "'texture_map'");
        CheckKeys(n, "'texture_map'", PatternKeys({"textures"}));
        if (++mapDepth_ > kMaxTextureMapDepth) {
            --mapDepth_;
            Fail(n, "texture maps nested deeper than " + std::to_string(kMaxTextureMapDepth));
        }
        TextureMapDesc map;
        const YAML::Node kind = n["pattern"];
        map.average = kind.IsDefined() && kind.IsScalar() && kind.Scalar() == "average";
        if (map.average) {
            if (const YAML::Node v = n["transform"]; v.IsDefined())
                map.objectFromPattern = ReadTransform(v).Compose();
            map.pattern.kind = PatternDesc::Kind::Gradient;
        } else {
            // An image_map texture map is POV-Ray's material_map (its image read as stored).
            readingBumpMap_ = kind.IsDefined() && kind.IsScalar() && kind.Scalar() == "image_map";
            const PigmentDesc pig = ReadPigment(n, false);
            readingBumpMap_ = false;
            map.pattern = pig.pattern;
            map.objectFromPattern = pig.objectFromPattern;
        }
        const YAML::Node list = n["textures"];
        if (!list.IsDefined()) Fail(n, "a texture_map needs 'textures'");
        ExpectList(list, "'textures'");
        const bool material = map.pattern.kind == PatternDesc::Kind::ImageMap;
        const bool discrete = !map.average && (map.pattern.Discrete() || material);
        for (const YAML::Node &e : list) {
            if (discrete) {
                map.textures.push_back(ReadMaterial(e, depth));
                continue;
            }
            if (!e.IsSequence() || e.size() != 2)
                Fail(e, "expected a texture_map entry [value, material], got " + Describe(e));
            const double v = Number(e[0]);
            if (!map.average && !map.values.empty() && v < map.values.back())
                Fail(e, "texture_map values must not decrease");
            map.values.push_back(v);
            map.textures.push_back(ReadMaterial(e[1], depth));
        }
        if (discrete && !material && map.textures.size() != size_t(map.pattern.Cells()))
            Fail(list, "pattern '" + std::string(kPatternNames[int(map.pattern.kind)]) +
                           "' needs " + std::to_string(map.pattern.Cells()) + " textures, got " +
                           std::to_string(map.textures.size()));
        if (map.textures.empty()) Fail(list, "a texture_map needs at least one texture");
        --mapDepth_;
        return map;
    }

    // reflection: one value or colour (facing and grazing alike), or
    // {min, max, fresnel, falloff, exponent, metallic} as POV-Ray's reflection { }.
    void ReadReflection(const YAML::Node &v, Material &m) const {
        if (!v.IsMap()) {
            m.reflectionMin = m.reflectionMax = Color(v);
            return;
        }
        CheckKeys(v, "'reflection'", {"min", "max", "fresnel", "falloff", "exponent", "metallic"});
        if (const YAML::Node a = v["min"]; a.IsDefined()) m.reflectionMin = Color(a);
        m.reflectionMax = m.reflectionMin;
        if (const YAML::Node a = v["max"]; a.IsDefined()) m.reflectionMax = Color(a);
        if (const YAML::Node a = v["fresnel"]; a.IsDefined()) m.fresnel = Bool(a);
        if (const YAML::Node a = v["falloff"]; a.IsDefined()) m.reflectionFalloff = Number(a);
        if (const YAML::Node a = v["exponent"]; a.IsDefined()) {
            m.reflectionExponent = Number(a);
            if (m.reflectionExponent == 0) Fail(a, "reflection exponent must not be 0");
        }
        if (const YAML::Node a = v["metallic"]; a.IsDefined()) m.reflectionMetallic = Number(a);
    }

    SkySphereDesc ReadSky(const YAML::Node &n) const {
        ExpectMap(n, "'sky_sphere'");
        CheckKeys(n, "'sky_sphere'", {"pigments", "emission"});
        SkySphereDesc sky;
        if (const YAML::Node v = n["emission"]; v.IsDefined()) sky.emission = Color(v);
        if (const YAML::Node v = n["pigments"]; v.IsDefined()) {
            ExpectList(v, "'pigments' (colours or patterns, the last on top)");
            for (const YAML::Node &p : v) {
                SkyPigment l;
                if (p.IsMap())
                    l.pattern = std::make_shared<const PigmentDesc>(ReadPigment(p));
                else
                    l.color = ColorFTOf(p);
                sky.layers.push_back(l);
            }
        }
        return sky;
    }

    // A rainbow: angle and width (degrees), distance, direction, up, jitter, arc_angle and
    // falloff_angle (degrees, 0..360), color_map; checked as POV-Ray checks its rainbows.
    RainbowDesc ReadRainbow(const YAML::Node &n) const {
        ExpectMap(n, "a rainbow");
        CheckKeys(n, "a rainbow",
                  {"angle", "width", "distance", "direction", "up", "jitter", "arc_angle",
                   "falloff_angle", "color_map"});
        RainbowDesc rb;
        rb.loc = Loc(n);
        if (const YAML::Node v = n["angle"]; v.IsDefined()) rb.angle = Number(v);
        if (const YAML::Node v = n["width"]; v.IsDefined()) rb.width = Number(v);
        if (const YAML::Node v = n["distance"]; v.IsDefined()) rb.distance = Number(v);
        if (const YAML::Node v = n["jitter"]; v.IsDefined()) rb.jitter = Number(v);
        if (const YAML::Node v = n["direction"]; v.IsDefined()) rb.direction = Vector(v);
        if (const YAML::Node v = n["up"]; v.IsDefined()) rb.up = Vector(v);
        auto angle = [&](const YAML::Node &v) {
            const double a = Number(v);
            if (!(a >= 0 && a <= 360)) Fail(v, "a rainbow angle is 0 to 360 degrees");
            return a;
        };
        const YAML::Node arc = n["arc_angle"], falloff = n["falloff_angle"];
        if (arc.IsDefined()) rb.arcAngle = rb.falloffAngle = angle(arc);
        if (falloff.IsDefined()) rb.falloffAngle = angle(falloff);
        if (rb.arcAngle < rb.falloffAngle)
            Fail(n, "a rainbow's arc_angle is smaller than its falloff_angle");
        if (!(Length(rb.direction) > 0) || !(Length(rb.up) > 0))
            Fail(n, "a rainbow's direction and up must be non-zero vectors");
        if (std::abs(1 - std::abs(Dot(Normalize(rb.up), Normalize(rb.direction)))) < 1e-10)
            Fail(n, "a rainbow's up and direction are co-linear");
        const YAML::Node map = n["color_map"];
        if (!map.IsDefined()) Fail(n, "a rainbow needs a 'color_map'");
        ExpectList(map, "'color_map' (items like [value, [r, g, b, filter, transmit]])");
        for (const YAML::Node &e : map) {
            if (!e.IsSequence() || e.size() != 2)
                Fail(e, "expected a colour map entry [value, colour], got " + Describe(e));
            rb.colorMap.push_back({Number(e[0]), ColorFTOf(e[1]), nullptr});
            if (rb.colorMap.size() > 1 &&
                rb.colorMap.back().value < rb.colorMap[rb.colorMap.size() - 2].value)
                Fail(e, "colour map values must not decrease");
        }
        if (rb.colorMap.empty()) Fail(map, "a rainbow's color_map needs an entry");
        return rb;
    }

    FogDesc ReadFog(const YAML::Node &n) const {
        ExpectMap(n, "a fog");
        CheckKeys(n, "a fog",
                  {"type", "distance", "color", "turbulence", "turb_depth", "octaves", "omega",
                   "lambda", "offset", "alt", "up"});
        FogDesc f;
        f.loc = Loc(n);
        if (const YAML::Node v = n["type"]; v.IsDefined()) {
            const std::string t = String(v, "a fog type");
            if (t != "constant" && t != "ground")
                Fail(v, "unknown fog type '" + t + "' (expected constant or ground)");
            f.type = t == "ground" ? 2 : 1;
        }
        if (const YAML::Node v = n["distance"]; v.IsDefined()) f.distance = Positive(v, "distance");
        if (const YAML::Node v = n["color"]; v.IsDefined()) f.color = ColorFTOf(v);
        if (const YAML::Node v = n["turbulence"]; v.IsDefined()) f.turbulence = Vector(v);
        if (const YAML::Node v = n["turb_depth"]; v.IsDefined()) f.turbDepth = Number(v);
        if (const YAML::Node v = n["octaves"]; v.IsDefined())
            f.octaves = IntIn(v, "octaves", 1, 10);
        if (const YAML::Node v = n["omega"]; v.IsDefined()) f.omega = float(Number(v));
        if (const YAML::Node v = n["lambda"]; v.IsDefined()) f.lambda = float(Number(v));
        if (const YAML::Node v = n["offset"]; v.IsDefined()) f.offset = Number(v);
        if (const YAML::Node v = n["alt"]; v.IsDefined()) f.alt = Number(v);
        if (const YAML::Node v = n["up"]; v.IsDefined()) f.up = Vector(v);
        if (!(Length(f.up) > 0)) Fail(n, "a fog's up must be a non-zero vector");
        if (f.type == 2 && f.alt == 0) Fail(n, "a ground fog's alt must not be 0");
        return f;
    }

    // [r, g, b] or [r, g, b, filter, transmit]
    ColorFT ColorFTOf(const YAML::Node &n) const {
        if (n.IsSequence() && n.size() == 5) {
            std::vector<double> v = Numbers(n, 5);
            return {{v[0], v[1], v[2]}, v[3], v[4]};
        }
        return {Color(n), 0, 0};
    }

    NormalDesc ReadNormal(const YAML::Node &n) const {
        ExpectMap(n, "a normal");
        CheckKeys(n, "a normal",
                  PatternKeys({"form", "bump_size", "accuracy", "slope_map", "normal_map"}));
        NormalDesc nd;
        // An image_map normal is POV-Ray's bump_map.
        readingBumpMap_ = n["pattern"].IsDefined() && n["pattern"].IsScalar() &&
                          n["pattern"].Scalar() == "image_map";
        const PigmentDesc pig = ReadPigment(n, false);
        readingBumpMap_ = false;
        nd.pattern = pig.pattern;
        nd.objectFromPattern = pig.objectFromPattern;
        if (const YAML::Node v = n["form"]; v.IsDefined()) {
            const std::string f = String(v, "a normal form");
            using F = NormalDesc::Form;
            if (f == "bumps")
                nd.form = F::Bumps;
            else if (f == "dents")
                nd.form = F::Dents;
            else if (f == "wrinkles")
                nd.form = F::Wrinkles;
            else
                Fail(v, "unknown normal form '" + f + "' (expected bumps, dents or wrinkles)");
        }
        if (const YAML::Node v = n["bump_size"]; v.IsDefined()) nd.amount = Number(v);
        if (const YAML::Node v = n["accuracy"]; v.IsDefined())
            nd.accuracy = Positive(v, "accuracy");
        if (const YAML::Node v = n["slope_map"]; v.IsDefined()) {
            ExpectList(v, "'slope_map' (items like [value, height, slope])");
            for (const YAML::Node &e : v) {
                const std::vector<double> x = Numbers(e, 3);
                nd.slopeMap.push_back({x[0], x[1], x[2]});
            }
        }
        // normal_map: [value, normal] items (null: the normal as it comes); for a discrete
        // pattern one a cell, valued by its index; for average the weights.
        if (const YAML::Node v = n["normal_map"]; v.IsDefined()) {
            ExpectList(v, "'normal_map' (items like [value, {normal}] or [value, null])");
            for (const YAML::Node &e : v) {
                if (!e.IsSequence() || e.size() != 2)
                    Fail(e, "expected a normal map entry [value, {normal}], got " + Describe(e));
                NormalMapEntry entry;
                entry.value = Number(e[0]);
                if (!e[1].IsNull()) {
                    if (++pigmentDepth_ > kMaxPigmentDepth)
                        Fail(e[1],
                             "normals nested deeper than " + std::to_string(kMaxPigmentDepth));
                    entry.normal = std::make_shared<const NormalDesc>(ReadNormal(e[1]));
                    --pigmentDepth_;
                }
                if (nd.pattern.kind != PatternDesc::Kind::Average && !nd.normalMap.empty() &&
                    entry.value < nd.normalMap.back().value)
                    Fail(e, "normal map values must not decrease");
                nd.normalMap.push_back(std::move(entry));
            }
        }
        if (nd.pattern.kind == PatternDesc::Kind::Average && nd.normalMap.empty())
            Fail(n, "an average normal needs a 'normal_map'");
        return nd;
    }

    // A pattern's keys (pigments, normals, texture maps), and `extra`.
    static std::vector<const char *> PatternKeys(std::vector<const char *> extra) {
        for (const char *k :
             {"pattern",      "gradient",     "arms",      "brick_size", "mortar",
              "wave",         "exponent",     "frequency", "phase",      "turbulence",
              "octaves",      "omega",        "lambda",    "agate_turb", "noise_generator",
              "crackle_form", "metric",       "offset",    "solid",      "number_of_waves",
              "pigment",      "file",         "map_type",  "once",       "interpolate",
              "filter_all",   "transmit_all", "gamma",     "repeat",     "image_offset",
              "warps",        "transform",    "function",  "functions",  "control0",
              "control1"})
            extra.push_back(k);
        return extra;
    }

    // warps: a list, in the order the point meets them after `transform` (a map with
    // black_hole is one, whatever other keys it has): {transform: [...]},
    // {turbulence: v, octaves, omega, lambda}, {repeat: v, offset, flip}, {black_hole: centre,
    // radius, falloff, strength, inverse, repeat, turbulence}.
    std::vector<WarpDesc> ReadWarps(const YAML::Node &list) const {
        ExpectList(list, "'warps'");
        if (list.size() > kMaxWarps)
            Fail(list, "more than " + std::to_string(kMaxWarps) + " warps on one pattern");
        std::vector<WarpDesc> warps;
        using K = WarpDesc::Kind;
        for (const YAML::Node &n : list) {
            ExpectMap(n, "a warp");
            WarpDesc w;
            if (n["transform"].IsDefined()) {
                CheckKeys(n, "a transform warp", {"transform"});
                w.transform = ReadTransform(n["transform"]).Compose();
            } else if (const YAML::Node b = n["black_hole"]; b.IsDefined()) {
                CheckKeys(n, "a black_hole warp",
                          {"black_hole", "radius", "falloff", "strength", "inverse", "repeat",
                           "turbulence"});
                w.kind = K::BlackHole;
                w.center = Point3(Vector(b));
                if (const YAML::Node v = n["radius"]; v.IsDefined())
                    w.radius = Positive(v, "radius");
                if (const YAML::Node v = n["falloff"]; v.IsDefined()) w.falloff = Number(v);
                if (const YAML::Node v = n["strength"]; v.IsDefined()) w.strength = Number(v);
                if (const YAML::Node v = n["inverse"]; v.IsDefined()) w.inverse = Bool(v);
                if (const YAML::Node v = n["repeat"]; v.IsDefined())
                    w.repeat = Vector(v), w.repeats = true;
                if (const YAML::Node v = n["turbulence"]; v.IsDefined())
                    w.uncertainty = Vector(v), w.uncertain = true;
            } else if (const YAML::Node t = n["turbulence"]; t.IsDefined()) {
                CheckKeys(n, "a turbulence warp", {"turbulence", "octaves", "omega", "lambda"});
                w.kind = K::Turbulence;
                w.turbulence = Vector(t);
                if (const YAML::Node v = n["octaves"]; v.IsDefined())
                    w.octaves = IntIn(v, "octaves", 1, 10);
                if (const YAML::Node v = n["omega"]; v.IsDefined()) w.omega = float(Number(v));
                if (const YAML::Node v = n["lambda"]; v.IsDefined()) w.lambda = float(Number(v));
            } else if (const YAML::Node r = n["repeat"]; r.IsDefined()) {
                CheckKeys(n, "a repeat warp", {"repeat", "offset", "flip"});
                w.kind = K::Repeat;
                const Vec3 v = Vector(r);
                int axes = 0;
                for (int k = 0; k < 3; ++k)
                    if (v[k] != 0) w.axis = k, ++axes;
                if (axes != 1)
                    Fail(r, "a repeat warp's vector must lie along one axis, got " + Describe(r));
                w.width = v[w.axis];
                if (const YAML::Node o = n["offset"]; o.IsDefined()) w.offset = Vector(o);
                if (const YAML::Node f = n["flip"]; f.IsDefined()) {
                    const Vec3 flip = Vector(f);
                    for (int k = 0; k < 3; ++k) w.flip[k] = flip[k] != 0 ? -1 : 1;
                }
            } else {
                Fail(n, "a warp is one of transform, turbulence, repeat or black_hole, got " +
                            Describe(n));
            }
            warps.push_back(w);
        }
        return warps;
    }

    // An image_map's keys; the file is read now (relative to the scene's folder), decoded by
    // the scene's gamma rules as the SDL reader decodes it.
    std::shared_ptr<const ImageMapDesc> ReadImageMap(const YAML::Node &n,
                                                     const YAML::Node &file) const {
        auto im = std::make_shared<ImageMapDesc>();
        im->file = String(file, "an image file name");
        namespace fs = std::filesystem;
        fs::path path(im->file);
        if (path.is_relative()) path = fs::path(File()).parent_path() / path;
        im->path = path.string();
        if (const YAML::Node v = n["map_type"]; v.IsDefined()) {
            im->mapType = Integer(v);
            if (im->mapType != 0 && im->mapType != 1 && im->mapType != 2 && im->mapType != 5)
                Fail(v,
                     "map_type must be 0 (planar), 1 (spherical), 2 (cylindrical) or 5 "
                     "(torus), got " +
                         std::to_string(im->mapType));
        }
        if (const YAML::Node v = n["interpolate"]; v.IsDefined()) {
            im->interpolate = Integer(v);
            if (im->interpolate != 0 && im->interpolate != 2 && im->interpolate != 3 &&
                im->interpolate != 4)
                Fail(v,
                     "interpolate must be 0 (none), 2 (bilinear), 3 (bicubic) or 4 "
                     "(normalized distance), got " +
                         std::to_string(im->interpolate));
        }
        if (const YAML::Node v = n["once"]; v.IsDefined()) im->once = Bool(v);
        if (const YAML::Node v = n["filter_all"]; v.IsDefined()) im->filterAll = Number(v);
        if (const YAML::Node v = n["transmit_all"]; v.IsDefined()) im->transmitAll = Number(v);
        if (const YAML::Node v = n["gamma"]; v.IsDefined())
            im->gamma = v.IsScalar() && v.Scalar() == "srgb" ? -1 : Positive(v, "gamma");
        if (const YAML::Node v = n["repeat"]; v.IsDefined()) {
            const std::vector<double> r = Numbers(v, 2);
            if (!(r[0] > 0) || !(r[1] > 0)) Fail(v, "repeat must be > 0");
            im->repeatU = r[0], im->repeatV = r[1];
        }
        if (const YAML::Node v = n["image_offset"]; v.IsDefined()) {
            const std::vector<double> o = Numbers(v, 2);
            im->offsetU = o[0], im->offsetV = o[1];
        }
        ImageDecoding how;
        how.maxPixels = limits_.imagePixels;
        how.gammaCorrect = !settings_.gammaOff;
        how.workingGamma = settings_.workingGamma;
        if (settings_.legacyOpacity) how.defaultGamma = settings_.workingGamma;
        if (readingBumpMap_) {  // a normal's image: heights as stored, or linear from its gamma
            im->bump = true;
            how.gammaCorrect = im->gamma != 0;
            how.workingGamma = how.defaultGamma = 1;
        }
        if (im->gamma != 0) how.overrideGamma = true, how.fileGamma = im->gamma;
        auto pixels = std::make_shared<ImagePixels>();
        std::string error;
        if (!ReadImagePixels(im->path, how, pixels.get(), &error))
            Fail(file, "cannot read image '" + im->file + "': " + error);
        im->pixels = pixels;
        return im;
    }

    PigmentDesc ReadPigment(const YAML::Node &n, bool colored = true) const {
        if (colored) ExpectMap(n, "a pigment");
        if (colored) CheckKeys(n, "a pigment", PatternKeys({"colors", "color_map", "uv_mapping"}));
        PigmentDesc pig;
        const YAML::Node kind = n["pattern"];
        if (!kind.IsDefined()) Fail(n, "a pigment needs a 'pattern' (checker, gradient, ...)");
        const std::string name = String(kind, "a pattern name");
        bool known = false;
        std::string names;
        for (size_t i = 0; i < std::size(kPatternNames); ++i) {
            names += std::string(names.empty() ? "" : ", ") + kPatternNames[i];
            if (name == kPatternNames[i]) pig.pattern.kind = PatternDesc::Kind(i), known = true;
        }
        if (!known) Fail(kind, "unknown pattern '" + name + "' (expected one of: " + names + ")");
        if (const YAML::Node v = n["uv_mapping"]; colored && v.IsDefined()) {
            if (pigmentDepth_ > 0)
                Fail(v,
                     "uv_mapping belongs on a material's pigment (a nested pigment is in its "
                     "outer pigment's space)");
            pig.uvMapping = Bool(v);
        }
        PatternDesc &p = pig.pattern;
        if (const YAML::Node v = n["gradient"]; v.IsDefined()) p.gradient = Vector(v);
        if (const YAML::Node v = n["arms"]; v.IsDefined()) p.arms = IntIn(v, "arms", -1000, 1000);
        if (const YAML::Node v = n["brick_size"]; v.IsDefined()) p.brickSize = Vector(v);
        if (const YAML::Node v = n["mortar"]; v.IsDefined()) p.mortar = Number(v);
        if (const YAML::Node v = n["frequency"]; v.IsDefined()) p.frequency = Number(v);
        if (const YAML::Node v = n["phase"]; v.IsDefined()) p.phase = Number(v);
        if (const YAML::Node v = n["exponent"]; v.IsDefined()) p.exponent = Number(v);
        if (const YAML::Node v = n["turbulence"]; v.IsDefined()) p.turbulence = Vector(v);
        if (const YAML::Node v = n["octaves"]; v.IsDefined())
            p.octaves = IntIn(v, "octaves", 1, 10);
        if (const YAML::Node v = n["omega"]; v.IsDefined()) p.omega = float(Number(v));
        if (const YAML::Node v = n["lambda"]; v.IsDefined()) p.lambda = float(Number(v));
        if (const YAML::Node v = n["agate_turb"]; v.IsDefined()) p.agateTurbulence = Number(v);
        if (const YAML::Node v = n["noise_generator"]; v.IsDefined())
            p.noiseGenerator = IntIn(v, "noise_generator", 1, 3);
        using K = PatternDesc::Kind;
        auto only = [&](const char *key, bool allowed, const char *pattern) {
            const YAML::Node v = n[key];
            if (v.IsDefined() && !allowed)
                Fail(v, std::string("'") + key + "' belongs to the " + pattern + " pattern");
            return v;
        };
        const bool crackle = p.kind == K::Crackle;
        if (const YAML::Node v = only("crackle_form", crackle, "crackle"); v.IsDefined())
            p.crackleForm = Vector(v);
        if (const YAML::Node v = only("metric", crackle, "crackle"); v.IsDefined())
            p.crackleMetric = Positive(v, "metric");
        if (const YAML::Node v = only("offset", crackle, "crackle"); v.IsDefined())
            p.crackleOffset = Number(v);
        if (const YAML::Node v = only("solid", crackle, "crackle"); v.IsDefined())
            p.crackleSolid = Bool(v);
        if (const YAML::Node v = only("number_of_waves", p.kind == K::Ripples || p.kind == K::Waves,
                                      "ripples or waves");
            v.IsDefined())
            p.waves = IntIn(v, "number_of_waves", 1, kMaxPatternWaves);
        for (const char *key : {"control0", "control1"})
            if (const YAML::Node v = only(key, p.kind == K::Quilted, "quilted"); v.IsDefined())
                (key[7] == '0' ? p.control0 : p.control1) = Number(v);
        const YAML::Node inner = only("pigment", p.kind == K::PigmentPattern, "pigment_pattern");
        const bool image = p.kind == K::ImageMap;
        for (const char *key : {"map_type", "once", "interpolate", "filter_all", "transmit_all",
                                "gamma", "repeat", "image_offset"})
            only(key, image, "image_map");
        if (const YAML::Node v = only("file", image, "image_map"); image) {
            if (!v.IsDefined()) Fail(n, "pattern 'image_map' needs a 'file'");
            p.image = ReadImageMap(n, v);
        }
        if (p.kind == K::PigmentPattern && !inner.IsDefined())
            Fail(n, "pattern 'pigment_pattern' needs a 'pigment' (a pattern map)");
        if (const YAML::Node v = n["warps"]; v.IsDefined()) p.warps = ReadWarps(v);
        if (const YAML::Node v = n["wave"]; v.IsDefined()) {
            const std::string w = String(v, "a wave name");
            bool found = false;
            for (size_t i = 0; i < std::size(kWaveNames); ++i)
                if (w == kWaveNames[i]) p.wave = PatternDesc::Wave(i), found = true;
            if (!found)
                Fail(v, "unknown wave '" + w +
                            "' (expected ramp, sine, triangle, scallop, cubic or poly)");
        }
        // A cell or map entry is a colour, or a pigment of its own (a map, in this pattern's
        // space), nested at most kMaxPigmentDepth deep.
        auto nested = [&](const YAML::Node &c) -> std::shared_ptr<const PigmentDesc> {
            if (!c.IsMap()) return nullptr;
            if (++pigmentDepth_ > kMaxPigmentDepth)
                Fail(c, "pigments nested deeper than " + std::to_string(kMaxPigmentDepth));
            auto sub = std::make_shared<const PigmentDesc>(ReadPigment(c));
            --pigmentDepth_;
            return sub;
        };
        // function: an expression, and the pattern and pigment functions it calls by name.
        const YAML::Node fnText = only("function", p.kind == K::Function, "function");
        const YAML::Node fnList = only("functions", p.kind == K::Function, "function");
        if (p.kind == K::Function) {
            if (!fnText.IsDefined())
                Fail(n, "pattern 'function' needs a 'function' (an expression in x, y, z)");
            auto f = std::make_shared<FunctionPatternDesc>();
            f->expression = String(fnText, "an expression");
            if (fnList.IsDefined()) {
                ExpectList(fnList, "'functions' (items {name, pattern} or {name, pigment})");
                for (const YAML::Node &e : fnList) {
                    ExpectMap(e, "a called function ({name, pattern} or {name, pigment})");
                    CheckKeys(e, "a called function", {"name", "pattern", "pigment"});
                    FunctionPatternDesc::Called c;
                    const YAML::Node name = e["name"];
                    if (!name.IsDefined()) Fail(e, "a called function needs a 'name'");
                    c.name = String(name, "a function name");
                    const bool word =
                        !c.name.empty() &&
                        (std::isalpha(static_cast<unsigned char>(c.name[0])) || c.name[0] == '_') &&
                        std::all_of(c.name.begin(), c.name.end(), [](char ch) {
                            return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
                        });
                    if (!word)
                        Fail(name,
                             "a function name is letters, digits and '_', got '" + c.name + "'");
                    for (const FunctionPatternDesc::Called &o : f->functions)
                        if (o.name == c.name)
                            Fail(name, "duplicate function name '" + c.name + "'");
                    const YAML::Node pat = e["pattern"], pigm = e["pigment"];
                    if (pat.IsDefined() == pigm.IsDefined())
                        Fail(e,
                             "a called function has one of 'pattern' (its value) or 'pigment' "
                             "(its colour)");
                    c.pigment = pigm.IsDefined();
                    const YAML::Node body = c.pigment ? pigm : pat;
                    ExpectMap(body, c.pigment ? "a pigment" : "a pattern");
                    if (!c.pigment) CheckKeys(body, "a function's pattern", PatternKeys({}));
                    if (++pigmentDepth_ > kMaxPigmentDepth)
                        Fail(body,
                             "pigments nested deeper than " + std::to_string(kMaxPigmentDepth));
                    c.source = std::make_shared<const PigmentDesc>(ReadPigment(body, c.pigment));
                    --pigmentDepth_;
                    f->functions.push_back(std::move(c));
                }
            }
            if (std::optional<std::string> err = CompileFunctionPattern(*f))
                Fail(fnText, "function: " + *err);
            p.function = f;
        }
        // pigment_pattern's pigment: a pattern map in this pattern's space.
        if (inner.IsDefined()) {
            ExpectMap(inner, "pigment_pattern's 'pigment' (a pattern map)");
            p.pigment = nested(inner);
        }
        if (const YAML::Node v = n["colors"]; v.IsDefined()) {
            ExpectList(v, "'colors' (one colour or pigment per cell)");
            for (const YAML::Node &c : v) {
                auto sub = nested(c);
                pig.colors.push_back(sub ? ColorFT{} : ColorFTOf(c));
                if (sub) {
                    pig.cellPigments.resize(v.size());
                    pig.cellPigments[pig.colors.size() - 1] = sub;
                }
            }
        }
        if (const YAML::Node v = n["color_map"]; v.IsDefined()) {
            ExpectList(v, "'color_map' (items like [value, [r, g, b]] or [value, {pigment}])");
            for (const YAML::Node &e : v) {
                if (!e.IsSequence() || e.size() != 2)
                    Fail(e, "expected a colour map entry [value, [r, g, b]], got " + Describe(e));
                auto sub = nested(e[1]);
                pig.colorMap.push_back({Number(e[0]), sub ? ColorFT{} : ColorFTOf(e[1]), sub});
                // An average's values are weights, in any order.
                if (p.kind != K::Average && pig.colorMap.size() > 1 &&
                    pig.colorMap.back().value < pig.colorMap[pig.colorMap.size() - 2].value)
                    Fail(e, "colour map values must not decrease");
            }
        }
        if (!colored) {
            if (const YAML::Node v = n["transform"]; v.IsDefined())
                pig.objectFromPattern = ReadTransform(v).Compose();
            return pig;
        }
        if (p.Discrete() && pig.colors.size() != size_t(p.Cells()))
            Fail(n, "pattern '" + name + "' needs " + std::to_string(p.Cells()) + " colors, got " +
                        std::to_string(pig.colors.size()));
        if (!p.Discrete() && p.kind != K::ImageMap && pig.colorMap.empty())
            Fail(n, "pattern '" + name + "' needs a color_map");
        if (p.kind == K::ImageMap && n["color_map"].IsDefined())
            Fail(n["color_map"], "an image_map takes its colours from its file, not a color_map");
        if (const YAML::Node v = n["transform"]; v.IsDefined())
            pig.objectFromPattern = ReadTransform(v).Compose();
        return pig;
    }

    // ---- objects --------------------------------------------------------------------------------

    // A material by name (one of the scene's `materials`) or inline.
    Material MaterialRef(const YAML::Node &v) const {
        if (v.IsMap()) return ReadMaterial(v);
        const std::string name = String(v);
        auto it = materials_->find(name);
        if (it == materials_->end()) {
            std::string known;
            for (const auto &[defined, m] : *materials_)
                known += (known.empty() ? "" : ", ") + defined;
            Fail(v, "unknown material '" + name +
                        "' (defined: " + (known.empty() ? "none" : known) + ")");
        }
        return it->second;
    }

    ObjectDesc ReadObject(const YAML::Node &n) const {
        ExpectMap(n, "an object");
        ObjectDesc o;
        o.loc = Loc(n);
        // A default YAML::Node is defined (null), so the shape's place is kept in an optional.
        std::optional<std::pair<YAML::Node, YAML::Node>> shape;
        std::set<std::string> seen;
        for (const auto &kv : n) {
            NoteEmpty(kv.first, kv.second);
            std::string k = KeyName(kv.first);
            if (Contains(kShapeKeys, k)) {
                if (shape)
                    Fail(kv.first, "an object has exactly one shape, got '" +
                                       shape->first.Scalar() + "' and '" + k + "'");
                shape.emplace(kv.first, kv.second);
            } else if (!Contains(kObjectKeys, k)) {
                Fail(kv.first, "unknown key '" + k + "' in an object (expected a shape: " +
                                   JoinKeys(kShapeKeys) + "; or: " + JoinKeys(kObjectKeys) + ")");
            }
            if (!seen.insert(k).second) Fail(kv.first, "duplicate key '" + k + "' in an object");
        }
        if (!shape) Fail(n, "an object needs a shape (one of: " + JoinKeys(kShapeKeys) + ")");
        o.shape = ReadShape(shape->first.Scalar(), shape->second);
        // The model's checks of the kind, each message at the field it is about.
        ValidateShape(o.shape, FieldPlaces(shape->second, o.loc), limits_);

        if (const YAML::Node v = n["name"]; v.IsDefined()) o.name = String(v);
        if (const YAML::Node v = n["material"]; v.IsDefined()) {
            if (!v.IsMap()) o.materialName = String(v);
            o.material = MaterialRef(v);
        }
        if (const YAML::Node v = n["transform"]; v.IsDefined()) o.transform = ReadTransform(v);
        if (const YAML::Node v = n["bounded_by"]; v.IsDefined())
            o.boundedBy = std::make_shared<const ObjectDesc>(ReadObject(v));
        if (const YAML::Node v = n["clipped_by"]; v.IsDefined())
            o.clippedBy = std::make_shared<const ObjectDesc>(ReadObject(v));
        if (const YAML::Node v = n["bound_mode"]; v.IsDefined()) {
            std::string m = v.IsScalar() ? v.Scalar() : "";
            if (m != "clip" && m != "ray")
                Fail(v,
                     "'bound_mode' is clip (bounded_by restricts the object, the default) or "
                     "ray (POV-Ray's rule: the bound only selects the rays that test it)");
            if (!o.boundedBy) Fail(v, "'bound_mode' needs a 'bounded_by'");
            o.boundMode = m == "ray" ? ObjectDesc::BoundMode::Ray : ObjectDesc::BoundMode::Clip;
        }
        if (const YAML::Node v = n["inverse"]; v.IsDefined()) o.inverse = Bool(v);
        if (const YAML::Node v = n["no_image"]; v.IsDefined()) o.noImage = Bool(v);
        if (const YAML::Node v = n["no_reflection"]; v.IsDefined()) o.noReflection = Bool(v);
        if (const YAML::Node v = n["no_shadow"]; v.IsDefined()) o.noShadow = Bool(v);
        if (const YAML::Node v = n["double_illuminate"]; v.IsDefined())
            o.doubleIlluminate = Bool(v);
        if (const YAML::Node v = n["solver"]; v.IsDefined()) o.solver = Solver(v);
        if (const YAML::Node v = n["accuracy"]; v.IsDefined()) o.accuracy = Accuracy(v);
        if (const YAML::Node v = n["povray_sturm"]; v.IsDefined()) o.povSturm = Bool(v);
        return o;
    }

    // Where each field of the shape node `n` was written, for the model's checks: the field's
    // value if it is there, else the node itself; the shape as a whole ("") at `whole`.
    FieldPlace FieldPlaces(const YAML::Node &n, const FileLoc &whole) const {
        return [this, n, whole](std::string_view field) {
            if (field.empty()) return whole;
            if (n.IsMap())
                if (const YAML::Node v = n[std::string(field)]; v.IsDefined()) return Loc(v);
            if (n.IsSequence() && n.size() == 2 && (field == "corner1" || field == "corner2"))
                return Loc(n[field == "corner1" ? 0 : 1]);  // box: [corner1, corner2]
            return Loc(n);
        };
    }

    ShapeDesc ReadShape(const std::string &kind, const YAML::Node &n) const {
        const std::string what = "'" + kind + "'";
        if (kind == "union" || kind == "intersection" || kind == "difference" || kind == "merge") {
            CsgDesc c;
            c.op = kind == "union"          ? CsgDesc::Op::Union
                   : kind == "intersection" ? CsgDesc::Op::Intersection
                   : kind == "difference"   ? CsgDesc::Op::Difference
                                            : CsgDesc::Op::Merge;
            ExpectList(n, what);
            if (n.size() == 0) Fail(n, what + " needs at least one object");
            for (const YAML::Node &child : n) c.children.push_back(ReadObject(child));
            return c;
        }
        if (kind == "blob") {
            BlobDesc b = ReadBlobShape(n, *this, limits_);
            // The components' own materials, read here where the scene's materials are known
            // (the listed components come before the generated ones).
            if (const YAML::Node list = n["components"]; list.IsDefined() && list.IsSequence())
                for (size_t i = 0; i < list.size() && i < b.components.size(); ++i)
                    if (const YAML::Node v = list[i]["material"]; v.IsDefined())
                        b.components[i].material = std::make_shared<const Material>(MaterialRef(v));
            return b;
        }
        if (kind == "blob_tree") return ReadBlobTreeShape(n, *this);
        if (kind == "mesh") return ReadMesh(n);
        if (kind == "box" && n.IsSequence()) {
            // Shorthand: box: [corner1, corner2].
            if (n.size() != 2)
                Fail(n, "expected 2 corners for 'box', got " + std::to_string(n.size()));
            return BoxDesc{Vector(n[0]), Vector(n[1])};
        }
        ExpectMap(n, what);
        if (kind == "sphere") {
            CheckKeys(n, what, {"center", "radius"});
            SphereDesc s;
            if (const YAML::Node v = n["center"]; v.IsDefined()) s.center = Vector(v);
            if (const YAML::Node v = n["radius"]; v.IsDefined()) s.radius = Number(v);
            return s;
        }
        if (kind == "plane") {
            CheckKeys(n, what, {"normal", "distance"});
            PlaneDesc p;
            if (const YAML::Node v = n["normal"]; v.IsDefined()) p.normal = Vector(v);
            if (const YAML::Node v = n["distance"]; v.IsDefined()) p.distance = Number(v);
            return p;
        }
        if (kind == "box") {
            CheckKeys(n, what, {"corner1", "corner2"});
            BoxDesc b;
            if (const YAML::Node v = n["corner1"]; v.IsDefined()) b.corner1 = Vector(v);
            if (const YAML::Node v = n["corner2"]; v.IsDefined()) b.corner2 = Vector(v);
            return b;
        }
        if (kind == "torus") {
            CheckKeys(n, what, {"major", "minor", "sheets"});
            TorusDesc t;
            if (const YAML::Node v = n["major"]; v.IsDefined()) t.major = Number(v);
            if (const YAML::Node v = n["minor"]; v.IsDefined()) t.minor = Number(v);
            if (const YAML::Node v = n["sheets"]; v.IsDefined()) {
                std::string s = String(v);
                if (s == "outer")
                    t.sheets = TorusDesc::Sheets::Outer;
                else if (s == "inner")
                    t.sheets = TorusDesc::Sheets::Inner;
                else if (s == "both")
                    t.sheets = TorusDesc::Sheets::Both;
                else
                    Fail(v, "unknown torus sheets '" + s + "' (expected: outer, inner, both)");
            }
            return t;
        }
        if (kind == "poly") return ReadPoly(n);
        if (IsSuperquadricKind(kind)) return ReadSuperquadricShape(kind, n, *this);
        return ReadQuadric(kind, n);
    }

    // Coefficients A..J in POV-Ray's order (QuadricDesc).
    QuadricDesc ReadQuadric(const std::string &kind, const YAML::Node &n) const {
        const std::string what = "'" + kind + "'";
        QuadricDesc q;
        q.form = kind;
        auto &c = q.coef;
        auto param = [&](const char *key, double def) {
            const YAML::Node v = n[key];
            return v.IsDefined() ? Positive(v, key) : def;
        };
        if (kind == "quadric") {
            CheckKeys(n, what, {"coefficients", "matrix", "slab", "open"});
            const YAML::Node co = n["coefficients"], ma = n["matrix"];
            if (co.IsDefined() == ma.IsDefined())
                Fail(n,
                     "'quadric' needs exactly one of 'coefficients' (10 numbers A..J) or "
                     "'matrix' (4x4)");
            if (co.IsDefined()) {
                std::vector<double> v = Numbers(co, 10);
                std::copy(v.begin(), v.end(), c.begin());
            } else {
                q.form = "matrix";
                c = QuadricFromMatrix(ma);
            }
        } else if (kind == "cylinder") {
            // x² + z² - r²: the infinite cylinder around y.
            CheckKeys(n, what, {"radius", "slab", "open"});
            double r = param("radius", 1);
            c = {1, 0, 1, 0, 0, 0, 0, 0, 0, -r * r};
        } else if (kind == "cone") {
            // x² + z² - (s y)²: the double cone around y, radius s·|y|.
            CheckKeys(n, what, {"slope", "slab", "open"});
            double s = param("slope", 1);
            c = {1, -s * s, 1, 0, 0, 0, 0, 0, 0, 0};
        } else if (kind == "paraboloid") {
            // x² + z² - a y: opens towards +y.
            CheckKeys(n, what, {"a", "slab", "open"});
            double a = param("a", 1);
            c = {1, 0, 1, 0, 0, 0, 0, -a, 0, 0};
        } else {
            // hyperboloid:  x² + z² - (a/b)² y² - a²  (one sheet, waist radius a at y = 0);
            // hyperboloid2: x² + z² - (a/b)² y² + a²  (two sheets, vertices at y = ±b).
            // Both approach the cone of radius (a/b)|y|.
            CheckKeys(n, what, {"a", "b", "slab", "open"});
            double a = param("a", 1), b = param("b", 1);
            double j = kind == "hyperboloid" ? -a * a : a * a;
            c = {1, -(a / b) * (a / b), 1, 0, 0, 0, 0, 0, 0, j};
        }
        q.slab = ReadSlab(n, what);
        return q;
    }

    // slab: [ylo, yhi] cuts any quadric kind to ylo < y < yhi, closed by its caps unless
    // `open: true` (POV-Ray's cylinder and cone are such a cut, in their axis frame).
    std::optional<QuadricSlab> ReadSlab(const YAML::Node &n, const std::string &what) const {
        const YAML::Node slab = n["slab"], open = n["open"];
        if (!slab.IsDefined()) {
            if (open.IsDefined()) Fail(open, what + ": 'open' needs a 'slab'");
            return std::nullopt;
        }
        std::vector<double> y = Numbers(slab, 2);  // the model checks ylo < yhi, at the slab
        QuadricSlab out{y[0], y[1], false};
        if (open.IsDefined()) out.open = Bool(open);
        return out;
    }

    // F = Xᵀ M X on X = (x, y, z, 1): the symmetric M has diagonal A, B, C, J and off-diagonals
    // D/2 (xy), E/2 (xz), F/2 (yz), G/2, H/2, I/2 (with the 1).
    std::array<double, 10> QuadricFromMatrix(const YAML::Node &n) const {
        if (!n.IsSequence() || n.size() != 4)
            Fail(n, "expected a 4x4 matrix (4 rows of 4 numbers), got " + Describe(n));
        double m[4][4];
        for (int r = 0; r < 4; ++r) {
            std::vector<double> row = Numbers(n[r], 4);
            for (int col = 0; col < 4; ++col) m[r][col] = row[col];
        }
        for (int r = 0; r < 4; ++r)
            for (int col = r + 1; col < 4; ++col)
                if (m[r][col] != m[col][r])
                    Fail(n[r][col], "quadric matrix must be symmetric: [" + std::to_string(r) +
                                        "][" + std::to_string(col) +
                                        "] = " + FormatDouble(m[r][col]) + " but [" +
                                        std::to_string(col) + "][" + std::to_string(r) +
                                        "] = " + FormatDouble(m[col][r]));
        return {m[0][0],     m[1][1],     m[2][2],     2 * m[0][1], 2 * m[0][2],
                2 * m[1][2], 2 * m[0][3], 2 * m[1][3], 2 * m[2][3], m[3][3]};
    }

    // ---- polynomials ----------------------------------------------------------------------------

    // "x4y2z" -> (4, 2, 1); "1" -> (0, 0, 0); '^' may separate a variable from its power.
    static bool ParseMonomialKey(const std::string &s, int *pw) {
        pw[0] = pw[1] = pw[2] = 0;
        if (s == "1") return true;
        if (s.empty()) return false;
        bool used[3] = {false, false, false};
        size_t i = 0;
        while (i < s.size()) {
            int var = s[i] == 'x' ? 0 : s[i] == 'y' ? 1 : s[i] == 'z' ? 2 : -1;
            if (var < 0 || used[var]) return false;
            used[var] = true;
            ++i;
            if (i < s.size() && s[i] == '^') {
                ++i;
                if (i >= s.size() || !std::isdigit(static_cast<unsigned char>(s[i]))) return false;
            }
            int p = 0;
            bool digits = false;
            while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
                p = p * 10 + (s[i] - '0');
                if (p > 1000) return false;
                digits = true;
                ++i;
            }
            pw[var] = digits ? p : 1;
            if (pw[var] == 0) return false;
        }
        return true;
    }

    PolyDesc ReadPoly(const YAML::Node &n) const {
        CheckKeys(n, "'poly'", {"degree", "terms", "expression"});
        PolyDesc p;
        const YAML::Node deg = n["degree"], terms = n["terms"], expr = n["expression"];
        if (terms.IsDefined() == expr.IsDefined())
            Fail(n,
                 "'poly' needs exactly one of 'terms' (a map like {x4: 1, \"1\": -2}) or "
                 "'expression' (a string like \"x^4 - 2\")");
        std::optional<int> declared;
        if (deg.IsDefined()) declared = IntIn(deg, "poly degree", 1, kMaxPolyDegree);

        int maxDegree = 0;
        if (terms.IsDefined()) {
            ExpectMap(terms, "'terms'");
            std::map<std::array<int, 3>, std::string> seen;
            for (const auto &kv : terms) {
                NoteEmpty(kv.first, kv.second);
                std::string key = KeyName(kv.first);
                int pw[3];
                if (!ParseMonomialKey(key, pw))
                    Fail(kv.first, "bad monomial '" + key +
                                       "' (expected x, y and z each with an optional power, "
                                       "like x4, x2y2z or xyz, or \"1\" for the constant)");
                auto [it, fresh] = seen.emplace(std::array<int, 3>{pw[0], pw[1], pw[2]}, key);
                if (!fresh) Fail(kv.first, "monomial '" + key + "' repeats '" + it->second + "'");
                int d = pw[0] + pw[1] + pw[2];
                if (d > kMaxPolyDegree)
                    Fail(kv.first, "term '" + key + "' has degree " + std::to_string(d) +
                                       ", above the maximum " + std::to_string(kMaxPolyDegree));
                if (declared && d > *declared)
                    Fail(kv.first, "term '" + key + "' has degree " + std::to_string(d) +
                                       ", above the poly's degree " + std::to_string(*declared));
                double c = Number(kv.second);
                if (c == 0) continue;
                p.terms.push_back({pw[0], pw[1], pw[2], c});
                maxDegree = std::max(maxDegree, d);
            }
            if (p.terms.empty()) Fail(terms, "poly has no non-zero term");
            // POV-Ray's order: lexicographic descending in (i, j, k).
            std::sort(p.terms.begin(), p.terms.end(), [](const Monomial &a, const Monomial &b) {
                return std::tie(a.i, a.j, a.k) > std::tie(b.i, b.j, b.k);
            });
        } else {
            p.expression = String(expr);
            auto parsed = ParsePolyExpression(p.expression);
            if (const auto *err = std::get_if<PolyParseError>(&parsed))
                throw SceneError(OffsetLoc(expr, err->offset), err->message);
            const Poly3 &poly = std::get<Poly3>(parsed);
            p.terms = poly.Terms();
            maxDegree = poly.Degree();
            if (p.terms.empty()) Fail(expr, "poly expression is zero");
            if (declared && maxDegree > *declared)
                Fail(expr, "expression has degree " + std::to_string(maxDegree) +
                               ", above the poly's degree " + std::to_string(*declared));
            if (maxDegree > kMaxPolyDegree)
                Fail(expr, "expression has degree " + std::to_string(maxDegree) +
                               ", above the maximum " + std::to_string(kMaxPolyDegree));
        }
        if (declared) {
            p.degree = *declared;
        } else {
            if (maxDegree < 1) Fail(n, "poly is a constant (it needs a term in x, y or z)");
            p.degree = maxDegree;
        }
        return p;
    }

    // ---- transforms -----------------------------------------------------------------------------

    TransformDesc ReadTransform(const YAML::Node &n) const {
        ExpectList(n, "'transform' (items like {translate: [x, y, z]}, in the order they apply)");
        TransformDesc t;
        for (const YAML::Node &item : n) {
            if (!item.IsMap() || item.size() != 1)
                Fail(item,
                     "expected one transform per item ({translate: [x, y, z]}, {rotate: "
                     "[x, y, z]}, {scale: s or [x, y, z]} or {matrix: [12 numbers]}), got " +
                         Describe(item));
            const auto kv = *item.begin();
            std::string k = KeyName(kv.first);
            const YAML::Node v = kv.second;
            TransformOp op;
            op.loc = Loc(item);
            if (k == "translate") {
                op.kind = TransformOp::Kind::Translate;
                op.v = Vector(v);
            } else if (k == "rotate") {
                op.kind = TransformOp::Kind::Rotate;
                op.v = Vector(v);
            } else if (k == "scale") {
                op.kind = TransformOp::Kind::Scale;
                if (v.IsScalar()) {
                    double s = Number(v);
                    op.v = {s, s, s};
                } else {
                    op.v = Vector(v);
                }
                if (op.v.x == 0 || op.v.y == 0 || op.v.z == 0)
                    Fail(v, "singular transform: scale has a zero component");
            } else if (k == "matrix") {
                op.kind = TransformOp::Kind::Matrix;
                std::vector<double> m = Numbers(v, 12);
                std::copy(m.begin(), m.end(), op.m.begin());
                Vec3 a{m[0], m[1], m[2]}, b{m[3], m[4], m[5]}, c{m[6], m[7], m[8]};
                double det = Dot(a, Cross(b, c));
                if (!(std::abs(det) > 1e-12 * Length(a) * Length(b) * Length(c)))
                    Fail(v, "singular transform: matrix has determinant " + FormatDouble(det));
            } else {
                Fail(kv.first,
                     "unknown transform '" + k + "' (expected: translate, rotate, scale, matrix)");
            }
            t.ops.push_back(op);
        }
        return t;
    }

    std::string_view text_;
    Limits limits_;
    RenderSettings settings_;  // the scene's, read first
    const std::map<std::string, Material> *materials_ = nullptr;
    static constexpr int kMaxTextureMapDepth = 16, kMaxPigmentDepth = 16;
    mutable int mapDepth_ = 0;  // texture maps being read, one inside the other
    // ReadImageMap is reading a bump map's or material map's image (values as stored).
    mutable bool readingBumpMap_ = false;
    mutable int pigmentDepth_ = 0;  // the same for pigments in pigments
};

}  // namespace

SceneDesc ParseNativeScene(std::string_view text, const std::string &name, const Limits &limits) {
    try {
        return Reader(text, name, limits).Read();
    } catch (const YAML::Exception &e) {
        // Anything yaml-cpp throws beyond parsing still gets a place.
        FileLoc loc{name, e.mark.line < 0 ? 0 : e.mark.line + 1,
                    e.mark.line < 0 ? 0 : e.mark.column + 1};
        throw SceneError(loc, e.msg);
    }
}

SceneDesc LoadNativeScene(const std::string &path, const Limits &limits) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw SceneError({path, 0, 0}, "cannot read the scene: it is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        int err = errno;
        throw SceneError({path, 0, 0}, std::string("cannot open the scene: ") +
                                           (err ? std::strerror(err) : "unknown reason"));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SceneError({path, 0, 0}, "cannot read the scene");
    return ParseNativeScene(text.str(), path, limits);
}

}  // namespace zs
