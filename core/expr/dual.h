// Forward-mode automatic differentiation with one derivative direction, over doubles or
// intervals, and the numeric primitives the expression evaluator needs for each scalar type.
// Source: L. B. Rall, "Automatic Differentiation: Techniques and Applications" (1981).
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "core/math/interval.h"

namespace zs {

template <class T>
struct Dual {
    T v{}, d{};
};

namespace num {

// Three-valued comparison a < 0: 1 surely, 0 surely not, -1 unknown (an interval straddling 0,
// or negative where defined but undefined elsewhere: NaN < 0 is false).
inline int Negative(double a) { return a < 0 ? 1 : 0; }
inline int Negative(const Interval &a) {
    if (a.IsEmpty()) return 0;
    if (a.hi < 0) return a.partial ? -1 : 1;
    if (a.lo >= 0) return 0;
    return -1;
}

// Either value, where a branch may be taken (select, ?:): an undefined branch makes the result
// undefined where it is taken.
inline double Join(double a, double) { return a; }
inline Interval Join(const Interval &a, const Interval &b) {
    return Hull(a, b).Partial(a.IsEmpty() || b.IsEmpty());
}

inline double Abs(double a) { return std::abs(a); }
inline double Sqrt(double a) { return std::sqrt(a); }
inline double Exp(double a) { return std::exp(a); }
inline double Log(double a) { return std::log(a); }
inline double Sin(double a) { return std::sin(a); }
inline double Cos(double a) { return std::cos(a); }
// Small powers by repeated squaring (within n half-ulps), not libm's pow, whose calls would be a
// large share of an isosurface's evaluation time (docs/bench.md, "Measurements cited by the code").
inline double PowInt(double a, int n) {
    if (n >= 1 && n <= interval_detail::kMulPowMax) return interval_detail::MulPow(a, n);
    return std::pow(a, n);
}
inline double PowReal(double a, double c) { return std::pow(a, c); }
inline double PowVar(double a, double b) { return std::pow(a, b); }
inline bool IsZero(double a) { return a == 0; }
// POV-Ray's max and min, NaN included (measured, docs/expressions.md): max(a, NaN) = a but
// max(NaN, a) = NaN; min(NaN, a) = a but min(a, NaN) = NaN.
inline double Max(double a, double b) { return a < b ? b : a; }
inline double Min(double a, double b) { return a < b ? a : b; }
// POV-Ray's int(): a 32-bit truncation; outside its range and at NaN it gives -2^31.
inline double PovInt(double a) {
    return a > -2147483649.0 && a < 2147483648.0 ? std::trunc(a) : -2147483648.0;
}
inline double Sign(double a) { return a > 0 ? 1.0 : a < 0 ? -1.0 : 0.0; }

// Extended precision, for checking hits.
inline int Negative(long double a) { return a < 0 ? 1 : 0; }
inline long double Join(long double a, long double) { return a; }
inline long double Abs(long double a) { return std::fabs(a); }
inline long double Sqrt(long double a) { return std::sqrt(a); }
inline long double Exp(long double a) { return std::exp(a); }
inline long double Log(long double a) { return std::log(a); }
inline long double Sin(long double a) { return std::sin(a); }
inline long double Cos(long double a) { return std::cos(a); }
inline long double PowInt(long double a, int n) { return std::pow(a, n); }
inline long double PowReal(long double a, double c) { return std::pow(a, (long double)c); }
inline long double PowVar(long double a, long double b) { return std::pow(a, b); }
inline bool IsZero(long double a) { return a == 0; }
inline long double Max(long double a, long double b) { return a < b ? b : a; }
inline long double Min(long double a, long double b) { return a < b ? a : b; }

inline double Tan(double a) { return std::tan(a); }
inline double Asin(double a) { return std::asin(a); }
inline double Acos(double a) { return std::acos(a); }
inline double Atan(double a) { return std::atan(a); }
inline double Atan2(double y, double x) { return std::atan2(y, x); }
inline bool Atan2Cut(double, double) { return false; }
inline double Sinh(double a) { return std::sinh(a); }
inline double Cosh(double a) { return std::cosh(a); }
inline double Tanh(double a) { return std::tanh(a); }
inline double Asinh(double a) { return std::asinh(a); }
inline double Acosh(double a) { return std::acosh(a); }
inline double Atanh(double a) { return std::atanh(a); }
inline double Log10(double a) { return std::log10(a); }
inline double Floor(double a) { return std::floor(a); }
inline double Ceil(double a) { return std::ceil(a); }
inline double Trunc(double a) { return std::trunc(a); }
inline double Mod(double a, double b) { return std::fmod(a, b); }  // a − b·int(a/b), POV-Ray's mod
inline double Less(double a, double b) { return a < b ? 1.0 : 0.0; }
inline double LessEqual(double a, double b) { return a <= b ? 1.0 : 0.0; }
inline double Equal(double a, double b) { return a == b ? 1.0 : 0.0; }
// Truth of a value (nonzero): 1 or 0 (an interval may also answer -1, unknown).
inline int Truth(double a) { return a != 0 ? 1 : 0; }
inline double FromTruth(int t, double) { return t == 1 ? 1.0 : 0.0; }
inline Interval FromTruth(int t, const Interval &) { return TruthValue(t); }
// The slope of a piecewise-constant function whose value over the box is v: zero where v is one
// value, unbounded where it may jump (a jump is a Dirac in the derivative: the interval tracer
// must not take the piece for monotone).
inline bool IsPoint(double) { return true; }
inline bool IsPoint(const Interval &a) { return a.lo == a.hi && std::isfinite(a.lo); }
inline double Whole(double) { return std::numeric_limits<double>::quiet_NaN(); }
inline Interval Whole(const Interval &) { return Interval::Entire(); }
inline double StepSlope(double) { return 0; }
inline Interval StepSlope(const Interval &v) {
    if (v.IsEmpty()) return v;
    return IsPoint(v) ? Interval(0.0) : Interval::Entire();
}

// Interval versions: core/math/interval.h (found by argument-dependent lookup).
inline Interval Sign(const Interval &a) {
    if (a.IsEmpty()) return a;
    if (a.lo > 0) return {1, 1};
    if (a.hi < 0) return {-1, -1};
    return {a.lo < 0 ? -1.0 : 0.0, a.hi > 0 ? 1.0 : 0.0};
}

template <class T>
T Select(const T &cond, const T &a, const T &b) {
    int n = Negative(cond);
    return n == 1 ? a : n == 0 ? b : Join(a, b);
}
// c ? a : b, true meaning nonzero.
template <class T>
T Cond(const T &c, const T &a, const T &b) {
    int t = Truth(c);
    return t == 1 ? a : t == 0 ? b : Join(a, b);
}
template <class T>
T And(const T &a, const T &b) {
    int ta = Truth(a), tb = Truth(b);
    return FromTruth(ta == 0 || tb == 0 ? 0 : ta == 1 && tb == 1 ? 1 : -1, a);
}
template <class T>
T Or(const T &a, const T &b) {
    int ta = Truth(a), tb = Truth(b);
    return FromTruth(ta == 1 || tb == 1 ? 1 : ta == 0 && tb == 0 ? 0 : -1, a);
}
template <class T>
T Not(const T &a) {
    int t = Truth(a);
    return FromTruth(t == 1 ? 0 : t == 0 ? 1 : -1, a);
}

// ---- duals
template <class T>
Dual<T> operator+(const Dual<T> &a, const Dual<T> &b) {
    return {a.v + b.v, a.d + b.d};
}
template <class T>
Dual<T> operator-(const Dual<T> &a, const Dual<T> &b) {
    return {a.v - b.v, a.d - b.d};
}
template <class T>
Dual<T> operator-(const Dual<T> &a) {
    return {-a.v, -a.d};
}
template <class T>
Dual<T> operator*(const Dual<T> &a, const Dual<T> &b) {
    return {a.v * b.v, a.v * b.d + a.d * b.v};
}
template <class T>
Dual<T> operator/(const Dual<T> &a, const Dual<T> &b) {
    T q = a.v / b.v;
    return {q, (a.d - q * b.d) / b.v};
}
template <class T>
Dual<T> Abs(const Dual<T> &a) {
    return {Abs(a.v), Sign(a.v) * a.d};
}
template <class T>
Dual<T> Sqrt(const Dual<T> &a) {
    T s = Sqrt(a.v);
    return {s, a.d / (T(2.0) * s)};
}
template <class T>
Dual<T> Exp(const Dual<T> &a) {
    T e = Exp(a.v);
    return {e, e * a.d};
}
template <class T>
Dual<T> Log(const Dual<T> &a) {
    return {Log(a.v), a.d / a.v};
}
template <class T>
Dual<T> Sin(const Dual<T> &a) {
    return {Sin(a.v), Cos(a.v) * a.d};
}
template <class T>
Dual<T> Cos(const Dual<T> &a) {
    return {Cos(a.v), -(Sin(a.v) * a.d)};
}
template <class T>
Dual<T> PowInt(const Dual<T> &a, int n) {
    if (n == 0) return {T(1.0), T(0.0)};
    return {PowInt(a.v, n), T(double(n)) * PowInt(a.v, n - 1) * a.d};
}
inline bool IsZero(const Interval &a) { return a.lo == 0 && a.hi == 0; }
// a^b with both varying (C's pow): d(a^b) = b a^(b-1) da + a^b log(a) db; the second term only
// where b moves, so that a negative base with a fixed integer exponent keeps its derivative.
template <class T>
Dual<T> PowVar(const Dual<T> &a, const Dual<T> &b) {
    T v = PowVar(a.v, b.v);
    T d = b.v * PowVar(a.v, b.v - T(1.0)) * a.d;
    if (!IsZero(b.d)) d = d + v * Log(a.v) * b.d;
    return {v, d};
}
template <class T>
Dual<T> PowReal(const Dual<T> &a, double c) {
    if (c == 0) return {T(1.0), T(0.0)};
    return {PowReal(a.v, c), T(c) * PowReal(a.v, c - 1) * a.d};
}
// At a point, x^c = x · x^(c-1) for x > 0: one pow call for both parts (within 1.5 ulps).
inline Dual<double> PowReal(const Dual<double> &a, double c) {
    if (!(a.v > 0) || !std::isfinite(a.v) || c == 0) return PowReal<double>(a, c);
    const double q = std::pow(a.v, c - 1);
    if (!std::isfinite(q)) return PowReal<double>(a, c);  // a subnormal x: x^(c-1) overflows
    return {a.v * q, c * q * a.d};
}
// Over an interval the rule above calls pow four times: x^c and x^(c-1) at both ends of the box
// (pow's cost on an isosurface: docs/bench.md, "Measurements cited by the code").
// x^c = x · x^(c-1) at each end gives the value from the derivative's two calls; the product adds
// one rounding to pow's, so it is widened further outward. Integer exponents, negative or infinite
// ends and an end at 0 (0^(c-1) is infinite for c < 1) take the general rule.
inline Dual<Interval> PowReal(const Dual<Interval> &a, double c) {
    const Interval &x = a.v;
    const double lo = std::max(x.lo, 0.0), hi = x.hi;
    if (x.IsEmpty() || c == std::floor(c) || !std::isfinite(c) || !(hi > 0) || !std::isfinite(hi))
        return PowReal<Interval>(a, c);
    using interval_detail::Down, interval_detail::Up, interval_detail::Out;
    const double ql = std::pow(lo, c - 1), qh = std::pow(hi, c - 1);
    // A tiny end's x^(c-1) may overflow where x^c does not (x = 1e-320, c = 0.001): the product
    // would then be no bound. An end at 0 is handled below.
    if (!std::isfinite(qh) || !(lo == 0 || std::isfinite(ql))) return PowReal<Interval>(a, c);
    // PowReal(x, c - 1), from the same two calls.
    const Interval d = c - 1 > 0 ? Interval(lo == 0 ? 0.0 : Down(ql), Up(qh)) : Out(qh, ql);
    // pow's error and the product's: widened by four of Down/Up's steps (each about an ulp).
    using interval_detail::DownN, interval_detail::UpN;
    Interval v;
    if (c > 0)
        v = {lo == 0 ? 0.0 : DownN(lo * ql, 2), UpN(hi * qh, 2)};
    else
        v = {DownN(hi * qh, 2),
             lo == 0 ? std::numeric_limits<double>::infinity() : UpN(lo * ql, 2)};
    return {v, Interval(c) * d * a.d};
}
// POV-Ray's min(a, b) = a < b ? a : b and max(a, b) = a < b ? b : a. Negative(a − b) is 0 where
// a − b is NaN, which picks b for min and a for max: the undefined operand's rule above.
template <class T>
Dual<T> Min(const Dual<T> &a, const Dual<T> &b) {
    int n = Negative(a.v - b.v);
    if (n == 1) return a;
    if (n == 0) return b;
    return {Min(a.v, b.v), Join(a.d, b.d)};
}
template <class T>
Dual<T> Max(const Dual<T> &a, const Dual<T> &b) {
    int n = Negative(a.v - b.v);
    if (n == 1) return b;
    if (n == 0) return a;
    return {Max(a.v, b.v), Join(a.d, b.d)};
}
// Where the condition may change sign on the box the branches may differ there: a possible jump,
// so the derivative is unbounded (joining the branches' derivatives would let the tracer take a
// piece with a jump for monotone and miss both crossings next to it).
template <class T>
Dual<T> Select(const Dual<T> &cond, const Dual<T> &a, const Dual<T> &b) {
    int n = Negative(cond.v);
    if (n == 1) return a;
    if (n == 0) return b;
    return {Join(a.v, b.v), Whole(a.d)};
}
template <class T>
Dual<T> Cond(const Dual<T> &c, const Dual<T> &a, const Dual<T> &b) {
    int t = Truth(c.v);
    if (t == 1) return a;
    if (t == 0) return b;
    return {Join(a.v, b.v), Whole(a.d)};
}
template <class T>
Dual<T> Tan(const Dual<T> &a) {
    T t = Tan(a.v);
    return {t, (T(1.0) + PowInt(t, 2)) * a.d};
}
template <class T>
Dual<T> Asin(const Dual<T> &a) {
    return {Asin(a.v), a.d / Sqrt(T(1.0) - PowInt(a.v, 2))};
}
template <class T>
Dual<T> Acos(const Dual<T> &a) {
    return {Acos(a.v), -(a.d / Sqrt(T(1.0) - PowInt(a.v, 2)))};
}
template <class T>
Dual<T> Atan(const Dual<T> &a) {
    return {Atan(a.v), a.d / (T(1.0) + PowInt(a.v, 2))};
}
template <class T>
Dual<T> Atan2(const Dual<T> &y, const Dual<T> &x) {
    T v = Atan2(y.v, x.v);
    if (Atan2Cut(y.v, x.v)) return {v, Whole(v)};  // the jump across the negative x-axis
    return {v, (x.v * y.d - y.v * x.d) / (PowInt(x.v, 2) + PowInt(y.v, 2))};
}
template <class T>
Dual<T> Sinh(const Dual<T> &a) {
    return {Sinh(a.v), Cosh(a.v) * a.d};
}
template <class T>
Dual<T> Cosh(const Dual<T> &a) {
    return {Cosh(a.v), Sinh(a.v) * a.d};
}
template <class T>
Dual<T> Tanh(const Dual<T> &a) {
    T t = Tanh(a.v);
    return {t, (T(1.0) - PowInt(t, 2)) * a.d};
}
template <class T>
Dual<T> Asinh(const Dual<T> &a) {
    return {Asinh(a.v), a.d / Sqrt(PowInt(a.v, 2) + T(1.0))};
}
template <class T>
Dual<T> Acosh(const Dual<T> &a) {
    return {Acosh(a.v), a.d / Sqrt(PowInt(a.v, 2) - T(1.0))};
}
template <class T>
Dual<T> Atanh(const Dual<T> &a) {
    return {Atanh(a.v), a.d / (T(1.0) - PowInt(a.v, 2))};
}
template <class T>
Dual<T> Log10(const Dual<T> &a) {
    return {Log10(a.v), a.d / (a.v * T(2.302585092994046))};
}
template <class T>
Dual<T> Floor(const Dual<T> &a) {
    T v = Floor(a.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> Ceil(const Dual<T> &a) {
    T v = Ceil(a.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> Trunc(const Dual<T> &a) {
    T v = Trunc(a.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> PovInt(const Dual<T> &a) {
    T v = PovInt(a.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> Mod(const Dual<T> &a, const Dual<T> &b) {
    T q = Trunc(a.v / b.v);
    T v = Mod(a.v, b.v);
    if (!IsPoint(q)) return {v, Whole(v)};
    return {v, a.d - q * b.d};
}
template <class T>
Dual<T> Less(const Dual<T> &a, const Dual<T> &b) {
    T v = Less(a.v, b.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> LessEqual(const Dual<T> &a, const Dual<T> &b) {
    T v = LessEqual(a.v, b.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> Equal(const Dual<T> &a, const Dual<T> &b) {
    T v = Equal(a.v, b.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> And(const Dual<T> &a, const Dual<T> &b) {
    T v = And(a.v, b.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> Or(const Dual<T> &a, const Dual<T> &b) {
    T v = Or(a.v, b.v);
    return {v, StepSlope(v)};
}
template <class T>
Dual<T> Not(const Dual<T> &a) {
    T v = Not(a.v);
    return {v, StepSlope(v)};
}

}  // namespace num
}  // namespace zs
