// The a-priori Horner bound behind every sign the certified solver takes as proven
// (core/solvers/horner_bound.h): checked against the exact value (GMP rationals) at every
// magnitude, from the smallest subnormal to the largest double, in double and in __float128,
// with values cancelled down to nothing near a root.
#include "core/solvers/horner_bound.h"

#include <gmp.h>
#include <gtest/gtest.h>
#include <quadmath.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace zs {
namespace {

using Quad = __float128;

// An owning mpq_t.
struct Q {
    mpq_t v;
    Q() { mpq_init(v); }
    Q(const Q &o) {
        mpq_init(v);
        mpq_set(v, o.v);
    }
    Q &operator=(const Q &o) {
        mpq_set(v, o.v);
        return *this;
    }
    ~Q() { mpq_clear(v); }
};

// x exactly, for finite double or __float128 x (m 2^e with an integer m of at most 113 bits).
Q Exact(Quad x) {
    Q q;
    if (x == 0) return q;
    int e;
    Quad m = ldexpq(frexpq(fabsq(x), &e), 113);
    uint64_t hi = uint64_t(m / ldexpq(1, 64)), lo = uint64_t(m - Quad(hi) * ldexpq(1, 64));
    mpz_t z;
    mpz_init_set_ui(z, hi);
    mpz_mul_2exp(z, z, 64);
    mpz_add_ui(z, z, lo);
    mpq_set_z(q.v, z);
    mpz_clear(z);
    e -= 113;
    if (e > 0) mpq_mul_2exp(q.v, q.v, e);
    if (e < 0) mpq_div_2exp(q.v, q.v, -e);
    if (x < 0) mpq_neg(q.v, q.v);
    return q;
}

// Is |computed − p(x)| <= bound, exactly?
template <typename F>
bool Encloses(const std::vector<F> &c, F x, const HornerBound<F> &h, std::string *why) {
    Q X = Exact(x), p = Exact(c.back()), t;
    for (int i = int(c.size()) - 2; i >= 0; --i) {
        mpq_mul(p.v, p.v, X.v);
        Q ci = Exact(c[i]);
        mpq_add(p.v, p.v, ci.v);
    }
    Q err = Exact(h.value);
    mpq_sub(err.v, err.v, p.v);
    mpq_abs(err.v, err.v);
    Q b = Exact(h.bound);
    if (mpq_cmp(err.v, b.v) <= 0) return true;
    char buf[160];
    quadmath_snprintf(buf, sizeof buf, "error %.6Qe > bound %.6Qe", Quad(mpq_get_d(err.v)),
                      h.bound);
    *why = buf;
    return false;
}

// Random polynomials of degree 1..16 and points at every magnitude: coefficients from 2^emin to
// 2^emax (subnormals included), x likewise, and half of the cases cancelled: c_0 is chosen so
// that p(x) is nearly zero, where the bound decides every sign near a root.
template <typename F>
void CheckEveryMagnitude(int emin, int emax, F u, F lambda, uint64_t seed, int trials) {
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<int> exponent(emin, emax), degree(1, 16);
    std::uniform_real_distribution<double> mantissa(-1, 1);
    int checked = 0, cancelled = 0;
    for (int trial = 0; trial < trials; ++trial) {
        const int n = degree(rng);
        // A base scale for the coefficients and a spread around it (sometimes all tiny).
        const int base = exponent(rng), spread = trial % 3 == 0 ? 4 : 60;
        std::vector<F> c(n + 1);
        for (F &ci : c) {
            int e = std::clamp(base + int(std::lround(spread * mantissa(rng))), emin, emax);
            ci = ldexpq(Quad(mantissa(rng)), e);
            if (trial % 7 == 0 && &ci != &c.back()) ci = 0;
        }
        if (c[n] == 0) c[n] = lambda;
        // x from the smallest subnormal up; mostly within the range where x^n stays finite.
        const int ex = trial % 5 == 0 ? emin + int(rng() % 8) : exponent(rng) / (trial % 3 ? n : 1);
        const F x = F(ldexpq(Quad(mantissa(rng)), ex));
        if (trial % 2 == 1) {
            // c_0 = −(c_1 x + ... + c_n x^n), rounded: a near-root of the rest.
            F rest = 0;
            for (int i = n; i >= 1; --i) rest = rest * x + c[i];
            c[0] = -(rest * x);
            ++cancelled;
        }
        HornerBound<F> h = HornerWithBound<F>(c.data(), n, x, u, lambda);
        if (!h.valid) continue;
        std::string why;
        ASSERT_TRUE(Encloses(c, x, h, &why))
            << "seed " << seed << " trial " << trial << ": " << why;
        ++checked;
    }
    EXPECT_GT(checked, trials / 2);
    EXPECT_GT(cancelled, trials / 3);
}

TEST(HornerBound, EnclosesTheExactValueAtEveryDoubleMagnitude) {
    CheckEveryMagnitude<double>(-1074, 1023, 0x1p-53, 0x1p-1074, 21001, 20000);
}

TEST(HornerBound, EnclosesTheExactValueAtEveryQuadMagnitude) {
    // The certified solver's __float128 coefficients are scaled to at most 1; x is a double.
    CheckEveryMagnitude<Quad>(-16494, 0, Quad(0x1p-113), ldexpq(1, -16494), 21002, 4000);
}

// The finding (tests/fuzz/regressions/fuzz_solvers/reference-subnormal-coefficients): subnormal
// coefficients near a root at -1127.06. The error of Horner there is the underflow of c_6 x
// carried through five more products by x, far above any constant multiple of 2^-1074 (which the
// bound used to be), and the bound holds it.
TEST(HornerBound, UnderflowCarriedByThePowersOfX) {
    const std::vector<double> c = {0, 0x0.0001ep-1022,      0x0.0000001p-1022, 0x0.001p-1022, 0,
                                   0, 0x0.00000000003p-1022};
    int beyondConstantTerm = 0;
    for (double x = -1127.1; x < -1127.0; x += 1e-4) {
        HornerBound<double> h = HornerWithBound<double>(c.data(), 6, x, 0x1p-53, 0x1p-1074);
        ASSERT_TRUE(h.valid);
        std::string why;
        ASSERT_TRUE(Encloses(c, x, h, &why)) << x << ": " << why;
        // The old bound's absolute term, (4n + 4) 2^-1074, against the real error.
        Q err = Exact(h.value), p;
        {
            Q X = Exact(x);
            p = Exact(c.back());
            for (int i = 5; i >= 0; --i) {
                mpq_mul(p.v, p.v, X.v);
                Q ci = Exact(c[i]);
                mpq_add(p.v, p.v, ci.v);
            }
        }
        mpq_sub(err.v, err.v, p.v);
        mpq_abs(err.v, err.v);
        Q old = Exact(0x1p-53 * 16 * std::fabs(h.value) + 28 * 0x1p-1074);
        if (mpq_cmp(err.v, old.v) > 0) ++beyondConstantTerm;
    }
    EXPECT_GT(beyondConstantTerm, 0) << "the case no longer exercises the underflow term";
}

TEST(HornerBound, ConstantsAndZero) {
    const double c0[] = {0.0};
    EXPECT_EQ(HornerWithBound<double>(c0, 0, 5.0, 0x1p-53, 0x1p-1074).Sign(), 0);
    const double c1[] = {-0x1p-1074};
    EXPECT_EQ(HornerWithBound<double>(c1, 0, 5.0, 0x1p-53, 0x1p-1074).Sign(), -1);
    // x = 0: p(0) = c_0 exactly, so its sign is proven unless it is within the underflow term.
    const double c2[] = {1.0, 3.0, -2.0};
    EXPECT_EQ(HornerWithBound<double>(c2, 2, 0.0, 0x1p-53, 0x1p-1074).Sign(), 1);
    // Overflow proves nothing.
    const double c3[] = {1.0, 1e300};
    EXPECT_FALSE(HornerWithBound<double>(c3, 1, 1e300, 0x1p-53, 0x1p-1074).valid);
    EXPECT_EQ(HornerWithBound<double>(c3, 1, 1e300, 0x1p-53, 0x1p-1074).Sign(), 2);
}

}  // namespace
}  // namespace zs
