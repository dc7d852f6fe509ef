// "reference": the real roots of the given double polynomial computed in __float128 (113-bit
// significand), for arbitration and accuracy tables, not for rendering (it costs microseconds).
// Method: derivative isolation (as in Yuksel, HPG 2022) with pure bisection to the last bit: the
// roots of p' cut [tMin, tMax] into monotone pieces, each holding at most one root, found by
// bisection on the sign of p; p itself is evaluated in quad precision, so a sign is wrong only
// within ~1e-30 relative of a root. The coefficients are doubles, uncertain by half an ulp each:
// a local extremum where |p| is within that uncertainty (eps * sum |c_i| |t|^i) is a double root
// (a tangent ray touching the surface) and is reported once, as the other solvers do.
#include <algorithm>
#include <cmath>

#include "core/solvers/root_solver.h"
#include "core/poly/polynomial.h"
#include "core/math/stats.h"

namespace zs {

namespace {

using Quad = __float128;

Quad QAbs(Quad x) { return x < 0 ? -x : x; }

Quad Eval(const Quad *c, int n, Quad t, Quad *bound) {
    Quad p = c[n], mu = QAbs(p) / 2, at = QAbs(t);
    for (int i = n - 1; i >= 0; --i) {
        p = p * t + c[i];
        mu = mu * at + QAbs(p);
    }
    // Higham's running bound with the quad unit roundoff 2^-113.
    *bound = Quad(0x1p-112) * (2 * mu - QAbs(p)) * 2;
    return p;
}

int Sign(const Quad *c, int n, Quad t) {
    Quad b, p = Eval(c, n, t, &b);
    return p > b ? 1 : (p < -b ? -1 : 0);
}

// Root in [a, b] of a function monotone there with sign(a) = sa != 0 and the opposite sign at b.
Quad Bisect(const Quad *c, int n, Quad a, Quad b, int sa, uint64_t &iters) {
    for (int i = 0; i < 200; ++i) {
        Quad m = (a + b) / 2;
        if (m <= a || m >= b) break;
        ++iters;
        int s = Sign(c, n, m);
        if (s == 0) return m;
        if (s == sa) a = m;
        else b = m;
    }
    return (a + b) / 2;
}

// Is the extremum of c at t within the rounding uncertainty of double coefficients?
bool TouchesZero(const Quad *c, int n, Quad t) {
    Quad b, p = Eval(c, n, t, &b), mag = 0, at = QAbs(t);
    for (int i = n; i >= 0; --i) mag = mag * at + QAbs(c[i]);
    return QAbs(p) <= Quad(0x1p-52) * mag;
}

// All roots of the degree-n polynomial c in [a, b], ascending, into out; returns the count.
// touches: also report extrema within the double coefficients' uncertainty (top level only).
int Isolate(const Quad *c, int n, Quad a, Quad b, Quad *out, uint64_t &iters, bool touches) {
    while (n > 0 && c[n] == 0) --n;
    if (n == 0) return 0;
    if (n == 1) {
        Quad r = -c[0] / c[1];
        if (r >= a && r <= b) {
            out[0] = r;
            return 1;
        }
        return 0;
    }
    // Critical points split [a, b] into monotone pieces.
    Quad d[kMaxDegree + 1], crit[kMaxDegree + 2];
    for (int i = 1; i <= n; ++i) d[i - 1] = c[i] * i;
    int nc = Isolate(d, n - 1, a, b, crit + 1, iters, false);
    crit[0] = a;
    crit[nc + 1] = b;
    int count = 0;
    for (int k = 0; k <= nc; ++k) {
        Quad lo = crit[k], hi = crit[k + 1];
        int slo = Sign(c, n, lo), shi = Sign(c, n, hi);
        // A root at a split point (a critical point that touches zero, or an end) counts once.
        if (slo == 0) {
            if (count == 0 || out[count - 1] != lo) out[count++] = lo;
            continue;
        }
        if (shi == 0) continue;  // picked up as the next piece's left end
        if (slo != shi) {
            out[count++] = Bisect(c, n, lo, hi, slo, iters);
        } else if (touches && k > 0 && TouchesZero(c, n, lo) &&
                   (count == 0 || out[count - 1] != lo)) {
            out[count++] = lo;  // an interior extremum that touches zero: a tangent
        }
    }
    if (Sign(c, n, b) == 0 && (count == 0 || out[count - 1] != b)) out[count++] = b;
    return count;
}

class ReferenceSolver final : public RootSolver {
  public:
    std::string_view Name() const override { return "reference"; }

    // Exact by construction: the tolerance is ignored.
    int Roots(std::span<const double> coef, double tMin, double tMax, std::span<double> roots,
              double /*tolerance*/) const override {
        int n = int(coef.size()) - 1;
        if (n < 0 || n > kMaxDegree || !(tMin <= tMax)) return 0;
        Quad c[kMaxDegree + 1];
        for (int i = 0; i <= n; ++i) {
            if (!std::isfinite(coef[i])) return 0;
            c[i] = coef[i];
        }
        // Keep the interval finite: Cauchy's bound holds every root.
        while (n > 0 && c[n] == 0) --n;
        if (n == 0) return 0;
        Quad bound = 0;
        for (int i = 0; i < n; ++i) bound = std::max<Quad>(bound, QAbs(c[i] / c[n]));
        Quad a = std::max<Quad>(tMin, -(1 + bound)), b = std::min<Quad>(tMax, 1 + bound);
        if (!(a <= b)) return 0;
        // A root that rounds to an interval end may lie a fraction of an ulp outside it: search a
        // few double ulps wider and clamp what rounds back in.
        Quad slack = std::max<Quad>(std::max(QAbs(a), QAbs(b)), Quad(1e-300)) * Quad(0x1p-50);
        a -= slack;
        b += slack;
        Stats &stats = ThreadStats();
        ++stats.solverCalls[Id()];
        uint64_t iters = 0;
        Quad q[kMaxDegree + 2];
        int found = Isolate(c, n, a, b, q, iters, true);
        stats.solverIterations[Id()] += iters;
        // Two roots with p inside the coefficients' uncertainty all the way between them are one
        // double root split by rounding: report it once, as the contract asks.
        int merged = 0;
        for (int i = 0; i < found; ++i) {
            if (merged > 0) {
                Quad m = (q[merged - 1] + q[i]) / 2;
                if (TouchesZero(c, n, m) && TouchesZero(c, n, (q[merged - 1] + m) / 2) &&
                    TouchesZero(c, n, (m + q[i]) / 2)) {
                    q[merged - 1] = m;
                    continue;
                }
            }
            q[merged++] = q[i];
        }
        int written = 0;
        for (int i = 0; i < merged && written < int(roots.size()); ++i) {
            double r = double(q[i]);
            if (q[i] < Quad(tMin) - slack || q[i] > Quad(tMax) + slack) continue;
            r = std::clamp(r, tMin, tMax);
            if (written > 0 && roots[written - 1] == r) continue;
            roots[written++] = r;
        }
        return written;
    }
};

}  // namespace

namespace solver {
const RootSolver &ReferenceSolverInstance() {
    static const ReferenceSolver instance;
    return instance;
}
}  // namespace solver

}  // namespace zs
