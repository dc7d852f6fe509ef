// Property tests run over every registered root solver. Polynomials are built from known roots;
// each simple root's error is compared with its conditioning limit on the double coefficients
// (solver_test_util.h), times kErrorFactor.
#include "core/solvers/root_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>

#include "core/math/stats.h"
#include "core/poly/polynomial.h"
#include "core/solvers/certified_roots.h"
#include "tests/solvers/solver_test_util.h"

namespace zs {
namespace {

using test::Factors;

// Allowed error of a simple root, in conditioning limits: Horner's rule in the solver plus a last
// Newton step leave a few units; 8 leaves room without hiding a real loss of accuracy.
constexpr double kErrorFactor = 8;
// Double roots are ill-posed (error ~ sqrt(eps * scale)); allowed absolute error for roots in [0,
// 1]: about 30 sqrt(eps).
constexpr double kDoubleRootTol = 5e-7;

class SolverTest : public ::testing::TestWithParam<std::string_view> {
  protected:
    const RootSolver &Solver() const { return *FindRootSolver(GetParam()); }

    std::vector<double> Solve(const std::vector<double> &c, double tMin, double tMax) const {
        std::vector<double> roots(c.size() + 1);
        int n = Solver().Roots(c, tMin, tMax, roots);
        roots.resize(std::max(n, 0));
        return roots;
    }
};

std::string Describe(const std::vector<double> &v) {
    std::ostringstream s;
    s.precision(17);
    for (double x : v) s << x << " ";
    return s.str();
}

// Checks the simple roots `expected` (exact roots of the factors) against the solver's answer on
// the double coefficients: same count, each within kErrorFactor conditioning limits, FirstRoot =
// first.
void CheckSimpleRoots(const SolverTest &t, const RootSolver &solver, const std::vector<double> &c,
                      std::vector<double> expected, double tMin, double tMax,
                      const std::string &where) {
    std::sort(expected.begin(), expected.end());
    std::vector<double> ref, lim;
    for (double r : expected) {
        double rr = test::ReferenceRoot(c, r);
        if (rr < tMin || rr > tMax) continue;
        ref.push_back(rr);
        lim.push_back(test::ConditionLimit(c, rr));
    }
    std::vector<double> roots(c.size() + 1);
    int n = solver.Roots(c, tMin, tMax, roots);
    roots.resize(std::max(n, 0));
    (void)t;
    ASSERT_EQ(roots.size(), ref.size()) << where << "\n expected " << Describe(ref) << "\n got "
                                        << Describe(roots) << "\n coef " << Describe(c);
    for (size_t i = 0; i < ref.size(); ++i) {
        EXPECT_LE(std::abs(roots[i] - ref[i]), kErrorFactor * lim[i])
            << where << " root " << i << " ref " << ref[i] << " got " << roots[i] << " limit "
            << lim[i] << " ratio " << std::abs(roots[i] - ref[i]) / lim[i];
    }
    std::optional<double> first = solver.FirstRoot(c, tMin, tMax);
    if (ref.empty()) {
        EXPECT_FALSE(first.has_value()) << where;
    } else {
        ASSERT_TRUE(first.has_value()) << where;
        EXPECT_LE(std::abs(*first - ref[0]), kErrorFactor * lim[0]) << where << " first root";
    }
}

// Distinct random roots in [lo, hi] at least `gap` apart.
std::vector<double> RandomRoots(std::mt19937_64 &rng, int n, double lo, double hi, double gap) {
    std::uniform_real_distribution<double> u(lo, hi);
    std::vector<double> r;
    for (int tries = 0; int(r.size()) < n && tries < 10000; ++tries) {
        double x = u(rng);
        bool ok = true;
        for (double y : r) ok = ok && std::abs(x - y) >= gap;
        if (ok) r.push_back(x);
    }
    return r;
}

TEST_P(SolverTest, RandomSimpleRootsDegrees1To16) {
    for (int degree = 1; degree <= 16; ++degree) {
        for (int trial = 0; trial < 40; ++trial) {
            uint64_t seed = 1000 * degree + trial;
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> u(0, 1);
            Factors f;
            // Some complex pairs (well off the axis), the rest real roots spread so that the
            // problem stays well posed in double precision.
            int pairs = std::uniform_int_distribution<int>(0, degree / 2)(rng);
            for (int i = 0; i < pairs; ++i) f.complex.push_back({u(rng) * 2, 0.2 + u(rng)});
            int nReal = degree - 2 * pairs;
            double span = degree <= 6 ? 1.0 : degree / 4.0;
            f.real = RandomRoots(rng, nReal, 0, span, span / (4.0 * std::max(nReal, 1)));
            if (int(f.real.size()) != nReal) continue;
            auto c = test::BuildPolynomial(f);
            CheckSimpleRoots(*this, Solver(), c, f.real, -0.05, span + 0.05,
                             "degree " + std::to_string(degree) + " seed " + std::to_string(seed));
            if (HasFatalFailure()) return;
        }
    }
}

// The tolerance knob (RootSolver::Roots/FirstRoot's last argument): on well-conditioned
// polynomials every root is within the tolerance (plus kErrorFactor conditioning limits) and the
// root count never changes. Time is not asserted; `zeroset bench solvers` sweeps it.
TEST_P(SolverTest, ToleranceBoundsTheError) {
    for (double tol : {1e-12, 1e-9, 1e-6, 1e-4, 1e-2}) {
        for (int degree = 2; degree <= 12; ++degree) {
            for (int trial = 0; trial < 20; ++trial) {
                uint64_t seed = 5000 + 100 * degree + trial;
                std::mt19937_64 rng(seed);
                std::uniform_real_distribution<double> u(0, 1);
                Factors f;
                int pairs = std::uniform_int_distribution<int>(0, degree / 3)(rng);
                for (int i = 0; i < pairs; ++i) f.complex.push_back({u(rng), 0.2 + u(rng)});
                int nReal = degree - 2 * pairs;
                f.real = RandomRoots(rng, nReal, 0, 1, 0.5 / std::max(nReal, 1));
                if (int(f.real.size()) != nReal) continue;
                std::sort(f.real.begin(), f.real.end());
                auto c = test::BuildPolynomial(f);
                std::string where = "tolerance " + std::to_string(tol) + " degree " +
                                    std::to_string(degree) + " seed " + std::to_string(seed);
                std::vector<double> roots(c.size() + 1);
                int n = Solver().Roots(c, -0.05, 1.05, roots, tol);
                ASSERT_EQ(n, nReal) << where << "\n coef " << Describe(c);
                for (int i = 0; i < n; ++i) {
                    double r = test::ReferenceRoot(c, f.real[i]);
                    EXPECT_LE(std::abs(roots[i] - r),
                              tol + kErrorFactor * test::ConditionLimit(c, r))
                        << where << " root " << i;
                }
                std::optional<double> first = Solver().FirstRoot(c, -0.05, 1.05, tol);
                ASSERT_EQ(first.has_value(), nReal > 0) << where;
                if (first) {
                    double r = test::ReferenceRoot(c, f.real[0]);
                    EXPECT_LE(std::abs(*first - r), tol + kErrorFactor * test::ConditionLimit(c, r))
                        << where << " first root";
                }
                if (HasFatalFailure()) return;
            }
        }
    }
}

TEST_P(SolverTest, ClusteredRoots) {
    for (int degree = 2; degree <= 10; ++degree) {
        for (int trial = 0; trial < 20; ++trial) {
            uint64_t seed = 7000 + 100 * degree + trial;
            std::mt19937_64 rng(seed);
            Factors f;
            f.real = {0.5 - 1e-3, 0.5 + 1e-3};
            auto others = RandomRoots(rng, degree - 2, 0, 1, 0.05);
            for (double r : others)
                if (std::abs(r - 0.5) > 0.05) f.real.push_back(r);
            auto c = test::BuildPolynomial(f);
            CheckSimpleRoots(*this, Solver(), c, f.real, 0, 1,
                             "clustered degree " + std::to_string(f.real.size()) + " seed " +
                                 std::to_string(seed));
            if (HasFatalFailure()) return;
        }
    }
}

TEST_P(SolverTest, ScaledCoefficients) {
    for (double scale : {1e-8, 1e8, -1e8, -1e-8}) {
        for (int degree = 2; degree <= 8; ++degree) {
            uint64_t seed = 9000 + degree;
            std::mt19937_64 rng(seed);
            Factors f;
            f.real = RandomRoots(rng, degree, 0, 1, 0.05);
            f.scale = scale;
            auto c = test::BuildPolynomial(f);
            CheckSimpleRoots(*this, Solver(), c, f.real, -0.01, 1.01,
                             "scale " + std::to_string(scale) + " seed " + std::to_string(seed));
            if (HasFatalFailure()) return;
        }
    }
}

TEST_P(SolverTest, RootsAtIntervalEnds) {
    for (int degree = 1; degree <= 8; ++degree) {
        uint64_t seed = 11000 + degree;
        std::mt19937_64 rng(seed);
        Factors f;
        f.real = RandomRoots(rng, degree, 0, 1, 0.05);
        auto c = test::BuildPolynomial(f);
        // The interval ends are the reference roots of the double coefficients themselves.
        std::vector<double> ref;
        for (double r : f.real) ref.push_back(test::ReferenceRoot(c, r));
        std::sort(ref.begin(), ref.end());
        double tMin = ref.front(), tMax = ref.back();
        auto roots = Solve(c, tMin, tMax);
        ASSERT_EQ(roots.size(), ref.size())
            << "seed " << seed << " got " << Describe(roots) << " expected " << Describe(ref);
        for (size_t i = 0; i < ref.size(); ++i)
            EXPECT_LE(std::abs(roots[i] - ref[i]), kErrorFactor * test::ConditionLimit(c, ref[i]))
                << "seed " << seed << " root " << i;
    }
}

TEST_P(SolverTest, DoubleRoots) {
    for (int degree = 2; degree <= 8; ++degree) {
        for (int trial = 0; trial < 20; ++trial) {
            uint64_t seed = 13000 + 100 * degree + trial;
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> u(0.1, 0.9);
            double d = u(rng);
            Factors f;
            f.real = {d, d};
            std::vector<double> simple;
            for (double r : RandomRoots(rng, degree - 2, 0, 1, 0.1))
                if (std::abs(r - d) > 0.1) simple.push_back(r);
            f.real.insert(f.real.end(), simple.begin(), simple.end());
            auto c = test::BuildPolynomial(f);
            auto roots = Solve(c, 0, 1);
            std::string where = "double root " + std::to_string(d) + " degree " +
                                std::to_string(f.real.size()) + " seed " + std::to_string(seed) +
                                " got " + Describe(roots);
            // Near the double root the rounded coefficients have two close real roots or a
            // complex pair: the truth is the exact polynomial's (the certified reference: 2 or
            // 0). A solver may also report one touch there, p being within its evaluation bound
            // at d (a tangent ray); every simple root is found.
            std::vector<double> exact;
            ASSERT_EQ(CertifiedRoots(c, 0, 1, exact), CertifiedStatus::kOk);
            int near = 0, exactNear = 0;
            for (double r : roots) near += std::abs(r - d) <= kDoubleRootTol;
            for (double r : exact) exactNear += std::abs(r - d) <= kDoubleRootTol;
            Polynomial P{std::span<const double>(c)};
            bool touch =
                GetParam() != "reference" && near == 1 && std::abs(P(d)) <= P.EvalErrorBound(d);
            EXPECT_TRUE(near == exactNear || touch) << where << " exact near d: " << exactNear;
            EXPECT_EQ(roots.size(), simple.size() + near) << where;
            for (double s : simple) {
                double rr = test::ReferenceRoot(c, s);
                bool found = false;
                for (double r : roots)
                    found = found || std::abs(r - rr) <= kErrorFactor * test::ConditionLimit(c, rr);
                EXPECT_TRUE(found) << where << " missing " << rr;
            }
        }
    }
}

TEST_P(SolverTest, ExactDoubleRootTangentRay) {
    // (t - 0.5)^2 (t - 0.25) and (t - 0.5)^2 have exact double coefficients: p(0.5) = 0 exactly.
    auto c1 = test::BuildPolynomial({{0.5, 0.5, 0.25}, {}, 1});
    auto r1 = Solve(c1, 0, 1);
    ASSERT_EQ(r1.size(), 2u) << Describe(r1);
    EXPECT_NEAR(r1[0], 0.25, 1e-15);
    EXPECT_NEAR(r1[1], 0.5, kDoubleRootTol);
    auto c2 = test::BuildPolynomial({{0.5, 0.5}, {}, 1});
    auto r2 = Solve(c2, 0, 1);
    ASSERT_EQ(r2.size(), 1u) << Describe(r2);
    EXPECT_NEAR(r2[0], 0.5, kDoubleRootTol);
    // A clear miss: (t - 0.5)^2 + 1e-6 has no real root and must not invent one.
    std::vector<double> c3 = {0.25 + 1e-6, -1, 1};
    EXPECT_EQ(Solve(c3, 0, 1).size(), 0u);
}

TEST_P(SolverTest, NonFiniteAndDegenerateInput) {
    double nan = std::numeric_limits<double>::quiet_NaN(),
           inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(Solve({nan, 1, 1}, -10, 10).size(), 0u);
    EXPECT_EQ(Solve({-1, nan}, -10, 10).size(), 0u);
    EXPECT_EQ(Solve({-1, 0, inf}, -10, 10).size(), 0u);
    EXPECT_EQ(Solve({-0.25, 0, 1}, nan, 10).size(), 0u);
    EXPECT_FALSE(Solver().FirstRoot(std::vector<double>{nan, 1}, 0, 1).has_value());
    EXPECT_EQ(Solve({0, 0, 0}, -1, 1).size(), 0u);  // identically zero
    EXPECT_EQ(Solve({2}, -1, 1).size(), 0u);        // non-zero constant
    // An empty interval.
    EXPECT_EQ(Solve({-0.5, 1}, 1, 0).size(), 0u);
    // More coefficients than kMaxDegree + 1: refused, not overrun.
    EXPECT_EQ(Solve(std::vector<double>(40, 1.0), -1, 1).size(), 0u);
}

// Cubics and quartics whose roots cluster within 1e-4..1e-1 (some with a complex pair 1e-3 off the
// axis): every well-posed root (farther from its neighbours than 100 conditioning limits) found
// within 8 limits, nothing reported where |p| is beyond 8 eps sum |c_i||t|^i. Sturm, POV-Ray's
// baseline, may lose a root in a tight cluster (its floating-point remainder chain loses the
// count): it is allowed 0.1% misses, several times the rate measured on a larger run
// (docs/bench.md, "Measurements cited by the code").
TEST_P(SolverTest, ClusteredCubicsAndQuartics) {
    int total = 0, missed = 0, invented = 0;
    for (int i = 0; i < 3000; ++i) {
        uint64_t seed = 31000 + i;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(0, 1);
        Factors f;
        double base = u(rng);
        int degree = 3 + i % 2;
        for (int k = 0; k < degree; ++k)
            f.real.push_back(base + (u(rng) - 0.5) * std::pow(10.0, -1 - 3 * u(rng)));
        if (i % 3 == 0) {
            f.real.resize(2);
            f.complex.push_back({u(rng), 1e-3 * u(rng)});
        }
        auto c = test::BuildPolynomial(f);
        auto ref = test::ReferenceRoots(c, -1, 2);
        auto got = Solve(c, -1, 2);
        for (size_t j = 0; j < ref.size(); ++j) {
            double lim = test::ConditionLimit(c, ref[j]);
            auto near = [&](size_t k) {
                return std::abs(ref[k] - ref[j]) < 100 * (lim + test::ConditionLimit(c, ref[k]));
            };
            if ((j > 0 && near(j - 1)) || (j + 1 < ref.size() && near(j + 1))) continue;
            ++total;
            double best = 1e300;
            for (double g : got) best = std::min(best, std::abs(g - ref[j]));
            if (best > 8 * lim) {
                ++missed;
                if (GetParam() != "sturm")
                    ADD_FAILURE() << "seed " << seed << " root " << ref[j] << " limit " << lim
                                  << " got " << Describe(got);
            }
        }
        for (double g : got) {
            double pv = std::abs(double(test::EvalQ(c, g))), noise = 0, pw = 1;
            for (double ci : c) {
                noise += std::abs(ci) * pw;
                pw *= std::abs(g);
            }
            if (pv > 8 * std::numeric_limits<double>::epsilon() * noise) {
                ++invented;
                ADD_FAILURE() << "seed " << seed << " invented " << g;
            }
        }
        if (HasFailure() && (missed > 10 || invented > 10)) break;
    }
    EXPECT_GT(total, 7000);
    EXPECT_LE(missed, GetParam() == "sturm" ? total / 1000 : 0) << "of " << total;
    EXPECT_EQ(invented, 0);
}

TEST_P(SolverTest, WideIntervalLikePovRay) {
    // POV-Ray's fixed bracket [0, 1e7]: slower, but it must stay accurate.
    for (int degree = 2; degree <= 8; ++degree) {
        uint64_t seed = 19000 + degree;
        std::mt19937_64 rng(seed);
        Factors f;
        f.real = RandomRoots(rng, degree, 0.1, 5, 0.3);
        f.complex.push_back({1, 0.5});
        auto c = test::BuildPolynomial(f);
        CheckSimpleRoots(*this, Solver(), c, f.real, 0, 1e7, "seed " + std::to_string(seed));
    }
}

TEST_P(SolverTest, InfiniteIntervalsAreClippedToTheRootBound) {
    double inf = std::numeric_limits<double>::infinity();
    std::vector<double> c = {1, -2.5, 1};  // (t - 0.5)(t - 2)
    auto r = Solve(c, 0, inf);
    ASSERT_EQ(r.size(), 2u) << Describe(r);
    EXPECT_NEAR(r[0], 0.5, 1e-15);
    EXPECT_NEAR(r[1], 2, 1e-15);
    auto q = Solve({-6, 11, -6, 1}, -inf, inf);  // (t - 1)(t - 2)(t - 3)
    ASSERT_EQ(q.size(), 3u) << Describe(q);
    EXPECT_NEAR(q[0], 1, 1e-14);
    EXPECT_NEAR(q[2], 3, 1e-14);
}

TEST_P(SolverTest, NegligibleLeadingCoefficientsLowerTheDegree) {
    // (t - 0.5)(t - 2) plus a leading term far below the others' rounding noise on [0, 10]: a ray
    // parallel to a cylinder's axis.
    for (double lead : {0.0, 1e-22, -1e-20}) {
        std::vector<double> c = {1, -2.5, 1, lead, lead};
        auto r = Solve(c, 0, 10);
        ASSERT_EQ(r.size(), 2u) << "lead " << lead << " got " << Describe(r);
        EXPECT_NEAR(r[0], 0.5, 1e-14);
        EXPECT_NEAR(r[1], 2, 1e-14);
    }
    // A linear polynomial stored as a quartic.
    auto r = Solve({-0.75, 1, 0, 0, 0}, 0, 1);
    ASSERT_EQ(r.size(), 1u);
    EXPECT_DOUBLE_EQ(r[0], 0.75);
}

TEST_P(SolverTest, HighDegreesUpTo32) {
    for (int degree : {17, 20, 24, 32}) {
        // (t - 0.5)(t - 1.5) (t^2 + 1)^k (t - 3)^(0 or 1): well-conditioned real roots, far complex
        // ones.
        Factors f;
        f.real = {0.5, 1.5};
        if (degree % 2) f.real.push_back(3);
        for (int i = 0; i < (degree - int(f.real.size())) / 2; ++i) f.complex.push_back({0, 1});
        auto c = test::BuildPolynomial(f);
        ASSERT_EQ(int(c.size()) - 1, degree);
        CheckSimpleRoots(*this, Solver(), c, f.real, 0, 4, "degree " + std::to_string(degree));
    }
}

TEST_P(SolverTest, FirstRootMatchesSmallestRoot) {
    for (int trial = 0; trial < 200; ++trial) {
        uint64_t seed = 17000 + trial;
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        int degree = 1 + trial % 10;
        std::vector<double> c(degree + 1);
        for (double &x : c) x = u(rng);
        auto roots = Solve(c, -1, 1);
        auto first = Solver().FirstRoot(c, -1, 1);
        ASSERT_EQ(first.has_value(), !roots.empty()) << "seed " << seed;
        if (first) {
            EXPECT_NEAR(*first, roots[0], 1e-12 * std::max(1.0, std::abs(roots[0])))
                << "seed " << seed;
        }
        // Every reported root is a root: p changes sign nearby or is within its noise there.
        for (double r : roots) {
            double h = 1e-9;
            test::Quad pa = test::EvalQ(c, r - h), pb = test::EvalQ(c, r + h),
                       pr = test::EvalQ(c, r);
            bool ok = (pa < 0) != (pb < 0) || std::abs(double(pr)) < 1e-12;
            EXPECT_TRUE(ok) << "seed " << seed << " invented root " << r;
        }
        // Ascending and distinct.
        for (size_t i = 1; i < roots.size(); ++i)
            EXPECT_LT(roots[i - 1], roots[i]) << "seed " << seed;
    }
}

TEST_P(SolverTest, CountsCallsInStats) {
    const RootSolver &s = Solver();
    uint64_t before = ThreadStats().solverCalls[s.Id()];
    std::vector<double> c = {-0.25, 0, 1, 0.1, 0.3};
    double roots[4];
    s.Roots(c, -1, 1, roots);
    s.FirstRoot(c, -1, 1);
    EXPECT_EQ(ThreadStats().solverCalls[s.Id()], before + 2);
}

// Torus (R = 1, r = 0.25) ray quartic, origin moved along the ray to the bounding sphere's entry
// (what the torus shape does); interval = the bounding-sphere chord.
struct RayQuartic {
    std::vector<double> coef;
    double tMax;
};
RayQuartic TorusRay(const double o[3], const double target[3]) {
    constexpr double R = 1, r = 0.25, K = R * R + r * r, Rb = R + r;
    double d[3] = {target[0] - o[0], target[1] - o[1], target[2] - o[2]};
    double l = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (double &x : d) x /= l;
    double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
    double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - Rb * Rb;
    double disc = b * b - c;
    if (disc <= 0) return {{}, 0};
    double half = std::sqrt(disc), t0 = -b - half;
    double p[3] = {o[0] + t0 * d[0], o[1] + t0 * d[1], o[2] + t0 * d[2]};
    double B = 2 * (p[0] * d[0] + p[1] * d[1] + p[2] * d[2]);
    double C = p[0] * p[0] + p[1] * p[1] + p[2] * p[2] - K;
    return {{C * C + 4 * R * R * (p[1] * p[1] - r * r), 2 * B * C + 8 * R * R * p[1] * d[1],
             B * B + 2 * C + 4 * R * R * d[1] * d[1], 2 * B, 1},
            2 * half};
}

// Rays aimed within 1e-9..1e-5 of the torus silhouette (outer equator, top and bottom circles,
// inner equator) from cameras at distance 5 and 100: no root farther than 1e-6 from every other
// root of the reference may be lost, and every reported root must be a reference root or a touch
// (|p| within a few Horner error bounds there).
TEST_P(SolverTest, GrazingTorusRaysNeitherLoseNorInvent) {
    int lost = 0, invented = 0, rays = 0;
    for (double dist : {5.0, 100.0}) {
        for (int trial = 0; trial < 1500; ++trial) {
            uint64_t seed = 21000 + trial + (dist > 50 ? 100000 : 0);
            std::mt19937_64 rng(seed);
            std::uniform_real_distribution<double> u(-1, 1), ang(0, 2 * M_PI);
            double az = ang(rng), el = 0.6 * u(rng);
            double o[3] = {dist * std::cos(el) * std::cos(az), dist * std::sin(el),
                           dist * std::cos(el) * std::sin(az)};
            double th = ang(rng), eps = std::pow(10.0, -9 + 4 * (u(rng) + 1) / 2) * u(rng);
            int kind = trial % 4;
            double rad = kind == 0 ? 1.25 : kind == 3 ? 0.75 : 1.0;
            double y = kind == 1 ? 0.25 : kind == 2 ? -0.25 : 0.0;
            // Silhouette points: nudge the target off the surface perpendicular to the view.
            double target[3] = {(rad + eps) * std::cos(th), y + eps, (rad + eps) * std::sin(th)};
            RayQuartic q = TorusRay(o, target);
            if (q.coef.empty()) continue;
            ++rays;
            auto ref = test::ReferenceRoots(q.coef, 0, q.tMax);
            auto got = Solve(q.coef, 0, q.tMax);
            std::string where =
                "seed " + std::to_string(seed) + " ref " + Describe(ref) + " got " + Describe(got);
            for (size_t i = 0; i < ref.size(); ++i) {
                bool isolated = (i == 0 || ref[i] - ref[i - 1] > 1e-6) &&
                                (i + 1 == ref.size() || ref[i + 1] - ref[i] > 1e-6);
                if (!isolated) continue;
                bool found = false;
                for (double g : got) found = found || std::abs(g - ref[i]) <= 1e-9;
                if (!found) {
                    ++lost;
                    ADD_FAILURE() << "lost " << ref[i] << " " << where;
                }
            }
            Polynomial P(std::span<const double>(q.coef));
            // A root within rounding outside an end may be reported at that end.
            auto wide = test::ReferenceRoots(q.coef, -1e-12, q.tMax + 1e-12);
            for (double g : got) {
                bool match = false;
                for (double r : wide) match = match || std::abs(g - r) <= 1e-6;
                if (!match && std::abs(P(g)) > 4 * P.EvalErrorBound(g)) {
                    ++invented;
                    ADD_FAILURE() << "invented " << g << " " << where;
                }
            }
            if (lost + invented > 5) return;
        }
    }
    EXPECT_GT(rays, 2000);
}

std::string ParamName(const ::testing::TestParamInfo<std::string_view> &info) {
    std::string s(info.param);
    std::replace(s.begin(), s.end(), '-', '_');
    return s;
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, SolverTest, ::testing::ValuesIn(RootSolverNames()), ParamName);

TEST(SolverRegistry, NamesIdsAndLookup) {
    auto names = RootSolverNames();
    ASSERT_GE(names.size(), 5u);
    EXPECT_EQ(names[0], "auto");
    for (const char *n : {"auto", "closed-form", "laguerre", "sturm", "newton-bisection"})
        EXPECT_NE(FindRootSolver(n), nullptr) << n;
    for (size_t i = 0; i < names.size(); ++i) {
        EXPECT_EQ(FindRootSolver(names[i])->Id(), int(i));
        EXPECT_EQ(FindRootSolver(names[i])->Name(), names[i]);
    }
    EXPECT_LE(int(names.size()), kMaxSolvers);
    EXPECT_EQ(FindRootSolver("no-such-solver"), nullptr);
    EXPECT_EQ(&GetRootSolver("sturm"), FindRootSolver("sturm"));
}

}  // namespace
}  // namespace zs
