// "newton-bisection": derivative isolation after Yuksel, "High-Performance Polynomial Root Finding
// for Graphics", HPG 2022. The roots of p' (found recursively) split [tMin, tMax] into intervals
// where p is monotone; an interval whose ends have opposite signs holds exactly one root, found by
// Newton's method safeguarded by bisection. A split point where p is within its evaluation noise is
// a double root (a tangent ray). Specialised on the degree by templates; nothing allocates.
#include <algorithm>
#include <cmath>
#include <utility>

#include "core/solvers/solver_util.h"

namespace zs::solver {
namespace {

// Ascending distinct roots of the quadratic c0 + c1 t + c2 t^2 (c2 != 0) in [a, b]. Stable form
// (q = -(b + sign(b) sqrt(disc)) / 2, t1 = q / c2, t2 = c0 / q); a vertex inside the noise band is
// a double root. touches = false (a derivative, whose roots only split intervals): no double root
// at the vertex.
int Quadratic(const double *c, double a, double b, double *roots, bool touches) {
    double disc = DifferenceOfProducts(c[1], c[1], 4 * c[2], c[0]);
    double vertex = -c[1] / (2 * c[2]);
    int k = 0;
    if (!touches) {
        if (disc <= 0) return 0;
    } else if (disc <= 0 || NoisySign(c, 2, vertex) == 0) {
        if (vertex >= a && vertex <= b && NoisySign(c, 2, vertex) == 0) roots[k++] = vertex;
        return k;
    }
    double q = -0.5 * (c[1] + std::copysign(std::sqrt(disc), c[1]));
    double t1 = q / c[2], t2 = q != 0 ? c[0] / q : 0.0;
    if (t1 > t2) std::swap(t1, t2);
    if (t1 >= a && t1 <= b) roots[k++] = t1;
    if (t2 >= a && t2 <= b && (k == 0 || t2 != roots[0])) roots[k++] = t2;
    return k;
}

// Top: the caller's polynomial (full accuracy); otherwise a derivative whose roots only split.
template <int N, bool Top = true>
int Solve(const double *c, double a, double b, double *roots, bool firstOnly, uint64_t &iters) {
    if constexpr (N == 1) {
        double x = -c[0] / c[1];
        // Rounding may put a root at an end just outside.
        double tol = 4 * kMachineEpsilon * std::max(std::abs(x), 1.0);
        if (x < a && x >= a - tol) x = a;
        if (x > b && x <= b + tol) x = b;
        if (x >= a && x <= b) {
            roots[0] = x;
            return 1;
        }
        return 0;
    } else if constexpr (N == 2) {
        (void)firstOnly;
        (void)iters;
        return Quadratic(c, a, b, roots, Top);
    } else {
        double d[N];
        for (int i = 0; i < N; ++i) d[i] = c[i + 1] * (i + 1);
        // A derivative whose leading coefficient vanished (cannot happen for c[N] != 0) is fine.
        double crit[N + 1];
        int nc = Solve<N - 1, false>(d, a, b, crit + 1, false, iters);
        crit[0] = a;
        crit[nc + 1] = b;
        int np = nc + 2;
        int k = 0;
        // Touches matter only on the caller's polynomial: a derivative that touches zero without
        // changing sign leaves p monotone, so plain signs suffice there (and are cheaper).
        auto sign = [&](double x, double *v) {
            if constexpr (Top) return NoisySign(c, N, x, v);
            *v = Eval(c, N, x);
            return *v > 0 ? 1 : *v < 0 ? -1 : 0;
        };
        double pPrev;
        int sPrev = sign(crit[0], &pPrev);
        if (sPrev == 0) {
            roots[k++] = crit[0];
            if (firstOnly) return k;
        }
        for (int i = 1; i < np; ++i) {
            double x = crit[i];
            if (x == crit[i - 1]) continue;
            double p;
            int s = sign(x, &p);
            if (s == 0) {
                if (k == 0 || roots[k - 1] != x) roots[k++] = x;
                if (firstOnly) return k;
            } else if (sPrev != 0 && s != sPrev) {
                roots[k++] = NewtonBisect(c, N, crit[i - 1], x, pPrev, p, iters, Top);
                if (firstOnly) return k;
            }
            sPrev = s;
            pPrev = p;
        }
        return k;
    }
}

template <int... Ns>
int Dispatch(std::integer_sequence<int, Ns...>, const double *c, int n, double a, double b,
             double *roots, bool firstOnly, uint64_t &iters) {
    int r = 0;
    ((n == Ns + 1 ? (r = Solve<Ns + 1>(c, a, b, roots, firstOnly, iters), true) : false) || ...);
    return r;
}

class NewtonBisectionSolver final : public PreparedSolver {
  public:
    std::string_view Name() const override { return "newton-bisection"; }

  private:
    int Solve(const Prepared &P, double tMin, double tMax, std::span<double> roots,
              bool firstOnly, uint64_t &iters) const override {
        double tmp[kMaxDegree + 1];
        int k = NewtonBisectionSolve(P.c, P.n, tMin, tMax, tmp, int(roots.size()), firstOnly,
                                     iters);
        std::copy(tmp, tmp + k, roots.begin());
        return k;
    }
};

}  // namespace

int NewtonBisectionSolve(const double *c, int n, double tMin, double tMax, double *roots,
                         int maxRoots, bool firstOnly, uint64_t &iters) {
    if (n < 1 || n > kMaxDegree) return 0;
    int k = Dispatch(std::make_integer_sequence<int, kMaxDegree>{}, c, n, tMin, tMax, roots,
                     firstOnly, iters);
    return std::min(k, maxRoots);
}

const RootSolver &NewtonBisectionSolverInstance() {
    static const NewtonBisectionSolver solver;
    return solver;
}

}  // namespace zs::solver
