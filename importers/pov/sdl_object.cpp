// Objects, light sources and the camera: see sdl_object.h. Geometry is exact or an error.
#include "importers/pov/sdl_object.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "core/expr/expr.h"
#include "core/format.h"
#include "core/mutation.h"

namespace zs::pov {

namespace {

const std::set<std::string> kObjects = {
    "sphere",     "box",   "plane",    "cylinder",       "cone",       "disc",   "torus",
    "quadric",    "cubic", "quartic",  "poly",           "polynomial", "blob",   "superellipsoid",
    "isosurface", "union", "merge",    "intersection",   "difference", "object", "light_source",
    "mesh",       "mesh2", "triangle", "smooth_triangle"};
const std::set<std::string> kUnsupportedObjects = {
    "text",          "lathe",      "sor",          "prism",         "height_field",
    "julia_fractal", "parametric", "sphere_sweep", "bicubic_patch", "polygon",
    "ovus",          "lemon",      "fractal"};

}  // namespace

bool ObjectReader::IsObjectStart(const Token &t) {
    return t.kind == TokKind::Identifier &&
           (kObjects.count(t.text) || kUnsupportedObjects.count(t.text));
}

// ---- camera and lights -------------------------------------------------------------------------

CameraVal ObjectReader::ParseCamera(const Token &kw) {
    ExpectPunct("{", "after camera");
    CameraVal cam;
    cam.desc.right = Vec3{1.33, 0, 0};  // POV-Ray's default, not the native square-pixel one
    cam.desc.loc = Loc(kw);
    Token first = Peek();
    if (first.kind == TokKind::Identifier) {
        Value *v = Lookup(first.text);
        if (v && v->Kind() == VKind::Camera) {
            Next();
            cam = std::get<CameraVal>(v->d);
        }
    }
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) break;
        if (t.kind == TokKind::End) Fail(kw, "camera not closed");
        const std::string &w = t.text;
        CameraDesc &c = cam.desc;
        if (w == "perspective")
            c.type = CameraDesc::Type::Perspective;
        else if (w == "orthographic")
            c.type = CameraDesc::Type::Orthographic;
        else if (w == "location")
            c.location = ParseVector();
        else if (w == "look_at")
            c.lookAt = ParseVector();
        else if (w == "direction")
            c.direction = ParseVector();
        else if (w == "right")
            c.right = ParseVector();
        else if (w == "up")
            c.up = ParseVector();
        else if (w == "sky")
            c.sky = ParseVector();
        else if (w == "angle") {
            AcceptWord("horizontal");
            if (AcceptWord("vertical"))
                Fail(t, "angle vertical is POV-Ray 3.8; 3.7 has only the horizontal angle");
            c.angle = ParseFloat("an angle");
        } else if (w == "fisheye" || w == "ultra_wide_angle" || w == "omnimax" ||
                   w == "panoramic" || w == "cylinder" || w == "spherical" || w == "mesh_camera") {
            Fail(t,
                 "the " + w + " camera is not modelled (zeroset has perspective and orthographic)");
        } else if (w == "focal_point" || w == "aperture" || w == "blur_samples" ||
                   w == "confidence" || w == "variance") {
            Warn(t, "focal blur (" + w + ") is not modelled; the image is in focus");
            result_.approximations.push_back(Loc(t).ToString() + ": focal blur");
            if (w == "focal_point")
                ParseVector();
            else
                ParseFloat();
            if (w == "blur_samples" && AcceptPunct(",")) ParseFloat();
            RecordEdit(t, PovSourceEdit::Kind::Remove, false);
        } else if (w == "normal") {
            Warn(t, "camera normal { } (ray perturbation) is not modelled");
            SkipBlock(t);
            RecordEdit(t, PovSourceEdit::Kind::Remove);
        } else if (!ParseTransformModifier(t, cam.transforms)) {
            Fail(t, "unexpected '" + w +
                        "' in camera (expected location, look_at, angle, right, "
                        "up, direction, sky, perspective, orthographic or a transform)");
        }
    }
    return cam;
}

// ---- objects -----------------------------------------------------------------------------------

namespace {

// The y axis from 0 to 1 mapped onto base -> cap: x and z unit vectors perpendicular to it.
TransformOp AxisFrame(const Vec3 &base, const Vec3 &cap) {
    Vec3 axis = cap - base;
    Vec3 a = Normalize(axis);
    Vec3 helper = std::fabs(a.y) < 0.9 ? Vec3{0, 1, 0} : Vec3{1, 0, 0};
    Vec3 u = Normalize(Cross(helper, a));
    Vec3 w = Cross(u, a);
    TransformOp op;
    op.kind = TransformOp::Kind::Matrix;
    double v[12] = {u.x, u.y, u.z, axis.x, axis.y, axis.z, w.x, w.y, w.z, base.x, base.y, base.z};
    std::copy(v, v + 12, op.m.begin());
    return op;
}

}  // namespace

namespace {

// Collects triangles into shared, de-duplicated vertices (with their normals when smooth).
class MeshBuilder {
  public:
    // uv: the corners' texture coordinates (u0 v0 u1 v1 u2 v2), or null.
    void Add(const Vec3 (&p)[3], const Vec3 *n, const std::array<float, 6> *uv = nullptr) {
        // POV-Ray drops degenerate triangles (with a warning); so does the importer.
        if (!(Length(Cross(p[1] - p[0], p[2] - p[0])) > 0)) {
            ++degenerate_;
            return;
        }
        std::array<int, 3> tri;
        for (int k = 0; k < 3; ++k) tri[k] = Vertex(p[k], n ? n[k] : Vec3{0, 0, 0}, n != nullptr);
        tris_.push_back(tri);
        if (uv) {
            uvs_.resize(tris_.size() - 1);  // triangles without coordinates get (0, 0)
            uvs_.push_back(*uv);
        }
    }
    int Degenerate() const { return degenerate_; }
    std::shared_ptr<MeshData> Finish() {
        auto d = std::make_shared<MeshData>();
        if (!uvs_.empty()) uvs_.resize(tris_.size()), d->uvs = std::move(uvs_);
        d->triangles = std::move(tris_);
        bool smooth = false;
        for (const Corner &c : corners_) smooth = smooth || c.smooth;
        for (const Corner &c : corners_) d->vertices.push_back(c.p);
        if (smooth) {
            // Flat triangles of a mixed mesh keep their face normal at their own vertices.
            d->normals.resize(corners_.size());
            for (size_t i = 0; i < corners_.size(); ++i) d->normals[i] = corners_[i].n;
            for (const auto &t : d->triangles) {
                Vec3 face = Normalize(Cross(d->vertices[t[1]] - d->vertices[t[0]],
                                            d->vertices[t[2]] - d->vertices[t[0]]));
                for (int k : t)
                    if (!corners_[k].smooth) d->normals[k] = face;
            }
        }
        return d;
    }

  private:
    struct Corner {
        Vec3 p, n;
        bool smooth;
    };
    int Vertex(const Vec3 &p, const Vec3 &n, bool smooth) {
        // Flat corners are keyed by position and a tag, so one never takes another's normal.
        std::array<double, 7> key = {p.x, p.y, p.z, n.x, n.y, n.z, smooth ? 1.0 : 0.0};
        auto [it, fresh] = index_.try_emplace(key, int(corners_.size()));
        if (fresh) corners_.push_back({p, n, smooth});
        return it->second;
    }
    std::map<std::array<double, 7>, int> index_;
    std::vector<Corner> corners_;
    std::vector<std::array<int, 3>> tris_;
    std::vector<std::array<float, 6>> uvs_;  // empty, or up to one per triangle
    int degenerate_ = 0;
};

}  // namespace

// ---- one reader per object kind -----------------------------------------------------------

// An object being read: what every kind shares, and each kind's own state from its head (read
// right after the '{') to its finish (after the modifiers).
struct ObjectReader::ObjectRead {
    ObjectRead(ObjectReader &p, const Token &start)
        : start(start),
          kind(start.text),
          o(std::make_shared<ObjectVal>()),
          kindForBounds(kind),
          isoFnTok(start) {
        o->desc.loc = p.Loc(start);
        // `sturm` picks POV-Ray's solver; zeroset's are exact either way, so it is read and kept
        // out of the way.
        acceptSturm = [&p, this](const Token &t) {
            if (!t.IsWord("sturm")) return false;
            o->desc.povSturm = p.ParseBool();
            return true;
        };
    }
    const Token &start;
    const std::string &kind;
    std::shared_ptr<ObjectVal> o;
    std::string kindForBounds;
    // The kind's keywords allowed among the modifiers.
    std::function<bool(const Token &)> extra = [](const Token &) { return false; };
    std::function<bool(const Token &)> acceptSturm;
    bool open = false;      // cylinder, cone, isosurface
    double r1 = 0, r2 = 0;  // cylinder and cone
    Vec3 base, cap;
    std::shared_ptr<FunctionDef> isoFn;  // isosurface
    Token isoFnTok;
    std::vector<std::shared_ptr<ObjectVal>> children;  // CSG
    std::vector<size_t> childOps;                      // CSG: transforms given before each child
    std::shared_ptr<ObjectDesc> discClip;              // disc: its radius (and hole) as a clip
    std::shared_ptr<MeshBuilder> meshBuilder;          // mesh, mesh2, triangle, smooth_triangle
    bool uvMapping = false;                            // the object's uv_mapping
    struct Mesh2 {
        std::vector<Vec3> vertices, normals;
        std::vector<std::array<double, 2>> uvs;
        std::vector<std::pair<Vec3, Token>> faces, normalFaces, uvFaces;
    } mesh2;
};

// object { Name modifiers }: a copy of a declared object (or of an object written in place).
bool ObjectReader::ReadObjectRef(ObjectRead &read) {
    const Token &start = read.start;
    std::shared_ptr<ObjectVal> &o = read.o;
    auto &extra = read.extra;
    const auto &acceptSturm = read.acceptSturm;
    std::string &kindForBounds = read.kindForBounds;
    extra = acceptSturm;  // passed on to the polynomial inside
    Token id = Next();
    std::shared_ptr<ObjectVal> src;
    if (id.kind == TokKind::Identifier && IsObjectStart(id)) {
        src = ParseObject(id);
        if (!src) {
            // An unsupported object, skipped: skip this wrapper too.
            int depth = 0;
            while (true) {
                Token x = Next();
                if (x.kind == TokKind::End) Fail(start, "object not closed");
                if (x.IsPunct("{")) ++depth;
                if (x.IsPunct("}") && depth-- == 0) return false;
            }
        }
    } else {
        Unget(id);
        Token at = Peek();
        Value v = ParseExpr();
        if (v.Kind() != VKind::Object)
            Fail(at,
                 std::string("expected an object identifier in object { }, got ") + v.KindName());
        src = std::get<std::shared_ptr<ObjectVal>>(v.d);
        if (!src) return false;
    }
    *o = *src;
    if (!o->isLight) o->desc.loc = Loc(start);
    kindForBounds = src->povKind;
    return true;
}

// light_source { position, colour ... }: point, spotlight and cylinder lights, parallel,
// shadowless, fading and area lights, as POV-Ray 3.7 reads them.
void ObjectReader::ReadLightSource(ObjectRead &read) {
    const Token &start = read.start;
    std::shared_ptr<ObjectVal> &o = read.o;
    auto &extra = read.extra;
    o->isLight = true;
    o->light.position = ParseVector("the light's position");
    o->light.loc = Loc(start);
    AcceptPunct(",");
    Num c = ParseColor();
    o->light.color = {c.c[0], c.c[1], c.c[2]};
    extra = [this, o, start](const Token &t) {
        LightDesc &l = o->light;
        using Type = LightDesc::Type;
        const std::string &w = t.text;
        if (w == "spotlight") {
            l.type = Type::Spot;
            l.radius = 30, l.falloff = 45, l.tightness = 0;
        } else if (w == "cylinder") {
            l.type = Type::Cylinder;
            l.radius = 0.75, l.falloff = 1, l.tightness = 0;
            l.parallel = true;
        } else if (w == "parallel") {
            l.parallel = true;
        } else if (w == "shadowless") {
            l.shadowless = true;
        } else if (w == "point_at") {
            l.pointAt = ParseVector("the point the light points at");
        } else if (w == "radius" || w == "falloff" || w == "tightness") {
            if (l.type == Type::Point) Fail(t, "'" + w + "' needs a spotlight or a cylinder light");
            const double v = ParseFloat(("a " + w).c_str());
            (w == "radius" ? l.radius : w == "falloff" ? l.falloff : l.tightness) = v;
        } else if (w == "fade_distance") {
            l.fadeDistance = ParseFloat("a fade_distance");
        } else if (w == "fade_power") {
            l.fadePower = ParseFloat("a fade_power");
        } else if (w == "area_light") {
            l.axis1 = ParseVector("the area light's first axis");
            AcceptPunct(",");
            l.axis2 = ParseVector("the area light's second axis");
            AcceptPunct(",");
            const Token at = Peek();
            l.size1 = int(ParseFloat("the area light's first size"));
            AcceptPunct(",");
            l.size2 = int(ParseFloat("the area light's second size"));
            if (l.size1 < 1 || l.size2 < 1 || l.size1 > 1024 || l.size2 > 1024)
                Fail(at, "area light sizes must be within 1..1024");
        } else if (w == "adaptive") {
            o->light.adaptive = std::max(0, int(ParseFloat("an adaptive level")));
        } else if (w == "jitter" || w == "circular" || w == "orient") {
            (w == "jitter" ? l.jitter : w == "circular" ? l.circular : l.orient) = true;
        } else if (w == "area_illumination" || w == "media_interaction" ||
                   w == "media_attenuation") {
            const bool on = ParseBool();
            if (w == "area_illumination" && on) {
                Warn(t, "area_illumination is not modelled (the light comes from the centre)");
                result_.approximations.push_back(Loc(t).ToString() + ": light area_illumination");
            }
        } else if (w == "looks_like") {
            // The object is drawn at the light, without casting shadows.
            ExpectPunct("{", "after looks_like");
            Token inner = Next();
            if (!IsObjectStart(inner)) Fail(inner, "expected an object in looks_like");
            std::shared_ptr<ObjectVal> obj = ParseObject(inner);
            ExpectPunct("}", "closing looks_like");
            if (obj) {
                // POV-Ray moves it to where the light is now; later transforms move both.
                ObjectDesc od = obj->desc;
                const Texture tex = obj->texture ? *obj->texture : DefaultTexture();
                od.material = ObjectMaterial(tex, obj->interior);
                TransformOp move;
                move.kind = TransformOp::Kind::Translate;
                move.v = l.position;
                move.loc = Loc(t);
                od.transform.ops.push_back(move);
                od.noShadow = true;
                o->looksLike.push_back(std::move(od));
            }
        } else if (w == "projected_through") {
            Warn(t, "projected_through is not modelled (the light shines everywhere)");
            result_.approximations.push_back(Loc(t).ToString() + ": light projected_through");
            SkipBlock(t);
        } else {
            return false;
        }
        if (l.jitter && l.IsArea() && w == "jitter")
            result_.approximations.push_back(
                Loc(t).ToString() + ": area light jitter (zeroset's own deterministic sequence)");
        (void)start;
        return true;
    };
}

void ObjectReader::ReadSphere(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    SphereDesc s;
    s.center = Point3(ParseVector("the centre"));
    AcceptPunct(",");
    s.radius = ParseFloat("the radius");
    d.shape = s;
}

void ObjectReader::ReadBox(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    BoxDesc b;
    Vec3 a = ParseVector("a corner");
    AcceptPunct(",");
    Vec3 c = ParseVector("a corner");
    b.corner1 = Point3(Min(a, c));
    b.corner2 = Point3(Max(a, c));
    d.shape = b;
}

void ObjectReader::ReadPlane(ObjectRead &read) {
    const Token &start = read.start;
    ObjectDesc &d = read.o->desc;
    PlaneDesc pl;
    pl.normal = ParseVector("the normal");
    AcceptPunct(",");
    pl.distance = ParseFloat("the distance");
    if (Length(pl.normal) < 1e-10) Fail(start, "plane with a zero normal");
    // POV-Ray makes the normal a unit vector and keeps the distance as written.
    pl.normal = Normalize(pl.normal);
    d.shape = pl;
}

// cylinder { base, cap, radius [open] } and cone { base, r1, cap, r2 [open] }: read to the end,
// then built as a capped quadric in the axis frame (FinishCylinderOrCone).
void ObjectReader::ReadCylinderOrCone(ObjectRead &read) {
    const Token &start = read.start;
    const std::string &kind = read.kind;
    auto &extra = read.extra;
    bool &open = read.open;
    double &r1 = read.r1;
    double &r2 = read.r2;
    Vec3 &base = read.base;
    Vec3 &cap = read.cap;
    base = ParseVector("the base point");
    AcceptPunct(",");
    if (kind == "cone") {
        r1 = ParseFloat("the base radius");
        AcceptPunct(",");
    }
    cap = ParseVector("the cap point");
    AcceptPunct(",");
    r2 = ParseFloat("the radius");
    if (kind == "cylinder") r1 = r2;
    if (Length(cap - base) < 1e-10) Fail(start, kind + " with base and cap at the same point");
    // Parsed to the end first: `open` may come among the modifiers.
    extra = [&open](const Token &t) {
        if (t.IsWord("open")) {
            open = true;
            return true;
        }
        return false;
    };
}

void ObjectReader::FinishCylinderOrCone(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    bool &open = read.open;
    double &r1 = read.r1;
    double &r2 = read.r2;
    Vec3 &base = read.base;
    Vec3 &cap = read.cap;
    std::vector<TransformOp> &ops = read.o->desc.transform.ops;
    std::array<double, 10> coef{};
    std::string form;
    if (r1 == r2) {
        coef = {1, 0, 1, 0, 0, 0, 0, 0, 0, -r1 * r1};  // x² + z² - r²
        form = "cylinder";
    } else {
        double k = r2 - r1;  // x² + z² - (r1 + k y)²
        coef = {1, -k * k, 1, 0, 0, 0, 0, -2 * r1 * k, 0, -r1 * r1};
        form = "cone";
    }
    TransformOp frame = AxisFrame(base, cap);
    ObjectDesc shape;
    shape.shape = QuadricDesc{coef, form, QuadricSlab{0, 1, open}};
    shape.transform.ops.push_back(frame);
    // The object's own transforms apply after the frame; bounds and clips were written in
    // the space before the frame, so they undo it.
    shape.transform.ops.insert(shape.transform.ops.end(), ops.begin(), ops.end());
    std::vector<TransformOp> undoFrame = InverseOps({frame});
    auto rebase = [&](const std::shared_ptr<const ObjectDesc> &b) {
        ObjectDesc c = *b;
        c.transform.ops.insert(c.transform.ops.end(), undoFrame.begin(), undoFrame.end());
        return c;
    };
    // So do the patterns of its textures, read in that space too.
    TransformDesc undo;
    undo.ops = undoFrame;
    if (read.o->texture) TransformPatterns(*read.o->texture, undo.Compose());
    if (read.o->interiorTexture) TransformPatterns(*read.o->interiorTexture, undo.Compose());
    if (d.clippedBy) shape.clippedBy = std::make_shared<ObjectDesc>(rebase(d.clippedBy));
    if (d.boundedBy) {
        shape.boundedBy = std::make_shared<ObjectDesc>(rebase(d.boundedBy));
        shape.boundMode = d.boundMode;
    }
    shape.inverse = d.inverse;
    shape.loc = d.loc;
    d = shape;
}

// triangle, smooth_triangle, and mesh { triangle { } ... }: a mesh of triangles.
void ObjectReader::ReadMesh(ObjectRead &read) {
    const Token &start = read.start;
    const std::string &kind = read.kind;
    auto &extra = read.extra;
    std::shared_ptr<MeshBuilder> &meshBuilder = read.meshBuilder;
    // A triangle is a mesh of one; mesh { triangle {..} smooth_triangle {..} ... }.
    auto builder = std::make_shared<MeshBuilder>();
    // The corners (and normals); a mesh's triangle may give uv_vectors after them.
    auto triangle = [this, builder](const Token &t, const std::array<float, 6> *uv = nullptr,
                                    bool add = true) {
        bool smooth = t.IsWord("smooth_triangle");
        struct Corners {
            Vec3 p[3], n[3];
            bool smooth;
        } c;
        c.smooth = smooth;
        for (int k = 0; k < 3; ++k) {
            if (k) AcceptPunct(",");
            c.p[k] = ParseVector("a vertex");
            if (smooth) {
                AcceptPunct(",");
                c.n[k] = ParseVector("a normal");
                if (!(Length(c.n[k]) > 0)) Fail(t, "smooth_triangle with a zero normal");
                c.n[k] = Normalize(c.n[k]);
            }
        }
        if (add) builder->Add(c.p, smooth ? c.n : nullptr, uv);
        return std::make_shared<Corners>(c);
    };
    if (kind != "mesh") triangle(start);  // its vertices follow the '{'

    meshBuilder = builder;
    extra = [this, builder, triangle, kind](const Token &t) {
        if (kind == "mesh" && (t.IsWord("triangle") || t.IsWord("smooth_triangle"))) {
            ExpectPunct("{", "after " + t.text);
            const auto corners = triangle(t, nullptr, false);
            std::optional<std::array<float, 6>> uv;
            while (true) {  // a texture per triangle: read, the mesh's own texture is used
                Token m = Next();
                if (m.IsPunct("}")) break;
                if (m.kind == TokKind::End) Fail(t, t.text + " not closed");
                if (m.IsWord("uv_vectors")) {  // the corners' texture coordinates
                    uv.emplace();
                    for (int k = 0; k < 3; ++k) {
                        if (k) AcceptPunct(",");
                        const Num v = ParseNum("a uv vector");
                        (*uv)[2 * k] = float(v.At(0)), (*uv)[2 * k + 1] = float(v.At(1));
                    }
                    continue;
                }
                if (m.IsWord("texture")) {
                    ParseTextureBlock(m, std::nullopt);
                    RecordEdit(m, PovSourceEdit::Kind::Texture);
                    Warn(m, "a texture per mesh triangle is not modelled; the mesh's own is used");
                    continue;
                }
                Fail(m, "unexpected '" + m.text + "' in " + t.text);
            }
            builder->Add(corners->p, corners->smooth ? corners->n : nullptr, uv ? &*uv : nullptr);
            return true;
        }
        if (t.IsWord("inside_vector")) {
            Vec3 v = ParseVector("the inside vector");
            if (!(std::fabs(v.x) < 1e-12 && std::fabs(v.y) < 1e-12 && v.z > 0))
                Warn(t,
                     "inside_vector other than +z: zeroset's mesh inside test counts "
                     "crossings along +z");
            return true;
        }
        if (t.IsWord("hierarchy") || t.IsWord("smooth")) {
            ParseBool();
            return true;
        }
        return false;
    };
}

// The triangles gathered, degenerate ones left out, as the object's mesh.
void ObjectReader::FinishMesh(ObjectRead &read) {
    const Token &start = read.start;
    const std::string &kind = read.kind;
    ObjectDesc &d = read.o->desc;
    std::shared_ptr<MeshBuilder> &meshBuilder = read.meshBuilder;
    if (meshBuilder->Degenerate() > 0)
        Warn(start, std::to_string(meshBuilder->Degenerate()) +
                        " degenerate triangle(s) left out (as POV-Ray does)");
    MeshDesc m;
    m.data = meshBuilder->Finish();
    if (m.data->triangles.empty()) Fail(start, kind + " has no (non-degenerate) triangles");
    d.shape = m;
}

// mesh2 { vertex_vectors normal_vectors face_indices normal_indices ... }.
void ObjectReader::ReadMesh2(ObjectRead &read) {
    auto &extra = read.extra;
    std::shared_ptr<MeshBuilder> &meshBuilder = read.meshBuilder;
    auto &mesh2 = read.mesh2;
    meshBuilder = std::make_shared<MeshBuilder>();
    extra = [this, &mesh2](const Token &t) {
        const std::string &w = t.text;
        auto list = [&](const char *what, auto read) {
            ExpectPunct("{", "after " + w);
            Token at = Peek();
            double n = ParseFloat("the count");
            if (n < 0 || n > double(kMaxMeshTriangles) * 3)
                Fail(at, w + " count " + FormatDouble(n) + " out of range");
            for (long long i = 0; i < (long long)n; ++i) {
                AcceptPunct(",");
                read();
            }
            AcceptPunct(",");
            ExpectPunct("}", "closing " + w + " (more entries than its count?)");
            (void)what;
        };
        if (w == "vertex_vectors") {
            list("vertices", [&] { mesh2.vertices.push_back(ParseVector("a vertex")); });
        } else if (w == "normal_vectors") {
            list("normals", [&] { mesh2.normals.push_back(ParseVector("a normal")); });
        } else if (w == "uv_vectors") {
            list("uv", [&] {
                const Num v = ParseNum("a uv vector");
                mesh2.uvs.push_back({v.At(0), v.At(1)});
            });
        } else if (w == "texture_list") {
            list("textures", [&] {
                Token k = Next();
                if (!k.IsWord("texture")) Fail(k, "expected texture { } in texture_list");
                ParseTextureBlock(k, std::nullopt);
                RecordEdit(k, PovSourceEdit::Kind::Texture);
            });
            Warn(t,
                 "mesh2 texture_list: a texture per face is not modelled; the mesh's own is "
                 "used");
        } else if (w == "face_indices" || w == "normal_indices" || w == "uv_indices") {
            auto &dst = w == "face_indices"     ? mesh2.faces
                        : w == "normal_indices" ? mesh2.normalFaces
                                                : mesh2.uvFaces;
            list("faces", [&] {
                Token at = Peek();
                Vec3 f = ParseVector("<a, b, c>");
                dst.push_back({f, at});
                // Texture indices may follow a face: 1 or 3 numbers.
                if (w == "face_indices")
                    for (int k = 0; k < 3; ++k) {
                        const Token *n = RawPeek();
                        if (n && n->IsPunct(",")) {
                            Next();
                            if (Peek().kind != TokKind::Number) break;
                            ParseFloat("a texture index");
                        } else if (n && n->kind == TokKind::Number) {
                            ParseFloat("a texture index");
                        } else {
                            break;
                        }
                    }
            });
        } else if (w == "inside_vector") {
            Vec3 v = ParseVector("the inside vector");
            if (!(std::fabs(v.x) < 1e-12 && std::fabs(v.y) < 1e-12 && v.z > 0))
                Warn(t,
                     "inside_vector other than +z: zeroset's mesh inside test counts "
                     "crossings along +z");
        } else {
            return false;
        }
        return true;
    };
}

// mesh2's faces through its index lists, then the mesh.
void ObjectReader::FinishMesh2(ObjectRead &read) {
    const Token &start = read.start;
    std::shared_ptr<MeshBuilder> &meshBuilder = read.meshBuilder;
    auto &mesh2 = read.mesh2;
    // Faces index the vertices and, through normal_indices (or the face indices when there
    // are as many normals as vertices), the normals.
    const bool smooth = !mesh2.normals.empty();
    if (smooth && mesh2.normalFaces.empty() && mesh2.normals.size() != mesh2.vertices.size())
        Fail(start, "mesh2 has " + std::to_string(mesh2.normals.size()) + " normals for " +
                        std::to_string(mesh2.vertices.size()) + " vertices and no normal_indices");
    if (!mesh2.normalFaces.empty() && mesh2.normalFaces.size() != mesh2.faces.size())
        Fail(start, "mesh2 normal_indices has " + std::to_string(mesh2.normalFaces.size()) +
                        " entries for " + std::to_string(mesh2.faces.size()) + " faces");
    // Texture coordinates: through uv_indices, or the face indices (POV-Ray's rule when there
    // are no uv_indices).
    if (!mesh2.uvFaces.empty() && mesh2.uvFaces.size() != mesh2.faces.size())
        Fail(start, "mesh2 uv_indices has " + std::to_string(mesh2.uvFaces.size()) +
                        " entries for " + std::to_string(mesh2.faces.size()) + " faces");
    const bool uv = !mesh2.uvs.empty();
    auto index = [&](double v, size_t count, const Token &at, const char *what) {
        if (v != std::floor(v) || v < 0 || v >= double(count))
            Fail(at, std::string(what) + " index " + FormatDouble(v) + " is not one of the " +
                         std::to_string(count) + " entries");
        return size_t(v);
    };
    for (size_t f = 0; f < mesh2.faces.size(); ++f) {
        const auto &[fv, at] = mesh2.faces[f];
        Vec3 p[3], n[3];
        for (int k = 0; k < 3; ++k) {
            p[k] = mesh2.vertices[index(fv[k], mesh2.vertices.size(), at, "vertex")];
            if (smooth) {
                const Vec3 ni = mesh2.normalFaces.empty() ? fv : mesh2.normalFaces[f].first;
                const Token &nat = mesh2.normalFaces.empty() ? at : mesh2.normalFaces[f].second;
                n[k] = mesh2.normals[index(ni[k], mesh2.normals.size(), nat, "normal")];
                if (!(Length(n[k]) > 0)) Fail(nat, "mesh2 normal of zero length");
                n[k] = Normalize(n[k]);
            }
        }
        std::array<float, 6> corners{};
        if (uv) {
            const Vec3 ui = mesh2.uvFaces.empty() ? fv : mesh2.uvFaces[f].first;
            const Token &uat = mesh2.uvFaces.empty() ? at : mesh2.uvFaces[f].second;
            for (int k = 0; k < 3; ++k) {
                const auto &c = mesh2.uvs[index(ui[k], mesh2.uvs.size(), uat, "uv")];
                corners[2 * k] = float(c[0]), corners[2 * k + 1] = float(c[1]);
            }
        }
        meshBuilder->Add(p, smooth ? n : nullptr, uv ? &corners : nullptr);
    }
}

// disc { centre, normal, radius [, hole radius] }.
void ObjectReader::ReadDisc(ObjectRead &read) {
    const Token &start = read.start;
    ObjectDesc &d = read.o->desc;
    std::shared_ptr<ObjectDesc> &discClip = read.discClip;
    // disc { centre, normal, radius [, hole radius] }: the plane through the centre,
    // clipped by the cylinder of the radius around the normal (and outside the hole's).
    Vec3 c = ParseVector("the centre");
    AcceptPunct(",");
    Vec3 n = ParseVector("the normal");
    AcceptPunct(",");
    double r = ParseFloat("the radius");
    double hole = 0;
    if (AcceptPunct(",")) hole = ParseFloat("the hole radius");
    if (Length(n) < 1e-10) Fail(start, "disc with a zero normal");
    if (!(r > 0)) Fail(start, "disc radius must be positive");
    n = Normalize(n);
    d.shape = PlaneDesc{n, Dot(n, c)};
    TransformOp frame = AxisFrame(c, c + n);
    auto cylinder = [&](double radius, bool inverse) {
        ObjectDesc q;
        QuadricDesc qd;
        qd.coef = {1, 0, 1, 0, 0, 0, 0, 0, 0, -radius * radius};
        qd.form = "cylinder";
        q.shape = qd;
        q.inverse = inverse;
        q.transform.ops.push_back(frame);
        return q;
    };
    ObjectDesc clip = cylinder(r, false);
    if (hole > 0) {
        CsgDesc ring;
        ring.op = CsgDesc::Op::Intersection;
        ring.children = {clip, cylinder(hole, true)};
        clip = ObjectDesc{};
        clip.shape = ring;
    }
    clip.loc = d.loc;
    discClip = std::make_shared<ObjectDesc>(clip);
}

// The disc's own clip sits in its object space, beside any clip the scene gives.
void ObjectReader::FinishDisc(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    std::shared_ptr<ObjectDesc> &discClip = read.discClip;
    // The disc's own clip sits in its object space, beside any clip the scene gives.
    if (d.clippedBy) {
        CsgDesc both;
        both.op = CsgDesc::Op::Intersection;
        both.children = {*discClip, *d.clippedBy};
        ObjectDesc cb;
        cb.shape = both;
        d.clippedBy = std::make_shared<ObjectDesc>(cb);
    } else {
        d.clippedBy = discClip;
    }
}

void ObjectReader::ReadTorus(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;
    const auto &acceptSturm = read.acceptSturm;
    TorusDesc td;
    td.major = ParseFloat("the major radius");
    AcceptPunct(",");
    td.minor = ParseFloat("the minor radius");
    td.sheets = TorusDesc::Sheets::Both;  // POV-Ray 3.7.0 draws both sheets of a spindle
    d.shape = td;
    extra = acceptSturm;
}

void ObjectReader::ReadQuadric(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    QuadricDesc q;
    Vec3 a = ParseVector("<A, B, C>");
    AcceptPunct(",");
    Vec3 b = ParseVector("<D, E, F>");
    AcceptPunct(",");
    Vec3 c = ParseVector("<G, H, I>");
    AcceptPunct(",");
    double j = ParseFloat("J");
    q.coef = {a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z, j};
    d.shape = q;
}

// cubic, quartic and poly { order, <coefficients> }.
void ObjectReader::ReadPoly(ObjectRead &read) {
    const Token &start = read.start;
    const std::string &kind = read.kind;
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;
    const auto &acceptSturm = read.acceptSturm;
    int order = kind == "cubic" ? 3 : kind == "quartic" ? 4 : 0;
    if (order == 0) {
        Token at = Peek();
        order = int(ParseFloat("the order"));
        if (order < 2 || order > 35)
            Fail(at, "poly order must be 2 to 35, got " + std::to_string(order));
        AcceptPunct(",");
    }
    if (order > kMaxPolyDegree)
        Fail(start, "poly of order " + std::to_string(order) + ": zeroset solves degrees up to " +
                        std::to_string(kMaxPolyDegree));
    // Coefficients in POV-Ray's order: descending lexicographic (i, j, k), i+j+k <= order.
    std::vector<std::array<int, 3>> exps;
    for (int i = order; i >= 0; --i)
        for (int j = order - i; j >= 0; --j)
            for (int k = order - i - j; k >= 0; --k) exps.push_back({i, j, k});
    ExpectPunct("<", "opening the coefficient list");
    PolyDesc pd;
    pd.degree = order;
    for (size_t n = 0; n < exps.size(); ++n) {
        if (n) AcceptPunct(",");  // POV-Ray's commas are optional
        Token at = Peek();
        double c = ParseListFloat("a coefficient");
        if (c != 0) pd.terms.push_back({exps[n][0], exps[n][1], exps[n][2], c});
    }
    ExpectPunct(">",
                "closing the coefficient list (" + std::to_string(exps.size()) + " coefficients)");
    d.shape = pd;
    extra = acceptSturm;
}

// polynomial { order, xyz(i, j, k): c, ... }.
void ObjectReader::ReadPolynomial(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;
    const auto &acceptSturm = read.acceptSturm;
    Token at = Peek();
    int order = int(ParseFloat("the order"));
    if (order < 1 || order > kMaxPolyDegree)
        Fail(at, "polynomial order " + std::to_string(order) + " outside 1 to " +
                     std::to_string(kMaxPolyDegree));
    PolyDesc pd;
    pd.degree = order;
    std::map<std::array<int, 3>, double> terms;
    while (AcceptPunct(",")) {
        Token x = ExpectIdentifier("xyz(i, j, k)");
        if (x.text != "xyz") Fail(x, "expected xyz(i, j, k): c, got '" + x.text + "'");
        ExpectPunct("(", "after xyz");
        int i = int(ParseFloat());
        AcceptPunct(",");
        int j = int(ParseFloat());
        AcceptPunct(",");
        int k = int(ParseFloat());
        ExpectPunct(")", "closing xyz(");
        ExpectPunct(":", "after xyz(i, j, k)");
        double c = ParseFloat("a coefficient");
        if (i < 0 || j < 0 || k < 0 || i + j + k > order)
            Fail(x, "xyz(" + std::to_string(i) + ", " + std::to_string(j) + ", " +
                        std::to_string(k) + ") exceeds the order " + std::to_string(order));
        terms[{i, j, k}] = c;  // POV-Ray: a repeated term replaces the earlier one
    }
    for (auto &[e, c] : terms)
        if (c != 0) pd.terms.push_back({e[0], e[1], e[2], c});
    d.shape = pd;
    extra = acceptSturm;
}

void ObjectReader::ReadSuperellipsoid(ObjectRead &read) {
    const Token &start = read.start;
    ObjectDesc &d = read.o->desc;
    SuperellipsoidDesc s;
    Num en = ParseNum("<e, n>");
    s.e = en.At(0);
    s.n = en.At(1);
    if (s.e <= 0 || s.n <= 0) Fail(start, "superellipsoid exponents must be positive");
    d.shape = s;
}

// blob { threshold, sphere { } cylinder { } component ... }.
void ObjectReader::ReadBlob(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;
    BlobDesc b;
    b.kernel = BlobKernel::Pov;
    b.threshold = 1;
    d.shape = b;
    extra = [this, &d](const Token &t) {
        BlobDesc &bd = std::get<BlobDesc>(d.shape);
        const std::string &w = t.text;
        if (w == "threshold") {
            bd.threshold = ParseFloat("the threshold");
            return true;
        }
        if (w == "sturm") {
            d.povSturm = ParseBool();
            return true;
        }
        if (w == "hierarchy") {
            ParseBool();
            return true;
        }
        if (w == "sphere" || w == "cylinder" || w == "component") {
            BlobComponentDesc c;
            c.line = t.line;
            c.column = t.column;
            bool block = w != "component";
            if (block) ExpectPunct("{", "after " + w);
            if (w == "component") {
                c.strength = ParseFloat("the strength");
                AcceptPunct(",");
                c.radius = ParseFloat("the radius");
                AcceptPunct(",");
                c.a = Point3(ParseVector("the centre"));
            } else {
                c.type = w == "sphere" ? BlobComponentDesc::Type::Point
                                       : BlobComponentDesc::Type::Segment;
                c.a = Point3(ParseVector("the centre"));
                AcceptPunct(",");
                if (w == "cylinder") {
                    c.b = Point3(ParseVector("the end point"));
                    AcceptPunct(",");
                }
                c.radius = ParseFloat("the radius");
                AcceptPunct(",");
                AcceptWord("strength");
                c.strength = ParseFloat("the strength");
            }
            std::vector<TransformOp> ops;
            // The component's own texture, as POV-Ray builds it: pigment, finish and normal
            // over the default texture or the one before, a second texture layered over the
            // first; the component's transforms after it move its patterns.
            std::optional<Texture> texture;
            bool hadTextureBlock = false;
            size_t opsBeforeTexture = 0;
            if (block) {
                while (true) {
                    Token m = Next();
                    if (m.IsPunct("}")) break;
                    if (m.kind == TokKind::End) Fail(t, w + " not closed");
                    if (ParseTransformModifier(m, ops)) continue;
                    if (m.IsWord("texture") || m.IsWord("pigment") || m.IsWord("finish") ||
                        m.IsWord("normal")) {
                        if (texture && ops.size() > opsBeforeTexture) {
                            TransformDesc moved;
                            moved.ops.assign(ops.begin() + std::ptrdiff_t(opsBeforeTexture),
                                             ops.end());
                            TransformPatterns(*texture, moved.Compose());
                        }
                        opsBeforeTexture = ops.size();
                        const bool fresh = m.IsWord("texture");
                        std::optional<Texture> base = texture;
                        if (fresh) base.reset();
                        if (!base) base = DefaultTexture();
                        Texture read = ParseTextureBlock(m, base);
                        // Removed from the geometry images' source: POV-Ray blends the
                        // components' textures by weight, skipping small weights without
                        // renormalising, which would blend the encodings too; the blob's own
                        // encoding covers the whole surface then.
                        RecordEdit(m, PovSourceEdit::Kind::Remove);
                        if (fresh && hadTextureBlock)
                            read = LayerOver(std::move(read), *texture, m);
                        hadTextureBlock |= fresh;
                        texture = std::move(read);
                        continue;
                    }
                    Fail(m, "unexpected '" + m.text + "' in a blob component");
                }
            }
            if (texture) {
                if (ops.size() > opsBeforeTexture) {
                    TransformDesc moved;
                    moved.ops.assign(ops.begin() + std::ptrdiff_t(opsBeforeTexture), ops.end());
                    TransformPatterns(*texture, moved.Compose());
                }
                c.material =
                    std::make_shared<const Material>(ObjectMaterial(*texture, std::nullopt));
            }
            if (!ops.empty()) {
                // Component transforms: similarities move the component; a non-uniform
                // scale (before any rotation) makes an ellipsoid component.
                TransformDesc td;
                td.ops = ops;
                Transform tr = td.Compose();
                bool similarity = true, scaleFirst = true, seenOther = false;
                Vec3 size{1, 1, 1};
                for (const TransformOp &op : ops) {
                    if (op.kind == TransformOp::Kind::Matrix) similarity = scaleFirst = false;
                    if (op.kind == TransformOp::Kind::Scale) {
                        bool uniform = op.v.x == op.v.y && op.v.y == op.v.z;
                        if (!uniform) {
                            similarity = false;
                            if (seenOther) scaleFirst = false;
                        }
                        size = {size.x * op.v.x, size.y * op.v.y, size.z * op.v.z};
                    } else {
                        seenOther = true;
                    }
                }
                if (similarity) {
                    double s = std::fabs(size.x);
                    c.a = tr.ApplyPoint(c.a);
                    c.b = tr.ApplyPoint(c.b);
                    c.radius *= s;
                } else if (scaleFirst && c.type == BlobComponentDesc::Type::Point) {
                    Fail(t,
                         "a non-uniformly scaled blob component (ellipsoid) is not supported "
                         "yet");
                } else {
                    Fail(t, "this blob component's transform (a shear) is not supported");
                }
            }
            bd.components.push_back(c);
            return true;
        }
        return false;
    };
}

// isosurface { function { } contained_by { } threshold ... }: the function is translated
// after the modifiers (FinishIsosurface).
void ObjectReader::ReadIsosurface(ObjectRead &read) {
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;
    bool &open = read.open;
    std::shared_ptr<FunctionDef> &isoFn = read.isoFn;
    Token &isoFnTok = read.isoFnTok;
    d.shape = IsosurfaceDesc{};
    extra = [&](const Token &t) {
        IsosurfaceDesc &iso = std::get<IsosurfaceDesc>(d.shape);
        std::shared_ptr<FunctionDef> &fn = isoFn;
        const std::string &w = t.text;
        if (w == "function") {
            isoFnTok = t;
            Token n = Peek();
            if (n.kind == TokKind::Identifier) {
                Next();
                Value *v = Lookup(n.text);
                if (!v || v->Kind() != VKind::Function)
                    Fail(n, "expected a function after function");
                fn = std::get<std::shared_ptr<FunctionDef>>(v->d);
            } else {
                fn = ParseFunctionBody({}, t);
            }
            return true;
        }
        if (w == "contained_by") {
            ExpectPunct("{", "after contained_by");
            Token s = Next();
            if (s.IsWord("box")) {
                ExpectPunct("{", "after box");
                Vec3 a = ParseVector(), b;
                AcceptPunct(",");
                b = ParseVector();
                ExpectPunct("}", "closing the box");
                iso.boxMin = Min(a, b);
                iso.boxMax = Max(a, b);
            } else if (s.IsWord("sphere")) {
                ExpectPunct("{", "after sphere");
                Vec3 c = ParseVector();
                AcceptPunct(",");
                double r = ParseFloat();
                ExpectPunct("}", "closing the sphere");
                iso.boxMin = c - Vec3{r, r, r};
                iso.boxMax = c + Vec3{r, r, r};
                iso.sphereContainer = true;
                iso.sphereCenter = c;
                iso.sphereRadius = r;
                if (!(r > 0)) Fail(s, "contained_by sphere with radius " + FormatDouble(r));
            } else {
                Fail(s, "contained_by takes a box or a sphere, got '" + s.text + "'");
            }
            ExpectPunct("}", "closing contained_by");
            return true;
        }
        if (w == "threshold") {
            iso.threshold = ParseFloat();
            return true;
        }
        // POV-Ray's search parameters: zeroset's interval tracer needs none, but they are
        // kept for the POV-Ray export (IsosurfaceDesc::PovSearch).
        if (w == "accuracy") {
            iso.povray.accuracy = ParseFloat();
            return true;
        }
        if (w == "max_gradient") {
            iso.povray.maxGradient = ParseFloat();
            return true;
        }
        if (w == "max_trace") {
            iso.povray.maxTrace = int(ParseFloat());
            return true;
        }
        if (w == "all_intersections") {
            iso.povray.allIntersections = true;
            return true;
        }
        if (w == "evaluate") {
            std::array<double, 3> e;
            e[0] = ParseFloat();
            AcceptPunct(",");
            e[1] = ParseFloat();
            AcceptPunct(",");
            e[2] = ParseFloat();
            iso.povray.evaluate = e;
            return true;
        }
        if (w == "open") {
            open = true;
            return true;
        }
        return false;
    };
}

// The function translated and parsed; false: left out (--skip-unsupported).
bool ObjectReader::FinishIsosurface(ObjectRead &read) {
    const Token &start = read.start;
    ObjectDesc &d = read.o->desc;
    bool &open = read.open;
    std::shared_ptr<FunctionDef> &isoFn = read.isoFn;
    Token &isoFnTok = read.isoFnTok;
    IsosurfaceDesc &iso = std::get<IsosurfaceDesc>(d.shape);
    if (!isoFn) Fail(start, "isosurface without a function { }");
    auto lookup = [this](std::string_view name) -> const FunctionDef * {
        Value *v = Lookup(std::string(name));
        if (!v || v->Kind() != VKind::Function) return nullptr;
        return std::get<std::shared_ptr<FunctionDef>>(v->d).get();
    };
    auto text = TranslateFunction(*isoFn, lookup,
                                  size_t(std::min<int64_t>(opt_.limits.exprNodes, 1'000'000)) * 64);
    if (auto *err = std::get_if<FunctionError>(&text)) {
        const Token &at = err->where.file >= 0 ? err->where : isoFnTok;
        if (!opt_.skipUnsupported)
            Fail(at, err->message + "; --skip-unsupported leaves this isosurface out");
        // A function zeroset cannot express is unsupported geometry, like a lathe.
        Warn(at, err->message + ": the isosurface is left out (--skip-unsupported)");
        result_.skipped.push_back(Loc(start).ToString() + ": isosurface (" + err->message + ")");
        RecordEdit(start, PovSourceEdit::Kind::Remove);  // and from the original's geometry
        return false;
    }
    iso.expression = std::get<std::string>(text);
    auto prog = ParseExpression(iso.expression);
    if (auto *err = std::get_if<ExprError>(&prog))
        Fail(isoFnTok, "the function's translation does not parse (" + err->message + "): " +
                           (iso.expression.size() > 300
                                ? iso.expression.substr(0, 300) + " ... (" +
                                      std::to_string(iso.expression.size()) + " characters)"
                                : iso.expression));
    iso.program = std::make_shared<const ExprProgram>(std::get<ExprProgram>(prog));
    iso.open = open;
    iso.povray.given = true;  // from POV-Ray: its defaults where nothing was written
    return true;
}

// union, merge, intersection, difference: the children among the modifiers, finished by FinishCsg.
void ObjectReader::ReadCsg(ObjectRead &read) {
    const std::string &kind = read.kind;
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;
    auto &children = read.children;
    std::vector<size_t> &childOps = read.childOps;
    CsgDesc csg;
    csg.op = kind == "union"          ? CsgDesc::Op::Union
             : kind == "merge"        ? CsgDesc::Op::Merge
             : kind == "intersection" ? CsgDesc::Op::Intersection
                                      : CsgDesc::Op::Difference;
    if (ZS_MUTANT("import-csg-op") && kind != "merge") csg.op = CsgDesc::Op::Union;
    d.shape = csg;
    extra = [&](const Token &t) {
        if (t.IsWord("split_union") || t.IsWord("cutaway_textures")) {
            if (t.IsWord("split_union")) ParseBool();
            return true;
        }
        if (!IsObjectStart(t)) return false;
        size_t before = d.transform.ops.size();
        auto child = ParseObject(t);
        // Checked here, not only by Validate: a #while that wraps a declared object again
        // and again nests without nesting the text.
        if (child && ObjectDepth(child->desc) >= opt_.limits.csgDepth)
            Fail(t, CsgDepthMessage(opt_.limits));
        if (child) {
            children.push_back(child);
            childOps.push_back(before);
        }
        return true;
    };
}

// The children, with the lights among them, in the CSG's space.
void ObjectReader::FinishCsg(ObjectRead &read) {
    const Token &start = read.start;
    const std::string &kind = read.kind;
    std::shared_ptr<ObjectVal> &o = read.o;
    ObjectDesc &d = read.o->desc;
    auto &children = read.children;
    std::vector<size_t> &childOps = read.childOps;
    std::vector<TransformOp> &ops = read.o->desc.transform.ops;
    CsgDesc &csg = std::get<CsgDesc>(d.shape);
    for (size_t ci = 0; ci < children.size(); ++ci) {
        auto &c = children[ci];
        TransformDesc td;
        td.ops = ops;
        for (ObjectDesc ll : c->looksLike) {
            ll.transform.ops.insert(ll.transform.ops.end(), ops.begin(), ops.end());
            o->looksLike.push_back(std::move(ll));
        }
        if (c->isLight) {
            o->lights.push_back(c->light.Transformed(td.Compose()));
            continue;
        }
        for (const LightDesc &l : c->lights) o->lights.push_back(l.Transformed(td.Compose()));
        ObjectDesc cd = c->desc;
        // POV-Ray transforms a CSG's children as its transforms are read, so a child written
        // after some of them undoes those (natively the CSG's transform applies to all).
        if (childOps[ci] > 0) {
            std::vector<TransformOp> undo =
                InverseOps({ops.begin(), ops.begin() + long(childOps[ci])});
            cd.transform.ops.insert(cd.transform.ops.end(), undo.begin(), undo.end());
        }
        // Flags act through the scene's elements, a top-level object and the children of
        // unions; inside another CSG they change nothing, in POV-Ray either (measured).
        // A child without an interior has its parent's (POV-Ray's rule).
        if (c->texture)
            cd.material = ObjectMaterial(*c->texture, c->interior ? c->interior : o->interior);
        // A child with a texture of its own takes its parent's interior_texture if it has none
        // (POV-Ray's Post_Process).
        const std::optional<Texture> &back =
            c->interiorTexture ? c->interiorTexture : o->interiorTexture;
        if (cd.material && back)
            cd.material->inside =
                std::make_shared<const Material>(ObjectMaterial(*back, std::nullopt));
        else if (!cd.material && c->interiorTexture)
            result_.approximations.push_back(
                c->desc.loc.ToString() +
                ": interior_texture on a child without a texture of its own (left out)");
        csg.children.push_back(std::move(cd));
    }
    if (csg.children.empty() && o->lights.empty()) Warn(start, kind + " with no objects");
}

// The head of the object's kind; false: the object is left out.
bool ObjectReader::ReadKindHead(ObjectRead &read) {
    const std::string &kind = read.kind;
    if (kind == "object") {
        return ReadObjectRef(read);
    } else if (kind == "light_source") {
        ReadLightSource(read);
    } else if (kind == "sphere") {
        ReadSphere(read);
    } else if (kind == "box") {
        ReadBox(read);
    } else if (kind == "plane") {
        ReadPlane(read);
    } else if (kind == "cylinder" || kind == "cone") {
        ReadCylinderOrCone(read);
    } else if (kind == "triangle" || kind == "smooth_triangle" || kind == "mesh") {
        ReadMesh(read);
    } else if (kind == "mesh2") {
        ReadMesh2(read);
    } else if (kind == "disc") {
        ReadDisc(read);
    } else if (kind == "torus") {
        ReadTorus(read);
    } else if (kind == "quadric") {
        ReadQuadric(read);
    } else if (kind == "cubic" || kind == "quartic" || kind == "poly") {
        ReadPoly(read);
    } else if (kind == "polynomial") {
        ReadPolynomial(read);
    } else if (kind == "superellipsoid") {
        ReadSuperellipsoid(read);
    } else if (kind == "blob") {
        ReadBlob(read);
    } else if (kind == "isosurface") {
        ReadIsosurface(read);
    } else {  // union, merge, intersection, difference
        ReadCsg(read);
    }
    return true;
}

// The finish of the object's kind; false: the object is left out.
bool ObjectReader::FinishKind(ObjectRead &read) {
    const std::string &kind = read.kind;
    if (kind == "mesh2") FinishMesh2(read);
    if (kind == "triangle" || kind == "smooth_triangle" || kind == "mesh" || kind == "mesh2")
        FinishMesh(read);
    if (kind == "disc") FinishDisc(read);
    if (kind == "cylinder" || kind == "cone") FinishCylinderOrCone(read);
    if (kind == "isosurface") return FinishIsosurface(read);
    if (kind == "union" || kind == "merge" || kind == "intersection" || kind == "difference")
        FinishCsg(read);
    return true;
}

// texture, pigment, finish, material or normal { } on an object, after its keyword `t`: over the
// object's texture (a texture or material block starts afresh).
void ObjectReader::ReadObjectTexture(ObjectRead &read, const Token &t) {
    std::shared_ptr<ObjectVal> &o = read.o;
    const std::vector<TransformOp> &ops = read.o->desc.transform.ops;
    const std::string &w = t.text;
    std::optional<Texture> base = o->texture;
    if (w == "texture" || w == "material") base.reset();
    if (w == "normal" && !base) base = DefaultTexture();
    // A second texture { } is a layer over the ones before it.
    const bool layer = w == "texture" && o->texture && o->hadTextureBlock;
    const Texture old = o->texture.value_or(Texture{});
    o->texture = ParseTextureBlock(t, base);
    if (read.uvMapping) UvMapPigments(*o->texture);  // the object's uv_mapping
    // A pattern read now is in the space the object has reached: natively it moves with the
    // object's whole transform, so undo the transforms given before it (for the patterns that
    // are new here, not those kept from before).
    if (!ops.empty()) {
        TransformDesc td;
        td.ops = InverseOps(ops);
        const Transform undo = td.Compose();
        auto kept = [&](const auto &ptr, auto member) {
            if (!base) return false;  // a texture or material block is read afresh
            if (old.m.*member == ptr) return true;
            for (const Material &u : old.m.under)
                if (u.*member == ptr) return true;
            return false;
        };
        auto place = [&](Material &m) {
            // A uv_mapping pigment is in texture coordinates, which no transform moves.
            if (m.pigment && !m.pigment->uvMapping && !kept(m.pigment, &Material::pigment)) {
                auto pig = std::make_shared<PigmentDesc>(*m.pigment);
                pig->objectFromPattern = undo * pig->objectFromPattern;
                m.pigment = pig;
            }
            if (m.normal && !kept(m.normal, &Material::normal)) {
                auto nd = std::make_shared<NormalDesc>(*m.normal);
                nd->objectFromPattern = undo * nd->objectFromPattern;
                m.normal = nd;
            }
            // A patterned texture (tiles, texture_map, ...) and its textures' patterns too.
            if (m.textureMap && !kept(m.textureMap, &Material::textureMap)) {
                Material map;
                map.textureMap = m.textureMap;
                MovePatterns(map, undo);
                m.textureMap = map.textureMap;
            }
        };
        place(o->texture->m);
        for (Material &u : o->texture->m.under) place(u);
    }
    if (layer) o->texture = LayerOver(std::move(*o->texture), old, t);
    if (o->texture->interior && !o->interior) o->interior = o->texture->interior;
    if (w == "texture") o->hadTextureBlock = true;
    RecordEdit(t, w == "texture"   ? PovSourceEdit::Kind::Texture
                  : w == "pigment" ? PovSourceEdit::Kind::Pigment
                  : w == "finish"  ? PovSourceEdit::Kind::Finish
                  : w == "normal"  ? PovSourceEdit::Kind::Normal
                                   : PovSourceEdit::Kind::Material);
}

// The modifiers every kind shares (transforms, textures, flags, bounds and clips), up to the
// object's '}', with the kind's own keywords among them (read.extra).
void ObjectReader::ReadModifiers(ObjectRead &read) {
    const Token &start = read.start;
    const std::string &kind = read.kind;
    std::shared_ptr<ObjectVal> &o = read.o;
    ObjectDesc &d = read.o->desc;
    auto &extra = read.extra;

    std::vector<TransformOp> &ops = d.transform.ops;
    while (true) {
        Token t = Next();
        if (t.IsPunct("}")) break;
        if (t.kind == TokKind::End) Fail(start, kind + " not closed by '}'");
        if (extra(t)) continue;
        size_t before = ops.size();
        if (ParseTransformModifier(t, ops)) {
            if (o->isLight || !o->lights.empty()) {
                TransformDesc td;
                td.ops.assign(ops.begin() + before, ops.end());
                Transform tr = td.Compose();
                if (o->isLight) o->light = o->light.Transformed(tr);
                for (LightDesc &l : o->lights) l = l.Transformed(tr);
                for (ObjectDesc &ll : o->looksLike)
                    ll.transform.ops.insert(ll.transform.ops.end(), td.ops.begin(), td.ops.end());
                if (o->isLight) ops.resize(before);
            }
            continue;
        }
        const std::string &w = t.text;
        if (w == "texture" || w == "pigment" || w == "finish" || w == "material" || w == "normal") {
            ReadObjectTexture(read, t);
        } else if (w == "interior") {
            o->interior = ParseInterior(t, o->interior);
            RecordEdit(t, PovSourceEdit::Kind::Interior);
        } else if (w == "interior_texture") {
            // A texture's contents; its patterns, like a texture's, in the space the object has
            // reached.
            Token kw = t;
            kw.text = "texture";
            Texture back = ParseTextureBlock(kw, std::nullopt);
            if (!d.transform.ops.empty()) {
                TransformDesc td;
                td.ops = InverseOps(d.transform.ops);
                TransformPatterns(back, td.Compose());
            }
            if (!back.m.under.empty()) Fail(t, "an interior_texture has a single layer");
            o->interiorTexture = std::move(back);
            RecordEdit(t, PovSourceEdit::Kind::InteriorTexture);
        } else if (w == "photons" || w == "radiosity") {
            SkipBlock(t);
        } else if (w == "uv_mapping") {
            // Every texture given after it is evaluated at the texture coordinates.
            if (o->texture) Fail(t, "uv_mapping must be specified before texture (POV-Ray's rule)");
            read.uvMapping = true;
        } else if (w == "inverse") {
            if (!ZS_MUTANT("import-inverse")) d.inverse = !d.inverse;
        } else if (w == "hollow" || w == "no_shadow" || w == "no_image" || w == "no_reflection" ||
                   w == "double_illuminate" || w == "no_radiosity") {
            const bool on = ParseBool();
            if (w == "no_shadow") d.noShadow = on;
            if (w == "no_image") d.noImage = on;
            if (w == "no_reflection") d.noReflection = on;
            if (w == "double_illuminate") d.doubleIlluminate = on;
        } else if (w == "bounded_by" || w == "clipped_by") {
            ExpectPunct("{", "after " + w);
            std::vector<ObjectDesc> parts;
            bool useBounds = false;
            while (true) {
                Token c = Next();
                if (c.IsPunct("}")) break;
                if (c.kind == TokKind::End) Fail(t, w + " not closed");
                if (w == "clipped_by" && c.IsWord("bounded_by")) {
                    useBounds = true;
                    continue;
                }
                if (w == "bounded_by" && c.IsWord("clipped_by")) {
                    useBounds = true;
                    continue;
                }
                if (!IsObjectStart(c))
                    Fail(c, "expected an object in " + w + ", got '" + c.text + "'");
                auto child = ParseObject(c);
                if (!child) continue;
                ObjectDesc cd = child->desc;
                cd.material.reset();
                parts.push_back(cd);
            }
            std::shared_ptr<const ObjectDesc> obj;
            if (useBounds) {
                obj = w == "clipped_by" ? d.boundedBy : d.clippedBy;
                if (!obj)
                    Fail(t, w + " { " + (w == "clipped_by" ? "bounded_by" : "clipped_by") +
                                " } before any " +
                                (w == "clipped_by" ? "bounded_by" : "clipped_by"));
            } else {
                if (parts.empty()) Fail(t, w + " needs an object");
                ObjectDesc bound;
                if (parts.size() == 1) {
                    bound = parts[0];
                } else {
                    CsgDesc inter;
                    inter.op = CsgDesc::Op::Intersection;
                    inter.children = parts;
                    bound.shape = inter;
                    bound.loc = Loc(t);
                }
                // Written in the space the object has reached so far; natively it is in the
                // object's own space, so undo the transforms given before it.
                std::vector<TransformOp> undo = InverseOps(ops);
                bound.transform.ops.insert(bound.transform.ops.end(), undo.begin(), undo.end());
                obj = std::make_shared<ObjectDesc>(bound);
            }
            if (ObjectDepth(*obj) >= opt_.limits.csgDepth) Fail(t, CsgDepthMessage(opt_.limits));
            if (w == "bounded_by") {
                d.boundedBy = obj;
                d.boundMode = ObjectDesc::BoundMode::Ray;  // POV-Ray's rule, not a clip
            } else {
                d.clippedBy = obj;
            }
        } else if (w == "sturm" || w == "open") {
            Fail(t, "'" + w + "' does not apply to " + kind);
        } else {
            Fail(t, "unexpected '" + w + "' in " + kind + " (expected an object modifier or '}')");
        }
    }
}

std::shared_ptr<ObjectVal> ObjectReader::ParseObject(const Token &start) {
    Nest guard(*this, start);
    const std::string &kind = start.text;
    if (kUnsupportedObjects.count(kind)) {
        if (!opt_.skipUnsupported)
            Fail(start, kind +
                            " is not modelled by zeroset (implicit surfaces, quadrics and CSG "
                            "only); --skip-unsupported leaves it out and renders the rest");
        Warn(start, kind + " is not modelled by zeroset: left out (--skip-unsupported)");
        result_.skipped.push_back(Loc(start).ToString() + ": " + kind);
        SkipBlock(start);
        // Left out of the original's geometry images too (compare says so).
        RecordEdit(start, PovSourceEdit::Kind::Remove);
        return nullptr;
    }
    ExpectPunct("{", "after " + kind);
    ObjectRead read(*this, start);
    if (!ReadKindHead(read)) return nullptr;
    ReadModifiers(read);
    if (!FinishKind(read)) return nullptr;
    std::shared_ptr<ObjectVal> &o = read.o;
    ObjectDesc &d = read.o->desc;
    // uv_mapping takes POV-Ray's texture coordinates: a sphere's, torus's and box's own maps, a
    // mesh's uv_vectors, and for the other shapes the point's x and y (POV-Ray's default). A
    // mesh without uv_vectors (all at POV-Ray's one default coordinate) is drawn at the point.
    if (o->texture && o->texture->m.pigment && o->texture->m.pigment->uvMapping) {
        const MeshDesc *mesh = std::get_if<MeshDesc>(&d.shape);
        if (mesh && mesh->data->uvs.empty())
            result_.approximations.push_back(
                Loc(start).ToString() + ": uv_mapping on a " + read.kind +
                " without uv_vectors (the pattern is evaluated at the point)");
    }
    std::string &kindForBounds = read.kindForBounds;
    // POV-Ray's default for the shapes it may solve either way: its closed-form solver.
    if (!d.povSturm &&
        (std::holds_alternative<PolyDesc>(d.shape) || std::holds_alternative<TorusDesc>(d.shape) ||
         std::holds_alternative<BlobDesc>(d.shape)))
        d.povSturm = false;
    o->povKind = kindForBounds;
    return o;
}

}  // namespace zs::pov
