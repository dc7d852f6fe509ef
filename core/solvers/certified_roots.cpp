// Certified roots (certified_roots.h). Why this design:
//  - Exact arithmetic decides everything: the double coefficients become one integer polynomial
//    (scaled by a power of two), its square-free part q = p / gcd(p, p') and q's Sturm sequence
//    are computed over the integers (primitive pseudo-remainders, GMP). Sturm counts give the
//    number of distinct roots in any (a, b] with no rounding anywhere, so no root can be lost or
//    invented, however ill-conditioned (a torus seen from 1e4 units: the double polynomial's two
//    roots are 2.2 apart but p varies by less than its rounding noise between them).
//  - The search runs over the doubles themselves, not over the reals: cells are the sets of reals
//    that round to one double (round to nearest, ties to even), bisected by their ordinal (the
//    IEEE bit pattern as an integer). That takes at most 64 halvings to reach one cell at any
//    scale (a root at 1e-300 in [-1e4, 1e4] included), and ends every root at "the double it
//    rounds to" with no separate rounding step: a cell boundary is the midpoint of two adjacent
//    doubles, exact in __float128, and a root exactly there goes to the even neighbour.
//  - Speed: a sign is first evaluated in double, then in __float128, each with a rigorous a-priori
//    Horner bound that holds at every magnitude, underflow included (horner_bound.h, with its
//    proof); only a sign within the bound is evaluated exactly (integers, x = m 2^e). Once a range
//    of cells holds one root and its left end has a proven non-zero sign, only q's sign is needed
//    (bisection), not the Sturm sequence.
//  - Caps: the degree (kMaxDegree) and the size of the exact numbers (kMaxBits per coefficient of
//    the Sturm sequence, kMaxExactEvals exact evaluations): past them the solve gives up.
#include "core/solvers/certified_roots.h"

#include <gmp.h>
#include <quadmath.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "core/poly/polynomial.h"
#include "core/solvers/horner_bound.h"

namespace zs {

namespace {

using Quad = __float128;

// __float128 constants without the non-standard Q suffix.
const Quad kQuad2p1024 = ldexpq(1, 1024), kQuadTiny = ldexpq(1, -16494);

constexpr size_t kMaxBits = 32768;
constexpr int kMaxExactEvals = 100000;

// An owning mpz_t (GMP's C interface: no libgmpxx dependency).
class Int {
  public:
    Int() { mpz_init(v_); }
    Int(const Int &o) { mpz_init_set(v_, o.v_); }
    Int(Int &&o) noexcept {
        mpz_init(v_);
        mpz_swap(v_, o.v_);
    }
    Int &operator=(const Int &o) {
        mpz_set(v_, o.v_);
        return *this;
    }
    Int &operator=(Int &&o) noexcept {
        mpz_swap(v_, o.v_);
        return *this;
    }
    ~Int() { mpz_clear(v_); }
    mpz_ptr get() { return v_; }
    mpz_srcptr get() const { return v_; }

  private:
    mpz_t v_;
};

// coefficient i multiplies t^i; no trailing (leading) zeros once trimmed.
using ZPoly = std::vector<Int>;

void Trim(ZPoly &p) {
    while (!p.empty() && mpz_sgn(p.back().get()) == 0) p.pop_back();
}

ZPoly Derivative(const ZPoly &p) {
    ZPoly d(p.size() > 1 ? p.size() - 1 : 0);
    for (size_t i = 1; i < p.size(); ++i) mpz_mul_ui(d[i - 1].get(), p[i].get(), i);
    Trim(d);
    return d;
}

// Divides by the (positive) gcd of the coefficients: signs are unchanged.
void MakePrimitive(ZPoly &p) {
    Int g;
    for (const Int &c : p) {
        mpz_gcd(g.get(), g.get(), c.get());
        if (mpz_cmp_ui(g.get(), 1) == 0) return;
    }
    if (mpz_sgn(g.get()) == 0) return;
    for (Int &c : p) mpz_divexact(c.get(), c.get(), g.get());
}

size_t MaxBits(const ZPoly &p) {
    size_t b = 0;
    for (const Int &c : p) b = std::max(b, mpz_sizeinbase(c.get(), 2));
    return b;
}

// R with lc(b)^(deg a - deg b + 1) a = Q b + R; *mulSign is the sign of that multiplier.
ZPoly PseudoRemainder(ZPoly r, const ZPoly &b, int *mulSign) {
    const int db = int(b.size()) - 1, da = int(r.size()) - 1;
    const mpz_srcptr lc = b.back().get();
    *mulSign = (mpz_sgn(lc) > 0 || (da - db + 1) % 2 == 0) ? 1 : -1;
    Int c;
    for (int k = da; k >= db; --k) {
        mpz_set(c.get(), r[k].get());
        for (int j = 0; j < k; ++j) mpz_mul(r[j].get(), r[j].get(), lc);
        for (int j = 0; j < db; ++j) mpz_submul(r[j + k - db].get(), c.get(), b[j].get());
        mpz_set_ui(r[k].get(), 0);
    }
    Trim(r);
    return r;
}

// p / g for g | p over the integers (g primitive, so the quotient is integral: Gauss's lemma).
ZPoly ExactQuotient(ZPoly r, const ZPoly &g) {
    const int dg = int(g.size()) - 1, dr = int(r.size()) - 1;
    ZPoly h(dr - dg + 1);
    for (int k = dr; k >= dg; --k) {
        mpz_divexact(h[k - dg].get(), r[k].get(), g.back().get());
        for (int j = 0; j <= dg; ++j) mpz_submul(r[j + k - dg].get(), h[k - dg].get(), g[j].get());
    }
    Trim(h);
    return h;
}

// Sturm sequence q, q', -rem, ... (each a positive multiple of the classical member). False when
// a coefficient outgrows kMaxBits.
bool BuildSturm(const ZPoly &q, std::vector<ZPoly> &seq) {
    seq.clear();
    seq.push_back(q);
    seq.push_back(Derivative(q));
    MakePrimitive(seq.back());
    while (seq.back().size() > 1) {
        int mulSign;
        ZPoly r = PseudoRemainder(seq[seq.size() - 2], seq.back(), &mulSign);
        if (r.empty()) break;
        if (mulSign > 0)
            for (Int &c : r) mpz_neg(c.get(), c.get());
        MakePrimitive(r);
        if (MaxBits(r) > kMaxBits) return false;
        seq.push_back(std::move(r));
    }
    return true;
}

// x = m 2^e, exactly.
struct Dyadic {
    Int m;
    long e = 0;
};

Dyadic ToDyadic(Quad x) {
    Dyadic d;
    if (x == 0) return d;
    int ex;
    Quad f = frexpq(fabsq(x), &ex);
    Quad M = ldexpq(f, 113);  // an integer below 2^113
    uint64_t hi = uint64_t(M * Quad(0x1p-64));
    uint64_t lo = uint64_t(M - Quad(hi) * Quad(0x1p64));
    mpz_set_ui(d.m.get(), hi);
    mpz_mul_2exp(d.m.get(), d.m.get(), 64);
    mpz_add_ui(d.m.get(), d.m.get(), lo);
    d.e = ex - 113;
    // Fewer bits make the exact evaluation cheaper.
    mp_bitcnt_t z = mpz_scan1(d.m.get(), 0);
    mpz_fdiv_q_2exp(d.m.get(), d.m.get(), z);
    d.e += long(z);
    if (x < 0) mpz_neg(d.m.get(), d.m.get());
    return d;
}

// Exact sign of p at m 2^e: Horner on p(x) 2^(k n) for e = -k < 0.
int ExactSign(const ZPoly &p, const Dyadic &x) {
    const int n = int(p.size()) - 1;
    if (n < 0) return 0;
    Int acc(p[n]), t;
    if (x.e >= 0) {
        Int X;
        mpz_mul_2exp(X.get(), x.m.get(), x.e);
        for (int i = n - 1; i >= 0; --i) {
            mpz_mul(acc.get(), acc.get(), X.get());
            mpz_add(acc.get(), acc.get(), p[i].get());
        }
    } else {
        const unsigned long k = -x.e;
        for (int i = n - 1; i >= 0; --i) {
            mpz_mul(acc.get(), acc.get(), x.m.get());
            mpz_mul_2exp(t.get(), p[i].get(), k * (n - i));
            mpz_add(acc.get(), acc.get(), t.get());
        }
    }
    return mpz_sgn(acc.get());
}

// mpz to __float128 scaled by 2^-shift: truncated to 113 bits (relative error < 2^-112).
Quad ToQuad(mpz_srcptr z, long shift, bool *exact, bool *underflow) {
    if (mpz_sgn(z) == 0) return 0;
    long bits = long(mpz_sizeinbase(z, 2));
    long drop = std::max(0L, bits - 113);
    Int a;
    mpz_abs(a.get(), z);
    if (drop > 0) {
        if (long(mpz_scan1(a.get(), 0)) < drop) *exact = false;
        mpz_fdiv_q_2exp(a.get(), a.get(), drop);
    }
    long e = drop - shift;
    if (bits - shift < -16000) *underflow = true;
    Quad v = Quad(uint64_t(mpz_getlimbn(a.get(), 1))) * Quad(0x1p64) +
             Quad(uint64_t(mpz_getlimbn(a.get(), 0)));
    v = ldexpq(v, int(e));
    return mpz_sgn(z) < 0 ? -v : v;
}

// A polynomial for the fast path: __float128 coefficients (scaled by a power of two).
struct QuadPoly {
    std::vector<Quad> c;
    bool usable = true;
    int extra = 0;  // bound slack for rounded coefficients
};

QuadPoly ToQuadPoly(const ZPoly &p) {
    QuadPoly q;
    bool exact = true, underflow = false;
    long shift = long(MaxBits(p));
    for (const Int &c : p) q.c.push_back(ToQuad(c.get(), shift, &exact, &underflow));
    q.usable = !underflow && !q.c.empty();
    q.extra = exact ? 0 : 2;
    return q;
}

// The double of ordinal k (the bit pattern as a signed magnitude), as __float128; one past the
// largest finite double is 2^1024 (the end of DBL_MAX's rounding cell is halfway to it).
const int64_t kOrdMax = [] {
    double m = std::numeric_limits<double>::max();
    int64_t b;
    std::memcpy(&b, &m, 8);
    return b;
}();

int64_t Ord(double x) {
    if (x == 0) return 0;
    int64_t b;
    std::memcpy(&b, &x, 8);
    return b < 0 ? -(b & std::numeric_limits<int64_t>::max()) : b;
}

double FromOrd(int64_t k) {
    uint64_t b = k < 0 ? (uint64_t(-k) | (uint64_t(1) << 63)) : uint64_t(k);
    double x;
    std::memcpy(&x, &b, 8);
    return x;
}

Quad QuadOfOrd(int64_t k) {
    if (k > kOrdMax) return kQuad2p1024;
    if (k < -kOrdMax) return -kQuad2p1024;
    return FromOrd(k);
}

// The boundary between the cells of doubles k and k + 1: their midpoint (exact in __float128).
Quad Half(int64_t k) { return (QuadOfOrd(k) + QuadOfOrd(k + 1)) / 2; }

int64_t Mid(int64_t i, int64_t j) { return i + int64_t((uint64_t(j) - uint64_t(i)) / 2); }

class Solver {
  public:
    // p: the exact integer polynomial; dc: the same (up to a positive power of two) as doubles.
    Solver(const ZPoly &p, const double *dc, int n) : dc_(dc), n_(n), q_(p) {}

    bool Prepare() {
        if (!BuildSturm(q_, sturm_)) return false;
        if (sturm_.back().size() > 1) {
            // gcd(p, p') is not constant: solve its square-free part, which has the same
            // distinct roots, all simple.
            ZPoly g = sturm_.back();
            MakePrimitive(g);
            q_ = ExactQuotient(q_, g);
            MakePrimitive(q_);
            qIsInput_ = false;
            if (!BuildSturm(q_, sturm_)) return false;
        }
        for (const ZPoly &s : sturm_) fast_.push_back(ToQuadPoly(s));
        return true;
    }

    // Every cell in [i0, j0] holding a root, ascending.
    bool Run(int64_t i0, int64_t j0, std::vector<double> &out) {
        out_ = &out;
        Boundary L = At(i0 - 1), R = At(j0);
        Range(i0, j0, L, R);
        return !gaveUp_;
    }

  private:
    // A cell boundary (after cell k) with its Sturm count w (variations, plus one if q vanishes
    // there and the tie goes to the cell on the right), so that the roots counted in the cells
    // strictly between two boundaries are L.w - R.w; s: the sign of q there.
    struct Boundary {
        int w = 0, s = 0;
    };

    int Sign(size_t member, Quad x) {
        const QuadPoly &f = fast_[member];
        if (f.usable) {
            int s = HornerWithBound<Quad>(f.c.data(), int(f.c.size()) - 1, x, Quad(0x1p-113),
                                          kQuadTiny, f.extra)
                        .Sign();
            if (s != 2) return s;
        }
        if (++exactEvals_ > kMaxExactEvals) gaveUp_ = true;
        return ExactSign(sturm_[member], ToDyadic(x));
    }

    int SignQ(Quad x) {
        if (qIsInput_) {
            double d = double(x);
            if (Quad(d) == x) {
                int s = HornerWithBound<double>(dc_, n_, d, 0x1p-53, 0x1p-1074).Sign();
                if (s != 2) return s;
            }
        }
        return Sign(0, x);
    }

    Boundary At(int64_t k) {
        Quad h = Half(k);
        Boundary b;
        b.s = SignQ(h);
        int v = 0, prev = b.s;
        for (size_t i = 1; i < sturm_.size(); ++i) {
            int s = Sign(i, h);
            if (s == 0) continue;
            if (prev != 0 && s != prev) ++v;
            prev = s;
        }
        b.w = v + (b.s == 0 && (k + 1) % 2 == 0);
        return b;
    }

    void Emit(int64_t k) {
        double x = FromOrd(k);
        if (out_->empty() || out_->back() != x) out_->push_back(x);
    }

    void Range(int64_t i, int64_t j, const Boundary &L, const Boundary &R) {
        if (gaveUp_ || L.w - R.w <= 0) return;
        if (i == j) return Emit(i);
        if (L.w - R.w == 1 && L.s != 0) return Refine(i, j, L.s);
        int64_t m = Mid(i, j);
        Boundary M = At(m);
        Range(i, m, L, M);
        Range(m + 1, j, M, R);
    }

    // Cells i < j hold exactly one root, and q's sign at their left boundary is sL != 0: bisect
    // on q's sign alone.
    void Refine(int64_t i, int64_t j, int sL) {
        int si = SignQ(QuadOfOrd(i));
        if (si == 0 || si != sL) return Emit(i);  // at d_i, or between the boundary and d_i
        int sj = SignQ(QuadOfOrd(j));
        if (sj == 0) return Emit(j);
        if (sj == si) return Emit(j);  // past d_j, before the right boundary
        int64_t a = i, b = j;
        while (uint64_t(b) - uint64_t(a) > 1) {  // ordinals span up to 2^64
            int64_t m = Mid(a, b);
            int s = SignQ(QuadOfOrd(m));
            if (s == 0) return Emit(m);
            (s == si ? a : b) = m;
        }
        // The root lies strictly between the adjacent doubles a and b: round to nearest.
        int sh = SignQ(Half(a));
        if (sh == 0) return Emit(a % 2 == 0 ? a : b);
        Emit(sh == si ? b : a);
    }

    const double *dc_;
    int n_;
    ZPoly q_;
    bool qIsInput_ = true;
    std::vector<ZPoly> sturm_;
    std::vector<QuadPoly> fast_;
    std::vector<double> *out_ = nullptr;
    int exactEvals_ = 0;
    bool gaveUp_ = false;
};

}  // namespace

CertifiedStatus CertifiedRoots(std::span<const double> coef, double tMin, double tMax,
                               std::vector<double> &roots) {
    roots.clear();
    int n = int(coef.size()) - 1;
    if (n > kMaxDegree) return CertifiedStatus::kGaveUp;
    if (n < 0 || !(tMin <= tMax)) return CertifiedStatus::kOk;
    for (double c : coef)
        if (!std::isfinite(c)) return CertifiedStatus::kOk;
    while (n >= 0 && coef[n] == 0) --n;
    if (n <= 0) return CertifiedStatus::kOk;  // identically zero, or a non-zero constant
    // Integers: c_i = m_i 2^(e_i) with 53-bit m_i, all scaled by 2^-min(e_i).
    int emin = std::numeric_limits<int>::max();
    for (int i = 0; i <= n; ++i)
        if (coef[i] != 0) emin = std::min(emin, std::ilogb(coef[i]) - 52);
    ZPoly p(n + 1);
    for (int i = 0; i <= n; ++i) {
        if (coef[i] == 0) continue;
        int e = std::ilogb(coef[i]) - 52;
        int64_t m = int64_t(std::ldexp(coef[i], -e));  // exact: 53 bits at most
        mpz_set_si(p[i].get(), long(m));
        mpz_mul_2exp(p[i].get(), p[i].get(), e - emin);
    }
    // Cauchy's bound as a power of two: |r| < 1 + max |c_i / c_n| <= 2^(max(k, 0) + 1).
    int k = std::numeric_limits<int>::min();
    for (int i = 0; i < n; ++i)
        if (coef[i] != 0) k = std::max(k, std::ilogb(coef[i]) - std::ilogb(coef[n]) + 1);
    int be = std::max(k, 0) + 1;
    double bound = be > 1023 ? std::numeric_limits<double>::max() : std::ldexp(1.0, be);
    double lo = std::max(tMin, -bound), hi = std::min(tMax, bound);
    if (!(lo <= hi)) return CertifiedStatus::kOk;
    Solver s(p, coef.data(), n);
    if (!s.Prepare() || !s.Run(Ord(lo), Ord(hi), roots)) {
        roots.clear();
        return CertifiedStatus::kGaveUp;
    }
    return CertifiedStatus::kOk;
}

}  // namespace zs
