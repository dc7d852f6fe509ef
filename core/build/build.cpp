#include "core/build/build.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/build/superquadric_build.h"
#include "core/shapes/blob.h"
#include "core/shapes/box.h"
#include "core/shapes/csg.h"
#include "core/shapes/isosurface.h"
#include "core/shapes/mesh.h"
#include "core/shapes/plane.h"
#include "core/shapes/poly_surface.h"
#include "core/shapes/quadric.h"
#include "core/shapes/slab_quadric.h"
#include "core/shapes/sphere.h"
#include "core/shapes/torus.h"
#include "core/solvers/root_solver.h"

namespace zs {

static_assert(kMaxIsoDepth == IsoSurface::kMaxDepthCap, "Limits::isoDepth's range");

namespace {

const RootSolver *ResolveSolver(std::string_view name) {
    if (name.empty()) name = "auto";
    const RootSolver *s = FindRootSolver(name);
    return s ? s : &GetRootSolver("auto");
}

Csg::Op ToOp(CsgDesc::Op op) {
    switch (op) {
        case CsgDesc::Op::Union:
            return Csg::Op::Union;
        case CsgDesc::Op::Intersection:
            return Csg::Op::Intersection;
        case CsgDesc::Op::Difference:
            return Csg::Op::Difference;
        case CsgDesc::Op::Merge:
            return Csg::Op::Merge;
    }
    return Csg::Op::Union;
}

}  // namespace

namespace {

// Largest factor by which the linear part of t stretches a vector, bounded above by
// sqrt(‖A‖₁ ‖A‖∞) (max column sum times max row sum; exact for rotations times uniform scales):
// an object-space distance e maps to at most Stretch(t) · e.
double Stretch(const Transform &t) {
    const Matrix4 &m = t.GetMatrix();
    double row = 0, col = 0;
    for (int i = 0; i < 3; ++i) {
        row = std::max(row, std::abs(m.m[i][0]) + std::abs(m.m[i][1]) + std::abs(m.m[i][2]));
        col = std::max(col, std::abs(m.m[0][i]) + std::abs(m.m[1][i]) + std::abs(m.m[2][i]));
    }
    return std::sqrt(row * col);
}

}  // namespace

std::unique_ptr<Shape> BuildObject(const ObjectDesc &obj, const Transform &renderFromParent,
                                   const Material *parentMaterial, std::string_view parentSolver,
                                   BuiltObjects &storage, double parentAccuracy) {
    Transform renderFromObject =
        obj.transform.Empty() ? renderFromParent : renderFromParent * obj.transform.Compose();
    const Material *material = parentMaterial;
    // double_illuminate reaches the whole tree below the object that sets it.
    const bool twoSided =
        obj.doubleIlluminate || (parentMaterial && parentMaterial->doubleIlluminate);
    // A pattern is fixed to the object that holds the material (and moves with it); so are
    // a patterned texture's pattern and its textures' patterns, its layers' and its back's.
    auto place = [&](Material &t, auto &&self) -> void {
        if (t.normal)
            t.normalFromRender = (renderFromObject * t.normal->objectFromPattern).Inverse();
        if (t.pigment)
            t.patternFromRender = (renderFromObject * t.pigment->objectFromPattern).Inverse();
        for (Material &layer : t.under) self(layer, self);
        if (t.textureMap) {
            auto map = std::make_shared<TextureMapDesc>(*t.textureMap);
            t.patternFromRender = (renderFromObject * map->objectFromPattern).Inverse();
            for (Material &inner : map->textures) self(inner, self);
            t.textureMap = map;
        }
        if (t.inside) {
            auto inside = std::make_shared<Material>(*t.inside);
            self(*inside, self);
            t.inside = inside;
        }
    };
    if (obj.material) {
        storage.materials.push_back(*obj.material);
        Material &m = storage.materials.back();
        m.doubleIlluminate = twoSided;
        place(m, place);
        material = &m;
    }
    if (!material || (twoSided && !material->doubleIlluminate)) {
        storage.materials.push_back(material ? *material : Material{});
        storage.materials.back().doubleIlluminate = twoSided;
        material = &storage.materials.back();
    }
    // A blob whose components have textures of their own: its surface blends them
    // (BlobTextures); a component without one has the blob's.
    if (const auto *blob = std::get_if<BlobDesc>(&obj.shape);
        blob && std::any_of(blob->components.begin(), blob->components.end(),
                            [](const BlobComponentDesc &c) { return c.material != nullptr; })) {
        std::vector<const Material *> textures;
        for (const BlobComponentDesc &c : blob->components) {
            if (!c.material) {
                textures.push_back(material);
                continue;
            }
            storage.materials.push_back(*c.material);
            Material &t = storage.materials.back();
            t.doubleIlluminate = twoSided;
            place(t, place);
            textures.push_back(&t);
        }
        storage.materials.push_back(*material);
        Material &m = storage.materials.back();
        m.blend = std::make_shared<BlobTextures>(renderFromObject, BlobAtTime(*blob, 0),
                                                 std::move(textures));
        material = &m;
    }
    std::string_view solverName = obj.solver.empty() ? parentSolver : std::string_view(obj.solver);
    const RootSolver *solver = ResolveSolver(solverName);
    const double accuracy = obj.accuracy >= 0 ? obj.accuracy : parentAccuracy;

    // A box bounded_by around a polynomial also becomes the polynomial's own search box.
    Bounds3 polyBox = Bounds3::Infinite();
    if (obj.boundedBy && obj.boundMode == ObjectDesc::BoundMode::Clip &&
        obj.boundedBy->transform.Empty())
        if (const auto *b = std::get_if<BoxDesc>(&obj.boundedBy->shape))
            polyBox = Bounds3(b->corner1, b->corner2);

    std::unique_ptr<Shape> shape = std::visit(
        [&](const auto &d) -> std::unique_ptr<Shape> {
            using T = std::decay_t<decltype(d)>;
            const Transform &t = renderFromObject;
            if constexpr (std::is_same_v<T, SphereDesc>) {
                return std::make_unique<Sphere>(t, material, solver, d.center, d.radius);
            } else if constexpr (std::is_same_v<T, PlaneDesc>) {
                return std::make_unique<Plane>(t, material, solver, d.normal, d.distance);
            } else if constexpr (std::is_same_v<T, BoxDesc>) {
                return std::make_unique<Box>(t, material, solver, d.corner1, d.corner2);
            } else if constexpr (std::is_same_v<T, QuadricDesc>) {
                if (!d.slab) return std::make_unique<Quadric>(t, material, solver, d.coef);
                // One leaf (POV-Ray's cylinder and cone): bounded where the cross-sections are
                // ellipses around y, else by the slab alone.
                const QuadricSlab &sl = *d.slab;
                const Bounds3 b = SlabQuadric::PieceBounds(d.coef, sl.ylo, sl.yhi)
                                      .value_or(SlabQuadric::SlabBounds(sl.ylo, sl.yhi));
                return std::make_unique<SlabQuadric>(t, material, solver, d.coef, sl.ylo, sl.yhi,
                                                     sl.open, b);
            } else if constexpr (std::is_same_v<T, TorusDesc>) {
                return std::make_unique<Torus>(t, material, solver, d.major, d.minor, d.sheets);
            } else if constexpr (std::is_same_v<T, PolyDesc>) {
                return std::make_unique<PolySurface>(t, material, solver, Poly3(d.terms), polyBox);
            } else if constexpr (std::is_same_v<T, SuperellipsoidDesc>) {
                return BuildSuperellipsoid(d, t, material, solver);
            } else if constexpr (std::is_same_v<T, RatioquadricDesc>) {
                return BuildRatioquadric(d, t, material, solver);
            } else if constexpr (std::is_same_v<T, IsosurfaceDesc>) {
                std::unique_ptr<Shape> iso = BuildIsosurface(d, t, material, solver);
                if (auto *general = dynamic_cast<IsoSurface *>(iso.get()))
                    general->SetSubdivisionLimits(
                        int(storage.limits.isoDepth),
                        int(std::min<int64_t>(storage.limits.isoPieces, 1 << 30)));
                return iso;
            } else if constexpr (std::is_same_v<T, BlobDesc>) {
                return std::make_unique<Blob>(t, material, solver, BlobAtTime(d, 0));
            } else if constexpr (std::is_same_v<T, BlobTreeDesc>) {
                return std::make_unique<BlobTree>(t, material, solver, d);
            } else if constexpr (std::is_same_v<T, MeshDesc>) {
                return std::make_unique<Mesh>(t, material, d.data);
            } else {
                std::vector<std::unique_ptr<Shape>> children;
                for (const ObjectDesc &c : d.children)
                    children.push_back(BuildObject(c, t, material, solverName, storage, accuracy));
                return std::make_unique<Csg>(ToOp(d.op), std::move(children));
            }
        },
        obj.shape);
    if (accuracy > 0)
        if (auto *leaf = dynamic_cast<ObjectShape *>(shape.get()))
            leaf->SetAccuracy(accuracy / std::max(Stretch(renderFromObject), 1e-300));

    if (obj.clippedBy)
        shape = std::make_unique<Clipped>(
            std::move(shape),
            BuildObject(*obj.clippedBy, renderFromObject, material, solverName, storage));
    if (obj.boundedBy && obj.boundMode == ObjectDesc::BoundMode::Ray)
        shape = std::make_unique<RayBounded>(
            std::move(shape),
            BuildObject(*obj.boundedBy, renderFromObject, material, solverName, storage));
    else if (obj.boundedBy)
        shape = std::make_unique<Bounded>(
            std::move(shape),
            BuildObject(*obj.boundedBy, renderFromObject, material, solverName, storage));
    if (obj.inverse) shape = std::make_unique<Inverted>(std::move(shape));
    return shape;
}

BuiltObjects BuildObjects(const SceneDesc &scene, std::string_view runSolver) {
    BuiltObjects built;
    built.limits = scene.limits;
    built.materials.push_back(Material{});  // shared by every object without a material
    const Material *defaultMaterial = &built.materials.back();
    for (const ObjectDesc &obj : scene.objects)
        built.shapes.push_back(BuildObject(obj, Transform(), defaultMaterial, runSolver, built,
                                           scene.settings.accuracy));
    return built;
}

}  // namespace zs
