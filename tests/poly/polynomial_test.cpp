// Tests for core/poly/polynomial: arithmetic against hand-expanded products, evaluation against
// __float128, and the Horner running error bound (Higham 5.1) as a true bound.
#include "core/poly/polynomial.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace zs {
namespace {

using Quad = __float128;

Polynomial FromList(std::vector<double> c) { return Polynomial(std::span<const double>(c)); }

TEST(Polynomial, ConstructAndEvaluate) {
    Polynomial p = FromList({1, -3, 2});  // 1 - 3t + 2t^2 = (1 - t)(1 - 2t)
    EXPECT_EQ(p.Degree(), 2);
    EXPECT_EQ(p.Size(), 3);
    EXPECT_DOUBLE_EQ(p(0), 1);
    EXPECT_DOUBLE_EQ(p(1), 0);
    EXPECT_DOUBLE_EQ(p(0.5), 0);
    EXPECT_DOUBLE_EQ(p(2), 3);
    double v, d;
    p.EvalWithDerivative(2, &v, &d);
    EXPECT_DOUBLE_EQ(v, 3);
    EXPECT_DOUBLE_EQ(d, 5);  // -3 + 4t
    EXPECT_DOUBLE_EQ(Polynomial::Constant(4)(123), 4);
    EXPECT_DOUBLE_EQ(Polynomial::Linear(1, 2)(3), 7);
}

TEST(Polynomial, DerivativeTrimmedAndSetDegree) {
    Polynomial p = FromList({5, 0, 3, 0, 0});
    EXPECT_EQ(p.Trimmed().Degree(), 2);
    Polynomial d = p.Derivative();
    EXPECT_EQ(d.Degree(), 3);
    EXPECT_DOUBLE_EQ(d[0], 0);
    EXPECT_DOUBLE_EQ(d[1], 6);
    EXPECT_EQ(Polynomial::Constant(2).Derivative().Degree(), 0);
    EXPECT_DOUBLE_EQ(Polynomial::Constant(2).Derivative()[0], 0);
    EXPECT_EQ(FromList({0, 0, 0}).Trimmed().Degree(), 0);
    Polynomial q = FromList({1, 2});
    q.SetDegree(4);
    EXPECT_EQ(q.Degree(), 4);
    EXPECT_DOUBLE_EQ(q[3], 0);
    EXPECT_DOUBLE_EQ(q[4], 0);
    EXPECT_DOUBLE_EQ(q(2), 5);
}

TEST(Polynomial, ArithmeticMatchesExpansion) {
    Polynomial a = FromList({1, 2});      // 1 + 2t
    Polynomial b = FromList({-1, 0, 3});  // -1 + 3t^2
    Polynomial s = a + b, m = a * b, diff = a - b, sc = b * 2.0;
    EXPECT_EQ(s.Degree(), 2);
    EXPECT_DOUBLE_EQ(s[0], 0);
    EXPECT_DOUBLE_EQ(s[1], 2);
    EXPECT_DOUBLE_EQ(s[2], 3);
    EXPECT_DOUBLE_EQ(diff[0], 2);
    EXPECT_DOUBLE_EQ(diff[2], -3);
    // (1 + 2t)(-1 + 3t^2) = -1 - 2t + 3t^2 + 6t^3
    ASSERT_EQ(m.Degree(), 3);
    EXPECT_DOUBLE_EQ(m[0], -1);
    EXPECT_DOUBLE_EQ(m[1], -2);
    EXPECT_DOUBLE_EQ(m[2], 3);
    EXPECT_DOUBLE_EQ(m[3], 6);
    EXPECT_DOUBLE_EQ(sc[2], 6);
    // Addition of a lower degree polynomial keeps the higher coefficients.
    Polynomial t = b + Polynomial::Constant(1);
    EXPECT_DOUBLE_EQ(t[0], 0);
    EXPECT_DOUBLE_EQ(t[2], 3);
}

TEST(Polynomial, MulLinearAndDeflateAreInverse) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 100; ++trial) {
        Polynomial p = Polynomial::Constant(1);
        std::vector<double> roots;
        int n = 1 + trial % 8;
        for (int i = 0; i < n; ++i) {
            roots.push_back(u(rng));
            p.MulLinear(-roots.back(), 1);  // times (t - r)
        }
        ASSERT_EQ(p.Degree(), n);
        for (double r : roots) EXPECT_NEAR(p(r), 0, 1e-13) << "seed 42 trial " << trial;
        // Dividing by (t - r_last) gives the product of the others.
        Polynomial q = p.Deflate(roots.back());
        ASSERT_EQ(q.Degree(), n - 1);
        double x = u(rng);
        double expect = 1;
        for (int i = 0; i + 1 < n; ++i) expect *= x - roots[i];
        EXPECT_NEAR(q(x), expect, 1e-13) << "trial " << trial;
    }
    // MulLinear with a general (a + b t).
    Polynomial p = FromList({1, 1});
    p.MulLinear(2, 3);  // (1 + t)(2 + 3t) = 2 + 5t + 3t^2
    EXPECT_DOUBLE_EQ(p[0], 2);
    EXPECT_DOUBLE_EQ(p[1], 5);
    EXPECT_DOUBLE_EQ(p[2], 3);
}

TEST(Polynomial, EvalErrorBoundBoundsTheTrueError) {
    for (uint64_t seed = 0; seed < 200; ++seed) {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> u(-1, 1);
        int n = 1 + int(seed % 16);
        std::vector<double> c(n + 1);
        for (double &x : c) x = u(rng);
        Polynomial p = FromList(c);
        for (int k = 0; k < 20; ++k) {
            double t = 2 * u(rng);
            Quad exact = c[n];
            for (int i = n - 1; i >= 0; --i) exact = exact * t + c[i];
            double err = std::abs(double(Quad(p(t)) - exact));
            double bound = p.EvalErrorBound(t);
            EXPECT_LE(err, bound) << "seed " << seed << " t " << t;
            // And it is not vacuous: within a modest factor of sum |c_i| |t|^i eps.
            double s = 0, pw = 1;
            for (double ci : c) {
                s += std::abs(ci) * pw;
                pw *= std::abs(t);
            }
            EXPECT_LE(bound, 2 * n * s * std::numeric_limits<double>::epsilon()) << "seed " << seed;
        }
    }
}

TEST(Polynomial, HighDegreeStaysInline) {
    Polynomial p = Polynomial::Constant(1);
    for (int i = 0; i < kMaxDegree; ++i) p.MulLinear(-0.5, 1);  // (t - 0.5)^32
    EXPECT_EQ(p.Degree(), kMaxDegree);
    EXPECT_NEAR(p(1.5), 1.0, 1e-9);
    EXPECT_EQ(p.Coefs().size(), size_t(kMaxDegree + 1));
}

}  // namespace
}  // namespace zs
