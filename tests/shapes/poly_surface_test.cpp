#include "core/shapes/poly_surface.h"

#include <gtest/gtest.h>

#include "core/poly/poly3.h"
#include "core/shapes/box.h"
#include "core/shapes/csg.h"
#include "core/shapes/sphere.h"
#include "core/solvers/root_solver.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

using test::Implicit;

const Material kMat{};

Poly3 MustParse(const std::string &s) {
    auto r = ParsePolyExpression(s);
    if (auto *e = std::get_if<PolyParseError>(&r)) {
        ADD_FAILURE() << e->offset << ": " << e->message;
        return Poly3();
    }
    return std::get<Poly3>(r);
}

std::string Num(double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

// Kummer quartic with k = 1, as in scenes/kummer.yaml: (x² + y² + z² − μ²k²)² − λ((z − k)² −
// 2x²)((z + k)² − 2y²), λ = (3μ² − 1)/(3 − μ²).
Poly3 Kummer(double mu) {
    double a = mu * mu, b = (3 * a - 1) / (3 - a);
    return MustParse("(x^2 + y^2 + z^2 - " + Num(a) + ")^2 - " + Num(b) +
                     "*((z - 1)^2 - 2*x^2)*((z + 1)^2 - 2*y^2)");
}

Poly3 Barth() {
    double phi = (1 + std::sqrt(5.0)) / 2, p2 = phi * phi;
    return MustParse("4*(" + Num(p2) + "*x^2 - y^2)*(" + Num(p2) + "*y^2 - z^2)*(" + Num(p2) +
                     "*z^2 - x^2) - " + Num(1 + 2 * phi) + "*(x^2 + y^2 + z^2 - 1)^2");
}

// Chebyshev T_d by the recurrence T_{n+1} = 2 v T_n − T_{n−1}, as an expression in v.
Poly3 Chebyshev(int d, const Poly3 &v) {
    Poly3 t0 = MustParse("1"), t1 = v, two = MustParse("2");
    if (d == 0) return t0;
    for (int n = 1; n < d; ++n) {
        Poly3 t2 = two * v * t1 - t0;
        t0 = t1;
        t1 = t2;
    }
    return t1;
}

Poly3 Chmutov(int d) {
    return Chebyshev(d, MustParse("x")) + Chebyshev(d, MustParse("y")) +
           Chebyshev(d, MustParse("z"));
}

// Reference first root of f along r in [t0, t1] among points where keep(p): a dense sign scan
// refined by bisection. Returns false if none, or if the scan is ambiguous (two crossings in one
// step).
bool BruteFirstRoot(const Implicit &f, const std::function<bool(const Point3 &)> &keep,
                    const Ray &r, double t0, double t1, int steps, double *root) {
    double prevT = t0, prevF = f(r(t0));
    for (int i = 1; i <= steps; ++i) {
        double t = t0 + (t1 - t0) * i / steps;
        double ft = f(r(t));
        if ((prevF < 0) != (ft < 0)) {
            double lo = prevT, hi = t, flo = prevF;
            for (int k = 0; k < 200 && hi - lo > 0; ++k) {
                double mid = 0.5 * (lo + hi);
                if (mid <= lo || mid >= hi) break;
                double fm = f(r(mid));
                if ((fm < 0) == (flo < 0))
                    lo = mid, flo = fm;
                else
                    hi = mid;
            }
            double c = 0.5 * (lo + hi);
            if (keep(r(c))) {
                *root = c;
                return true;
            }
        }
        prevT = t;
        prevF = ft;
    }
    return false;
}

struct BruteStats {
    int rays = 0, agree = 0, disagree = 0;
    double worst = 0;
};

BruteStats CompareWithBrute(const Shape &s, const Implicit &f,
                            const std::function<bool(const Point3 &)> &keep, const Bounds3 &target,
                            double camDist, int n, unsigned seed, double tol) {
    std::mt19937 rng(seed);
    BruteStats st;
    for (int i = 0; i < n; ++i) {
        Point3 o = target.Centroid() + test::RandomUnit(rng) * camDist;
        Ray r{o, Normalize(test::RandomIn(rng, target) - o)};
        double ref;
        bool hasRef = BruteFirstRoot(f, keep, r, camDist - 4, camDist + 4, 8000, &ref);
        auto h = s.Intersect(r, 0, kInf);
        ++st.rays;
        if (hasRef && h && std::abs(h->t - ref) < tol) {
            ++st.agree;
            st.worst = std::max(st.worst, std::abs(h->t - ref));
        } else if (hasRef || h) {
            // A grazing ray can have a crossing pair inside one scan step: only count real
            // conflicts.
            if (h && !hasRef && std::abs(f(r(h->t))) < 1e-6) continue;
            ++st.disagree;
        }
    }
    return st;
}

TEST(PolySurface, KummerInsideSphereBound) {
    const unsigned seed = 3001;
    Poly3 p = Kummer(1.3);
    EXPECT_EQ(p.Degree(), 4);
    const double kR = 2.5;
    auto poly = std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver("auto"), p);
    const PolySurface *leaf = poly.get();
    Bounded k(std::move(poly),
              std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, kR));
    Implicit f = [&](const Point3 &q) { return p.Eval(q); };
    auto inBall = [&](const Point3 &q) { return LengthSquared(q) < kR * kR; };
    // Along the x axis: (u - a)² - b(1 - 2u) = 0 with u = x².
    double a = 1.69, b = (3 * a - 1) / (3 - a);
    double bq = 2 * b - 2 * a, cq = a * a - b;
    double u = (-bq + std::sqrt(bq * bq - 4 * cq)) / 2;  // the larger root
    auto h = k.Intersect({{-5, 0, 0}, {1, 0, 0}}, 0, kInf);
    ASSERT_TRUE(h);
    EXPECT_EQ(h->leaf, leaf);
    EXPECT_NEAR(h->t, 5 - std::sqrt(u), 1e-10);

    Bounds3 target({-2, -2, -2}, {2, 2, 2});
    BruteStats bs = CompareWithBrute(k, f, inBall, target, 8, 1500, seed, 1e-7);
    EXPECT_GE(bs.agree, 600) << "seed " << seed;
    EXPECT_LE(bs.disagree, bs.rays / 200) << "seed " << seed << " worst " << bs.worst;
    test::HitCheckStats st = test::ShootRandom(k, f, target, 8, 1500, seed, 1e-8, 1e-4);
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
    EXPECT_LE(st.badNormal, st.hits / 100) << "seed " << seed;  // the 16 nodes
    EXPECT_LE(st.badSurface, st.hits / 200) << "seed " << seed;
    test::HitCheckStats farSt = test::ShootRandom(k, f, target, 1000, 1500, seed + 1, 1e-6, 1e-3);
    EXPECT_EQ(farSt.rehits, 0) << "seed " << seed + 1;
    int mism;
    double err = test::FarNearMaxError(k, target, 8, 1500, seed, &mism);
    std::printf("[ kummer ] far/near max distance %.3g, mismatches %d\n", err, mism);
    EXPECT_LT(err, 1e-9) << "seed " << seed;
    EXPECT_LE(mism, 5) << "seed " << seed;
    // bounded_by cuts the solid open, so parity holds only for the closed intersection: the same
    // unbounded quartic (infinite bounds) under CSG.
    std::vector<std::unique_ptr<Shape>> kids;
    kids.push_back(std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver("auto"), p));
    kids.push_back(std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, kR));
    Csg closed(Csg::Op::Intersection, std::move(kids));
    int tested;
    EXPECT_LE(test::InsideParityMismatches(closed, target, 1500, seed, &tested), 5)
        << "seed " << seed;
    EXPECT_GT(tested, 1000);
    // Clipped and bounded draw the same crossings.
    Clipped clipped(std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver("auto"), p),
                    std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, kR));
    std::mt19937 rng(seed);
    int differ = 0;
    for (int i = 0; i < 500; ++i) {
        Point3 o = test::RandomUnit(rng) * 8.0;
        Ray r{o, Normalize(test::RandomIn(rng, target) - o)};
        auto hb = k.Intersect(r, 0, kInf), hc = clipped.Intersect(r, 0, kInf);
        if (hb.has_value() != hc.has_value() || (hb && std::abs(hb->t - hc->t) > 1e-7)) ++differ;
    }
    EXPECT_LE(differ, 2) << "seed " << seed;
}

TEST(PolySurface, MonkeySaddleInBox) {
    const unsigned seed = 3002;
    Poly3 p = MustParse("x^3 - 3*x*y^2 - z");
    std::vector<std::unique_ptr<Shape>> kids;
    kids.push_back(std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver("auto"), p));
    const Shape *polyLeaf = kids.back().get();
    kids.push_back(
        std::make_unique<Box>(Transform(), &kMat, nullptr, Point3{-1, -1, -1}, Point3{1, 1, 1}));
    const Shape *boxLeaf = kids.back().get();
    Csg saddle(Csg::Op::Intersection, std::move(kids));
    EXPECT_TRUE(saddle.Bounds().IsFinite());
    // From above the box's top face is inside the saddle's solid (z > x³ − 3xy²).
    auto top = saddle.Intersect({{0.5, 0.2, 5}, {0, 0, -1}}, 0, kInf);
    ASSERT_TRUE(top);
    EXPECT_EQ(top->leaf, boxLeaf);
    EXPECT_NEAR(top->t, 4, 1e-12);
    // From below the saddle itself at z = 0.125 − 0.06.
    auto bot = saddle.Intersect({{0.5, 0.2, -5}, {0, 0, 1}}, 0, kInf);
    ASSERT_TRUE(bot);
    EXPECT_EQ(bot->leaf, polyLeaf);
    EXPECT_NEAR(bot->t, 5.065, 1e-12);
    Bounds3 target({-1, -1, -1}, {1, 1, 1});
    std::mt19937 rng(seed);
    test::HitCheckStats st;
    for (int i = 0; i < 1500; ++i) {
        Point3 o = test::RandomUnit(rng) * 6.0;
        Ray r{o, Normalize(test::RandomIn(rng, target) - o)};
        auto h = saddle.Intersect(r, 0, kInf);
        if (!h) continue;
        Implicit f = [&](const Point3 &q) { return p.Eval(q); };
        if (h->leaf == boxLeaf) {
            SurfaceInteraction si = h->leaf->Surface(r, h->t);
            f = [si](const Point3 &q) { return Dot(q - si.p, si.n); };
        }
        test::CheckHit(saddle, r, *h, f, 1e-9, 1e-5, st);
    }
    EXPECT_GE(st.hits, 800) << "seed " << seed;
    EXPECT_EQ(st.badSurface, 0) << "seed " << seed;
    EXPECT_EQ(st.badNormal, 0) << "seed " << seed;
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
    int mism;
    EXPECT_LT(test::FarNearMaxError(saddle, target, 6, 1500, seed, &mism), 1e-8) << "seed " << seed;
    EXPECT_LE(mism, 3);
    int tested;
    EXPECT_LE(test::InsideParityMismatches(saddle, target, 1500, seed, &tested), 3);
}

TEST(PolySurface, BarthSexticInSphere) {
    const unsigned seed = 3003;
    Poly3 p = Barth();
    EXPECT_EQ(p.Degree(), 6);
    const double kR = 1.8;
    Bounded barth(
        std::make_unique<PolySurface>(Transform::RotateY(20), &kMat, &GetRootSolver("auto"), p),
        std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, kR));
    Transform t = Transform::RotateY(20);
    Implicit f = [&](const Point3 &q) { return p.Eval(t.Inverse().ApplyPoint(q)); };
    auto inBall = [&](const Point3 &q) { return LengthSquared(q) < kR * kR; };
    Bounds3 target({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5});
    BruteStats bs = CompareWithBrute(barth, f, inBall, target, 8, 1000, seed, 1e-7);
    EXPECT_GE(bs.agree, 400) << "seed " << seed;
    EXPECT_LE(bs.disagree, bs.rays / 100) << "seed " << seed;
    test::HitCheckStats st = test::ShootRandom(barth, f, target, 8, 1000, seed, 1e-8, 1e-4);
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
    EXPECT_LE(st.badNormal, st.hits / 50) << "seed " << seed;  // 65 nodes
    int mism;
    double err = test::FarNearMaxError(barth, target, 8, 1000, seed, &mism);
    std::printf("[ barth ] far/near max distance %.3g, mismatches %d\n", err, mism);
    EXPECT_LT(err, 1e-9) << "seed " << seed;
    EXPECT_LE(mism, 5) << "seed " << seed;
}

TEST(PolySurface, ChmutovOctic) {
    const unsigned seed = 3004;
    Poly3 p = Chmutov(8);
    EXPECT_EQ(p.Degree(), 8);
    Bounds3 box({-1.1, -1.1, -1.1}, {1.1, 1.1, 1.1});
    // On y = z = cos(π/8), T8(y) = T8(z) = −1, so T8(x) = 2: x = ±cosh(acosh(2)/8).
    double c = std::cos(kPi / 8), x0 = std::cosh(std::acosh(2.0) / 8);
    for (std::string_view name : RootSolverNames()) {
        PolySurface ch(Transform(), &kMat, &GetRootSolver(name), p, box);
        HitList hl;
        ch.AllIntersections({{-5, c, c}, {1, 0, 0}}, 0, kInf, hl);
        hl.Sort();
        ASSERT_EQ(hl.Size(), 2) << name;
        EXPECT_NEAR(hl[0].t, 5 - x0, 1e-8) << name;
        EXPECT_NEAR(hl[1].t, 5 + x0, 1e-8) << name;
    }
    PolySurface ch(Transform::Scale({1, 1, 1.5}), &kMat, &GetRootSolver("auto"), p, box);
    Transform t = Transform::Scale({1, 1, 1.5});
    Implicit f = [&](const Point3 &q) { return p.Eval(t.Inverse().ApplyPoint(q)); };
    Bounds3 target = ch.Bounds();
    BruteStats bs = CompareWithBrute(
        ch, f, [](const Point3 &) { return true; }, target, 8, 1000, seed, 1e-7);
    EXPECT_GE(bs.agree, 300) << "seed " << seed;
    EXPECT_LE(bs.disagree, bs.rays / 100) << "seed " << seed;
    test::HitCheckStats st = test::ShootRandom(ch, f, target, 8, 1000, seed, 1e-8, 1e-4);
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
    EXPECT_LE(st.badNormal, st.hits / 100) << "seed " << seed;
    test::HitCheckStats farSt = test::ShootRandom(ch, f, target, 1000, 1000, seed + 1, 1e-6, 1e-3);
    EXPECT_EQ(farSt.rehits, 0) << "seed " << seed + 1;
    int mism;
    double err = test::FarNearMaxError(ch, target, 8, 1000, seed, &mism);
    std::printf("[ chmutov8 ] far/near max distance %.3g, mismatches %d\n", err, mism);
    EXPECT_LT(err, 1e-9) << "seed " << seed;
    EXPECT_LE(mism, 5) << "seed " << seed;
    int tested;
    EXPECT_LE(test::InsideParityMismatches(ch, target, 1000, seed, &tested), 5);
}

// Every registered solver behind the Kummer quartic and the Barth sextic, against the brute-force
// scan.
TEST(PolySurface, EverySolverKummerBarth) {
    const unsigned seed = 3007;
    const Poly3 polys[] = {Kummer(1.3), Barth()};
    const double radii[] = {2.5, 1.8};
    for (int k = 0; k < 2; ++k) {
        const Poly3 &p = polys[k];
        const double kR = radii[k];
        Implicit f = [&](const Point3 &q) { return p.Eval(q); };
        auto inBall = [&](const Point3 &q) { return LengthSquared(q) < kR * kR; };
        Bounds3 target({-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5});
        for (std::string_view name : RootSolverNames()) {
            Bounded s(std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver(name), p),
                      std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, kR));
            BruteStats bs = CompareWithBrute(s, f, inBall, target, 8, 400, seed, 1e-7);
            test::HitCheckStats st = test::ShootRandom(s, f, target, 8, 400, seed, 1e-8, 1e-4);
            std::printf("[ %s solver %s ] agree %d disagree %d of %d rays, rehits %d\n",
                        k == 0 ? "kummer" : "barth", std::string(name).c_str(), bs.agree,
                        bs.disagree, bs.rays, st.rehits);
            EXPECT_LE(bs.disagree, bs.rays / 50) << name << " seed " << seed;
            EXPECT_EQ(st.rehits, 0) << name << " seed " << seed;
        }
    }
}

TEST(PolySurface, Degree16) {
    // (x² + y² + z²)⁸ − 1: the unit sphere as a degree-16 polynomial, inside a sphere bound.
    Poly3 p = MustParse("(x^2 + y^2 + z^2)^8 - 1");
    ASSERT_EQ(p.Degree(), 16);
    Ray r{{-5, 0.3, 0}, {1, 0, 0}};
    double x0 = std::sqrt(1 - 0.09);
    int solversOk = 0;
    for (std::string_view name : RootSolverNames()) {
        Bounded s(std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver(name), p),
                  std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, 1.5));
        HitList hl;
        s.AllIntersections(r, 0, kInf, hl);
        hl.Sort();
        bool ok = hl.Size() == 2 && std::abs(hl[0].t - (5 - x0)) < 1e-9 &&
                  std::abs(hl[1].t - (5 + x0)) < 1e-9;
        std::printf("[ degree 16 ] solver %s: %d roots%s\n", std::string(name).c_str(), hl.Size(),
                    ok ? ", correct" : ", WRONG");
        solversOk += ok;
        if (name == "auto") {
            EXPECT_TRUE(ok);
        }
    }
    EXPECT_GE(solversOk, 1);
    const unsigned seed = 3006;
    Bounded s(std::make_unique<PolySurface>(Transform(), &kMat, &GetRootSolver("auto"), p),
              std::make_unique<Sphere>(Transform(), &kMat, nullptr, Point3{0, 0, 0}, 1.5));
    Implicit f = [&](const Point3 &q) { return p.Eval(q); };
    Bounds3 target({-1, -1, -1}, {1, 1, 1});
    test::HitCheckStats st = test::ShootRandom(s, f, target, 8, 1000, seed, 1e-9, 1e-6);
    EXPECT_GE(st.hits, 500) << "seed " << seed;
    EXPECT_EQ(st.badSurface, 0) << "seed " << seed;
    EXPECT_EQ(st.badNormal, 0) << "seed " << seed;
    EXPECT_EQ(st.rehits, 0) << "seed " << seed;
    int mism;
    double err = test::FarNearMaxError(s, target, 8, 1000, seed, &mism);
    std::printf("[ degree 16 ] far/near max distance %.3g, mismatches %d\n", err, mism);
    EXPECT_LT(err, 1e-9) << "seed " << seed;
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

TEST(PolySurface, NanIsAMissNotACrash) {
    Poly3 p({{2, 0, 0, 1}, {0, 2, 0, 1}, {0, 0, 2, 1}, {0, 0, 0, std::nan("")}});
    PolySurface s(Transform(), &kMat, &GetRootSolver("auto"), p, Bounds3({-2, -2, -2}, {2, 2, 2}));
    EXPECT_FALSE(s.Intersect({{-5, 0, 0}, {1, 0, 0}}, 0, kInf).has_value());
    PolySurface ok(Transform(), &kMat, &GetRootSolver("auto"), MustParse("x^2 + y^2 + z^2 - 1"));
    EXPECT_FALSE(ok.Intersect({{-5, 0, 0}, {std::nan(""), 0, 0}}, 0, kInf).has_value());
    HitList hl;
    ok.AllIntersections({{std::nan(""), 0, 0}, {1, 0, 0}}, 0, kInf, hl);
    EXPECT_EQ(hl.Size(), 0);
}

}  // namespace
}  // namespace zs
