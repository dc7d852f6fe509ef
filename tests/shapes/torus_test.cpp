#include "core/shapes/torus.h"

#include <gtest/gtest.h>

#include "core/solvers/root_solver.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

using Sheets = TorusDesc::Sheets;
using test::Implicit;

const Material kMat{};

std::vector<double> AllTs(const Shape &s, const Ray &r) {
    HitList hl;
    s.AllIntersections(r, 0, kInf, hl);
    hl.Sort();
    std::vector<double> ts;
    for (const ShapeHit &h : hl) ts.push_back(h.t);
    return ts;
}

void ExpectTs(const std::vector<double> &got, const std::vector<double> &want, double tol,
              const char *what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], tol) << what << " #" << i;
}

// The implicit function of the sheets drawn, with the outward gradient.
Implicit SheetF(double R, double r, Sheets sheets, const Transform &t) {
    return [=](const Point3 &pw) {
        Point3 p = t.Inverse().ApplyPoint(pw);
        double rho = std::sqrt(p.x * p.x + p.z * p.z);
        double fo = Sqr(rho - R) + p.y * p.y - r * r, fi = Sqr(rho + R) + p.y * p.y - r * r;
        if (r <= R || sheets == Sheets::Both) return fo * fi;
        return sheets == Sheets::Outer ? fo : fi;
    };
}

TEST(Torus, RingAnalyticHits) {
    for (std::string_view name : RootSolverNames()) {
        Torus t(Transform(), &kMat, &GetRootSolver(name), 2, 0.5);
        ExpectTs(AllTs(t, {{-5, 0, 0}, {1, 0, 0}}), {2.5, 3.5, 6.5, 7.5}, 1e-9,
                 std::string(name).c_str());
        // Through the hole along y: no hit.
        EXPECT_FALSE(t.Intersect({{0, -5, 0}, {0, 1, 0}}, 0, kInf).has_value()) << name;
        // Down onto the tube's top: y = 0.5 at ρ = 2.
        auto h = t.Intersect({{0, 5, 2}, {0, -1, 0}}, 0, kInf);
        ASSERT_TRUE(h) << name;
        EXPECT_NEAR(h->t, 4.5, 1e-9) << name;
    }
}

TEST(Torus, TangentRayInventsNothing) {
    // y = r grazes the top of the tube at x = ±R: a double root. Each solver may report the touch,
    // but nothing elsewhere, and no NaN.
    for (std::string_view name : RootSolverNames()) {
        Torus t(Transform(), &kMat, &GetRootSolver(name), 2, 0.5);
        HitList hl;
        t.AllIntersections({{-5, 0.5, 0}, {1, 0, 0}}, 0, kInf, hl);
        for (const ShapeHit &h : hl) {
            bool nearTouch = std::abs(h.t - 3) < 1e-3 || std::abs(h.t - 7) < 1e-3;
            EXPECT_TRUE(nearTouch) << name << " invented t = " << h.t;
        }
        // Just above: a clean miss.
        EXPECT_FALSE(t.Intersect({{-5, 0.5 + 1e-6, 0}, {1, 0, 0}}, 0, kInf).has_value()) << name;
        // Just below: four crossings close in pairs.
        HitList below;
        t.AllIntersections({{-5, 0.5 - 1e-6, 0}, {1, 0, 0}}, 0, kInf, below);
        EXPECT_EQ(below.Size(), 4) << name;
    }
}

TEST(Torus, HornAnalyticHits) {
    // R = r = 1: the tube touches itself at the centre.
    Torus t(Transform(), &kMat, &GetRootSolver("auto"), 1, 1);
    std::vector<double> ts = AllTs(t, {{-5, 0, 0.5}, {1, 0, 0}});
    // At z = 0.5: (ρ−1)² = 1 → ρ = 2 (ρ = 0 impossible at z = 0.5): x = ±√(4 − 0.25).
    double x = std::sqrt(3.75);
    ExpectTs(ts, {5 - x, 5 + x}, 1e-8, "horn z=0.5");
    EXPECT_TRUE(t.Inside({1, 0, 0}));
    EXPECT_FALSE(t.Inside({0, 1.5, 0}));
}

TEST(Torus, SpindleSheets) {
    // R = 0.5, r = 1: outer sheet at ρ = 1.5, lemon at ρ = 0.5 on the x axis.
    const RootSolver *s = &GetRootSolver("auto");
    Ray r{{-5, 0, 0}, {1, 0, 0}};
    Torus outer(Transform(), &kMat, s, 0.5, 1, Sheets::Outer);
    Torus inner(Transform(), &kMat, s, 0.5, 1, Sheets::Inner);
    Torus both(Transform(), &kMat, s, 0.5, 1, Sheets::Both);
    ExpectTs(AllTs(outer, r), {3.5, 6.5}, 1e-8, "outer");
    ExpectTs(AllTs(inner, r), {4.5, 5.5}, 1e-8, "inner");
    ExpectTs(AllTs(both, r), {3.5, 4.5, 5.5, 6.5}, 1e-8, "both");
    // The centre is inside the lemon: inside Outer and Inner, outside Both (apple minus lemon).
    EXPECT_TRUE(outer.Inside({0, 0, 0}));
    EXPECT_TRUE(inner.Inside({0, 0, 0}));
    EXPECT_FALSE(both.Inside({0, 0, 0}));
    EXPECT_TRUE(both.Inside({1, 0, 0}));
    EXPECT_FALSE(inner.Inside({1, 0, 0}));
    // Normals at the lemon's crossing x = -0.5: Inner points out of the lemon (-x); Both points
    // into the lemon (+x), which is the outside of the apple-minus-lemon solid.
    EXPECT_NEAR(inner.Surface(r, 4.5).n.x, -1, 1e-9);
    EXPECT_NEAR(both.Surface(r, 4.5).n.x, 1, 1e-9);
    EXPECT_NEAR(outer.Surface(r, 3.5).n.x, -1, 1e-9);
    // Bounds: the lemon's are the smaller.
    EXPECT_NEAR(inner.Bounds().pMax.x, 0.5, 1e-12);
    EXPECT_NEAR(inner.Bounds().pMax.y, std::sqrt(0.75), 1e-12);
}

struct TorusCase {
    const char *name;
    double R, r;
    Sheets sheets;
};

void PrintTo(const TorusCase &c, std::ostream *os) { *os << c.name; }

class TorusProperties : public ::testing::TestWithParam<TorusCase> {};

TEST_P(TorusProperties, RandomRaysFarCameraAndInside) {
    const TorusCase c = GetParam();
    const unsigned seed = 2000 + unsigned(c.R * 100 + c.r * 10) + unsigned(c.sheets);
    Transform t = Transform::Translate({0.3, 0.1, -0.2}) * Transform::RotateXYZ({25, 10, 40});
    Torus tor(t, &kMat, &GetRootSolver("auto"), c.R, c.r, c.sheets);
    Implicit f = SheetF(c.R, c.r, c.sheets, t);
    Bounds3 b = tor.Bounds();
    test::HitCheckStats st = test::ShootRandom(tor, f, b, 8, 3000, seed, 1e-8, 1e-5);
    EXPECT_GE(st.hits, 300) << c.name << " seed " << seed;
    // Normals are checked away from the cusps, where the FD gradient is itself unreliable.
    EXPECT_LE(st.badSurface, st.hits / 1000) << c.name << " seed " << seed;
    EXPECT_LE(st.badNormal, st.hits / 200) << c.name << " seed " << seed;
    EXPECT_EQ(st.rehits, 0) << c.name << " seed " << seed;
    // Restarted rays from hits seen by a far camera.
    test::HitCheckStats farSt = test::ShootRandom(tor, f, b, 1000, 2000, seed + 1, 1e-6, 1e-3);
    EXPECT_EQ(farSt.rehits, 0) << c.name << " seed " << seed + 1;
    EXPECT_GE(farSt.hits, 200) << c.name;
    int mism;
    double err = test::FarNearMaxError(tor, b, 8, 3000, seed, &mism);
    std::printf("[ torus %s ] far/near max distance %.3g, hit/miss mismatches %d\n", c.name, err,
                mism);
    EXPECT_LT(err, 1e-9) << c.name << " seed " << seed;
    EXPECT_LE(mism, 3) << c.name << " seed " << seed;
    int tested;
    int bad = test::InsideParityMismatches(tor, b, 3000, seed, &tested);
    EXPECT_GT(tested, 2500) << c.name;
    EXPECT_LE(bad, 3) << c.name << " seed " << seed;
}

INSTANTIATE_TEST_SUITE_P(Shapes, TorusProperties,
                         ::testing::Values(TorusCase{"ring", 1, 0.3, Sheets::Outer},
                                           TorusCase{"horn", 1, 1, Sheets::Outer},
                                           TorusCase{"spindle_outer", 0.5, 1, Sheets::Outer},
                                           TorusCase{"spindle_inner", 0.5, 1, Sheets::Inner},
                                           TorusCase{"spindle_both", 0.5, 1, Sheets::Both}),
                         [](const auto &info) { return std::string(info.param.name); });

}  // namespace
}  // namespace zs

namespace zs {
namespace {

// Every registered solver behind the same torus: the shape's conditioning must make each of them
// agree with the near-camera answer and leave no re-hits.
TEST(Torus, EverySolverOnRingAndSpindle) {
    const unsigned seed = 2200;
    for (std::string_view name : RootSolverNames()) {
        for (auto [R, r, sh] :
             {std::tuple{1.0, 0.3, Sheets::Outer}, std::tuple{0.5, 1.0, Sheets::Both}}) {
            Transform t = Transform::RotateXYZ({25, 10, 40});
            Torus tor(t, &kMat, &GetRootSolver(name), R, r, sh);
            Implicit f = SheetF(R, r, sh, t);
            Bounds3 b = tor.Bounds();
            test::HitCheckStats st = test::ShootRandom(tor, f, b, 8, 2000, seed, 1e-8, 1e-5);
            int mism;
            double err = test::FarNearMaxError(tor, b, 8, 2000, seed, &mism);
            int tested;
            int bad = test::InsideParityMismatches(tor, b, 2000, seed, &tested);
            std::printf(
                "[ torus R=%g r=%g solver %s ] hits %d off-surface %d normals %d rehits %d "
                "far/near %.3g (mismatch %d) parity bad %d/%d\n",
                R, r, std::string(name).c_str(), st.hits, st.badSurface, st.badNormal, st.rehits,
                err, mism, bad, tested);
            EXPECT_EQ(st.rehits, 0) << name << " seed " << seed;
            EXPECT_LE(st.badSurface, st.hits / 500) << name << " seed " << seed;
            EXPECT_LT(err, 1e-8) << name << " seed " << seed;
            EXPECT_LE(mism, 4) << name << " seed " << seed;
            EXPECT_LE(bad, 4) << name << " seed " << seed;
        }
    }
}

}  // namespace
}  // namespace zs
