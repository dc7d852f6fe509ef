// Internal helpers shared by the root solvers: input preparation, Horner evaluation with error
// bound, safeguarded Newton, and confirmation of candidate roots on the original polynomial.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <span>

#include "core/math/stats.h"
#include "core/math/vecmath.h"
#include "core/poly/polynomial.h"
#include "core/solvers/root_solver.h"

namespace zs::solver {

// std::ilogb and std::ldexp without the library calls on the common path (Prepare runs on every
// ray): the exponent read from the bits of a normal double, and a product by an exact power of
// two built from bits. A product by 2^k is correctly rounded as ldexp is (both round once, to
// nearest), so the results are ldexp's bit for bit; extreme exponents and non-normal inputs take
// the library functions.
inline int FastIlogb(double x) {
    const uint64_t bits = std::bit_cast<uint64_t>(x);
    const int e = int((bits >> 52) & 0x7ff);
    return e != 0 && e != 0x7ff ? e - 1023 : std::ilogb(x);
}
inline double FastLdexp(double x, int k) {
    if (k >= -1022 && k <= 1023) return x * std::bit_cast<double>(uint64_t(k + 1023) << 52);
    return std::ldexp(x, k);
}

// MulAdd (core/math/vecmath.h): a fused multiply-add where the target has FMA, else a * b + c,
// which rounds twice as Higham's bound below assumes.

// A polynomial ready to solve: finite, scaled by a power of two (exact) so that max |c_i| is ~1,
// and with negligible leading coefficients dropped. n < 0 means "no roots" (NaN/inf or identically
// zero). On an interval far from |t| ~ 1 (beyond 2^+-32) the variable is scaled too, t = 2^tExp u,
// so that |u| < 1: Horner's terms neither overflow (a degree-7 term at t = 1e57) nor vanish into
// subnormals (coefficients of 1e260 on an interval of 1e-51), either of which would make a solver
// take an overflowed sign for a sign change and report an interval end. Ray polynomials never get
// there (their parametrisation is conditioned, ray_condition.h), so their coefficients stay
// bit-identical.
struct Prepared {
    double c[kMaxDegree + 1];
    int n = -1;
    int tExp = 0;               // t = 2^tExp u; the solvers work in u
    double tMin = 0, tMax = 0;  // the caller's interval in t: Unscale keeps roots inside it
};

// Cauchy's bound: every root has |t| < 1 + max |c_i / c_n|. Clips [tMin, tMax] to it so that
// infinite intervals work; returns false if nothing is left.
inline bool ClipToRootBound(const Prepared &P, double &tMin, double &tMax) {
    double m = 0;
    for (int i = 0; i < P.n; ++i) m = std::max(m, std::abs(P.c[i]));
    double B = 1 + m / std::abs(P.c[P.n]);
    if (!std::isfinite(B)) B = std::numeric_limits<double>::max();
    tMin = std::max(tMin, -B);
    tMax = std::min(tMax, B);
    return tMin <= tMax;
}

// Prepares coef for a solve on [tMin, tMax] and clips the interval to the root bound; on return
// tMin, tMax (and the tolerance, ScaledTolerance) are in the solvers' variable u (equal to t unless
// P.tExp != 0); Unscale() brings the roots back. False: no roots.
// A leading coefficient is negligible when its term stays below the rounding noise of the other
// terms everywhere on the interval (T = max |u|): |c_n| T^n <= eps * sum_{i<n} |c_i| T^i.
inline bool Prepare(std::span<const double> coef, double &tMin, double &tMax, Prepared &out,
                    int tExp = 0) {
    out.n = -1;
    int n = int(coef.size()) - 1;
    if (n < 0 || n > kMaxDegree || !(tMin <= tMax)) return false;
    double T = std::max(std::abs(tMin), std::abs(tMax));
    if (!std::isfinite(T)) {
        // An infinite interval is first clipped to Cauchy's bound of the whole polynomial, then
        // prepared as the finite interval it is: whether a leading coefficient is negligible
        // depends on how far t goes. (Judged at |t| = 1 instead, the tiny leading coefficient of
        // a polynomial whose roots lie near 1e15 would be dropped, and every root with it: tested
        // by tests/solvers/differential_test.cpp.)
        while (n >= 0 && coef[size_t(n)] == 0) --n;
        if (n <= 0) return false;
        // Fujiwara's bound, |t| <= 2 max(|c_{n-1}/c_n|, |c_{n-2}/c_n|^(1/2), ...,
        // |c_0/(2 c_n)|^(1/n)), taken in log2 so that nothing overflows: within a small factor of
        // the largest root (Cauchy's 1 + max |c_i/c_n| can be 2^180 for roots near 2^20, too far
        // for the coefficients of the polynomial scaled to it to fit in a double).
        double top = -std::numeric_limits<double>::infinity();
        const double lead = std::log2(std::abs(coef[size_t(n)]));
        for (int i = 0; i <= n; ++i) {
            if (!std::isfinite(coef[size_t(i)])) return false;
            if (i == n || coef[size_t(i)] == 0) continue;
            const double e =
                (std::log2(std::abs(coef[size_t(i)])) - lead - (i == 0 ? 1 : 0)) / (n - i);
            top = std::max(top, e);
        }
        if (top == -std::numeric_limits<double>::infinity()) top = -1074;  // c_n t^n: a root at 0
        // 1 + 2^top, plus a margin for the logarithms' rounding (a relative 1e-9 is far above it).
        const double B = top > 1022 ? std::numeric_limits<double>::max()
                                    : std::ldexp(2.0, int(std::ceil(top + 1e-9)));
        tMin = std::max(tMin, -B);
        tMax = std::min(tMax, B);
        if (!(tMin <= tMax)) return false;
        return Prepare(coef.first(size_t(n) + 1), tMin, tMax, out, tExp);
    }
    if (tExp == 0 && T != 0 && !(T >= 0x1p-32 && T <= 0x1p32)) tExp = std::ilogb(T) + 1;
    if (tExp == 0) {
        // Scaled by the largest TERM on the interval, 2^topTerm >= |c_i| T^i, not by the largest
        // coefficient: the polynomial's magnitude where it is solved. Then a coefficient that the
        // scaling pushes below the normal doubles has a term under 2^-1021 of the largest
        // everywhere on the interval, which is below what a double evaluation there resolves
        // (the RootSolver contract: values under 2^-1070 of the largest term count as zero).
        // Scaled by the largest coefficient instead, a polynomial like 2^65 t^4 - 1e-312 on
        // [1e-310, 5e-4] would lose its constant (2^-1102 after the scaling) and report a root at
        // the interval's end, where p is 1e-312 and the largest term 2.7e6 (tested by
        // tests/fuzz/regressions/fuzz_solvers/scaled-* and tests/solvers/scaling_test.cpp). Each
        // coefficient moves by at most 2^(i |log2 T|) <= 2^512: no overflow.
        // One ldexp per coefficient, not a product by 2^shift: for subnormal coefficients the
        // shift passes 1023, where 2^shift overflows to infinity.
        // T = 0, the interval [0, 0]: p there is c0, exactly.
        if (T == 0 && coef[0] != 0) return false;
        const int eT = T > 0 ? FastIlogb(T) : 0;  // T = 0 and c0 = 0: the largest coefficient
        int topTerm = std::numeric_limits<int>::min();
        for (int i = 0; i <= n; ++i) {
            if (!std::isfinite(coef[i])) return false;
            if (coef[i] != 0) topTerm = std::max(topTerm, FastIlogb(coef[i]) + i * eT);
        }
        if (topTerm == std::numeric_limits<int>::min()) return false;
        for (int i = 0; i <= n; ++i) out.c[i] = FastLdexp(coef[i], -(topTerm + 1));
    } else {
        // The coefficients of p(2^tExp u), scaled by the largest exponent among c_i 2^(i tExp):
        // one ldexp each, exact.
        int top = std::numeric_limits<int>::min();
        for (int i = 0; i <= n; ++i) {
            if (!std::isfinite(coef[i])) return false;
            if (coef[i] != 0) top = std::max(top, FastIlogb(coef[i]) + i * tExp);
        }
        if (top == std::numeric_limits<int>::min()) return false;
        // As above: a coefficient that this pushes below the normal doubles has a term under
        // 2^-1021 of the largest on the interval (|u| <= 1), under what a double resolves, so it
        // is scaled like the others rather than refused: terms that cannot matter must not cost
        // the polynomial its roots.
        for (int i = 0; i <= n; ++i) out.c[i] = FastLdexp(coef[i], i * tExp - top - 1);
    }
    out.tExp = tExp;
    out.tMin = tMin;
    out.tMax = tMax;
    if (tExp != 0) {
        tMin = FastLdexp(tMin, -tExp);
        tMax = FastLdexp(tMax, -tExp);
        T = std::max(std::abs(tMin), std::abs(tMax));
    }
    T = std::max(T, 1e-300);
    while (n > 0) {
        if (out.c[n] != 0) {
            // Cheap exit (T <= 1, terms scaled to at most 1): a leading coefficient over 2^-41
            // is kept (keeping a negligible one costs only work).
            if (std::abs(out.c[n]) > 0x1p-41 && T <= 1) break;
            // |c_n| T^n against eps * sum_{i<n} |c_i| T^i, both by Horner on |c_i|.
            double low = 0;
            for (int i = n - 1; i >= 0; --i) low = low * T + std::abs(out.c[i]);
            double lead = std::abs(out.c[n]);
            for (int i = 0; i < n; ++i) lead *= T;
            if (!(lead <= kMachineEpsilon * low)) break;
        }
        --n;
    }
    out.n = n;
    if (n == 0) return false;  // a non-zero constant has no roots
    if (!ClipToRootBound(out, tMin, tMax)) return false;
    return true;
}

// RootSolver's tolerance (absolute, in t) in the solvers' variable u.
inline double ScaledTolerance(const Prepared &P, double tolerance) {
    return P.tExp == 0 ? tolerance : FastLdexp(tolerance, -P.tExp);
}

// The k roots a solver found in u, back in t: exact (a power of two) unless a root underflows;
// kept inside the caller's interval and distinct. Returns the count.
inline int Unscale(const Prepared &P, double *roots, int k) {
    if (P.tExp == 0) return k;
    int out = 0;
    for (int i = 0; i < k; ++i) {
        double t = std::clamp(FastLdexp(roots[i], P.tExp), P.tMin, P.tMax);
        if (out == 0 || t > roots[out - 1]) roots[out++] = t;
    }
    return out;
}

inline double Eval(const double *c, int n, double t) {
    double p = c[n];
    for (int i = n - 1; i >= 0; --i) p = MulAdd(p, t, c[i]);
    return p;
}

inline void EvalD(const double *c, int n, double t, double *p, double *dp) {
    double v = c[n], d = 0;
    for (int i = n - 1; i >= 0; --i) {
        d = MulAdd(d, t, v);
        v = MulAdd(v, t, c[i]);
    }
    *p = v;
    *dp = d;
}

// Value and Higham's running error bound (Accuracy and Stability, 5.1) in one pass.
inline double EvalBound(const double *c, int n, double t, double *bound) {
    double at = std::abs(t);
    double p = c[n], mu = std::abs(p) * 0.5;
    for (int i = n - 1; i >= 0; --i) {
        p = MulAdd(p, t, c[i]);
        mu = MulAdd(mu, at, std::abs(p));
    }
    *bound = kMachineEpsilon * std::max(2 * mu - std::abs(p), 0.0);
    return p;
}

// Compensated Horner (Graillat, Langlois, Louvet 2005): p(t) as if evaluated in twice the
// precision, from error-free transformations (TwoProd by fma, TwoSum). Its error is at most
// u |p| + gamma(2n)^2 sum |c_i||t|^i (u = 2^-53); the sign of the result is returned when that
// bound proves it, else 0 (with slack for the bound's own rounding, and an absolute term for
// underflow, where the transformations stop being exact). *value: the compensated value.
// Costs about four plain Horner passes: only for signs the plain bound left unproven.
inline int CompensatedSign(const double *c, int n, double t, double *value = nullptr) {
    double s = c[n], err = 0, mag = std::abs(c[n]), at = std::abs(t);
    for (int i = n - 1; i >= 0; --i) {
        double prod = s * t;
        double prodErr = std::fma(s, t, -prod);
        double sum = prod + c[i];
        double z = sum - prod;
        double sumErr = (prod - (sum - z)) + (c[i] - z);
        err = err * t + (prodErr + sumErr);
        s = sum;
        mag = mag * at + std::abs(c[i]);
    }
    double r = s + err;
    if (value) *value = r;
    if (!std::isfinite(r) || !std::isfinite(mag)) return 0;
    const double g = (2 * n + 2) * kMachineEpsilon;  // > gamma(2n), kMachineEpsilon = 2^-53
    double bound = 2 * g * g * mag + 16 * (n + 1) * 0x1p-1074;
    return r > bound ? 1 : r < -bound ? -1 : 0;
}

// Sign used for isolation: values inside the evaluation noise count as zero.
inline int NoisySign(const double *c, int n, double t, double *value = nullptr) {
    double b;
    double p = EvalBound(c, n, t, &b);
    if (value) *value = p;
    if (std::abs(p) <= b) return 0;
    return p > 0 ? 1 : -1;
}

// May the interval end x be reported as a root? Only if p vanishes there within its evaluation
// bound, counting the end's own rounding (a root within 4 ulps of x), AND crosses or touches zero
// there: a proven sign change of the compensated value (CompensatedSign) across x +- 4 ulps, a
// compensated value still within its bound, or an extremum at x (p' within its own noise). An end
// where p is merely small against its plain noise is no root: a torus seen from 1e4 units has p
// within the plain noise on its whole segment, and its ends are not roots. Cheap when p(x) is
// clearly away from zero (one Horner pass); only then the compensated evaluations.
inline bool EndIsRoot(const double *c, int n, double x) {
    double p = c[n], S = std::abs(c[n]), ax = std::abs(x);
    for (int i = n - 1; i >= 0; --i) {
        p = MulAdd(p, x, c[i]);
        S = MulAdd(S, ax, std::abs(c[i]));
    }
    // |p(x)| <= |p'| 4 ulps + noise <= (4n + 4n) eps S when a root is within 4 ulps.
    if (!(std::abs(p) <= 16 * (n + 1) * kMachineEpsilon * S)) return false;
    double h = 4 * kMachineEpsilon * std::max(ax, 0x1p-1000);
    int lo = CompensatedSign(c, n, x - h), hi = CompensatedSign(c, n, x + h);
    if (lo != hi || lo == 0) return true;
    if (NoisySign(c, n, x) != 0) return false;
    if (CompensatedSign(c, n, x) == 0) return true;
    if (n < 1) return false;
    double d[kMaxDegree];
    for (int i = 0; i < n; ++i) d[i] = c[i + 1] * (i + 1);
    return NoisySign(d, n - 1, x) == 0;  // an extremum at x: a touch
}

// A point splitting [a, b] by magnitude: 0 if the bracket straddles it, the geometric mean of
// ends that are orders of magnitude apart (an end at 0 counts as the smallest normal double),
// else the midpoint. Bisection on it finds a root's exponent first, then its digits.
inline double SplitBracket(double a, double b) {
    if (a < 0 && b > 0) return 0;
    double lo = std::abs(a), hi = std::abs(b);
    if (lo > hi) std::swap(lo, hi);
    lo = std::max(lo, std::numeric_limits<double>::min());
    if (!(hi > 16 * lo)) return 0.5 * (a + b);
    const double m = std::sqrt(lo) * std::sqrt(hi);
    return b > 0 ? m : -m;
}

// Root of c in [a, b] where p(a) = pa and p(b) = pb have opposite signs: Newton's method, falling
// back to bisection whenever the step leaves the bracket (cf. pbrt-v4 NewtonBisection, Yuksel
// 2022). Newton converges quadratically, so once a step is below 1e-9 of the interval one more step
// reaches the rounding noise: stopping there avoids wandering in the noise, where steps never
// shrink to an ulp. finalStep = false skips that last step (split points for derivative isolation
// need no more). tolerance > 0 (RootSolver's knob) stops as soon as a step or half the bracket is
// below it.
// N >= 0 fixes the degree at compile time (n is then ignored): the unrolled Horner passes are
// faster at degree 4 (torus rays; docs/bench.md, "Measurements cited by the code").
// noise > 0: values with |p| <= noise (an a-priori bound on p's evaluation error) are evaluated
// again by compensated Horner, whose sign is proven: within the noise the plain sign is a coin
// toss, and a bracket steered by it lands anywhere in it (a torus seen from 1e4 units: roots 2.2
// apart, p within its noise all the way between them).
template <int N = -1>
inline double NewtonBisect(const double *c, int n, double a, double b, double pa, double pb,
                           uint64_t &iters, bool finalStep = true, double tolerance = 0,
                           double noise = 0) {
    if constexpr (N >= 0) n = N;
    // Regula falsi start: good when the interval is small, never outside it.
    double x = a - pa * (b - a) / (pb - pa);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    // The scale is the current iterate's (|x|), not the bracket's: a root near 0 in a wide bracket
    // (a ray's entry, coefficients spanning many decades) has its quadratic regime far below 1e-9
    // of the bracket, where stopping would leave errors of 1e-3 (tested by tests/hardcases).
    // Split points (finalStep = false) need no more than the bracket's scale.
    // The final step's floor is the smallest normal double, not a fraction of the bracket, so that
    // a tiny root in a wide bracket is refined to its own scale (1e-18 of [-202, 7e-4] would stop
    // at -1.1e-19 for a root at -8.8e-22: a fuzz_solvers regression). A root at exactly 0 ends on
    // p == 0.
    const double floorTol =
        finalStep ? std::numeric_limits<double>::min() : 1e-9 * std::max(b - a, std::abs(x) * 1e-3);
    bool aNeg = pa < 0;
    bool last = false;
    // Bisection halves a bracket per step: a wide bracket around a root near 0 (1e4 down to 1e-4,
    // then to its ulps) needs more than 64 of them when Newton's steps keep leaving it.
    for (int it = 0; it < 200; ++it) {
        ++iters;
        // p, p', p''/2 in one Horner pass; Halley's step (cubic convergence) where it is defined.
        double p = c[n], dp = 0, dd = 0;
        for (int i = n - 1; i >= 0; --i) {
            dd = MulAdd(dd, x, dp);
            dp = MulAdd(dp, x, p);
            p = MulAdd(p, x, c[i]);
        }
        // Inside the noise the compensated value replaces p, for the bracket and for Newton's
        // step (p' is far less uncertain unless the root is multiple); a plain 0 there is
        // cancellation, not a root.
        if (std::abs(p) <= noise) {
            double pc;
            if (CompensatedSign(c, n, x, &pc) == 0) return x;  // a root within twice the precision
            p = pc;
        }
        if (p == 0) return x;
        if ((p < 0) == aNeg) {
            a = x;
            pa = p;
        } else {
            b = x;
            pb = p;
        }
        double den = dp * dp - p * dd;
        double xn = den != 0 ? x - p * dp / den : x - p / dp;
        // Newton's steps shrink by only 1 - 1/m toward a root where p is flat like t^m (c0 +
        // c9 t^9: 200 steps from -147 reach only -0.006 for a root at -7e-9): after 64 steps the
        // rest is bisection by magnitude (SplitBracket), which takes any bracket of doubles to
        // an ulp of its root in about 64 more (a root at 6e-67 in [-1, 0.5] needs 220 halvings).
        const bool slow = it >= 64;
        bool newton = xn > a && xn < b && !slow;
        if (!newton) {
            if (last) return x;  // the final step left the bracket: x is within the noise
            xn = slow ? SplitBracket(a, b) : 0.5 * (a + b);
        }
        double step = std::abs(xn - x);
        const double tol = finalStep ? std::max(1e-9 * std::abs(xn), floorTol) : floorTol;
        x = xn;
        if (last || step == 0) return x;
        if (tolerance > 0) {
            // Fast convergence: after a step below the tolerance the error is far below it, if
            // Newton's step is short too (Halley's is short near a flat end far from the root).
            // Any point of a bracket below the tolerance will do, and its midpoint below twice.
            // Newton's estimate is no bound outside the quadratic regime (a root 0.05 away can
            // pass it at tolerance 0.01: a fuzz_solvers regression): a sign change within the
            // tolerance of x toward the bracket's opposite end proves it (one or two evaluations,
            // once).
            if (newton && step <= tolerance && std::abs(p) <= tolerance * std::abs(dp)) {
                // Signs inside the a-priori noise by the running bound, then compensated.
                auto sign = [&](double t) {
                    const double v = Eval(c, n, t);
                    if (!(std::abs(v) <= noise)) return v > 0 ? 1 : -1;
                    const int s = NoisySign(c, n, t);
                    return s != 0 ? s : CompensatedSign(c, n, t);
                };
                const int sx = sign(x);
                if (sx == 0) return x;
                const bool up = (sx < 0) == aNeg;  // the root is above x
                const double y = up ? x + tolerance : x - tolerance;
                if (up ? y >= b : y <= a) return x;
                const int sy = sign(y);
                if (sy == 0 || sy != sx) return x;
            }
            if (b - a <= tolerance) return x;
            if (b - a <= 2 * tolerance) return 0.5 * (a + b);
        }
        // Near a flat end Halley's step is short while far from the root: Newton's must be too.
        if (newton && step <= tol && std::abs(p) <= tol * std::abs(dp)) {
            if (!finalStep) return x;
            last = true;
        } else if (b - a <= 2 * kMachineEpsilon * std::abs(x))
            return x;
    }
    return x;
}

// Newton's method from x, keeping a step only while |p| does not grow (a guard against the jumps
// that happen near extrema). Returns the polished point. Steps longer than maxStep are refused too:
// near a double root Newton jumps to a neighbouring root. Stops after a step below `tolerance`.
inline double Polish(const double *c, int n, double x, int maxIter, double maxStep, uint64_t &iters,
                     double tolerance = 0) {
    double p, dp;
    EvalD(c, n, x, &p, &dp);
    for (int it = 0; it < maxIter && p != 0 && dp != 0; ++it) {
        ++iters;
        double xn = x - p / dp;
        if (!(std::abs(xn - x) <= maxStep)) break;
        double pn, dpn;
        EvalD(c, n, xn, &pn, &dpn);
        if (!(std::abs(pn) < std::abs(p))) break;
        bool done = std::abs(xn - x) <= std::max(2 * kMachineEpsilon * std::abs(xn), tolerance);
        x = xn;
        p = pn;
        dp = dpn;
        if (done) break;
    }
    return x;
}

// A nearby zero of p' by Newton on p' (p'' from one extra Horner pass), a few steps, capped.
inline double ExtremumRefine(const double *c, int n, double x, uint64_t &iters) {
    if (n < 2) return x;
    for (int it = 0; it < 8; ++it) {
        ++iters;
        // p', p'' by a double-derivative Horner pass.
        double v = c[n], d = 0, dd = 0;
        for (int i = n - 1; i >= 0; --i) {
            dd = MulAdd(dd, x, d);
            d = MulAdd(d, x, v);
            v = MulAdd(v, x, c[i]);
        }
        dd *= 2;
        if (dd == 0 || !std::isfinite(d / dd)) break;
        double xn = x - d / dd;
        bool done = std::abs(xn - x) <= 2 * kMachineEpsilon * std::abs(xn);
        x = xn;
        if (done) break;
    }
    return x;
}

// Confirms candidate real roots on the (prepared) original polynomial and writes the distinct ones
// in [tMin, tMax] in ascending order. A candidate survives if, after polishing, |p| is within (a
// small multiple of) the evaluation error bound, or p changes sign on a small bracket around it
// (refined there by NewtonBisect). Two survivors are merged unless p leaves the noise band between
// them. `cand` is modified (sorted). Returns the number written. Confirmation and merging need
// full precision (estimates polished only to a tolerance can leave one root as two, or lose one:
// the tolerance sweep of `zeroset bench solvers` checks the root counts), so the tolerance knob
// acts before this: on the solvers' own iterations.
inline int ConfirmRoots(const double *c, int n, double *cand, int nc, double tMin, double tMax,
                        std::span<double> roots, uint64_t &iters, double tolerance = 0) {
    (void)tolerance;
    int kept = 0;
    // Sturm passes up to 2n + 2 candidates (touches and isolated roots), so the buffer holds that
    // many for the largest degree, not n + 2 (a fuzz_solvers regression).
    double tmp[2 * kMaxDegree + 2];
    nc = std::min(nc, int(std::size(tmp)));
    const double maxStep = 1e-2 * (tMax - tMin) + 1e-6 * std::max(std::abs(tMin), std::abs(tMax));
    for (int i = 0; i < nc; ++i) {
        double x = cand[i];
        if (!std::isfinite(x)) continue;
        double bound;
        double p = EvalBound(c, n, x, &bound);
        // Already within the noise: one guarded step (a simple root gains its last bits; a double
        // root's step is refused as too long or not improving).
        bool ok = std::abs(p) <= 2 * bound;
        if (ok) {
            x = Polish(c, n, x, 1, maxStep, iters);
        } else {
            x = Polish(c, n, x, 8, maxStep, iters);
            p = EvalBound(c, n, x, &bound);
            ok = std::abs(p) <= 2 * bound;
        }
        if (!ok) {
            // Bracket proportional to the local conditioning: Newton's step, at least a few ulps.
            double dp;
            EvalD(c, n, x, &p, &dp);
            double h =
                std::max(std::abs(p / dp) * 2, 8 * kMachineEpsilon * std::max(std::abs(x), 1e-300));
            if (!std::isfinite(h)) continue;
            double pa = Eval(c, n, x - h), pb = Eval(c, n, x + h);
            if ((pa < 0) != (pb < 0) && pa != 0 && pb != 0) {
                x = NewtonBisect(c, n, x - h, x + h, pa, pb, iters);
                ok = true;
            }
        }
        if (!ok) {
            // Near a double root (tangent ray) the candidate sits near an extremum of p: move to
            // the extremum (Newton on p') and accept it only if p is within the noise there.
            double xe = ExtremumRefine(c, n, cand[i], iters);
            p = EvalBound(c, n, xe, &bound);
            if (std::abs(p) <= 2 * bound) {
                x = xe;
                ok = true;
            }
        }
        if (!ok) continue;
        // Roots polished just outside the interval by rounding belong to its ends.
        double tol = 4 * kMachineEpsilon * std::max(std::abs(x), 1.0);
        // ... or anywhere outside, if p is within its noise at the end itself.
        if (x < tMin) {
            if (x < tMin - tol && NoisySign(c, n, tMin) != 0) continue;
            x = tMin;
        }
        if (x > tMax) {
            if (x > tMax + tol && NoisySign(c, n, tMax) != 0) continue;
            x = tMax;
        }
        // An end is a root only if p vanishes AND crosses or touches there (EndIsRoot).
        if ((x == tMin || x == tMax) && !EndIsRoot(c, n, x)) continue;
        tmp[kept++] = x;
    }
    std::sort(tmp, tmp + kept);
    int out = 0;
    for (int i = 0; i < kept; ++i) {
        if (out > 0) {
            double prev = roots[out - 1], x = tmp[i];
            if (x == prev) continue;
            // Distinct only if p leaves the noise band between them (at the midpoint, near the
            // extremum that separates two close roots): a double root split by rounding into two
            // close real roots is reported once, as derivative isolation would.
            double bound;
            double pmid = EvalBound(c, n, 0.5 * (prev + x), &bound);
            bool distinct = std::abs(pmid) > 2 * bound;
            if (!distinct) {
                // Same (multiple) root: keep the midpoint, the better estimate of a double root.
                roots[out - 1] = 0.5 * (prev + x);
                continue;
            }
        }
        if (out >= int(roots.size())) break;
        roots[out++] = tmp[i];
    }
    return out;
}

inline void CountCall(const RootSolver &s, uint64_t iters) {
    Stats &st = ThreadStats();
    if (s.Id() >= 0 && s.Id() < kMaxSolvers) {
        ++st.solverCalls[s.Id()];
        st.solverIterations[s.Id()] += iters;
    }
}

// A solver whose work is one Solve() on the prepared polynomial: Roots() and FirstRoot() are its
// two modes, and the preparation, the root-bound clipping and the statistics are done here once.
class PreparedSolver : public RootSolver {
  public:
    int Roots(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
              double tolerance) const final {
        return Run(coef, tMin, tMax, roots, false, tolerance);
    }
    std::optional<double> FirstRoot(std::span<const double> coef, double tMin, double tMax,
                                    double tolerance) const final {
        double r;
        if (Run(coef, tMin, tMax, {&r, 1}, true, tolerance) == 0) return std::nullopt;
        return r;
    }

  protected:
    // Distinct real roots of P in [tMin, tMax], ascending, at most roots.size() (the smallest only
    // when firstOnly); adds its iterations to iters.
    virtual int Solve(const Prepared &P, double tMin, double tMax, std::span<double> roots,
                      bool firstOnly, double tolerance, uint64_t &iters) const = 0;
    // Roots written straight from the caller's coefficients, before any preparation, for the
    // inputs a solver can answer that way (ascending, at most roots.size()): their count, or -1
    // for the general path, which is the default.
    virtual int Direct(std::span<const double> /*coef*/, double /*tMin*/, double /*tMax*/,
                       std::span<double> /*roots*/) const {
        return -1;
    }

  private:
    int Run(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
            bool firstOnly, double tolerance) const {
        uint64_t iters = 0;
        int k = Direct(coef, tMin, tMax, roots);
        if (k < 0) {
            k = 0;
            Prepared P;
            if (Prepare(coef, tMin, tMax, P))
                k = Unscale(
                    P, roots.data(),
                    Solve(P, tMin, tMax, roots, firstOnly, ScaledTolerance(P, tolerance), iters));
        }
        CountCall(*this, iters);
        return k;
    }
};

// Internal entry points on prepared polynomials (coefficients scaled, degree trimmed, n >= 1).
// `firstOnly` stops after the smallest root; `tolerance` is RootSolver's. Return the number of
// roots written.
int NewtonBisectionSolve(const double *c, int n, double tMin, double tMax, double *roots,
                         int maxRoots, bool firstOnly, uint64_t &iters, double tolerance = 0);
int ClosedFormSolve(const double *c, int n, double tMin, double tMax, std::span<double> roots,
                    uint64_t &iters, double tolerance = 0);

// Solver instances (function-local statics), referenced by the registry so the linker keeps them.
const RootSolver &ClosedFormSolverInstance();
const RootSolver &LaguerreSolverInstance();
const RootSolver &SturmSolverInstance();
const RootSolver &ReferenceSolverInstance();  // __float128, for arbitration and accuracy tables
const RootSolver &NewtonBisectionSolverInstance();
const RootSolver &AutoSolverInstance();

}  // namespace zs::solver
