// Hard polynomials for every registered solver: double and triple roots, tangent (rounded double)
// roots, clusters, degrees 8-16, coefficients spanning 1e±12, negligible leading coefficients.
// Each asserts accuracy against the __float128 reference of the same double coefficients.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/hardcases/hardcase_util.h"

namespace zs {
namespace {

using test::CheckSound;
using test::Coefs;
using test::Factors;

class PolyHardCase : public testing::TestWithParam<std::string> {
  protected:
    const RootSolver &S() const { return GetRootSolver(GetParam()); }
    int Roots(const std::vector<double> &c, double a, double b, double *out) const {
        return S().Roots(c, a, b, std::span<double>(out, kMaxDegree + 1));
    }
    // Sound (nothing lost, nothing invented) with matched roots within `factor` x the limit.
    void ExpectSound(const std::vector<double> &c, double a, double b, double factor,
                     const std::string &what, double floorRelative = 0) const {
        test::SoundReport r = CheckSound(S(), c, a, b, factor, 64, floorRelative);
        EXPECT_EQ(r.lost, 0) << what << ":" << r.detail << "\ncoefficients" << Coefs(c);
        EXPECT_EQ(r.invented, 0) << what << ":" << r.detail << "\ncoefficients" << Coefs(c);
    }
};

// (t - 0.5)^2 (t - 0.25)(t - 0.875): dyadic roots, so the coefficients are exact. The double root
// is reported once, to sqrt(eps) (its conditioning), the simple ones to a few ulps.
TEST_P(PolyHardCase, ExactDoubleRoot) {
    ZS_SKIP_KNOWN_FAILURE();
    std::vector<double> c = test::BuildPolynomial({{0.5, 0.5, 0.25, 0.875}, {}, 1});
    double r[kMaxDegree + 1];
    int n = Roots(c, 0, 1, r);
    ASSERT_EQ(n, 3) << Coefs(c);
    EXPECT_NEAR(r[0], 0.25, 1e-14);
    EXPECT_NEAR(r[1], 0.5, 1e-7);
    EXPECT_NEAR(r[2], 0.875, 1e-14);
    // Alone in its interval.
    n = Roots(c, 0.4, 0.6, r);
    ASSERT_EQ(n, 1);
    EXPECT_NEAR(r[0], 0.5, 1e-7);
    // First root stops at the simple root before it, then finds the double root past it.
    std::optional<double> f = S().FirstRoot(c, 0.3, 1);
    ASSERT_TRUE(f);
    EXPECT_NEAR(*f, 0.5, 1e-7);
}

// (t - 0.5)^3 (t - 0.125): a triple root crosses zero, so it must not vanish; every root reported
// near it lies within eps^(1/3) (its conditioning).
TEST_P(PolyHardCase, ExactTripleRoot) {
    ZS_SKIP_KNOWN_FAILURE();
    std::vector<double> c = test::BuildPolynomial({{0.5, 0.5, 0.5, 0.125}, {}, 1});
    double r[kMaxDegree + 1];
    int n = Roots(c, 0, 1, r);
    ASSERT_GE(n, 2) << Coefs(c);
    ASSERT_LE(n, 4);
    EXPECT_NEAR(r[0], 0.125, 1e-14);
    for (int i = 1; i < n; ++i) EXPECT_NEAR(r[i], 0.5, 2e-5) << i;
}

// Tangent rays: (t - a)^2 (t - b)(t - c) with random a, b, c, rounded to double. Near a the
// rounded polynomial has two close roots or none; whatever the solver reports there lies within
// 4 sqrt(noise / |q(a)|), q = (t - b)(t - c), and b, c are found to 16x their limit.
TEST_P(PolyHardCase, TangentDoubleRoots) {
    ZS_SKIP_KNOWN_FAILURE();
    const uint64_t seed = 4001;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    int trials = 0;
    while (trials < 300) {
        double a = u(rng), b = u(rng), cc = u(rng);
        if (std::abs(a - b) < 0.1 || std::abs(a - cc) < 0.1 || std::abs(b - cc) < 0.1) continue;
        ++trials;
        SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trials));
        std::vector<double> c = test::BuildPolynomial({{a, a, b, cc}, {}, 1});
        double q = std::abs((a - b) * (a - cc));
        double tol = 4 * std::sqrt(test::CoefficientNoise(c, a) / q) + 1e-15;
        double r[kMaxDegree + 1];
        int n = Roots(c, 0, 1, r);
        int nearA = 0;
        bool foundB = false, foundC = false;
        for (int i = 0; i < n; ++i) {
            if (std::abs(r[i] - a) < 0.05) {
                ++nearA;
                EXPECT_LE(std::abs(r[i] - a), tol) << "a = " << a << Coefs(c);
            } else if (std::abs(r[i] - b) <= 16 * test::ConditionLimit(c, b) + 1e-15) {
                foundB = true;
            } else if (std::abs(r[i] - cc) <= 16 * test::ConditionLimit(c, cc) + 1e-15) {
                foundC = true;
            } else {
                ADD_FAILURE() << "root " << r[i] << " is none of " << a << " " << b << " " << cc;
            }
        }
        EXPECT_LE(nearA, 2);
        EXPECT_TRUE(foundB && foundC) << "b = " << b << ", c = " << cc << Coefs(c);
    }
}

// Clusters of 4 and 6 roots of width 1e-2 and 1e-3 inside [0, 1].
TEST_P(PolyHardCase, ClusteredRoots) {
    ZS_SKIP_KNOWN_FAILURE();
    const uint64_t seed = 4002;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int degree : {4, 6})
        for (double width : {1e-2, 1e-3})
            for (int t = 0; t < 150; ++t) {
                double centre = 0.1 + 0.8 * u(rng);
                Factors f;
                for (int k = 0; k < degree; ++k) f.real.push_back(centre + width * (u(rng) - 0.5));
                std::vector<double> c = test::BuildPolynomial(f);
                ExpectSound(c, 0, 1, 16,
                            "seed " + std::to_string(seed) + " degree " + std::to_string(degree) +
                                " width " + std::to_string(width) + " trial " + std::to_string(t));
            }
}

// Degrees 8 to 16: random roots in [0, 1], and the evenly spaced (Wilkinson-like) k / n.
TEST_P(PolyHardCase, HighDegrees) {
    ZS_SKIP_KNOWN_FAILURE();
    const uint64_t seed = 4003;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int degree : {8, 12, 16}) {
        for (int t = 0; t < 40; ++t) {
            Factors f;
            for (int k = 0; k < degree; ++k) f.real.push_back(u(rng));
            ExpectSound(test::BuildPolynomial(f), 0, 1, 16,
                        "seed " + std::to_string(seed) + " degree " + std::to_string(degree) +
                            " trial " + std::to_string(t));
        }
        Factors even;
        for (int k = 1; k <= degree; ++k) even.real.push_back(double(k) / degree);
        ExpectSound(test::BuildPolynomial(even), 0, 1.05, 16,
                    "evenly spaced, degree " + std::to_string(degree));
    }
}

// Roots 1e-3 .. 1e3 (coefficients from 1 to 1e6), scaled by 1e-12 and 1e12: every root to 1e-12
// relative; and random coefficients c_i = ±10^U(-12, 12) on [-1e4, 1e4], sound to 16x the limit
// plus 1e-13 of the segment (1e-9: roots near 0 need not be found to their own relative precision).
TEST_P(PolyHardCase, CoefficientsSpanning1e12) {
    ZS_SKIP_KNOWN_FAILURE();
    for (double scale : {1e-12, 1.0, 1e12}) {
        const std::vector<double> roots = {1e-3, 0.1, 1, 10, 1e3};
        std::vector<double> c = test::BuildPolynomial({roots, {{2, 3}}, scale});
        double r[kMaxDegree + 1];
        int n = Roots(c, 0, 2e3, r);
        ASSERT_EQ(n, 5) << "scale " << scale << Coefs(c);
        for (int i = 0; i < n; ++i) EXPECT_NEAR(r[i], roots[i], 1e-12 * roots[i]) << scale;
    }
    const uint64_t seed = 4004;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    for (int t = 0; t < 200; ++t) {
        std::vector<double> c(7);
        for (double &x : c) x = (u(rng) < 0.5 ? -1 : 1) * std::pow(10.0, -12 + 24 * u(rng));
        ExpectSound(c, -1e4, 1e4, 16,
                    "seed " + std::to_string(seed) + " trial " + std::to_string(t), 1e-13);
    }
}

// A cubic with a leading t^4 term that is zero or negligible (a ray almost parallel to an axis
// of a quartic): the three roots in [0, 1] are found to 16x their limit, nothing else is.
TEST_P(PolyHardCase, NegligibleLeadingCoefficient) {
    ZS_SKIP_KNOWN_FAILURE();
    std::vector<double> cubic = test::BuildPolynomial({{0.2, 0.5, 0.7}, {}, 1});
    for (double lead : {0.0, 1e-300, 1e-30, 1e-18, 1e-12, 1e-6}) {
        std::vector<double> c = cubic;
        c.push_back(lead);
        test::SoundReport rep = CheckSound(S(), c, 0, 1, 16);
        EXPECT_EQ(rep.reference, 3) << lead;
        EXPECT_EQ(rep.lost, 0) << "lead " << lead << rep.detail;
        EXPECT_EQ(rep.invented, 0) << "lead " << lead << rep.detail;
        EXPECT_EQ(rep.reported, 3) << "lead " << lead << rep.detail;
    }
}

INSTANTIATE_TEST_SUITE_P(AllSolvers, PolyHardCase, testing::ValuesIn(test::AllSolverNames()),
                         [](const auto &info) {
                             std::string n = info.param;
                             for (char &ch : n)
                                 if (ch == '-') ch = '_';
                             return n;
                         });

}  // namespace
}  // namespace zs
