// The cut quadric leaf (SlabQuadric, what a QuadricDesc with a slab builds into: POV-Ray's
// cylinder and cone) against the CSG of the same solid: the same crossings, first hits, inside
// tests and normals on random rays.
#include "core/shapes/slab_quadric.h"

#include <gtest/gtest.h>

#include <random>

#include "core/build/build.h"
#include "core/shapes/csg.h"
#include "core/shapes/plane.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

const Material kMat{};

// What the POV-Ray importer reads cylinder/cone { base, cap, r1, r2 } into: the quadric around y
// cut to 0 < y < 1, here in the frame `frame`.
ObjectDesc ImporterCone(double r1, double r2, bool open, const std::vector<TransformOp> &frame) {
    double k = r2 - r1;
    ObjectDesc out;
    out.shape = QuadricDesc{
        {1, -k * k, 1, 0, 0, 0, 0, -2 * r1 * k, 0, -r1 * r1}, "cone", QuadricSlab{0, 1, open}};
    out.transform.ops = frame;
    return out;
}

// The same solid built as a CSG of a quadric and two planes.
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

TEST(SlabQuadric, SameSolidAsTheCsg) {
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
        ASSERT_NE(dynamic_cast<const SlabQuadric *>(fused.get()), nullptr) << "not one leaf";
        EXPECT_TRUE(fused->Bounds().IsFinite());
        const Transform t = desc.transform.Compose();
        std::unique_ptr<Shape> general = GeneralCone(c.r1, c.r2, c.open, t);
        ExpectSameSolid(*fused, *general, t.ApplyPoint(Point3(0, 0.5, 0)), rng);
    }
}

TEST(SlabQuadric, AnyQuadricAnySlab) {
    // A saddle with cross terms, x² - z² + 0.4 xy - y, cut to -0.5 < y < 0.8: its cross-sections
    // are not ellipses, so the leaf is bounded by the slab alone and still the same solid.
    const std::array<double, 10> c{1, 0, -1, 0.4, 0, 0, 0, -1, 0, 0};
    for (bool open : {false, true}) {
        ObjectDesc desc;
        desc.shape = QuadricDesc{c, "quadric", QuadricSlab{-0.5, 0.8, open}};
        desc.transform.ops.resize(1);
        desc.transform.ops[0].kind = TransformOp::Kind::Rotate;
        desc.transform.ops[0].v = {10, -70, 30};
        BuiltObjects storage;
        std::unique_ptr<Shape> fused = BuildObject(desc, Transform(), &kMat, "auto", storage);
        ASSERT_NE(dynamic_cast<const SlabQuadric *>(fused.get()), nullptr);
        EXPECT_FALSE(fused->Bounds().IsFinite());
        const Transform t = desc.transform.Compose();
        std::vector<std::unique_ptr<Shape>> planes;
        planes.push_back(std::make_unique<Plane>(t, &kMat, nullptr, Vec3(0, 1, 0), 0.8));
        planes.push_back(std::make_unique<Plane>(t, &kMat, nullptr, Vec3(0, -1, 0), 0.5));
        auto quadric = std::make_unique<Quadric>(t, &kMat, nullptr, c);
        std::unique_ptr<Shape> general;
        if (open) {
            general = std::make_unique<Clipped>(
                std::move(quadric),
                std::make_unique<Csg>(Csg::Op::Intersection, std::move(planes)));
        } else {
            std::vector<std::unique_ptr<Shape>> all;
            all.push_back(std::move(quadric));
            for (auto &p : planes) all.push_back(std::move(p));
            general = std::make_unique<Csg>(Csg::Op::Intersection, std::move(all));
        }
        std::mt19937 rng(5);
        ExpectSameSolid(*fused, *general, t.ApplyPoint(Point3(0.5, 0.2, 0)), rng);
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

}  // namespace
}  // namespace zs
