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
    std::vector<double> real;                          // real roots r_i
    std::vector<std::pair<double, double>> complex;    // pairs a +- i b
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

// Conditioning limit of a simple root r of the double coefficients: eps * sum |c_i| |r|^i / |p'(r)|,
// with eps the unit roundoff 2^-53. No solver working on doubles can promise better.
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

}  // namespace zs::test
