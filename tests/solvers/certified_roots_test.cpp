// The certified reference (core/solvers/certified_roots.h, solver "reference"): exact known roots,
// ill-conditioned ray quartics, ties and interval ends, and random polynomials checked
// independently with MPFR at 2000 bits (a floating-point Sturm count and the sign change across
// each reported root's rounding cell). Also: no solver reports an interval end that is no root.
#include "core/solvers/certified_roots.h"

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/math/stats.h"
#include "core/poly/polynomial.h"
#include "core/solvers/root_solver.h"
#include "tests/hardcases/hardcase_util.h"
#include "tests/solvers/mpfr_util.h"

namespace zs {
namespace {

using namespace test;

std::vector<double> Certified(const std::vector<double> &c, double a, double b) {
    std::vector<double> r;
    EXPECT_EQ(CertifiedRoots(c, a, b, r), CertifiedStatus::kOk) << test::Coefs(c);
    return r;
}

// Independent check of a certified answer on a square-free polynomial: the count equals the MPFR
// Sturm count over the rounding cells of [a, b], and p changes sign across each reported root's
// cell (a root inside it). Returns the number of roots.
int CheckIndependently(const std::vector<double> &c, double a, double b, const std::string &where) {
    std::vector<double> got = Certified(c, a, b);
    MpPoly p = ToMp(c);
    std::vector<MpPoly> seq = MpSturm(p);
    int count = Variations(seq, CellLow(a)) - Variations(seq, CellHigh(b));
    EXPECT_EQ(int(got.size()), count)
        << where << " got" << test::Coefs(got) << "\ncoef" << test::Coefs(c);
    for (size_t i = 0; i < got.size(); ++i) {
        int lo = SignAt(p, CellLow(got[i])), hi = SignAt(p, CellHigh(got[i]));
        EXPECT_TRUE(lo * hi < 0 || SignAt(p, Mp(got[i])) == 0)
            << where << " no sign change across the cell of " << got[i] << test::Coefs(c);
        if (i > 0) EXPECT_LT(got[i - 1], got[i]) << where;
    }
    return count;
}

// Regression case: a torus seen from 1e4 units. The double polynomial has two real roots in
// [9998, 10002] (90-digit arithmetic); p stays within its rounding noise between them, which
// misleads any confirmation in plain double precision.
const std::vector<double> kTorus1e4 = {0x1.1c37931e5653cp+53, -0x1.d1a949b1c4343p+41,
                                       0x1.1e1a2fd5dc70ep+29, -0x1.387fffeaa1c76p+15, 0x1p+0};
constexpr double kTorusRoots[2] = {9998.927135331172, 10001.110489947318};

TEST(CertifiedRoots, TorusSeenFrom1e4IsExact) {
    std::vector<double> r = Certified(kTorus1e4, 9998, 10002);
    ASSERT_EQ(r.size(), 2u) << test::Coefs(r);
    for (int i = 0; i < 2; ++i) {
        // The 17 digits of the 90-digit roots, and the exact cell check.
        EXPECT_LE(std::abs(r[i] - kTorusRoots[i]), 0x1p-39) << r[i];
    }
    EXPECT_EQ(CheckIndependently(kTorus1e4, 9998, 10002, "torus 1e4"), 2);
    // The reference solver answers the same.
    double out[8];
    ASSERT_EQ(GetRootSolver("reference").Roots(kTorus1e4, 9998, 10002, out), 2);
    EXPECT_EQ(out[0], r[0]);
    EXPECT_EQ(out[1], r[1]);
}

// No solver reports an end of [9998, 10002] (p is within its plain evaluation noise there, but
// neither vanishes nor crosses). newton-bisection decides the signs inside the noise by
// compensated Horner and finds both roots; the solvers that confirm candidates in double
// precision (ConfirmRoots: closed-form, laguerre, sturm, auto at degree 4) see one root between
// them, which is what double evaluation can tell (p stays within its noise all along).
TEST(CertifiedRoots, EverySolverOnTheTorusSeenFrom1e4) {
    for (std::string_view name : RootSolverNames()) {
        double out[8];
        int n = GetRootSolver(name).Roots(kTorus1e4, 9998, 10002, out);
        std::string got = std::string(name) + test::Coefs({out, out + std::max(n, 0)});
        EXPECT_GE(n, 1) << got;
        EXPECT_LE(n, 2) << got;
        for (int i = 0; i < n; ++i) {
            EXPECT_NE(out[i], 9998.0) << got << ": an end is no root";
            EXPECT_NE(out[i], 10002.0) << got << ": an end is no root";
            EXPECT_GE(out[i], kTorusRoots[0] - 1e-3) << got;
            EXPECT_LE(out[i], kTorusRoots[1] + 1e-3) << got;
        }
        if (name == "newton-bisection" || name == "reference") {
            ASSERT_EQ(n, 2) << got;
            for (int i = 0; i < 2; ++i) EXPECT_NEAR(out[i], kTorusRoots[i], 1e-9) << got;
        }
        std::optional<double> f = GetRootSolver(name).FirstRoot(kTorus1e4, 9998, 10002);
        ASSERT_TRUE(f.has_value()) << name;
        EXPECT_NE(*f, 9998.0) << name;
        EXPECT_GE(*f, kTorusRoots[0] - 1e-3) << name;
        EXPECT_LE(*f, kTorusRoots[1] + 1e-3) << name;
        if (name == "newton-bisection" || name == "reference") EXPECT_EQ(*f, out[0]) << name;
    }
}

// Exact polynomial prod (2^k t - a_i) from integers (each coefficient must fit a double), scaled.
std::vector<double> FromDyadicRoots(const std::vector<int64_t> &num, int k) {
    std::vector<__int128> c{1};
    for (int64_t a : num) {
        std::vector<__int128> r(c.size() + 1, 0);
        for (size_t i = 0; i < c.size(); ++i) {
            r[i + 1] += c[i] * (__int128(1) << k);
            r[i] -= c[i] * a;
        }
        c = r;
    }
    std::vector<double> out;
    for (__int128 x : c) {
        double d = double(x);
        EXPECT_EQ(__int128(d), x) << "coefficient not exact";
        out.push_back(d);
    }
    return out;
}

TEST(CertifiedRoots, ExactDyadicRootsWithMultiplicities) {
    // Roots a / 2^k, multiplicities 1..4: each distinct root exactly, once.
    struct Case {
        std::vector<int64_t> num;
        int k;
    };
    const Case cases[] = {
        {{4, 4, 2, 7}, 3},                   // (t - 1/2)^2 (t - 1/4)(t - 7/8)
        {{4, 4, 4, 1}, 3},                   // triple root
        {{3, 3, 3, 3, 5}, 3},                // quadruple root
        {{-5, -5, 1, 1, 1, 6, 6, 6, 6}, 3},  // multiplicities 2, 3, 4
        {{1, 2, 3, 4, 5, 6, 7}, 3},          // seven simple roots
        {{0, 0, 0, 9}, 4},                   // a triple root at 0
    };
    for (const Case &cs : cases) {
        std::vector<double> c = FromDyadicRoots(cs.num, cs.k);
        std::vector<double> expected;
        for (int64_t a : cs.num) expected.push_back(std::ldexp(double(a), -cs.k));
        std::sort(expected.begin(), expected.end());
        expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
        EXPECT_EQ(Certified(c, -1, 1), expected) << test::Coefs(c);
        // Also over an infinite interval (clipped to the root bound).
        EXPECT_EQ(Certified(c, -INFINITY, INFINITY), expected) << test::Coefs(c);
    }
}

TEST(CertifiedRoots, ClustersAnUlpApart) {
    // (t - 1)(t - (1 + 2^-51)): roots 2 ulps apart; (t - (1 - 2^-52))(t - 1) likewise below 1.
    EXPECT_EQ(Certified({1 + 0x1p-51, -(2 + 0x1p-51), 1}, 0, 2),
              (std::vector<double>{1, 1 + 0x1p-51}));
    EXPECT_EQ(Certified({1 - 0x1p-52, -(2 - 0x1p-52), 1}, 0, 2),
              (std::vector<double>{1 - 0x1p-52, 1}));
    // A double root beside a simple one: (t - 1)^2 (t - 1.5).
    std::vector<double> c = FromDyadicRoots({4, 4, 6}, 2);  // (t-1)^2 (t-1.5), exact
    EXPECT_EQ(Certified(c, 0, 2), (std::vector<double>{1, 1.5}));
    // t (t - 2^-1074): the two smallest doubles, one ulp apart.
    EXPECT_EQ(Certified({0, -0x1p-1074, 1}, -1, 1), (std::vector<double>{0, 0x1p-1074}));
}

TEST(CertifiedRoots, RootsAtAndJustOutsideTheEnds) {
    std::vector<double> c = FromDyadicRoots({1, 2, 3}, 2);  // roots 1/4, 1/2, 3/4
    EXPECT_EQ(Certified(c, 0.25, 0.75), (std::vector<double>{0.25, 0.5, 0.75}));
    EXPECT_EQ(Certified(c, std::nextafter(0.25, 1), std::nextafter(0.75, 0)),
              (std::vector<double>{0.5}));
    EXPECT_EQ(Certified(c, 0.5, 0.5), (std::vector<double>{0.5}));
    // Roots at midpoints between doubles round to the even one: 2t - 2^-1074 has its root at
    // 2^-1075, which rounds to 0; 2t - 3 2^-1074 at 1.5 2^-1074, which rounds to 2^-1073.
    EXPECT_EQ(Certified({-0x1p-1074, 2}, 0, 1), (std::vector<double>{0}));
    EXPECT_EQ(Certified({-0x1p-1074, 2}, 0x1p-1074, 1), (std::vector<double>{}));
    // A root half an ulp outside an end that rounds to it counts.
    EXPECT_EQ(Certified({-0x1p-1074, 2}, -1, 0), (std::vector<double>{0}));
    EXPECT_EQ(Certified({-3 * 0x1p-1074, 2}, 0, 1), (std::vector<double>{0x1p-1073}));
    EXPECT_EQ(Certified({-5 * 0x1p-1074, 2}, 0, 1), (std::vector<double>{0x1p-1073}));
    EXPECT_EQ(Certified({-3 * 0x1p-1074, 2}, 0, 0x1p-1074), (std::vector<double>{}));
}

TEST(CertifiedRoots, ComplexPairsAndTangentsAreNoRoots) {
    // (t - 0.5)^2 + 2^-60: a tangent ray's quadratic with a complex pair (exact coefficients).
    EXPECT_EQ(Certified({0.25 + 0x1p-50, -1, 1}, 0, 1), (std::vector<double>{}));
    // (t - 0.5)^2 - 2^-50: two real roots 2^-25 either side.
    EXPECT_EQ(Certified({0.25 - 0x1p-50, -1, 1}, 0, 1),
              (std::vector<double>{0.5 - 0x1p-25, 0.5 + 0x1p-25}));
    // (t - 0.5)^2 exactly: one (double) root.
    EXPECT_EQ(Certified({0.25, -1, 1}, 0, 1), (std::vector<double>{0.5}));
}

TEST(CertifiedRoots, RandomPolynomialsCheckedWithMpfr) {
    const uint64_t seed = 12003;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
    int total = 0;
    for (int trial = 0; trial < 300; ++trial) {
        int degree = 1 + trial % 16;
        std::vector<double> c(degree + 1);
        if (trial % 2 == 0) {
            // Random coefficients, magnitudes spread over 2^+-10.
            for (double &x : c) x = u(rng) * std::ldexp(1.0, int(20 * u01(rng)) - 10);
        } else {
            // Many real roots: prod (t - r_i) rounded to double.
            std::vector<__float128> q{1};
            for (int k = 0; k < degree; ++k) {
                __float128 r = u01(rng);
                std::vector<__float128> n(q.size() + 1, 0);
                for (size_t i = 0; i < q.size(); ++i) {
                    n[i + 1] += q[i];
                    n[i] -= q[i] * r;
                }
                q = n;
            }
            for (int i = 0; i <= degree; ++i) c[i] = double(q[i]);
        }
        total += CheckIndependently(
            c, -2, 2, "seed " + std::to_string(seed) + " trial " + std::to_string(trial));
    }
    EXPECT_GT(total, 600);
}

// Exact roots at every magnitude: p(t) = 2^k prod (t - a_j 2^m) with small integers a_j, for
// coefficient scales 2^k from the subnormal range to near the largest double and root scales 2^m
// from 2^-1000 to 2^1000. Every coefficient is exact (checked), so the roots are exactly the
// a_j 2^m, and the certified answer must be them, bit for bit.
TEST(CertifiedRoots, ExactRootsAtEveryMagnitude) {
    const std::vector<std::vector<int64_t>> rootSets = {
        {1}, {-3, 5}, {1, 2, 3}, {-7, -1, 2, 9}, {3, 3, 5}, {-5, 1, 2, 4, 6, 11}};
    int cases = 0, subnormalCases = 0;
    for (const std::vector<int64_t> &a : rootSets) {
        const int n = int(a.size());
        // e_k(a): the integer coefficients of prod (t - a_j), highest first.
        std::vector<int64_t> e{1};
        for (int64_t r : a) {
            std::vector<int64_t> next(e.size() + 1, 0);
            for (size_t i = 0; i < e.size(); ++i) {
                next[i] += e[i];
                next[i + 1] -= e[i] * r;
            }
            e = next;
        }
        for (int m = -1000; m <= 1000; m += 125) {
            for (int k = -1074; k <= 1020; k += 97) {
                // c_i (of t^i) = 2^k 2^(m (n - i)) e_(n - i).
                std::vector<double> c(n + 1);
                bool exact = true;
                for (int i = 0; i <= n; ++i) {
                    const int64_t v = e[n - i];
                    const long shift = long(k) + long(m) * (n - i);
                    if (v == 0) continue;
                    if (shift > 1023 - 8 || shift < -1074 - 60) {
                        exact = false;
                        break;
                    }
                    c[i] = std::ldexp(double(v), int(shift));
                    exact = exact && std::ldexp(c[i], int(-shift)) == double(v);
                }
                if (!exact) continue;
                std::vector<double> expected;
                for (int64_t r : a) expected.push_back(std::ldexp(double(r), m));
                std::sort(expected.begin(), expected.end());
                expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
                ASSERT_EQ(Certified(c, -INFINITY, INFINITY), expected)
                    << "k " << k << " m " << m << test::Coefs(c);
                ++cases;
                for (double ci : c)
                    subnormalCases += ci != 0 && std::fpclassify(ci) == FP_SUBNORMAL;
            }
        }
    }
    EXPECT_GT(cases, 300);
    EXPECT_GT(subnormalCases, 20);
}

// The fuzz finding of 2026-12-22 (tests/fuzz/regressions/fuzz_solvers/reference-subnormal-
// coefficients): every coefficient subnormal. The reference reported -1127.0579427083333; the
// root is -1127.0578638619252 (a sign change at 2000 bits across its rounding cell). The cause was
// the Horner bound's underflow term (horner_bound.h).
TEST(CertifiedRoots, SubnormalCoefficients) {
    const std::vector<double> c = {0, 0x0.0001ep-1022,      0x0.0000001p-1022, 0x0.001p-1022, 0,
                                   0, 0x0.00000000003p-1022};
    const double a = -5134760262691840, b = 5.387939861461302e-304;
    EXPECT_EQ(Certified(c, a, b), (std::vector<double>{-1127.0578638619252, 0}));
    EXPECT_EQ(CheckIndependently(c, a, b, "subnormal coefficients"), 2);
}

TEST(CertifiedRoots, GivesUpPastItsCaps) {
    std::vector<double> r{1};
    // More coefficients than kMaxDegree + 1.
    EXPECT_EQ(CertifiedRoots(std::vector<double>(kMaxDegree + 2, 1.0), -1, 1, r),
              CertifiedStatus::kGaveUp);
    EXPECT_TRUE(r.empty());
    // Degree 32 with coefficients spread over 2^+-1000: the exact Sturm sequence outgrows its
    // cap; the reference solver then reports nothing and counts it.
    std::vector<double> c(kMaxDegree + 1);
    std::mt19937_64 rng(12004);
    std::uniform_real_distribution<double> u(-1, 1);
    for (size_t i = 0; i < c.size(); ++i) c[i] = u(rng) * std::ldexp(1.0, i % 2 ? 1000 : -1000);
    EXPECT_EQ(CertifiedRoots(c, -1, 1, r), CertifiedStatus::kGaveUp);
    uint64_t before = ThreadStats().referenceGaveUp;
    double out[kMaxDegree + 1];
    EXPECT_EQ(GetRootSolver("reference").Roots(c, -1, 1, out), 0);
    EXPECT_EQ(ThreadStats().referenceGaveUp, before + 1);
}

TEST(CertifiedRoots, DegenerateInput) {
    std::vector<double> r;
    EXPECT_EQ(CertifiedRoots(std::vector<double>{NAN, 1}, -1, 1, r), CertifiedStatus::kOk);
    EXPECT_TRUE(r.empty());
    EXPECT_EQ(Certified({0, 0, 0}, -1, 1), (std::vector<double>{}));
    EXPECT_EQ(Certified({2}, -1, 1), (std::vector<double>{}));
    EXPECT_EQ(Certified({-0.5, 1}, 1, 0), (std::vector<double>{}));
    EXPECT_EQ(Certified({-0.5, 1, 0, 0}, 0, 1), (std::vector<double>{0.5}));  // zero leading terms
    // A tiny leading coefficient is exact too: 1e-300 t^2 + t - 0.5 has a root near 0.5 and one
    // near -1e300.
    std::vector<double> t = Certified({-0.5, 1, 1e-300}, -INFINITY, INFINITY);
    ASSERT_EQ(t.size(), 2u) << test::Coefs(t);
    EXPECT_EQ(t[1], 0.5);
    EXPECT_NEAR(t[0], -1e300, 1e285);
}

}  // namespace
}  // namespace zs
