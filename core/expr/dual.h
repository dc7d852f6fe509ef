// Forward-mode automatic differentiation with one derivative direction, over doubles or
// intervals, and the numeric primitives the expression evaluator needs for each scalar type.
// Source: L. B. Rall, "Automatic Differentiation: Techniques and Applications" (1981).
#pragma once

#include <cmath>
#include <type_traits>

#include "core/math/interval.h"

namespace zs {

template <class T>
struct Dual {
    T v{}, d{};
};

namespace num {

// Three-valued comparison a < 0: 1 surely, 0 surely not, -1 unknown (an interval straddling 0).
inline int Negative(double a) { return a < 0 ? 1 : 0; }
inline int Negative(const Interval &a) {
    if (a.IsEmpty()) return -1;
    if (a.hi < 0) return 1;
    if (a.lo >= 0) return 0;
    return -1;
}

inline double Join(double a, double) { return a; }
inline Interval Join(const Interval &a, const Interval &b) { return Hull(a, b); }

inline double Abs(double a) { return std::abs(a); }
inline double Sqrt(double a) { return std::sqrt(a); }
inline double Exp(double a) { return std::exp(a); }
inline double Log(double a) { return std::log(a); }
inline double Sin(double a) { return std::sin(a); }
inline double Cos(double a) { return std::cos(a); }
inline double PowInt(double a, int n) { return std::pow(a, n); }
inline double PowReal(double a, double c) { return std::pow(a, c); }
inline double Min(double a, double b) { return std::fmin(a, b); }
inline double Max(double a, double b) { return std::fmax(a, b); }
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
inline long double Min(long double a, long double b) { return std::fmin(a, b); }
inline long double Max(long double a, long double b) { return std::fmax(a, b); }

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
template <class T>
Dual<T> PowReal(const Dual<T> &a, double c) {
    if (c == 0) return {T(1.0), T(0.0)};
    return {PowReal(a.v, c), T(c) * PowReal(a.v, c - 1) * a.d};
}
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
template <class T>
Dual<T> Select(const Dual<T> &cond, const Dual<T> &a, const Dual<T> &b) {
    int n = Negative(cond.v);
    if (n == 1) return a;
    if (n == 0) return b;
    return {Join(a.v, b.v), Join(a.d, b.d)};
}

}  // namespace num
}  // namespace zs
