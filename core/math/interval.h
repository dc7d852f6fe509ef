// Interval arithmetic on doubles with outward rounding by one relative ulp-sized step per
// operation (cheaper than switching the rounding mode, and still an enclosure: every result is
// widened by more than the rounding error of the operation). An empty interval (NaN bounds) stands
// for "undefined everywhere on the box" (sqrt of a negative interval, for example).
// Source: R. E. Moore, "Interval Analysis" (1966); T. Hickey et al., "Interval arithmetic: from
// principles to implementation" (JACM 2001) for the division, power and trigonometric cases.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace zs {

struct Interval {
    double lo = 0, hi = 0;

    constexpr Interval() = default;
    constexpr Interval(double v) : lo(v), hi(v) {}  // NOLINT: a point is an interval
    constexpr Interval(double l, double h) : lo(l), hi(h) {}

    static Interval Empty() {
        return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    }
    static Interval Entire() {
        return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    }
    bool IsEmpty() const { return !(lo <= hi); }
    bool Contains(double v) const { return lo <= v && v <= hi; }
    double Width() const { return hi - lo; }
    double Mid() const { return 0.5 * (lo + hi); }
    double Mag() const { return std::max(std::abs(lo), std::abs(hi)); }
};

namespace interval_detail {
// One step outward: more than half an ulp of the value, plus the smallest normal for underflow.
inline double Down(double v) {
    return v - (std::abs(v) * 2.3e-16 + std::numeric_limits<double>::min());
}
inline double Up(double v) {
    return v + (std::abs(v) * 2.3e-16 + std::numeric_limits<double>::min());
}
inline Interval Out(double lo, double hi) {
    if (std::isnan(lo) || std::isnan(hi)) return Interval::Entire();
    return {Down(lo), Up(hi)};
}
}  // namespace interval_detail

inline Interval Hull(const Interval &a, const Interval &b) {
    if (a.IsEmpty()) return b;
    if (b.IsEmpty()) return a;
    return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}

inline Interval operator-(const Interval &a) { return {-a.hi, -a.lo}; }
inline Interval operator+(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    return interval_detail::Out(a.lo + b.lo, a.hi + b.hi);
}
inline Interval operator-(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    return interval_detail::Out(a.lo - b.hi, a.hi - b.lo);
}
inline Interval operator*(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    // 0 * inf is taken as 0: the finite factor is exactly zero there.
    auto m = [](double x, double y) { return (x == 0 || y == 0) ? 0.0 : x * y; };
    double p1 = m(a.lo, b.lo), p2 = m(a.lo, b.hi), p3 = m(a.hi, b.lo), p4 = m(a.hi, b.hi);
    return interval_detail::Out(std::min({p1, p2, p3, p4}), std::max({p1, p2, p3, p4}));
}
inline Interval Inverse(const Interval &b) {
    if (b.IsEmpty()) return Interval::Empty();
    if (b.lo <= 0 && b.hi >= 0) return Interval::Entire();
    return interval_detail::Out(1 / b.hi, 1 / b.lo);
}
inline Interval operator/(const Interval &a, const Interval &b) {
    if (a.IsEmpty() || b.IsEmpty()) return Interval::Empty();
    if (b.lo <= 0 && b.hi >= 0) return Interval::Entire();
    double p1 = a.lo / b.lo, p2 = a.lo / b.hi, p3 = a.hi / b.lo, p4 = a.hi / b.hi;
    return interval_detail::Out(std::min({p1, p2, p3, p4}), std::max({p1, p2, p3, p4}));
}

inline Interval Abs(const Interval &a) {
    if (a.IsEmpty()) return a;
    if (a.lo >= 0) return a;
    if (a.hi <= 0) return -a;
    return {0, std::max(-a.lo, a.hi)};
}
inline Interval Sqr(const Interval &a) {
    if (a.IsEmpty()) return a;
    Interval m = Abs(a);
    return {m.lo == 0 ? 0.0 : interval_detail::Down(m.lo * m.lo), interval_detail::Up(m.hi * m.hi)};
}
// Integer powers of any sign base; n may be negative.
inline Interval PowInt(const Interval &a, int n) {
    if (a.IsEmpty()) return a;
    if (n == 0) return {1, 1};
    if (n < 0) return Inverse(PowInt(a, -n));
    auto p = [n](double v) { return std::pow(v, n); };
    if (n % 2 == 1) return interval_detail::Out(p(a.lo), p(a.hi));
    Interval m = Abs(a);
    return {m.lo == 0 ? 0.0 : interval_detail::Down(p(m.lo)), interval_detail::Up(p(m.hi))};
}
// Real powers: defined for a >= 0 only (the negative part of the box is undefined).
inline Interval PowReal(const Interval &a, double c) {
    if (a.IsEmpty() || a.hi < 0) return Interval::Empty();
    double lo = std::max(a.lo, 0.0), hi = a.hi;
    if (c == 0) return {1, 1};
    double pl = std::pow(lo, c), ph = std::pow(hi, c);
    if (c > 0) return {lo == 0 ? 0.0 : interval_detail::Down(pl), interval_detail::Up(ph)};
    return interval_detail::Out(ph, pl);
}
inline Interval Sqrt(const Interval &a) {
    if (a.IsEmpty() || a.hi < 0) return Interval::Empty();
    double lo = std::max(a.lo, 0.0);
    return {lo == 0 ? 0.0 : interval_detail::Down(std::sqrt(lo)),
            interval_detail::Up(std::sqrt(a.hi))};
}
inline Interval Exp(const Interval &a) {
    if (a.IsEmpty()) return a;
    return {std::max(0.0, interval_detail::Down(std::exp(a.lo))),
            interval_detail::Up(std::exp(a.hi))};
}
inline Interval Log(const Interval &a) {
    if (a.IsEmpty() || a.hi <= 0) return Interval::Empty();
    double lo = std::max(a.lo, 0.0);
    return {
        lo == 0 ? -std::numeric_limits<double>::infinity() : interval_detail::Down(std::log(lo)),
        interval_detail::Up(std::log(a.hi))};
}
inline Interval Min(const Interval &a, const Interval &b) {
    if (a.IsEmpty()) return b;
    if (b.IsEmpty()) return a;
    return {std::min(a.lo, b.lo), std::min(a.hi, b.hi)};
}
inline Interval Max(const Interval &a, const Interval &b) {
    if (a.IsEmpty()) return b;
    if (b.IsEmpty()) return a;
    return {std::max(a.lo, b.lo), std::max(a.hi, b.hi)};
}
// cos on an interval: the endpoint values, widened to ±1 where a multiple of π lies inside.
inline Interval Cos(const Interval &a) {
    if (a.IsEmpty()) return a;
    constexpr double kTwoPi = 6.283185307179586;
    if (!(a.Width() < kTwoPi) || !std::isfinite(a.lo)) return {-1, 1};
    double cl = std::cos(a.lo), ch = std::cos(a.hi);
    double lo = std::min(cl, ch), hi = std::max(cl, ch);
    constexpr double kPiD = 3.141592653589793;
    // Multiples k·π in [lo, hi]: even k are maxima, odd k minima.
    double k0 = std::ceil(a.lo / kPiD - 1e-15), k1 = std::floor(a.hi / kPiD + 1e-15);
    for (double k = k0; k <= k1; k += 1) {
        if (std::fmod(std::abs(k), 2.0) == 0)
            hi = 1;
        else
            lo = -1;
    }
    return {std::max(-1.0, lo - 1e-15), std::min(1.0, hi + 1e-15)};
}
inline Interval Sin(const Interval &a) {
    if (a.IsEmpty()) return a;
    return Cos(a - Interval(1.5707963267948966));
}

}  // namespace zs
