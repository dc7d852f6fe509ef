// The fused cylinder/cone leaf (SlabQuadric) against the CSG it replaces, built from the same
// shapes: the same crossings, first hits, inside tests and normals on random rays.
#include "core/shapes/slab_quadric.h"

#include <gtest/gtest.h>

#include <random>

#include "core/build/build.h"
#include "core/build/slab_match.h"
#include "core/shapes/csg.h"
#include "core/shapes/plane.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

const Material kMat{};

ObjectDesc PlaneObj(Vec3 n, double d) {
    ObjectDesc o;
    o.shape = PlaneDesc{n, d};
    return o;
}

// What the POV-Ray importer writes for cylinder/cone { base, cap, r1, r2 }: the quadric around y
// between y = 0 and y = 1, here in the frame `frame`.
ObjectDesc ImporterCone(double r1, double r2, bool open, const std::vector<TransformOp> &frame) {
    double k = r2 - r1;
    QuadricDesc q;
    q.coef = {1, -k * k, 1, 0, 0, 0, 0, -2 * r1 * k, 0, -r1 * r1};
    ObjectDesc quadric;
    quadric.shape = q;
    CsgDesc slab;
    slab.op = CsgDesc::Op::Intersection;
    slab.children = {PlaneObj({0, 1, 0}, 1), PlaneObj({0, -1, 0}, 0)};
    ObjectDesc out;
    if (open) {
        ObjectDesc clip;
        clip.shape = slab;
        quadric.clippedBy = std::make_shared<ObjectDesc>(clip);
        out = quadric;
    } else {
        CsgDesc inter;
        inter.op = CsgDesc::Op::Intersection;
        inter.children = {quadric, slab.children[0], slab.children[1]};
        out.shape = inter;
    }
    out.transform.ops = frame;
    return out;
}

// The same solid built the general way, as the build did before it fused the pattern.
std::unique_ptr<Shape> GeneralCone(double r1, double r2, bool open, const Transform &t) {
    double k = r2 - r1;
    auto quadric = std::make_unique<Quadric>(
        t, &kMat, nullptr,
        std::array<double, 10>{1, -k * k, 1, 0, 0, 0, 0, -2 * r1 * k, 0, -r1 * r1});
    std::vector<std::unique_ptr<Shape>> planes;
    planes.push_back(std::make_unique<Plane>(t, &kMat, nullptr, Vec3(0, 1, 0), 1));
    planes.push_back(std::make_unique<Plane>(t, &kMat, nullptr, Vec3(0, -1, 0), 0));
    if (open)
        return std::make_unique<Clipped>(
            std::move(quadric), std::make_unique<Csg>(Csg::Op::Intersection, std::move(planes)));
    std::vector<std::unique_ptr<Shape>> all;
    all.push_back(std::move(quadric));
    for (auto &p : planes) all.push_back(std::move(p));
    return std::make_unique<Csg>(Csg::Op::Intersection, std::move(all));
}

std::vector<ShapeHit> AllHits(const Shape &s, const Ray &r) {
    HitList hl;
    s.AllIntersections(r, 1e-9, kInf, hl);
    hl.Sort();
    return {hl.begin(), hl.end()};
}

struct Case {
    double r1, r2;
    bool open;
};

// Random rays through both: the same crossings, normals, first hits and inside tests.
void ExpectSameSolid(const Shape &fused, const Shape &general, const Point3 &aim,
                     std::mt19937 &rng) {
    Bounds3 around(aim - Vec3(4, 4, 4), aim + Vec3(4, 4, 4));
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        Point3 o = test::RandomIn(rng, around);
        // Aim at the solid half the time, so most rays hit.
        Vec3 d = i % 2 ? test::RandomUnit(rng) : Normalize(aim - o + 0.6 * test::RandomUnit(rng));
        Ray r{o, d};
        std::vector<ShapeHit> a = AllHits(fused, r), b = AllHits(general, r);
        ASSERT_EQ(a.size(), b.size()) << "ray " << i;
        for (size_t k = 0; k < a.size(); ++k) {
            ASSERT_NEAR(a[k].t, b[k].t, 1e-9 * (1 + b[k].t)) << "ray " << i;
            SurfaceInteraction sa = a[k].leaf->Surface(r, a[k].t);
            SurfaceInteraction sb = b[k].leaf->Surface(r, b[k].t);
            EXPECT_GT(Dot(sa.n, sb.n), 1 - 1e-9) << "ray " << i;
            EXPECT_LT(sa.pError, 1e-9);
            ++hits;
        }
        std::optional<ShapeHit> fa = fused.Intersect(r, 1e-9, kInf);
        std::optional<ShapeHit> fb = general.Intersect(r, 1e-9, kInf);
        ASSERT_EQ(fa.has_value(), fb.has_value()) << "ray " << i;
        if (fa) {
            EXPECT_NEAR(fa->t, fb->t, 1e-9 * (1 + fb->t));
        }
        Point3 p = test::RandomIn(rng, around);
        EXPECT_EQ(fused.Inside(p), general.Inside(p));
    }
    EXPECT_GT(hits, 10000);
}

TEST(SlabQuadric, SameSolidAsTheCsgItReplaces) {
    // A stretched, rotated, translated frame, as AxisFrame gives for an arbitrary axis.
    std::vector<TransformOp> frame(3);
    frame[0].kind = TransformOp::Kind::Scale;
    frame[0].v = {1, 2.5, 1};
    frame[1].kind = TransformOp::Kind::Rotate;
    frame[1].v = {20, 35, -50};
    frame[2].kind = TransformOp::Kind::Translate;
    frame[2].v = {0.3, -1, 2};
    std::mt19937 rng(11);
    for (const Case &c : {Case{0.7, 0.7, false}, Case{0.7, 0.7, true}, Case{1, 0.3, false},
                          Case{0.2, 1.1, true}, Case{0, 0.8, false}, Case{0.9, 0, false}}) {
        BuiltObjects storage;
        ObjectDesc desc = ImporterCone(c.r1, c.r2, c.open, frame);
        std::unique_ptr<Shape> fused = BuildObject(desc, Transform(), &kMat, "auto", storage);
        ASSERT_NE(dynamic_cast<const SlabQuadric *>(fused.get()), nullptr) << "not fused";
        EXPECT_TRUE(fused->Bounds().IsFinite());
        const Transform t = desc.transform.Compose();
        std::unique_ptr<Shape> general = GeneralCone(c.r1, c.r2, c.open, t);
        ExpectSameSolid(*fused, *general, t.ApplyPoint(Point3(0, 0.5, 0)), rng);
    }
}

TEST(SlabQuadric, AnyAxisAndScaledChildren) {
    // shapesq.inc's Helix clip: intersection { Cylinder_Z scale 2, plane { z, 1.4142 },
    // plane { -z, 0 } }, here moved and turned as a whole.
    ObjectDesc cyl;
    cyl.shape = QuadricDesc{{1, 1, 0, 0, 0, 0, 0, 0, 0, -1}, "quadric"};
    cyl.transform.ops.resize(1);
    cyl.transform.ops[0].kind = TransformOp::Kind::Scale;
    cyl.transform.ops[0].v = {2, 2, 2};
    CsgDesc inter;
    inter.op = CsgDesc::Op::Intersection;
    inter.children = {PlaneObj({0, 0, 1}, 1.4142), cyl, PlaneObj({0, 0, -1}, 0)};
    ObjectDesc desc;
    desc.shape = inter;
    desc.transform.ops.resize(2);
    desc.transform.ops[0].kind = TransformOp::Kind::Rotate;
    desc.transform.ops[0].v = {10, -70, 30};
    desc.transform.ops[1].kind = TransformOp::Kind::Translate;
    desc.transform.ops[1].v = {1, 2, 3};
    BuiltObjects storage;
    std::unique_ptr<Shape> fused = BuildObject(desc, Transform(), &kMat, "auto", storage);
    ASSERT_NE(dynamic_cast<const SlabQuadric *>(fused.get()), nullptr) << "not fused";
    const Transform t = desc.transform.Compose();
    std::vector<std::unique_ptr<Shape>> k;
    k.push_back(std::make_unique<Plane>(t, &kMat, nullptr, Vec3(0, 0, 1), 1.4142));
    k.push_back(std::make_unique<Quadric>(t * Transform::Scale({2, 2, 2}), &kMat, nullptr,
                                          std::array<double, 10>{1, 1, 0, 0, 0, 0, 0, 0, 0, -1}));
    k.push_back(std::make_unique<Plane>(t, &kMat, nullptr, Vec3(0, 0, -1), 0));
    Csg general(Csg::Op::Intersection, std::move(k));
    std::mt19937 rng(5);
    ExpectSameSolid(*fused, general, t.ApplyPoint(Point3(0, 0, 0.7)), rng);
}

TEST(SlabQuadric, QuadricInParentIsTheSameSurface) {
    const std::array<double, 10> c{1, -0.3, 2, 0.5, -0.2, 0.7, 0.1, -1, 0.4, -2};
    const Transform m = Transform::Translate({0.5, -2, 1}) * Transform::RotateXYZ({30, 40, 50}) *
                        Transform::Scale({1.5, 0.5, 2});
    const std::array<double, 10> p = QuadricInParent(c, m);
    auto f = [](const std::array<double, 10> &k, const Point3 &x) {
        return k[0] * x.x * x.x + k[1] * x.y * x.y + k[2] * x.z * x.z + k[3] * x.x * x.y +
               k[4] * x.x * x.z + k[5] * x.y * x.z + k[6] * x.x + k[7] * x.y + k[8] * x.z + k[9];
    };
    std::mt19937 rng(3);
    for (int i = 0; i < 100; ++i) {
        Point3 x = test::RandomIn(rng, Bounds3(Point3(-3, -3, -3), Point3(3, 3, 3)));
        EXPECT_NEAR(f(p, m.ApplyPoint(x)), f(c, x), 1e-12 * (1 + std::abs(f(c, x))));
    }
}

TEST(SlabQuadric, BoundsHoldTheSolid) {
    // The cone's widest cross-section is at an end; a concave profile's (B > 0) at its vertex.
    EXPECT_EQ(SlabQuadric::PieceBounds({1, -0.49, 1, 0, 0, 0, 0, -1.4, 0, -1}, 0, 1)->pMax.x,
              SlabQuadric::PieceBounds({1, -0.49, 1, 0, 0, 0, 0, -1.4, 0, -1}, 0, 1)->pMax.z);
    std::optional<Bounds3> cone =
        SlabQuadric::PieceBounds({1, -0.49, 1, 0, 0, 0, 0, -1.4, 0, -1}, 0, 1);
    EXPECT_NEAR(cone->pMax.x, 1.7, 1e-8);  // r(y) = 1 + 0.7 y
    // A sphere x² + y² + z² < 1 cut to 0 < y < 1 is widest at y = 0 ...
    EXPECT_NEAR(SlabQuadric::PieceBounds({1, 1, 1, 0, 0, 0, 0, 0, 0, -1}, 0, 1)->pMax.x, 1, 1e-8);
    // ... and to -0.5 < y < 0.5 at its vertex y = 0, not at an end.
    EXPECT_NEAR(SlabQuadric::PieceBounds({1, 1, 1, 0, 0, 0, 0, 0, 0, -1}, -0.5, 0.5)->pMax.x, 1,
                1e-8);
    EXPECT_TRUE(SlabQuadric::PieceBounds({1, 1, 1, 0, 0, 0, 0, 0, 0, 1}, 0, 1)->IsEmpty());
    // Cross terms or an off-axis centre: not this shape.
    EXPECT_FALSE(SlabQuadric::PieceBounds({1, 0, 1, 0.5, 0, 0, 0, 0, 0, -1}, 0, 1));
    EXPECT_FALSE(SlabQuadric::PieceBounds({1, 0, 1, 0, 0, 0, 1, 0, 0, -1}, 0, 1));
    EXPECT_FALSE(SlabQuadric::PieceBounds({-1, 0, 1, 0, 0, 0, 0, 0, 0, -1}, 0, 1));
}

TEST(SlabQuadric, OnlyPlainChildrenAreFused) {
    ObjectDesc desc = ImporterCone(0.5, 0.5, false, {});
    auto &csg = std::get<CsgDesc>(desc.shape);
    Material red;
    red.color = {1, 0, 0};
    csg.children[1].material = red;  // a cap of its own colour stays a CSG
    BuiltObjects storage;
    EXPECT_EQ(dynamic_cast<const SlabQuadric *>(
                  BuildObject(desc, Transform(), &kMat, "auto", storage).get()),
              nullptr);
}

}  // namespace
}  // namespace zs
