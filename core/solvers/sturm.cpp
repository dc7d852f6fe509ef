// "sturm": Sturm sequence + bisection, the method POV-Ray 3.7 uses for `sturm` and every degree >=
// 5 (there on [0, 1e7]; here on [tMin, tMax]). Sturm's theorem counts distinct real roots in an
// interval; bisection isolates each, then Illinois regula falsi refines it. An isolated interval
// with no sign change holds a multiple root: it is located at a critical point and kept only if |p|
// is within the evaluation noise there. Touches (critical points within the noise) are added as
// candidates too, so the contract on tangent rays holds. A baseline, not the fastest.
#include <algorithm>
#include <cmath>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

struct Sequence {
    double s[kMaxDegree + 1][kMaxDegree + 1];
    int deg[kMaxDegree + 1];
    int count = 0;

    void Build(const double *c, int n) {
        for (int i = 0; i <= n; ++i) s[0][i] = c[i];
        deg[0] = n;
        for (int i = 0; i < n; ++i) s[1][i] = c[i + 1] * (i + 1);
        deg[1] = n - 1;
        count = 2;
        while (deg[count - 1] > 0) {
            const double *u = s[count - 2], *v = s[count - 1];
            int du = deg[count - 2], dv = deg[count - 1];
            double r[kMaxDegree + 1];
            for (int i = 0; i <= du; ++i) r[i] = u[i];
            // Long division u / v; keep the remainder.
            for (int k = du - dv; k >= 0; --k) {
                double q = r[dv + k] / v[dv];
                r[dv + k] = 0;
                for (int j = dv + k - 1; j >= k; --j) r[j] -= q * v[j - k];
            }
            double scale = 0, remMax = 0;
            for (int i = 0; i <= du; ++i) scale = std::max(scale, std::abs(u[i]));
            int dr = dv - 1;
            for (int i = 0; i <= dr; ++i) remMax = std::max(remMax, std::abs(r[i]));
            // A remainder in the rounding noise makes the previous member the gcd (a multiple
            // root). The cut is at 1e-12 of the dividend's largest coefficient: POV-Ray's looser
            // 1e-10 cuts sequences short on far torus rays and loses roots, 1e-14 lets noise
            // continue the chain and loses simple roots next to double ones, and 1e-11 to 1e-13
            // pass every test. Tangent rays whose double root rounding makes complex are found as
            // touches instead.
            if (remMax <= 1e-12 * scale) break;
            while (dr > 0 && std::abs(r[dr]) <= 1e-15 * remMax) --dr;
            // Normalise (positive scale keeps signs) to stop the members from under/overflowing.
            double inv = 1 / remMax;
            for (int i = 0; i <= dr; ++i) s[count][i] = -r[i] * inv;
            deg[count] = dr;
            ++count;
        }
    }

    int Variations(double x) const {
        int v = 0;
        double prev = 0;
        for (int k = 0; k < count; ++k) {
            double p = Eval(s[k], deg[k], x);
            if (p == 0) continue;
            if (prev != 0 && (p < 0) != (prev < 0)) ++v;
            prev = p;
        }
        return v;
    }
};

// Illinois regula falsi on [a, b] with p(a) p(b) < 0; stops once the bracket is below
// 2 tolerance (0: an ulp).
double RegulaFalsi(const double *c, int n, double a, double b, double fa, double fb,
                   uint64_t &iters, double tolerance) {
    int side = 0;
    double x = a;
    for (int it = 0; it < 200; ++it) {
        ++iters;
        x = (a * fb - b * fa) / (fb - fa);
        if (!(x > a && x < b)) x = 0.5 * (a + b);
        if (b - a <=
            std::max(2 * kMachineEpsilon * std::max(std::abs(a), std::abs(b)), 2 * tolerance))
            break;
        double fx = Eval(c, n, x);
        if (fx == 0) break;
        if ((fx < 0) == (fb < 0)) {
            b = x;
            fb = fx;
            if (side == -1) fa *= 0.5;
            side = -1;
        } else {
            a = x;
            fa = fx;
            if (side == 1) fb *= 0.5;
            side = 1;
        }
    }
    return x;
}

class SturmSolver final : public PreparedSolver {
  public:
    std::string_view Name() const override { return "sturm"; }

  private:
    int Solve(const Prepared &P, double tMin, double tMax, std::span<double> roots, bool firstOnly,
              double tolerance, uint64_t &iters) const override {
        const double *c = P.c;
        int n = P.n;
        Sequence seq;
        seq.Build(c, n);
        // Sturm counts on (a, b], and a root at an end makes the count there depend on rounding:
        // isolate on a slightly wider interval; ConfirmRoots keeps only what belongs to [tMin,
        // tMax].
        double margin =
            1e-6 * (tMax - tMin) + 8 * kMachineEpsilon * std::max(std::abs(tMin), std::abs(tMax));
        double lo = tMin - margin, hi = tMax + margin;
        double cand[2 * kMaxDegree + 2];
        int nc = 0;
        // Touches: critical points where p is within its noise. Sturm counts the real roots of the
        // rounded polynomial, to which a tangent ray's double root is often a complex pair.
        double d[kMaxDegree];
        for (int i = 0; i < n; ++i) d[i] = c[i + 1] * (i + 1);
        double crit[kMaxDegree];
        int ncrit =
            n >= 2 ? NewtonBisectionSolve(d, n - 1, lo, hi, crit, kMaxDegree, false, iters) : 0;
        for (int i = 0; i < ncrit; ++i)
            if (NoisySign(c, n, crit[i]) == 0) cand[nc++] = crit[i];
        const int nTouch = nc;
        struct Item {
            double a, b;
            int va, vb, depth;
        };
        Item stack[4 * kMaxDegree + 8];
        int top = 0;
        stack[top++] = {lo, hi, seq.Variations(lo), seq.Variations(hi), 0};
        while (top > 0 && nc < 2 * kMaxDegree + 1) {
            Item it = stack[--top];
            ++iters;
            int count = it.va - it.vb;
            if (count <= 0) continue;
            double pa = Eval(c, n, it.a), pb = Eval(c, n, it.b);
            if (count == 1 && pa != 0 && pb != 0 && (pa < 0) != (pb < 0)) {
                cand[nc++] = RegulaFalsi(c, n, it.a, it.b, pa, pb, iters, tolerance);
                // The first candidate may lie in the margin: stop at the first confirmed one.
                if (firstOnly &&
                    FirstConfirmed(c, n, cand, nTouch, nc, tMin, tMax, roots, iters, tolerance))
                    return 1;
                continue;
            }
            double m = 0.5 * (it.a + it.b);
            bool tiny = it.b - it.a <= 4 * kMachineEpsilon * std::max(std::abs(m), 1e-300);
            if (count == 1 || tiny || it.depth > 80 || top + 2 > int(std::size(stack))) {
                // A multiple root (or roots closer than bisection can split): the extremum.
                double x = MultipleRoot(c, n, it.a, it.b, iters);
                if (NoisySign(c, n, x) == 0) {
                    cand[nc++] = x;
                    if (firstOnly &&
                        FirstConfirmed(c, n, cand, nTouch, nc, tMin, tMax, roots, iters, tolerance))
                        return 1;
                }
                continue;
            }
            // Sturm's count is undefined at a multiple root itself: do not split there.
            if (Eval(c, n, m) == 0) m = it.a + 0.53125 * (it.b - it.a);
            int vm = seq.Variations(m);
            // Right first so the left half is processed first (ascending, early stop).
            stack[top++] = {m, it.b, vm, it.vb, it.depth + 1};
            stack[top++] = {it.a, m, it.va, vm, it.depth + 1};
        }
        // Polish on p and merge duplicates (an end that is also isolated inside, a split double
        // root).
        if (firstOnly)
            return ConfirmRoots(c, n, cand, nTouch, tMin, tMax, roots, iters, tolerance) > 0;
        return ConfirmRoots(c, n, cand, nc, tMin, tMax, roots, iters, tolerance);
    }

    // First root from the touches cand[0, nTouch) and the newest isolated root cand[nc - 1], if
    // that one is confirmed. Touches are few, so this is cheap.
    static bool FirstConfirmed(const double *c, int n, double *cand, int nTouch, int nc,
                               double tMin, double tMax, std::span<double> roots, uint64_t &iters,
                               double tolerance) {
        double one;
        if (ConfirmRoots(c, n, cand + nc - 1, 1, tMin, tMax, {&one, 1}, iters, tolerance) == 0)
            return false;
        double all[kMaxDegree + 1];
        std::copy(cand, cand + nTouch, all);
        all[nTouch] = one;
        double best[kMaxDegree + 1];
        int k = ConfirmRoots(c, n, all, nTouch + 1, tMin, tMax, {best, size_t(nTouch + 1)}, iters,
                             tolerance);
        if (k == 0) return false;
        roots[0] = best[0];
        return true;
    }

    // The critical point of p on [a, b] with the smallest |p| (p' vanishes at a multiple root; the
    // interval may hold other critical points too), else the end with the smaller |p|.
    static double MultipleRoot(const double *c, int n, double a, double b, uint64_t &iters) {
        double d[kMaxDegree];
        for (int i = 0; i < n; ++i) d[i] = c[i + 1] * (i + 1);
        double crit[kMaxDegree];
        int nc = NewtonBisectionSolve(d, n - 1, a, b, crit, kMaxDegree, false, iters);
        double best = std::abs(Eval(c, n, a)) < std::abs(Eval(c, n, b)) ? a : b;
        double bestP = std::abs(Eval(c, n, best));
        for (int i = 0; i < nc; ++i) {
            double p = std::abs(Eval(c, n, crit[i]));
            if (p < bestP) {
                bestP = p;
                best = crit[i];
            }
        }
        return best;
    }
};

}  // namespace

const RootSolver &SturmSolverInstance() {
    static const SturmSolver solver;
    return solver;
}

}  // namespace zs::solver
