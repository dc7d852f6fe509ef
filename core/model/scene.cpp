#include "core/model/scene.h"

#include <algorithm>
#include <cmath>

#include "core/expr/expr.h"
#include "core/format.h"
#include "core/solvers/root_solver.h"

namespace zs {

std::string FileLoc::ToString() const {
    // Unknown parts are left out rather than printed as 0, so a whole-file error reads "file".
    std::string s = file.empty() ? std::string("<unknown>") : file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    }
    return s;
}

SceneError::SceneError(FileLoc loc, const std::string &message)
    : std::runtime_error(loc.ToString() + ": error: " + message),
      loc_(std::move(loc)),
      message_(message) {}

Transform TransformDesc::Compose() const {
    // The first op written acts first, so each later op multiplies on the left.
    Transform renderFromObject;
    for (const TransformOp &op : ops) {
        Transform t;
        switch (op.kind) {
            case TransformOp::Kind::Translate:
                t = Transform::Translate(op.v);
                break;
            case TransformOp::Kind::Rotate:
                t = Transform::RotateXYZ(op.v);
                break;
            case TransformOp::Kind::Scale:
                t = Transform::Scale(op.v);
                break;
            case TransformOp::Kind::Matrix:
                t = Transform::FromPovMatrix(op.m.data());
                break;
        }
        renderFromObject = t * renderFromObject;
    }
    return renderFromObject;
}

namespace {

[[noreturn]] void Fail(const FileLoc &loc, const std::string &message) {
    throw SceneError(loc, message);
}

bool Finite(double v) { return std::isfinite(v); }
bool Finite(const RGB &c) { return Finite(c.r) && Finite(c.g) && Finite(c.b); }

// Parallel or zero: the cross product is negligible against the lengths.
bool Parallel(const Vec3 &a, const Vec3 &b) {
    double la = Length(a), lb = Length(b);
    if (!(la > 0) || !(lb > 0)) return true;
    return Length(Cross(a, b)) <= 1e-12 * la * lb;
}

std::string SolverList() {
    std::string s;
    for (std::string_view n : RootSolverNames()) {
        if (!s.empty()) s += ", ";
        s += n;
    }
    return s;
}

void CheckSolver(const std::string &name, const FileLoc &loc) {
    if (!FindRootSolver(name))
        Fail(loc, "unknown solver '" + name + "' (expected one of: " + SolverList() + ")");
}

void CheckAdaptiveAntialias(const AdaptiveAntialias &a, const FileLoc &loc) {
    if (a.method < 0 || a.method > 2)
        Fail(loc, "antialias method must be 0 (off), 1 or 2 (POV-Ray's +AM)");
    if (!(a.threshold >= 0 && a.threshold <= 1)) Fail(loc, "antialias threshold must be in 0..1");
    if (a.depth < 1 || a.depth > 9) Fail(loc, "antialias depth must be in 1..9 (POV-Ray's +R)");
    if (!(a.jitter >= 0 && a.jitter <= 1)) Fail(loc, "antialias jitter must be in 0..1");
    if (!(a.gamma > 0 && a.gamma <= 10)) Fail(loc, "antialias gamma must be in (0, 10]");
}

// What a pigment's and a normal's patterns share: finite values and an invertible transform.
void CheckPattern(const PatternDesc &p, const Transform &objectFromPattern, const FileLoc &loc,
                  const std::string &what) {
    const Vec3 g = p.gradient, t = p.turbulence;
    for (double v : {g.x, g.y, g.z, p.frequency, p.phase, p.exponent, t.x, t.y, t.z,
                     double(p.omega), double(p.lambda), p.agateTurbulence})
        if (!std::isfinite(v)) Fail(loc, what + " pattern value is not finite");
    const Matrix4 &m = objectFromPattern.GetMatrix(), &mi = objectFromPattern.GetInverseMatrix();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            if (!std::isfinite(m.m[i][j]) || !std::isfinite(mi.m[i][j]))
                Fail(loc, what + " transform is singular or not finite");
    if (p.kind == PatternDesc::Kind::Function) {
        if (!p.function || !p.function->program)
            Fail(loc, what + " function pattern has no compiled expression");
        for (const FunctionPatternDesc::Called &c : p.function->functions)
            if (!c.source) Fail(loc, what + " function pattern calls '" + c.name + "', not given");
    }
    if (p.kind == PatternDesc::Kind::Average && what != "pigment" && what != "normal")
        Fail(loc, "the average pattern is a pigment's or a normal's only");
}

void CheckNormal(const NormalDesc &n, const FileLoc &loc, int depth) {
    if (depth > 16) Fail(loc, "normals nested deeper than 16 (normal maps)");
    if (!std::isfinite(n.amount) || !(n.accuracy > 0) || !std::isfinite(n.accuracy))
        Fail(loc, "normal bump_size must be finite and accuracy > 0");
    for (const SlopeMapEntry &e : n.slopeMap)
        if (!std::isfinite(e.value) || !std::isfinite(e.height) || !std::isfinite(e.slope))
            Fail(loc, "normal slope map is not finite");
    CheckPattern(n.pattern, n.objectFromPattern, loc, "normal");
    if (n.pattern.kind == PatternDesc::Kind::Average && n.normalMap.empty())
        Fail(loc, "an average normal needs a normal map");
    for (size_t i = 0; i < n.normalMap.size(); ++i) {
        const NormalMapEntry &e = n.normalMap[i];
        if (!std::isfinite(e.value)) Fail(loc, "normal map value is not finite");
        if (n.pattern.kind != PatternDesc::Kind::Average && i > 0 &&
            e.value < n.normalMap[i - 1].value)
            Fail(loc, "normal map values must not decrease");
        if (e.normal) CheckNormal(*e.normal, loc, depth + 1);
    }
}

void CheckMaterial(const Material &m, const FileLoc &loc) {
    if (!Finite(m.color)) Fail(loc, "material color is not finite");
    for (const RGB &c : {m.ambient, m.emission, m.reflectionMin, m.reflectionMax})
        if (!Finite(c)) Fail(loc, "material colour value is not finite");
    for (double v : {m.diffuse, m.diffuseBack, m.brilliance, m.phong, m.phongSize, m.specular,
                     m.roughness, m.metallic, m.crand, m.irid, m.iridThickness, m.iridTurbulence,
                     m.reflectionFalloff, m.reflectionExponent, m.reflectionMetallic})
        if (!Finite(v)) Fail(loc, "material value is not finite");
    if (m.reflectionExponent == 0) Fail(loc, "reflection exponent must not be 0");
    if (m.under.size() + 1 > kMaxTextureLayers)
        Fail(loc, "more than " + std::to_string(kMaxTextureLayers) + " texture layers");
    for (const Material &layer : m.under) CheckMaterial(layer, loc);
    if (m.inside) {
        if (!m.inside->under.empty() || m.inside->inside)
            Fail(loc, "an interior_texture has one layer and no interior_texture of its own");
        CheckMaterial(*m.inside, loc);
    }
    if (!(m.roughness > 0)) Fail(loc, "roughness must be > 0, got " + FormatDouble(m.roughness));
    if (m.phongSize < 0) Fail(loc, "phong_size must be >= 0, got " + FormatDouble(m.phongSize));
    if (m.brilliance < 0) Fail(loc, "brilliance must be >= 0, got " + FormatDouble(m.brilliance));
    for (double v : {m.filter, m.transmit, m.ior, m.fadeDistance, m.fadePower, m.caustics})
        if (!Finite(v)) Fail(loc, "material value is not finite");
    if (!Finite(m.fadeColor)) Fail(loc, "material fade_color is not finite");
    if (!(m.ior > 0)) Fail(loc, "ior must be > 0, got " + FormatDouble(m.ior));
    if (m.normal) CheckNormal(*m.normal, loc, 0);
    if (m.textureMap) {
        const TextureMapDesc &map = *m.textureMap;
        using K = PatternDesc::Kind;
        const size_t n = map.textures.size();
        if (n == 0) Fail(loc, "a texture map has no textures");
        if (map.pattern.kind == K::ImageMap) {
            if (!map.pattern.image || !map.pattern.image->pixels)
                Fail(loc, "a material map has no image read");
        } else if (!map.average && map.pattern.Discrete()) {
            if (n != size_t(map.pattern.Cells()))
                Fail(loc, "a discrete texture map needs one texture per cell");
        } else if (map.values.size() != n) {
            Fail(loc, "a texture map needs one value per texture");
        }
        for (double v : map.values)
            if (!std::isfinite(v)) Fail(loc, "texture map value is not finite");
        CheckPattern(map.pattern, map.objectFromPattern, loc, "texture map");
        for (const Material &t : map.textures) CheckMaterial(t, loc);
    }
    if (m.pigment) {
        const PigmentDesc &p = *m.pigment;
        auto finite = [](const ColorFT &c) {
            return Finite(c.rgb) && std::isfinite(c.filter) && std::isfinite(c.transmit);
        };
        for (const ColorFT &c : p.colors)
            if (!finite(c)) Fail(loc, "pigment colour is not finite");
        for (const ColorMapEntry &e : p.colorMap)
            if (!finite(e.color) || !std::isfinite(e.value))
                Fail(loc, "pigment colour map is not finite");
        if (p.pattern.Discrete() && p.colors.size() != size_t(p.pattern.Cells()))
            Fail(loc, "pattern needs " + std::to_string(p.pattern.Cells()) + " colours");
        using K = PatternDesc::Kind;
        if (p.pattern.kind == K::ImageMap) {
            const auto &im = p.pattern.image;
            if (!im || !im->pixels || im->pixels->width <= 0 || im->pixels->height <= 0 ||
                im->pixels->rgbft.size() !=
                    size_t(im->pixels->width) * size_t(im->pixels->height) * 5)
                Fail(loc, "image_map has no image read");
        } else if (!p.pattern.Discrete() && p.colorMap.empty()) {
            Fail(loc, "pattern needs a colour map");
        }
        if (p.pattern.kind == K::PigmentPattern && !p.pattern.pigment)
            Fail(loc, "pigment_pattern needs a pigment");
        CheckPattern(p.pattern, p.objectFromPattern, loc, "pigment");
        const Vec3 b = p.pattern.brickSize;
        for (double v : {b.x, b.y, b.z, p.pattern.mortar})
            if (!std::isfinite(v)) Fail(loc, "pigment pattern value is not finite");
        if (!(b.x > 0 && b.y > 0 && b.z > 0)) Fail(loc, "brick_size must be > 0");
    }
}

void CheckTransform(const TransformDesc &t, const FileLoc &objLoc) {
    for (const TransformOp &op : t.ops) {
        const FileLoc &loc = op.loc.line > 0 ? op.loc : objLoc;
        if (!IsFinite(op.v)) Fail(loc, "transform has a non-finite value");
        switch (op.kind) {
            case TransformOp::Kind::Scale:
                if (op.v.x == 0 || op.v.y == 0 || op.v.z == 0)
                    Fail(loc, "singular transform: scale <" + FormatDouble(op.v.x) + ", " +
                                  FormatDouble(op.v.y) + ", " + FormatDouble(op.v.z) +
                                  "> has a zero component");
                break;
            case TransformOp::Kind::Matrix: {
                for (double v : op.m)
                    if (!Finite(v)) Fail(loc, "transform has a non-finite value");
                // Rows of POV-Ray's matrix are the images of x, y and z.
                Vec3 a{op.m[0], op.m[1], op.m[2]}, b{op.m[3], op.m[4], op.m[5]},
                    c{op.m[6], op.m[7], op.m[8]};
                double det = Dot(a, Cross(b, c));
                double scale = Length(a) * Length(b) * Length(c);
                if (!(std::abs(det) > 1e-12 * scale))
                    Fail(loc, "singular transform: matrix has determinant " + FormatDouble(det));
                break;
            }
            default:
                break;
        }
    }
    Matrix4 inv;
    Matrix4 m = t.Compose().GetMatrix();
    if (!Inverse(m, &inv))
        Fail(t.ops.empty() ? objLoc : t.ops.front().loc, "singular transform (not invertible)");
}

bool Positive(double v) { return v > 0 && std::isfinite(v); }

}  // namespace

void ValidateShape(const ShapeDesc &shape, const FieldPlace &at, const Limits &limits) {
    const FileLoc loc = at("");
    std::visit(
        [&](const auto &s) {
            using T = std::decay_t<decltype(s)>;
            if constexpr (std::is_same_v<T, SphereDesc>) {
                if (!IsFinite(s.center)) Fail(at("center"), "sphere center is not finite");
                if (!(s.radius > 0) || !Finite(s.radius))
                    Fail(at("radius"), "sphere radius must be > 0, got " + FormatDouble(s.radius));
            } else if constexpr (std::is_same_v<T, PlaneDesc>) {
                if (!IsFinite(s.normal) || !Finite(s.distance))
                    Fail(loc, "plane has a non-finite value");
                if (!(Length(s.normal) > 0)) Fail(at("normal"), "plane normal must not be zero");
            } else if constexpr (std::is_same_v<T, BoxDesc>) {
                if (!IsFinite(s.corner1) || !IsFinite(s.corner2))
                    Fail(at(IsFinite(s.corner1) ? "corner2" : "corner1"),
                         "box corner is not finite");
                if (s.corner1.x == s.corner2.x || s.corner1.y == s.corner2.y ||
                    s.corner1.z == s.corner2.z)
                    Fail(at("corners"), "box is flat: corner1 and corner2 share a coordinate");
            } else if constexpr (std::is_same_v<T, QuadricDesc>) {
                bool any = false;
                for (double c : s.coef) {
                    if (!Finite(c)) Fail(at("coefficients"), "quadric coefficient is not finite");
                    any = any || c != 0;
                }
                if (!any) Fail(loc, "quadric has all coefficients zero");
                if (s.slab && !(Finite(s.slab->ylo) && Finite(s.slab->yhi)))
                    Fail(at("slab"), "quadric slab is not finite");
                if (s.slab && !(s.slab->ylo < s.slab->yhi))
                    Fail(at("slab"), "quadric slab must have ylo < yhi, got [" +
                                         FormatDouble(s.slab->ylo) + ", " +
                                         FormatDouble(s.slab->yhi) + "]");
            } else if constexpr (std::is_same_v<T, TorusDesc>) {
                if (!(s.major > 0) || !Finite(s.major))
                    Fail(at("major"),
                         "torus major radius must be > 0, got " + FormatDouble(s.major));
                if (!(s.minor > 0) || !Finite(s.minor))
                    Fail(at("minor"),
                         "torus minor radius must be > 0, got " + FormatDouble(s.minor));
                if (s.sheets == TorusDesc::Sheets::Inner && !(s.minor > s.major))
                    Fail(at("sheets"),
                         "torus sheets 'inner' needs a spindle torus (minor > major)");
            } else if constexpr (std::is_same_v<T, PolyDesc>) {
                if (s.degree < 1 || s.degree > kMaxPolyDegree)
                    Fail(loc, "poly degree must be in 1.." + std::to_string(kMaxPolyDegree) +
                                  ", got " + std::to_string(s.degree));
                bool any = false;
                for (const Monomial &m : s.terms) {
                    if (!Finite(m.c)) Fail(loc, "poly coefficient is not finite");
                    if (m.i < 0 || m.j < 0 || m.k < 0) Fail(loc, "poly term has a negative power");
                    if (m.i + m.j + m.k > s.degree)
                        Fail(loc, "poly term of degree " + std::to_string(m.i + m.j + m.k) +
                                      " exceeds the degree " + std::to_string(s.degree));
                    any = any || m.c != 0;
                }
                if (!any) Fail(loc, "poly has no non-zero term");
            } else if constexpr (std::is_same_v<T, CsgDesc>) {
                if (s.children.empty()) Fail(loc, "CSG needs at least one child object");
            } else if constexpr (std::is_same_v<T, SuperellipsoidDesc>) {
                if (!Positive(s.e) || !Positive(s.n))
                    Fail(loc, "superellipsoid exponents must be > 0, got e = " + FormatDouble(s.e) +
                                  ", n = " + FormatDouble(s.n));
                if (!Positive(s.radii.x) || !Positive(s.radii.y) || !Positive(s.radii.z))
                    Fail(loc, "superellipsoid radii must be > 0");
            } else if constexpr (std::is_same_v<T, RatioquadricDesc>) {
                if (!Positive(s.e) || !Positive(s.n))
                    Fail(loc, "ratioquadric exponents must be > 0, got e = " + FormatDouble(s.e) +
                                  ", n = " + FormatDouble(s.n));
                if (s.kind == RatioquadricDesc::Kind::Ellipsoid &&
                    (!Positive(s.radii.x) || !Positive(s.radii.y) || !Positive(s.radii.z)))
                    Fail(loc, "ratioquadric radii must be > 0");
                if (s.kind == RatioquadricDesc::Kind::Toroid &&
                    !(Positive(s.minor) && Positive(s.major) && s.minor < s.major))
                    Fail(loc, "ratioquadric toroid needs 0 < minor < major, got minor " +
                                  FormatDouble(s.minor) + ", major " + FormatDouble(s.major));
            } else if constexpr (std::is_same_v<T, IsosurfaceDesc>) {
                if (s.program && int64_t(s.program->Nodes().size()) > limits.exprNodes)
                    Fail(loc, "the isosurface function has " +
                                  std::to_string(s.program->Nodes().size()) +
                                  " nodes, more than the " +
                                  LimitNote("expr_nodes", limits.exprNodes));
            } else if constexpr (std::is_same_v<T, BlobDesc>) {
                if (int64_t(s.components.size()) > limits.blobComponents)
                    Fail(loc, "blob has " + std::to_string(s.components.size()) +
                                  " components, more than the " +
                                  LimitNote("blob_components", limits.blobComponents));
                ValidateBlob(s, loc);
            } else if constexpr (std::is_same_v<T, BlobTreeDesc>) {
                ValidateBlobTree(s, loc);
            } else if constexpr (std::is_same_v<T, MeshDesc>) {
                if (!s.data || s.data->triangles.empty()) Fail(loc, "mesh has no triangles");
                const MeshData &m = *s.data;
                if (int64_t(m.triangles.size()) > limits.meshTriangles)
                    Fail(loc, "mesh has " + std::to_string(m.triangles.size()) +
                                  " triangles, more than the " +
                                  LimitNote("mesh_triangles", limits.meshTriangles));
                for (const Point3 &v : m.vertices)
                    if (!IsFinite(v)) Fail(loc, "mesh vertex is not finite");
                if (!m.normals.empty() && m.normals.size() != m.vertices.size())
                    Fail(loc, "mesh has " + std::to_string(m.normals.size()) + " normals for " +
                                  std::to_string(m.vertices.size()) +
                                  " vertices (expected none or one per vertex)");
                for (const Normal3 &n : m.normals)
                    if (!IsFinite(n) || !(Length(n) > 0))
                        Fail(loc, "mesh normal is zero or not finite");
                const long long nv = (long long)m.vertices.size();
                for (size_t i = 0; i < m.triangles.size(); ++i)
                    for (int k : m.triangles[i])
                        if (k < 0 || k >= nv)
                            Fail(loc, "mesh triangle " + std::to_string(i) + " refers to vertex " +
                                          std::to_string(k) + " of " + std::to_string(nv));
            }
        },
        shape);
}

void ValidateShape(const ShapeDesc &shape, const FileLoc &loc, const Limits &limits) {
    ValidateShape(
        shape, [&loc](std::string_view) { return loc; }, limits);
}

namespace {

void CheckObject(const ObjectDesc &o, const FileLoc &parentLoc, const Limits &limits) {
    const FileLoc &loc = o.loc.line > 0 ? o.loc : parentLoc;
    ValidateShape(o.shape, loc, limits);
    if (const auto *csg = std::get_if<CsgDesc>(&o.shape))
        for (const ObjectDesc &c : csg->children) CheckObject(c, loc, limits);
    CheckTransform(o.transform, loc);
    if (o.material) CheckMaterial(*o.material, loc);
    if (!o.solver.empty()) CheckSolver(o.solver, loc);
    if (o.boundedBy) CheckObject(*o.boundedBy, loc, limits);
    if (o.clippedBy) CheckObject(*o.clippedBy, loc, limits);
}

// Counts the objects and measures the nesting with an explicit stack (every other pass over the
// tree recurses, so this one must not); fails at the first object past a limit.
void CheckTreeSize(const SceneDesc &scene, const FileLoc &fileLoc) {
    const Limits &limits = scene.limits;
    struct Item {
        const ObjectDesc *o;
        int64_t depth;
        const FileLoc *loc;  // the nearest located ancestor's place
    };
    std::vector<Item> stack;
    for (auto it = scene.objects.rbegin(); it != scene.objects.rend(); ++it)
        stack.push_back({&*it, 1, &fileLoc});
    int64_t count = 0;
    while (!stack.empty()) {
        Item item = stack.back();
        stack.pop_back();
        const FileLoc &loc = item.o->loc.line > 0 ? item.o->loc : *item.loc;
        if (++count > limits.objects)
            Fail(loc, "the scene has more than " + std::to_string(limits.objects) +
                          " objects (CSG members, bounded_by and clipped_by count; " +
                          LimitNote("objects", limits.objects) + ")");
        if (item.depth > limits.csgDepth) Fail(loc, CsgDepthMessage(limits));
        if (item.o->clippedBy) stack.push_back({item.o->clippedBy.get(), item.depth + 1, &loc});
        if (item.o->boundedBy) stack.push_back({item.o->boundedBy.get(), item.depth + 1, &loc});
        if (const auto *c = std::get_if<CsgDesc>(&item.o->shape))
            for (auto it = c->children.rbegin(); it != c->children.rend(); ++it)
                stack.push_back({&*it, item.depth + 1, &loc});
    }
}

void CheckCamera(const CameraDesc &c, const FileLoc &loc) {
    if (!IsFinite(c.location) || !IsFinite(c.direction) || !IsFinite(c.up) || !IsFinite(c.sky))
        Fail(loc, "camera has a non-finite value");
    if (!(Length(c.direction) > 0)) Fail(loc, "camera direction must not be zero");
    if (!(Length(c.up) > 0)) Fail(loc, "camera up must not be zero");
    if (c.right && (!IsFinite(*c.right) || !(Length(*c.right) > 0)))
        Fail(loc, "camera right must not be zero");
    // look_at rebuilds up and right from sky (POV-Ray's Parse_Camera), so only a camera
    // without it needs them apart from the direction.
    if (!c.lookAt && Parallel(c.direction, c.up)) Fail(loc, "camera up is parallel to direction");
    if (!c.lookAt && c.right && Parallel(c.direction, *c.right))
        Fail(loc, "camera right is parallel to direction");
    if (c.angle && !(*c.angle > 0 && *c.angle < 180))
        Fail(loc, "camera angle must be in (0, 180) degrees, got " + FormatDouble(*c.angle));
    if (c.lookAt) {
        if (!IsFinite(*c.lookAt)) Fail(loc, "camera look_at is not finite");
        Vec3 view = *c.lookAt - c.location;
        if (!(Length(view) > 0)) Fail(loc, "camera look_at equals location");
        if (Parallel(view, c.sky))
            Fail(loc, "camera sky is parallel to the view direction (look_at - location)");
    }
}

}  // namespace

int64_t ObjectDepth(const ObjectDesc &o) {
    std::vector<std::pair<const ObjectDesc *, int64_t>> stack = {{&o, 1}};
    int64_t deepest = 0;
    while (!stack.empty()) {
        auto [obj, depth] = stack.back();
        stack.pop_back();
        deepest = std::max(deepest, depth);
        if (obj->boundedBy) stack.push_back({obj->boundedBy.get(), depth + 1});
        if (obj->clippedBy) stack.push_back({obj->clippedBy.get(), depth + 1});
        if (const auto *c = std::get_if<CsgDesc>(&obj->shape))
            for (const ObjectDesc &child : c->children) stack.push_back({&child, depth + 1});
    }
    return deepest;
}

std::string CsgDepthMessage(const Limits &limits) {
    return "objects nested deeper than " + std::to_string(limits.csgDepth) +
           " levels (CSG, bounded_by, clipped_by; " + LimitNote("csg_depth", limits.csgDepth) + ")";
}

void Validate(const SceneDesc &scene) {
    FileLoc fileLoc{scene.path, 0, 0};
    if (scene.version != 1)
        Fail(fileLoc,
             "unsupported format version " + std::to_string(scene.version) + " (expected 1)");
    CheckCamera(scene.camera, scene.camera.loc.line > 0 ? scene.camera.loc : fileLoc);
    for (const LightDesc &l : scene.lights) {
        const FileLoc &loc = l.loc.line > 0 ? l.loc : fileLoc;
        if (!IsFinite(l.position) || !Finite(l.color) || !IsFinite(l.pointAt) ||
            !IsFinite(l.axis1) || !IsFinite(l.axis2) || !Finite(l.radius) || !Finite(l.falloff) ||
            !Finite(l.tightness) || !Finite(l.fadeDistance) || !Finite(l.fadePower))
            Fail(loc, "light has a non-finite value");
        if (l.size1 < 0 || l.size2 < 0 || l.size1 > 1024 || l.size2 > 1024)
            Fail(loc, "area_light sizes must be within 1..1024");
        if ((l.type != LightDesc::Type::Point || l.parallel) &&
            !(Distance(l.pointAt, l.position) > 0))
            Fail(loc, "point_at must differ from the light's position");
    }
    if (!Finite(scene.background)) Fail(fileLoc, "background is not finite");
    if (scene.skySphere) {
        if (!Finite(scene.skySphere->emission)) Fail(fileLoc, "sky_sphere emission is not finite");
        for (const SkyPigment &l : scene.skySphere->layers) {
            Material m;
            m.color = l.color.rgb;
            m.filter = l.color.filter;
            m.transmit = l.color.transmit;
            m.pigment = l.pattern;
            CheckMaterial(m, fileLoc);
        }
    }
    for (const FogDesc &f : scene.fogs) {
        const FileLoc &loc = f.loc.line > 0 ? f.loc : fileLoc;
        if (!Finite(f.distance) || !Finite(f.color.rgb) || !Finite(f.color.filter) ||
            !Finite(f.color.transmit) || !IsFinite(f.turbulence) || !Finite(f.turbDepth) ||
            !Finite(f.offset) || !Finite(f.alt) || !IsFinite(f.up) || !(Length(f.up) > 0))
            Fail(loc, "fog has a non-finite or degenerate value");
    }
    for (const RainbowDesc &rb : scene.rainbows) {
        const FileLoc &loc = rb.loc.line > 0 ? rb.loc : fileLoc;
        bool ok = Finite(rb.angle) && Finite(rb.width) && Finite(rb.distance) &&
                  Finite(rb.jitter) && IsFinite(rb.direction) && IsFinite(rb.up) &&
                  Length(rb.direction) > 0 && Length(rb.up) > 0 && rb.arcAngle >= rb.falloffAngle;
        ok = ok && std::abs(1 - std::abs(Dot(Normalize(rb.up), Normalize(rb.direction)))) >= 1e-10;
        for (const ColorMapEntry &e : rb.colorMap)
            ok = ok && Finite(e.value) && Finite(e.color.rgb) && Finite(e.color.filter) &&
                 Finite(e.color.transmit);
        if (!ok) Fail(loc, "rainbow has a non-finite or degenerate value");
    }
    if (!Finite(scene.ambientLight)) Fail(fileLoc, "ambient_light is not finite");
    for (const auto &[name, m] : scene.materials) CheckMaterial(m, fileLoc);

    const RenderSettings &s = scene.settings;
    // Only a sanity bound: the command line may still change the size, so Limits::imageSide
    // and imagePixels are checked on the final size (CheckImageSize), and by the importers on
    // a size written in the file.
    const int kSide = 1 << 20;
    if (s.width < 1 || s.width > kSide)
        Fail(fileLoc, "width must be in 1.." + std::to_string(kSide));
    if (s.height < 1 || s.height > kSide)
        Fail(fileLoc, "height must be in 1.." + std::to_string(kSide));
    if (s.antialias < 1 || s.antialias > kMaxAntialias)
        Fail(fileLoc, "antialias must be in 1.." + std::to_string(kMaxAntialias));
    CheckAdaptiveAntialias(s.adaptive, fileLoc);
    if (s.maxDepth < 1 || s.maxDepth > kMaxTraceDepth)
        Fail(fileLoc, "max_depth must be in 1.." + std::to_string(kMaxTraceDepth));
    CheckSolver(s.solver, fileLoc);

    if (scene.objects.empty()) Fail(fileLoc, "expected at least one object under 'objects'");
    CheckTreeSize(scene, fileLoc);
    for (const ObjectDesc &o : scene.objects) CheckObject(o, fileLoc, scene.limits);
}

namespace {

ObjectDesc ObjectWithSolver(const ObjectDesc &o, const std::string &solver) {
    ObjectDesc c = o;
    c.solver = solver;
    if (auto *csg = std::get_if<CsgDesc>(&c.shape))
        for (ObjectDesc &child : csg->children) child = ObjectWithSolver(child, solver);
    if (c.boundedBy)
        c.boundedBy = std::make_shared<ObjectDesc>(ObjectWithSolver(*c.boundedBy, solver));
    if (c.clippedBy)
        c.clippedBy = std::make_shared<ObjectDesc>(ObjectWithSolver(*c.clippedBy, solver));
    return c;
}

}  // namespace

SceneDesc WithSolver(const SceneDesc &scene, const std::string &solver) {
    SceneDesc c = scene;
    for (ObjectDesc &o : c.objects) o = ObjectWithSolver(o, solver);
    c.settings.solver = solver;
    return c;
}

}  // namespace zs
