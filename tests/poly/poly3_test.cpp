#include "core/poly/poly3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace zs {
namespace {

Poly3 Parse(std::string_view s) {
    auto r = ParsePolyExpression(s);
    if (auto *e = std::get_if<PolyParseError>(&r)) {
        ADD_FAILURE() << "parse of '" << s << "' failed at " << e->offset << ": " << e->message;
        return Poly3();
    }
    return std::get<Poly3>(r);
}

PolyParseError ParseErr(std::string_view s) {
    auto r = ParsePolyExpression(s);
    if (auto *e = std::get_if<PolyParseError>(&r)) return *e;
    ADD_FAILURE() << "'" << s << "' parsed but should not";
    return {};
}

TEST(Poly3, MergesSortsAndDropsZeros) {
    Poly3 p({{0, 0, 0, 1},
             {1, 0, 0, 2},
             {0, 1, 1, 3},
             {1, 0, 0, -2},
             {0, 2, 0, 4},
             {4, 0, 0, 1},
             {0, 1, 1, 1}});
    std::vector<Monomial> expect = {{4, 0, 0, 1}, {0, 2, 0, 4}, {0, 1, 1, 4}, {0, 0, 0, 1}};
    EXPECT_EQ(p.Terms(), expect);
    EXPECT_EQ(p.Degree(), 4);
    EXPECT_EQ(Poly3().Degree(), 0);
}

TEST(Poly3, PovQuarticOrder) {
    // Every monomial of degree <= 4 in POV-Ray's order (descending lexicographic in (i, j, k)):
    // x⁴, x³y, x³z, x³, x²y², ...
    std::vector<Monomial> all;
    for (int i = 0; i <= 4; ++i)
        for (int j = 0; i + j <= 4; ++j)
            for (int k = 0; i + j + k <= 4; ++k) all.push_back({i, j, k, 1});
    Poly3 p(all);
    ASSERT_EQ(p.Terms().size(), 35u);
    const int expect[][3] = {{4, 0, 0}, {3, 1, 0}, {3, 0, 1}, {3, 0, 0}, {2, 2, 0}, {2, 1, 1},
                             {2, 1, 0}, {2, 0, 2}, {2, 0, 1}, {2, 0, 0}, {1, 3, 0}, {1, 2, 1}};
    for (int n = 0; n < 12; ++n) {
        EXPECT_EQ(p.Terms()[n].i, expect[n][0]) << n;
        EXPECT_EQ(p.Terms()[n].j, expect[n][1]) << n;
        EXPECT_EQ(p.Terms()[n].k, expect[n][2]) << n;
    }
    EXPECT_EQ(p.Terms().back(), (Monomial{0, 0, 0, 1}));
}

TEST(Poly3, EvalAndGradientAgainstFiniteDifferences) {
    Poly3 p = Parse("x^3 - 3*x*y^2 - z + 0.5*x^2*z^2 - 2");
    Point3 q(0.3, -0.7, 1.1);
    double expect = std::pow(0.3, 3) - 3 * 0.3 * 0.49 - 1.1 + 0.5 * 0.09 * 1.21 - 2;
    EXPECT_NEAR(p.Eval(q), expect, 1e-14);
    Vec3 g = p.Gradient(q);
    const double h = 1e-6;
    for (int a = 0; a < 3; ++a) {
        Point3 hi = q, lo = q;
        hi[a] += h;
        lo[a] -= h;
        EXPECT_NEAR(g[a], (p.Eval(hi) - p.Eval(lo)) / (2 * h), 1e-7) << a;
    }
}

TEST(Poly3, AlongRayMatchesEval) {
    const unsigned seed = 12345;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> e(0, 4);
    for (int trial = 0; trial < 200; ++trial) {
        std::vector<Monomial> terms;
        for (int n = 0; n < 12; ++n) terms.push_back({e(rng), e(rng), e(rng), u(rng)});
        Poly3 p(terms);
        Point3 o(u(rng), u(rng), u(rng));
        Vec3 d(u(rng), u(rng), u(rng));
        Polynomial r = p.AlongRay(o, d);
        EXPECT_EQ(r.Degree(), p.Degree());
        for (double t : {-1.3, -0.2, 0.0, 0.7, 1.9}) {
            double want = p.Eval(o + d * t);
            EXPECT_NEAR(r(t), want, 1e-11 * (1 + std::abs(want)))
                << "seed " << seed << " trial " << trial << " t " << t;
        }
    }
}

TEST(Poly3, ArithmeticAndPow) {
    Poly3 x = Parse("x"), y = Parse("y");
    Poly3 s = (x + y).Pow(3);
    Poly3 expect = Parse("x^3 + 3*x^2*y + 3*x*y^2 + y^3");
    EXPECT_EQ(s.Terms(), expect.Terms());
    EXPECT_TRUE((s - expect).Terms().empty());
    EXPECT_EQ((x * y).Terms(), (std::vector<Monomial>{{1, 1, 0, 1}}));
    EXPECT_EQ(x.Pow(0).Terms(), (std::vector<Monomial>{{0, 0, 0, 1}}));
    EXPECT_EQ((x + y).Pow(8).Degree(), 8);
    EXPECT_EQ((x + y).Pow(8).Terms().size(), 9u);
}

TEST(Poly3, ParsesNumbersAndPrecedence) {
    EXPECT_DOUBLE_EQ(Parse("1e-3").Eval({}), 1e-3);
    EXPECT_DOUBLE_EQ(Parse("2.5E+2").Eval({}), 250);
    EXPECT_DOUBLE_EQ(Parse(".5").Eval({}), 0.5);
    EXPECT_DOUBLE_EQ(Parse("-x^2").Eval({3, 0, 0}), -9);  // ^ binds tighter than unary minus
    EXPECT_DOUBLE_EQ(Parse("2*x^2 + 3*y").Eval({1, 2, 0}), 8);
    EXPECT_DOUBLE_EQ(Parse("(x + 1)^2 / 4").Eval({1, 0, 0}), 1);
    EXPECT_DOUBLE_EQ(Parse("x - y - z").Eval({1, 2, 3}), -4);  // left associative
    EXPECT_DOUBLE_EQ(Parse("x / 2 / 2").Eval({4, 0, 0}), 1);
    EXPECT_DOUBLE_EQ(Parse("--x").Eval({4, 0, 0}), 4);
    EXPECT_DOUBLE_EQ(Parse(" ( x*y*z ) ^ 0 ").Eval({4, 5, 6}), 1);
    EXPECT_EQ(Parse("x^16").Degree(), 16);
}

TEST(Poly3, ParseErrorsCarryOffsets) {
    struct Case {
        const char *text;
        size_t offset;
        const char *fragment;
    };
    const Case cases[] = {
        {"x +", 3, "got end of expression"},
        {"x + * y", 4, "got '*'"},
        {"2x", 1, "got 'x'"},
        {"x^y", 2, "expected a non-negative integer exponent"},
        {"x^-1", 2, "expected a non-negative integer exponent"},
        {"x^1.5", 2, "expected a non-negative integer exponent"},
        {"x / y", 4, "expected a constant divisor"},
        {"x / (1 - 1)", 4, "non-zero divisor"},
        {"(x + y", 6, "expected ')'"},
        {"x + w", 4, "got 'w'"},
        {"xy", 0, "got 'xy'"},
        {"1e", 1, "digits after the exponent"},
        {"x y", 2, "got 'y'"},
        {"x^2^3", 3, "'^'"},
        {"x^100", 2, "at most"},
        {"", 0, "got end of expression"},
    };
    for (const Case &c : cases) {
        PolyParseError e = ParseErr(c.text);
        EXPECT_EQ(e.offset, c.offset) << c.text << ": " << e.message;
        EXPECT_NE(e.message.find(c.fragment), std::string::npos) << c.text << ": " << e.message;
        EXPECT_NE(e.message.find("expected"), std::string::npos) << c.text << ": " << e.message;
    }
}

}  // namespace
}  // namespace zs
