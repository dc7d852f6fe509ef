// Prepare()'s power-of-two scaling (core/solvers/solver_util.h) at the ends of the double range:
// the fuzz_solvers regression inputs (tests/fuzz/regressions/fuzz_solvers/scaled-*), reduced to
// what they show. Each root is confirmed by MPFR at 2000 bits: p changes sign between
// the doubles next to it.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/math/stats.h"
#include "core/solvers/certified_roots.h"
#include "core/solvers/root_solver.h"
#include "core/solvers/solver_util.h"
#include "tests/solvers/mpfr_util.h"

namespace zs {
namespace {

// The solvers that lose and invent nothing (tests/README.md, "Solvers against the certified
// reference").
const char *const kExact[] = {"auto", "newton-bisection", "reference"};

std::vector<double> Roots(std::string_view solver, const std::vector<double> &c, double a,
                          double b) {
    double r[40];
    const int n = FindRootSolver(solver)->Roots(c, a, b, std::span<double>(r, 40));
    return {r, r + n};
}

// p changes sign across r (between the doubles a few ulps either side), in MPFR.
bool SignChangesAt(const std::vector<double> &c, double r) {
    const test::MpPoly p = test::ToMp(c);
    double lo = r, hi = r;
    for (int i = 0; i < 4; ++i) {
        lo = std::nextafter(lo, -INFINITY);
        hi = std::nextafter(hi, INFINITY);
    }
    return test::SignAt(p, test::Mp(lo)) * test::SignAt(p, test::Mp(hi)) < 0;
}

// Scaled by its largest coefficient (2^65), 2^65 t^4 - 1e-312 lost its constant (2^-1102 after the
// scaling, flushed to zero) and got a root at the interval's end, where p is -1e-312 and the
// largest term on [1e-310, 5e-4] is 2.7e6. Scaled by that largest term, the constant survives
// (finding fuzz_solvers e9fc5caa94de). The root, 1.3e-83, lies where p's values are subnormal even
// unscaled; the solvers resolve it to the RootSolver floor (values under 2^-1070 of the largest
// term count as zero): |p| there within 2^9 units of that floor, the root within 1e-3 relative.
// The reference, exact, gets it to the ulp.
// Prepare's exponent reads and power-of-two products are the library's ilogb and ldexp bit for
// bit: normal, subnormal, zero, infinite and NaN inputs, every shift from -1100 to 1100 (results
// that overflow, underflow into the subnormals with rounding, or vanish).
TEST(PrepareScaling, FastIlogbAndLdexpAreTheLibrarys) {
    std::vector<double> xs = {0.0,
                              -0.0,
                              1.0,
                              -3.5,
                              std::numeric_limits<double>::min(),
                              std::numeric_limits<double>::denorm_min(),
                              0x1.fffffffffffffp-1023,
                              std::numeric_limits<double>::max(),
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity(),
                              0x1.8000000000001p-1,
                              0x1.0000000000003p+7};
    const unsigned seed = 37;
    std::mt19937_64 rng(seed);
    for (int i = 0; i < 2000; ++i) xs.push_back(std::bit_cast<double>(rng()));  // any bits
    for (double x : xs) {
        if (!std::isnan(x)) EXPECT_EQ(solver::FastIlogb(x), std::ilogb(x)) << x;
        for (int k = -1100; k <= 1100; k += (std::abs(k) < 60 || std::abs(k) > 1000 ? 1 : 37)) {
            const double a = solver::FastLdexp(x, k), b = std::ldexp(x, k);
            if (std::isnan(b)) {
                EXPECT_TRUE(std::isnan(a));
            } else {
                EXPECT_EQ(std::bit_cast<uint64_t>(a), std::bit_cast<uint64_t>(b))
                    << x << " * 2^" << k << " (seed " << seed << ")";
            }
        }
    }
}

TEST(PrepareScaling, ConstantThatMattersSurvivesTheScaling) {
    const std::vector<double> c = {-1e-312, 0, 0, 0, 0x1p65};
    const double root = double(std::pow(-(long double)c[0], 0.25L) / std::pow(2.0L, 16.25L));
    const long double largest = 0x1p65L * std::pow(5e-4L, 4);
    for (const char *s : kExact) {
        const std::vector<double> r = Roots(s, c, 1e-310, 5e-4);
        ASSERT_EQ(r.size(), 1u) << s;
        EXPECT_NEAR(r[0], root, (std::string(s) == "reference" ? 1e-15 : 1e-3) * root) << s;
        const long double p = 0x1p65L * std::pow((long double)r[0], 4) + (long double)c[0];
        EXPECT_LE(std::fabs(p), largest * 0x1p-1061L) << s;
    }
    EXPECT_TRUE(SignChangesAt(c, Roots("reference", c, 1e-310, 5e-4)[0]));
}

// The same mechanism with every coefficient subnormal or tiny except one: the fuzz input
// fuzz_solvers 1246a883ed49, on which auto reported the end 1.2e-7 as a root. The exact polynomial
// has none there (reference), and neither does any exact solver now.
TEST(PrepareScaling, NoEndPointRootFromAFlushedConstant) {
    const std::vector<double> c = {-0x1.03d87878727p-1015,
                                   0,
                                   0,
                                   0x0.00000000002p-1022,
                                   0x0.0000000013e8p-1022,
                                   -0x1.1f3f360007c31p-1019,
                                   -0x1.a0c0c0c01018p-780,
                                   0x1.0e9250000c0cp-511,
                                   -0x1.0c0c0c0c0c0cp+13,
                                   -0x1.870c8c8c8c9c8p+141,
                                   -0x1.842353534c8c8p+141,
                                   -0x1p+129,
                                   0x0.00000c0e12027p-1022,
                                   0x1.000d40060000cp-1017,
                                   0x1.8p-816};
    const double a = -2.8908781281319557e-306, b = 1.2294207782956139e-07;
    std::vector<double> exact;
    ASSERT_EQ(CertifiedRoots(c, a, b, exact), CertifiedStatus::kOk);
    for (const char *s : kExact) EXPECT_EQ(Roots(s, c, a, b), exact) << s;
}

// A coefficient whose term is under 2^-1021 of the largest one on the interval underflows when
// the polynomial is scaled; it cannot matter there. Prepare refused such a polynomial (no roots at
// all) on intervals past 2^32: t - 2^30 + 2^-1074 t^2 on [0, 2^33] lost its root 2^30.
TEST(PrepareScaling, NegligibleUnderflowingTermIsNoRefusal) {
    const std::vector<double> c = {-0x1p30, 1, 0x1p-1074};
    for (const char *s : kExact) {
        const std::vector<double> r = Roots(s, c, 0, 0x1p33);
        ASSERT_EQ(r.size(), 1u) << s;
        EXPECT_EQ(r[0], 0x1p30) << s;
    }
}

// Coefficients from 2^-1074 to 2^1010 (fuzz_solvers 37f74e94db92): roots at 1.9e-59 and 5.1e-8,
// which the exact solvers find at full precision. The certified reference gives up on it (its
// exact Sturm sequence outgrows kMaxBits) and says so; the fuzz target took that for "no root"
// and called auto's root wrong. It now checks sign changes down to the subnormals itself and
// takes a reference that gave up as undecided.
TEST(PrepareScaling, CoefficientsOverTwoThousandBinades) {
    const std::vector<double> c = {-0x1.0274f87878704p+330,
                                   0x1.8011cfced9b69p-236,
                                   0x1.100000000000bp+720,
                                   0x1.1642102004a79p+535,
                                   0x1.4242424242424p-445,
                                   0x1.4242424242424p-445,
                                   0x1.424242424p-445,
                                   0x0.0c70000e1p-1022,
                                   0x0.0312f42d3de14p-1022,
                                   0x1.fff1a1a1a1a25p-1008,
                                   0x1.a764d4d87fe2cp-606,
                                   0x1.db83d00000009p-1003,
                                   0x1.fbfff34p-1008,
                                   0x0.000d400ffffffp-1022,
                                   -0x1.9ffff01p+1010,
                                   0x0.0f17a2241c9p-1022,
                                   -0x1p+273};
    const double a = 4.1114292566358643e-311, b = 4980890.0023193359;
    for (const char *s : {"auto", "newton-bisection"}) {
        const std::vector<double> r = Roots(s, c, a, b);
        ASSERT_EQ(r.size(), 2u) << s;
        EXPECT_NEAR(r[0], 1.9411561524083699e-59, 1e-12 * 1.9411561524083699e-59) << s;
        EXPECT_NEAR(r[1], 5.1254431844751483e-08, 1e-12 * 5.1254431844751483e-08) << s;
        for (double x : r) EXPECT_TRUE(SignChangesAt(c, x)) << s << " " << x;
    }
    const uint64_t before = ThreadStats().referenceGaveUp;
    EXPECT_TRUE(Roots("reference", c, a, b).empty());
    EXPECT_EQ(ThreadStats().referenceGaveUp, before + 1);
}

}  // namespace
}  // namespace zs
