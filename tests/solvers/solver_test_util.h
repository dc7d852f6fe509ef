// Test helpers: polynomials from known roots (built in __float128, rounded once to double) and
// reference roots of the DOUBLE coefficients by __float128 Newton, with their conditioning limit.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace zs::test {

using Quad = __float128;

// Coefficients (increasing degree) of scale * prod (t - r_i) * prod (t^2 - 2 a t + a^2 + b^2).
struct Factors {
    std::vector<double> real;                        // real roots r_i
    std::vector<std::pair<double, double>> complex;  // pairs a +- i b
    double scale = 1;
};

inline std::vector<double> BuildPolynomial(const Factors &f) {
    std::vector<Quad> c{Quad(f.scale)};
    auto mul = [&](std::vector<Quad> fac) {
        std::vector<Quad> r(c.size() + fac.size() - 1, 0);
        for (size_t i = 0; i < c.size(); ++i)
            for (size_t j = 0; j < fac.size(); ++j) r[i + j] += c[i] * fac[j];
        c = r;
    };
    for (double r : f.real) mul({-Quad(r), 1});
    for (auto [a, b] : f.complex) mul({Quad(a) * a + Quad(b) * b, -2 * Quad(a), 1});
    std::vector<double> out(c.size());
    for (size_t i = 0; i < c.size(); ++i) out[i] = double(c[i]);
    return out;
}

inline Quad EvalQ(const std::vector<double> &c, Quad t, Quad *dp = nullptr) {
    Quad p = c.back(), d = 0;
    for (int i = int(c.size()) - 2; i >= 0; --i) {
        d = d * t + p;
        p = p * t + c[i];
    }
    if (dp) *dp = d;
    return p;
}

// The root of the double polynomial c near x (a simple root), by Newton in __float128.
inline double ReferenceRoot(const std::vector<double> &c, double x) {
    Quad t = x;
    for (int i = 0; i < 60; ++i) {
        Quad d;
        Quad p = EvalQ(c, t, &d);
        if (d == 0) break;
        t -= p / d;
    }
    return double(t);
}

// Conditioning limit of a simple root r of the double coefficients: eps * sum |c_i| |r|^i /
// |p'(r)|, with eps the unit roundoff 2^-53. No solver working on doubles can promise better.
inline double ConditionLimit(const std::vector<double> &c, double r) {
    double s = 0, ar = std::abs(r), pw = 1;
    for (double ci : c) {
        s += std::abs(ci) * pw;
        pw *= ar;
    }
    Quad d;
    EvalQ(c, r, &d);
    double eps = std::numeric_limits<double>::epsilon() / 2;
    // Also at least half an ulp of r: the answer is a double.
    return std::max(eps * s / std::abs(double(d)), eps * ar);
}

// Real roots of the double polynomial c on [a, b] computed in __float128, independently of the
// solvers: derivative isolation with pure bisection (slow, exact enough to be a reference). Only
// roots with a sign change of the __float128 value count (a double root of the rounded polynomial
// is almost never exactly double).
inline std::vector<Quad> ReferenceRootsQ(std::vector<Quad> c, Quad a, Quad b) {
    while (c.size() > 1 && c.back() == 0) c.pop_back();
    int n = int(c.size()) - 1;
    std::vector<Quad> out;
    if (n < 1) return out;
    auto eval = [&](Quad t) {
        Quad p = c[n];
        for (int i = n - 1; i >= 0; --i) p = p * t + c[i];
        return p;
    };
    std::vector<Quad> pts{a};
    if (n >= 2) {
        std::vector<Quad> d(n);
        for (int i = 0; i < n; ++i) d[i] = c[i + 1] * (i + 1);
        for (Quad x : ReferenceRootsQ(d, a, b)) pts.push_back(x);
    }
    pts.push_back(b);
    for (size_t i = 0; i + 1 < pts.size(); ++i) {
        Quad lo = pts[i], hi = pts[i + 1];
        Quad plo = eval(lo), phi = eval(hi);
        if (plo == 0) {
            if (out.empty() || out.back() != lo) out.push_back(lo);
            continue;
        }
        if (phi == 0 || (plo < 0) == (phi < 0)) continue;
        for (int it = 0; it < 240; ++it) {
            Quad m = (lo + hi) / 2;
            if (m == lo || m == hi) break;
            Quad pm = eval(m);
            if (pm == 0) {
                lo = hi = m;
                break;
            }
            if ((pm < 0) == (plo < 0))
                lo = m;
            else
                hi = m;
        }
        out.push_back((lo + hi) / 2);
    }
    if (eval(b) == 0 && (out.empty() || out.back() != b)) out.push_back(b);
    return out;
}

inline std::vector<double> ReferenceRoots(const std::vector<double> &c, double a, double b) {
    std::vector<Quad> q(c.begin(), c.end());
    std::vector<double> out;
    for (Quad x : ReferenceRootsQ(q, a, b)) out.push_back(double(x));
    return out;
}

}  // namespace zs::test
