#include <gtest/gtest.h>

#include "core/shapes/box.h"
#include "core/shapes/csg.h"
#include "core/shapes/plane.h"
#include "core/shapes/quadric.h"
#include "core/shapes/sphere.h"
#include "core/solvers/root_solver.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

using test::Implicit;

const Material kMat{};
const RootSolver *Auto() { return &GetRootSolver("auto"); }

double QuadricF(const std::array<double, 10> &c, const Point3 &p) {
    return c[0] * p.x * p.x + c[1] * p.y * p.y + c[2] * p.z * p.z + c[3] * p.x * p.y +
           c[4] * p.x * p.z + c[5] * p.y * p.z + c[6] * p.x + c[7] * p.y + c[8] * p.z + c[9];
}

void ExpectClean(const test::HitCheckStats &st, int minHits, unsigned seed) {
    EXPECT_GE(st.hits, minHits) << "seed " << seed;
    EXPECT_EQ(st.badSurface, 0) << "seed " << seed;
    EXPECT_EQ(st.badNormal, 0) << "seed " << seed;
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
}

TEST(Sphere, AnalyticHits) {
    Sphere s(Transform::Translate({1, 2, 3}), &kMat, Auto(), {0, 0, 0}, 2);
    Ray r{{1, 2, -10}, {0, 0, 2}};  // unnormalised: t in units of |d|
    auto h = s.Intersect(r, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 5.5, 1e-14);
    HitList all;
    s.AllIntersections(r, 0, kInf, all);
    all.Sort();
    ASSERT_EQ(all.Size(), 2);
    EXPECT_NEAR(all[1].t, 7.5, 1e-14);
    SurfaceInteraction si = s.Surface(r, h->t);
    EXPECT_NEAR(si.n.z, -1, 1e-14);
    EXPECT_EQ(si.material, &kMat);
    EXPECT_FALSE(s.Intersect(r, 0, 5).has_value());
    EXPECT_TRUE(s.Inside({1, 2, 3}));
    EXPECT_FALSE(s.Inside({1, 2, 5.5}));
    EXPECT_FALSE(s.Intersect({{1, 5, -10}, {0, 0, 1}}, 0, kInf).has_value());
}

TEST(Sphere, RandomRaysAndFarCamera) {
    const unsigned seed = 101;
    Transform t = Transform::Translate({0.3, -0.2, 0.1}) * Transform::Scale({1, 2, 0.5});
    Sphere s(t, &kMat, Auto(), {0.1, 0, 0}, 1.2);
    Implicit f = [&](const Point3 &p) {
        Point3 q = t.Inverse().ApplyPoint(p);
        return LengthSquared(q - Point3(0.1, 0, 0)) - 1.44;
    };
    Bounds3 b = s.Bounds();
    ExpectClean(test::ShootRandom(s, f, b, 6, 2000, seed, 1e-9, 1e-6), 1000, seed);
    ExpectClean(test::ShootRandom(s, f, b, 1000, 2000, seed + 1, 1e-9, 1e-6), 1000, seed + 1);
    int mism;
    double err = test::FarNearMaxError(s, b, 6, 2000, seed, &mism);
    EXPECT_LT(err, 1e-9) << "seed " << seed;
    EXPECT_LE(mism, 2) << "seed " << seed;
    int tested;
    EXPECT_EQ(test::InsideParityMismatches(s, b, 2000, seed, &tested), 0) << "seed " << seed;
}

// uv_mapping's coordinates, POV-Ray's UVCoord: set only where the material maps a pigment by
// them; the sphere's longitude and latitude, the box's cube cross, the plane's x and y.
TEST(TextureCoordinates, PovRayMapsOfSphereBoxAndTheDefault) {
    Material uv;
    auto pig = std::make_shared<PigmentDesc>();
    pig->uvMapping = true;
    uv.pigment = pig;
    const Transform shift = Transform::Translate({0, 0, 10});
    Sphere sphere(shift, &uv, Auto(), {1, 0, 0}, 2);
    auto at = [&](const Shape &s, const Point3 &from, const Vec3 &d) {
        const Ray r{from, d};
        const std::optional<ShapeHit> h = s.Intersect(r, 0, kInf);
        EXPECT_TRUE(h);
        return h ? s.Surface(r, h->t) : SurfaceInteraction{};
    };
    // The sphere's +x point (object space (3, 0, 0)): u 0, v 1/2; its +z point: u 1/4; top: v 1.
    SurfaceInteraction si = at(sphere, {10, 0, 10}, {-1, 0, 0});
    ASSERT_TRUE(si.hasUv);
    EXPECT_NEAR(si.u, 0, 1e-12);
    EXPECT_NEAR(si.v, 0.5, 1e-12);
    si = at(sphere, {1, 0, 20}, {0, 0, -1});
    EXPECT_NEAR(si.u, 0.25, 1e-12);
    si = at(sphere, {1, 0, 0}, {0, 0, 1});  // -z: u 3/4
    EXPECT_NEAR(si.u, 0.75, 1e-12);
    si = at(sphere, {1.5, 10, 10}, {0, -1, 0});
    EXPECT_NEAR(si.v, 0.5 + std::asin(std::sqrt(4 - 0.25) / 2) / kPi, 1e-12);
    // The box's -z face at its centre: (1/4 + 1/8, 1/3 + 1/6); its +x face: u = 3/4 − z/4.
    Box box(Transform(), &uv, Auto(), {0, 0, 0}, {2, 2, 2});
    si = at(box, {1, 1, -5}, {0, 0, 1});
    EXPECT_NEAR(si.u, 1 - 0.5 / 4, 1e-12);
    EXPECT_NEAR(si.v, 1.0 / 3 + 0.5 / 3, 1e-12);
    si = at(box, {5, 1, 0.5}, {-1, 0, 0});
    EXPECT_NEAR(si.u, 0.75 - 0.25 / 4, 1e-12);
    // A plane: the hit's x and y in render space.
    Plane plane(Transform::Translate({0, 3, 0}), &uv, Auto(), {0, 1, 0}, 0);
    si = at(plane, {2, 5, 7}, {0, -1, 0});
    EXPECT_NEAR(si.u, 2, 1e-12);
    EXPECT_NEAR(si.v, 3, 1e-12);
    // Without a uv pigment, none are computed.
    Sphere plain(shift, &kMat, Auto(), {1, 0, 0}, 2);
    EXPECT_FALSE(at(plain, {10, 0, 10}, {-1, 0, 0}).hasUv);
}

TEST(Plane, HitsInsideAndInfiniteBounds) {
    Plane pl(Transform(), &kMat, Auto(), {0, 2, 0}, 2);  // y = 1
    auto h = pl.Intersect({{0, 5, 0}, {0, -1, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_DOUBLE_EQ(h->t, 4);
    EXPECT_FALSE(pl.Intersect({{0, 5, 0}, {1, 0, 0}}, 0, kInf).has_value());
    EXPECT_TRUE(pl.Inside({0, 0, 0}));
    EXPECT_FALSE(pl.Inside({0, 2, 0}));
    EXPECT_FALSE(pl.Bounds().IsFinite());
    const unsigned seed = 102;
    Transform t = Transform::RotateXYZ({20, 30, 40});
    Plane tilted(t, &kMat, Auto(), {0, 1, 0}, 0.5);
    Implicit f = [&](const Point3 &p) { return t.Inverse().ApplyPoint(p).y - 0.5; };
    Bounds3 b({-2, -2, -2}, {2, 2, 2});
    ExpectClean(test::ShootRandom(tilted, f, b, 6, 1000, seed, 1e-12, 1e-9), 400, seed);
    int mism;
    // Grazing rays amplify the ulp of a coordinate of 1000 (1.1e-13) by 1/cos.
    EXPECT_LT(test::FarNearMaxError(tilted, b, 6, 1000, seed, &mism), 1e-8) << "seed " << seed;
    int tested;
    EXPECT_EQ(test::InsideParityMismatches(tilted, b, 1000, seed, &tested), 0);
}

TEST(Box, AnalyticHitsAndNormals) {
    Box bx(Transform(), &kMat, Auto(), {1, 1, 1}, {-1, -2, -3});
    Ray r{{-5, 0.5, 0.5}, {1, 0, 0}};
    HitList all;
    bx.AllIntersections(r, 0, kInf, all);
    all.Sort();
    ASSERT_EQ(all.Size(), 2);
    EXPECT_DOUBLE_EQ(all[0].t, 4);
    EXPECT_DOUBLE_EQ(all[1].t, 6);
    EXPECT_NEAR(bx.Surface(r, 4).n.x, -1, 0);
    EXPECT_NEAR(bx.Surface(r, 6).n.x, 1, 0);
    auto h = bx.Intersect({{0, 0, 0}, {0, 0, -1}}, 0, kInf);  // from inside
    ASSERT_TRUE(h);
    EXPECT_DOUBLE_EQ(h->t, 3);
    EXPECT_TRUE(bx.Inside({0, -1.5, -2.5}));
    EXPECT_FALSE(bx.Inside({0, -2.5, 0}));
}

TEST(Box, RandomRaysAndFarCamera) {
    const unsigned seed = 103;
    Transform t = Transform::RotateXYZ({10, 50, -30}) * Transform::Translate({0.2, 0, 0});
    Box bx(t, &kMat, Auto(), {-1, -0.5, -0.7}, {1, 0.5, 0.7});
    test::HitCheckStats st;
    std::mt19937 rng(seed);
    Bounds3 b = bx.Bounds();
    for (int i = 0; i < 2000; ++i) {
        Point3 o = b.Centroid() + test::RandomUnit(rng) * 6.0;
        Ray r{o, Normalize(test::RandomIn(rng, b) - o)};
        if (auto h = bx.Intersect(r, 0, kInf)) {
            // The box's F is not smooth: check only the re-hit property via a constant gradient.
            SurfaceInteraction si = bx.Surface(r, h->t);
            Implicit f = [&](const Point3 &p) { return Dot(p - si.p, si.n); };
            test::CheckHit(bx, r, *h, f, 1e-12, 1e-12, st);
            Point3 q = t.Inverse().ApplyPoint(si.p);
            double faceDist =
                std::min({std::abs(std::abs(q.x - 0.0) - 1), std::abs(std::abs(q.y) - 0.5),
                          std::abs(std::abs(q.z) - 0.7)});
            EXPECT_LT(faceDist, 1e-12) << "seed " << seed;
        }
    }
    ExpectClean(st, 500, seed);
    int mism;
    EXPECT_LT(test::FarNearMaxError(bx, b, 6, 2000, seed, &mism), 1e-10) << "seed " << seed;
    int tested;
    EXPECT_EQ(test::InsideParityMismatches(bx, b, 2000, seed, &tested), 0) << "seed " << seed;
}

TEST(Quadric, EllipsoidBoundsAndHits) {
    // x²/4 + y² + z²/9 - 1 shifted to centre (1, 0, 0): (x-1)²/4 = x²/4 - x/2 + 1/4.
    std::array<double, 10> c{0.25, 1, 1.0 / 9, 0, 0, 0, -0.5, 0, 0, 0.25 - 1};
    Quadric q(Transform(), &kMat, Auto(), c);
    Bounds3 b = q.Bounds();
    ASSERT_TRUE(b.IsFinite());
    EXPECT_NEAR(b.pMin.x, -1, 1e-8);
    EXPECT_NEAR(b.pMax.x, 3, 1e-8);
    EXPECT_NEAR(b.pMax.y, 1, 1e-8);
    EXPECT_NEAR(b.pMax.z, 3, 1e-8);
    auto h = q.Intersect({{-10, 0, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 9, 1e-12);
    const unsigned seed = 104;
    Implicit f = [&](const Point3 &p) { return QuadricF(c, p); };
    ExpectClean(test::ShootRandom(q, f, b, 8, 2000, seed, 1e-9, 1e-6), 1000, seed);
    int mism;
    EXPECT_LT(test::FarNearMaxError(q, b, 8, 2000, seed, &mism), 1e-9) << "seed " << seed;
    EXPECT_LE(mism, 2);
}

TEST(Quadric, CylinderAlongAxisAndInfiniteBounds) {
    // x² + z² - 1: an infinite cylinder around y. Rays parallel to the axis have a = 0.
    std::array<double, 10> c{1, 0, 1, 0, 0, 0, 0, 0, 0, -1};
    Quadric cyl(Transform(), &kMat, Auto(), c);
    EXPECT_FALSE(cyl.Bounds().IsFinite());
    EXPECT_FALSE(
        cyl.Intersect({{0.5, -10, 0}, {0, 1, 0}}, 0, kInf).has_value());  // inside, parallel
    EXPECT_FALSE(cyl.Intersect({{2, -10, 0}, {0, 1, 0}}, 0, kInf).has_value());
    // Nearly parallel: one crossing, at the far reach, through the side.
    Ray r{{0.5, -10, 0}, Normalize(Vec3{1e-3, 1, 0})};
    auto h = cyl.Intersect(r, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(r(h->t).x, 1, 1e-9);
    auto h2 = cyl.Intersect({{-5, 3, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(h2);
    EXPECT_NEAR(h2->t, 4, 1e-12);
    // A paraboloid y = x² + z² along its axis: a = 0 exactly, one crossing.
    std::array<double, 10> pc{1, 0, 1, 0, 0, 0, 0, -1, 0, 0};
    Quadric par(Transform(), &kMat, Auto(), pc);
    auto hp = par.Intersect({{0.5, -10, 0.5}, {0, 1, 0}}, 0, kInf);
    ASSERT_TRUE(hp);
    EXPECT_NEAR(hp->t, 10.5, 1e-12);
    const unsigned seed = 105;
    Transform t = Transform::RotateXYZ({30, 0, 20});
    Quadric tc(t, &kMat, Auto(), c);
    Implicit f = [&](const Point3 &p) { return QuadricF(c, t.Inverse().ApplyPoint(p)); };
    Bounds3 b({-2, -2, -2}, {2, 2, 2});
    ExpectClean(test::ShootRandom(tc, f, b, 6, 2000, seed, 1e-9, 1e-6), 500, seed);
    int tested;
    EXPECT_EQ(test::InsideParityMismatches(tc, b, 2000, seed, &tested), 0) << "seed " << seed;
    int mism;
    EXPECT_LT(test::FarNearMaxError(tc, b, 6, 2000, seed, &mism), 1e-8) << "seed " << seed;
    EXPECT_LE(mism, 2);
}

TEST(Quadric, ConeAndHyperboloidUnderIntersection) {
    const unsigned seed = 107;
    // Double cone x² + y² − z² (apex at the origin: zero gradient there) and a one-sheet
    // hyperboloid x² + y² − z² − 0.25, each cut by a box.
    const std::array<double, 10> forms[] = {{1, 1, -1, 0, 0, 0, 0, 0, 0, 0},
                                            {1, 1, -1, 0, 0, 0, 0, 0, 0, -0.25}};
    for (const auto &c : forms) {
        Transform t = Transform::RotateXYZ({15, 25, 0});
        std::vector<std::unique_ptr<Shape>> kids;
        kids.push_back(std::make_unique<Quadric>(t, &kMat, Auto(), c));
        kids.push_back(
            std::make_unique<Box>(Transform(), &kMat, Auto(), Point3{-1, -1, -1}, Point3{1, 1, 1}));
        Csg cut(Csg::Op::Intersection, std::move(kids));
        EXPECT_TRUE(cut.Bounds().IsFinite());
        Bounds3 target({-1.2, -1.2, -1.2}, {1.2, 1.2, 1.2});
        int tested;
        EXPECT_EQ(test::InsideParityMismatches(cut, target, 2000, seed, &tested), 0)
            << "J " << c[9] << " seed " << seed;
        EXPECT_GT(tested, 1900);
    }
    // Along the cone's axis the ray meets only the apex (a double root, a = 0 and b = 0 there).
    Quadric cone(Transform(), &kMat, Auto(), forms[0]);
    auto h = cone.Intersect({{0.5, 0, -5}, {0, 0, 1}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 4.5, 1e-12);  // |z| = |x| = 0.5
}

// Restarted rays from hits seen 1000 units away: the origin's rounding must be in pError.
TEST(Primitives, FarCameraRehits) {
    const unsigned seed = 106;
    std::array<double, 10> cyl{1, 0, 1, 0, 0, 0, 0, 0, 0, -1};
    Transform t = Transform::RotateXYZ({30, 20, 10});
    Box bx(t, &kMat, Auto(), {-1, -0.5, -0.7}, {1, 0.5, 0.7});
    Plane pl(t, &kMat, Auto(), {0, 1, 0}, 0.2);
    Quadric qc(t, &kMat, Auto(), cyl);
    const Shape *shapes[] = {&bx, &pl, &qc};
    const char *names[] = {"box", "plane", "cylinder"};
    Bounds3 target({-1, -1, -1}, {1, 1, 1});
    for (int k = 0; k < 3; ++k) {
        std::mt19937 rng(seed);
        test::HitCheckStats st;
        for (int i = 0; i < 2000; ++i) {
            Point3 o = test::RandomUnit(rng) * 1000.0;
            Ray r{o, Normalize(test::RandomIn(rng, target) - o)};
            auto h = shapes[k]->Intersect(r, 0, kInf);
            if (!h) continue;
            SurfaceInteraction si = h->leaf->Surface(r, h->t);
            test::CheckHit(
                *shapes[k], r, *h, [si](const Point3 &q) { return Dot(q - si.p, si.n); }, 1, 1, st);
        }
        EXPECT_GE(st.hits, 500) << names[k];
        EXPECT_EQ(st.rehits, 0) << names[k] << " seed " << seed;
    }
}

}  // namespace
}  // namespace zs
