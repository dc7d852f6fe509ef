// Superellipsoid, supertorus, ratioquadrics, general isosurfaces and the Batman solid: functions
// against their formulas, hits checked in extended precision, thin features, near-tangent rays,
// exponent extremes, and coverage against a dense reference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/build/build.h"
#include "core/build/superquadric_build.h"
#include "core/expr/expr.h"
#include "core/model/superquadric_expr.h"
#include "core/shapes/isosurface.h"
#include "core/shapes/ratioquadric.h"
#include "core/shapes/superellipsoid.h"
#include "core/solvers/root_solver.h"
#include "exporters/pov/superquadric_export.h"
#include "importers/native/native_importer.h"
#include "tests/shapes/shape_test_util.h"

namespace zs {
namespace {

std::shared_ptr<const ExprProgram> Prog(const std::string &s) {
    auto r = ParseExpression(s);
    EXPECT_TRUE(std::holds_alternative<ExprProgram>(r)) << s;
    return std::make_shared<const ExprProgram>(std::get<ExprProgram>(std::move(r)));
}

const Material kMat{};
const RootSolver *Solver(const char *n = "auto") { return &GetRootSolver(n); }

// POV-Ray's superellipsoid formula, written out independently, in long double.
long double SuperF(long double x, long double y, long double z, double e, double n) {
    long double xy = std::pow(std::pow(std::fabs(x), 2.0L / e) + std::pow(std::fabs(y), 2.0L / e),
                              (long double)e / n);
    return std::pow(xy + std::pow(std::fabs(z), 2.0L / n), (long double)n / 2) - 1;
}

TEST(SuperellipsoidTest, ExpressionMatchesFormula) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.2, 1.2);
    for (double e : {0.1, 0.5, 1.0, 2.0, 3.0})
        for (double n : {0.1, 1.0, 2.5}) {
            ExprProgram f = *Prog(SuperellipsoidExpression({e, n, {1, 1, 1}}));
            for (int i = 0; i < 30; ++i) {
                Point3 p(u(rng), u(rng), u(rng));
                double want = double(SuperF(p.x, p.y, p.z, e, n));
                EXPECT_NEAR(f(p), want, 1e-9 * (1 + std::abs(want))) << e << " " << n;
            }
        }
}

// Every hit brackets a sign change of the exact function in long double within a tiny step, and
// rays through the centre (always inside) always hit.
TEST(SuperellipsoidTest, HitsAreSignChangesInExtendedPrecision) {
    const unsigned seed = 2024;
    std::mt19937 rng(seed);
    for (double e : {0.02, 0.1, 0.5, 1.0, 2.0, 3.0, 4.0})
        for (double n : {0.02, 0.1, 1.0, 2.5, 4.0}) {
            SuperellipsoidDesc d{e, n, {1, 1, 1}};
            auto s = BuildSuperellipsoid(d, Transform(), &kMat, Solver());
            int misses = 0, bad = 0;
            for (int i = 0; i < 200; ++i) {
                Point3 o = test::RandomUnit(rng) * 4.0;
                // Aim at a random point well inside (|p|_inf < 0.3 is inside for any exponent).
                Point3 target = test::RandomIn(rng, Bounds3({-0.3, -0.3, -0.3}, {0.3, 0.3, 0.3}));
                Vec3 dir = target - o;
                if (std::isnan(SuperF(target.x, target.y, target.z, e, n)) ||
                    !(SuperF(target.x, target.y, target.z, e, n) < 0))
                    continue;
                Ray r(o, dir);
                auto h = s->Intersect(r, 0, kInf);
                if (!h) {
                    ++misses;
                    continue;
                }
                long double dt = 1e-9L * h->t + 1e-12L;
                auto at = [&](long double t) {
                    return SuperF(o.x + t * dir.x, o.y + t * dir.y, o.z + t * dir.z, e, n);
                };
                if (!(at(h->t - dt) >= 0 && at(h->t + dt) <= 0)) ++bad;
            }
            EXPECT_EQ(misses, 0) << "e " << e << " n " << n << " seed " << seed;
            EXPECT_EQ(bad, 0) << "e " << e << " n " << n << " seed " << seed;
        }
}

// Near-tangent rays: an axis-aligned ray at distance 1 - delta from the centre of a box-like
// superellipsoid crosses it; at 1 + delta it misses.
TEST(SuperellipsoidTest, GrazingRaysOfCubeLikeShape) {
    SuperellipsoidDesc d{0.05, 0.05, {1, 1, 1}};
    auto s = BuildSuperellipsoid(d, Transform(), &kMat, Solver());
    for (double delta : {1e-2, 1e-3}) {
        for (double c : {0.0, 0.5}) {
            Ray in({-3, 1 - delta, c}, {1, 0, 0});
            EXPECT_TRUE(s->Intersect(in, 0, kInf).has_value()) << delta << " " << c;
            Ray out({-3, 1 + delta, c}, {1, 0, 0});
            EXPECT_FALSE(s->Intersect(out, 0, kInf).has_value()) << delta << " " << c;
        }
    }
}

// A star-like superellipsoid (e, n = 4) has thin spikes along the axes: rays just off an axis must
// hit the spike, whose radius at distance 0.9 from the centre is tiny.
TEST(SuperellipsoidTest, ThinSpikesOfStarLikeShape) {
    SuperellipsoidDesc d{4, 4, {1, 1, 1}};
    auto s = BuildSuperellipsoid(d, Transform(), &kMat, Solver());
    // On the spike along x at x = 0.9: y^(1/2)... solve F(0.9, y, 0) = 0 for the spike's radius.
    double lo = 0, hi = 0.5;
    for (int i = 0; i < 200; ++i) {
        double m = 0.5 * (lo + hi);
        (SuperF(0.9, m, 0, 4, 4) < 0 ? lo : hi) = m;
    }
    double radius = lo;
    ASSERT_GT(radius, 0);
    ASSERT_LT(radius, 1e-2);
    Ray in({0.9, radius * 0.5, -3}, {0, 0, 1});
    EXPECT_TRUE(s->Intersect(in, 0, kInf).has_value()) << "spike radius " << radius;
    Ray out({0.9, radius * 1.5, -3}, {0, 0, 1});
    EXPECT_FALSE(s->Intersect(out, 0, kInf).has_value());
}

TEST(SupertorusTest, ExpressionMatchesShapesInc) {
    std::mt19937 rng(13);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    for (double e : {0.2, 1.0, 2.0})
        for (double n : {0.3, 1.0, 2.0}) {
            IsosurfaceDesc d = SupertorusIsosurface(1, 0.4, e, n);
            ExprProgram f = *Prog(d.expression);
            double rp = 2 / e, cp = 2 / n;
            for (int i = 0; i < 50; ++i) {
                Point3 p(u(rng), u(rng) * 0.3, u(rng));
                // shapes.inc's Supertorus function.
                double rho =
                    std::pow(std::pow(std::abs(p.x), rp) + std::pow(std::abs(p.z), rp), 1 / rp);
                double want =
                    std::pow(std::pow(std::abs(rho - 1), cp) + std::pow(std::abs(p.y), cp),
                             1 / cp) -
                    0.4;
                // The clamps act only where F keeps its sign, far from the surface.
                if (std::abs(want) < 0.15)
                    EXPECT_NEAR(f(p), want, 1e-9) << e << " " << n;
                else
                    EXPECT_EQ(f(p) < 0, want < 0) << e << " " << n;
            }
        }
}

// A Lipschitz constant must bound difference quotients of F (sampled).
TEST(SupertorusTest, LipschitzConstantHolds) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u(-1.4, 1.4);
    for (double e : {0.3, 1.0, 2.0})
        for (double n : {0.5, 1.0, 2.0}) {
            IsosurfaceDesc d = SupertorusIsosurface(1, 0.4, e, n);
            ExprProgram f = *Prog(d.expression);
            double L = d.params.at("lipschitz");
            for (int i = 0; i < 2000; ++i) {
                Point3 p(u(rng), u(rng) * 0.3, u(rng));
                Point3 q = p + test::RandomUnit(rng) * 1e-3;
                EXPECT_LE(std::abs(f(p) - f(q)), L * Length(p - q) * (1 + 1e-9))
                    << "seed 17, e " << e << " n " << n;
            }
        }
}

// The pseudo-power matches the superquadric exponent at the diagonal point.
TEST(RatioquadricTest, MatchedDiagonalPoint) {
    for (double e : {0.2, 0.5, 1.0, 2.0, 3.0}) {
        double p = RatioP(e);
        double x2 = std::pow(2.0, -e);  // |x|^(2/e) = 1/2 at x = y on the superellipse
        EXPECT_NEAR(2 * x2 / (p + (1 - p) * x2), 1.0, 1e-12) << e;
    }
}

long double RatioFExact(const RatioquadricDesc &d, long double x, long double y, long double z) {
    auto g = [](long double p, long double u) { return u / (p + (1 - p) * u); };
    long double pe = 1 / (std::exp2((long double)d.e) - 1),
                pn = 1 / (std::exp2((long double)d.n) - 1);
    if (d.kind == RatioquadricDesc::Kind::Ellipsoid) {
        long double s =
            g(pe, x * x / (d.radii.x * d.radii.x)) + g(pe, y * y / (d.radii.y * d.radii.y));
        return std::max(g(pn / pe, s) + g(pn, z * z / (d.radii.z * d.radii.z)) - 1, s - 1);
    }
    long double K = d.major + d.minor;
    long double rho = K * std::sqrt(g(pe, x * x / (K * K)) + g(pe, z * z / (K * K)));
    long double w = (rho - d.major) * (rho - d.major) / (d.minor * d.minor);
    return std::max(g(pn, w) + g(pn, y * y / (d.minor * d.minor)) - 1, w - 1);
}

TEST(RatioquadricTest, PolynomialDegreesAndSigns) {
    std::mt19937 rng(19);
    for (auto kind : {RatioquadricDesc::Kind::Ellipsoid, RatioquadricDesc::Kind::Toroid}) {
        RatioquadricDesc d;
        d.kind = kind;
        d.e = 0.6;
        d.n = 1.4;
        d.radii = {1, 0.8, 1.2};
        d.major = 1;
        d.minor = 0.35;
        Ratioquadric s(Transform(), &kMat, Solver(), d);
        Bounds3 box = RatioquadricBox(d);
        for (int i = 0; i < 100; ++i) {
            Point3 o = test::RandomIn(rng, box);
            Vec3 dir = test::RandomUnit(rng);
            Polynomial p = s.RayPolynomial(o, dir).Trimmed();
            EXPECT_EQ(p.Degree(), kind == RatioquadricDesc::Kind::Ellipsoid ? 6 : 12);
            // Where the pseudo-powers are in their domain the polynomial has F's sign.
            for (double t : {0.0, 0.05, 0.1}) {
                Point3 q = o + dir * t;
                if (!box.Inside(q)) continue;
                double f = s.F(q);
                if (std::abs(f) < 1e-6 || f > 0.5) continue;
                EXPECT_EQ(p(t) < 0, f < 0) << "seed 19, trial " << i;
            }
        }
    }
}

TEST(RatioquadricTest, HitsAreSignChangesAndMatchTheIsosurface) {
    const unsigned seed = 23;
    std::mt19937 rng(seed);
    for (const char *solver : {"laguerre", "sturm", "auto"})
        for (auto kind : {RatioquadricDesc::Kind::Ellipsoid, RatioquadricDesc::Kind::Toroid})
            for (double e : {0.3, 1.0, 2.5}) {
                RatioquadricDesc d;
                d.kind = kind;
                d.e = e;
                d.n = kind == RatioquadricDesc::Kind::Toroid ? 0.7 : 1.5;
                Ratioquadric s(Transform(), &kMat, Solver(solver), d);
                IsoSurface iso(Transform(), &kMat, Solver(), Prog(RatioquadricExpression(d)),
                               RatioquadricBox(d), 0);
                int hits = 0;
                for (int i = 0; i < 100; ++i) {
                    Point3 o = test::RandomUnit(rng) * 4.0;
                    Point3 target =
                        test::RandomIn(rng, Bounds3({-0.6, -0.3, -0.6}, {0.6, 0.3, 0.6}));
                    Ray r(o, target - o);
                    auto a = s.Intersect(r, 0, kInf);
                    auto b = iso.Intersect(r, 0, kInf);
                    ASSERT_EQ(a.has_value(), b.has_value())
                        << solver << " e " << e << " seed " << seed << " trial " << i;
                    if (!a) continue;
                    ++hits;
                    EXPECT_NEAR(a->t, b->t, 1e-7 * a->t) << solver << " e " << e << " trial " << i;
                    long double dt = 1e-8L * a->t;
                    auto at = [&](long double t) {
                        return RatioFExact(d, o.x + t * r.d.x, o.y + t * r.d.y, o.z + t * r.d.z);
                    };
                    EXPECT_TRUE(at(a->t - dt) > 0 && at(a->t + dt) < 0)
                        << solver << " e " << e << " seed " << seed << " trial " << i;
                }
                EXPECT_GT(hits, 10);
            }
}

// Exponents near 4 make the pseudo-powers' denominators nearly cancel, and the degree-12 ray
// polynomial loses the root's digits (its root lay 1.7e-7 from F's zero on the fuzz finding
// tests/fuzz/regressions/fuzz_shapes/ratioquadric-toroid-exponent-4). Every hit is polished on F:
// it brackets a sign change of F in long double within 1e-12 of t, and the error bound covers the
// distance to F's zero.
TEST(RatioquadricTest, ToroidExponentsNearFourHitFsZero) {
    const unsigned seed = 29;
    std::mt19937 rng(seed);
    int hits = 0;
    for (double e : {3.5, 3.9, 3.992827496757458, 4.0})
        for (double n : {3.9, 4.0}) {
            RatioquadricDesc d;
            d.kind = RatioquadricDesc::Kind::Toroid;
            d.e = e;
            d.n = n;
            Ratioquadric s(Transform(), &kMat, Solver(), d);
            for (int i = 0; i < 200; ++i) {
                Point3 o = test::RandomUnit(rng) * 6.0;
                Point3 target = test::RandomIn(rng, Bounds3({-1, -0.25, -1}, {1, 0.25, 1}));
                Ray r(o, target - o);
                auto h = s.Intersect(r, 1e-9, kInf);
                if (!h) continue;
                ++hits;
                auto at = [&](long double t) {
                    return RatioFExact(d, o.x + t * r.d.x, o.y + t * r.d.y, o.z + t * r.d.z);
                };
                const long double dt = 1e-12L * h->t;
                EXPECT_TRUE((at(h->t - dt) > 0) != (at(h->t + dt) > 0) || at(h->t) == 0)
                    << "seed " << seed << " e " << e << " n " << n << " trial " << i;
                // The error bound holds F's zero: bisection on F in long double.
                long double a = h->t - 1e-6L, b = h->t + 1e-6L;
                if ((at(a) > 0) == (at(b) > 0)) continue;
                for (int k = 0; k < 80; ++k) {
                    long double m = 0.5L * (a + b);
                    ((at(m) > 0) == (at(a) > 0) ? a : b) = m;
                }
                const double len = Length(r.d);
                const double pError = s.Surface(r, h->t).pError;
                EXPECT_LE(double(std::fabs(a - h->t)) * len, pError + 1e-15)
                    << "seed " << seed << " e " << e << " n " << n << " trial " << i;
            }
        }
    EXPECT_GT(hits, 300);
}

// The finding itself, through the scene model as fuzz_shapes builds it.
TEST(RatioquadricTest, FuzzFindingExponentFour) {
    SceneDesc scene = ParseNativeScene(
        "zeroset: 1\nobjects:\n  - ratioquadric: { shape: toroid, e: 3.992827496757458, n: 4 }\n"
        "    transform: [ { scale: [3, 3, 0.63733577477683678] }, { rotate: [180, "
        "-45.173723964293885, 13.411764705882348] }, { translate: [0.066666666666666652, "
        "0.066666666666666652, 0.065903715571831833] } ]\n",
        "finding.yaml");
    BuiltObjects built = BuildObjects(scene, "auto");
    const Shape &shape = *built.shapes.at(0);
    Ray r(Point3(5.9782101167315176, 0.38681620508125469, 2.7412222476539245),
          Vec3(-0.83208972304875262, -0.011764705882352899, -0.26097505149919886));
    auto h = shape.Intersect(r, 1e-9, kInf);
    ASSERT_TRUE(h.has_value());
    // The polynomial's root was 5.5734418946360362; F's zero is at 5.57344172551445.
    EXPECT_NEAR(h->t, 5.5734417255144519, 1e-13);
    const double eps = 1e-12;
    EXPECT_NE(shape.Inside(r(h->t - eps)), shape.Inside(r(h->t + eps)));
}

TEST(IsosurfaceTest, ThinSlabIsFound) {
    for (double w : {1e-3, 1e-5, 1e-7}) {
        IsoSurface s(Transform(), &kMat, Solver(), Prog("abs(x - 0.123) - " + ExprNumber(w)),
                     Bounds3({-1, -1, -1}, {1, 1, 1}), 0);
        std::mt19937 rng(29);
        int found = 0;
        for (int i = 0; i < 50; ++i) {
            Vec3 dir = test::RandomUnit(rng);
            if (std::abs(dir.x) < 0.3) continue;
            Point3 o = Point3(0.123, 0, 0) - dir * 3.0;
            auto h = s.Intersect(Ray(o, dir), 0, kInf);
            ASSERT_TRUE(h.has_value()) << "width " << w << " trial " << i;
            EXPECT_NEAR(o.x + h->t * dir.x, 0.123 - w * (dir.x > 0 ? 1 : -1), 1e-9);
            ++found;
        }
        EXPECT_GT(found, 10);
    }
}

TEST(IsosurfaceTest, NearTangentRaysOfNonPolynomialSphere) {
    IsoSurface s(Transform(), &kMat, Solver(), Prog("sqrt(x*x + y*y + z*z) - 0.5"),
                 Bounds3({-1, -1, -1}, {1, 1, 1}), 0);
    for (double delta : {1e-4, 1e-6, 1e-8}) {
        EXPECT_TRUE(s.Intersect(Ray({-2, 0.5 - delta, 0}, {1, 0, 0}), 0, kInf).has_value())
            << delta;
        EXPECT_FALSE(s.Intersect(Ray({-2, 0.5 + delta, 0}, {1, 0, 0}), 0, kInf).has_value())
            << delta;
    }
}

TEST(IsosurfaceTest, ClosedContainerShowsItsFaces) {
    // F < 0 on the whole box face z = -1: the face is the surface, with its normal.
    IsoSurface iso(Transform(), &kMat, Solver(), Prog("sin(x) + y*y - 4"),
                   Bounds3({-1, -1, -1}, {1, 1, 1}), 0);
    Ray r({0.2, 0.1, -3}, {0, 0, 1});
    auto h = iso.Intersect(r, 0, kInf);
    ASSERT_TRUE(h.has_value());
    EXPECT_NEAR(h->t, 2, 1e-6);
    EXPECT_NEAR(iso.Surface(r, h->t).n.z, -1, 1e-9);
}

TEST(IsosurfaceTest, PolynomialExpressionTakesThePolynomialPath) {
    IsosurfaceDesc d;
    d.expression = "x^4 + y^4 + z^4 - 0.5";
    d.program = Prog(d.expression);
    auto s = BuildIsosurface(d, Transform(), &kMat, Solver());
    EXPECT_EQ(dynamic_cast<IsoSurface *>(s.get()), nullptr);  // a Csg of PolySurface and Box
    d.expression = "x^4 + y^4 + sin(z) - 0.5";
    d.program = Prog(d.expression);
    auto t = BuildIsosurface(d, Transform(), &kMat, Solver());
    EXPECT_NE(dynamic_cast<IsoSurface *>(t.get()), nullptr);
    // Both paths see the same quartic.
    d.expression = "x^4 + y^4 + z^4 - 0.5";
    IsoSurface iso(Transform(), &kMat, Solver(), Prog(d.expression),
                   Bounds3({-1, -1, -1}, {1, 1, 1}), 0);
    std::mt19937 rng(31);
    for (int i = 0; i < 100; ++i) {
        Point3 o = test::RandomUnit(rng) * 3.0;
        Ray r(o, test::RandomIn(rng, Bounds3({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5})) - o);
        auto a = s->Intersect(r, 0, kInf);
        auto b = iso.Intersect(r, 0, kInf);
        ASSERT_EQ(a.has_value(), b.has_value()) << "seed 31 trial " << i;
        if (a) {
            EXPECT_NEAR(a->t, b->t, 1e-8 * a->t);
        }
    }
}

// A steep, thin-walled function POV-Ray could not render with its default max_gradient 1.1: the
// computed bound is far above it, and natively every ray that a dense reference finds a crossing
// on is hit (no holes), at the reference's crossing.
TEST(IsosurfaceTest, SteepSurfaceHasNoHolesAgainstDenseReference) {
    const std::string text =
        "10*(sin(6*x)*cos(6*y) + sin(6*y)*cos(6*z) + sin(6*z)*cos(6*x)) + 14.5";
    auto f = Prog(text);
    Bounds3 box({-1, -1, -1}, {1, 1, 1});
    double bound = GradientBoundOverBox(*f, box.pMin, box.pMax, 16, 2);
    EXPECT_GT(bound, 1.1);
    EXPECT_TRUE(std::isfinite(bound));
    IsoSurface s(Transform(), &kMat, Solver(), f, box, 0);
    const int n = 50, samples = 8000;
    int refHits = 0, holes = 0, wrongDepth = 0, extra = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            Point3 o(-0.95 + 1.9 * (i + 0.5) / n, -0.95 + 1.9 * (j + 0.5) / n, -3);
            Ray r(o, {0.1, 0.05, 1});
            double lo = 0, hi = kInf;
            if (!box.IntersectP(r, &lo, &hi)) continue;
            // Dense reference: the first sign change among fine samples.
            double tRef = -1, prev = (*f)(r(lo));
            bool startInside = prev < 0;
            for (int k = 1; k <= samples && !startInside; ++k) {
                double t = lo + (hi - lo) * k / samples;
                double v = (*f)(r(t));
                if ((v < 0) != (prev < 0)) {
                    tRef = t;
                    break;
                }
                prev = v;
            }
            auto h = s.Intersect(r, 0, kInf);
            if (startInside) continue;
            if (tRef > 0) {
                ++refHits;
                if (!h)
                    ++holes;
                else if (h->t > tRef + 1e-9)
                    ++wrongDepth;  // native may find thinner features first
            } else if (h) {
                // A crossing the samples skipped: it must be a real sign change.
                double dt = 1e-9;
                if (!((*f)(r(h->t - dt)) >= 0 && (*f)(r(h->t + dt)) <= 0)) ++extra;
            }
        }
    EXPECT_GT(refHits, n * n / 10);
    EXPECT_EQ(holes, 0);
    EXPECT_EQ(wrongDepth, 0);
    EXPECT_EQ(extra, 0);
}

// The Batman region as plain nested conditionals, written independently of BatmanIsosurface's
// expression text.
double BatmanRegion(double x, double y) {
    double a = std::abs(x), c = (3 * std::sqrt(33.0) - 7) / 112, r10 = std::sqrt(10.0);
    double U = a < 0.5    ? 2.25
               : a < 0.75 ? 3 * a + 0.75
               : a < 1    ? 9 - 8 * a
               : a < 3    ? 1.5 - 0.5 * a + 6 * r10 / 7 - (3 * r10 / 7) * std::sqrt(4 - Sqr(a - 1))
                          : 3 * std::sqrt(std::max(0.0, 1 - a * a / 49));
    double L = a < 4
                   ? a / 2 - c * a * a - 3 + std::sqrt(std::max(0.0, 1 - Sqr(std::abs(a - 2) - 1)))
                   : -3 * std::sqrt(std::max(0.0, 1 - a * a / 49));
    return std::max({y - U, L - y, a - 7});
}

TEST(BatmanTest, NoHolesAtVerticalTangents) {
    IsosurfaceDesc d = BatmanIsosurface(0.5);
    auto s = BuildIsosurface(d, Transform(), &kMat, Solver());
    ExprProgram bounded = *Prog(BatmanBoundedGradientExpression(0.5));
    int checked = 0, wrong = 0, signDiff = 0;
    // Rays along z through a fine grid around each vertical tangent |x| = 0, 2, 3, 4, 7.
    for (double xt : {0.0, 2.0, 3.0, 4.0, 7.0, -3.0, -7.0})
        for (int i = -40; i <= 40; ++i)
            for (int j = -60; j <= 60; ++j) {
                double x = xt + i * 2.5e-3 + 1.3e-5, y = j * 0.05 + 7e-6;
                if (std::abs(x) > 7.2) continue;
                double g = BatmanRegion(x, y);
                if (std::abs(g) < 1e-9) continue;
                ++checked;
                bool hit = s->Intersect(Ray({x, y, -3}, {0, 0, 1}), 0, kInf).has_value();
                if (hit != (g < 0)) ++wrong;
                if ((bounded({x, y, 0}) < 0) != (g < 0)) ++signDiff;
            }
    EXPECT_GT(checked, 40000);
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(signDiff, 0);  // the export's bounded-gradient form has the same region
    double bound = GradientBoundOverBox(bounded, d.boxMin, d.boxMax, 16, 2);
    EXPECT_TRUE(std::isfinite(bound));
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

// F = 0 on a whole slab (a plateau at the threshold) must not hang the subdivision, and the
// sign change beyond the plateau is still found.
TEST(IsosurfaceTest, PlateauAtThresholdTerminates) {
    IsoSurface s(Transform(), &kMat, Solver(),
                 Prog("max(x - 0.5, 0) * max(-0.2 - x, 0) - max(-0.6 - x, 0)"),
                 Bounds3({-1, -1, -1}, {1, 1, 1}), 0);
    // Along +x from -1: F < 0 for x < -0.6 (inside), 0 on [-0.6, -0.2]... a plateau, then 0 again.
    auto h = s.Intersect(Ray({-3, 0, 0}, {1, 0, 0}), 0, kInf);
    ASSERT_TRUE(h.has_value());  // the container face at x = -1 (F < 0 there)
    EXPECT_NEAR(h->t, 2, 1e-6);
    auto h2 = s.Intersect(Ray({-3, 0, 0}, {1, 0, 0}), 2.001, kInf);
    ASSERT_TRUE(h2.has_value());  // leaving the inside at x = -0.6
    EXPECT_NEAR(h2->t, 2.4, 1e-6);
}

}  // namespace
}  // namespace zs

namespace zs {
namespace {

// Star-like supertori (exponents above 2, unbounded gradient) and stretched superellipsoids: every
// hit is a sign change of the formula in long double.
TEST(SupertorusTest, StarLikeHitsAreSignChanges) {
    const unsigned seed = 37;
    std::mt19937 rng(seed);
    for (double e : {0.1, 3.0})
        for (double n : {0.1, 3.0}) {
            IsosurfaceDesc d = SupertorusIsosurface(1, 0.4, e, n);
            auto s = BuildIsosurface(d, Transform(), &kMat, Solver());
            long double rp = 2 / e, cp = 2 / n;
            auto F = [&](long double x, long double y, long double z) {
                long double rho =
                    std::pow(std::pow(std::fabs(x), rp) + std::pow(std::fabs(z), rp), 1 / rp);
                return std::pow(std::pow(std::fabs(rho - 1), cp) + std::pow(std::fabs(y), cp),
                                1 / cp) -
                       0.4L;
            };
            int hits = 0;
            for (int i = 0; i < 300; ++i) {
                Point3 o = test::RandomUnit(rng) * 4.0;
                double ang = std::uniform_real_distribution<double>(0, 2 * kPi)(rng);
                // On the core curve |x|^(2/e) + |z|^(2/e) = 1.
                Point3 target(std::copysign(std::pow(std::abs(std::cos(ang)), e), std::cos(ang)),
                              0.02,
                              std::copysign(std::pow(std::abs(std::sin(ang)), e), std::sin(ang)));
                Ray r(o, target - o);
                auto h = s->Intersect(r, 0, kInf);
                ASSERT_TRUE(h.has_value()) << "e " << e << " n " << n << " seed " << seed;
                ++hits;
                long double dt = 1e-9L * h->t;
                auto at = [&](long double t) {
                    return F(o.x + t * r.d.x, o.y + t * r.d.y, o.z + t * r.d.z);
                };
                EXPECT_TRUE(at(h->t - dt) >= 0 && at(h->t + dt) <= 0)
                    << "e " << e << " n " << n << " seed " << seed << " trial " << i;
            }
            EXPECT_EQ(hits, 300);
        }
}

TEST(SuperellipsoidTest, PerAxisRadii) {
    const unsigned seed = 43;
    std::mt19937 rng(seed);
    SuperellipsoidDesc d{0.3, 2.5, {2, 0.5, 1.5}};
    auto s = BuildSuperellipsoid(d, Transform(), &kMat, Solver());
    for (int i = 0; i < 300; ++i) {
        Point3 o = test::RandomUnit(rng) * 6.0;
        Point3 target = test::RandomIn(rng, Bounds3({-0.2, -0.05, -0.1}, {0.2, 0.05, 0.1}));
        Ray r(o, target - o);
        auto h = s->Intersect(r, 0, kInf);
        ASSERT_TRUE(h.has_value()) << "seed " << seed << " trial " << i;
        long double dt = 1e-9L * h->t;
        auto at = [&](long double t) {
            return SuperF((o.x + t * r.d.x) / 2, (o.y + t * r.d.y) / 0.5, (o.z + t * r.d.z) / 1.5,
                          d.e, d.n);
        };
        EXPECT_TRUE(at(h->t - dt) >= 0 && at(h->t + dt) <= 0) << "seed " << seed << " trial " << i;
    }
}

TEST(IsosurfaceTest, SphereContainerHitsWhereExpected) {
    // F = x (a plane) inside the sphere of radius 1 around <0.2, 0, 0>: closed, the solid is the
    // half ball x < 0, whose curved side is container surface; open, only the disk x = 0.
    for (bool open : {false, true}) {
        IsoContainer c;
        c.sphere = true;
        c.center = {0.2, 0, 0};
        c.radius = 1;
        c.open = open;
        IsoSurface iso(Transform(), &kMat, Solver(), Prog("x"), c, 0);
        // Along -x from the right: enters the sphere at x = 1.2 (F > 0 there), hits the plane.
        auto h = iso.Intersect(Ray({3, 0.1, 0.2}, {-1, 0, 0}), 0, kInf);
        ASSERT_TRUE(h.has_value()) << open;
        EXPECT_NEAR(h->t, 3, 1e-9) << open;
        EXPECT_NEAR(iso.Surface(Ray({3, 0.1, 0.2}, {-1, 0, 0}), h->t).n.x, 1, 1e-9);
        // Along +x from the left: the sphere's surface at x = 0.2 - sqrt(1 - 0.05) when closed.
        Ray r({-3, 0.1, 0.2}, {1, 0, 0});
        h = iso.Intersect(r, 0, kInf);
        ASSERT_TRUE(h.has_value()) << open;
        double xs = 0.2 - std::sqrt(1 - 0.05);
        EXPECT_NEAR(h->t, open ? 3 : 3 + xs, 1e-9) << open;
        Normal3 n = iso.Surface(r, h->t).n;
        if (!open) {
            Vec3 want = Normalize(Vec3(xs - 0.2, 0.1, 0.2));
            EXPECT_NEAR(Dot(Normalize(Vec3(n)), want), 1, 1e-9);
        }
        // Outside the sphere nothing: the plane at y = 1.5 lies outside it.
        EXPECT_FALSE(iso.Intersect(Ray({-3, 1.5, 0}, {1, 0, 0}), 0, kInf).has_value());
        EXPECT_EQ(iso.Inside({-0.5, 0, 0}), true);
        EXPECT_EQ(iso.Inside({-0.9, 0.9, 0}), false);  // x < 0 but outside the sphere
    }
}

TEST(IsosurfaceTest, OpenHidesTheContainerFaces) {
    // F = y in the box [-1, 1]³: closed, a ray from below hits the bottom face y = -1; open, it
    // goes on to the plane y = 0. Both the general and the polynomial paths.
    for (const char *fn : {"y", "y + 0*sin(x)"}) {
        for (bool open : {false, true}) {
            IsosurfaceDesc d;
            d.expression = fn;
            d.program = Prog(fn);
            d.open = open;
            auto shape = BuildIsosurface(d, Transform(), &kMat, Solver());
            Ray up({0.3, -3, 0.2}, {0, 1, 0});
            auto h = shape->Intersect(up, 0, kInf);
            ASSERT_TRUE(h.has_value()) << fn << " open " << open;
            EXPECT_NEAR(h->t, open ? 3 : 2, 1e-6) << fn << " open " << open;
            // From the side below the plane: the face x = -1 when closed, nothing when open.
            auto side = shape->Intersect(Ray({-3, -0.5, 0}, {1, 0, 0}), 0, kInf);
            EXPECT_EQ(side.has_value(), !open) << fn << " open " << open;
            if (side) {
                EXPECT_NEAR(side->t, 2, 1e-6);
            }
        }
    }
}

TEST(IsosurfaceTest, JumpInsideAMonotonePieceIsNotSkipped) {
    // select(x - 0.5, x, x - 1) - 0.25 rises through 0 at x = 0.25, jumps down at 0.5 and stays
    // below 0: both crossings have the same end signs over [0, 1], and the derivative is 1 on
    // both sides of the jump, so only an unbounded derivative at the jump keeps them.
    for (const char *fn : {"select(x - 0.5, x, x - 1) - 0.25", "(x < 0.5 ? x : x - 1) - 0.25",
                           "x - (x >= 0.5) - 0.25", "x - floor(x + 0.5) - 0.25"}) {
        IsoContainer open{Bounds3({0, -1, -1}, {1, 1, 1})};
        open.open = true;  // no container face at x = 0, where F < 0
        IsoSurface iso(Transform(), &kMat, Solver(), Prog(fn), open, 0);
        double ts[8];
        int n = iso.Crossings(Ray({-1, 0, 0}, {1, 0, 0}), 0, kInf, ts, 8);
        ASSERT_GE(n, 2) << fn;
        EXPECT_NEAR(ts[0], 1.25, 1e-9) << fn;
        EXPECT_NEAR(ts[1], 1.5, 1e-9) << fn;
    }
}

// The direct intersector (convex, concave and mixed exponents) against the interval isosurface on
// the same function: every crossing of random rays, from outside and from inside, in order, with
// the same count (CSG needs them all), including rays near the silhouette.
TEST(SuperellipsoidTest, DirectIntersectorMatchesIntervalSearch) {
    const unsigned seed = 77;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u01(0, 1);
    for (double e : {0.05, 0.3, 1.0, 2.0, 2.5, 4.0})
        for (double n : {0.05, 0.5, 1.0, 2.0, 3.0}) {
            SuperellipsoidDesc d{e, n, {1.5, 0.7, 1}};
            Superellipsoid direct(Transform(), &kMat, Solver(), d);
            IsoSurface iso(Transform(), &kMat, Solver(), Prog(SuperellipsoidExpression(d)),
                           SuperellipsoidBox(d), 0, SuperellipsoidKinkPlanes(d));
            HitList a, b;
            int differ = 0, rays = 0;
            for (int i = 0; i < 400; ++i) {
                bool fromInside = i % 4 == 0;
                Point3 o = fromInside
                               ? test::RandomIn(rng, Bounds3({-0.2, -0.1, -0.15}, {0.2, 0.1, 0.15}))
                               : test::RandomUnit(rng) * 5.0;
                // Targets up to the box's corners: many rays pass near the silhouette.
                Point3 target = test::RandomIn(rng, SuperellipsoidBox(d));
                Ray r(o, target - o);
                a.Clear();
                b.Clear();
                direct.AllIntersections(r, 0, kInf, a);
                iso.AllIntersections(r, 0, kInf, b);
                ++rays;
                bool same = a.Size() == b.Size();
                for (int k = 0; same && k < a.Size(); ++k)
                    same = std::abs(a[k].t - b[k].t) <= 1e-9 * (1 + b[k].t);
                // A pair of crossings closer than the isosurface's resolution may differ; count.
                differ += !same;
            }
            EXPECT_LE(differ, 1) << "e " << e << " n " << n << " of " << rays << " seed " << seed;
        }
}

}  // namespace
}  // namespace zs
