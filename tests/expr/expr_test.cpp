#include "core/expr/expr.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace zs {
namespace {

ExprProgram P(const std::string &s, const std::map<std::string, double> &c = {}) {
    auto r = ParseExpression(s, c);
    if (auto *e = std::get_if<ExprError>(&r)) ADD_FAILURE() << s << ": " << e->message;
    return std::get<ExprProgram>(std::move(r));
}

ExprError E(const std::string &s) {
    auto r = ParseExpression(s);
    EXPECT_TRUE(std::holds_alternative<ExprError>(r)) << s;
    if (auto *e = std::get_if<ExprError>(&r)) return *e;
    return {};
}

// Functions the caller evaluates: called by name (a member after a dot), computed by the
// point evaluator only; over a box a call is the whole real line, so no enclosure is wrong.
TEST(ExprTest, CallsCallerFunctions) {
    struct Calls final : ExprCalls {
        double Call(int f, double x, double y, double z) const override {
            return f == 0 ? x + 2 * y + 3 * z : 10 * x - y;
        }
    } calls;
    auto r = ParseExpression("F(x, y, z) * 2 + G.red(z, 1, x) - sin(y)", {}, {"F", "G.red"});
    ASSERT_TRUE(std::holds_alternative<ExprProgram>(r)) << std::get<ExprError>(r).message;
    const ExprProgram &f = std::get<ExprProgram>(r);
    EXPECT_TRUE(f.CallsFunctions());
    EXPECT_FALSE(P("x + 1").CallsFunctions());
    const double x = 0.3, y = -0.7, z = 1.1;
    EXPECT_DOUBLE_EQ(f.Eval(x, y, z, &calls), (x + 2 * y + 3 * z) * 2 + (10 * z - 1) - std::sin(y));
    EXPECT_TRUE(std::isnan(f.Eval(x, y, z)));  // no evaluator given
    const Interval box = f.Eval(Interval(0, 1), Interval(0, 1), Interval(0, 1), &calls);
    EXPECT_TRUE(std::isinf(box.lo) && std::isinf(box.hi));
    EXPECT_FALSE(f.ToPoly());
    // POV-Ray's syntax: the member after the arguments, under the names the caller gives.
    EXPECT_EQ(f.ToPov(), "F(x, y, z)*2 + G(z, 1, x).red - sin(y)");
    const std::vector<std::string> names = {"zs_fn0", "zs_fn1.red"};
    EXPECT_EQ(f.ToPov(&names), "zs_fn0(x, y, z)*2 + zs_fn1(z, 1, x).red - sin(y)");
    // Three arguments, and only the names given.
    auto two = ParseExpression("F(x, y)", {}, {"F"});
    ASSERT_TRUE(std::holds_alternative<ExprError>(two));
    EXPECT_NE(std::get<ExprError>(two).message.find("takes 3 arguments"), std::string::npos);
    auto member = ParseExpression("G.green(x, y, z)", {}, {"G.red"});
    ASSERT_TRUE(std::holds_alternative<ExprError>(member));
    EXPECT_EQ(E("F(x, y, z)").message.find("unknown function 'F'"), 0u);
}

TEST(ExprTest, EvaluatesLikeTheFormula) {
    ExprProgram f =
        P("2*x^3 - pow(abs(y), 0.5) + select(z, sin(x), cos(y)) + min(x, y, z) + "
          "max(x, 2) / exp(y) - sqrt(x*x + 1) + k",
          {{"k", 0.25}});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-2, 2);
    for (int i = 0; i < 200; ++i) {
        double x = u(rng), y = u(rng), z = u(rng);
        double want = 2 * x * x * x - std::sqrt(std::abs(y)) + (z < 0 ? std::sin(x) : std::cos(y)) +
                      std::min({x, y, z}) + std::max(x, 2.0) / std::exp(y) - std::sqrt(x * x + 1) +
                      0.25;
        EXPECT_NEAR(f({x, y, z}), want, 1e-12 * (1 + std::abs(want))) << "seed 7, trial " << i;
    }
}

TEST(ExprTest, PrecedenceAndAssociativity) {
    EXPECT_DOUBLE_EQ(P("-x^2")({3, 0, 0}), -9);
    EXPECT_DOUBLE_EQ(P("2^3^2")({0, 0, 0}), 512);
    EXPECT_DOUBLE_EQ(P("1 - 2 - 3")({0, 0, 0}), -4);
    EXPECT_DOUBLE_EQ(P("8 / 2 / 2")({0, 0, 0}), 2);
    EXPECT_DOUBLE_EQ(P("1 + 2*3")({0, 0, 0}), 7);
}

TEST(ExprTest, ErrorsHaveOffsets) {
    ExprError e = E("x + foo(y)");
    EXPECT_EQ(e.offset, 4u);
    EXPECT_NE(e.message.find("unknown function 'foo'"), std::string::npos) << e.message;
    e = E("pow(x)");
    EXPECT_EQ(e.offset, 0u);
    EXPECT_NE(e.message.find("takes 2 arguments, got 1"), std::string::npos) << e.message;
    e = E("select(x, y)");
    EXPECT_NE(e.message.find("takes 3"), std::string::npos) << e.message;
    e = E("x + # y");
    EXPECT_EQ(e.offset, 4u);
    EXPECT_NE(e.message.find("'#'"), std::string::npos) << e.message;
    e = E("x + w");
    EXPECT_EQ(e.offset, 4u);
    EXPECT_NE(e.message.find("unknown name 'w'"), std::string::npos) << e.message;
    e = E("(x + y");
    EXPECT_EQ(e.offset, 6u);
    e = E("x y");
    EXPECT_EQ(e.offset, 2u);
    e = E("");
    EXPECT_EQ(e.offset, 0u);
}

TEST(ExprTest, DetectsPolynomials) {
    auto p = P("(x^2 + y^2 + z^2 - 1)^2 - 3*x*y/2").ToPoly();
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->Degree(), 4);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-2, 2);
    ExprProgram f = P("(x^2 + y^2 + z^2 - 1)^2 - 3*x*y/2");
    for (int i = 0; i < 50; ++i) {
        Point3 q(u(rng), u(rng), u(rng));
        EXPECT_NEAR(p->Eval(q), f(q), 1e-12 * (1 + std::abs(f(q))));
    }
    EXPECT_FALSE(P("x^2 + sin(y)").ToPoly().has_value());
    EXPECT_FALSE(P("x^0.5").ToPoly().has_value());
    EXPECT_FALSE(P("1/x").ToPoly().has_value());
    EXPECT_FALSE(P("abs(x)").ToPoly().has_value());
}

// Random expression trees over every operation; the interval result must enclose sampled values
// and the interval derivative the dual derivative.
std::string RandomExpr(std::mt19937 &rng, int depth) {
    std::uniform_int_distribution<int> pick(0, depth <= 0 ? 3 : 16);
    auto sub = [&] { return RandomExpr(rng, depth - 1); };
    switch (pick(rng)) {
        case 0:
            return "x";
        case 1:
            return "y";
        case 2:
            return "z";
        case 3:
            return std::to_string(std::uniform_real_distribution<double>(-2, 2)(rng));
        case 4:
            return "(" + sub() + " + " + sub() + ")";
        case 5:
            return "(" + sub() + " - " + sub() + ")";
        case 6:
            return "(" + sub() + " * " + sub() + ")";
        case 7:
            return "(" + sub() + " / (1 + abs(" + sub() + ")))";
        case 8:
            return "pow(abs(" + sub() + "), 0.7)";
        case 9:
            return "(" + sub() + ")^3";
        case 10:
            return "sqrt(abs(" + sub() + "))";
        case 11:
            return "sin(" + sub() + ")";
        case 12:
            return "cos(" + sub() + ")";
        case 13:
            return "exp(-abs(" + sub() + "))";
        case 14:
            return "min(" + sub() + ", " + sub() + ")";
        case 15:
            return "max(" + sub() + ", " + sub() + ")";
        default:
            return "select(" + sub() + ", " + sub() + ", " + sub() + ")";
    }
}

TEST(ExprTest, IntervalsEncloseSamples) {
    const unsigned seed = 12345;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2), w(0, 1);
    int checked = 0;
    for (int trial = 0; trial < 300; ++trial) {
        std::string text = RandomExpr(rng, 4);
        ExprProgram f = P(text);
        double x0 = u(rng), y0 = u(rng), z0 = u(rng);
        double hx = w(rng), hy = w(rng), hz = w(rng);
        Interval X(x0, x0 + hx), Y(y0, y0 + hy), Z(z0, z0 + hz);
        Interval v = f.Eval<Interval>(X, Y, Z);
        // Along a segment: x = x0 + s hx etc, s in [0, 1], derivative with respect to s.
        using DI = Dual<Interval>;
        Interval S(0, 1);
        DI dv = f.Eval<DI>({Interval(x0) + S * Interval(hx), Interval(hx)},
                           {Interval(y0) + S * Interval(hy), Interval(hy)},
                           {Interval(z0) + S * Interval(hz), Interval(hz)});
        for (int k = 0; k < 20; ++k) {
            double a = w(rng), b = w(rng), c = w(rng);
            double val = f({x0 + a * hx, y0 + b * hy, z0 + c * hz});
            if (!std::isfinite(val)) continue;
            ++checked;
            EXPECT_TRUE(v.Contains(val))
                << "seed " << seed << " trial " << trial << ": " << text << " = " << val
                << " not in [" << v.lo << ", " << v.hi << "]";
            double s = w(rng);
            using D = Dual<double>;
            D d = f.Eval<D>({x0 + s * hx, hx}, {y0 + s * hy, hy}, {z0 + s * hz, hz});
            if (std::isfinite(d.d) && std::isfinite(d.v)) {
                EXPECT_TRUE(dv.v.Contains(d.v)) << "seed " << seed << " trial " << trial;
                EXPECT_TRUE(dv.d.IsEmpty() || dv.d.Contains(d.d) || !std::isfinite(dv.d.Mag()) ||
                            std::abs(d.d) < 1e-300)
                    << "seed " << seed << " trial " << trial << ": " << text << " d = " << d.d
                    << " not in [" << dv.d.lo << ", " << dv.d.hi << "]";
            }
        }
    }
    EXPECT_GT(checked, 3000);
}

TEST(ExprTest, GradientMatchesFiniteDifferences) {
    ExprProgram f = P("pow(x*x + 2*y*y, 0.75) + sin(3*z)*x - exp(-y*y)");
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 50; ++i) {
        Point3 p(u(rng), u(rng), u(rng));
        Vec3 g = f.Gradient(p);
        for (int a = 0; a < 3; ++a) {
            Point3 hi = p, lo = p;
            hi[a] += 1e-6;
            lo[a] -= 1e-6;
            EXPECT_NEAR(g[a], (f(hi) - f(lo)) / 2e-6, 1e-5) << "seed 5, trial " << i;
        }
    }
}

TEST(ExprTest, PrintsPovSyntax) {
    ExprProgram f = P("x^2 + select(y, -1, 2) - c", {{"c", 3}});
    std::string pov = f.ToPov();
    EXPECT_EQ(pov.find('^'), std::string::npos) << pov;
    EXPECT_NE(pov.find("pow(x, 2)"), std::string::npos) << pov;
    EXPECT_NE(pov.find("select(y, "), std::string::npos) << pov;
    // The printed text parses back to the same function.
    ExprProgram g = P(pov);
    for (double y : {-1.0, 0.5}) EXPECT_DOUBLE_EQ(f({0.7, y, 0}), g({0.7, y, 0}));
}

TEST(IntervalTest, TrigEnclosesExtremes) {
    Interval c = Cos(Interval(-0.1, 0.1));
    EXPECT_GE(c.hi, 1.0);
    Interval s = Sin(Interval(1.0, 2.0));
    EXPECT_GE(s.hi, 1.0);
    EXPECT_LE(s.lo, std::sin(1.0));
    Interval s2 = Sin(Interval(4.0, 5.0));
    EXPECT_LE(s2.lo, -1.0);
    EXPECT_TRUE(Sqrt(Interval(-2, -1)).IsEmpty());
    EXPECT_EQ(Sqrt(Interval(-1, 4)).lo, 0);
    EXPECT_TRUE(Inverse(Interval(-1, 1)).Contains(1e300));
}

TEST(IntervalTest, PowersByMultiplicationEncloseTheExactPower) {
    // Integer powers up to kMulPowMax are products, real powers over a box are x · x^(c-1):
    // both widened for their roundings. Checked at the ends in long double, which is exact to
    // far below a double's ulp here.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-3, 3);
    for (int i = 0; i < 4000; ++i) {
        double a = u(rng), b = u(rng);
        if (a > b) std::swap(a, b);
        const int n = 1 + i % 70;
        const Interval p = PowInt(Interval(a, b), n);
        for (double x : {a, b, 0.5 * (a + b)}) {
            const long double exact = std::pow((long double)x, n);
            EXPECT_LE((long double)p.lo, exact) << x << "^" << n;
            EXPECT_GE((long double)p.hi, exact) << x << "^" << n;
        }
        const double c = 0.05 + (i % 37) * 0.37;  // not integers
        const double lo = std::abs(a), hi = lo + std::abs(b);
        Dual<Interval> d = num::PowReal(Dual<Interval>{Interval(lo, hi), Interval(1)}, c);
        for (double x : {lo, hi}) {
            const long double exact = std::pow((long double)x, (long double)c);
            const long double slope = c * std::pow((long double)x, (long double)c - 1);
            EXPECT_LE((long double)d.v.lo, exact) << x << "^" << c;
            EXPECT_GE((long double)d.v.hi, exact) << x << "^" << c;
            if (std::isfinite(double(slope))) {
                EXPECT_LE((long double)d.d.lo, slope) << x << "^" << c;
                EXPECT_GE((long double)d.d.hi, slope) << x << "^" << c;
            }
        }
    }
    // Ends so small that x^(c-1) overflows while x^c does not: still an enclosure.
    for (double tiny : {1e-320, 5e-324, 1e-300}) {
        Dual<Interval> d =
            num::PowReal(Dual<Interval>{Interval(tiny, 2 * tiny), Interval(1)}, 0.001);
        EXPECT_LE((long double)d.v.lo, std::pow((long double)tiny, 0.001L));
        EXPECT_GE((long double)d.v.hi, std::pow(2 * (long double)tiny, 0.001L));
        Dual<double> p = num::PowReal(Dual<double>{tiny, 1}, 0.001);
        EXPECT_NEAR(p.v, std::pow(tiny, 0.001), 1e-15);
    }
    // At a point the product form agrees with pow to within two ulps.
    for (double x : {0.3, 1.7, 12.5})
        for (double c : {0.05, 1.5, 2.25, -0.7}) {
            Dual<double> d = num::PowReal(Dual<double>{x, 1}, c);
            EXPECT_NEAR(d.v, std::pow(x, c), 4.5e-16 * std::pow(x, c));
        }
}

// ---- the functions POV-Ray's function language has (the SDL importer translates function { }
// bodies into them)

TEST(ExprTest, NewFunctionsEvaluate) {
    struct Case {
        const char *text;
        double (*f)(double, double, double);
    };
    const Case cases[] = {
        {"tan(x)", [](double x, double, double) { return std::tan(x); }},
        {"asin(x/2)", [](double x, double, double) { return std::asin(x / 2); }},
        {"acos(y/2)", [](double, double y, double) { return std::acos(y / 2); }},
        {"atan(3*x)", [](double x, double, double) { return std::atan(3 * x); }},
        {"atan2(y, x)", [](double x, double y, double) { return std::atan2(y, x); }},
        {"sinh(x) + cosh(y) - tanh(z)",
         [](double x, double y, double z) { return std::sinh(x) + std::cosh(y) - std::tanh(z); }},
        {"asinh(x) + acosh(2 + y*y) + atanh(z/2)",
         [](double x, double y, double z) {
             return std::asinh(x) + std::acosh(2 + y * y) + std::atanh(z / 2);
         }},
        {"log10(1 + x*x) + ln(2 + y)",
         [](double x, double y, double) { return std::log10(1 + x * x) + std::log(2 + y); }},
        {"floor(3*x) + 10*ceil(3*y) + 100*int(3*z)",
         [](double x, double y, double z) {
             return std::floor(3 * x) + 10 * std::ceil(3 * y) + 100 * std::trunc(3 * z);
         }},
        {"mod(3*x, y)",
         [](double x, double y, double) { return 3 * x - y * std::trunc(3 * x / y); }},
        {"(x < y) + 2*(x <= y) + 4*(x > z) + 8*(x >= z) + 16*(x = x) + 32*(x != y)",
         [](double x, double y, double z) {
             return double(x < y) + 2 * (x <= y) + 4 * (x > z) + 8 * (x >= z) + 16 + 32 * (x != y);
         }},
        {"(x < 0 & y < 0) + 2*(x < 0 | y < 0) + 4*!(z < 0) + 8*(x && 0) + 16*(x || 0)",
         [](double x, double y, double z) {
             return double(x < 0 && y < 0) + 2 * (x < 0 || y < 0) + 4 * !(z < 0) + 16 * (x != 0);
         }},
        {"x < y ? z : -z", [](double x, double y, double z) { return x < y ? z : -z; }},
    };
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.9, 1.9);
    for (const Case &c : cases) {
        ExprProgram f = P(c.text);
        for (int i = 0; i < 100; ++i) {
            double x = u(rng), y = u(rng), z = u(rng);
            double want = c.f(x, y, z), got = f({x, y, z});
            EXPECT_NEAR(got, want, 1e-12 * (1 + std::abs(want)))
                << "seed 11: " << c.text << " at " << x << ", " << y << ", " << z;
        }
    }
}

TEST(ExprTest, PovPrecedenceOfComparisonsAndLogic) {
    // POV-Ray: | below &, & below the comparisons, comparisons below + and -.
    EXPECT_EQ(P("1 < 2 + 3")({0, 0, 0}), 1);
    EXPECT_EQ(P("0 & 1 | 1")({0, 0, 0}), 1);
    EXPECT_EQ(P("1 | 1 & 0")({0, 0, 0}), 1);
    EXPECT_EQ(P("2 = 1 + 1")({0, 0, 0}), 1);
    EXPECT_EQ(P("1 < 2 < 3")({0, 0, 0}), 1);  // (1 < 2) < 3
    EXPECT_EQ(P("3 > 2 > 1")({0, 0, 0}), 0);  // (3 > 2) > 1
    EXPECT_EQ(P("!0 + 1")({0, 0, 0}), 2);
    EXPECT_EQ(P("1 ? 2 : 0 ? 3 : 4")({0, 0, 0}), 2);
    EXPECT_EQ(P("0 ? 2 : 0 ? 3 : 4")({0, 0, 0}), 4);
    EXPECT_EQ(P("mod(-7, 3)")({0, 0, 0}), -1);
    EXPECT_EQ(P("int(-2.5) + floor(-2.5)*10")({0, 0, 0}), -32);
    ExprError e = E("x ? y");
    EXPECT_NE(e.message.find("expected ':'"), std::string::npos) << e.message;
    EXPECT_FALSE(P("x < 1").ToPoly().has_value());
    EXPECT_FALSE(P("floor(x)").ToPoly().has_value());
}

// Arguments are kept inside the domains (no NaN anywhere), where the enclosures are promised.
std::string RandomPovExpr(std::mt19937 &rng, int depth) {
    std::uniform_int_distribution<int> pick(0, depth <= 0 ? 3 : 27);
    auto sub = [&] { return RandomPovExpr(rng, depth - 1); };
    switch (pick(rng)) {
        case 0:
            return "x";
        case 1:
            return "y";
        case 2:
            return "z";
        case 3:
            return std::to_string(std::uniform_real_distribution<double>(-2, 2)(rng));
        case 4:
            return "(" + sub() + " + " + sub() + ")";
        case 5:
            return "(" + sub() + " * " + sub() + ")";
        case 6:
            return "tan(" + sub() + ")";
        case 7:
            return "asin(tanh(" + sub() + "))";
        case 8:
            return "acos(0.99*tanh(" + sub() + "))";
        case 9:
            return "atan(" + sub() + ")";
        case 10:
            return "atan2(" + sub() + ", " + sub() + ")";
        case 11:
            return "sinh(" + sub() + ")";
        case 12:
            return "cosh(" + sub() + ")";
        case 13:
            return "tanh(" + sub() + ")";
        case 14:
            return "asinh(" + sub() + ")";
        case 15:
            return "acosh(1 + abs(" + sub() + "))";
        case 16:
            return "atanh(0.9*tanh(" + sub() + "))";
        case 17:
            return "floor(" + sub() + ")";
        case 18:
            return "ceil(" + sub() + ")";
        case 19:
            return "int(" + sub() + ")";
        case 20:
            return "mod(" + sub() + ", 0.1 + abs(" + sub() + "))";
        case 21:
            return "(" + sub() + " < " + sub() + ")";
        case 22:
            return "(" + sub() + " >= " + sub() + ")";
        case 23:
            return "(" + sub() + " = " + sub() + ")";
        case 24:
            return "(" + sub() + " & " + sub() + " | !" + sub() + ")";
        case 25:
            return "(" + sub() + " ? " + sub() + " : " + sub() + ")";
        case 26:
            return "log10(0.01 + abs(" + sub() + "))";
        default:
            return "(" + sub() + " != " + sub() + ")";
    }
}

TEST(ExprTest, NewOpsIntervalsEncloseSamples) {
    const unsigned seed = 2024;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-2, 2), w(0, 1);
    int checked = 0;
    for (int trial = 0; trial < 600; ++trial) {
        std::string text = RandomPovExpr(rng, 3);
        ExprProgram f = P(text);
        double x0 = u(rng), y0 = u(rng), z0 = u(rng);
        // Half the boxes are points or very thin, where the comparisons are decided.
        double scale = trial % 2 ? 1 : 1e-6;
        double hx = w(rng) * scale, hy = w(rng) * scale, hz = w(rng) * scale;
        Interval X(x0, x0 + hx), Y(y0, y0 + hy), Z(z0, z0 + hz);
        Interval v = f.Eval<Interval>(X, Y, Z);
        using DI = Dual<Interval>;
        Interval S(0, 1);
        DI dv = f.Eval<DI>({Interval(x0) + S * Interval(hx), Interval(hx)},
                           {Interval(y0) + S * Interval(hy), Interval(hy)},
                           {Interval(z0) + S * Interval(hz), Interval(hz)});
        for (int k = 0; k < 20; ++k) {
            double a = w(rng), b = w(rng), c = w(rng);
            double val = f({x0 + a * hx, y0 + b * hy, z0 + c * hz});
            if (!std::isfinite(val)) continue;
            ++checked;
            EXPECT_TRUE(v.Contains(val))
                << "seed " << seed << " trial " << trial << ": " << text << " = " << val
                << " not in [" << v.lo << ", " << v.hi << "]";
            double s = w(rng);
            using D = Dual<double>;
            D d = f.Eval<D>({x0 + s * hx, hx}, {y0 + s * hy, hy}, {z0 + s * hz, hz});
            if (std::isfinite(d.d) && std::isfinite(d.v)) {
                EXPECT_TRUE(dv.v.Contains(d.v))
                    << "seed " << seed << " trial " << trial << ": " << text;
                EXPECT_TRUE(dv.d.IsEmpty() || dv.d.Contains(d.d) || !std::isfinite(dv.d.Mag()) ||
                            std::abs(d.d) < 1e-300)
                    << "seed " << seed << " trial " << trial << ": " << text << " d = " << d.d
                    << " not in [" << dv.d.lo << ", " << dv.d.hi << "]";
            }
        }
    }
    EXPECT_GT(checked, 4000);
}

TEST(ExprTest, NewFunctionsDerivativesMatchFiniteDifferences) {
    ExprProgram f = P(
        "tan(0.5*x) + asin(0.4*y) + acos(0.3*z) + atan(x*y) + atan2(y + 3, x) + sinh(x) * cosh(y) "
        "+ tanh(z) + asinh(x*z) + acosh(2 + y*y) + atanh(0.4*x) + log10(2 + z) + mod(x + 4, 1.5) "
        "+ floor(y + 5) + (x < 2)");
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 100; ++i) {
        Point3 p(u(rng), u(rng), u(rng));
        Vec3 g = f.Gradient(p);
        for (int a = 0; a < 3; ++a) {
            Point3 hi = p, lo = p;
            hi[a] += 1e-6;
            lo[a] -= 1e-6;
            double fd = (f(hi) - f(lo)) / 2e-6;
            if (std::abs(fd) > 1e4) continue;  // a jump of floor or mod between the samples
            EXPECT_NEAR(g[a], fd, 1e-5) << "seed 6, trial " << i << ", axis " << a;
        }
    }
}

TEST(ExprTest, JumpsHaveUnboundedIntervalDerivatives) {
    // Over a box where a piecewise-constant part may jump, the derivative enclosure must not
    // exclude 0, or the tracer would take the piece for monotone.
    using DI = Dual<Interval>;
    auto slope = [](const char *text, double lo, double hi) {
        ExprProgram f = P(text);
        DI x{Interval(lo, hi), Interval(1.0)};
        return f.Eval<DI>(x, DI{Interval(0.0), Interval(0.0)}, DI{Interval(0.0), Interval(0.0)}).d;
    };
    for (const char *t :
         {"2*x - floor(2*x)", "x + ceil(2*x)", "x - int(x)", "mod(x, 0.3)", "x - (x > 0.75)",
          "select(x - 0.75, x, x - 1)", "x > 0.75 ? x - 1 : x", "atan2(x - 1, -1)"}) {
        Interval d = slope(t, 0.5, 1.0);
        EXPECT_TRUE(d.Contains(0) || d.IsEmpty()) << t << ": [" << d.lo << ", " << d.hi << "]";
        // Where nothing jumps the derivative is the smooth part's.
        Interval d2 = slope(t, 0.76, 0.79);
        if (std::string(t) != "atan2(x - 1, -1)") {
            EXPECT_FALSE(d2.Contains(0)) << t << ": [" << d2.lo << ", " << d2.hi << "]";
        }
    }
    EXPECT_TRUE(Tan(Interval(1.5, 1.6)).Contains(1e300));
    EXPECT_FALSE(Tan(Interval(-1.5, 1.5)).Contains(100));
    EXPECT_TRUE(Asin(Interval(2, 3)).IsEmpty());
    EXPECT_TRUE(Atan2(Interval(-1, 1), Interval(-2, -1)).Contains(3.14159));
    EXPECT_TRUE(Atan2(Interval(-1, 1), Interval(-2, -1)).Contains(-3.14159));
    Interval m = Mod(Interval(-5, 5), Interval(2, 3));
    EXPECT_GE(m.lo, -3);
    EXPECT_LE(m.hi, 3);
}

TEST(ExprTest, PrintsNewOpsInPovSyntax) {
    ExprProgram f =
        P("tan(x) + atan2(y, x) + int(z) + mod(x, 2) + (x < y) + (x != z) + "
          "(x & y | z) + !x + (x ? y : z) + log10(2 + y) + log(3 + x)");
    std::string pov = f.ToPov();
    for (const char *want :
         {"tan(x)", "atan2(y, x)", "int(z)", "mod(x, 2)", "(x < y)", "(x != z)", "&", "|",
          "(x = 0)", "select((x = 0) - 0.5, y, z)", "log(2 + y)", "ln(3 + x)"})
        EXPECT_NE(pov.find(want), std::string::npos) << want << " in " << pov;
    EXPECT_EQ(pov.find('?'), std::string::npos) << pov;
    EXPECT_EQ(pov.find('!', 0), pov.find("!=")) << pov;
}

// Findings of the fuzz target tests/fuzz/fuzz_expression.cpp (inputs in
// tests/fuzz/regressions/fuzz_expression/), each as a regression test.
TEST(ExprFuzzRegression, ConstantExponentsFoldSoNegativeBasesAreDefined) {
    // x^(2^3) was exp(8 log x): NaN for x < 0 at a point, and the interval dropped x < 0.
    ExprProgram f = P("x^2^3 - y");
    EXPECT_DOUBLE_EQ(f({-2, 0, 0}), 256);
    Interval v = f.Eval<Interval>(Interval(-3.86, 0.14), Interval(0.14), Interval(0));
    EXPECT_LE(v.lo, -0.14);
    EXPECT_GE(v.hi, std::pow(3.86, 8) - 0.14);
    EXPECT_DOUBLE_EQ(P("x^-2")({-2, 0, 0}), 0.25);
    EXPECT_DOUBLE_EQ(P("x^(1+1)")({-3, 0, 0}), 9);
    // A varying exponent is C's pow too: z^!1 is z^0 = 1 (was exp(0 log z), NaN for z <= 0).
    EXPECT_DOUBLE_EQ(P("z^!1")({0, 0, -2}), 1);
    EXPECT_DOUBLE_EQ(P("x^y")({-2, 3, 0}), -8);
    Interval w = P("x^y").Eval<Interval>(Interval(-2, -1), Interval(2.5, 3.5), Interval(0));
    EXPECT_LE(w.lo, -8);  // (-2)^3 is in the box
    EXPECT_GE(w.hi, -1);
    // An integer exponent past PowInt's range: (-1)^21111111111 = -1 at a point and in the box.
    EXPECT_DOUBLE_EQ(P("x^21111111111")({-1, 0, 0}), -1);
    Interval big = P("x^21111111111").Eval<Interval>(Interval(-1, -0.5), Interval(0), Interval(0));
    EXPECT_LE(big.lo, -1);
    EXPECT_GE(big.hi, -1);
}

TEST(ExprFuzzRegression, OverflowingNumbersAreErrorsAndFoldedInfinitiesReadBack) {
    // A literal past the double range was infinity, and ToPov wrote "inf": an unknown name in
    // POV-Ray (fuzz_expression campaign).
    ExprError e = E("7*y*1e1111");
    EXPECT_EQ(e.offset, 4u);
    EXPECT_NE(e.message.find("out of the double range"), std::string::npos) << e.message;
    // Folding can still overflow: the text says so in a form both readers evaluate.
    ExprProgram f = P("x + 10^400 - 10^400");
    EXPECT_TRUE(std::isnan(f({1, 0, 0})));
    const std::string pov = P("x + 10^400").ToPov();
    EXPECT_EQ(pov.find("inf"), std::string::npos) << pov;
    ExprProgram back = P(pov);
    EXPECT_EQ(back({1, 0, 0}), INFINITY);
    EXPECT_EQ(ExprNumber(-INFINITY), "(-1e308*10)");
    EXPECT_TRUE(std::isnan(P(ExprNumber(NAN))({0, 0, 0})));
}

TEST(ExprFuzzRegression, CosineOfHugeArgumentsEnds) {
    // The loop over the multiples of π in the box never ended at 5.5e17, where k + 1 == k.
    Interval c = Cos(Interval(5.5e17, 5.5e17 + 64));
    EXPECT_EQ(c.lo, -1);
    EXPECT_EQ(c.hi, 1);
    Interval s = P("sin(1111111105555 - 105555 - 555555555555555540 + x)")
                     .Eval<Interval>(Interval(0, 1), Interval(0), Interval(0));
    EXPECT_LE(s.lo, -1 + 1e-9);
    // Near 1e6 the quotient x / π is off by more than the old fixed 1e-15 of k: every point value
    // of a box that ends at a maximum is still enclosed.
    const double k = 318310;  // an even multiple of π near 1e6
    const double peak = k * 3.141592653589793;
    Interval box = Cos(Interval(peak - 1, std::nextafter(peak, 0)));
    for (double x : {peak - 1, peak - 0.5, std::nextafter(peak, 0)}) {
        EXPECT_LE(box.lo, std::cos(x));
        EXPECT_GE(box.hi, std::cos(x));
    }
}

TEST(ExprFuzzRegression, ConditionThatIsUndefinedTakesTheTrueBranchInPovRayText) {
    // c ? a : b with c NaN takes a (NaN is nonzero); the POV-Ray text took b.
    ExprProgram f = P("sqrt(x) ? 1 : 2");
    EXPECT_EQ(f({-1, 0, 0}), 1);
    EXPECT_EQ(f({0, 0, 0}), 2);
    ExprProgram back = P(f.ToPov());
    for (double x : {-1.0, 0.0, 4.0}) EXPECT_EQ(back({x, 0, 0}), f({x, 0, 0})) << f.ToPov();
}

TEST(ExprFuzzRegression, PowerOfUndefinedToTheZeroIsOne) {
    // C's pow(NaN, 0) = 1: pow(x, .4)^y at x < 0, y = 0. The interval was empty.
    ExprProgram f = P("pow(x, .4)^y");
    EXPECT_EQ(f({-2, 0, 0}), 1);
    Interval v = f.Eval<Interval>(Interval(-2), Interval(-1, 1), Interval(0));
    EXPECT_LE(v.lo, 1);
    EXPECT_GE(v.hi, 1);
    EXPECT_TRUE(PowVar(Interval(0.5, 2), Interval::Empty()).Contains(1));
}

TEST(ExprFuzzRegression, OverflowStaysAnInterval) {
    // 2^6561 overflows: the enclosure was [NaN, inf] (inf - inf in the outward rounding).
    Interval v = PowInt(Interval(2), 6561);
    EXPECT_FALSE(std::isnan(v.lo));
    EXPECT_EQ(v.hi, INFINITY);
    EXPECT_GT(v.lo, 0);
    Interval e = Exp(Interval(800, 900));
    EXPECT_FALSE(e.IsEmpty());
}

TEST(ExprFuzzRegression, LogOfZeroIsMinusInfinityNotUndefined) {
    // 0^y = exp(y log 0) = 0 at a point; the interval said "undefined everywhere".
    Interval l = Log(Interval(0));
    EXPECT_EQ(l.lo, -INFINITY);
    EXPECT_EQ(l.hi, -INFINITY);
    ExprProgram f = P("0^(2 + y) + x");
    Interval v = f.Eval<Interval>(Interval(0.5, 1), Interval(0, 1), Interval(0));
    EXPECT_LE(v.lo, 0.5);
    EXPECT_GE(v.hi, 1);
}

TEST(ExprFuzzRegression, ComparisonsOfUndefinedAreFalseAsAtAPoint) {
    EXPECT_EQ(P("sqrt(-1 - x*x) < 1")({0.5, 0, 0}), 0);
    Interval v = P("sqrt(-1 - x*x) < 1").Eval<Interval>(Interval(0, 1), Interval(0), Interval(0));
    EXPECT_EQ(v.lo, 0);
    EXPECT_EQ(v.hi, 0);
}

// POV-Ray 3.7's own answers at points where an operand is undefined, measured with #debug in
// POV-Ray (docs/expressions.md; PovFunctionTest.UndefinedValuesMatchPovRay checks them live):
// the point evaluator gives the same, NaN for NaN.
TEST(ExprTest, UndefinedOperandsFollowPovRay) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    struct Case {
        const char *text;
        double x, want;
    };
    // y = -1 throughout: sqrt(y) is undefined.
    const Case cases[] = {
        {"max(x, sqrt(y))", 2, 2},
        {"max(x, sqrt(y))", -2, -2},
        {"max(sqrt(y), x)", 2, nan},
        {"min(x, sqrt(y))", 2, nan},
        {"min(sqrt(y), x)", 2, 2},
        {"max(x, sqrt(y), 3)", 2, 3},
        {"max(x, sqrt(y), 3)", 5, 5},
        {"min(x, sqrt(y), 5)", 2, 5},
        {"min(sqrt(y), x, 5)", 2, 2},
        {"max(sqrt(y), x, 1)", 2, nan},
        {"sqrt(y) < 1", 2, 0},
        {"sqrt(y) <= 1", 2, 0},
        {"sqrt(y) > 1", 2, 1},
        {"sqrt(y) >= 1", 2, 1},
        {"sqrt(y) = sqrt(y)", 2, 0},
        {"sqrt(y) != 1", 2, 1},
        {"sqrt(y) & 1", 2, 1},
        {"0 & sqrt(y)", 2, 0},
        {"sqrt(y) | 0", 2, 1},
        {"select(sqrt(y), 1, 2)", 2, 2},
        {"pow(sqrt(y), 0)", 2, 1},
        {"pow(1, sqrt(y))", 2, 1},
        {"int(sqrt(y))", 2, -2147483648.0},
        {"int(3e9 + x)", 2, -2147483648.0},
        {"int(-3e9 + x)", 2, -2147483648.0},
        {"int(-2.7 + 0*x)", 2, -2},
        {"abs(sqrt(y))", 2, nan},
        {"log(y)", 2, nan},
    };
    for (const Case &c : cases) {
        const double got = P(c.text)({c.x, -1, 0});
        if (std::isnan(c.want))
            EXPECT_TRUE(std::isnan(got)) << c.text << " at x = " << c.x << ": " << got;
        else
            EXPECT_EQ(got, c.want) << c.text << " at x = " << c.x;
    }
}

// The fuzz finding (tests/fuzz/regressions/fuzz_expression/max-of-undefined): where sqrt's
// argument is negative on part of the box, max(a, sqrt(...)) is a there, and the interval must
// hold it. It did not (value -3.29 outside [0.022, 2.85]); the partial mark makes Max widen.
TEST(ExprFuzzRegression, MaxOfPartlyUndefinedEnclosesTheOtherOperand) {
    ExprProgram f = P("max(abs(x) + abs(y) + abs(z) - 5.2, 2.85 - sqrt(x+x + y*y + z*z))");
    const Interval X(-2, 1), Y(-0.5, 0.5), Z(-0.25, 0.25);
    Interval v = f.Eval<Interval>(X, Y, Z);
    EXPECT_FALSE(v.partial) << "max(a, NaN) = a is defined";
    for (double x : {-2.0, -1.0, 0.0, 1.0})
        for (double y : {-0.5, 0.5})
            for (double z : {-0.25, 0.25}) {
                const double p = f({x, y, z});
                ASSERT_FALSE(std::isnan(p));
                EXPECT_TRUE(v.Contains(p))
                    << p << " at " << x << " not in [" << v.lo << ", " << v.hi << "]";
            }
    // The other way round the result is undefined where sqrt is, and the interval says so.
    Interval w = P("max(2.85 - sqrt(x+x + y*y + z*z), abs(x) - 5.2)").Eval<Interval>(X, Y, Z);
    EXPECT_TRUE(w.partial);
}

// Every operation's enclosure with partly undefined operands, at random boxes: each defined point
// value lies in the interval, and an undefined one only where the interval is marked partial.
TEST(ExprTest, PartlyUndefinedBoxesEncloseEveryOperation) {
    const char *forms[] = {
        "max(x, sqrt(y))",
        "max(sqrt(y), x)",
        "min(x, sqrt(y))",
        "min(sqrt(y), x)",
        "sqrt(y) < x",
        "x <= sqrt(y)",
        "sqrt(y) > x",
        "x >= sqrt(y)",
        "sqrt(y) = x",
        "sqrt(y) != x",
        "sqrt(y) & x",
        "x | sqrt(y)",
        "select(sqrt(y), x, 2)",
        "select(x, sqrt(y), 2)",
        "sqrt(y) ? x : 2",
        "!sqrt(y)",
        "pow(sqrt(y), x)",
        "pow(x, sqrt(y))",
        "int(sqrt(y)) + x",
        "floor(log(y)) - x",
        "acos(x) + y",
        "asin(y*x)",
        "atanh(x) * y",
        "acosh(y) - x",
        "mod(x, y)",
        "x / y",
        "(x - x) / (y - y)",
        "exp(1000*x) * y",
        "log10(y) + x",
        "max(acos(x), y) + min(y, sqrt(x))",
    };
    std::mt19937 rng(31);
    std::uniform_real_distribution<double> u(-2, 2);
    for (const char *text : forms) {
        ExprProgram f = P(text);
        for (int trial = 0; trial < 300; ++trial) {
            double a = u(rng), b = u(rng), c = u(rng), d = u(rng);
            Interval X(std::min(a, b), std::max(a, b)), Y(std::min(c, d), std::max(c, d));
            Interval v = f.Eval<Interval>(X, Y, Interval(0));
            for (int k = 0; k < 16; ++k) {
                // Inside the box exactly (lo + width may round past hi).
                const double x = std::min(X.hi, X.lo + (X.hi - X.lo) * (k % 4) / 3.0);
                const double y = std::min(Y.hi, Y.lo + (Y.hi - Y.lo) * (k / 4) / 3.0);
                const double p = f({x, y, 0});
                if (std::isnan(p))
                    EXPECT_TRUE(v.IsEmpty() || v.partial)
                        << text << " NaN at (" << x << ", " << y << "), seed 31 trial " << trial;
                else
                    EXPECT_TRUE(v.Contains(p))
                        << text << " = " << p << " at (" << x << ", " << y << ") not in [" << v.lo
                        << ", " << v.hi << "], seed 31 trial " << trial;
            }
        }
    }
}

TEST(ExprFuzzRegression, PovTextNestsNoDeeperThanTheExpression) {
    // A 300-term sum printed with a parenthesis per operation came back "nested too deeply".
    std::string text = "x";
    for (int i = 0; i < 300; ++i) text += " + " + std::to_string(i % 7) + "*y";
    ExprProgram f = P(text);
    std::string pov = f.ToPov();
    EXPECT_EQ(pov.find('('), std::string::npos) << pov.substr(0, 80);
    EXPECT_DOUBLE_EQ(P(pov)({0.5, 0.25, 0}), f({0.5, 0.25, 0}));
    // Order of evaluation and precedence survive: a - (b - c), a / (b * c), -(-x).
    ExprProgram g = P("x - (y - z) + x / (y * z) - - -x");
    ExprProgram h = P(g.ToPov());
    EXPECT_DOUBLE_EQ(h({0.3, 0.7, 1.9}), g({0.3, 0.7, 1.9}));
}

// The campaign of 2026-12-24 (tests/fuzz/regressions/fuzz_expression/campaign-*).
TEST(ExprFuzzRegression, AtanhOfOneIsInfiniteAsAtAPoint) {
    // A comparison's 1 fed to atanh: inf at the point, "undefined everywhere" as an interval.
    EXPECT_EQ(P("atanh(x < 2)")({0, 0, 0}), INFINITY);
    Interval one = Atanh(Interval(1)), minusOne = Atanh(Interval(-1));
    EXPECT_EQ(one.lo, INFINITY);
    EXPECT_EQ(minusOne.hi, -INFINITY);
    EXPECT_FALSE(one.partial);
    Interval up = Atanh(Interval(0.5, 1));
    EXPECT_LE(up.lo, std::atanh(0.5));
    EXPECT_EQ(up.hi, INFINITY);
    EXPECT_FALSE(up.partial);
    EXPECT_TRUE(Atanh(Interval(0.5, 1.5)).partial);
    Interval v = P("x - z^41 + atanh(1) + 1 + z - z^y")
                     .Eval<Interval>(Interval(-1, 1), Interval(0.5, 2), Interval(0.25, 0.5));
    EXPECT_EQ(v.hi, INFINITY);
}

TEST(ExprFuzzRegression, InfiniteExponentsDependOnTheMagnitudeOnly) {
    // C's pow(x, -inf) is +inf for |x| < 1, negative x too; -inf was taken for an odd power.
    EXPECT_EQ(std::pow(-0.5, -INFINITY), INFINITY);
    Interval p = PowReal(Interval(-0.5, -0.25), -INFINITY);
    EXPECT_GE(p.lo, 0);
    EXPECT_EQ(p.hi, INFINITY);
    Interval q = PowReal(Interval(-0.5, 0.25), INFINITY);
    EXPECT_LE(q.lo, 0);
    EXPECT_GE(q.hi, 0);
    // And pow(-inf, 0.2) is +inf (C's pow), not a real power of a negative number.
    Interval m = PowReal(Interval(-INFINITY), 0.2);
    EXPECT_EQ(m.lo, INFINITY);
    EXPECT_FALSE(m.partial);
    EXPECT_TRUE(PowReal(Interval(-INFINITY, -1), 0.2).partial);
    EXPECT_EQ(P("x^(log10(y > 2)^0.2)")({0.5, 0, 0}), 0);
    Interval w =
        P("x^(log10(y > 2)^0.2)").Eval<Interval>(Interval(0.25, 0.5), Interval(0, 1), Interval(0));
    EXPECT_LE(w.lo, 0);
    EXPECT_GE(w.hi, 0);
    // A varying real exponent of a base reaching -inf: log(0^z)^(x^y) was empty.
    Interval vv = PowVar(Interval(-INFINITY, -708), Interval(0.93, 0.94));
    EXPECT_EQ(vv.hi, INFINITY);
    EXPECT_TRUE(vv.partial);
    ExprProgram f = P("x^log(y > 2) + 0.2");  // log(0) = -inf
    EXPECT_EQ(f({-0.5, 0, 0}), INFINITY);
    Interval v = f.Eval<Interval>(Interval(-0.5, -0.25), Interval(0, 1), Interval(0));
    EXPECT_EQ(v.hi, INFINITY);
}

TEST(ExprFuzzRegression, ChainsOfNotsAndNegationsAreShortenedExactly) {
    // A hundred nested ! came back from ToPov() nested too deeply for the SDL reader.
    ExprProgram f = P(std::string(113, '!') + "z + !1"), g = P(std::string(112, '!') + "z");
    const std::string pov = f.ToPov();
    EXPECT_LE(std::count(pov.begin(), pov.end(), '('), 3) << pov;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double z : {0.0, 1.0, -2.5, nan}) {
        EXPECT_EQ(f({0, 0, z}), z == 0 ? 1 : 0) << z;
        EXPECT_EQ(g({0, 0, z}), z == 0 ? 0 : 1) << z;
        EXPECT_EQ(P(f.ToPov())({0, 0, z}), f({0, 0, z})) << z;
    }
    ExprProgram n = P(std::string(2 * 90, '-') + "x");  // - - ... -x, 180 of them
    EXPECT_EQ(n.ToPov(), "x");
    EXPECT_EQ(P("- - -x").ToPov(), "-x");
}

TEST(ExprFuzzRegression, ConstantLogicFoldsLikeTheSdlReadersConstants) {
    // z^(3^!!1) was a real power (std::pow) where the SDL reader's folded z^3 is an integer one.
    ExprProgram f = P("z^(3^!!1) - z^3"), g = P("z^(3^(1 < 2)) - z^3 + z^(2^(1 & 1)) - z*z");
    for (double z : {0.7, -1.3, 3.1}) {
        EXPECT_EQ(f({0, 0, z}), 0) << z;
        EXPECT_EQ(g({0, 0, z}), 0) << z;
    }
}

// The campaign of 2026-12-24 on 687aa83 (tests/fuzz/regressions/fuzz_expression/tower-*, chain-*).
TEST(ExprFuzzRegression, ConstantRightOperandsTakeNoStackSlot) {
    // !a is written (a = 0) in POV-Ray text; the 0 took a slot, so a tower of powers that fit the
    // stack natively came back one slot over. Every binary operation takes a constant right
    // operand from the instruction, so both forms need the same stack.
    std::string tower = "x";
    for (int i = 2; i < ExprProgram::kMaxStack; ++i) tower += "^y";  // 47 operands, and z
    ExprProgram f = P(tower + "^!z"), g = P(tower + "^(z = 0)");
    EXPECT_TRUE(std::holds_alternative<ExprError>(ParseExpression(tower + "^y^!z")));
    EXPECT_TRUE(std::holds_alternative<ExprProgram>(ParseExpression(f.ToPov()))) << f.ToPov();
    for (double z : {0.0, 2.0}) EXPECT_EQ(f({1.5, 1.01, z}), g({1.5, 1.01, z})) << z;
    // And an immediate operand means what a pushed one means, at a point, on a box and with a
    // derivative, for every binary operation.
    for (const char *op : {"+", "-", "*", "/", "<", "<=", ">", ">=", "=", "!=", "&", "|"}) {
        ExprProgram imm = P(std::string("x ") + op + " 0.75"),
                    pushed = P(std::string("x ") + op + " (y + 0.75)");
        for (double x : {-1.0, 0.0, 0.75, 2.0}) {
            EXPECT_EQ(imm({x, 0, 0}), pushed({x, 0, 0})) << op << " " << x;
            Interval a = imm.Eval<Interval>(Interval(x, x + 1), Interval(0), Interval(0));
            Interval b = pushed.Eval<Interval>(Interval(x, x + 1), Interval(0), Interval(0));
            // Inside the pushed one's enclosure (y + 0.75 is rounded outwards), and an enclosure.
            EXPECT_LE(b.lo, a.lo) << op << " " << x;
            EXPECT_GE(b.hi, a.hi) << op << " " << x;
            for (double v : {imm({x, 0, 0}), imm({x + 1, 0, 0}), imm({x + 0.5, 0, 0})})
                EXPECT_TRUE(a.lo <= v && v <= a.hi) << op << " " << x << ": " << v;
            EXPECT_EQ(imm.Gradient({x, 0, 0}).x, pushed.Gradient({x, 0, 0}).x) << op << " " << x;
        }
    }
    for (const char *fn : {"min", "max", "atan2", "mod"}) {
        ExprProgram imm = P(std::string(fn) + "(x, 0.75)"),
                    pushed = P(std::string(fn) + "(x, y + 0.75)");
        for (double x : {-1.0, 0.5, 2.0})
            EXPECT_EQ(imm({x, 0, 0}), pushed({x, 0, 0})) << fn << " " << x;
    }
}

TEST(ExprFuzzRegression, ChainsOfComparisonsAndLogicAreWrittenFlat) {
    // A hundred comparisons a = b = c ... were written with a parenthesis each, nested too
    // deeply for the reader. Comparisons, & and | have precedences, as + and * do.
    std::string text = "x";
    for (int i = 0; i < 150; ++i)
        text += std::string(i % 3 ? " = " : " < ") + std::to_string(i % 4);
    ExprProgram f = P(text + " & y | z > 1 & x");
    const std::string pov = f.ToPov();
    EXPECT_EQ(pov.find('('), std::string::npos) << pov.substr(0, 120);
    for (double x : {0.0, 1.0, 2.0}) EXPECT_EQ(P(pov)({x, 1, 2}), f({x, 1, 2})) << x;
    // Precedence and the order of evaluation survive: (a < b) = c, a < (b = c), -(a < b), (a | b) &
    // c.
    for (const char *t :
         {"(x < y) = z", "x < (y = z)", "-(x < y) + (x | y) & z", "x & (y | z)", "(x + y < z) * 2",
          "x - (y > z)", "!(x < y) | !x", "!(x & z) + ((x | z) ? 3 : 4)"}) {
        ExprProgram g = P(t), h = P(g.ToPov());
        for (double x : {0.0, 1.0})
            for (double z : {0.0, 1.0})
                EXPECT_EQ(h({x, 0.5, z}), g({x, 0.5, z})) << t << " -> " << g.ToPov();
    }
}

}  // namespace
}  // namespace zs
