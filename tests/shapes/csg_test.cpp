#include "core/shapes/csg.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/shapes/box.h"
#include "core/shapes/plane.h"
#include "core/shapes/sphere.h"
#include "core/shapes/torus.h"
#include "core/solvers/root_solver.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

const Material kMat{};

std::unique_ptr<Shape> Ball(Point3 c, double r) {
    return std::make_unique<Sphere>(Transform(), &kMat, nullptr, c, r);
}

std::vector<double> AllTs(const Shape &s, const Ray &r) {
    HitList hl;
    s.AllIntersections(r, 0, kInf, hl);
    hl.Sort();
    std::vector<double> ts;
    for (const ShapeHit &h : hl) ts.push_back(h.t);
    return ts;
}

std::unique_ptr<Csg> Pair(Csg::Op op) {
    std::vector<std::unique_ptr<Shape>> k;
    k.push_back(Ball({-0.5, 0, 0}, 1));
    k.push_back(Ball({0.5, 0, 0}, 1));
    return std::make_unique<Csg>(op, std::move(k));
}

void ExpectTs(const std::vector<double> &got, const std::vector<double> &want, const char *what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << what << i;
}

TEST(Csg, TwoSpheresEveryOp) {
    // Crossings along x: sphere A (centre -0.5) at -1.5, 0.5; sphere B (centre 0.5) at -0.5, 1.5.
    Ray r{{-5, 0, 0}, {1, 0, 0}};
    ExpectTs(AllTs(*Pair(Csg::Op::Union), r), {3.5, 4.5, 5.5, 6.5}, "union");
    ExpectTs(AllTs(*Pair(Csg::Op::Intersection), r), {4.5, 5.5}, "intersection");
    ExpectTs(AllTs(*Pair(Csg::Op::Difference), r), {3.5, 4.5}, "difference");
    ExpectTs(AllTs(*Pair(Csg::Op::Merge), r), {3.5, 6.5}, "merge");
    EXPECT_NEAR(Pair(Csg::Op::Intersection)->Intersect(r, 0, kInf)->t, 4.5, 1e-12);
    EXPECT_NEAR(Pair(Csg::Op::Difference)->Intersect(r, 4, kInf)->t, 4.5, 1e-12);
    EXPECT_FALSE(Pair(Csg::Op::Merge)->Intersect(r, 4, 6).has_value());
    Point3 mid(0, 0, 0), onlyA(-1.2, 0, 0), none(3, 0, 0);
    EXPECT_TRUE(Pair(Csg::Op::Union)->Inside(mid));
    EXPECT_TRUE(Pair(Csg::Op::Merge)->Inside(onlyA));
    EXPECT_TRUE(Pair(Csg::Op::Intersection)->Inside(mid));
    EXPECT_FALSE(Pair(Csg::Op::Intersection)->Inside(onlyA));
    EXPECT_TRUE(Pair(Csg::Op::Difference)->Inside(onlyA));
    EXPECT_FALSE(Pair(Csg::Op::Difference)->Inside(mid));
    EXPECT_FALSE(Pair(Csg::Op::Union)->Inside(none));
    // Bounds: the lens is the overlap of the two boxes.
    Bounds3 lens = Pair(Csg::Op::Intersection)->Bounds();
    EXPECT_NEAR(lens.pMin.x, -0.5, 1e-12);
    EXPECT_NEAR(lens.pMax.x, 0.5, 1e-12);
}

TEST(Csg, InvertedSwapsInside) {
    Inverted inv(Ball({0, 0, 0}, 1));
    EXPECT_FALSE(inv.Inside({0, 0, 0}));
    EXPECT_TRUE(inv.Inside({2, 0, 0}));
    EXPECT_FALSE(inv.Bounds().IsFinite());
    // box ∩ inverse(ball) = box minus ball.
    std::vector<std::unique_ptr<Shape>> k;
    k.push_back(
        std::make_unique<Box>(Transform(), &kMat, nullptr, Point3{-2, -2, -2}, Point3{2, 2, 2}));
    k.push_back(std::make_unique<Inverted>(Ball({0, 0, 0}, 1)));
    Csg holed(Csg::Op::Intersection, std::move(k));
    ExpectTs(AllTs(holed, {{-5, 0, 0}, {1, 0, 0}}), {3, 4, 6, 7}, "box minus ball");
    EXPECT_TRUE(holed.Inside({1.5, 0, 0}));
    EXPECT_FALSE(holed.Inside({0.5, 0, 0}));
}

// A ray through the corner of a box cut out of a sphere touches the difference's surface there
// without crossing it: the box's entry and exit are one t, both kept (the corner lies inside the
// sphere), and Inside() is the same on both sides. An even count at one t is how a touch shows in
// AllIntersections; fuzz_shapes excuses exactly that (regressions/fuzz_shapes/box-corner-touch-*).
TEST(Csg, ARayThroughACutOutCornerTouchesWithoutCrossing) {
    std::vector<std::unique_ptr<Shape>> k;
    k.push_back(Ball({0, 0, 0}, 1.5));
    k.push_back(
        std::make_unique<Box>(Transform(), &kMat, nullptr, Point3(0, 0, 0), Point3(1.5, 1.5, 1.5)));
    Csg diff(Csg::Op::Difference, std::move(k));
    const Ray r{{-1, -1, 1}, {1, 1, -1}};  // meets the box at its corner (0, 0, 0) only
    const std::vector<double> ts = AllTs(diff, r);
    EXPECT_EQ(std::count(ts.begin(), ts.end(), 1.0), 2) << ts.size();
    EXPECT_EQ(diff.Inside(r(1 - 1e-6)), diff.Inside(r(1 + 1e-6)));
    EXPECT_TRUE(diff.Inside(r(1 - 1e-6)));
}

TEST(Csg, InfiniteChildrenUnderIntersectionAndClipping) {
    // A hemisphere: ball ∩ {y < 0}.
    std::vector<std::unique_ptr<Shape>> k;
    k.push_back(Ball({0, 0, 0}, 1));
    k.push_back(std::make_unique<Plane>(Transform(), &kMat, nullptr, Vec3{0, 1, 0}, 0));
    Csg hemi(Csg::Op::Intersection, std::move(k));
    EXPECT_TRUE(hemi.Bounds().IsFinite());
    ExpectTs(AllTs(hemi, {{0, 5, 0}, {0, -1, 0}}), {5, 6}, "hemisphere");
    // Clipping cuts it open: only the sphere's lower crossing remains.
    Clipped cut(Ball({0, 0, 0}, 1),
                std::make_unique<Plane>(Transform(), &kMat, nullptr, Vec3{0, 1, 0}, 0));
    ExpectTs(AllTs(cut, {{0, 5, 0}, {0, -1, 0}}), {6}, "clipped");
    EXPECT_NEAR(cut.Intersect({{0, 5, 0}, {0, -1, 0}}, 0, kInf)->t, 6, 1e-12);
    EXPECT_TRUE(cut.Inside({0, -0.5, 0}));
    EXPECT_FALSE(cut.Inside({0, 0.5, 0}));
    EXPECT_TRUE(cut.Bounds().IsFinite());
}

// Records the intervals it is asked about.
class Recorder : public Shape {
  public:
    explicit Recorder(std::unique_ptr<Shape> s) : s_(std::move(s)) {}
    Bounds3 Bounds() const override { return s_->Bounds(); }
    std::optional<ShapeHit> Intersect(const Ray &r, double tMin, double tMax) const override {
        calls.push_back({tMin, tMax});
        return s_->Intersect(r, tMin, tMax);
    }
    void AllIntersections(const Ray &r, double tMin, double tMax, HitList &out) const override {
        calls.push_back({tMin, tMax});
        s_->AllIntersections(r, tMin, tMax, out);
    }
    bool Inside(const Point3 &p) const override { return s_->Inside(p); }
    SurfaceInteraction Surface(const Ray &r, double t) const override { return s_->Surface(r, t); }
    mutable std::vector<std::pair<double, double>> calls;

  private:
    std::unique_ptr<Shape> s_;
};

TEST(Csg, BoundedPassesTightIntervals) {
    // A ring torus bounded by the union of two balls: the ray crosses two separate inside
    // intervals.
    auto rec = std::make_unique<Recorder>(
        std::make_unique<Torus>(Transform(), &kMat, &GetRootSolver("auto"), 2, 0.5));
    Recorder *recp = rec.get();
    std::vector<std::unique_ptr<Shape>> balls;
    balls.push_back(Ball({-2, 0, 0}, 1));
    balls.push_back(Ball({2, 0, 0}, 1));
    Bounded b(std::move(rec), std::make_unique<Csg>(Csg::Op::Union, std::move(balls)));
    Ray r{{-10, 0, 0}, {1, 0, 0}};
    ExpectTs(AllTs(b, r), {7.5, 8.5, 11.5, 12.5}, "bounded torus");
    ASSERT_EQ(recp->calls.size(), 2u);
    EXPECT_NEAR(recp->calls[0].first, 7, 1e-12);
    EXPECT_NEAR(recp->calls[0].second, 9, 1e-12);
    EXPECT_NEAR(recp->calls[1].first, 11, 1e-12);
    EXPECT_NEAR(recp->calls[1].second, 13, 1e-12);
    recp->calls.clear();
    auto h = b.Intersect(r, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_NEAR(h->t, 7.5, 1e-10);
    EXPECT_EQ(recp->calls.size(), 1u);  // stops at the first interval with a hit
    // Starting inside the bound.
    recp->calls.clear();
    auto h2 = b.Intersect({{-2, 0, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(h2);
    EXPECT_NEAR(h2->t, 0.5, 1e-10);
    ASSERT_FALSE(recp->calls.empty());
    EXPECT_EQ(recp->calls[0].first, 0);
    EXPECT_NEAR(recp->calls[0].second, 1, 1e-12);
}

TEST(Csg, RandomTreeInsideParityAndRehits) {
    const unsigned seed = 4001;
    // merge(ball, box) − torus, ∩ {y < 0.6}; merged with another ball. (A union keeps its internal
    // surfaces, so crossing parity holds only for merges.)
    std::vector<std::unique_ptr<Shape>> u;
    u.push_back(Ball({0, 0, 0}, 1.2));
    u.push_back(std::make_unique<Box>(Transform::RotateXYZ({10, 20, 30}), &kMat, nullptr,
                                      Point3{-0.3, -1.5, -0.3}, Point3{0.3, 1.5, 0.3}));
    std::vector<std::unique_ptr<Shape>> d;
    d.push_back(std::make_unique<Csg>(Csg::Op::Merge, std::move(u)));
    d.push_back(
        std::make_unique<Torus>(Transform::RotateX(90), &kMat, &GetRootSolver("auto"), 1.2, 0.3));
    std::vector<std::unique_ptr<Shape>> in;
    in.push_back(std::make_unique<Csg>(Csg::Op::Difference, std::move(d)));
    in.push_back(std::make_unique<Plane>(Transform(), &kMat, nullptr, Vec3{0, 1, 0}, 0.6));
    std::vector<std::unique_ptr<Shape>> m;
    m.push_back(std::make_unique<Csg>(Csg::Op::Intersection, std::move(in)));
    m.push_back(Ball({1, -1, 0}, 0.6));
    Csg tree(Csg::Op::Merge, std::move(m));
    Bounds3 target({-2, -2, -2}, {2, 2, 2});
    int tested;
    int bad = test::InsideParityMismatches(tree, target, 3000, seed, &tested);
    EXPECT_GT(tested, 2500);
    EXPECT_LE(bad, 3) << "seed " << seed;
    // Re-hits: the implicit function near a hit is its tangent plane (only the offset is tested).
    std::mt19937 rng(seed);
    test::HitCheckStats st;
    for (int i = 0; i < 2000; ++i) {
        Point3 o = test::RandomUnit(rng) * 7.0;
        Ray r{o, Normalize(test::RandomIn(rng, target) - o)};
        auto h = tree.Intersect(r, 0, kInf);
        if (!h) continue;
        SurfaceInteraction si = h->leaf->Surface(r, h->t);
        test::CheckHit(
            tree, r, *h, [si](const Point3 &q) { return Dot(q - si.p, si.n); }, 1, 1, st);
    }
    EXPECT_GE(st.hits, 500) << "seed " << seed;
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
}

}  // namespace
}  // namespace zs
