// Interval arithmetic on doubles with outward rounding by one relative ulp-sized step per
// operation (cheaper than switching the rounding mode, and still an enclosure: every result is
// widened by more than the rounding error of the operation). An empty interval (NaN bounds) stands
// for "undefined everywhere on the box" (sqrt of a negative interval, for example); a `partial`
// one is undefined on part of the box only: [lo, hi] encloses the values where they are defined,
// and an operation that turns an undefined operand into a number (POV-Ray's max and min, the
// comparisons, select, pow(x, 0)) widens its result by what it gives there (IEEE 1788 calls this
// a decoration). The point semantics these enclose are POV-Ray's (docs/expressions.md).
// Source: R. E. Moore, "Interval Analysis" (1966); T. Hickey et al., "Interval arithmetic: from
// principles to implementation" (JACM 2001) for the division, power and trigonometric cases.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace zs {

struct Interval {
    double lo = 0, hi = 0;
    // Undefined (NaN) at some points of the box, where [lo, hi] does not apply; may be set where
    // no such point exists (conservative), never left unset where one does.
    bool partial = false;

    constexpr Interval() = default;
    constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT: a point is an interval
    constexpr Interval(double l, double h, bool p = false) : lo(l), hi(h), partial(p) {}

    static Interval Empty() {
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    }
    static Interval Entire() {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    bool IsEmpty() const { return !(lo <= hi); }
    // This interval, partial also if `p`.
    constexpr Interval Partial(bool p) const { return {lo, hi, partial || p}; }
    bool Contains(double v) const { return lo <= v && v <= hi; }
    double Width() const { return hi - lo; }
    double Mid() const { return 0.5 * (lo + hi); }
    double Mag() const { return std::max(std::abs(lo), std::abs(hi)); }
};

namespace interval_detail {
// One step outward: more than half an ulp of the value, plus the smallest normal for underflow.
// An overflow (±inf) bounds from the inside by ±DBL_MAX, so that no end becomes inf - inf = NaN
// (2^6561: ExprFuzzRegression.OverflowStaysAnInterval).
inline double Down(double v) {
    if (std::isinf(v)) return v > 0 ? std::numeric_limits<double>::max() : v;
    return v - (std::abs(v) * 2.3e-16 + std::numeric_limits<double>::min());
}
inline double Up(double v) {
    if (std::isinf(v)) return v < 0 ? -std::numeric_limits<double>::max() : v;
    return v + (std::abs(v) * 2.3e-16 + std::numeric_limits<double>::min());
}
// A NaN end (inf − inf, 0 · inf at a corner) means undefined somewhere: the whole line, partial.
inline Interval Out(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return Interval::Entire().Partial(true);
    return {Down(lo), Up(hi)};
}
inline bool HasInfinity(const Interval &a) { return std::isinf(a.lo) || std::isinf(a.hi); }
inline bool HasZero(const Interval &a) { return a.lo <= 0 && a.hi >= 0; }
}  // namespace interval_detail

// The values of both (a set union: partial if either is).
inline Interval Hull(const Interval &a, const Interval &b) {
    if (a.IsEmpty()) return b;
    if (b.IsEmpty()) return a;
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi), a.partial || b.partial};
}

inline Interval operator-(const Interval &a) { return {-a.hi, -a.lo, a.partial}; }
inline Interval operator+(const Interval &a, const Interval &b) {
    using namespace interval_detail;
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    // inf + (−inf) is NaN.
    const bool nan =
        (a.hi == INFINITY && b.lo == -INFINITY) || (a.lo == -INFINITY && b.hi == INFINITY);
    return Out(a.lo + b.lo, a.hi + b.hi).Partial(a.partial || b.partial || nan);
}
inline Interval operator-(const Interval &a, const Interval &b) {
    using namespace interval_detail;
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    const bool nan =
        (a.hi == INFINITY && b.hi == INFINITY) || (a.lo == -INFINITY && b.lo == -INFINITY);
    return Out(a.lo - b.hi, a.hi - b.lo).Partial(a.partial || b.partial || nan);
}
inline Interval operator*(const Interval &a, const Interval &b) {
    using namespace interval_detail;
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    // 0 * inf is taken as 0 for the bounds (the finite factor is exactly zero there); at such a
    // point the product is NaN, so the result is partial.
    auto m = [](double x, double y) { return (x == 0 || y == 0) ? 0.0 : x * y; };
    double p1 = m(a.lo, b.lo), p2 = m(a.lo, b.hi), p3 = m(a.hi, b.lo), p4 = m(a.hi, b.hi);
    const bool nan = (HasZero(a) && HasInfinity(b)) || (HasZero(b) && HasInfinity(a));
    return Out(std::min({p1, p2, p3, p4}), std::max({p1, p2, p3, p4}))
        .Partial(a.partial || b.partial || nan);
}
inline Interval Inverse(const Interval &b) {
    if (b.IsEmpty()) return Interval::Empty();
    if (b.lo <= 0 && b.hi >= 0) return Interval::Entire().Partial(b.partial);
    return interval_detail::Out(1 / b.hi, 1 / b.lo).Partial(b.partial);
}
inline Interval operator/(const Interval &a, const Interval &b) {
    using namespace interval_detail;
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    // 0 / 0 and inf / inf are NaN.
    const bool nan = (HasZero(a) && HasZero(b)) || (HasInfinity(a) && HasInfinity(b));
    const bool partial = a.partial || b.partial || nan;
    if (b.lo <= 0 && b.hi >= 0) return Interval::Entire().Partial(partial);
    double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
    return Out(std::min({p1, p2, p3, p4}), std::max({p1, p2, p3, p4})).Partial(partial);
}

inline Interval Abs(const Interval &a) {
    if (a.IsEmpty()) return a;
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0, std::max(-a.lo, a.hi), a.partial};
}
inline Interval Sqr(const Interval &a) {
    if (a.IsEmpty()) return a;
    Interval m = Abs(a);
    return {m.lo == 0 ? 0.0 : interval_detail::Down(m.lo * m.lo), interval_detail::Up(m.hi * m.hi),
            a.partial};
}
namespace interval_detail {
// Small integer powers by repeated squaring instead of libm's pow, which a Dual<Interval>
// evaluation would call four times per power (docs/bench.md, "Measurements cited by the code"). A
// chain of multiplications that makes v^n has a relative error below (n − 1) half-ulps, whatever
// the chain; the result is widened by 2n steps of Down/Up's size instead of one.
constexpr int kMulPowMax = 64;
inline double MulPow(double v, int n) {
    double r = 1;
    for (double b = v;; b *= b) {
        if (n & 1) r *= b;
        if ((n >>= 1) == 0) return r;
    }
}
inline double DownN(double v, int n) {
    if (std::isinf(v)) return v > 0 ? std::numeric_limits<double>::max() : v;
    return v - 2 * n * (std::abs(v) * 2.3e-16 + std::numeric_limits<double>::min());
}
inline double UpN(double v, int n) {
    if (std::isinf(v)) return v < 0 ? -std::numeric_limits<double>::max() : v;
    return v + 2 * n * (std::abs(v) * 2.3e-16 + std::numeric_limits<double>::min());
}
}  // namespace interval_detail

// Integer powers of any sign base; n may be negative.
// x^0 = 1 everywhere, at an undefined x too (C's pow(NaN, 0)).
inline Interval PowInt(const Interval &a, int n) {
    if (n == 0) return {1, 1};
    if (a.IsEmpty()) return a;
    if (n < 0) return Inverse(PowInt(a, -n));
    using namespace interval_detail;
    if (n <= kMulPowMax) {
        if (n == 1) return a;
        if (n % 2 == 1) {
            const double lo = MulPow(a.lo, n), hi = MulPow(a.hi, n);
            if (std::isnan(lo) || std::isnan(hi)) return Interval::Entire().Partial(true);
            return {DownN(lo, n), UpN(hi, n), a.partial};
        }
        Interval m = Abs(a);
        return {m.lo == 0 ? 0.0 : std::max(0.0, DownN(MulPow(m.lo, n), n)), UpN(MulPow(m.hi, n), n),
                a.partial};
    }
    auto p = [n](double v) { return std::pow(v, n); };
    if (n % 2 == 1) return Out(p(a.lo), p(a.hi)).Partial(a.partial);
    Interval m = Abs(a);
    return {m.lo == 0 ? 0.0 : Down(p(m.lo)), Up(p(m.hi)), a.partial};
}
// Real powers: defined for a >= 0 only (the negative part of the box is undefined), except at
// integer exponents; x^0 = 1 everywhere, at an undefined x too (C's pow(NaN, 0)).
inline Interval PowReal(const Interval &a, double c) {
    if (c == 0) return {1, 1};
    if (a.IsEmpty()) return a;
    // C's pow(x, ±inf) depends on |x| only (0 or inf, 1 at |x| = 1), for negative x too: an
    // infinite exponent is neither odd nor a real power of a negative base, so no sign is flipped
    // (x^log(0): ExprFuzzRegression.InfiniteExponentsDependOnTheMagnitudeOnly).
    if (std::isinf(c) && a.lo < 0) return PowReal(Abs(a), c).Partial(a.partial);
    // And pow(-inf, c) is defined for every c: inf for c > 0, 0 for c < 0 (signed for odd
    // integers, below). A box reaching -inf holds that value; its finite negatives are undefined
    // for a real power (log10(0)^0.2 is inf: fuzz_expression).
    if (a.lo == -INFINITY && c != std::floor(c)) {
        const double atInf = c > 0 ? INFINITY : 0.0;
        const Interval rest = a.hi >= 0 ? PowReal(Interval(0, a.hi), c) : Interval::Empty();
        return Hull(rest, Interval(atInf, atInf)).Partial(a.partial || a.hi > -INFINITY);
    }
    // An integer exponent too large for PowInt (|c| > 2^30) is still an integer: C's pow is
    // defined for negative bases there, even or odd (x^21111111111).
    if (c == std::floor(c) && a.lo < 0) {
        const bool odd = std::fmod(c, 2.0) != 0;
        if (!odd) return PowReal(Abs(a), c);
        return Hull(a.hi > 0 ? PowReal(Interval(0, a.hi), c) : Interval::Empty(),
                    -PowReal(Interval(0, -a.lo), c))
            .Partial(a.partial);
    }
    const bool partial = a.partial || a.lo < 0;
    if (a.hi < 0) return Interval::Empty();
    double lo = std::max(a.lo, 0.0), hi = a.hi;
    double pl = std::pow(lo, c), ph = std::pow(hi, c);
    if (c > 0) return {lo == 0 ? 0.0 : interval_detail::Down(pl), interval_detail::Up(ph), partial};
    return interval_detail::Out(ph, pl).Partial(partial);
}
inline Interval Sqrt(const Interval &a) {
    if (a.IsEmpty() || a.hi < 0) return Interval::Empty();
    double lo = std::max(a.lo, 0.0);
    return {lo == 0 ? 0.0 : interval_detail::Down(std::sqrt(lo)),
            interval_detail::Up(std::sqrt(a.hi)), a.partial || a.lo < 0};
}
inline Interval Exp(const Interval &a) {
    if (a.IsEmpty()) return a;
    return {std::max(0.0, interval_detail::Down(std::exp(a.lo))),
            interval_detail::Up(std::exp(a.hi)), a.partial};
}
inline Interval Log(const Interval &a) {
    // log(0) = -inf, as at a point (0^y = exp(y log 0) = 0 for y > 0).
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (a.IsEmpty() || a.hi < 0) return Interval::Empty();
    const bool partial = a.partial || a.lo < 0;
    if (a.hi == 0) return {-kInf, -kInf, partial};
    double lo = std::max(a.lo, 0.0);
    return {lo == 0 ? -kInf : interval_detail::Down(std::log(lo)),
            interval_detail::Up(std::log(a.hi)), partial};
}
// a^b with b varying, as C's pow: for a >= 0 it is exp(b log a); a negative base is defined
// only at integer exponents, so a box reaching a < 0 with an integer in b's range is enclosed
// by the whole line. A single exponent value is an integer or a real power.
inline Interval PowVar(const Interval &a, const Interval &b) {
    // C's pow(x, 0) and pow(1, y) are 1 even for an undefined (NaN) x or y: pow(x, .4)^y is 1 at
    // x < 0, y = 0 (fuzz_expression).
    const bool oneFromUndefinedBase =
        (a.IsEmpty() || a.partial) && !b.IsEmpty() && b.lo <= 0 && b.hi >= 0;
    const bool oneFromUndefinedExponent =
        (b.IsEmpty() || b.partial) && !a.IsEmpty() && a.lo <= 1 && a.hi >= 1;
    Interval r;
    if (a.IsEmpty() || b.IsEmpty()) {
        // Undefined wherever the 1 of pow(x, 0) or pow(1, y) does not apply.
        if (oneFromUndefinedBase) return {1, 1, !(b.lo == 0 && b.hi == 0 && !b.partial)};
        if (oneFromUndefinedExponent) return {1, 1, !(a.lo == 1 && a.hi == 1 && !a.partial)};
        return Interval::Empty();
    } else if (b.lo == b.hi) {
        r = b.lo == std::floor(b.lo) && std::abs(b.lo) <= 0x1p30 ? PowInt(a, int(b.lo))
                                                                 : PowReal(a, b.lo);
        r = r.Partial(b.partial);
    } else if (a.lo < 0 && std::floor(b.hi) >= std::ceil(b.lo)) {
        r = Interval::Entire().Partial(true);  // defined at the integers of b only
    } else {
        r = Exp(b * Log(a));
        if (a.lo == -INFINITY) {
            // pow(-inf, y) is inf for y > 0, 0 for y < 0 and 1 at 0 (C's pow; odd integers, the
            // signed exceptions, are not in b here): held apart from the undefined finite
            // negatives, so that a box reaching -inf is not empty (log(0^z)^(x^y),
            // fuzz_expression).
            const Interval atInf = b.lo > 0   ? Interval(INFINITY, INFINITY)
                                   : b.hi < 0 ? Interval(0.0)
                                              : Interval(0, INFINITY);
            r = Hull(r, atInf).Partial(r.partial || a.partial || b.partial || a.hi > -INFINITY);
        }
    }
    if (oneFromUndefinedBase || oneFromUndefinedExponent) r = Hull(r, Interval(1.0));
    return r;
}
// POV-Ray's max and min (measured: docs/expressions.md): max(a, b) = a < b ? b : a and
// min(a, b) = a < b ? a : b, so an undefined b gives a in max and an undefined a gives b in min,
// while the other undefined operand makes the result undefined. Where an operand is undefined
// on part of the box, the result there is the other operand.
inline Interval Max(const Interval &a, const Interval &b) {
    if (a.IsEmpty()) return a;
    if (b.IsEmpty()) return a;
    Interval r{std::max(a.lo, b.lo), std::max(a.hi, b.hi), a.partial};
    if (b.partial) r = Hull(r, a);
    return r;
}
inline Interval Min(const Interval &a, const Interval &b) {
    if (a.IsEmpty()) return b;
    if (b.IsEmpty()) return b;
    Interval r{std::min(a.lo, b.lo), std::min(a.hi, b.hi), b.partial};
    if (a.partial) r = Hull(r, b);
    return r;
}
// cos on an interval: the endpoint values, widened to ±1 where a multiple of π lies inside.
inline Interval Cos(const Interval &a) {
    if (a.IsEmpty()) return a;
    constexpr double kTwoPi = 6.283185307179586;
    // Far from 0 the multiples of π below are no longer told apart by a.lo / π, and k + 1 == k
    // there, so a loop over them would not end: beyond 2^40 the enclosure is [-1, 1]
    // (ExprFuzzRegression.CosineOfHugeArgumentsEnds).
    // cos(±inf) is NaN.
    const bool partial = a.partial || interval_detail::HasInfinity(a);
    if (!(a.Width() < kTwoPi) || !(std::abs(a.lo) < 0x1p40 && std::abs(a.hi) < 0x1p40))
        return {-1, 1, partial};
    double cl = std::cos(a.lo), ch = std::cos(a.hi);
    double lo = std::min(cl, ch), hi = std::max(cl, ch);
    constexpr double kPiD = 3.141592653589793;
    // Multiples k·π in [lo, hi] (at most three, the width being below 2π): even k are maxima,
    // odd k minima. The quotient x / π is off by a few ulps of k (and kPiD by 1.2e-16 of π):
    // the slack grows with |x| so that no extremum at an end is missed.
    const double slack = 1e-15 + 1e-15 * std::max(std::abs(a.lo), std::abs(a.hi));
    double k0 = std::ceil(a.lo / kPiD - slack), k1 = std::floor(a.hi / kPiD + slack);
    for (double k = k0; k <= k1 && k <= k0 + 2; k += 1) {
        if (std::fmod(std::abs(k), 2.0) == 0)
            hi = 1;
        else
            lo = -1;
    }
    return {std::max(-1.0, lo - 1e-15), std::min(1.0, hi + 1e-15), partial};
}
inline Interval Sin(const Interval &a) {
    if (a.IsEmpty()) return a;
    return Cos(a - Interval(1.5707963267948966));
}

// ---- inverse trigonometric, hyperbolic, rounding and comparison functions
namespace interval_detail {
constexpr double kPiI = 3.141592653589793;
constexpr double kHalfPi = 1.5707963267948966;
// Monotone non-decreasing f on [lo, hi], widened outward by more than f's rounding error (libm's
// transcendental functions are within a few ulps: 4 steps of 2.3e-16 relative).
template <class F>
Interval Increasing(F f, double lo, double hi) {
    double a = f(lo), b = f(hi);
    return {
        std::isinf(a) ? Down(a) : a - (std::abs(a) * 1e-15 + std::numeric_limits<double>::min()),
        std::isinf(b) ? Up(b) : b + (std::abs(b) * 1e-15 + std::numeric_limits<double>::min())};
}
inline Interval Clip(const Interval &a, double lo, double hi) {
    return {std::max(a.lo, lo), std::min(a.hi, hi)};
}
}  // namespace interval_detail

// tan: monotone between its poles; the whole line when a pole (π/2 + kπ) may lie inside.
inline Interval Tan(const Interval &a) {
    using namespace interval_detail;
    if (a.IsEmpty()) return a;
    if (!std::isfinite(a.lo) || !std::isfinite(a.hi)) return Interval::Entire().Partial(true);
    double kl = std::floor((a.lo - kHalfPi) / kPiI - 1e-12);
    double kh = std::floor((a.hi - kHalfPi) / kPiI + 1e-12);
    if (kl != kh) return Interval::Entire().Partial(a.partial);
    return Increasing([](double v) { return std::tan(v); }, a.lo, a.hi).Partial(a.partial);
}
// asin, acos, atanh, acosh: the part of the box outside the domain is undefined (as for sqrt).
inline Interval Asin(const Interval &a) {
    if (a.IsEmpty() || a.hi < -1 || a.lo > 1) return Interval::Empty();
    Interval c = interval_detail::Clip(a, -1, 1);
    Interval r = interval_detail::Increasing([](double v) { return std::asin(v); }, c.lo, c.hi);
    return interval_detail::Clip(r, -interval_detail::kHalfPi - 1e-15,
                                 interval_detail::kHalfPi + 1e-15)
        .Partial(a.partial || a.lo < -1 || a.hi > 1);
}
inline Interval Acos(const Interval &a) {
    if (a.IsEmpty() || a.hi < -1 || a.lo > 1) return Interval::Empty();
    Interval c = interval_detail::Clip(a, -1, 1);
    Interval r = -interval_detail::Increasing([](double v) { return -std::acos(v); }, c.lo, c.hi);
    return interval_detail::Clip(r, 0, interval_detail::kPiI + 1e-15)
        .Partial(a.partial || a.lo < -1 || a.hi > 1);
}
inline Interval Atan(const Interval &a) {
    if (a.IsEmpty()) return a;
    Interval r = interval_detail::Increasing([](double v) { return std::atan(v); }, a.lo, a.hi);
    return interval_detail::Clip(r, -interval_detail::kHalfPi - 1e-15,
                                 interval_detail::kHalfPi + 1e-15)
        .Partial(a.partial);
}
// True when atan2 is discontinuous or undefined somewhere on the box: the box touches the origin
// or crosses the branch cut (the negative x-axis).
inline bool Atan2Cut(const Interval &y, const Interval &x) {
    return x.lo <= 0 && y.lo <= 0 && y.hi >= 0;
}
// atan2(y, x) over a box: away from the origin and the cut, the box's angular range is spanned
// by its corners.
inline Interval Atan2(const Interval &y, const Interval &x) {
    if (y.IsEmpty() || x.IsEmpty()) return Interval::Empty();
    constexpr double kP = interval_detail::kPiI + 1e-15;
    const bool partial = y.partial || x.partial;
    if (Atan2Cut(y, x)) return {-kP, kP, partial};
    double c[4] = {std::atan2(y.lo, x.lo), std::atan2(y.lo, x.hi), std::atan2(y.hi, x.lo),
                   std::atan2(y.hi, x.hi)};
    double lo = *std::min_element(c, c + 4), hi = *std::max_element(c, c + 4);
    return {std::max(-kP, lo - (std::abs(lo) * 1e-15 + 1e-300)),
            std::min(kP, hi + (std::abs(hi) * 1e-15 + 1e-300)), partial};
}
// log10(0) = -inf, as log's.
inline Interval Log10(const Interval &a) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    if (a.IsEmpty() || a.hi < 0) return Interval::Empty();
    const bool partial = a.partial || a.lo < 0;
    if (a.hi == 0) return {-kInf, -kInf, partial};
    if (a.lo <= 0)
        return {-kInf,
                interval_detail::Increasing([](double v) { return std::log10(v); }, a.hi, a.hi).hi,
                partial};
    return interval_detail::Increasing([](double v) { return std::log10(v); }, a.lo, a.hi)
        .Partial(partial);
}
inline Interval Sinh(const Interval &a) {
    if (a.IsEmpty()) return a;
    return interval_detail::Increasing([](double v) { return std::sinh(v); }, a.lo, a.hi)
        .Partial(a.partial);
}
inline Interval Cosh(const Interval &a) {
    if (a.IsEmpty()) return a;
    Interval m = Abs(a);
    Interval r = interval_detail::Increasing([](double v) { return std::cosh(v); }, m.lo, m.hi);
    return {std::max(1.0, r.lo), r.hi, a.partial};
}
inline Interval Tanh(const Interval &a) {
    if (a.IsEmpty()) return a;
    Interval r = interval_detail::Increasing([](double v) { return std::tanh(v); }, a.lo, a.hi);
    return interval_detail::Clip(r, -1, 1).Partial(a.partial);
}
inline Interval Asinh(const Interval &a) {
    if (a.IsEmpty()) return a;
    return interval_detail::Increasing([](double v) { return std::asinh(v); }, a.lo, a.hi)
        .Partial(a.partial);
}
inline Interval Acosh(const Interval &a) {
    if (a.IsEmpty() || a.hi < 1) return Interval::Empty();
    Interval r = interval_detail::Increasing([](double v) { return std::acosh(v); },
                                             std::max(a.lo, 1.0), a.hi);
    return {std::max(0.0, r.lo), r.hi, a.partial || a.lo < 1};
}
// atanh is defined on the closed [-1, 1]: atanh(±1) = ±inf, as at a point, so a comparison's 1
// or -1 fed to atanh gives ±inf in both evaluators
// (ExprFuzzRegression.AtanhOfOneIsInfiniteAsAtAPoint).
inline Interval Atanh(const Interval &a) {
    if (a.IsEmpty() || a.hi < -1 || a.lo > 1) return Interval::Empty();
    constexpr double kInfD = std::numeric_limits<double>::infinity();
    double lo = a.lo <= -1 ? -kInfD : std::atanh(a.lo);
    double hi = a.hi >= 1 ? kInfD : std::atanh(a.hi);
    if (!std::isinf(lo)) lo -= std::abs(lo) * 1e-15 + 1e-300;
    if (!std::isinf(hi)) hi += std::abs(hi) * 1e-15 + 1e-300;
    return {lo, hi, a.partial || a.lo < -1 || a.hi > 1};
}
// floor, ceil and truncation are exact on doubles and non-decreasing: the enclosure holds every
// integer the box reaches, so a jump inside shows as a wide result.
inline Interval Floor(const Interval &a) {
    if (a.IsEmpty()) return a;
    return {std::floor(a.lo), std::floor(a.hi), a.partial};
}
inline Interval Ceil(const Interval &a) {
    if (a.IsEmpty()) return a;
    return {std::ceil(a.lo), std::ceil(a.hi), a.partial};
}
inline Interval Trunc(const Interval &a) {
    if (a.IsEmpty()) return a;
    return {std::trunc(a.lo), std::trunc(a.hi), a.partial};
}
// POV-Ray's int(): truncation to a 32-bit integer, so that a value outside (−2^31 − 1, 2^31) and
// an undefined one give −2^31 (measured in POV-Ray 3.7: int(3e9) = int(sqrt(−1)) = −2147483648;
// docs/expressions.md). Defined everywhere.
inline Interval PovInt(const Interval &a) {
    constexpr double kMin = -2147483648.0, kMax = 2147483647.0;
    if (a.IsEmpty()) return {kMin, kMin};
    const bool wraps = a.partial || a.lo <= kMin - 1 || a.hi >= kMax + 1;
    const double lo = std::max(a.lo, kMin), hi = std::min(a.hi, kMax);
    if (!(lo <= hi)) return {kMin, kMin};
    return {wraps ? kMin : std::trunc(lo), std::trunc(hi)};
}
// POV-Ray's mod(a, b) = a − b·int(a/b) (C's fmod): where int(a/b) is one integer on the box it is
// that linear function; elsewhere the result has a's sign and |r| ≤ min(|a|, |b|).
inline Interval Mod(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    // fmod(x, 0) and fmod(±inf, y) are NaN.
    const bool partial =
        a.partial || b.partial || interval_detail::HasZero(b) || interval_detail::HasInfinity(a);
    Interval q = Trunc(a / b);
    if (q.lo == q.hi && std::isfinite(q.lo)) return (a - b * Interval(q.lo)).Partial(partial);
    double m = b.Mag();
    return {a.lo < 0 ? std::max(a.lo, -m) : 0.0, a.hi > 0 ? std::min(a.hi, m) : 0.0, partial};
}
// Comparisons give 1 (surely true), 0 (surely false) or [0, 1] (either, somewhere on the box).
// An undefined operand compares false, as NaN does at a point: on the whole box (empty) the
// answer is 0, on part of it (partial) 0 is one of the answers. Comparisons are defined
// everywhere.
namespace interval_detail {
inline Interval Compared(double answer, const Interval &a, const Interval &b) {
    if (a.partial || b.partial) return {std::min(answer, 0.0), std::max(answer, 0.0)};
    return {answer, answer};
}
}  // namespace interval_detail
inline Interval Less(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return {0, 0};
    if (a.hi < b.lo) return interval_detail::Compared(1, a, b);
    if (a.lo >= b.hi) return {0, 0};
    return {0, 1};
}
inline Interval LessEqual(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return {0, 0};
    if (a.hi <= b.lo) return interval_detail::Compared(1, a, b);
    if (a.lo > b.hi) return {0, 0};
    return {0, 1};
}
inline Interval Equal(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return {0, 0};
    if (a.lo == a.hi && b.lo == b.hi && a.lo == b.lo) return interval_detail::Compared(1, a, b);
    if (a.hi < b.lo || b.hi < a.lo) return {0, 0};
    return {0, 1};
}
// Truth of a value (nonzero): 1 surely, 0 surely not, -1 unknown. Undefined is true, as NaN is at
// a point (NaN != 0): on the whole box (empty) the answer is 1; where part of the box is
// undefined, a value that is 0 elsewhere is unknown.
inline int Truth(const Interval &a) {
    if (a.IsEmpty()) return 1;
    if (a.lo > 0 || a.hi < 0) return 1;
    if (a.lo == 0 && a.hi == 0) return a.partial ? -1 : 0;
    return -1;
}
inline Interval TruthValue(int t) {
    return t == 1 ? Interval(1, 1) : t == 0 ? Interval(0, 0) : Interval(0, 1);
}

}  // namespace zs
